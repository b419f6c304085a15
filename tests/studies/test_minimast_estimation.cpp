// Study regression for minimast_estimation: the stages run in the paper's order, the a-priori
// stage reproduces the a-priori model (Table 1 within 0.1 % for the Euler stages' modes), each
// estimate lowers the misfit of its data, the posterior is tighter than the prior, the reported
// RMS is the one of the printed modes, and the JSON has the issue's shape.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "studies/minimast_estimation.hpp"

namespace holzer::studies {
namespace {

double Rms(const EstimationStage& s) {
  double sum = 0.0;
  for (const EstimationModeRow& m : s.modes)
    sum += std::pow((m.model_hz - m.measured_hz) / m.measured_hz, 2);
  return 100.0 * std::sqrt(sum / s.modes.size());
}

TEST(MinimastEstimation, StagesFollowThePaperAndImproveTheirFit) {
  const std::vector<EstimationStage> stages = RunMinimastEstimationStages();
  ASSERT_EQ(stages.size(), 4u);
  // Stage 1 is the a-priori Euler model: seed 001 Table 1 (bending 1 0.7577, torsion 1 3.941,
  // bending 2 6.506 Hz, ...) within 0.1 % (the clamped base stands for the 1e9 slug body).
  const double table1[] = {0.7577, 3.941, 6.506, 20.41, 28.05, 42.61, 46.27, 60.30, 82.80, 85.65};
  ASSERT_EQ(stages[0].modes.size(), 10u);
  for (int k = 0; k < 10; ++k)
    EXPECT_NEAR(stages[0].modes[k].model_hz / table1[k], 1.0, 1e-3) << stages[0].modes[k].kind;
  for (const EstimationParameterRow& p : stages[0].parameters) EXPECT_EQ(p.estimate, p.prior);
  // Each estimate fits its data better than the a-priori model does, and is more certain.
  EXPECT_LT(stages[1].rms_percent, stages[0].rms_percent);
  EXPECT_LT(stages[2].rms_era_percent, stages[1].rms_era_percent);
  for (size_t s = 1; s < stages.size(); ++s)
    EXPECT_NEAR(stages[s].rms_percent, Rms(stages[s]), 1e-9);
  for (size_t s = 1; s <= 2; ++s) {  // the Bayesian stages
    // The posterior is at least as certain as the prior (data only add information).
    const std::vector<EstimationParameterRow>& prior =
        stages[0].parameters;  // the 9 shared unknowns
    for (size_t j = 0; j < stages[s].parameters.size() && j < prior.size(); ++j)
      EXPECT_LE(stages[s].parameters[j].std, prior[j].std * (1.0 + 1e-9))
          << stages[s].parameters[j].name;
    // A correlation matrix: unit diagonal, entries in [-1, 1].
    const auto& c = stages[s].correlation;
    ASSERT_EQ(c.size(), stages[s].parameters.size());
    for (size_t i = 0; i < c.size(); ++i) {
      EXPECT_NEAR(c[i][i], 1.0, 1e-12);
      for (double v : c[i]) EXPECT_LE(std::abs(v), 1.0 + 1e-12);
    }
  }
  // The least-RMS diagnostic keeps every unknown within 3 prior sigmas, and fits the ERA set
  // at least as well as the a-priori model it starts from (which lies inside those bounds).
  for (const EstimationParameterRow& p : stages[3].parameters)
    EXPECT_LE(std::abs(p.prior_sigmas), 3.0 + 1e-9) << p.name;
  std::vector<double> prior_model;
  for (const EstimationModeRow& m : stages[3].modes) prior_model.push_back(m.prior_model_hz);
  double prior_sum = 0.0;
  for (size_t k = 0; k < prior_model.size(); ++k)
    prior_sum += std::pow(prior_model[k] / stages[3].modes[k].measured_hz - 1.0, 2);
  EXPECT_LT(stages[3].rms_percent, 100.0 * std::sqrt(prior_sum / prior_model.size()));
}

TEST(MinimastEstimation, JsonHasTheIssuesShape) {
  const std::string svg =
      (std::filesystem::temp_directory_path() / "holzer_minimast_estimation.svg").string();
  const std::vector<std::string> args = {"minimast_estimation", "--format", "json", "--svg", svg};
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  const int code = RunMinimastEstimation(static_cast<int>(argv.size()), argv.data(), out, err);
  const nlohmann::json j = nlohmann::json::parse(out.str());
  // Exit 0 exactly when the issue's requirement is met, 1 (with the reason) otherwise.
  EXPECT_EQ(code, j.at("requirement_met").get<bool>() ? 0 : 1) << err.str();
  ASSERT_EQ(j.at("stages").size(), 4u);
  for (const auto& s : j.at("stages")) {
    for (const char* key : {"name", "data", "rms_percent", "parameters", "modes"})
      EXPECT_TRUE(s.contains(key)) << key;
    for (const auto& p : s.at("parameters"))
      for (const char* key : {"name", "prior", "estimate", "std", "prior_sigmas"})
        EXPECT_TRUE(p.contains(key)) << key;
    ASSERT_EQ(s.at("modes").size(), 10u);
    for (const auto& m : s.at("modes"))
      for (const char* key : {"kind", "measured_hz", "model_hz"}) EXPECT_TRUE(m.contains(key));
  }
  EXPECT_TRUE(std::filesystem::exists(svg));
  const char* bad[] = {"minimast_estimation", "--format", "xml"};
  std::ostringstream o2, e2;
  EXPECT_EQ(RunMinimastEstimation(3, bad, o2, e2), 2);
}

}  // namespace
}  // namespace holzer::studies
