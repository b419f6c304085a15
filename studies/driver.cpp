#include "studies/driver.hpp"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <complex>
#include <exception>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "ad/network_gradients.hpp"
#include "core/frequencies.hpp"
#include "core/io/loaded_model.hpp"
#include "core/io/model_file.hpp"
#include "core/io/network_file.hpp"
#include "core/io/universal_file.hpp"
#include "core/network/damped_network.hpp"
#include "core/network/network_response.hpp"
#include "core/network/network_transfer.hpp"
#include "core/network/planar_network.hpp"
#include "core/response.hpp"
#include "studies/damped_roots_json.hpp"
#include "studies/estimate_command.hpp"
#include "studies/sensitivity_report.hpp"

namespace holzer {
namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;
constexpr int kDefaultCount = 10;
constexpr int kMaxCount = 100000;

/// --omega: a finite frequency >= 0 in rad/s (CLI::NonNegativeNumber would name DBL_MAX, in all
/// its digits, as the bound).
std::string CheckFrequency(std::string& text) {
  double v = 0.0;
  try {
    size_t used = 0;
    v = std::stod(text, &used);
    if (used != text.size()) return "expected a number (rad/s), got '" + text + "'";
  } catch (const std::out_of_range&) {
    return "expected a finite omega >= 0 (rad/s), got " + text;
  } catch (const std::invalid_argument&) {
    return "expected a number (rad/s), got '" + text + "'";
  }
  if (!(v >= 0.0) || !std::isfinite(v)) return "expected a finite omega >= 0 (rad/s), got " + text;
  return std::string();
}

using Json = nlohmann::ordered_json;  // keys in the order written

/// Options shared by the subcommands that read a model.
struct ModelOptions {
  std::string model_path;
  std::vector<std::string> sets;
  std::string format = "table";
};

struct ModesOptions {
  int count = 0;
  double fmax_hz = 0.0;
  double fmin_hz = 0.0;
  double tolerance = 1e-10;
  std::vector<std::string> wrt;
};

void AddModelOptions(CLI::App& command, ModelOptions& options,
                     const std::vector<std::string>& formats = {"table", "json", "csv"}) {
  command
      .add_option("MODEL", options.model_path,
                  "model file (YAML; schema in core/io/model_file.hpp)")
      ->required();
  command
      .add_option("--set", options.sets,
                  "override a parameter: NAME.PROPERTY=VALUE, VALUE a number or arithmetic "
                  "(e.g. beam.EI=2*1e7); repeatable")
      ->allow_extra_args(false);
  command.add_option("--format", options.format, "output format")
      ->check(CLI::IsMember(formats))
      ->capture_default_str();
}

std::string Trim(const std::string& s) {
  const size_t first = s.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  const size_t last = s.find_last_not_of(" \t");
  return s.substr(first, last - first + 1);
}

/// The --set overrides applied to a model (planar or network) and validated. Throws
/// std::invalid_argument.
template <class AnyModel>
AnyModel ApplySets(AnyModel model, const ModelOptions& options) {
  std::set<std::string> seen;
  for (const std::string& assignment : options.sets) {
    const size_t eq = assignment.find('=');
    const std::string name = Trim(assignment.substr(0, eq));
    if (eq == std::string::npos || name.empty()) {
      throw std::invalid_argument("--set: expected NAME.PROPERTY=VALUE (e.g. beam.EI=2.5), got '" +
                                  assignment + "'");
    }
    if (!seen.insert(name).second) {
      throw std::invalid_argument("--set: expected each parameter at most once, got " + name +
                                  " twice");
    }
    double* parameter = nullptr;
    try {
      parameter = &model.Parameter(name);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("--set " + assignment + ": " + e.what());
    }
    try {
      *parameter = EvaluateArithmetic(assignment.substr(eq + 1));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("--set " + name + ": " + e.what());
    }
  }
  if (!options.sets.empty()) {
    try {
      model.Validate();
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("after --set: ") + e.what());
    }
  }
  return model;
}

/// The planar model file with the --set overrides applied. Throws std::invalid_argument.
Model<double> LoadModel(const ModelOptions& options) {
  return ApplySets(LoadModelFile(options.model_path), options);
}

/// True when the model file is a 3-D network file (kind: network).
bool IsNetworkFile(const std::string& path) { return IsNetworkText(ReadModelText(path)); }

/// The model file of either kind with the --set overrides applied. Throws
/// std::invalid_argument.
LoadedModel LoadAnyModel(const ModelOptions& options) {
  return ApplySets(LoadAnyModelFile(options.model_path), options);
}

/// A model's declared units for a table's title line.
std::string UnitsText(const std::string& units) {
  if (units.empty()) return "units not declared";
  std::string text = "units:";
  for (const auto& [quantity, unit] : SplitUnits(units))
    text += (quantity.empty() ? " " : " " + quantity + " ") + unit + ",";
  text.pop_back();
  return text;
}

/// A model's declared units as a JSON object (quantity: unit).
Json UnitsJson(const std::string& units) {
  Json out = Json::object();
  for (const auto& [quantity, unit] : SplitUnits(units))
    out[quantity.empty() ? "text" : quantity] = unit;
  return out;
}

/// A double as JSON: null when not finite (an undefined derivative).
Json Number(double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); }

// --- holzer response -------------------------------------------------------------------------

struct ResponseOptions {
  std::vector<std::string> forces, moments, distributed, at;
  double omega = 0.0;
};

int MemberIndex(const Model<double>& model, const std::string& name, const std::string& option) {
  for (size_t i = 0; i < model.members.size(); ++i)
    if (model.members[i].name == name) return static_cast<int>(i);
  std::string known;
  for (const Member<double>& m : model.members) known += " " + m.name;
  throw std::invalid_argument(option + ": expected a member name, one of" + known + ", got '" +
                              name + "'");
}

/// "MEMBER@X" -> (member, x), x in the member's length unit from its `from` end.
MemberPoint ParsePoint(const Model<double>& model, const std::string& text,
                       const std::string& option) {
  const size_t at = text.find('@');
  if (at == std::string::npos)
    throw std::invalid_argument(option + ": expected MEMBER@X, got '" + text + "'");
  MemberPoint p;
  p.member = MemberIndex(model, Trim(text.substr(0, at)), option);
  try {
    p.x = EvaluateArithmetic(text.substr(at + 1));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(option + " " + text + ": " + e.what());
  }
  const double L = model.members[p.member].beam.L;
  if (!(p.x >= 0.0 && p.x <= L))
    throw std::invalid_argument(option + " " + text + ": expected 0 <= X <= L = " +
                                fmt::format("{:g}", L) + ", got " + fmt::format("{:g}", p.x));
  return p;
}

/// "LEFT=VALUE" -> (LEFT, value).
std::pair<std::string, double> SplitValue(const std::string& text, const std::string& option) {
  const size_t eq = text.find('=');
  if (eq == std::string::npos)
    throw std::invalid_argument(option + ": expected ...=VALUE, got '" + text + "'");
  try {
    return {Trim(text.substr(0, eq)), EvaluateArithmetic(text.substr(eq + 1))};
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(option + " " + text + ": " + e.what());
  }
}

/// A point of `holzer response`: on a member (x from its `from` end, 0 <= x <= L) or on a tail
/// (s >= 0 from the tail's node); names are unique across members and tails.
struct ResponsePoint {
  int member = -1;
  int tail = -1;
  double x = 0.0;  ///< x along the member, or s along the tail
};

/// "NAME@X" on a member (as ParsePoint) or "TAIL@S" on a tail of the model.
ResponsePoint ParseResponsePoint(const Model<double>& model, const std::string& text,
                                 const std::string& option) {
  const size_t at = text.find('@');
  if (at == std::string::npos)
    throw std::invalid_argument(option + ": expected MEMBER@X or TAIL@S, got '" + text + "'");
  const std::string name = Trim(text.substr(0, at));
  ResponsePoint p;
  for (size_t t = 0; t < model.tails.size(); ++t)
    if (model.tails[t].name == name) p.tail = static_cast<int>(t);
  if (p.tail < 0) {
    std::string known;
    for (const Member<double>& m : model.members) known += " " + m.name;
    for (const Tail<double>& t : model.tails) known += " " + t.name + " (tail)";
    bool member = false;
    for (const Member<double>& m : model.members) member = member || m.name == name;
    if (!member)
      throw std::invalid_argument(option + ": expected a member or tail name, one of" + known +
                                  ", got '" + name + "'");
    const MemberPoint mp = ParsePoint(model, text, option);
    p.member = mp.member;
    p.x = mp.x;
    return p;
  }
  try {
    p.x = EvaluateArithmetic(text.substr(at + 1));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(option + " " + text + ": " + e.what());
  }
  if (!(p.x >= 0.0) || !std::isfinite(p.x))
    throw std::invalid_argument(option + " " + text +
                                ": expected a distance S >= 0 from the tail's node, got " +
                                fmt::format("{:g}", p.x));
  return p;
}

/// The point load of --force / --moment at a member or tail point.
PointLoad LoadAt(const ResponsePoint& p, double force, double moment) {
  PointLoad load;
  load.member = std::max(p.member, 0);
  load.tail = p.tail;
  load.x = p.x;
  load.force = force;
  load.moment = moment;
  return load;
}

/// A point of `holzer response` on a network: a node, MEMBER@S on a member (s from its end a
/// along its axis, 0 <= s <= L) or TAIL@S on a tail (s >= 0 from its start).
struct NetworkPlace {
  int node = -1;
  NetworkMemberPoint point;
};

/// " NAME NAME ..." of the network's members, for messages.
std::string MemberNames(const Network<double>& net) {
  std::string names;
  for (const NetworkMember<double>& m : net.members) names += " " + m.name;
  return names;
}

NetworkPlace ParseNetworkPlace(const Network<double>& net, const std::string& text,
                               const std::string& option) {
  const size_t at = text.find('@');
  const std::string name = Trim(text.substr(0, at));
  NetworkPlace place;
  if (at == std::string::npos) {
    place.node = net.FindNode(name);
  } else {
    place.point.member = net.FindMember(name);
    for (size_t t = 0; t < net.tails.size(); ++t)
      if (net.tails[t].name == name) place.point.tail = static_cast<int>(t);
  }
  if (place.node < 0 && place.point.member < 0 && place.point.tail < 0) {
    std::string nodes, tails;
    for (const NetworkNode<double>& n : net.nodes) nodes += " " + n.name;
    for (const NetworkTail<double>& t : net.tails) tails += " " + t.name;
    throw std::invalid_argument(option + ": expected a node NAME, MEMBER@S or TAIL@S, one of" +
                                nodes + " (nodes)," + MemberNames(net) + " (members)" +
                                (tails.empty() ? "" : "," + tails + " (tails)") + ", got '" + text +
                                "'");
  }
  if (at == std::string::npos) return place;
  try {
    place.point.s = EvaluateArithmetic(text.substr(at + 1));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(option + " " + text + ": " + e.what());
  }
  if (place.point.tail >= 0) {
    if (!(place.point.s >= 0.0) || !std::isfinite(place.point.s))
      throw std::invalid_argument(option + " " + text +
                                  ": expected a distance S >= 0 along the tail, got " +
                                  fmt::format("{:g}", place.point.s));
    return place;
  }
  const double L = Geometry(net, place.point.member).L;
  if (!(place.point.s >= 0.0 && place.point.s <= L))
    throw std::invalid_argument(option + " " + text +
                                ": expected 0 <= S <= L = " + fmt::format("{:g}", L) + ", got " +
                                fmt::format("{:g}", place.point.s));
  return place;
}

