// The holzer driver through RunHolzer: --set, --wrt against central differences of re-solved
// --set runs and exact scaling laws, output formats, exit codes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "core/foundation/dynamic_closed_forms.hpp"
#include "core/foundation/winkler_closed_forms.hpp"
#include "core/io/model_file.hpp"
#include "core/io/network_file.hpp"
#include "core/network/network_response.hpp"
#include "studies/driver.hpp"
#include "tests/studies/run_driver.hpp"

namespace holzer {
namespace {

using test::ModelPath;
using test::RunDriver;
using test::RunJson;
using test::RunResult;
using test::TemporaryModel;

constexpr double kSetScaling = 1e-12;           // --set EI = 4 doubles every frequency
constexpr double kScalingLaw = 1e-9;            // d hz / d EI = hz / (2 EI)
constexpr double kRelativeStep = 1e-5;          // central differences of re-solved runs
constexpr double kGradientVsDifference = 1e-6;  // relative; O(h^2) ~ 1e-10, noise ~ 1e-11
// Roots are reproducible to ~2e-15 relative, so a central difference with step 1e-5 carries
// ~1e-10 of noise in a dimensionless sensitivity: the absolute floor of the comparison.
constexpr double kSensitivityNoise = 1e-8;
constexpr double kTwoPi = 6.283185307179586476925286766559;

std::vector<double> Hz(const nlohmann::json& doc) {
  std::vector<double> hz;
  for (const nlohmann::json& mode : doc["modes"]) hz.push_back(mode["hz"].get<double>());
  return hz;
}

/// "name=value" with every digit of value.
std::string Assignment(const std::string& name, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return name + "=" + buffer;
}

TEST(Driver, SetChangesTheModel) {
  const std::string model = ModelPath("cantilever.yaml");
  const std::vector<double> base = Hz(RunJson({"modes", model}));
  const std::vector<double> stiff = Hz(RunJson({"modes", model, "--set", "beam.EI=4"}));
  ASSERT_EQ(base.size(), 10u);  // the default --count
  ASSERT_EQ(stiff.size(), 10u);
  for (size_t n = 0; n < base.size(); ++n)
    EXPECT_NEAR(stiff[n], 2.0 * base[n], kSetScaling * 2.0 * base[n]) << "mode " << n + 1;
  // Arithmetic and several --set; the params subcommand sees them too.
  const nlohmann::json params =
      RunJson({"params", model, "--set", "beam.EI=2*2", "--set", "beam.L = 0.5"});
  EXPECT_EQ(params["parameters"]["beam.EI"].get<double>(), 4.0);
  EXPECT_EQ(params["parameters"]["beam.L"].get<double>(), 0.5);
  EXPECT_EQ(params["parameters"]["beam.m"].get<double>(), 1.0);
}

TEST(Driver, DerivativesFollowTheScalingLaw) {
  // omega ~ sqrt(EI): d hz / d EI = hz / (2 EI), EI = 1.
  const nlohmann::json doc = RunJson({"modes", ModelPath("cantilever.yaml"), "--wrt", "beam.EI"});
  ASSERT_EQ(doc["modes"].size(), 10u);
  double worst = 0;
  for (const nlohmann::json& mode : doc["modes"]) {
    const double hz = mode["hz"].get<double>();
    const double d = mode["d_hz"]["beam.EI"].get<double>();
    const double err = std::abs(d - hz / 2.0) / (hz / 2.0);
    EXPECT_LT(err, kScalingLaw) << "mode " << mode["n"];
    worst = std::max(worst, err);
  }
  std::cout << "d hz/d EI vs hz / (2 EI), modes 1-10: worst relative error " << worst << "\n";
}

/// d_hz of modes 1..count for names against central differences of re-solved --set runs, as
/// dimensionless sensitivities s = (p / hz) d hz / d p (p: the parameter, or 1 where it is 0).
void CheckAgainstDifferences(const std::string& model_file, const std::vector<std::string>& names,
                             int count) {
  const std::string model = ModelPath(model_file);
  const Model<double> loaded = LoadModelFile(model);
  std::string wrt;
  for (const std::string& name : names) wrt += (wrt.empty() ? "" : ",") + name;
  const nlohmann::json doc =
      RunJson({"modes", model, "--count", std::to_string(count), "--wrt", wrt});
  ASSERT_EQ(doc["modes"].size(), static_cast<size_t>(count));
  double worst_relative = 0, worst_absolute = 0;
  for (const std::string& name : names) {
    const double p = loaded.Parameter(name);
    const double scale = p != 0.0 ? std::abs(p) : 1.0;
    const double h = kRelativeStep * scale;
    const std::vector<double> plus = Hz(RunJson(
        {"modes", model, "--count", std::to_string(count), "--set", Assignment(name, p + h)}));
    const std::vector<double> minus = Hz(RunJson(
        {"modes", model, "--count", std::to_string(count), "--set", Assignment(name, p - h)}));
    ASSERT_EQ(plus.size(), static_cast<size_t>(count));
    ASSERT_EQ(minus.size(), static_cast<size_t>(count));
    for (int n = 0; n < count; ++n) {
      const double hz = doc["modes"][n]["hz"].get<double>();
      const double exact = doc["modes"][n]["d_hz"][name].get<double>();
      const double difference = (plus[n] - minus[n]) / (2.0 * h);
      const double s_exact = exact * scale / hz, s_difference = difference * scale / hz;
      const double err = std::abs(s_exact - s_difference);
      EXPECT_LE(err, kGradientVsDifference * std::abs(s_exact) + kSensitivityNoise)
          << model_file << " mode " << n + 1 << " d hz/d " << name << ": exact " << exact
          << ", central difference " << difference;
      worst_absolute = std::max(worst_absolute, err);
      if (std::abs(s_exact) > 1e-3)
        worst_relative = std::max(worst_relative, err / std::abs(s_exact));
    }
  }
  std::cout << model_file << ": d_hz vs central differences: worst relative error "
            << worst_relative << " (sensitivities > 1e-3), worst absolute error of a sensitivity "
            << worst_absolute << "\n";
}

TEST(Driver, DerivativesMatchCentralDifferences) {
  // tip.J = 0 cannot step below zero (Validate: J >= 0); the Mini-MAST's J > 0 are checked.
  CheckAgainstDifferences("cantilever_tip_mass.yaml",
                          {"beam.L", "beam.EI", "beam.m", "tip.m", "tip.rL", "tip.rR"}, 5);
  CheckAgainstDifferences(
      "minimast_planar.yaml",
      {"beam1.L", "beam1.EI", "beam2.m", "bay10.m", "bay10.J", "tip.m", "tip.J", "tip.rL"}, 5);
}

TEST(Driver, RigidAndRepeatedRootsOfAPlanarFileHaveTheirDerivatives) {
  // A free-free beam (two rigid-body modes at 0 Hz, which stay at 0: derivative 0) and two
  // identical disconnected cantilevers (every root double). Only the left one stiffens with
  // left.EI: the pair's directional derivatives are 0 and d hz / d EI = hz / (2 EI) of one
  // cantilever (omega ~ sqrt(EI)), ascending.
  const TemporaryModel free_free("free_free.yaml",
                                 "members:\n  - {name: beam, from: a, to: b, L: 1, EI: 1, m: 1}\n");
  const nlohmann::json doc =
      RunJson({"modes", free_free.path(), "--count", "3", "--wrt", "beam.EI"});
  ASSERT_EQ(doc["modes"].size(), 3u);
  for (int n : {0, 1}) {
    EXPECT_EQ(doc["modes"][n]["hz"].get<double>(), 0.0);
    EXPECT_EQ(doc["modes"][n]["multiplicity"].get<int>(), 2);
    EXPECT_EQ(doc["modes"][n]["kind"], "rigid");
    EXPECT_EQ(doc["modes"][n]["d_hz"]["beam.EI"].get<double>(), 0.0);
  }
  const double hz = doc["modes"][2]["hz"].get<double>();
  EXPECT_NEAR(doc["modes"][2]["d_hz"]["beam.EI"].get<double>(), hz / 2.0, 1e-9 * hz);
  EXPECT_FALSE(doc["modes"][2]["directional"].get<bool>());

  const TemporaryModel twins("twins.yaml",
                             "members:\n"
                             "  - {name: left, from: a, to: b, L: 1, EI: 1, m: 1}\n"
                             "  - {name: right, from: c, to: d, L: 1, EI: 1, m: 1}\n"
                             "supports:\n  - {at: a, type: clamped}\n  - {at: c, type: clamped}\n");
  const nlohmann::json pair = RunJson({"modes", twins.path(), "--count", "4", "--wrt", "left.EI"});
  ASSERT_EQ(pair["modes"].size(), 4u);
  for (size_t n = 0; n < 4; ++n) {
    const nlohmann::json& mode = pair["modes"][n];
    EXPECT_EQ(mode["multiplicity"].get<int>(), 2);
    EXPECT_TRUE(mode["directional"].get<bool>());
    const double d = mode["d_hz"]["left.EI"].get<double>(), f = mode["hz"].get<double>();
    if (n % 2 == 0)
      EXPECT_NEAR(d, 0.0, 1e-9 * f) << "mode " << n + 1;
    else
      EXPECT_NEAR(d, f / 2.0, 1e-9 * f) << "mode " << n + 1;
  }
  const RunResult table = RunDriver({"modes", twins.path(), "--count", "2", "--wrt", "left.EI"});
  EXPECT_EQ(table.code, 0) << table.err;
  EXPECT_NE(table.out.find("*"), std::string::npos) << table.out;
  EXPECT_NE(table.out.find("directional"), std::string::npos) << table.out;
}

TEST(Driver, JsonHasTheKeys) {
  const nlohmann::json doc = RunJson(
      {"modes", ModelPath("cantilever_tip_mass.yaml"), "--count", "3", "--wrt", "beam.EI,tip.m"});
  EXPECT_EQ(doc["model"], "cantilever_tip_mass");
  EXPECT_EQ(doc["units"],
            (nlohmann::json{{"length", "m"}, {"mass", "kg"}, {"time", "s"}, {"force", "N"}}));
  EXPECT_GT(doc["evaluations"].get<int>(), 0);
  ASSERT_EQ(doc["modes"].size(), 3u);
  double last = 0;
  for (int n = 0; n < 3; ++n) {
    const nlohmann::json& mode = doc["modes"][n];
    EXPECT_EQ(mode["n"].get<int>(), n + 1);
    EXPECT_GT(mode["hz"].get<double>(), last);  // ascending
    last = mode["hz"].get<double>();
    EXPECT_NEAR(mode["rad_s"].get<double>(), kTwoPi * mode["hz"].get<double>(),
                1e-15 * mode["rad_s"].get<double>());
    EXPECT_EQ(mode["multiplicity"].get<int>(), 1);
    EXPECT_EQ(mode["d_hz"].size(), 2u);
    EXPECT_TRUE(mode["d_hz"]["beam.EI"].is_number());
    EXPECT_LT(mode["d_hz"]["tip.m"].get<double>(), 0.0);  // more mass, lower frequency
  }
  // Without --wrt there is no d_hz.
  const nlohmann::json plain = RunJson({"modes", ModelPath("cantilever.yaml"), "--count", "2"});
  EXPECT_FALSE(plain["modes"][0].contains("d_hz"));
  // Numbers round-trip: the JSON value is the double the solver found.
  const RunResult csv =
      RunDriver({"modes", ModelPath("cantilever.yaml"), "--count", "2", "--format", "csv"});
  std::istringstream rows(csv.out);
  std::string header, first;
  std::getline(rows, header);
  std::getline(rows, first);
  const double csv_hz = std::stod(first.substr(first.find(',') + 1));
  EXPECT_EQ(csv_hz, plain["modes"][0]["hz"].get<double>());
}

TEST(Driver, FmaxSelectsTheRange) {
  // Cantilever: 0.56, 3.51, 9.82, 19.24, 31.8 Hz.
  const nlohmann::json doc = RunJson({"modes", ModelPath("cantilever.yaml"), "--fmax", "20"});
  ASSERT_EQ(doc["modes"].size(), 4u);
  for (const nlohmann::json& mode : doc["modes"]) EXPECT_LT(mode["hz"].get<double>(), 20.0);
}

TEST(Driver, CsvAndTable) {
  const RunResult csv = RunDriver({"modes", ModelPath("cantilever.yaml"), "--count", "7", "--wrt",
                                   "beam.EI,beam.m", "--format", "csv"});
  ASSERT_EQ(csv.code, 0) << csv.err;
  std::istringstream lines(csv.out);
  std::vector<std::string> rows;
  for (std::string line; std::getline(lines, line);) rows.push_back(line);
  ASSERT_EQ(rows.size(), 7u + 1u);
  EXPECT_EQ(rows[0],
            "n,hz,rad_s,kind,multiplicity,precision,within_tolerance,d_hz(beam.EI),d_hz(beam.m)");
  for (size_t i = 1; i < rows.size(); ++i) {
    EXPECT_EQ(std::count(rows[i].begin(), rows[i].end(), ','), 8) << rows[i];
    EXPECT_NE(rows[i].find(",yes,"), std::string::npos) << rows[i];
  }

  const RunResult table =
      RunDriver({"modes", ModelPath("minimast_planar.yaml"), "--count", "3", "--wrt", "tip.m"});
  ASSERT_EQ(table.code, 0) << table.err;
  EXPECT_EQ(table.out.rfind(
                "model minimast_planar (units: length ft, mass slug, time s, force lbf)\n", 0),
            0u)
      << table.out;
  EXPECT_NE(table.out.find("multiplicity"), std::string::npos);
  EXPECT_NE(table.out.find("d Hz/d tip.m"), std::string::npos);
  EXPECT_NE(table.out.find("0.7577"), std::string::npos) << table.out;

  const RunResult params =
      RunDriver({"params", ModelPath("minimast_planar.yaml"), "--format", "csv"});
  ASSERT_EQ(params.code, 0) << params.err;
  EXPECT_EQ(std::count(params.out.begin(), params.out.end(), '\n'), 1 + 24);  // header + 2*6 + 2*6
  EXPECT_NE(params.out.find("beam1.EI,27565000\n"), std::string::npos) << params.out;
  const RunResult params_table = RunDriver({"params", ModelPath("cantilever.yaml")});
  EXPECT_EQ(params_table.code, 0);
  EXPECT_NE(params_table.out.find("beam.EI"), std::string::npos);
}

TEST(Driver, ExitCodes) {
  const std::string model = ModelPath("cantilever.yaml");
  struct Case {
    std::vector<std::string> args;
    const char* message;  // a fragment of the message on stderr
  };
  const std::vector<Case> bad = {
      {{"modes", "/nonexistent/model.yaml"}, "/nonexistent/model.yaml"},
      {{"modes", model, "--bogus"}, "--bogus"},
      {{"modes", model, "--count", "3", "--fmax", "10"}, "excludes"},
      {{"modes", model, "--set", "unknown.name=1"}, "unknown parameter 'unknown.name'"},
      {{"modes", model, "--set", "beam.EI=abc"}, "beam.EI"},
      {{"modes", model, "--set", "beam.EI=-1"}, "expected a finite value > 0"},
      {{"modes", model, "--set", "beam.EI"}, "expected NAME.PROPERTY=VALUE"},
      {{"modes", model, "--wrt", "nosuch.x"}, "unknown parameter 'nosuch.x'"},
      {{"modes", model, "--wrt", "beam.EI,beam.EI"}, "twice"},
      {{"modes", model, "--count", "0"}, "--count"},
      {{"modes", model, "--fmax", "-1"}, "--fmax"},
      {{"modes", model, "--fmax", "10", "--fmin", "20"}, "--fmin"},
      {{"modes", model, "--format", "xml"}, "xml"},
      {{"modes", model, "--tolerance", "0"}, "--tolerance: expected a relative precision"},
      {{"modes", model, "--tolerance", "1e-20"}, "--tolerance"},
      {{"modes", model, "--tolerance", "nan"}, "--tolerance"},
      {{"modes"}, "MODEL"},
      {{}, "subcommand"},
      {{"estimate", model}, "estimate"},
      {{"params", model, "--set", "beam.q=1"}, "beam.q"},
      {{"modes", ModelPath("rail_tails.yaml")}, "natural frequencies are not defined"},
  };
  for (const Case& c : bad) {
    const RunResult r = RunDriver(c.args);
    std::string line;
    for (const std::string& a : c.args) line += " " + a;
    EXPECT_EQ(r.code, 2) << "holzer" << line << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << "holzer" << line << "\n" << r.out;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << "holzer" << line << "\n" << r.err;
  }
  // A bad model file: the message names the file, line and key.
  const TemporaryModel typo("typo.yaml",
                            "members:\n  - name: beam\n    from: a\n    to: b\n    L: 1\n"
                            "    EIx: 1\n    m: 1\n");
  const RunResult r = RunDriver({"modes", typo.path()});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(typo.path() + ":6:5: members[0].EIx"), std::string::npos) << r.err;

