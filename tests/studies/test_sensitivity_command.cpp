// holzer sensitivity through RunHolzer: the elasticity identities of a uniform cantilever
// (EI +1/2, m -1/2, L -2 for every mode), the finite-difference column, the Fisher
// information's rank, the three report files of --output (self-contained HTML, JSON, CSV) and
// the exit codes of bad input.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Core>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "core/io/network_file.hpp"
#include "core/network/network_modes.hpp"
#include "core/network/network_response.hpp"
#include "tests/studies/run_driver.hpp"

namespace holzer {
namespace {

using test::ModelPath;
using test::RunDriver;
using test::RunResult;

/// A legacy VTK POLYDATA file (ASCII) read token by token: points, lines, point vectors.
struct VtkPolyData {
  std::vector<Eigen::Vector3d> points;
  std::vector<std::vector<int>> lines;
  std::map<std::string, std::vector<Eigen::Vector3d>> vectors;
};
VtkPolyData ReadVtk(const std::filesystem::path& path) {
  std::ifstream file(path);
  std::string header, title, format, keyword, type;
  std::getline(file, header);
  std::getline(file, title);
  std::getline(file, format);
  EXPECT_EQ(header, "# vtk DataFile Version 3.0") << path;
  EXPECT_EQ(format, "ASCII") << path;
  VtkPolyData out;
  size_t n = 0;
  while (file >> keyword) {
    if (keyword == "DATASET") {
      file >> type;
      EXPECT_EQ(type, "POLYDATA");
    } else if (keyword == "POINTS") {
      file >> n >> type;
      out.points.resize(n);
      for (Eigen::Vector3d& p : out.points) file >> p.x() >> p.y() >> p.z();
    } else if (keyword == "LINES") {
      size_t count = 0, size = 0;
      file >> count >> size;
      for (size_t l = 0; l < count; ++l) {
        int k = 0;
        file >> k;
        std::vector<int> line(k);
        for (int& i : line) file >> i;
        out.lines.push_back(line);
      }
    } else if (keyword == "POINT_DATA") {
      file >> n;
    } else if (keyword == "VECTORS") {
      std::string name;
      file >> name >> type;
      std::vector<Eigen::Vector3d>& v = out.vectors[name];
      v.resize(n);
      for (Eigen::Vector3d& p : v) file >> p.x() >> p.y() >> p.z();
    } else {
      ADD_FAILURE() << "unexpected keyword " << keyword << " in " << path;
      break;
    }
  }
  return out;
}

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
  // The VTK files, read back by a reader of the legacy format's own: the network's points
  // sampled along each member, and each mode's displacements there equal to the mode's field
  // (NetworkModeAtPoints) and, at the members' ends, to its node displacements.
  const Network<double> net = LoadNetworkFile(ModelPath("minimast.yaml"));
  FrequencyRequest request;
  request.max_omega = 2.0 * M_PI * 30.0;
  const NetworkModes computed = ComputeNetworkModes(net, request);
  ASSERT_EQ(computed.modes.size(), modes);
  const VtkPolyData geometry = ReadVtk(dir / "network.vtk");
  ASSERT_EQ(geometry.lines.size(), net.members.size());
  for (size_t i = 0; i < modes; ++i) {
    const VtkPolyData v = ReadVtk(dir / fmt::format("mode_{:02d}.vtk", i + 1));
    ASSERT_EQ(v.points.size(), geometry.points.size());
    ASSERT_EQ(v.vectors.at("displacement").size(), v.points.size());
    std::vector<NetworkMemberPoint> at;
    for (size_t m = 0; m < v.lines.size(); ++m) {
      const MemberGeometry<double> g = Geometry(net, static_cast<int>(m));
      const std::vector<int>& line = v.lines[m];
      for (size_t k = 0; k < line.size(); ++k) {
        const double s = g.L * static_cast<double>(k) / static_cast<double>(line.size() - 1);
        at.push_back({static_cast<int>(m), s, -1});
        const Eigen::Vector3d x = g.end_a + (g.end_b - g.end_a) * (s / g.L);
        EXPECT_LT((v.points[line[k]] - x).norm(), 1e-12 * g.L);
      }
    }
    const Eigen::MatrixXd q = NetworkModeAtPoints(net, computed.modes[i], at);
    const double scale = q.leftCols(3).cwiseAbs().maxCoeff();
    const double rotation_scale = q.middleCols(3, 3).cwiseAbs().maxCoeff();
    EXPECT_GT(scale + rotation_scale, 0.0);
    for (size_t p = 0; p < at.size(); ++p) {
      EXPECT_LE((v.vectors.at("displacement")[p] - q.row(p).head<3>().transpose()).norm(),
                1e-12 * scale)
          << "mode " << i + 1 << " point " << p;
      EXPECT_LE((v.vectors.at("rotation")[p] - q.row(p).segment<3>(3).transpose()).norm(),
                1e-12 * rotation_scale)
          << "mode " << i + 1 << " point " << p;
    }
    for (size_t m = 0; m < v.lines.size(); ++m) {
      const int a = net.members[m].node_a, b = net.members[m].node_b;
      const Eigen::Vector3d ua = computed.modes[i].node_displacements.row(a).head<3>();
      const Eigen::Vector3d ub = computed.modes[i].node_displacements.row(b).head<3>();
      EXPECT_LE((v.vectors.at("displacement")[v.lines[m].front()] - ua).norm(), 1e-9 * scale);
      EXPECT_LE((v.vectors.at("displacement")[v.lines[m].back()] - ub).norm(), 1e-9 * scale);
    }
  }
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