/// "A,B,C" -> (A, B, C), each arithmetic; `text` is the whole option value, for messages.
Eigen::Vector3d ParseComponents(const std::string& components, const std::string& text,
                                const std::string& option, const std::string& expected) {
  std::vector<std::string> parts;
  std::string rest = components;
  for (size_t comma; (comma = rest.find(',')) != std::string::npos; rest = rest.substr(comma + 1))
    parts.push_back(rest.substr(0, comma));
  parts.push_back(rest);
  if (parts.size() != 3)
    throw std::invalid_argument(expected + ", three components, got '" + text + "'");
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    try {
      v(i) = EvaluateArithmetic(parts[i]);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(option + " " + text + ": " + e.what());
    }
  }
  return v;
}

/// "PLACE=A,B,C" of a network's --force / --moment -> (place, (A, B, C)), global axes.
std::pair<NetworkPlace, Eigen::Vector3d> ParsePlaceVector(const Network<double>& net,
                                                          const std::string& text,
                                                          const std::string& option) {
  const size_t eq = text.find('=');
  const std::string expected = option + ": a network takes " + option + " NODE=X,Y,Z";
  if (eq == std::string::npos)
    throw std::invalid_argument(expected + " or MEMBER@S=X,Y,Z (global axes), got '" + text + "'");
  const NetworkPlace place = ParseNetworkPlace(net, text.substr(0, eq), option);
  return {place, ParseComponents(text.substr(eq + 1), text, option, expected)};
}

/// "MEMBER=QX,QY,QZ" of a network's --q: a uniform load per length, global axes.
MemberDistributedLoad ParseDistributedLoad(const Network<double>& net, const std::string& text) {
  const size_t eq = text.find('=');
  const std::string name = Trim(text.substr(0, eq));
  const std::string expected = "--q: a network takes --q MEMBER=QX,QY,QZ (per length, global axes)";
  MemberDistributedLoad load;
  load.member = net.FindMember(name);
  if (eq == std::string::npos || load.member < 0)
    throw std::invalid_argument(expected + " with a member, one of" + MemberNames(net) + ", got '" +
                                text + "'");
  load.q = ParseComponents(text.substr(eq + 1), text, "--q", expected);
  return load;
}

/// `holzer response` on a network file: forces and moments at nodes, the six displacements
/// (global axes) of the --at nodes, static or harmonic (NetworkHarmonicResponse).
int RunNetworkResponse(const ModelOptions& options, const ResponseOptions& response,
                       std::ostream& out, std::ostream& err) {
  const Network<double> net = ApplySets(LoadNetworkFile(options.model_path), options);
  std::vector<MemberDistributedLoad> distributed;
  for (const std::string& text : response.distributed)
    distributed.push_back(ParseDistributedLoad(net, text));
  std::vector<NodeLoad> node_loads;
  std::vector<MemberPointLoad> member_loads;
  for (const auto& [list, option, first] :
       {std::tuple{&response.forces, "--force", 0}, std::tuple{&response.moments, "--moment", 3}})
    for (const std::string& text : *list) {
      const auto [place, v] = ParsePlaceVector(net, text, option);
      Eigen::Matrix<double, 6, 1> load = Eigen::Matrix<double, 6, 1>::Zero();
      load.segment<3>(first) = v;
      if (place.node >= 0)
        node_loads.push_back({place.node, load});
      else
        member_loads.push_back({place.point, load});
    }
  if (node_loads.empty() && member_loads.empty() && distributed.empty())
    throw std::invalid_argument(
        "expected at least one load (--force NODE=FX,FY,FZ, --moment or --q MEMBER=QX,QY,QZ)");
  if (response.at.empty())
    throw std::invalid_argument("expected at least one --at NODE, MEMBER@S or TAIL@S");
  std::vector<NetworkPlace> at;
  std::vector<NetworkMemberPoint> points;
  for (const std::string& a : response.at) {
    at.push_back(ParseNetworkPlace(net, a, "--at"));
    if (at.back().node < 0) points.push_back(at.back().point);
  }
  NetworkPointResponse r;
  if (const std::string damping = FirstDamping(net); !damping.empty() && response.omega > 0.0) {
    // A damped model: D(i omega) u = F in complex arithmetic, at nodes.
    if (!member_loads.empty() || !distributed.empty() || !points.empty())
      throw std::invalid_argument(
          "the model is damped (" + damping +
          "): its harmonic response is computed for node loads at nodes only (loads and "
          "outputs on members are not provided yet for damped models)");
    const NetworkResponse d = DampedHarmonicResponse(net, response.omega, node_loads);
    r.status = d.status, r.message = d.message, r.complex = true;
    r.node_displacements = d.node_displacements;
    r.node_displacements_imag = d.node_displacements_imag;
  } else {
    r = NetworkResponseAtPoints(net, response.omega, node_loads, member_loads, points, distributed);
  }
  if (r.status != ComputationStatus::kSuccess) {
    err << "holzer response: " << ToString(r.status) << ": " << r.message << "\n";
    return 1;
  }
  // One row per --at: its name, its six displacements and, at a point on a member or tail, the
  // stress resultants in its axes; complex amplitudes above a tail's cut-off.
  using Row6 = Eigen::Matrix<std::complex<double>, 1, 6>;
  struct Row {
    std::string name;
    Row6 u;
    bool on_member;
    Row6 resultants;
  };
  auto complex_row = [](const Eigen::MatrixXd& re, const Eigen::MatrixXd& im, Eigen::Index i) {
    Row6 z;
    // + 0.0: a value that is -0 (a zero of a negated sum) prints as 0.
    for (int k = 0; k < 6; ++k) z(k) = {re(i, k) + 0.0, im(i, k) + 0.0};
    return z;
  };
  std::vector<Row> rows;
  size_t p = 0;  // the next of r's member points
  for (size_t i = 0; i < at.size(); ++i) {
    if (at[i].node >= 0) {
      rows.push_back({net.nodes[at[i].node].name,
                      complex_row(r.node_displacements, r.node_displacements_imag, at[i].node),
                      false, Row6::Zero()});
      continue;
    }
    rows.push_back({Trim(response.at[i]),
                    complex_row(r.point_displacements, r.point_displacements_imag, p), true,
                    complex_row(r.point_resultants, r.point_resultants_imag, p)});
    ++p;
  }
  const bool complex = r.complex;
  const auto& dofs = kNodeDofNames;
  const char* const resultants[] = {"Fx", "Fy", "Fz", "Mx", "My", "Mz"};
  // A quantity as JSON keys: q, or q_amplitude and q_phase_rad of a complex response.
  auto put = [complex](Json& json, const std::string& key, std::complex<double> v) {
    if (!complex) {
      json[key] = v.real();
      return;
    }
    json[key + "_amplitude"] = std::abs(v);
    json[key + "_phase_rad"] = std::arg(v);
  };
  if (options.format == "json") {
    Json doc;
    doc["model"] = net.name;
    doc["units"] = UnitsJson(net.units);
    doc["omega_rad_s"] = response.omega;
    if (complex) doc["complex"] = true;
    Json list = Json::array();
    for (size_t i = 0; i < rows.size(); ++i) {
      Json point;
      if (at[i].node >= 0) {
        point["node"] = rows[i].name;
      } else if (at[i].point.tail >= 0) {
        point["tail"] = net.tails[at[i].point.tail].name;
        point["s"] = at[i].point.s;
      } else {
        point["member"] = net.members[at[i].point.member].name;
        point["s"] = at[i].point.s;
      }
      for (int k = 0; k < 6; ++k) put(point, dofs[k], rows[i].u(k));
      if (rows[i].on_member) {
        Json f;
        for (int k = 0; k < 6; ++k) put(f, resultants[k], rows[i].resultants(k));
        point["resultants_local"] = f;
      }
      list.push_back(point);
    }
    doc["points"] = list;
    out << doc.dump(2) << "\n";
    return 0;
  }
  // A quantity in a CSV row or a table cell: the value, or amplitude and phase.
  auto cells = [complex](std::complex<double> v, const char* spec) {
    return complex ? fmt::format(fmt::runtime(spec), std::abs(v)) +
                         fmt::format(fmt::runtime(spec), std::arg(v))
                   : fmt::format(fmt::runtime(spec), v.real());
  };
  if (options.format == "csv") {
    out << "point";
    for (const char* const* names : {dofs, resultants})
      for (int k = 0; k < 6; ++k)
        out << (complex ? fmt::format(",{0}_amplitude,{0}_phase_rad", names[k])
                        : fmt::format(",{}", names[k]));
    out << "\n";
    for (const Row& row : rows) {
      out << row.name;
      for (int k = 0; k < 6; ++k) out << cells(row.u(k), ",{:.17g}");
      for (int k = 0; k < 6; ++k)
        out << (row.on_member ? cells(row.resultants(k), ",{:.17g}")
                              : std::string(complex ? ",," : ","));
      out << "\n";
    }
    return 0;
  }
  out << fmt::format("network {} ({}), {} response at omega = {:g} rad/s{}\n", net.name,
                     UnitsText(net.units), response.omega == 0.0 ? "static" : "harmonic",
                     response.omega,
                     !complex                    ? ""
                     : FirstDamping(net).empty() ? " (above a tail's cut-off: complex, radiating)"
                                                 : " (damped: complex)");
  auto header = [&](const char* const* names) {
    out << fmt::format("{:>16}", "point");
    for (int k = 0; k < 6; ++k)
      out << (complex ? fmt::format(" {:>16} {:>16}", std::string("|") + names[k] + "|",
                                    std::string("arg ") + names[k])
                      : fmt::format(" {:>16}", names[k]));
    out << "\n";
  };
  header(dofs);
  for (const Row& row : rows) {
    out << fmt::format("{:>16}", row.name);
    for (int k = 0; k < 6; ++k) out << cells(row.u(k), " {:>16.9g}");
    out << "\n";
  }
  out << (complex ? "Displacements and rotations (radians) in global axes as complex amplitudes:\n"
                    "q(t) = |q| cos(omega t + arg q) for loads F cos(omega t); arg in rad.\n"
                  : "Displacements and rotations (radians) in global axes; undamped: in phase "
                    "with the\nloads where positive, in antiphase where negative.\n");
  if (std::none_of(rows.begin(), rows.end(), [](const Row& row) { return row.on_member; }))
    return 0;
  out << "\n";
  header(resultants);
  for (const Row& row : rows) {
    if (!row.on_member) continue;
    out << fmt::format("{:>16}", row.name);
    for (int k = 0; k < 6; ++k) out << cells(row.resultants(k), " {:>16.9g}");
    out << "\n";
  }
  out << "Stress resultants in the member's axes (e_x, e_y, e_z from end a): the force and\n"
         "moment of the part beyond the point on the part before it (Fz: axial force, tension\n"
         "> 0; Mz: torque).\n";
  return 0;
}