  for (const std::vector<std::string>& help : {std::vector<std::string>{"--help"},
                                               {"modes", "--help"},
                                               {"params", "--help"},
                                               {"modes", model, "--help"}}) {
    const RunResult h = RunDriver(help);
    EXPECT_EQ(h.code, 0) << h.err;
    EXPECT_NE(h.out.find("Usage"), std::string::npos) << h.out;
  }
  EXPECT_EQ(RunDriver({"modes", model}).code, 0);
}

/// A slightly crooked column of `members` members stepped by 2 % in EI and m (the nodes 1e-3
/// off the axis in turn): kinked joints are not condensed, so the short distinct members round
/// K(omega) (issue 13), root 1 to ~7e-10.
std::string CrookedColumn(int members) {
  std::string text = "holzer: 1\nkind: network\nname: crooked\nnodes:\n";
  for (int i = 0; i <= members; ++i)
    text += "  - {name: n" + std::to_string(i) + ", x: " + std::to_string(double(i) / members) +
            ", y: " + std::to_string(1e-3 * (i % 2)) + ", z: 0}\n";
  text += "members:\n";
  for (int i = 0; i < members; ++i) {
    const std::string f = std::to_string(1.0 + 0.02 * (i % 3));
    text += "  - {name: b" + std::to_string(i) + ", from: n" + std::to_string(i) + ", to: n" +
            std::to_string(i + 1) + ", EA: 1e4, GJ: 1, EIx: " + f + ", EIy: " + f + ", m: " + f +
            ", Ip: 0.1}\n";
  }
  return text + "supports:\n  - {at: n0, type: clamped}\n";
}

TEST(Driver, RootsThatMissTheToleranceAreShownMarkedAndExitOne) {
  const TemporaryModel model("crooked.yaml", CrookedColumn(30));
  // Met at a looser tolerance: exit 0, every root within it.
  const RunResult loose =
      RunDriver({"modes", model.path(), "--count", "5", "--tolerance", "1e-6", "--format", "json"});
  ASSERT_EQ(loose.code, 0) << loose.err;
  const nlohmann::json ok = nlohmann::json::parse(loose.out);
  EXPECT_EQ(ok["status"], "success");
  ASSERT_EQ(ok["modes"].size(), 5u);
  for (const nlohmann::json& mode : ok["modes"]) {
    EXPECT_TRUE(mode["within_tolerance"].get<bool>());
    EXPECT_LE(mode["precision"].get<double>(), 1e-6);
  }
  // A tolerance no root of this model reaches: every root still printed, with its precision,
  // marked; the code names the cause; exit 1.
  const RunResult tight = RunDriver(
      {"modes", model.path(), "--count", "5", "--tolerance", "1e-14", "--format", "json"});
  EXPECT_EQ(tight.code, 1) << tight.err;
  const nlohmann::json doc = nlohmann::json::parse(tight.out);
  EXPECT_EQ(doc["status"], "numerical issue");
  EXPECT_EQ(doc["issue"]["code"], "short-members") << doc["issue"];
  EXPECT_NE(tight.err.find("miss the tolerance 1e-14"), std::string::npos) << tight.err;
  ASSERT_EQ(doc["modes"].size(), 5u);
  int missed = 0;
  for (size_t i = 0; i < 5; ++i) {
    const nlohmann::json& mode = doc["modes"][i];
    missed += !mode["within_tolerance"].get<bool>();
    EXPECT_EQ(mode["within_tolerance"].get<bool>(), mode["precision"].get<double>() <= 1e-14);
    // The same roots as at the looser tolerance, to the precision each states.
    const double hz = mode["hz"].get<double>(), ok_hz = ok["modes"][i]["hz"].get<double>();
    EXPECT_NEAR(hz, ok_hz, 2.0 * std::max(1e-6, mode["precision"].get<double>()) * ok_hz) << i;
  }
  EXPECT_GT(missed, 0);
  const RunResult table =
      RunDriver({"modes", model.path(), "--count", "5", "--tolerance", "1e-14"});
  EXPECT_EQ(table.code, 1);
  EXPECT_NE(table.out.find("! marks a miss, code short-members"), std::string::npos) << table.out;
  EXPECT_NE(table.out.find("!\n"), std::string::npos) << table.out;
}

TEST(Driver, ResponseOfTheCantilever) {
  // Tip force F = -2 (down) and a uniform q = 0.3 on the unit cantilever (EI = L = 1):
  // w(1) = F / 3 + q / 8, theta(1) = F / 2 + q / 6.
  const nlohmann::json doc =
      RunJson({"response", ModelPath("cantilever.yaml"), "--force", "beam@1=-2", "--q", "beam=0.3",
               "--at", "beam@1", "--at", "beam@0"});
  ASSERT_EQ(doc["points"].size(), 2u);
  const double F = -2.0, q = 0.3;
  EXPECT_NEAR(doc["points"][0]["w"].get<double>(), F / 3.0 + q / 8.0, 1e-13);
  EXPECT_NEAR(doc["points"][0]["theta"].get<double>(), F / 2.0 + q / 6.0, 1e-13);
  // M = EI w'' at the root: F L (tip force) + q L^2 / 2 (uniform load).
  EXPECT_NEAR(doc["points"][1]["M"].get<double>(), F + q / 2.0, 1e-13);
  EXPECT_NEAR(doc["points"][1]["V"].get<double>(), -(F + q), 1e-13);
}

TEST(Driver, ResponseBadInputExitsTwo) {
  const std::string model = ModelPath("cantilever.yaml");
  EXPECT_EQ(RunDriver({"response", model, "--at", "beam@0.5"}).code, 2);       // no load
  EXPECT_EQ(RunDriver({"response", model, "--force", "beam@0.5=1"}).code, 2);  // no --at
  EXPECT_EQ(RunDriver({"response", model, "--force", "beam@2=1", "--at", "beam@0"}).code, 2);
  EXPECT_EQ(RunDriver({"response", model, "--force", "rod@0.5=1", "--at", "beam@0"}).code, 2);
  EXPECT_EQ(RunDriver({"response", model, "--force", "beam@0.5", "--at", "beam@0"}).code, 2);
  EXPECT_EQ(RunDriver({"response", model, "--q", "beam=x", "--at", "beam@0"}).code, 2);
  // At a natural frequency the harmonic response does not exist: status, exit 1.
  const nlohmann::json modes = RunJson({"modes", model, "--count", "1"});
  std::ostringstream w1;
  w1.precision(17);
  w1 << modes["modes"][0]["rad_s"].get<double>();
  EXPECT_EQ(
      RunDriver({"response", model, "--force", "beam@1=1", "--at", "beam@0", "--omega", w1.str()})
          .code,
      1);
  EXPECT_EQ(RunDriver({"response", "--help"}).code, 0);
}

TEST(Driver, ResponseOfANetworkIsTheLibrarysAtNodes) {
  // holzer response on the 3-D Mini-MAST: forces and moments at nodes in global axes, the six
  // displacements of the --at nodes, static (the free model with its 1e9 slug base is refused:
  // rigid-body modes) and harmonic; the numbers are NetworkHarmonicResponse's.
  const std::string path = ModelPath("minimast_clamped.yaml");
  const Network<double> net = LoadNetworkFile(path);
  NodeLoad tip;
  tip.node = net.FindNode("bay18");
  tip.load << 1.0, 0.0, -2.0, 0.0, 0.0, 5.0;
  for (double omega : {0.0, 3.0}) {
    const nlohmann::json doc =
        RunJson({"response", path, "--force", "bay18=1,0,-2", "--moment", "bay18=0,0,5", "--at",
                 "bay18", "--at", "bay10", "--omega", std::to_string(omega)});
    const NetworkResponse r = NetworkHarmonicResponse(net, omega, {tip});
    ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
    ASSERT_EQ(doc["points"].size(), 2u);
    const char* const dofs[] = {"ux", "uy", "uz", "rx", "ry", "rz"};
    for (int p = 0; p < 2; ++p) {
      const int node = net.FindNode(doc["points"][p]["node"].get<std::string>());
      for (int k = 0; k < 6; ++k)
        EXPECT_EQ(doc["points"][p][dofs[k]].get<double>(), r.node_displacements(node, k))
            << omega << " " << dofs[k];
    }
    EXPECT_NE(doc["points"][0]["ux"].get<double>(), 0.0);
  }
  const RunResult table = RunDriver({"response", path, "--force", "bay18=1,0,0", "--at", "bay18"});
  EXPECT_EQ(table.code, 0) << table.err;
  EXPECT_NE(table.out.find("static response"), std::string::npos) << table.out;
  const RunResult csv =
      RunDriver({"response", path, "--force", "bay18=1,0,0", "--at", "bay18", "--format", "csv"});
  EXPECT_EQ(csv.out.rfind("point,ux,uy,uz,rx,ry,rz,Fx,Fy,Fz,Mx,My,Mz\nbay18,", 0), 0u) << csv.out;
  // A force at a point along a member and outputs there: NetworkResponseAtPoints.
  const nlohmann::json doc = RunJson({"response", path, "--force", "beam2@10=0,2,0", "--at",
                                      "beam2@10", "--at", "bay18", "--omega", "2"});
  ASSERT_EQ(net.members[1].name, "beam2");
  MemberPointLoad load;
  load.at = {1, 10.0};
  load.load << 0.0, 2.0, 0.0, 0.0, 0.0, 0.0;
  const NetworkPointResponse r = NetworkResponseAtPoints(net, 2.0, {}, {load}, {load.at});
  ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  ASSERT_EQ(doc["points"].size(), 2u);
  EXPECT_EQ(doc["points"][0]["member"], "beam2");
  EXPECT_EQ(doc["points"][0]["s"].get<double>(), 10.0);
  EXPECT_EQ(doc["points"][0]["uy"].get<double>(), r.point_displacements(0, 1));
  EXPECT_EQ(doc["points"][1]["uy"].get<double>(), r.node_displacements(tip.node, 1));
  EXPECT_NE(r.point_displacements(0, 1), 0.0);
  for (int k = 0; k < 6; ++k)
    EXPECT_EQ(doc["points"][0]["resultants_local"][std::string("FxFyFzMxMyMz").substr(2 * k, 2)]
                  .get<double>(),
              r.point_resultants(0, k));
  EXPECT_FALSE(doc["points"][1].contains("resultants_local"));
  // A uniform load on a member (--q), with a point load: NetworkResponseAtPoints.
  const nlohmann::json dq = RunJson(
      {"response", path, "--q", "beam1=0.1,0,0", "--force", "bay18=1,0,0", "--at", "beam1@20"});
  NodeLoad top;
  top.node = tip.node;
  top.load << 1.0, 0.0, 0.0, 0.0, 0.0, 0.0;
  const NetworkPointResponse rq = NetworkResponseAtPoints(net, 0.0, {top}, {}, {{0, 20.0}},
                                                          {{0, Eigen::Vector3d(0.1, 0.0, 0.0)}});
  ASSERT_EQ(rq.status, ComputationStatus::kSuccess) << rq.message;
  EXPECT_EQ(dq["points"][0]["ux"].get<double>(), rq.point_displacements(0, 0));
  EXPECT_EQ(dq["points"][0]["resultants_local"]["My"].get<double>(), rq.point_resultants(0, 4));
}

TEST(Driver, ResponseOfANetworkBadInputExitsTwo) {
  const std::string path = ModelPath("minimast_clamped.yaml");
  struct Case {
    std::vector<std::string> args;
    std::string expected;
  };
  const Case cases[] = {
      {{"--force", "bay18", "--at", "bay18"}, "a network takes --force NODE=X,Y,Z"},
      {{"--force", "bay18=1,2", "--at", "bay18"}, "three components"},
      {{"--force", "beam1@3=1", "--at", "bay18"}, "three components"},
      {{"--force", "beam1@99=1,0,0", "--at", "bay18"}, "expected 0 <= S <= L"},
      {{"--force", "top=1,0,0", "--at", "bay18"}, "one of base bay10 bay18 (nodes), beam1"},
      {{"--force", "bay18=1,x,0", "--at", "bay18"}, "--force bay18=1,x,0"},
      {{"--force", "bay18=1,0,0", "--at", "nowhere@2"}, "expected a node NAME, MEMBER@S or TAIL@S"},
      {{"--q", "beam1=1", "--at", "bay18"}, "--q MEMBER=QX,QY,QZ (per length, global axes), three"},
      {{"--q", "beam7=1,0,0", "--at", "bay18"}, "with a member, one of beam1 beam2"},
      {{"--at", "bay18"}, "expected at least one load"},
      {{"--force", "bay18=1,0,0"}, "expected at least one --at NODE"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = {"response", path};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const RunResult r = RunDriver(args);
    EXPECT_EQ(r.code, 2) << c.expected;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
  }
  // --omega is a finite frequency >= 0, said so.
  for (const char* omega : {"-1", "nan", "inf", "1e400", "3x"}) {
    const RunResult r =
        RunDriver({"response", path, "--force", "bay18=1,0,0", "--at", "bay18", "--omega", omega});
    EXPECT_EQ(r.code, 2) << omega;
    EXPECT_NE(r.err.find(std::string(omega) == "3x" ? "expected a number (rad/s), got '3x'"
                                                    : "expected a finite omega >= 0 (rad/s)"),
              std::string::npos)
        << r.err;
  }
  // The free model (its base a 1e9 slug body) has rigid-body modes: no static deflection.
  const RunResult free = RunDriver(
      {"response", ModelPath("minimast.yaml"), "--force", "bay18=1,0,0", "--at", "bay18"});
  EXPECT_EQ(free.code, 2);
  EXPECT_NE(free.err.find("rigid-body modes"), std::string::npos) << free.err;
}

TEST(Driver, ResponseOnTailsIsTheInfiniteRailStaticAndRadiating) {
  // rail_tails.yaml is an infinite rail (EI = 6.4e6, m = 60, k = 4e7): a force P at rail@1 or
  // on a tail gives Hetenyi's beam statically and the radiating closed form above the cut-off
  // 816.5 rad/s (core/foundation: w, slope as in core; M and V of opposite sign).
  const std::string model = ModelPath("rail_tails.yaml");
  const double EI = 6.4e6, m = 60.0, k = 4e7, P = 1e5;
  const nlohmann::json statics = RunJson({"response", model, "--force", "rail@1=1e5", "--at",
                                          "rail@1.5", "--at", "right@0.7", "--at", "left@2"});
  ASSERT_EQ(statics["points"].size(), 3u);
  EXPECT_FALSE(statics.contains("complex"));
  const std::vector<double> offsets = {0.5, 1.0 + 0.7, -(1.0 + 2.0)};
  const double beta = std::pow(k / (4 * EI), 0.25), w_scale = P * beta / (2 * k);
  for (size_t i = 0; i < 3; ++i) {
    const RailResponse<double> ref =
        InfiniteBeamPointLoad(WinklerBeam<double>{EI, k}, P, offsets[i]);
    const nlohmann::json& p = statics["points"][i];
    EXPECT_NEAR(p["w"].get<double>(), ref.w, 1e-12 * w_scale) << i;
    EXPECT_NEAR(p["theta"].get<double>(), ref.slope, 1e-12 * w_scale * beta) << i;
    EXPECT_NEAR(p["M"].get<double>(), -ref.moment, 1e-12 * P / beta) << i;
    EXPECT_NEAR(p["pressure"].get<double>(), k * ref.w, 1e-12 * k * w_scale) << i;
  }
  EXPECT_EQ(statics["points"][0]["member"], "rail");
  EXPECT_EQ(statics["points"][1]["tail"], "right");
  EXPECT_EQ(statics["points"][1]["s"].get<double>(), 0.7);
  // Above the cut-off, the load on a tail: amplitude and phase of the complex amplitudes.
  const double omega = 1500.0, kappa = std::pow((m * omega * omega - k) / EI, 0.25);
  const double amplitude_scale = P / (4 * EI * kappa * kappa * kappa);
  const nlohmann::json radiating =
      RunJson({"response", model, "--force", "right@0.4=1e5", "--at", "rail@0.5", "--at",
               "right@0.4", "--at", "right@3", "--omega", "1500"});
  EXPECT_EQ(radiating["complex"], true);
  const std::vector<double> from_load = {0.5 - 2.4, 0.0, 2.6};
  for (size_t i = 0; i < 3; ++i) {
    const RailResponse<std::complex<double>> ref =
        InfiniteBeamHarmonicPointLoad(EI, m, k, omega, P, from_load[i]);
    const nlohmann::json& p = radiating["points"][i];
    const std::complex<double> w =
        std::polar(p["w_amplitude"].get<double>(), p["w_phase_rad"].get<double>());
    EXPECT_NEAR(std::abs(w - ref.w), 0.0, 1e-11 * amplitude_scale) << i;
    const std::complex<double> M =
        std::polar(p["M_amplitude"].get<double>(), p["M_phase_rad"].get<double>());
    EXPECT_NEAR(std::abs(M + ref.moment), 0.0, 1e-11 * P / kappa) << i;
    EXPECT_NEAR(p["pressure_amplitude"].get<double>(), k * std::abs(ref.w),
                1e-11 * k * amplitude_scale)
        << i;
    EXPECT_FALSE(p.contains("w")) << i;
  }
  // Under the load: w0 = -P (1 + i) / (4 EI kappa^3), amplitude sqrt(2) P / (4 EI kappa^3),
  // phase -3 pi / 4.
  EXPECT_NEAR(radiating["points"][1]["w_amplitude"].get<double>(), std::sqrt(2.0) * amplitude_scale,
              1e-11 * amplitude_scale);
  EXPECT_NEAR(radiating["points"][1]["w_phase_rad"].get<double>(), -0.75 * M_PI, 1e-11);
  // CSV and table carry the same columns.
  const RunResult csv = RunDriver({"response", model, "--force", "rail@1=1e5", "--at", "left@0.5",
                                   "--omega", "1500", "--format", "csv"});
  EXPECT_EQ(csv.code, 0) << csv.err;
  EXPECT_EQ(csv.out.rfind("member,x,w_amplitude,w_phase_rad,theta_amplitude,theta_phase_rad,"
                          "M_amplitude,M_phase_rad,V_amplitude,V_phase_rad,pressure_amplitude,"
                          "pressure_phase_rad\nleft,0.5,",
                          0),
            0u)
      << csv.out;
  const RunResult table = RunDriver(
      {"response", model, "--force", "rail@1=1e5", "--at", "left@0.5", "--omega", "1500"});
  EXPECT_EQ(table.code, 0) << table.err;
  EXPECT_NE(table.out.find("|w|"), std::string::npos) << table.out;
  EXPECT_NE(table.out.find("radiating"), std::string::npos) << table.out;
  const RunResult real_csv =
      RunDriver({"response", model, "--force", "rail@1=1e5", "--at", "right@1", "--format", "csv"});
  EXPECT_EQ(real_csv.out.rfind("member,x,w,theta,M,V,pressure\nright,1,", 0), 0u) << real_csv.out;
}

TEST(Driver, ResponseOfANetworkWithTailsIsTheInfiniteRail) {
  // A network file of one member along x with a tail at each end (the rail of rail_tails.yaml
  // bending along y): Hetenyi's beam statically, the radiating closed form above the cut-off,
  // at points on the member and on a tail.
  const TemporaryModel rail("network_rail.yaml", R"(kind: network
solve: [uy, rz]
nodes:
  - {name: a, x: 0, y: 0, z: 0}
  - {name: b, x: 2, y: 0, z: 0}
members:
  - {name: rail, from: a, to: b, EIx: 6.4e6, m: 60, kx: 4e7}
tails:
  - {name: left, at: a, direction: [-1, 0, 0], EIx: 6.4e6, m: 60, kx: 4e7}
  - {name: right, at: b, direction: [1, 0, 0], EIx: 6.4e6, m: 60, kx: 4e7}
)");
  const double EI = 6.4e6, m = 60.0, k = 4e7, P = 1e5;
  const nlohmann::json statics = RunJson({"response", rail.path(), "--force", "rail@1=0,1e5,0",
                                          "--at", "rail@1.5", "--at", "right@0.7"});
  ASSERT_EQ(statics["points"].size(), 2u);
  EXPECT_FALSE(statics.contains("complex"));
  EXPECT_EQ(statics["points"][1]["tail"], "right");
  const double beta = std::pow(k / (4 * EI), 0.25), w_scale = P * beta / (2 * k);
  const std::vector<double> x = {0.5, 1.7};
  for (size_t i = 0; i < 2; ++i)
    EXPECT_NEAR(statics["points"][i]["uy"].get<double>(),
                InfiniteBeamPointLoad(WinklerBeam<double>{EI, k}, P, x[i]).w, 1e-12 * w_scale)
        << i;
  const double omega = 1500.0, kappa = std::pow((m * omega * omega - k) / EI, 0.25);
  const nlohmann::json radiating =
      RunJson({"response", rail.path(), "--force", "right@0.4=0,1e5,0", "--at", "rail@0.5", "--at",
               "right@3", "--omega", "1500"});
  EXPECT_EQ(radiating["complex"], true);
  const std::vector<double> from_load = {0.5 - 2.4, 2.6};
  for (size_t i = 0; i < 2; ++i) {
    const nlohmann::json& p = radiating["points"][i];
    const std::complex<double> w =
        std::polar(p["uy_amplitude"].get<double>(), p["uy_phase_rad"].get<double>());
    const std::complex<double> ref =
        InfiniteBeamHarmonicPointLoad(EI, m, k, omega, P, from_load[i]).w;
    EXPECT_NEAR(std::abs(w - ref), 0.0, 1e-11 * P / (4 * EI * kappa * kappa * kappa)) << i;
  }
  const RunResult table = RunDriver(
      {"response", rail.path(), "--force", "rail@1=0,1e5,0", "--at", "left@1", "--omega", "1500"});
  EXPECT_EQ(table.code, 0) << table.err;
  EXPECT_NE(table.out.find("|uy|"), std::string::npos) << table.out;
  const RunResult modes = RunDriver({"modes", rail.path()});
  EXPECT_EQ(modes.code, 2);
  EXPECT_NE(modes.err.find("natural frequencies are not defined"), std::string::npos) << modes.err;
}

TEST(Driver, ResponseOnTailsBadInputExitsTwo) {
  const std::string model = ModelPath("rail_tails.yaml");
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"--force", "rail@1=1", "--at", "right@-1"},
        {"--force", "rail@1=1", "--at", "nowhere@1"},
        {"--force", "left@-0.5=1", "--at", "rail@1"},
        {"--force", "rail@1=1", "--at", "right"},
        {"--force", "rail@1=1", "--at", "right@x"}}) {
    std::vector<std::string> full = {"response", model};
    full.insert(full.end(), args.begin(), args.end());
    const RunResult r = RunDriver(full);
    EXPECT_EQ(r.code, 2) << args[3];
    EXPECT_FALSE(r.err.empty());
  }
  const RunResult unknown = RunDriver({"response", model, "--force", "rail@1=1", "--at", "rial@1"});
  EXPECT_NE(unknown.err.find("right (tail)"), std::string::npos) << unknown.err;
}

