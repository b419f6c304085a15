// Study regression for minimast_tmm: the planar Mini-MAST frequencies against seed 001's
// PDEMOD Table 1 (the same a-priori Euler model), and the time-domain estimation.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "studies/minimast_tmm.hpp"

namespace holzer::studies {
namespace {

constexpr double kTable1Tolerance = 1e-3;  // issue 3's bar for the 3-D model, met here in 2-D
constexpr double kSigmas = 4.0;            // estimate within 4 standard deviations of truth

nlohmann::json RunJson(std::vector<std::string> args) {
  const std::string dir =
      (std::filesystem::temp_directory_path() / "holzer_minimast_tmm_test").string();
  args.insert(args.begin(), "minimast_tmm");
  args.insert(args.end(), {"--format", "json", "--output-dir", dir});
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  const int code = RunMinimastTmm(static_cast<int>(argv.size()), argv.data(), out, err);
  EXPECT_EQ(code, 0) << err.str();
  EXPECT_TRUE(std::filesystem::exists(dir + "/record.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/record.svg"));
  return nlohmann::json::parse(out.str());
}

TEST(MinimastTmm, BendingFrequenciesReproducePdemodTable1) {
  const nlohmann::json j = RunJson({});
  ASSERT_EQ(j["frequencies"].size(), 4u);
  for (const auto& f : j["frequencies"]) {
    const double hz = f["hz"], pdemod = f["pdemod_hz"];
    EXPECT_NEAR(hz / pdemod, 1.0, kTable1Tolerance) << "mode " << f["n"];
    EXPECT_NEAR(f["rad_s"].get<double>(), 2 * M_PI * hz, 1e-12 * hz);
  }
}

TEST(MinimastTmm, EverySolverRecoversTheParametersWithinTheirStandardDeviations) {
  const nlohmann::json j = RunJson({});
  ASSERT_EQ(j["estimation"].size(), 4u);
  for (const auto& run : j["estimation"]) {
    EXPECT_EQ(run["status"], "converged") << run["solver"] << ": " << run["message"];
    EXPECT_GT(run["iterations"].get<int>(), 0);
    EXPECT_GT(run["evaluations"].get<int>(), 0);
    for (const auto& p : run["parameters"]) {
      const double truth = p["truth"], estimate = p["estimate"], s = p["std"];
      ASSERT_TRUE(s > 0 && std::isfinite(s)) << p["name"];
      EXPECT_LT(std::abs(estimate - truth), kSigmas * s) << run["solver"] << " " << p["name"];
    }
  }
  // Gradient-based solvers agree to far below the statistical error.
  const auto& lm = j["estimation"][0]["parameters"];
  for (size_t r = 1; r < 3; ++r)
    for (size_t k = 0; k < lm.size(); ++k)
      EXPECT_NEAR(j["estimation"][r]["parameters"][k]["estimate"].get<double>(),
                  lm[k]["estimate"].get<double>(), 1e-3 * lm[k]["std"].get<double>());
}

TEST(MinimastTmm, BadArgumentsExitTwo) {
  std::ostringstream out, err;
  const char* argv[] = {"minimast_tmm", "--modes", "0"};
  EXPECT_EQ(RunMinimastTmm(3, argv, out, err), 2);
  const char* argv2[] = {"minimast_tmm", "--model", "/nonexistent/model.yaml"};
  EXPECT_EQ(RunMinimastTmm(3, argv2, out, err), 2);
  EXPECT_NE(err.str().find("nonexistent"), std::string::npos) << err.str();
}

}  // namespace
}  // namespace holzer::studies