int RunResponse(const ModelOptions& options, const ResponseOptions& response, std::ostream& out,
                std::ostream& err) {
  if (IsNetworkFile(options.model_path)) return RunNetworkResponse(options, response, out, err);
  const Model<double> model = LoadModel(options);
  LoadSet loads;
  for (const std::string& f : response.forces) {
    const auto [where, value] = SplitValue(f, "--force");
    loads.points.push_back(LoadAt(ParseResponsePoint(model, where, "--force"), value, 0.0));
  }
  for (const std::string& c : response.moments) {
    const auto [where, value] = SplitValue(c, "--moment");
    loads.points.push_back(LoadAt(ParseResponsePoint(model, where, "--moment"), 0.0, value));
  }
  for (const std::string& q : response.distributed) {
    const auto [name, value] = SplitValue(q, "--q");
    loads.distributed.push_back({MemberIndex(model, name, "--q"), value});
  }
  if (loads.points.empty() && loads.distributed.empty())
    throw std::invalid_argument("expected at least one load (--force, --moment or --q)");
  if (response.at.empty())
    throw std::invalid_argument("expected at least one --at MEMBER@X or TAIL@S");
  std::vector<ResponsePoint> points;
  std::vector<PlanarPoint> planar_points;
  for (const std::string& a : response.at) {
    points.push_back(ParseResponsePoint(model, a, "--at"));
    planar_points.push_back({points.back().member, points.back().tail, points.back().x});
  }
  // The one engine: the planar model as its plane network.
  const PlanarResponse r = PlanarResponseOnNetwork(model, loads, response.omega, planar_points);
  if (r.status != ComputationStatus::kSuccess) {
    err << "holzer response: " << ToString(r.status) << ": " << r.message << "\n";
    return 1;
  }
  // Above a tail's cut-off the response is complex (radiation): each quantity is reported as
  // amplitude and phase, q(t) = amplitude cos(omega t + phase) for loads F cos(omega t).
  const bool complex = r.complex;
  struct Row {
    std::string name;
    bool on_tail;
    double x;
    Vector4C z;
    std::complex<double> pressure;
  };
  std::vector<Row> rows;
  for (size_t i = 0; i < points.size(); ++i) {
    const ResponsePoint& p = points[i];
    const Vector4C& z = r.states[i];
    if (p.tail >= 0) {
      rows.push_back({model.tails[p.tail].name, true, p.x, z, model.tails[p.tail].k * z(0)});
      continue;
    }
    const BeamProperties<double>& beam = model.members[p.member].beam;
    // Winkler k w and the Pasternak layer's -G w'' = -G M / EI (Response::FoundationPressure).
    rows.push_back(
        {model.members[p.member].name, false, p.x, z, beam.k * z(0) - beam.G * z(2) / beam.EI});
  }
  const std::vector<std::string> quantities = {"w", "theta", "M", "V", "pressure"};
  auto value = [](const Row& row, int i) { return i < 4 ? row.z(i) : row.pressure; };
  if (options.format == "json") {
    Json doc;
    doc["model"] = model.name;
    doc["units"] = UnitsJson(model.units);
    doc["omega_rad_s"] = response.omega;
    if (complex) doc["complex"] = true;
    Json list = Json::array();
    for (const Row& row : rows) {
      Json point;
      point[row.on_tail ? "tail" : "member"] = row.name;
      point[row.on_tail ? "s" : "x"] = row.x;
      for (int i = 0; i < 5; ++i) {
        if (!complex) {
          point[quantities[i]] = value(row, i).real();
          continue;
        }
        point[quantities[i] + "_amplitude"] = std::abs(value(row, i));
        point[quantities[i] + "_phase_rad"] = std::arg(value(row, i));
      }
      list.push_back(point);
    }
    doc["points"] = list;
    out << doc.dump(2) << "\n";
    return 0;
  }
  if (options.format == "csv") {
    out << "member,x";
    for (const std::string& q : quantities)
      out << (complex ? "," + q + "_amplitude," + q + "_phase_rad" : "," + q);
    out << "\n";
    for (const Row& row : rows) {
      out << fmt::format("{},{:.17g}", row.name, row.x);
      for (int i = 0; i < 5; ++i) {
        if (complex)
          out << fmt::format(",{:.17g},{:.17g}", std::abs(value(row, i)), std::arg(value(row, i)));
        else
          out << fmt::format(",{:.17g}", value(row, i).real());
      }
      out << "\n";
    }
    return 0;
  }
  out << fmt::format("model {} ({}), {} response at omega = {:g} rad/s{}\n", model.name,
                     UnitsText(model.units), response.omega == 0.0 ? "static" : "harmonic",
                     response.omega,
                     complex ? " (above a tail's cut-off sqrt(k / m): complex, radiating)" : "");
  out << fmt::format("{:>12} {:>12}", "member", "x");
  for (const std::string& q : quantities) {
    if (complex)
      out << fmt::format(" {:>16} {:>10}", "|" + q + "|", "arg " + q);
    else
      out << fmt::format(" {:>16}", q);
  }
  out << "\n";
  for (const Row& row : rows) {
    out << fmt::format("{:>12} {:>12.6g}", row.name, row.x);
    for (int i = 0; i < 5; ++i) {
      if (complex)
        out << fmt::format(" {:>16.9g} {:>10.6f}", std::abs(value(row, i)),
                           std::arg(value(row, i)));
      else
        out << fmt::format(" {:>16.9g}", value(row, i).real());
    }
    out << "\n";
  }
  out << "w and theta in the +w direction; M = EI d2w/dx2, V = EI d3w/dx3 (README, Notation);\n"
         "pressure = k w.";
  if (std::any_of(rows.begin(), rows.end(), [](const Row& row) { return row.on_tail; }))
    out << " On a tail x is s, the distance from the tail's node.";
  if (complex)
    out << "\nComplex amplitudes: q(t) = |q| cos(omega t + arg q) for loads F cos(omega t);\n"
           "arg in rad, in (-pi, pi].";
  out << "\n";
  return 0;
}

// --- holzer influence ------------------------------------------------------------------------

struct InfluenceOptions {
  std::string at, quantity = "w", direction;
  std::vector<std::string> along;
  double omega = 0.0;
  int points = 20;
};

/// holzer influence on a network file: the quantity (a displacement in global axes or a stress
/// resultant in the member's axes) at --at for a unit force along --direction at each of
/// points + 1 equally spaced positions s = L i / points along every member of --along (default
/// all members, in model order): NetworkInfluenceLine.
int RunNetworkInfluence(const ModelOptions& options, const InfluenceOptions& influence,
                        std::ostream& out, std::ostream& err) {
  const Network<double> net = ApplySets(LoadNetworkFile(options.model_path), options);
  const NetworkPlace place = ParseNetworkPlace(net, influence.at, "--at");
  if (place.node >= 0)
    throw std::invalid_argument(
        "--at: a network's influence line is read at MEMBER@S or "
        "TAIL@S (a node is MEMBER@0 of a member at it), got '" +
        influence.at + "'");
  const std::vector<std::string> quantities = {"ux", "uy", "uz", "rx", "ry", "rz",
                                               "Fx", "Fy", "Fz", "Mx", "My", "Mz"};
  const auto q = std::find(quantities.begin(), quantities.end(), influence.quantity);
  if (q == quantities.end())
    throw std::invalid_argument(
        "--quantity: a network takes ux, uy, uz, rx, ry, rz (global axes) or Fx, Fy, Fz, Mx, My, "
        "Mz (the member's axes), got '" +
        influence.quantity + "'");
  const int component = static_cast<int>(q - quantities.begin());
  if (influence.direction.empty())
    throw std::invalid_argument("--direction: a network's unit force needs a direction X,Y,Z");
  Eigen::Vector3d direction = ParseComponents(influence.direction, influence.direction,
                                              "--direction", "--direction: expected X,Y,Z");
  if (!(direction.norm() > 0.0))
    throw std::invalid_argument("--direction: expected a nonzero vector, got '" +
                                influence.direction + "'");
  direction.normalize();
  std::vector<int> members;
  for (const std::string& name : influence.along) {
    const int m = net.FindMember(Trim(name));
    if (m < 0)
      throw std::invalid_argument("--along: expected a member, one of" + MemberNames(net) +
                                  ", got '" + name + "'");
    members.push_back(m);
  }
  if (members.empty())
    for (size_t i = 0; i < net.members.size(); ++i) members.push_back(static_cast<int>(i));
  std::vector<NetworkMemberPoint> positions;
  for (int m : members)
    for (int i = 0; i <= influence.points; ++i)
      positions.push_back({m, Geometry(net, m).L * i / influence.points, -1});
  std::string message;
  const std::vector<Vector12<double>> line = NetworkInfluenceLine(
      net, place.point, positions, direction, influence.omega, {}, {}, &message);
  for (const Vector12<double>& row : line)
    if (!std::isfinite(row(component))) {
      err << "holzer influence: " << message << "\n";
      return 1;
    }
  const std::string at_name = place.point.tail >= 0 ? net.tails[place.point.tail].name
                                                    : net.members[place.point.member].name;
  if (options.format == "json") {
    Json doc;
    doc["model"] = net.name;
    doc["units"] = UnitsJson(net.units);
    doc["omega_rad_s"] = influence.omega;
    doc["at"] = {{place.point.tail >= 0 ? "tail" : "member", at_name}, {"s", place.point.s}};
    doc["quantity"] = influence.quantity;
    doc["direction"] = {direction(0), direction(1), direction(2)};
    Json list = Json::array();
    for (size_t i = 0; i < positions.size(); ++i)
      list.push_back({{"member", net.members[positions[i].member].name},
                      {"s", positions[i].s},
                      {"value", line[i](component) + 0.0}});
    doc["points"] = list;
    out << doc.dump(2) << "\n";
    return 0;
  }
  if (options.format == "csv") {
    out << "member,s," << influence.quantity << "\n";
    for (size_t i = 0; i < positions.size(); ++i)
      out << fmt::format("{},{:.17g},{:.17g}\n", net.members[positions[i].member].name,
                         positions[i].s, line[i](component) + 0.0);
    return 0;
  }
  out << fmt::format(
      "network {} ({}), {} influence line of {} at {}@{:g} for a unit force along ({:g}, {:g}, "
      "{:g}) (omega = {:g} rad/s)\n",
      net.name, UnitsText(net.units), influence.omega == 0.0 ? "static" : "harmonic",
      influence.quantity, at_name, place.point.s, direction(0), direction(1), direction(2),
      influence.omega);
  out << fmt::format("{:>12} {:>12} {:>20}\n", "load member", "load s", influence.quantity);
  for (size_t i = 0; i < positions.size(); ++i)
    out << fmt::format("{:>12} {:>12.6g} {:>20.12g}\n", net.members[positions[i].member].name,
                       positions[i].s, line[i](component) + 0.0);
  out << "value per unit force at the load position; displacements in global axes, resultants\n"
         "in the member's axes (Maxwell-Betti: the influence line of a displacement along d\n"
         "equals the displacement along the force's direction for a unit force along d at the\n"
         "point).\n";
  return 0;
}