TEST(Driver, InfluenceLineIsTheDeflectionLineOfAUnitLoadAtThePoint) {
  // Maxwell: w at a = 0.6 for a unit force at x equals w at x for a unit force at a.
  const std::string model = ModelPath("cantilever.yaml");
  const nlohmann::json line =
      RunJson({"influence", model, "--at", "beam@0.6", "--quantity", "w", "--points", "10"});
  ASSERT_EQ(line["points"].size(), 11u);
  std::vector<std::string> args = {"response", model, "--force", "beam@0.6=1"};
  for (const auto& p : line["points"]) {
    std::ostringstream at;
    at.precision(17);
    at << "beam@" << p["x"].get<double>();
    args.insert(args.end(), {"--at", at.str()});
  }
  const nlohmann::json deflection = RunJson(args);
  ASSERT_EQ(deflection["points"].size(), 11u);
  for (size_t i = 0; i < 11; ++i) {
    const double x = line["points"][i]["x"].get<double>();
    const double value = line["points"][i]["value"].get<double>();
    EXPECT_NEAR(value, deflection["points"][i]["w"].get<double>(), 1e-13) << x;
    // Closed form (EI = 1): w(a; x) = x^2 (3a - x) / 6 for x <= a, a^2 (3x - a) / 6 beyond.
    const double a = 0.6;
    const double exact = x <= a ? x * x * (3 * a - x) / 6 : a * a * (3 * x - a) / 6;
    EXPECT_NEAR(value, exact, 1e-13) << x;
  }
  EXPECT_EQ(line["quantity"], "w");
  EXPECT_EQ(line["at"]["member"], "beam");
}

