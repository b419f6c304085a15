#include "studies/minimast_pdemod.hpp"

#include <fmt/format.h>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/io/network_file.hpp"
#include "core/network/network_modes.hpp"
#include "core/network/reference_networks.hpp"
#include "studies/command_line.hpp"

namespace holzer::studies {

namespace {

/// Seed 001 Table 1 (a-priori PDEMOD model): (kind, order) -> Hz. Bending modes are double
/// (x and y); the table lists no axial modes.
struct TableEntry {
  const char* kind;
  int order;
  double hz;
};
constexpr TableEntry kTable1[] = {
    {"bending", 1, 0.7577}, {"torsion", 1, 3.941}, {"bending", 2, 6.506}, {"torsion", 2, 20.41},
    {"bending", 3, 28.05},  {"torsion", 3, 42.61}, {"bending", 4, 46.27}, {"torsion", 4, 60.30},
    {"torsion", 5, 82.80},  {"bending", 5, 85.65}};
/// Required agreement with Table 1 (issue 3), percent.
constexpr double kRequiredPercent = 0.1;

/// "bending" for both bending kinds, the kind's name otherwise.
std::string Family(ModeKind kind) {
  return kind == ModeKind::kBendingX || kind == ModeKind::kBendingY ? "bending" : ToString(kind);
}

}  // namespace

int RunMinimastPdemod(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CommandLine app{
      "minimast_pdemod: seed 001's a-priori Mini-MAST (3-D PDEMOD model) beside its "
      "Table 1"};
  std::string model_path, format = "table";
  double fmax = 100.0;
  app.Add("--model", model_path,
          "network model file (default: the built-in model, "
          "= studies/models/minimast.yaml)");
  app.Add("--fmax", fmax, "highest frequency (Hz)").Positive();
  app.AddFormat(format);
  if (const int code = app.Parse(argc, argv, out, err); code >= 0) return code;
  Network<double> net;
  try {
    net = model_path.empty() ? MiniMastNetwork() : LoadNetworkFile(model_path);
  } catch (const std::invalid_argument& e) {
    err << "error: " << e.what() << "\n";
    return 2;
  }
  FrequencyRequest request;
  request.max_omega = 2.0 * M_PI * fmax;
  const NetworkModes modes = ComputeNetworkModes(net, request);
  // Order within each family: a repeated root counts once.
  std::map<std::string, int> order;
  struct Row {
    int index;
    const NetworkMode* mode;
    int order;
    double table_hz;  // NaN: not in Table 1
  };
  std::vector<Row> rows;
  double worst = 0.0;
  int matched = 0;
  for (size_t i = 0; i < modes.modes.size();) {
    const NetworkMode& m = modes.modes[i];
    const std::string family = Family(m.kind);
    const int n = m.kind == ModeKind::kRigid ? 0 : ++order[family];
    const int r = std::max(1, m.multiplicity);
    for (int k = 0; k < r && i + k < modes.modes.size(); ++k) {
      double table = std::nan("");
      for (const TableEntry& e : kTable1)
        if (family == e.kind && n == e.order) table = e.hz;
      const double hz = modes.modes[i + k].omega / (2.0 * M_PI);
      if (!std::isnan(table)) {
        worst = std::max(worst, std::abs(hz / table - 1.0) * 100.0);
        ++matched;
      }
      rows.push_back({static_cast<int>(i + k) + 1, &modes.modes[i + k], n, table});
    }
    i += r;
  }
  // Table 1 has 15 modes (5 double bending, 5 torsion).
  const bool complete = matched == 15;
  const bool ok =
      modes.status == ComputationStatus::kSuccess && complete && worst <= kRequiredPercent;
  if (format == "json") {
    nlohmann::json j;
    j["model"] = net.name;
    j["status"] = ToString(modes.status);
    if (!modes.message.empty()) j["message"] = modes.message;
    j["modes"] = nlohmann::json::array();
    for (const Row& row : rows) {
      nlohmann::json m;
      m["index"] = row.index;
      m["hz"] = row.mode->omega / (2.0 * M_PI);
      m["rad_s"] = row.mode->omega;
      m["kind"] = ToString(row.mode->kind);
      m["multiplicity"] = row.mode->multiplicity;
      m["order"] = row.order;
      m["table1_hz"] = std::isnan(row.table_hz) ? nlohmann::json() : nlohmann::json(row.table_hz);
      m["difference_percent"] =
          std::isnan(row.table_hz)
              ? nlohmann::json()
              : nlohmann::json((row.mode->omega / (2.0 * M_PI) / row.table_hz - 1.0) * 100.0);
      j["modes"].push_back(m);
    }
    j["table1_matched"] = matched;
    j["max_abs_difference_percent"] = worst;
    j["required_percent"] = kRequiredPercent;
    out << j.dump(2) << "\n";
  } else {
    out << fmt::format("Mini-MAST a-priori 3-D model ({}), every mode below {} Hz\n", net.name,
                       fmax);
    out << fmt::format("{:>4} {:>11} {:>11} {:<10} {:>4} {:>5} {:>10} {:>9}\n", "mode", "Hz",
                       "rad/s", "kind", "mult", "order", "Table 1", "diff %");
    for (const Row& row : rows) {
      const double hz = row.mode->omega / (2.0 * M_PI);
      const std::string table =
          std::isnan(row.table_hz) ? std::string("-") : fmt::format("{:.4g}", row.table_hz);
      const std::string diff = std::isnan(row.table_hz)
                                   ? std::string("-")
                                   : fmt::format("{:+.4f}", (hz / row.table_hz - 1.0) * 100.0);
      out << fmt::format("{:>4} {:>11.5f} {:>11.4f} {:<10} {:>4} {:>5} {:>10} {:>9}\n", row.index,
                         hz, row.mode->omega, ToString(row.mode->kind), row.mode->multiplicity,
                         row.order, table, diff);
    }
    out << fmt::format(
        "Table 1 (seed 001) lists bending and torsion only: PDEMOD's table omits the axial "
        "modes and the six rigid-body modes of the free-free model (body 1 = 1e9 slug stands "
        "for the cantilevered base).\n");
    out << fmt::format(
        "{} of 15 Table 1 modes matched by kind and order; largest difference "
        "{:.4f} % (required: {} %)\n",
        matched, worst, kRequiredPercent);
    if (!modes.message.empty()) out << "status: " << modes.message << "\n";
  }
  return ok ? 0 : 1;
}

}  // namespace holzer::studies
