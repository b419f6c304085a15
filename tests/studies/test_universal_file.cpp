// Universal Files of test data (core/io/universal_file.hpp), written here in the fixed columns
// of the format's definition: node coordinates (15, 2411) and mode shapes (55) read back to
// the digits written and matched to the model's nodes by coordinates; modes identified from
// FRFs (58) of a known three-mode system by peak picking (frequencies, damping ratios and
// shapes against the system's); the sensitivity report's test correlation on a Universal File;
// and every malformed file an exit 2 naming line and dataset.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Core>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "core/io/model_file.hpp"
#include "core/io/network_file.hpp"
#include "core/io/universal_file.hpp"
#include "core/network/network_modes.hpp"
#include "tests/studies/run_driver.hpp"

namespace holzer {
namespace {

using test::ModelPath;
using test::RunDriver;
using test::RunResult;

std::string Begin(int dataset) { return fmt::format("{:6d}\n{:6d}\n", -1, dataset); }
std::string End() { return fmt::format("{:6d}\n", -1); }
std::string IdLines() { return "NONE\nNONE\nNONE\nNONE\nNONE\n"; }

/// Dataset 15: label, three systems, x, y, z (4I10, 1P3E13.5).
std::string Nodes15(const std::vector<int>& labels, const std::vector<Eigen::Vector3d>& x) {
  std::string out = Begin(15);
  for (size_t i = 0; i < labels.size(); ++i)
    out += fmt::format("{:10d}{:10d}{:10d}{:10d}{:13.5E}{:13.5E}{:13.5E}\n", labels[i], 0, 0, 11,
                       x[i].x(), x[i].y(), x[i].z());
  return out + End();
}

/// Dataset 2411: (4I10) then (1P3D25.16), with Fortran's D exponents.
std::string Nodes2411(const std::vector<int>& labels, const std::vector<Eigen::Vector3d>& x) {
  std::string out = Begin(2411);
  for (size_t i = 0; i < labels.size(); ++i) {
    out += fmt::format("{:10d}{:10d}{:10d}{:10d}\n", labels[i], 1, 1, 11);
    std::string coords = fmt::format("{:25.16E}{:25.16E}{:25.16E}\n", x[i].x(), x[i].y(), x[i].z());
    for (char& c : coords)
      if (c == 'E') c = 'D';
    out += coords;
  }
  return out + End();
}

/// Dataset 55, a normal mode (analysis type 2), six real values per node.
std::string Shape55(int mode, double hz, const std::vector<int>& labels,
                    const Eigen::MatrixXd& values) {
  std::string out = Begin(55) + IdLines();
  out += fmt::format("{:10d}{:10d}{:10d}{:10d}{:10d}{:10d}\n", 1, 2, 3, 8, 2, 6);
  out += fmt::format("{:10d}{:10d}{:10d}{:10d}\n", 2, 4, 1, mode);
  out += fmt::format("{:13.5E}{:13.5E}{:13.5E}{:13.5E}\n", hz, 1.0, 0.0, 0.0);
  for (size_t i = 0; i < labels.size(); ++i) {
    out += fmt::format("{:10d}\n", labels[i]);
    for (int c = 0; c < 6; ++c) out += fmt::format("{:13.5E}", values(i, c));
    out += "\n";
  }
  return out + End();
}

/// Dataset 58, an FRF (function type 4) in double-precision complex data (type 6) on an even
/// abscissa; ordinate specific data type `ordinate` (8 displacement, 11 velocity).
std::string Frf58(int response, int response_dir, int reference, int reference_dir, double hz0,
                  double dhz, const Eigen::VectorXcd& h, int ordinate = 8) {
  std::string out = Begin(58) + IdLines();
  out += fmt::format("{:5d}{:10d}{:5d}{:10d} {:>10}{:10d}{:4d} {:>10}{:10d}{:4d}\n", 4, 1, 1, 0,
                     "NONE", response, response_dir, "NONE", reference, reference_dir);
  out += fmt::format("{:10d}{:10d}{:10d}{:13.5E}{:13.5E}{:13.5E}\n", 6, h.size(), 1, hz0, dhz, 0.0);
  out += fmt::format("{:10d}{:5d}{:5d}{:5d} {:<20} {:<20}\n", 18, 0, 0, 0, "Frequency", "Hz");
  out += fmt::format("{:10d}{:5d}{:5d}{:5d} {:<20} {:<20}\n", ordinate, 1, 0, 0, "Response", "m");
  out += fmt::format("{:10d}{:5d}{:5d}{:5d} {:<20} {:<20}\n", 13, 0, 1, 0, "Force", "N");
  out += fmt::format("{:10d}{:5d}{:5d}{:5d} {:<20} {:<20}\n", 0, 0, 0, 0, "NONE", "NONE");
  for (Eigen::Index i = 0; i < h.size(); ++i) {
    out += fmt::format("{:20.11E}{:20.11E}", h(i).real(), h(i).imag());
    if (i % 2 == 1 || i + 1 == h.size()) out += "\n";
  }
  return out + End();
}

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("holzer_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

double Mac(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return std::pow(a.dot(b), 2) / (a.squaredNorm() * b.squaredNorm());
}

TEST(UniversalFile, ShapesReadBackAndTestNodesMatchTheModelByCoordinates) {
  // The clamped Mini-MAST's first three simple modes at its two nodes, as test node labels 101
  // and 102 placed 2.2 mm from them (datasets 2411 and 55): read back to the five digits of
  // E13.5, and each label on the model node it was placed beside.
  const Network<double> net = LoadNetworkFile(ModelPath("minimast_clamped.yaml"));
  FrequencyRequest request;
  request.count = 12;
  const NetworkModes modes = ComputeNetworkModes(net, request);
  const std::vector<std::string> names = {"bay18", "bay10"};
  std::vector<int> labels;
  std::vector<Eigen::Vector3d> x;
  for (size_t i = 0; i < names.size(); ++i) {
    labels.push_back(101 + static_cast<int>(i));
    x.push_back(net.nodes[net.FindNode(names[i])].x + Eigen::Vector3d(0.002, -0.001, 0.0));
  }
  std::string text = Nodes2411(labels, x);
  std::vector<double> hz;
  std::vector<Eigen::MatrixXd> written;
  for (const NetworkMode& m : modes.modes) {
    if (m.multiplicity != 1 || hz.size() == 3) continue;
    Eigen::MatrixXd v(names.size(), 6);
    for (size_t i = 0; i < names.size(); ++i)
      v.row(i) = m.node_displacements.row(net.FindNode(names[i]));
    hz.push_back(m.omega / (2.0 * M_PI));
    written.push_back(v);
    text += Shape55(static_cast<int>(hz.size()), hz.back(), labels, v);
  }
  ASSERT_EQ(hz.size(), 3u);
  MeasuredModes test = UniversalMeasuredModes(ParseUniversalFile(text, "modes.unv"));
  ASSERT_EQ(test.hz.size(), 3u);
  ASSERT_EQ(test.sensors.size(), 12u);
  EXPECT_EQ(test.sensors[0], "101.ux");
  EXPECT_EQ(test.sensors[11], "102.rz");
  for (size_t m = 0; m < 3; ++m) {
    EXPECT_NEAR(test.hz[m], hz[m], 5e-6 * hz[m]);
    for (size_t i = 0; i < names.size(); ++i)
      for (int c = 0; c < 6; ++c)
        EXPECT_NEAR(test.shapes(i * 6 + c, m), written[m](i, c),
                    5e-6 * written[m].cwiseAbs().maxCoeff());
  }
  MatchTestNodes(net, &test);
  for (size_t i = 0; i < names.size(); ++i) EXPECT_EQ(test.sensors[i * 6 + 2], names[i] + ".uz");
  ASSERT_FALSE(test.notes.empty());
  EXPECT_NE(test.notes.back().find("largest distance 0.00224"), std::string::npos)
      << test.notes.back();
}

TEST(UniversalFile, PeakPickingFindsAKnownSystemsModes) {
  // Receptances of three modes, 11, 27.5 and 61 Hz, damping 1 %, 2 %, 0.5 %, at four sensors
  // (one measured as mobility, one along -Y), reference at sensor 1: peak picking returns the
  // frequencies to 0.1 % on a 0.1 Hz grid (measured: 5e-4), the damping ratios to 10 % (4.6 %)
  // and the shapes with MAC > 0.99999 (1 - MAC <= 5e-7; quadrature picking, the modes well
  // separated).
  const double f[3] = {11.0, 27.5, 61.0}, zeta[3] = {0.01, 0.02, 0.005};
  Eigen::MatrixXd phi(4, 3);
  phi << 1.0, 0.8, -0.3, 0.6, -0.5, 1.0, 0.3, -1.0, -0.7, -0.2, 0.4, 0.9;
  const double hz0 = 0.5, dhz = 0.1;
  const int n = 800;
  std::vector<int> dirs = {1, 3, -2, 1};
  std::string text = Nodes15({1, 2, 3, 4}, {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0),
                                            Eigen::Vector3d(2, 0, 0), Eigen::Vector3d(3, 0, 0)});
  for (int j = 0; j < 4; ++j) {
    Eigen::VectorXcd h(n);
    for (int i = 0; i < n; ++i) {
      const double w = 2.0 * M_PI * (hz0 + i * dhz);
      std::complex<double> sum = 0.0;
      for (int k = 0; k < 3; ++k) {
        const double wk = 2.0 * M_PI * f[k];
        sum +=
            phi(j, k) * phi(0, k) / std::complex<double>(wk * wk - w * w, 2.0 * zeta[k] * wk * w);
      }
      // The -Y sensor sees minus the +Y motion; the mobility is i omega times the receptance.
      h(i) = (dirs[j] < 0 ? -1.0 : 1.0) * (j == 3 ? std::complex<double>(0.0, w) * sum : sum);
    }
    text += Frf58(j + 1, dirs[j], 1, 1, hz0, dhz, h, j == 3 ? 11 : 8);
  }
  const MeasuredModes test = UniversalMeasuredModes(ParseUniversalFile(text, "frf.unv"));
  ASSERT_EQ(test.hz.size(), 3u);
  EXPECT_EQ(test.sensors[2], "3.uy");
  ASSERT_EQ(test.damping.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(test.hz[k], f[k], 1e-3 * f[k]);
    EXPECT_NEAR(test.damping[k], zeta[k], 0.1 * zeta[k]) << k;
    EXPECT_GT(Mac(test.shapes.col(k), phi.col(k)), 0.99999) << k << "\n" << test.shapes.col(k);
  }
  EXPECT_NE(test.notes[0].find("4 FRFs of reference 1.ux"), std::string::npos) << test.notes[0];
}

TEST(UniversalFile, TheReportCorrelatesAUniversalFilesModes) {
  // The CSV test's stiffened Mini-MAST given as a Universal File (15 + 55, test nodes 1 and 2
  // at the model's coordinates): every mode pairs with the model's with MAC > 0.99.
  const std::string model = ModelPath("minimast_clamped.yaml");
  Network<double> stiff = LoadNetworkFile(model);
  for (const char* p : {"beam1.GJ", "beam2.GJ"}) stiff.Parameter(p) *= 1.04;
  FrequencyRequest request;
  request.max_omega = 2.0 * M_PI * 100.0;
  const NetworkModes measured = ComputeNetworkModes(stiff, request);
  const std::vector<std::string> names = {"bay18", "bay10"};
  std::vector<Eigen::Vector3d> x;
  for (const std::string& name : names) x.push_back(stiff.nodes[stiff.FindNode(name)].x);
  std::string text = Nodes15({1, 2}, x);
  int written = 0;
  for (const NetworkMode& m : measured.modes) {
    if (m.multiplicity != 1 || m.kind != ModeKind::kTorsion || written == 2) continue;
    Eigen::MatrixXd v(names.size(), 6);
    for (size_t i = 0; i < names.size(); ++i)
      v.row(i) = m.node_displacements.row(stiff.FindNode(names[i]));
    text += Shape55(++written, m.omega / (2.0 * M_PI), {1, 2}, v);
  }
  ASSERT_EQ(written, 2);
  const std::string path = TempPath("stiff.unv");
  std::ofstream(path) << text;
  const RunResult r = RunDriver({"sensitivity", model, "--fmax", "100", "--wrt", "beam*.GJ",
                                 "--no-fd", "--test", path, "--format", "json"});
  std::filesystem::remove(path);
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json doc = nlohmann::json::parse(r.out);
  const nlohmann::json& pairs = doc.at("test").at("pairs");
  ASSERT_EQ(pairs.size(), 2u);
  for (const nlohmann::json& p : pairs) {
    EXPECT_GT(p.at("mac").get<double>(), 0.99) << p;
    EXPECT_LT(p.at("error_percent").get<double>(), -1.0) << p;  // the model is 4 % softer
  }
  EXPECT_TRUE(doc.at("test").at("comac").contains("bay18.rz"));
  EXPECT_NE(doc.at("test").at("notes")[0].get<std::string>().find("largest distance 0"),
            std::string::npos);
}

TEST(UniversalFile, MalformedFilesAreExitTwoNamingLineAndDataset) {
  const std::string model = ModelPath("minimast_clamped.yaml");
  const Eigen::VectorXcd h = Eigen::VectorXcd::Constant(4, std::complex<double>(1.0, 0.5));
  const std::string frf = Frf58(1, 1, 1, 1, 1.0, 1.0, h);
  std::string binary = frf;
  binary.replace(binary.find("    58"), 6, "   58b");
  const std::string truncated = frf.substr(0, frf.rfind("    -1"));
  const std::string direction = Frf58(1, 7, 1, 1, 1.0, 1.0, h);
  const std::string far =
      Shape55(1, 2.0, {1}, Eigen::MatrixXd::Ones(1, 6)) + Nodes15({1}, {Eigen::Vector3d(50, 0, 0)});
  const struct {
    std::string text, message;
  } cases[] = {
      {binary, "binary"},
      {truncated, "end with a line '-1'"},
      {direction, "directions +-1..6"},
      {"   -1\n   58\nNONE\n" + End(), "got the end of the dataset"},
      {frf + Frf58(1, 1, 1, 1, 1.0, 1.0, h), "once per reference"},
      {frf + Frf58(2, 1, 1, 1, 1.5, 1.0, h), "abscissa of the first"},
      {far, "farther than 1 % of the extent"},
      {Shape55(1, 2.0, {7}, Eigen::MatrixXd::Ones(1, 6)), "no node '7'"},
      {Begin(151) + "x\n" + End(), "neither"},
  };
  for (const auto& c : cases) {
    const std::string path = TempPath("bad.unv");
    std::ofstream(path) << c.text;
    const RunResult r =
        RunDriver({"sensitivity", model, "--count", "4", "--no-fd", "--test", path});
    std::filesystem::remove(path);
    EXPECT_EQ(r.code, 2) << c.text;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("--test"), std::string::npos) << r.err;
  }
}

}  // namespace
}  // namespace holzer
