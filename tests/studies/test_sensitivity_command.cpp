// holzer sensitivity through RunHolzer: the elasticity identities of a uniform cantilever
// (EI +1/2, m -1/2, L -2 for every mode), the finite-difference column, the Fisher
// information's rank, the three report files of --output (self-contained HTML, JSON, CSV) and
// the exit codes of bad input.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "tests/studies/run_driver.hpp"

namespace holzer {
namespace {

using test::ModelPath;
using test::RunDriver;
using test::RunResult;

std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

TEST(SensitivityCommand, CantileverElasticitiesAreTheScalingExponents) {
  const RunResult r = RunDriver({"sensitivity", ModelPath("cantilever.yaml"), "--wrt",
                                 "beam.L,beam.EI,beam.m", "--count", "6", "--format", "json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json doc = nlohmann::json::parse(r.out);
  ASSERT_EQ(doc.at("modes").size(), 6u);
  for (const nlohmann::json& mode : doc.at("modes")) {
    const nlohmann::json& e = mode.at("elasticity");
    EXPECT_NEAR(e.at("beam.L").get<double>(), -2.0, 1e-12);
    EXPECT_NEAR(e.at("beam.EI").get<double>(), 0.5, 1e-12);
    EXPECT_NEAR(e.at("beam.m").get<double>(), -0.5, 1e-12);
    EXPECT_EQ(mode.at("rank")[0].get<std::string>(), "beam.L");
    for (const char* p : {"beam.L", "beam.EI", "beam.m"})
      EXPECT_LT(mode.at("fd_agreement").at(p).get<double>(), 1e-8) << p;
  }
  // Every frequency is one function of EI / (m L^4): a frequency test sees one direction.
  EXPECT_EQ(doc.at("identifiability").at("rank").get<int>(), 1);
  EXPECT_EQ(doc.at("finite_differences").at("compared").get<int>(), 18);
}

TEST(SensitivityCommand, OutputWritesASelfContainedPageAndTheTables) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("holzer_sensitivity_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const RunResult r = RunDriver(
      {"sensitivity", ModelPath("minimast.yaml"), "--fmax", "30", "--output", dir.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("written:"), std::string::npos);
  const std::string html = ReadFile(dir / "report.html");
  const nlohmann::json doc = nlohmann::json::parse(ReadFile(dir / "report.json"));
  const std::string csv = ReadFile(dir / "report.csv");
  const size_t modes = doc.at("modes").size(), parameters = doc.at("parameters").size();
  EXPECT_GT(modes, 10u);
  EXPECT_EQ(parameters, 81u);
  // CSV: a header and one row per mode and parameter.
  EXPECT_EQ(static_cast<size_t>(std::count(csv.begin(), csv.end(), '\n')), 1 + modes * parameters);
  // HTML: every figure inline (a heat map, the MAC, a drawing per mode and a tornado per mode
  // with elasticities), nothing
  // fetched: no script, no external reference.
  size_t svgs = 0;
  for (size_t at = html.find("<svg"); at != std::string::npos; at = html.find("<svg", at + 1))
    ++svgs;
  size_t ranked = 0;
  for (const nlohmann::json& mode : doc.at("modes")) ranked += !mode.at("rank").empty();
  EXPECT_GT(ranked, 5u);
  EXPECT_EQ(svgs, 2 + modes + ranked);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("src="), std::string::npos);
  EXPECT_EQ(html.find("href="), std::string::npos);
  EXPECT_NE(html.find("directional derivatives"), std::string::npos);  // its repeated roots
  // The differences agree with the exact derivatives on the 3-D Mini-MAST.
  EXPECT_GT(doc.at("finite_differences").at("compared").get<int>(), 90);
  EXPECT_LT(doc.at("finite_differences").at("worst_agreement").get<double>(), 1e-8);
  std::filesystem::remove_all(dir);
}

TEST(SensitivityCommand, BadInputIsExitTwoWithAMessage) {
  const std::string model = ModelPath("cantilever.yaml");
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const Case cases[] = {
      {{"--wrt", "bam.*"}, "'bam.*' matches no parameter"},
      {{"--sigma", "0"}, "--sigma: expected a relative standard deviation > 0"},
      {{"--fd-step", "0.5"}, "--fd-step: expected a relative step in (0, 1e-2]"},
      {{"--fmax", "-1"}, "--fmax"},
      {{"--format", "pdf"}, "--format"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = {"sensitivity", model};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const RunResult r = RunDriver(args);
    EXPECT_EQ(r.code, 2) << c.message;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
  }
}

}  // namespace
}  // namespace holzer
