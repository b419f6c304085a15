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
  // 9 node coordinates, 2 members x 29 section properties (8 of them damping), 3 bodies x 10.
  EXPECT_EQ(parameters, 97u);
  // CSV: a header and one row per mode and parameter.
  EXPECT_EQ(static_cast<size_t>(std::count(csv.begin(), csv.end(), '\n')), 1 + modes * parameters);
  // HTML: every figure inline (a heat map, the MAC, a drawing per mode, a tornado per mode
  // with elasticities, the posterior correlations), nothing
  // fetched: no script, no external reference.
  size_t svgs = 0;
  for (size_t at = html.find("<svg"); at != std::string::npos; at = html.find("<svg", at + 1))
    ++svgs;
  size_t ranked = 0;
  for (const nlohmann::json& mode : doc.at("modes")) ranked += !mode.at("rank").empty();
  EXPECT_GT(ranked, 5u);
  const size_t correlations = doc.at("identifiability").at("rank").get<int>() > 0 ? 1 : 0;
  EXPECT_EQ(svgs, 2 + modes + ranked + correlations);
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

/// The modes (columns) of a network at sensors NODE.DOF, as a measured modes CSV with the given
/// frequencies, written to a temporary file.
std::string WriteMeasured(const std::string& file, const std::vector<std::string>& sensors,
                          const std::vector<double>& hz, const Eigen::MatrixXd& shapes) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("holzer_" + std::to_string(::getpid()) + "_" + file))
                               .string();
  std::ofstream out(path);
  out << "# synthetic test\nhz";
  for (const std::string& s : sensors) out << "," << s;
  out << "\n";
  for (size_t m = 0; m < hz.size(); ++m) {
    out << fmt::format("{:.17g}", hz[m]);
    for (Eigen::Index k = 0; k < shapes.rows(); ++k) out << fmt::format(",{:.17g}", shapes(k, m));
    out << "\n";
  }
  return path;
}

TEST(SensitivityCommand, TestCorrelationPairsAStiffenedModelsModes) {
  // "Measured": the clamped Mini-MAST with both beams' torsional and axial stiffness 4 % higher,
  // its first two torsion and two axial modes at four sensors, scaled and sign-flipped as a
  // test would give them. The report pairs each with the model's same mode (MAC > 0.99), its error
  // is minus the stiffness's share (elasticity e: f_model / f_test - 1 ~ -e 4 %), and the change of
  // the parameters that would close it alone is the error over their elasticity.
  const std::string model = ModelPath("minimast_clamped.yaml");
  Network<double> stiff = LoadNetworkFile(model);
  for (const char* p : {"beam1.GJ", "beam2.GJ", "beam1.EA", "beam2.EA"}) stiff.Parameter(p) *= 1.04;
  FrequencyRequest request;
  request.max_omega = 2.0 * M_PI * 100.0;
  const NetworkModes measured = ComputeNetworkModes(stiff, request);
  const std::vector<std::string> sensors = {"bay18.uz", "bay18.rz", "bay10.uz", "bay10.rz"};
  std::vector<double> hz;
  std::vector<Eigen::VectorXd> columns;
  int torsion = 0, axial = 0;  // two of each: four sensors see them independently
  for (const NetworkMode& m : measured.modes) {
    if (m.multiplicity != 1) continue;
    if (!(m.kind == ModeKind::kTorsion && ++torsion <= 2) &&
        !(m.kind == ModeKind::kAxial && ++axial <= 2))
      continue;
    hz.push_back(m.omega / (2.0 * M_PI));
    Eigen::VectorXd v(sensors.size());
    for (size_t k = 0; k < sensors.size(); ++k) {
      const size_t dot = sensors[k].rfind('.');
      const int node = stiff.FindNode(sensors[k].substr(0, dot));
      ASSERT_GE(node, 0) << sensors[k];
      const int c = NodeDofIndex(sensors[k].substr(dot + 1));
      ASSERT_GE(c, 0) << sensors[k];
      v(k) = m.node_displacements(node, c);
    }
    columns.push_back((hz.size() % 2 ? -3.7 : 0.2) * v);
  }
  ASSERT_EQ(hz.size(), 4u);
  Eigen::MatrixXd shapes(sensors.size(), hz.size());
  for (size_t m = 0; m < hz.size(); ++m) shapes.col(m) = columns[m];
  const std::string path = WriteMeasured("stiff.csv", sensors, hz, shapes);
  const RunResult r =
      RunDriver({"sensitivity", model, "--fmax", "100", "--wrt",
                 "beam*.GJ,beam*.EA,beam*.Ip,beam*.m", "--test", path, "--format", "json"});
  std::filesystem::remove(path);
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json doc = nlohmann::json::parse(r.out);
  const nlohmann::json& pairs = doc.at("test").at("pairs");
  ASSERT_EQ(pairs.size(), hz.size());
  for (const nlohmann::json& p : pairs) {
    const int j = p.at("model").get<int>() - 1;
    const nlohmann::json& mode = doc.at("modes")[j];
    EXPECT_GT(p.at("mac").get<double>(), 0.99);
    EXPECT_NEAR(p.at("model_hz").get<double>(), mode.at("hz").get<double>(), 0.0);
    // First order: f_model / f_test - 1 = -(sum of the stiffnesses' elasticities) * 4 %.
    double share = 0.0;
    for (const char* q : {"beam1.GJ", "beam2.GJ", "beam1.EA", "beam2.EA"})
      share += mode.at("elasticity").at(q).get<double>();
    EXPECT_NEAR(p.at("error_percent").get<double>() / 100.0, 1.0 / std::pow(1.04, share) - 1.0,
                2e-3 * share)
        << p;
  }
  for (const auto& [sensor, comac] : doc.at("test").at("comac").items())
    EXPECT_GT(comac.get<double>(), 0.95) << sensor;
  const nlohmann::json& x = doc.at("test").at("cross_orthogonality");
  ASSERT_EQ(x.size(), hz.size());
  for (size_t a = 0; a < x.size(); ++a) EXPECT_GT(x[a][a].get<double>(), 0.97);
}