TEST(Driver, InfluenceLineOfTheRootMomentAndFormats) {
  // Root moment of the cantilever for a unit force at x: M(0) = EI w''(0) = x (EI = 1).
  const std::string model = ModelPath("cantilever.yaml");
  const nlohmann::json line =
      RunJson({"influence", model, "--at", "beam@0", "--quantity", "M", "--points", "4"});
  for (const auto& p : line["points"])
    EXPECT_NEAR(p["value"].get<double>(), p["x"].get<double>(), 1e-13);
  const RunResult csv = RunDriver({"influence", model, "--at", "beam@0", "--quantity", "M",
                                   "--points", "4", "--format", "csv"});
  EXPECT_EQ(csv.code, 0) << csv.err;
  EXPECT_EQ(csv.out.rfind("member,x,M\n", 0), 0u) << csv.out;
  EXPECT_EQ(std::count(csv.out.begin(), csv.out.end(), '\n'), 6);
  const RunResult table = RunDriver({"influence", model, "--at", "beam@0.5"});
  EXPECT_EQ(table.code, 0) << table.err;
  EXPECT_NE(table.out.find("influence line of w"), std::string::npos) << table.out;
}

TEST(Driver, InfluenceBadInputExitsTwoAndResonanceOne) {
  const std::string model = ModelPath("cantilever.yaml");
  EXPECT_EQ(RunDriver({"influence", model}).code, 2);                    // no --at
  EXPECT_EQ(RunDriver({"influence", model, "--at", "beam@2"}).code, 2);  // off
  EXPECT_EQ(RunDriver({"influence", model, "--at", "beam@0", "--quantity", "p"}).code, 2);
  EXPECT_EQ(RunDriver({"influence", model, "--at", "beam@0", "--along", "rod"}).code, 2);
  EXPECT_EQ(RunDriver({"influence", model, "--at", "beam@0", "--points", "0"}).code, 2);
  const RunResult bad = RunDriver({"influence", model, "--at", "beam@0", "--quantity", "p"});
  EXPECT_NE(bad.err.find("expected w, theta, M or V"), std::string::npos) << bad.err;
  const nlohmann::json modes = RunJson({"modes", model, "--count", "1"});
  std::ostringstream w1;
  w1.precision(17);
  w1 << modes["modes"][0]["rad_s"].get<double>();
  EXPECT_EQ(RunDriver({"influence", model, "--at", "beam@0", "--omega", w1.str()}).code, 1);
  EXPECT_EQ(RunDriver({"influence", "--help"}).code, 0);
}