/// Influence line (PlanarInfluenceLineOnNetwork, the one engine): the quantity at --at for a unit
/// force
/// (+w) at each of points + 1 equally spaced positions x = L i / points along every member
/// of --along (default: all members, in model order).
int RunInfluence(const ModelOptions& options, const InfluenceOptions& influence, std::ostream& out,
                 std::ostream& err) {
  if (IsNetworkFile(options.model_path)) return RunNetworkInfluence(options, influence, out, err);
  const Model<double> model = LoadModel(options);
  if (!influence.direction.empty())
    throw std::invalid_argument(
        "--direction: a planar model's unit force is along +w; "
        "--direction is for network files");
  if (influence.at.empty()) throw std::invalid_argument("expected --at MEMBER@X");
  const MemberPoint point = ParsePoint(model, influence.at, "--at");
  const std::vector<std::string> quantities = {"w", "theta", "M", "V"};
  const auto q = std::find(quantities.begin(), quantities.end(), influence.quantity);
  if (q == quantities.end())
    throw std::invalid_argument("--quantity: expected w, theta, M or V, got '" +
                                influence.quantity + "'");
  const int component = static_cast<int>(q - quantities.begin());
  std::vector<int> members;
  for (const std::string& name : influence.along)
    members.push_back(MemberIndex(model, Trim(name), "--along"));
  if (members.empty())
    for (size_t i = 0; i < model.members.size(); ++i) members.push_back(static_cast<int>(i));
  std::vector<PlanarPoint> positions;
  for (int m : members)
    for (int i = 0; i <= influence.points; ++i)
      positions.push_back({m, -1, model.members[m].beam.L * i / influence.points});
  std::string message;
  const std::vector<Vector4<double>> line = PlanarInfluenceLineOnNetwork(
      model, {point.member, -1, point.x}, positions, influence.omega, {}, &message);
  for (const Vector4<double>& z : line)
    if (!std::isfinite(z(component))) {
      err << "holzer influence: " << message << "\n";
      return 1;
    }
  const std::string at_name = model.members[point.member].name;
  if (options.format == "json") {
    Json doc;
    doc["model"] = model.name;
    doc["units"] = UnitsJson(model.units);
    doc["omega_rad_s"] = influence.omega;
    doc["at"] = {{"member", at_name}, {"x", point.x}};
    doc["quantity"] = influence.quantity;
    Json list = Json::array();
    for (size_t i = 0; i < positions.size(); ++i)
      list.push_back({{"member", model.members[positions[i].member].name},
                      {"x", positions[i].x},
                      {"value", line[i](component)}});
    doc["points"] = list;
    out << doc.dump(2) << "\n";
    return 0;
  }
  if (options.format == "csv") {
    out << "member,x," << influence.quantity << "\n";
    for (size_t i = 0; i < positions.size(); ++i)
      out << fmt::format("{},{:.17g},{:.17g}\n", model.members[positions[i].member].name,
                         positions[i].x, line[i](component));
    return 0;
  }
  out << fmt::format("model {} ({}), {} influence line of {} at {}@{:g} (omega = {:g} rad/s)\n",
                     model.name, UnitsText(model.units),
                     influence.omega == 0.0 ? "static" : "harmonic", influence.quantity, at_name,
                     point.x, influence.omega);
  out << fmt::format("{:>12} {:>12} {:>20}\n", "load member", "load x", influence.quantity);
  for (size_t i = 0; i < positions.size(); ++i)
    out << fmt::format("{:>12} {:>12.6g} {:>20.12g}\n", model.members[positions[i].member].name,
                       positions[i].x, line[i](component));
  out << "value per unit force in the +w direction at the load position (Maxwell-Betti: the\n"
         "influence line of w equals the deflection line of a unit force at the point).\n";
  return 0;
}

// --- holzer params ---------------------------------------------------------------------------

int PrintParams(const LoadedModel& model, const ModelOptions& options, std::ostream& out) {
  const std::vector<std::string> names = model.ParameterNames();
  if (options.format == "json") {
    Json doc;
    doc["model"] = model.name();
    doc["units"] = UnitsJson(model.units());
    Json parameters = Json::object();
    for (const std::string& name : names) parameters[name] = model.Parameter(name);
    doc["parameters"] = parameters;
    out << doc.dump(2) << "\n";
  } else if (options.format == "csv") {
    out << "name,value\n";
    for (const std::string& name : names)
      out << fmt::format("{},{}\n", name, model.Parameter(name));
  } else {
    size_t width = 9;
    for (const std::string& name : names) width = std::max(width, name.size());
    out << fmt::format("model {} ({})\n", model.name(), UnitsText(model.units()));
    out << fmt::format("{:<{}}  {}\n", "parameter", width, "value");
    for (const std::string& name : names)
      out << fmt::format("{:<{}}  {}\n", name, width, model.Parameter(name));
  }
  return 0;
}

int RunParams(const ModelOptions& options, std::ostream& out) {
  return PrintParams(LoadAnyModel(options), options, out);
}

// --- holzer modes ----------------------------------------------------------------------------

/// Checked --wrt names of any model.
template <class AnyModel>
std::vector<std::string> WrtNames(const AnyModel& model, const ModesOptions& modes) {
  std::vector<std::string> wrt;
  for (const std::string& raw : modes.wrt) {
    const std::string name = Trim(raw);
    if (std::find(wrt.begin(), wrt.end(), name) != wrt.end())
      throw std::invalid_argument("--wrt: expected each parameter once, got " + name + " twice");
    try {
      model.Parameter(name);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("--wrt: ") + e.what());
    }
    wrt.push_back(name);
  }
  return wrt;
}

/// holzer modes on a model file of either kind (one engine: a planar model is its plane
/// network): each mode with its kind and multiplicity; derivatives with respect to the file's
/// parameters, those of a repeated root its directional derivatives ("directional": true).
int RunNetworkModes(const ModelOptions& options, const ModesOptions& modes,
                    const FrequencyRequest& request, std::ostream& out, std::ostream& err) {
  const LoadedModel model = LoadAnyModel(options);
  const Network<double> net = model.network();
  const std::vector<std::string> wrt = WrtNames(model, modes);
  const NetworkModes result = ComputeNetworkModes(net, request);
  // Every root is shown, with the precision it reached; a miss is the exit status and a
  // message, never withheld numbers.
  const bool success = result.status == ComputationStatus::kSuccess;
  if (!success)
    err << "holzer modes: the computation of the modes of " << net.name << " reported status '"
        << ToString(result.status) << "': " << result.message << "\n";
  const int exit_code = success ? 0 : 1;
  const FrequencyResult& f = result.frequencies;
  const auto missed = [&](size_t i) { return f.relative_precision[i] > f.tolerance; };
  NetworkFrequencyGradients g;
  if (!wrt.empty()) g = NetworkFrequencyDerivatives(net, result, wrt, model.Seeder());
  const size_t n_modes = result.modes.size();
  if (options.format == "json") {
    Json doc;
    doc["model"] = net.name;
    doc["units"] = UnitsJson(net.units);
    Json list = Json::array();
    for (size_t i = 0; i < n_modes; ++i) {
      const NetworkMode& m = result.modes[i];
      Json mode;
      mode["n"] = i + 1;
      mode["hz"] = m.omega / kTwoPi;
      mode["rad_s"] = m.omega;
      mode["kind"] = ToString(m.kind);
      mode["multiplicity"] = m.multiplicity;
      mode["precision"] = f.relative_precision[i];
      mode["within_tolerance"] = !missed(i);
      mode["energy_share"] = {{"bending-x", m.energy_share[0]},
                              {"bending-y", m.energy_share[1]},
                              {"torsion", m.energy_share[2]},
                              {"axial", m.energy_share[3]}};
      if (!wrt.empty()) {
        Json d = Json::object();
        for (size_t k = 0; k < wrt.size(); ++k) d[wrt[k]] = Number(g.d_omega(i, k) / kTwoPi);
        mode["d_hz"] = d;
        mode["directional"] = static_cast<bool>(g.directional[i]);
      }
      list.push_back(mode);
    }
    doc["modes"] = list;
    doc["status"] = ToString(result.status);
    doc["tolerance"] = f.tolerance;
    if (!success) doc["issue"] = {{"code", ToCode(f.issue)}, {"message", result.message}};
    doc["evaluations"] = result.frequencies.evaluations;
    Json parts = Json::array();
    for (const NetworkPart& part : result.parts) {
      Json nodes = Json::array();
      for (int i : part.nodes) nodes.push_back(net.nodes[i].name);
      parts.push_back({{"nodes", nodes}, {"rigid_body_modes", part.rigid_body_modes}});
    }
    doc["parts"] = parts;
    if (!result.note.empty()) doc["note"] = result.note;
    out << doc.dump(2) << "\n";
    return exit_code;
  }
  // Text and CSV: the topology note goes with the table (text) or to the error stream (CSV,
  // which stays machine-readable); it is information, the exit code stays 0.
  if (options.format == "csv") {
    if (!result.note.empty()) err << "holzer modes: note: " << result.note << "\n";
    out << "n,hz,rad_s,kind,multiplicity,precision,within_tolerance";
    for (const std::string& name : wrt) out << ",d_hz(" << name << ")";
    out << "\n";
    for (size_t i = 0; i < n_modes; ++i) {
      const NetworkMode& m = result.modes[i];
      out << fmt::format("{},{},{},{},{},{:.2e},{}", i + 1, m.omega / kTwoPi, m.omega,
                         ToString(m.kind), m.multiplicity, f.relative_precision[i],
                         missed(i) ? "no" : "yes");
      for (size_t k = 0; k < wrt.size(); ++k) out << "," << g.d_omega(i, k) / kTwoPi;
      out << "\n";
    }
    return exit_code;
  }
  out << fmt::format("model {} ({})\n", net.name, UnitsText(net.units));
  out << fmt::format("{:>4}  {:>17}  {:>17}  {:<10}  {:>12}  {:>10}", "n", "Hz", "rad/s", "kind",
                     "multiplicity", "precision");
  for (const std::string& name : wrt) out << fmt::format("  {:>17}", "d Hz/d " + name);
  out << "\n";
  for (size_t i = 0; i < n_modes; ++i) {
    const NetworkMode& m = result.modes[i];
    out << fmt::format("{:>4}  {:>17.10g}  {:>17.10g}  {:<10}  {:>12}  {:>9.1e}{}", i + 1,
                       m.omega / kTwoPi, m.omega, ToString(m.kind), m.multiplicity,
                       f.relative_precision[i], missed(i) ? "!" : " ");
    for (size_t k = 0; k < wrt.size(); ++k)
      out << fmt::format("  {:>17.9g}", g.d_omega(i, k) / kTwoPi) << (g.directional[i] ? "*" : " ");
    out << "\n";
  }
  if (n_modes == 0) out << "(no natural frequency in the requested range)\n";
  out << fmt::format("precision: relative, reached by each root (tolerance {:.0e}{})\n",
                     f.tolerance,
                     success ? "" : fmt::format("; ! marks a miss, code {}", ToCode(f.issue)));
  if (!wrt.empty())
    out << "d Hz/d p: Hz per unit of p in the file's units. *: a repeated root's directional\n"
           "derivatives (the rates of its branches, ascending), not derivatives of one mode.\n";
  if (!result.note.empty()) out << "note: " << result.note << "\n";
  return exit_code;
}

