// Estimation files (optim/estimation_file.hpp) and `holzer estimate`: the built-in Mini-MAST
// file is the study's improved problem (same unknowns, bounds and residuals), the driver's
// estimate is the study's, and bad files are refused with the file, line and key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/io/model_file.hpp"
#include "optim/estimation_file.hpp"
#include "optim/levenberg_marquardt.hpp"
#include "studies/driver.hpp"
#include "studies/minimast_estimation.hpp"
#include "tests/studies/run_driver.hpp"

namespace holzer {
namespace {

using test::ModelPath;
using test::RunDriver;
using test::RunResult;

TEST(EstimationFile, MiniMastFileIsTheStudysImprovedProblem) {
  const optim::NetworkEstimationData file =
      optim::LoadEstimationFile(ModelPath("minimast_estimation.yaml"));
  const optim::NetworkEstimationData study = studies::MinimastEstimationData(true);
  ASSERT_EQ(file.parameters.size(), study.parameters.size());
  for (size_t j = 0; j < study.parameters.size(); ++j) {
    EXPECT_EQ(file.parameters[j].name, study.parameters[j].name);
    EXPECT_NEAR(file.parameters[j].prior / study.parameters[j].prior, 1.0, 1e-15);
    EXPECT_NEAR(file.parameters[j].sigma / study.parameters[j].sigma, 1.0, 1e-15);
    EXPECT_NEAR(file.parameters[j].lower / study.parameters[j].lower, 1.0, 1e-15);
    EXPECT_NEAR(file.parameters[j].upper / study.parameters[j].upper, 1.0, 1e-15);
  }
  ASSERT_EQ(file.map.size(), study.map.size());
  ASSERT_EQ(file.frequencies.size(), study.frequencies.size());
  ASSERT_EQ(file.statics.size(), study.statics.size());
  // The same residuals (priors, frequencies, static) at the prior and 2 sigmas away from it.
  const optim::NetworkEstimationProblem a(file), b(study);
  ASSERT_EQ(a.NumResiduals(), b.NumResiduals());
  Eigen::VectorXd x(study.parameters.size());
  for (double shift : {0.0, 2.0}) {
    for (size_t j = 0; j < study.parameters.size(); ++j)
      x(j) = study.parameters[j].prior + shift * study.parameters[j].sigma * (j % 2 ? 1 : -1);
    Eigen::VectorXd ra, rb;
    std::string error;
    ASSERT_TRUE(a.Residuals(x, ra, &error)) << error;
    ASSERT_TRUE(b.Residuals(x, rb, &error)) << error;
    EXPECT_LT((ra - rb).cwiseAbs().maxCoeff(), 1e-9) << "shift " << shift;
  }
}

TEST(EstimationFile, DriverEstimateIsTheStudysEstimate) {
  const RunResult r =
      RunDriver({"estimate", ModelPath("minimast_estimation.yaml"), "--format", "json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const optim::Estimate e = optim::SolveLevenbergMarquardt(
      optim::NetworkEstimationProblem(studies::MinimastEstimationData(true)));
  ASSERT_TRUE(e.report.Converged());
  ASSERT_EQ(j.at("parameters").size(), static_cast<size_t>(e.x.size()));
  for (int i = 0; i < e.x.size(); ++i) {
    const auto& p = j.at("parameters")[i];
    // Two runs of Levenberg-Marquardt on the same problem written twice (a file, code) stop
    // where the cost no longer falls by 1e-14 of itself, within ~1e-7 standard deviations of
    // the optimum (4.5e-7 measured; "converged" itself allows a Gauss-Newton step of 1e-4):
    // the estimates agree in those units, not to a fixed relative 1e-9 (1e-9 of a parameter
    // known to 9 % is 1e-8 of its standard deviation).
    EXPECT_LT(std::abs(p.at("estimate").get<double>() - e.x(i)) / e.standard_deviation(i), 1e-6)
        << i;
    EXPECT_NEAR(p.at("std").get<double>() / e.standard_deviation(i), 1.0, 1e-6) << i;
  }
  EXPECT_NEAR(j.at("cost").get<double>() / e.report.final_cost, 1.0, 1e-9);
  ASSERT_EQ(j.at("modes").size(), 10u);
  double sum = 0.0;
  for (const auto& m : j.at("modes"))
    sum += std::pow(m.at("model_hz").get<double>() / m.at("measured_hz").get<double>() - 1.0, 2);
  EXPECT_NEAR(j.at("rms_percent").get<double>(), 100.0 * std::sqrt(sum / 10.0), 1e-12);
  EXPECT_EQ(j.at("statics").size(), 1u);
  EXPECT_EQ(j.at("correlation").size(), static_cast<size_t>(e.x.size()));
}

/// A small valid file on the clamped Mini-MAST; each case below breaks one line of it.
const char* kValid = R"(kind: estimation
model: minimast_clamped.yaml
unknowns:
  - {name: EI, prior: 27565000, rel_sigma: 0.02, lower: 2e7, upper: 4e7, sets: [beam1.EIx, beam1.EIy]}
  - name: r18
    prior: 1.5
    sigma: 0.06
    lower: 1
    upper: 2
    sets: [{parameter: body3.Jxx, powers: {r18: 2}, coefficient: 10.36}, {parameter: body3.Jyy, powers: {r18: 2}, coefficient: 10.36}]
frequencies:
  - {mode: bending, order: 1, hz: 0.864, rel_sigma: 0.01}
statics:
  - {loads: [{at: bay18, force: [100, 0, 0]}], at: bay18, dof: ux, measured: 0.35, sigma: 0.01}
)";

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

TEST(EstimationFile, ValidFileParses) {
  const optim::NetworkEstimationData d =
      optim::ParseEstimation(kValid, "valid.yaml", HOLZER_MODELS_DIR);
  ASSERT_EQ(d.parameters.size(), 2u);
  EXPECT_DOUBLE_EQ(d.parameters[0].sigma, 0.02 * 27565000);
  EXPECT_DOUBLE_EQ(d.parameters[1].sigma, 0.06);
  ASSERT_EQ(d.map.size(), 4u);
  EXPECT_EQ(d.map[2].target, "body3.Jxx");
  EXPECT_DOUBLE_EQ(d.map[2].coefficient, 10.36);
  ASSERT_EQ(d.map[2].factors.size(), 1u);
  EXPECT_EQ(d.map[2].factors[0].first, 1);
  EXPECT_DOUBLE_EQ(d.map[2].factors[0].second, 2.0);
  ASSERT_EQ(d.statics.size(), 1u);
  EXPECT_EQ(d.statics[0].node, 2);
  EXPECT_DOUBLE_EQ(d.statics[0].loads[0].load(0), 100.0);
  EXPECT_TRUE(d.priors_in_cost);
  EXPECT_TRUE(d.frequencies[0].shape.empty());
  // A measured shape: components at nodes and DOFs.
  const optim::NetworkEstimationData shaped = optim::ParseEstimation(
      Replace(kValid, "rel_sigma: 0.01}",
              "rel_sigma: 0.01, shape: [{at: bay18, dof: ux, value: 1}, {at: bay10, dof: ux, "
              "value: 0.4}]}"),
      "shaped.yaml", HOLZER_MODELS_DIR);
  ASSERT_EQ(shaped.frequencies[0].shape.size(), 2u);
  EXPECT_EQ(shaped.frequencies[0].shape[1].node, 1);
  EXPECT_EQ(shaped.frequencies[0].shape[1].dof, 0);
  EXPECT_DOUBLE_EQ(shaped.frequencies[0].shape[1].value, 0.4);
  try {
    optim::ParseEstimation(Replace(kValid, "rel_sigma: 0.01}",
                                   "rel_sigma: 0.01, shape: [{at: bay18, dof: vz, value: 1}]}"),
                           "bad.yaml", HOLZER_MODELS_DIR);
    ADD_FAILURE() << "a shape with dof vz was accepted";
  } catch (const ModelFileError& e) {
    EXPECT_EQ(e.key(), "frequencies[0].shape[0].dof") << e.what();
  }
}

TEST(EstimationFile, BadFilesNameFileLineAndKey) {
  struct Case {
    std::string from, to;
    int line;
    std::string key, detail;
  };
  const std::vector<Case> cases = {
      {"kind: estimation", "kind: network", 1, "kind", "expected 'estimation'"},
      {"minimast_clamped.yaml", "nowhere.yaml", 0, "", "nowhere.yaml"},
      {"beam1.EIy]", "beam1.EIz]", 4, "unknowns[0].sets[1]", "expected a parameter of the model"},
      {"rel_sigma: 0.02, lower", "rel_sigma: 0.02, sigma: 3, lower", 4, "unknowns[0]",
       "exactly one of 'sigma' and 'rel_sigma'"},
      {"sigma: 0.06", "sigma: -0.06", 7, "unknowns[1].sigma", "standard deviation > 0"},
      {"prior: 1.5", "prior_value: 1.5", 6, "unknowns[1].prior_value", "unknown key"},
      {"powers: {r18: 2}", "powers: {r19: 2}", 10, "unknowns[1].sets[0].powers.r19",
       "(the unknowns) in powers"},
      {"{name: EI,", "{name: r18,", 5, "unknowns[1].name", "unique unknown names"},
      {"mode: bending", "mode: twist", 12, "frequencies[0].mode", "bending, torsion or axial"},
      {"order: 1", "order: 1.5", 12, "frequencies[0].order", "integer order >= 1"},
      {"at: bay18, dof", "at: bay19, dof", 14, "statics[0].at", "expected a node of the model"},
      {"dof: ux", "dof: uw", 14, "statics[0].dof", "ux, uy, uz, rx, ry or rz"},
      {"force: [100, 0, 0]", "force: [100, 0]", 14, "statics[0].loads[0].force", "three numbers"},
  };
  for (const Case& c : cases) {
    try {
      optim::ParseEstimation(Replace(kValid, c.from, c.to), "bad.yaml", HOLZER_MODELS_DIR);
      ADD_FAILURE() << "accepted: " << c.to;
    } catch (const ModelFileError& e) {
      if (c.line > 0) {
        EXPECT_EQ(e.source(), "bad.yaml") << c.to;
        EXPECT_EQ(e.line(), c.line) << c.to << ": " << e.what();
        EXPECT_EQ(e.key(), c.key) << c.to << ": " << e.what();
      }
      EXPECT_NE(std::string(e.what()).find(c.detail), std::string::npos) << e.what();
    }
  }
  // No measurement at all.
  std::string none = Replace(kValid,
                             "frequencies:\n  - {mode: bending, order: 1, hz: 0.864, "
                             "rel_sigma: 0.01}\n",
                             "");
  none = none.substr(0, none.find("statics:"));
  EXPECT_THROW(optim::ParseEstimation(none, "none.yaml", HOLZER_MODELS_DIR), ModelFileError);
}

TEST(EstimationFile, DriverRefusesBadInputWithExitTwo) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "holzer_estimate";
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(ModelPath("minimast_clamped.yaml"), dir / "minimast_clamped.yaml",
                             std::filesystem::copy_options::overwrite_existing);
  const std::string bad = (dir / "bad.yaml").string(), good = (dir / "good.yaml").string();
  std::ofstream(bad) << Replace(kValid, "mode: bending", "mode: twist");
  const std::string unbounded = (dir / "unbounded.yaml").string();
  std::ofstream(good) << kValid;
  std::ofstream(unbounded) << Replace(kValid, ", lower: 2e7, upper: 4e7", "");
  RunResult r = RunDriver({"estimate", bad});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(bad + ":12:"), std::string::npos) << r.err;
  // --starts needs finite bounds (EI has none here) and Levenberg-Marquardt.
  r = RunDriver({"estimate", unbounded, "--starts", "3"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("finite bounds"), std::string::npos) << r.err;
  EXPECT_EQ(RunDriver({"estimate", good, "--starts", "3", "--solver", "ipopt"}).code, 2);
  EXPECT_EQ(RunDriver({"estimate", good, "--solver", "simplex"}).code, 2);
  // The small problem itself solves with each solver and with multistart, to one estimate.
  r = RunDriver({"estimate", good, "--starts", "3"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("multistart: 4 of 4 local solves reached the best"), std::string::npos)
      << r.out;
  std::vector<double> ei;
  for (const char* solver : {"lm", "ipopt", "nlopt"}) {
    r = RunDriver({"estimate", good, "--solver", solver, "--format", "json"});
    ASSERT_EQ(r.code, 0) << solver << ": " << r.err;
    ei.push_back(nlohmann::json::parse(r.out).at("parameters")[0].at("estimate").get<double>());
  }
  EXPECT_NEAR(ei[1] / ei[0], 1.0, 1e-6);
  EXPECT_NEAR(ei[2] / ei[0], 1.0, 1e-5);
}

}  // namespace
}  // namespace holzer