TEST(Driver, InfluenceLineOfANetworkIsItsMaxwellBettiResponse) {
  // The clamped 3-D Mini-MAST: uy at beam2@5 for a unit force along (1, 2, 0) moved along
  // beam1 equals the displacement along (1, 2, 0) / sqrt(5) at each position for a unit force
  // along y at beam2@5.
  const std::string model = ModelPath("minimast_clamped.yaml");
  const nlohmann::json line =
      RunJson({"influence", model, "--at", "beam2@5", "--quantity", "uy", "--direction", "1,2,0",
               "--along", "beam1", "--points", "4"});
  ASSERT_EQ(line["points"].size(), 5u);
  std::vector<std::string> args = {"response", model, "--force", "beam2@5=0,1,0"};
  for (const auto& p : line["points"]) {
    std::ostringstream at;
    at.precision(17);
    at << "beam1@" << p["s"].get<double>();
    args.insert(args.end(), {"--at", at.str()});
  }
  const nlohmann::json response = RunJson(args);
  ASSERT_EQ(response["points"].size(), 5u);
  double scale = 0.0;
  for (const auto& p : line["points"]) scale = std::max(scale, std::abs(p["value"].get<double>()));
  ASSERT_GT(scale, 0.0);
  for (size_t i = 0; i < 5; ++i) {
    const nlohmann::json& r = response["points"][i];
    const double along = (r["ux"].get<double>() + 2.0 * r["uy"].get<double>()) / std::sqrt(5.0);
    // Two solves of K u = f, each within about cond(K) eps of exact: K's entries span
    // 12 EI / L^3 ~ 1e4 lbf/ft to 4 EI / L ~ 3e6 lbf ft (cond ~ 1e4, 1e-12 of the response).
    EXPECT_NEAR(line["points"][i]["value"].get<double>(), along, 1e-11 * scale) << i;
  }
  for (const auto& [args2, expected] :
       std::vector<std::pair<std::vector<std::string>, std::string>>{
           {{"--at", "beam2@5", "--quantity", "uy"}, "--direction"},
           {{"--at", "beam2@5", "--quantity", "w", "--direction", "0,1,0"}, "--quantity"},
           {{"--at", "bay10", "--quantity", "uy", "--direction", "0,1,0"}, "MEMBER@S"},
           {{"--at", "beam2@5", "--quantity", "uy", "--direction", "0,0,0"}, "nonzero"}}) {
    std::vector<std::string> full = {"influence", model};
    full.insert(full.end(), args2.begin(), args2.end());
    const RunResult r = RunDriver(full);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
  }
  const RunResult planar = RunDriver(
      {"influence", ModelPath("cantilever.yaml"), "--at", "beam@0.5", "--direction", "0,1,0"});
  EXPECT_EQ(planar.code, 2);
  EXPECT_NE(planar.err.find("--direction is for network files"), std::string::npos) << planar.err;
}