/// The roots --count, --fmax, --fmin and --tolerance ask for (checked).
FrequencyRequest RootRequest(const ModesOptions& modes) {
  if (modes.fmax_hz != 0.0 && !(modes.fmax_hz > 0.0 && std::isfinite(modes.fmax_hz))) {
    throw std::invalid_argument("--fmax: expected a frequency > 0 in Hz, got " +
                                fmt::format("{}", modes.fmax_hz));
  }
  if (modes.fmin_hz != 0.0 &&
      !(modes.fmin_hz > 0.0 && modes.fmax_hz > modes.fmin_hz && std::isfinite(modes.fmin_hz))) {
    throw std::invalid_argument("--fmin: expected 0 < fmin < fmax (Hz, with --fmax), got " +
                                fmt::format("{}", modes.fmin_hz));
  }
  CheckRootTolerance(modes.tolerance, "--tolerance");
  FrequencyRequest request;
  request.tolerance = modes.tolerance;
  if (modes.fmax_hz > 0.0) {
    request.max_omega = kTwoPi * modes.fmax_hz;
    request.min_omega = kTwoPi * modes.fmin_hz;
  } else {
    request.count = modes.count > 0 ? modes.count : kDefaultCount;
  }
  return request;
}

int RunModes(const ModelOptions& options, const ModesOptions& modes, std::ostream& out,
             std::ostream& err) {
  return RunNetworkModes(options, modes, RootRequest(modes), out, err);
}

// --- holzer sensitivity ----------------------------------------------------------------------

struct SensitivityCommandOptions {
  double sigma = 0.01;
  double fd_step = 1e-5;
  int fd_sample = 0;
  bool no_fd = false;
  std::string output;
  std::string test;
  std::string compare;
  std::vector<std::string> shape_at;
  std::vector<std::string> static_loads, deflections;
  std::vector<std::string> frf;
  double zeta = 0.01;
};

/// "PLACE.DOF" of --frf: a node or MEMBER@S and a DOF (ux .. rz) as a point on a member (a
/// node: the end of a member attached there without an end offset) and the DOF's index.
std::pair<NetworkMemberPoint, int> ParseChannelEnd(const Network<double>& net,
                                                   const std::string& text) {
  const size_t dot = text.rfind('.');
  const int dof = dot == std::string::npos ? -1 : NodeDofIndex(text.substr(dot + 1));
  if (dof < 0)
    throw std::invalid_argument("--frf " + text +
                                ": expected NODE.DOF or MEMBER@S.DOF with DOF one of ux, uy, uz, "
                                "rx, ry, rz");
  const NetworkPlace place = ParseNetworkPlace(net, text.substr(0, dot), "--frf");
  if (place.point.tail >= 0)
    throw std::invalid_argument("--frf " + text + ": expected a node or a point on a member");
  if (place.point.member >= 0) return {place.point, dof};
  try {
    return {NodeMemberPoint(net, place.node), dof};
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("--frf " + text + ": " + e.what());
  }
}

/// holzer sensitivity: the report of studies/sensitivity_report.hpp on a model file of either
/// kind; --wrt takes glob patterns (every parameter without it).
int RunSensitivity(const ModelOptions& options, const ModesOptions& modes,
                   const SensitivityCommandOptions& command, std::ostream& out, std::ostream& err) {
  if (!(command.sigma > 0.0 && std::isfinite(command.sigma)))
    throw std::invalid_argument("--sigma: expected a relative standard deviation > 0, got " +
                                fmt::format("{}", command.sigma));
  if (!(command.fd_step > 0.0 && command.fd_step <= 1e-2))
    throw std::invalid_argument("--fd-step: expected a relative step in (0, 1e-2], got " +
                                fmt::format("{}", command.fd_step));
  const LoadedModel model = LoadAnyModel(options);
  SensitivityReportOptions report_options;
  report_options.request = RootRequest(modes);
  for (const std::string& w : modes.wrt) report_options.wrt.push_back(Trim(w));
  report_options.sensitivity.sigma = command.sigma;
  report_options.sensitivity.fd_step = command.fd_step;
  report_options.sensitivity.finite_differences = !command.no_fd;
  report_options.sensitivity.fd_sample = command.fd_sample;
  report_options.source = options.model_path;
  const Network<double> net = model.network();
  for (const std::string& text : command.shape_at) {
    const NetworkPlace place = ParseNetworkPlace(net, text, "--shape-at");
    if (place.point.member < 0)
      throw std::invalid_argument("--shape-at " + text +
                                  ": expected a point on a member, MEMBER@S (S from its end a)");
    report_options.sensitivity.shape_points.push_back(place.point);
    report_options.shape_labels.push_back(Trim(text));
  }
  for (const std::string& text : command.static_loads) {
    const auto [place, force] = ParsePlaceVector(net, text, "--static-force");
    if (place.node < 0)
      throw std::invalid_argument("--static-force " + text +
                                  ": expected a node NODE=FX,FY,FZ (global axes)");
    NodeLoad load;
    load.node = place.node;
    load.load.head<3>() = force;
    report_options.static_loads.push_back(load);
  }
  for (const std::string& raw : command.deflections) {
    const std::string text = Trim(raw);
    const size_t dot = text.rfind('.');
    const int node = dot == std::string::npos ? -1 : net.FindNode(text.substr(0, dot));
    const int dof = dot == std::string::npos ? -1 : NodeDofIndex(text.substr(dot + 1));
    if (node < 0 || dof < 0)
      throw std::invalid_argument("--deflection " + text +
                                  ": expected NODE.DOF, a node of the model and DOF one of ux, "
                                  "uy, uz, rx, ry, rz");
    report_options.deflections.push_back({node, dof});
    report_options.deflection_labels.push_back(text);
  }
  if (!(command.zeta > 0.0 && command.zeta < 0.5))
    throw std::invalid_argument("--zeta: expected a modal damping ratio in (0, 0.5), got " +
                                fmt::format("{}", command.zeta));
  report_options.transfer_zeta = command.zeta;
  for (const std::string& raw : command.frf) {
    const std::string text = Trim(raw);
    const size_t comma = text.find(',');
    if (comma == std::string::npos)
      throw std::invalid_argument("--frf " + text +
                                  ": expected IN,OUT (each NODE.DOF or "
                                  "MEMBER@S.DOF)");
    TransferChannel channel;
    const auto point_of = [&](const std::string& end, int* point, int* dof) {
      const auto [at, d] = ParseChannelEnd(net, Trim(end));
      *dof = d;
      std::vector<NetworkMemberPoint>& points = report_options.sensitivity.shape_points;
      const std::string label = Trim(end).substr(0, Trim(end).rfind('.'));
      for (size_t k = 0; k < points.size(); ++k)
        if (points[k].member == at.member && points[k].s == at.s) {
          *point = static_cast<int>(k);
          return;
        }
      *point = static_cast<int>(points.size());
      points.push_back(at);
      report_options.shape_labels.push_back(label);
    };
    point_of(text.substr(0, comma), &channel.input, &channel.input_dof);
    point_of(text.substr(comma + 1), &channel.output, &channel.output_dof);
    report_options.transfers.push_back(channel);
    report_options.transfer_labels.push_back(Trim(text.substr(0, comma)) + " -> " +
                                             Trim(text.substr(comma + 1)));
  }
  if (!report_options.deflections.empty() && report_options.static_loads.empty())
    throw std::invalid_argument("--deflection: expected at least one --static-force");
  try {
    MatchParameters(model.ParameterNames(), report_options.wrt);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("--wrt: ") + e.what());
  }
  // The two other files, read once; their own errors name line and column, prefixed by the
  // option that read them.
  const auto read = [](const std::string& option, const std::string& path, auto load) {
    try {
      return load(path);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(option + " " + path + ": " + e.what());
    }
  };
  if (!command.compare.empty())
    report_options.compare = read("--compare", command.compare, [](const std::string& p) {
      return LoadAnyModelFile(p).network();
    });
  if (!command.test.empty()) report_options.test = read("--test", command.test, ReadMeasuredModes);
  SensitivityReport report;
  try {
    report = BuildSensitivityReport(model, report_options);
  } catch (const std::invalid_argument& e) {
    // Left to be wrong: a sensor on a node the model does not have, a second model without
    // a common node.
    if (command.test.empty() && command.compare.empty()) throw;
    throw std::invalid_argument(
        std::string(command.test.empty() ? "--compare: " : "--test / --compare: ") + e.what());
  }
  const bool success = report.s.modes.status == ComputationStatus::kSuccess;
  if (!success)
    err << "holzer sensitivity: the modes of " << report.model << " reported status '"
        << ToString(report.s.modes.status) << "': " << report.s.modes.message << "\n";
  if (!command.output.empty()) {
    try {
      WriteSensitivityFiles(report, command.output);
    } catch (const std::exception& e) {
      throw std::invalid_argument(std::string("--output: ") + e.what());
    }
    out << fmt::format(
        "written: {0}/report.html, report.json, report.csv, network.vtk, mode_NN.vtk\n",
        command.output);
  } else if (options.format == "json") {
    WriteSensitivityJson(report, out);
  } else if (options.format == "csv") {
    WriteSensitivityCsv(report, out);
  } else if (options.format == "html") {
    WriteSensitivityHtml(report, out);
  }
  if (options.format == "table" || !command.output.empty()) WriteSensitivityTable(report, out);
  return success ? 0 : 1;
}