TEST(SensitivityCommand, AMeasuredModesFileWithAnErrorIsExitTwoNamingLineAndColumn) {
  const std::string model = ModelPath("minimast.yaml");
  const struct {
    std::string text, message;
  } cases[] = {
      {"freq,bay18.ux\n1,2\n", "header"},           {"hz,bay18.uq\n1,2\n", "DOF one of ux"},
      {"hz,bay18.ux\n1,2,3\n", "expected 2 cells"}, {"hz,bay18.ux\n-1,2\n", "frequency in Hz > 0"},
      {"hz,bay18.ux\n1,abc\n", "finite number"},    {"hz,nowhere.ux\n1,2\n", "no node 'nowhere'"},
  };
  for (const auto& c : cases) {
    const std::string path = (std::filesystem::temp_directory_path() /
                              ("holzer_" + std::to_string(::getpid()) + "_bad.csv"))
                                 .string();
    std::ofstream(path) << c.text;
    const RunResult r =
        RunDriver({"sensitivity", model, "--count", "8", "--no-fd", "--test", path});
    std::filesystem::remove(path);
    EXPECT_EQ(r.code, 2) << c.text;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("--test"), std::string::npos) << r.err;
  }
}

TEST(SensitivityCommand, CompareMatchesTheFreeModelsModesWithTheClampedOnes) {
  // The free Mini-MAST on its 1e9-slug base and the clamped one have the same elastic modes:
  // each simple elastic mode of the first has MAC > 0.9999 with the second's mode of the same
  // frequency (to 1e-4), at the three nodes both have.
  const RunResult r =
      RunDriver({"sensitivity", ModelPath("minimast.yaml"), "--fmax", "60", "--no-fd", "--compare",
                 ModelPath("minimast_clamped.yaml"), "--format", "json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json doc = nlohmann::json::parse(r.out);
  const nlohmann::json& c = doc.at("compare");
  EXPECT_EQ(c.at("model").get<std::string>(), "minimast_clamped");
  EXPECT_EQ(c.at("common_nodes").get<int>(), 3);
  int checked = 0;
  for (size_t i = 0; i < doc.at("modes").size(); ++i) {
    const nlohmann::json& mode = doc.at("modes")[i];
    if (mode.at("multiplicity").get<int>() != 1 || mode.at("hz").get<double>() == 0.0) continue;
    const nlohmann::json& row = c.at("mac")[i];
    size_t best = 0;
    for (size_t j = 1; j < row.size(); ++j)
      if (row[j].get<double>() > row[best].get<double>()) best = j;
    EXPECT_GT(row[best].get<double>(), 0.9999) << i;
    EXPECT_NEAR(c.at("hz")[best].get<double>() / mode.at("hz").get<double>(), 1.0, 1e-4) << i;
    ++checked;
  }
  EXPECT_GE(checked, 3);
  const RunResult bad = RunDriver({"sensitivity", ModelPath("minimast.yaml"), "--count", "8",
                                   "--no-fd", "--compare", ModelPath("cantilever.yaml")});
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("--compare"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("no node of model 'minimast'"), std::string::npos) << bad.err;
}

TEST(SensitivityCommand, ShapeAtThePlanarCantileversTipIsTwoOverRootML) {
  // The unit-mass cantilever's tip deflection is 2 / sqrt(m L) for every mode (phi(L) = 2 of
  // the shape normalised to int phi^2 = L): independent of EI, d/dm = -1 / (2 m) of it.
  const RunResult r =
      RunDriver({"sensitivity", ModelPath("cantilever.yaml"), "--count", "4", "--wrt",
                 "beam.EI,beam.m", "--shape-at", "beam@1", "--format", "json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json doc = nlohmann::json::parse(r.out);
  for (const nlohmann::json& mode : doc.at("modes")) {
    bool seen = false;
    for (const nlohmann::json& e : mode.at("shape")) {
      if (e.at("dof").get<std::string>() != "uy") continue;
      seen = true;
      EXPECT_NEAR(std::abs(e.at("value").get<double>()), 2.0, 1e-12);
      const double w = e.at("value").get<double>();
      EXPECT_NEAR(e.at("d").at("beam.EI").get<double>(), 0.0, 1e-12);
      EXPECT_NEAR(e.at("d").at("beam.m").get<double>(), -w / 2.0, 1e-12);
      EXPECT_NEAR(e.at("fd").at("beam.m").get<double>(), -w / 2.0, 1e-9);
    }
    EXPECT_TRUE(seen);
  }
  for (const char* bad : {"nosuch@1", "tip"}) {
    const RunResult b =
        RunDriver({"sensitivity", ModelPath("cantilever.yaml"), "--count", "2", "--shape-at", bad});
    EXPECT_EQ(b.code, 2) << bad;
    EXPECT_NE(b.err.find("--shape-at"), std::string::npos) << b.err;
  }
}

TEST(SensitivityCommand, StaticTipDeflectionIsPLCubedOverThreeEI) {
  // w = P L^3 / (3 EI): elasticities EI -1, L +3, m 0, the differences beside them.
  const RunResult r = RunDriver({"sensitivity", ModelPath("cantilever.yaml"), "--count", "2",
                                 "--wrt", "beam.EI,beam.L,beam.m", "--static-force", "tip=0,2,0",
                                 "--deflection", "tip.uy", "--format", "json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json out = nlohmann::json::parse(r.out).at("static").at("outputs")[0];
  EXPECT_NEAR(out.at("value").get<double>(), 2.0 / 3.0, 1e-14);
  EXPECT_NEAR(out.at("elasticity").at("beam.EI").get<double>(), -1.0, 1e-12);
  EXPECT_NEAR(out.at("elasticity").at("beam.L").get<double>(), 3.0, 1e-12);
  EXPECT_NEAR(out.at("elasticity").at("beam.m").get<double>(), 0.0, 1e-14);
  for (const char* p : {"beam.EI", "beam.L"})
    EXPECT_NEAR(out.at("fd").at(p).get<double>() / out.at("d").at(p).get<double>(), 1.0, 1e-9) << p;
  for (const std::vector<std::string>& bad :
       {std::vector<std::string>{"--deflection", "tip.uy"},
        std::vector<std::string>{"--static-force", "tip=0,1,0", "--deflection", "tip.uq"},
        std::vector<std::string>{"--static-force", "beam@0.5=0,1,0", "--deflection", "tip.uy"}}) {
    std::vector<std::string> args = {"sensitivity", ModelPath("cantilever.yaml"), "--count", "2"};
    args.insert(args.end(), bad.begin(), bad.end());
    const RunResult b = RunDriver(args);
    EXPECT_EQ(b.code, 2) << bad.back();
    EXPECT_TRUE(b.err.find("--deflection") != std::string::npos ||
                b.err.find("--static-force") != std::string::npos)
        << b.err;
  }
}

TEST(SensitivityCommand, TipReceptancePeaksOfTheCantilever) {
  // The unit cantilever's tip receptance: residue phi(L)^2 = 4 / (m L) in every mode, so the
  // driving point's generalised mass is m L / 4; the single-mode peak 4 / (m L) / (2 zeta
  // sqrt(1 - zeta^2) omega^2) with omega^2 ~ EI / (m L^4) has elasticities EI -1, L +3, m 0.
  // The tip moves with L (a node is a member's end b): d r / dL = -4 / (m L^2), as the
  // re-solved differences say. Maxwell: the residue from mid-span to the tip is the one from the
  // tip to mid-span.
  const double zeta = 0.02;
  const RunResult r =
      RunDriver({"sensitivity", ModelPath("cantilever.yaml"), "--count", "4", "--wrt",
                 "beam.EI,beam.L,beam.m", "--frf", "tip.uy,tip.uy", "--frf", "beam@0.5.uy,tip.uy",
                 "--frf", "tip.uy,beam@0.5.uy", "--zeta", "0.02", "--format", "json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json doc = nlohmann::json::parse(r.out);
  const nlohmann::json& channels = doc.at("transfers").at("channels");
  ASSERT_EQ(channels.size(), 3u);
  EXPECT_EQ(channels[0].at("channel").get<std::string>(), "tip.uy -> tip.uy");
  ASSERT_EQ(channels[0].at("peaks").size(), 4u);
  for (size_t i = 0; i < 4; ++i) {
    const nlohmann::json& p = channels[0].at("peaks")[i];
    const double w = 2.0 * M_PI * doc.at("modes")[i].at("hz").get<double>();
    EXPECT_NEAR(p.at("residue").get<double>(), 4.0, 1e-12);
    EXPECT_NEAR(p.at("generalised_mass").get<double>(), 0.25, 1e-12);
    EXPECT_NEAR(p.at("peak").get<double>() * 2.0 * zeta * std::sqrt(1.0 - zeta * zeta) * w * w, 4.0,
                1e-11);
    EXPECT_NEAR(p.at("peak_hz").get<double>(), w * std::sqrt(1.0 - 2.0 * zeta * zeta) / (2 * M_PI),
                1e-12 * w);
    const nlohmann::json& e = p.at("peak_elasticity");
    EXPECT_NEAR(e.at("beam.EI").get<double>(), -1.0, 1e-11);
    EXPECT_NEAR(e.at("beam.L").get<double>(), 3.0, 1e-11);
    EXPECT_NEAR(e.at("beam.m").get<double>(), 0.0, 1e-11);
    for (const char* q : {"beam.L", "beam.m"}) {
      EXPECT_NEAR(p.at("d_residue").at(q).get<double>(), -4.0, 1e-11) << q;
      EXPECT_NEAR(p.at("fd_d_residue").at(q).get<double>(), -4.0, 1e-8) << q;
    }
    EXPECT_NEAR(p.at("d_generalised_mass").at("beam.m").get<double>(), 0.25, 1e-12);
    const nlohmann::json& a = channels[1].at("peaks")[i];
    const nlohmann::json& b = channels[2].at("peaks")[i];
    EXPECT_NEAR(a.at("residue").get<double>(), b.at("residue").get<double>(), 1e-13);
    EXPECT_NEAR(a.at("d_residue").at("beam.L").get<double>(),
                b.at("d_residue").at("beam.L").get<double>(), 1e-12);
    EXPECT_NEAR(a.at("fd_d_residue").at("beam.EI").get<double>(),
                a.at("d_residue").at("beam.EI").get<double>(), 1e-8);
  }
  for (const std::vector<std::string>& bad :
       {std::vector<std::string>{"--frf", "tip.uy"},
        std::vector<std::string>{"--frf", "tip.uq,tip.uy"},
        std::vector<std::string>{"--frf", "nowhere.uy,tip.uy"},
        std::vector<std::string>{"--frf", "tip.uy,tip.uy", "--zeta", "0.7"}}) {
    std::vector<std::string> args = {"sensitivity", ModelPath("cantilever.yaml"), "--count", "2"};
    args.insert(args.end(), bad.begin(), bad.end());
    const RunResult b = RunDriver(args);
    EXPECT_EQ(b.code, 2) << bad.back();
    EXPECT_TRUE(b.err.find("--frf") != std::string::npos ||
                b.err.find("--zeta") != std::string::npos)
        << b.err;
  }
}

TEST(SensitivityCommand, ADampedModelsReportListsItsRootsAndTheirDampingSensitivities) {
  // cantilever_damped: viscous cx = cy = 0.3 per length and Kelvin-Voigt eta = 1e-3 on a
  // uniform beam are Rayleigh damping for the y plane (the tip dashpot acts along x): its
  // roots have zeta = cy / (2 m |s|) + eta |s| / 2, and the two shares are the elasticities of
  // zeta with respect to cy and eta (summing to 1).
  const RunResult r =
      RunDriver({"sensitivity", ModelPath("cantilever_damped.yaml"), "--fmax", "6", "--wrt",
                 "beam.cy,beam.eta,beam.EIy", "--no-fd", "--format", "json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json doc = nlohmann::json::parse(r.out);
  const nlohmann::json& damped = doc.at("damped");
  EXPECT_EQ(damped.at("count"), damped.at("found"));
  int seen = 0;
  for (const nlohmann::json& q : damped.at("roots")) {
    if (q.at("kind") != "bending-y") continue;
    ++seen;
    const double a = std::hypot(q.at("re").get<double>(), q.at("im").get<double>());
    const double viscous = 0.3 / (2.0 * a), kelvin = 1e-3 * a / 2.0;
    EXPECT_NEAR(q.at("zeta").get<double>(), viscous + kelvin, 1e-12) << q;
    const nlohmann::json& e = q.at("zeta_elasticity");
    EXPECT_NEAR(e.at("beam.cy").get<double>(), viscous / (viscous + kelvin), 1e-8) << q;
    EXPECT_NEAR(e.at("beam.eta").get<double>(), kelvin / (viscous + kelvin), 1e-8) << q;
  }
  EXPECT_GE(seen, 1);
}

TEST(SensitivityCommand, FiniteDifferencesOnAStatedSample) {
  // --fd-sample 2: the two parameters with the largest elasticities (beam.L, then one of
  // beam.EI and beam.m, all 1/2 in size) are differenced, four re-solves each; the rest stay
  // exact only.
  const nlohmann::json doc =
      test::RunJson({"sensitivity", ModelPath("cantilever.yaml"), "--count", "3", "--wrt",
                     "beam.L,beam.EI,beam.m", "--fd-sample", "2"});
  ASSERT_FALSE(doc.empty());
  const nlohmann::json& fd = doc.at("finite_differences");
  EXPECT_EQ(fd.at("parameters").get<int>(), 2);
  EXPECT_EQ(fd.at("solves").get<int>(), 8);
  EXPECT_EQ(fd.at("compared").get<int>(), 6);
  for (const nlohmann::json& mode : doc.at("modes")) {
    EXPECT_FALSE(mode.at("fd_agreement").at("beam.L").is_null());
    int null = 0;
    for (const char* p : {"beam.EI", "beam.m"}) null += mode.at("fd_agreement").at(p).is_null();
    EXPECT_EQ(null, 1);
  }
  const RunResult bad =
      RunDriver({"sensitivity", ModelPath("cantilever.yaml"), "--fd-sample", "0"});
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("--fd-sample"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace holzer