TEST(Driver, NetworkWithAppendagesIsAskedForInWindows) {
  // The Mini-MAST file with absorbers on both beams at 15 Hz (94.25 rad/s): a count is refused
  // with the reason, windows on either side of the absorber frequency work.
  std::ifstream in(ModelPath("minimast.yaml"));
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const std::string absorbers = "    phi_a: 0.375\n    omega_a: 94.2477796\n";
  for (size_t at = yaml.find("    Ip: 0.27"); at != std::string::npos;
       at = yaml.find("    Ip: 0.27", at + absorbers.size() + 1))
    yaml.insert(at, absorbers);
  const std::string path =
      (std::filesystem::temp_directory_path() / "holzer_driver_appendage.yaml").string();
  std::ofstream(path) << yaml;
  const RunResult refused = RunDriver({"modes", path});
  EXPECT_EQ(refused.code, 2);
  EXPECT_NE(refused.err.find("appendages"), std::string::npos) << refused.err;
  const std::vector<double> below = Hz(RunJson({"modes", path, "--fmax", "10"}));
  const std::vector<double> above = Hz(RunJson({"modes", path, "--fmin", "19", "--fmax", "40"}));
  ASSERT_FALSE(below.empty());
  ASSERT_FALSE(above.empty());
  for (double f : below) EXPECT_LT(f, 10.0);
  for (double f : above) EXPECT_GT(f, 19.0);
}