// --- holzer roots ----------------------------------------------------------------------------

struct RootsOptions {
  std::string region;  ///< SIGMA_MIN,SIGMA_MAX,OMEGA_MAX (rad/s)
  double fmax_hz = 0.0;
  double exclusion = 0.01;  ///< DampedRegion::exclusion
  std::vector<std::string> wrt;
};

/// holzer roots: every complex root of a (damped) model in a region of the s-plane
/// (core/network/damped_network.hpp), with ds/dp and the damping ratio's derivative for the
/// parameters matching --wrt.
// --- holzer frf ------------------------------------------------------------------------------

/// The network's parameters matching the --wrt glob patterns (none without patterns).
std::vector<std::string> WrtParameters(const Network<double>& net,
                                       const std::vector<std::string>& wrt) {
  if (wrt.empty()) return {};
  std::vector<std::string> patterns;
  for (const std::string& w : wrt) patterns.push_back(Trim(w));
  try {
    return MatchParameters(net.ParameterNames(), patterns);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("--wrt: ") + e.what());
  }
}

struct FrfOptions {
  std::string from, to;
  double fmin_hz = 0.0, fmax_hz = 0.0;
  int points = 200;
  bool open_loop = false;
  std::vector<std::string> wrt;
};

/// holzer frf: the transfer function from an actuator to a sensor over a logarithmic band
/// (core/network/network_transfer.hpp), the loop closed or open, with dG/dp for --wrt.
int RunFrf(const ModelOptions& options, const FrfOptions& frf, std::ostream& out,
           std::ostream& err) {
  const LoadedModel model = LoadAnyModel(options);
  const Network<double> net = model.network();
  const auto index = [](const auto& list, const std::string& name, const char* option,
                        const char* what) -> int {
    std::string names;
    for (size_t i = 0; i < list.size(); ++i) {
      if (list[i].name == name) return static_cast<int>(i);
      names += (i ? ", " : "") + list[i].name;
    }
    throw std::invalid_argument(std::string(option) + ": expected one of the model's " + what +
                                " (" + (names.empty() ? std::string("none") : names) + "), got '" +
                                name + "'");
  };
  const int a = index(net.actuators, frf.from, "--from", "actuators");
  const int s = index(net.sensors, frf.to, "--to", "sensors");
  if (!(frf.fmax_hz > 0.0) || !std::isfinite(frf.fmax_hz))
    throw std::invalid_argument("--fmax: expected a frequency > 0 (Hz)");
  const double fmin = frf.fmin_hz > 0.0 ? frf.fmin_hz : frf.fmax_hz / 100.0;
  if (!(frf.fmin_hz >= 0.0) || !std::isfinite(fmin) || !(fmin < frf.fmax_hz))
    throw std::invalid_argument("--fmin: expected 0 < FMIN < FMAX (Hz), got " +
                                std::to_string(frf.fmin_hz));
  if (frf.points < 2 || frf.points > 100000)
    throw std::invalid_argument("--points: expected 2 to 100000, got " +
                                std::to_string(frf.points));
  const std::vector<std::string> names = WrtParameters(net, frf.wrt);
  std::vector<double> hz(static_cast<size_t>(frf.points)), omega(hz.size());
  for (int i = 0; i < frf.points; ++i) {
    hz[i] = fmin * std::pow(frf.fmax_hz / fmin, static_cast<double>(i) / (frf.points - 1));
    omega[i] = 2.0 * M_PI * hz[i];
  }
  const NetworkTransfer t = NetworkTransferFunction(net, a, s, omega, frf.open_loop, names);
  if (t.status != ComputationStatus::kSuccess) err << "holzer frf: " << t.message << "\n";
  const char* loop = frf.open_loop || net.controllers.empty() ? "open" : "closed";
  const auto phase = [](Complex g) { return std::arg(g) * 180.0 / M_PI; };
  if (options.format == "json") {
    Json doc;
    doc["model"] = model.name();
    doc["status"] = ToString(t.status);
    if (t.status != ComputationStatus::kSuccess) doc["message"] = t.message;
    doc["from"] = frf.from, doc["to"] = frf.to, doc["loop"] = loop;
    Json points = Json::array();
    for (size_t i = 0; i < hz.size(); ++i) {
      const Complex g = t.value(static_cast<Eigen::Index>(i));
      Json p = {{"hz", hz[i]},
                {"re", Number(g.real())},
                {"im", Number(g.imag())},
                {"abs", Number(std::abs(g))},
                {"phase_deg", Number(phase(g))}};
      if (!names.empty()) {
        Json re = Json::object(), im = Json::object();
        for (size_t j = 0; j < names.size(); ++j) {
          const Complex d =
              t.derivatives(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
          re[names[j]] = Number(d.real()), im[names[j]] = Number(d.imag());
        }
        p["d_re"] = re, p["d_im"] = im;
      }
      points.push_back(p);
    }
    doc["points"] = points;
    out << doc.dump(2) << "\n";
  } else if (options.format == "csv") {
    out << "hz,re,im,abs,phase_deg";
    for (const std::string& n : names) out << ",d_re:" << n << ",d_im:" << n;
    out << "\n";
    for (size_t i = 0; i < hz.size(); ++i) {
      const Complex g = t.value(static_cast<Eigen::Index>(i));
      out << fmt::format("{:.12g},{:.17g},{:.17g},{:.17g},{:.12g}", hz[i], g.real(), g.imag(),
                         std::abs(g), phase(g));
      for (size_t j = 0; j < names.size(); ++j) {
        const Complex d = t.derivatives(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
        out << fmt::format(",{:.12g},{:.12g}", d.real(), d.imag());
      }
      out << "\n";
    }
  } else {
    out << fmt::format(
        "model {}: transfer function {} -> {}, loop {}, {} points {:.6g} .. {:.6g} Hz\n",
        model.name(), frf.from, frf.to, loop, frf.points, fmin, frf.fmax_hz);
    out << fmt::format("{:>14}  {:>14}  {:>10}  {:>14}  {:>14}\n", "Hz", "|G|", "phase deg", "Re G",
                       "Im G");
    for (size_t i = 0; i < hz.size(); ++i) {
      const Complex g = t.value(static_cast<Eigen::Index>(i));
      out << fmt::format("{:>14.8g}  {:>14.8g}  {:>10.4f}  {:>14.8g}  {:>14.8g}\n", hz[i],
                         std::abs(g), phase(g), g.real(), g.imag());
    }
  }
  return t.status == ComputationStatus::kSuccess ? 0 : 1;
}

int RunRoots(const ModelOptions& options, const RootsOptions& roots, std::ostream& out,
             std::ostream& err) {
  const LoadedModel model = LoadAnyModel(options);
  const Network<double> net = model.network();
  DampedRegion region;
  if (!roots.region.empty()) {
    const std::string expected = "--region: expected SIGMA_MIN,SIGMA_MAX,OMEGA_MAX (rad/s)";
    const Eigen::Vector3d v = ParseComponents(roots.region, roots.region, "--region", expected);
    if (!(v[0] < v[1]) || !(v[2] > 0.0) || !v.allFinite())
      throw std::invalid_argument(
          expected + " with SIGMA_MIN < SIGMA_MAX and OMEGA_MAX > 0, got '" + roots.region + "'");
    region = {v[0], v[1], v[2]};
  } else if (roots.fmax_hz > 0.0 && std::isfinite(roots.fmax_hz)) {
    region = DefaultDampedRegion(2.0 * M_PI * roots.fmax_hz);
  } else {
    throw std::invalid_argument(
        "roots: expected --fmax HZ (> 0) or --region SIGMA_MIN,SIGMA_MAX,"
        "OMEGA_MAX");
  }
  if (!(roots.exclusion > 0.0 && roots.exclusion < 0.5))
    throw std::invalid_argument("--exclude: expected a fraction 0 < F < 0.5 of |s_a|, got " +
                                std::to_string(roots.exclusion));
  region.exclusion = roots.exclusion;
  const std::vector<std::string> names = WrtParameters(net, roots.wrt);
  const DampedRoots r = DampedNetworkRoots(net, region);
  const Eigen::MatrixXcd d =
      names.empty() ? Eigen::MatrixXcd(r.roots.size(), 0) : DampedRootDerivatives(net, r, names);
  // d zeta = -(d Re |s| - Re d|s|) / |s|^2 with d|s| = (Re dRe + Im dIm) / |s|.
  // A repeated root's derivatives: per parameter the rates of the branches it splits off.
  std::vector<Eigen::MatrixXcd> branches(r.roots.size());
  for (size_t i = 0; i < r.roots.size() && !names.empty(); ++i)
    if (r.roots[i].multiplicity > 1 && !r.roots[i].defective)
      branches[i] = DampedRepeatedRootDerivatives(net, r, i, names);
  const auto d_zeta = [&](size_t i, size_t j) { return DampingRatioRate(r.roots[i].s, d(i, j)); };
  const bool success = r.status == ComputationStatus::kSuccess;
  if (!success) err << "holzer roots: " << r.message << "\n";
  const auto kind = [](const DampedRoot& q) { return q.kind.empty() ? std::string("-") : q.kind; };
  if (options.format == "json") {
    Json doc;
    doc["model"] = model.name();
    doc["status"] = ToString(r.status);
    if (!success) doc["message"] = r.message;
    doc["region"] = {{"sigma_min", r.region.sigma_min},
                     {"sigma_max", r.region.sigma_max},
                     {"omega_max", r.region.omega_max},
                     {"count", r.count},
                     {"found", r.found}};
    doc["unstable"] = r.unstable;
    doc["marginal"] = r.marginal;
    doc["excluded"] = studies::ExclusionsJson<Json>(r.excluded);
    doc["notes"] = r.notes;
    Json list = Json::array();
    for (size_t i = 0; i < r.roots.size(); ++i) {
      const DampedRoot& q = r.roots[i];
      Json item = {{"n", i + 1},
                   {"re", q.s.real()},
                   {"im", q.s.imag()},
                   {"hz", q.hz},
                   {"abs", std::abs(q.s)},
                   {"zeta", q.zeta},
                   {"multiplicity", q.multiplicity},
                   {"kind", kind(q)},
                   {"defective", q.defective},
                   {"precision", q.precision},
                   {"mac_undamped", Number(q.mac_undamped)}};
      // The mode (largest component 1): per node its six complex components as [re, im].
      Json shape = Json::object();
      for (Eigen::Index n = 0; n < q.node_displacements.rows(); ++n) {
        Json row = Json::array();
        for (int k = 0; k < 6; ++k)
          row.push_back({q.node_displacements(n, k).real(), q.node_displacements(n, k).imag()});
        shape[net.nodes[static_cast<size_t>(n)].name] = row;
      }
      item["shape"] = shape;
      if (!names.empty()) {
        Json dre = Json::object(), dim = Json::object(), dz = Json::object();
        for (size_t j = 0; j < names.size(); ++j) {
          dre[names[j]] = Number(d(i, j).real());
          dim[names[j]] = Number(d(i, j).imag());
          dz[names[j]] = Number(d_zeta(i, j));
        }
        item["d_re"] = dre, item["d_im"] = dim, item["d_zeta"] = dz;
        if (branches[i].size() > 0) {
          // Directional derivatives: the branches' rates, by increasing Im.
          Json bre = Json::object(), bim = Json::object(), bz = Json::object();
          for (size_t j = 0; j < names.size(); ++j) {
            Json a = Json::array(), b = Json::array(), c = Json::array();
            for (Eigen::Index k = 0; k < branches[i].rows(); ++k) {
              const Complex mu = branches[i](k, static_cast<Eigen::Index>(j));
              a.push_back(Number(mu.real())), b.push_back(Number(mu.imag()));
              c.push_back(Number(DampingRatioRate(q.s, mu)));
            }
            bre[names[j]] = a, bim[names[j]] = b, bz[names[j]] = c;
          }
          item["d_re_branches"] = bre, item["d_im_branches"] = bim, item["d_zeta_branches"] = bz;
        }
      }
      list.push_back(item);
    }
    doc["roots"] = list;
    out << doc.dump(2) << "\n";
  } else if (options.format == "csv") {
    out << "n,re,im,hz,zeta,multiplicity,kind,defective,precision";
    for (const std::string& n : names) out << ",d_re:" << n << ",d_im:" << n << ",d_zeta:" << n;
    out << "\n";
    for (size_t i = 0; i < r.roots.size(); ++i) {
      const DampedRoot& q = r.roots[i];
      out << fmt::format("{},{:.17g},{:.17g},{:.17g},{:.17g},{},{},{},{:.3g}", i + 1, q.s.real(),
                         q.s.imag(), q.hz, q.zeta, q.multiplicity, kind(q),
                         q.defective ? "yes" : "no", q.precision);
      for (size_t j = 0; j < names.size(); ++j)
        out << fmt::format(",{:.12g},{:.12g},{:.12g}", d(i, j).real(), d(i, j).imag(),
                           d_zeta(i, j));
      out << "\n";
    }
  } else {
    out << fmt::format(
        "model {}: roots in sigma [{:.6g}, {:.6g}] x |omega| <= {:.6g} rad/s: count {} (both "
        "half-planes), found {}\n",
        model.name(), r.region.sigma_min, r.region.sigma_max, r.region.omega_max, r.count, r.found);
    if (r.unstable > 0)
      out << fmt::format("  UNSTABLE: {} root{} with Re s > 0\n", r.unstable,
                         r.unstable == 1 ? "" : "s");
    else if (!net.controllers.empty())
      out << fmt::format("  stable in the region: no root with Re s > 0 below omega_max{}\n",
                         r.marginal > 0 ? fmt::format(" ({} on the imaginary axis within their "
                                                      "precision: undamped)",
                                                      r.marginal)
                                        : "");
    for (const std::string& note : r.notes) out << "  " << note << "\n";
    for (const DampedExclusion& e : r.excluded)
      out << fmt::format(
          "  left out: the square |Re, Im (s - s_a)| <= {:.3g} around s_a = {:.6g}{:+.6g}i and "
          "its conjugate, the root of the {} (roots accumulate there); {} root{} found within 4 "
          "half-widths of it\n",
          e.half_width, e.center.real(), e.center.imag(), e.what, e.roots_near,
          e.roots_near == 1 ? "" : "s");
    out << fmt::format("{:>4}  {:>16}  {:>16}  {:>12}  {:>10}  {:>4}  {:<10}  {}\n", "n", "Re s",
                       "Im s (rad/s)", "Hz", "zeta", "mult", "kind", "precision");
    for (size_t i = 0; i < r.roots.size(); ++i) {
      const DampedRoot& q = r.roots[i];
      out << fmt::format(
          "{:>4}  {:>16.10g}  {:>16.10g}  {:>12.8g}  {:>10.6g}  {:>4}  {:<10}  {:.1e}{}\n", i + 1,
          q.s.real(), q.s.imag(), q.hz, q.zeta, q.multiplicity, kind(q), q.precision,
          q.defective ? "  defective: no derivative" : "");
      for (size_t j = 0; j < names.size() && !q.defective; ++j) {
        if (branches[i].size() == 0) {
          // A rate below rounding in elasticity units (|p ds/dp| < 1e-12 |s|: a parameter
          // that does not reach this mode) is printed as 0 (JSON and CSV keep the numbers).
          const double p = std::abs(net.Parameter(names[j]));
          const bool none = std::abs(d(i, j)) * (p > 0.0 ? p : 1.0) < 1e-12 * std::abs(q.s);
          out << fmt::format("        d/d {}: Re {:.8g}, Im {:.8g}, zeta {:.8g}\n", names[j],
                             none ? 0.0 : d(i, j).real(), none ? 0.0 : d(i, j).imag(),
                             none ? 0.0 : d_zeta(i, j));
          continue;
        }
        out << fmt::format("        d/d {} (branches):", names[j]);
        for (Eigen::Index k = 0; k < branches[i].rows(); ++k) {
          const Complex mu = branches[i](k, static_cast<Eigen::Index>(j));
          out << fmt::format(" Re {:.8g}, Im {:.8g}, zeta {:.8g};", mu.real(), mu.imag(),
                             DampingRatioRate(q.s, mu));
        }
        out << "\n";
      }
    }
  }
  return success ? 0 : 1;
}

constexpr const char* kExitStatus =
    "Exit status: 0 success, 2 bad input (command line, model file, parameter name or value),\n"
    "1 the computation reported a non-success status.\n";

int Run(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CLI::App app{
      "holzer: exact natural frequencies of distributed-parameter structures, with\n"
      "exact derivatives with respect to every named parameter of a model file."};
  app.name("holzer");
  app.require_subcommand(1);
  app.footer(kExitStatus);

  ModelOptions modes_model;
  ModesOptions modes;
  CLI::App* modes_command = app.add_subcommand(
      "modes",
      "Natural frequencies in Hz (rad/s beside them), ascending, each repeated root\n"
      "listed once per multiplicity, optionally with d Hz / d parameter.");
  AddModelOptions(*modes_command, modes_model);
  CLI::Option* count =
      modes_command
          ->add_option("--count", modes.count, "the first N natural frequencies (default 10)")
          ->check(CLI::Range(1, kMaxCount));
  modes_command->add_option("--fmax", modes.fmax_hz, "all natural frequencies below HZ")
      ->excludes(count);
  modes_command->add_option("--fmin", modes.fmin_hz,
                            "with --fmax: only those above HZ (a window; a network with "
                            "appendages needs windows on one side of each absorber frequency)");
  modes_command->add_option("--tolerance", modes.tolerance,
                            "relative precision every root must reach (default 1e-10); roots "
                            "that miss it are printed with their precision, marked, exit 1");
  modes_command
      ->add_option("--wrt", modes.wrt,
                   "derivatives d Hz / d p for the parameters NAME.PROPERTY[,NAME.PROPERTY...] "
                   "(see 'holzer params MODEL'); repeatable")
      ->delimiter(',')
      ->allow_extra_args(false);
  modes_command->footer(
      "Example: holzer modes studies/models/cantilever.yaml --count 5 --wrt beam.EI,beam.m\n" +
      std::string(kExitStatus));

  ModelOptions roots_model;
  RootsOptions roots;
  CLI::App* roots_command = app.add_subcommand(
      "roots",
      "Complex roots s = sigma + i omega of a damped model in a region of the s-plane, every\n"
      "one certified by the argument principle (damping ratio, multiplicity, defective roots),\n"
      "optionally with ds/dp and d zeta/dp.");
  AddModelOptions(*roots_command, roots_model);
  CLI::Option* roots_fmax = roots_command->add_option(
      "--fmax", roots.fmax_hz,
      "roots with |Im s| below 2 pi HZ, in the default region sigma in [-2 pi HZ, 2 pi HZ / 20]");
  roots_command
      ->add_option("--region", roots.region,
                   "SIGMA_MIN,SIGMA_MAX,OMEGA_MAX (rad/s): the rectangle sigma_min <= Re s <= "
                   "sigma_max, |Im s| <= omega_max")
      ->excludes(roots_fmax);
  roots_command->add_option(
      "--exclude", roots.exclusion,
      "half-width of the squares left out around appendage absorbers' roots s_a, where roots "
      "accumulate, as a fraction of |s_a| (default 0.01)");
  roots_command
      ->add_option("--wrt", roots.wrt,
                   "derivatives for the parameters matching these glob patterns (e.g. "
                   "'beam*.c*,strut.c'); repeatable")
      ->delimiter(',')
      ->allow_extra_args(false);
  roots_command->footer(
      "Example: holzer roots studies/models/cantilever_damped.yaml --fmax 30 --wrt 'beam.c*'\n" +
      std::string(kExitStatus));

  ModelOptions frf_model;
  FrfOptions frf;
  CLI::App* frf_command = app.add_subcommand(
      "frf",
      "Transfer function G(i omega) from an actuator to a sensor of a network file (force or\n"
      "torque to displacement, velocity or acceleration), every member exact with its damping,\n"
      "the loop of its controllers closed (or --open-loop), optionally with dG/dp.");
  AddModelOptions(*frf_command, frf_model);
  frf_command->add_option("--from", frf.from, "the actuator (its name)")->required();
  frf_command->add_option("--to", frf.to, "the sensor (its name)")->required();
  frf_command->add_option("--fmax", frf.fmax_hz, "highest frequency (Hz)")->required();
  frf_command->add_option("--fmin", frf.fmin_hz, "lowest frequency (Hz; default FMAX / 100)");
  frf_command->add_option("--points", frf.points, "logarithmically spaced points (default 200)");
  frf_command->add_flag("--open-loop", frf.open_loop, "without the controllers");
  frf_command
      ->add_option("--wrt", frf.wrt,
                   "derivatives for the parameters matching these glob patterns; repeatable")
      ->delimiter(',')
      ->allow_extra_args(false);
  frf_command->footer(
      "Example: holzer frf loop.yaml --from push --to rate --fmax 50 --format csv\n" +
      std::string(kExitStatus));

  ModelOptions response_model;
  ResponseOptions response;
  CLI::App* response_command = app.add_subcommand(
      "response",
      "Static (default) or harmonic response to point forces, moments and uniform\n"
      "distributed loads: w, theta, M, V and foundation pressure at chosen points (on members\n"
      "or tails); above a tail's cut-off sqrt(k / m) as amplitude and phase. A network file\n"
      "takes forces and moments at nodes or members' points (--force NODE=FX,FY,FZ or\n"
      "MEMBER@S=FX,FY,FZ, --moment likewise, --q MEMBER=QX,QY,QZ per length; global axes, S\n"
      "from the member's end a) and reports the six displacements at each --at NODE or\n"
      "MEMBER@S, with the stress resultants at member points.");
  AddModelOptions(*response_command, response_model);
  response_command
      ->add_option("--force", response.forces,
                   "force MEMBER@X=F (or TAIL@S=F) in the +w direction; repeatable")
      ->allow_extra_args(false);
  response_command
      ->add_option("--moment", response.moments, "moment MEMBER@X=C (or TAIL@S=C); repeatable")
      ->allow_extra_args(false);
  response_command
      ->add_option("--q", response.distributed, "uniform load MEMBER=Q per length; repeatable")
      ->allow_extra_args(false);
  response_command
      ->add_option("--at", response.at,
                   "output point MEMBER@X, or TAIL@S at distance S >= 0 from a tail's node; "
                   "repeatable")
      ->allow_extra_args(false);
  response_command->add_option("--omega", response.omega, "harmonic frequency in rad/s (0: static)")
      ->check(CLI::Validator(CheckFrequency, "RAD_S >= 0"));
  response_command->footer(
      "Example: holzer response studies/models/cantilever.yaml --force beam@1=-1 --at beam@1\n"
      "         holzer response studies/models/minimast.yaml --force bay18=1,0,0 --at bay18 \\\n"
      "           --omega 3\n" +
      std::string(kExitStatus));

  ModelOptions influence_model;
  InfluenceOptions influence;
  CLI::App* influence_command = app.add_subcommand(
      "influence",
      "Influence line: w, theta, M or V at one point for a unit force (+w) moved along\n"
      "members (static, or harmonic at --omega).");
  AddModelOptions(*influence_command, influence_model);
  influence_command->add_option("--at", influence.at, "the point MEMBER@X (network: or TAIL@S)")
      ->required();
  influence_command
      ->add_option("--quantity", influence.quantity,
                   "w, theta, M or V at the point (network: ux..rz, Fx..Mz)")
      ->capture_default_str();
  influence_command->add_option("--direction", influence.direction,
                                "network files: the unit force's direction X,Y,Z (global)");
  influence_command
      ->add_option("--along", influence.along,
                   "members the unit force moves along (default all); repeatable")
      ->allow_extra_args(false);
  influence_command
      ->add_option("--points", influence.points, "intervals per member (positions: N + 1)")
      ->check(CLI::Range(1, kMaxCount))
      ->capture_default_str();
  influence_command
      ->add_option("--omega", influence.omega, "harmonic frequency in rad/s (0: static)")
      ->check(CLI::Validator(CheckFrequency, "RAD_S >= 0"));
  influence_command->footer(
      "Example: holzer influence studies/models/cantilever.yaml --at beam@0.5 --quantity M\n" +
      std::string(kExitStatus));

  ModelOptions params_model;
  CLI::App* params_command =
      app.add_subcommand("params", "Every parameter NAME.PROPERTY of the model with its value.");
  AddModelOptions(*params_command, params_model);
  params_command->footer(kExitStatus);

  ModelOptions sensitivity_model;
  ModesOptions sensitivity_roots;
  SensitivityCommandOptions sensitivity;
  CLI::App* sensitivity_command = app.add_subcommand(
      "sensitivity",
      "Sensitivity report of the natural frequencies: exact derivatives, elasticities\n"
      "(p / f) df/dp ranked per mode, a finite difference of re-solved frequencies beside\n"
      "each, the MAC of the modes, mode-shape drawings and the Fisher information of a\n"
      "frequency test (HTML with inline SVG, JSON, CSV).");
  AddModelOptions(*sensitivity_command, sensitivity_model, {"table", "json", "csv", "html"});
  CLI::Option* sensitivity_count = sensitivity_command
                                       ->add_option("--count", sensitivity_roots.count,
                                                    "the first N natural frequencies (default 10)")
                                       ->check(CLI::Range(1, kMaxCount));
  sensitivity_command
      ->add_option("--fmax", sensitivity_roots.fmax_hz, "all natural frequencies below HZ")
      ->excludes(sensitivity_count);
  sensitivity_command->add_option("--tolerance", sensitivity_roots.tolerance,
                                  "relative precision every root must reach (default 1e-10)");
  sensitivity_command
      ->add_option("--wrt", sensitivity_roots.wrt,
                   "parameters by glob patterns, e.g. 'beam*.EI*,tip.*' (default: every "
                   "parameter; see 'holzer params MODEL'); repeatable")
      ->delimiter(',')
      ->allow_extra_args(false);
  sensitivity_command->add_option(
      "--sigma", sensitivity.sigma,
      "frequency measurement standard deviation, relative (default 0.01, seed 001's 1 %)");
  sensitivity_command->add_option(
      "--fd-step", sensitivity.fd_step,
      "relative step of the five-point finite-difference check (default 1e-5)");
  sensitivity_command
      ->add_option("--fd-sample", sensitivity.fd_sample,
                   "difference only the N parameters with the largest elasticities (default: all)")
      ->check(CLI::Range(1, kMaxCount));
  sensitivity_command->add_flag("--no-fd", sensitivity.no_fd,
                                "no finite-difference check (exact derivatives only)");
  sensitivity_command->add_option(
      "--test", sensitivity.test,
      "measured modes to correlate with the model's (MAC pairs, frequency errors, COMAC, "
      "cross-orthogonality): a CSV hz,NODE.DOF,... one row per mode "
      "(core/io/measured_modes.hpp), or a Universal File: shapes (dataset 55) or FRFs (58, "
      "modes by peak picking), test nodes matched by coordinates (15 / 2411) or by name "
      "(core/io/universal_file.hpp)");
  sensitivity_command
      ->add_option("--shape-at", sensitivity.shape_at,
                   "MEMBER@S: the modes' six displacements there, with their sensitivities; "
                   "repeatable")
      ->allow_extra_args(false);
  sensitivity_command
      ->add_option("--static-force", sensitivity.static_loads,
                   "NODE=FX,FY,FZ: a static load (global axes) for --deflection; repeatable")
      ->allow_extra_args(false);
  sensitivity_command
      ->add_option("--deflection", sensitivity.deflections,
                   "NODE.DOF: a static deflection under the --static-force loads, with its "
                   "sensitivities; repeatable")
      ->allow_extra_args(false);
  sensitivity_command
      ->add_option("--frf", sensitivity.frf,
                   "IN,OUT (each NODE.DOF or MEMBER@S.DOF): the receptance from a force or "
                   "moment at IN to OUT: its peaks per mode (residues, single-mode peaks at "
                   "--zeta, the driving point's generalised mass) with their sensitivities; "
                   "repeatable")
      ->allow_extra_args(false);
  sensitivity_command->add_option("--zeta", sensitivity.zeta,
                                  "modal damping ratio of the --frf peak estimates (default 0.01)");
  sensitivity_command->add_option(
      "--compare", sensitivity.compare,
      "a second model file (e.g. after estimation): the MAC of the modes against its modes");
  sensitivity_command->add_option(
      "--output", sensitivity.output,
      "directory: write report.html, report.json and report.csv there (and a summary here)");
  sensitivity_command->footer(
      "Example: holzer sensitivity studies/models/minimast.yaml --fmax 100 --output report\n"
      "         holzer sensitivity studies/models/cantilever.yaml --wrt 'beam.*' --format csv\n" +
      std::string(kExitStatus));

  EstimateOptions estimate;
  CLI::App* estimate_command = app.add_subcommand(
      "estimate",
      "Bayesian updating of a network model from measured frequencies and static\n"
      "displacements (estimation file: optim/estimation_file.hpp).");
  estimate_command
      ->add_option("ESTIMATION", estimate.path,
                   "estimation file (YAML: model, unknowns with priors, measurements)")
      ->required();
  estimate_command->add_option("--solver", estimate.solver, "lm, ipopt or nlopt (SLSQP)")
      ->check(CLI::IsMember({"lm", "ipopt", "nlopt"}))
      ->capture_default_str();
  estimate_command
      ->add_option("--starts", estimate.starts,
                   "multistart: Levenberg-Marquardt also from N Latin-hypercube points inside "
                   "the bounds (every unknown needs finite bounds)")
      ->check(CLI::Range(1, 1000));
  estimate_command->add_option("--format", estimate.format, "output format")
      ->check(CLI::IsMember({"table", "json"}))
      ->capture_default_str();
  estimate_command->footer("Example: holzer estimate studies/models/minimast_estimation.yaml\n" +
                           std::string(kExitStatus));

  std::vector<const char*> args(argv, argv + argc);
  if (args.empty()) args.push_back("holzer");
  const std::set<std::string> subcommands = {"modes",     "roots",    "params",      "response",
                                             "influence", "estimate", "sensitivity", "frf"};
  if (args.size() > 1 && args[1][0] != '-' && !subcommands.count(args[1])) {
    err << "holzer: expected a subcommand (modes, roots, frf, response, influence, params, "
           "estimate, sensitivity), got '"
        << args[1] << "'\nRun 'holzer --help' for the subcommands.\n";
    return 2;
  }
  try {
    app.parse(static_cast<int>(args.size()), args.data());
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e, out, err);
    return code == 0 ? 0 : 2;
  }

  const std::string command = modes_command->parsed()         ? "modes"
                              : roots_command->parsed()       ? "roots"
                              : frf_command->parsed()         ? "frf"
                              : response_command->parsed()    ? "response"
                              : influence_command->parsed()   ? "influence"
                              : estimate_command->parsed()    ? "estimate"
                              : sensitivity_command->parsed() ? "sensitivity"
                                                              : "params";
  try {
    if (modes_command->parsed()) return RunModes(modes_model, modes, out, err);
    if (roots_command->parsed()) return RunRoots(roots_model, roots, out, err);
    if (frf_command->parsed()) return RunFrf(frf_model, frf, out, err);
    if (response_command->parsed()) return RunResponse(response_model, response, out, err);
    if (influence_command->parsed()) return RunInfluence(influence_model, influence, out, err);
    if (estimate_command->parsed()) return RunEstimate(estimate, out, err);
    if (sensitivity_command->parsed())
      return RunSensitivity(sensitivity_model, sensitivity_roots, sensitivity, out, err);
    return RunParams(params_model, out);
  } catch (const std::invalid_argument& e) {
    err << "holzer " << command << ": " << e.what() << "\nRun 'holzer " << command
        << " --help' for the options.\n";
    return 2;
  }
}

}  // namespace

int RunHolzer(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  try {
    return Run(argc, argv, out, err);
  } catch (const std::exception& e) {
    err << "holzer: internal error: " << e.what() << "\n";
  } catch (...) {
    err << "holzer: internal error (unknown exception)\n";
  }
  return 1;
}

}  // namespace holzer