TEST(Driver, NetworkModesReportDisconnectedParts) {
  // Two members sharing no node, one clamped: a note, not an error.
  const TemporaryModel model("two_parts.yaml", R"(kind: network
name: two_parts
nodes:
  - {name: a0, x: 0, y: 0, z: 0}
  - {name: a1, x: 1, y: 0, z: 0}
  - {name: b0, x: 0, y: 2, z: 0}
  - {name: b1, x: 1.5, y: 2, z: 0}
members:
  - {name: a, from: a0, to: a1, EA: 5000, GJ: 80, EIx: 1, EIy: 1.7, m: 1, Ip: 0.05}
  - {name: b, from: b0, to: b1, EA: 5000, GJ: 80, EIx: 1, EIy: 1.7, m: 1, Ip: 0.05}
supports:
  - {at: a0, type: clamped}
)");
  const std::string note =
      "the network has 2 disconnected parts; part 1 (nodes a0, a1) is held; part 2 (nodes b0, "
      "b1) is free: 6 rigid-body modes (zero frequencies)";
  const RunResult text = RunDriver({"modes", model.path(), "--count", "8"});
  EXPECT_EQ(text.code, 0) << text.err;
  EXPECT_NE(text.out.find("note: " + note + "\n"), std::string::npos) << text.out;
  const nlohmann::json doc = RunJson({"modes", model.path(), "--count", "8"});
  ASSERT_TRUE(doc.contains("note"));
  EXPECT_EQ(doc["note"], note);
  ASSERT_EQ(doc["parts"].size(), 2u);
  EXPECT_EQ(doc["parts"][0]["nodes"], nlohmann::json({"a0", "a1"}));
  EXPECT_EQ(doc["parts"][0]["rigid_body_modes"], 0);
  EXPECT_EQ(doc["parts"][1]["rigid_body_modes"], 6);
  ASSERT_EQ(doc["modes"].size(), 8u);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(doc["modes"][i]["kind"], "rigid");
  EXPECT_GT(doc["modes"][6]["hz"].get<double>(), 0.0);
  const RunResult csv = RunDriver({"modes", model.path(), "--count", "8", "--format", "csv"});
  EXPECT_EQ(csv.code, 0);
  EXPECT_EQ(csv.err, "holzer modes: note: " + note + "\n");
}

}  // namespace
}  // namespace holzer
