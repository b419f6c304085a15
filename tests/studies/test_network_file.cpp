// Network model files: the Mini-MAST file equals the built-in model, and bad input is reported
// with file, line, key and what was expected.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <sstream>
#include <string>

#include "core/io/network_file.hpp"
#include "core/network/network_operator.hpp"
#include "core/network/reference_networks.hpp"
#include "studies/minimast_pdemod.hpp"
#include "tests/support/beam_roots.hpp"

namespace holzer {
namespace {

const std::string kModels = HOLZER_MODELS_DIR;

TEST(NetworkFile, MiniMastFileEqualsTheBuiltInModel) {
  const Network<double> file = LoadNetworkFile(kModels + "/minimast.yaml");
  const Network<double> built = MiniMastNetwork();
  ASSERT_EQ(file.ParameterNames(), built.ParameterNames());
  for (const std::string& name : built.ParameterNames())
    EXPECT_DOUBLE_EQ(file.Parameter(name), built.Parameter(name)) << name;
  EXPECT_EQ(file.units, built.units);
  EXPECT_TRUE(IsNetworkText("kind: network\nmembers: []\n"));
  EXPECT_FALSE(IsNetworkText("members: []\n"));
}

const char* const kGood = R"(kind: network
nodes:
  - {name: a, x: 0, y: 0, z: 0}
  - {name: b, x: 1, y: 0, z: 0}
members:
  - {name: beam, from: a, to: b, EA: 1, GJ: 1, EIx: 1, EIy: 1, m: 1, Ip: 1}
supports:
  - {at: a, type: clamped}
)";

std::string ErrorOf(const std::string& text) {
  try {
    ParseNetwork(text, "model.yaml");
  } catch (const ModelFileError& e) {
    return e.what();
  }
  return "no error";
}

TEST(NetworkFile, GoodFileParsesWithDefaults) {
  const Network<double> net = ParseNetwork(kGood, "model.yaml");
  EXPECT_EQ(net.name, "model");
  ASSERT_EQ(net.members.size(), 1u);
  // Default reference vector for a member along x: global y.
  EXPECT_EQ(net.members[0].ref, Eigen::Vector3d::UnitY());
  ASSERT_EQ(net.supports.size(), 1u);
  for (bool f : net.supports[0].fixed) EXPECT_TRUE(f);
  EXPECT_EQ(net.Parameter("beam.kx"), 0.0);
  // The foundation keys, each its own parameter.
  const std::string on_foundation = std::string(kGood).replace(
      std::string(kGood).find("Ip: 1}"), 6, "Ip: 1, kx: 2, ky: 3, kz: 4, krz: 5, Gx: 6, Gy: 7}");
  const Network<double> bed = ParseNetwork(on_foundation, "model.yaml");
  const char* const keys[] = {"kx", "ky", "kz", "krz", "Gx", "Gy"};
  for (int i = 0; i < 6; ++i)
    EXPECT_EQ(bed.Parameter(std::string("beam.") + keys[i]), 2.0 + i) << keys[i];
}

TEST(NetworkFile, BadInputNamesLineKeyAndExpectation) {
  auto replace = [](std::string text, const std::string& from, const std::string& to) {
    text.replace(text.find(from), from.size(), to);
    return text;
  };
  struct Case {
    std::string text, expected;
  };
  const Case cases[] = {
      {replace(kGood, "EA: 1", "EAx: 1"), "model.yaml:6:"},
      {replace(kGood, "EA: 1", "EAx: 1"), "unknown key 'EAx' (did you mean 'EA'?)"},
      {replace(kGood, "EA: 1, ", ""), "members[0].EA: expected the required key 'EA'"},
      {replace(kGood, "to: b", "to: c"), "expected one of the nodes a, b, got 'c'"},
      {replace(kGood, "EIx: 1", "EIx: -1"), "model.yaml:6:"},
      {replace(kGood, "EIx: 1", "EIx: -1"), "expected EIx > 0"},
      {replace(kGood, "Ip: 1}", "Ip: 1, kz: -3}"), "expected kz >= 0"},
      {replace(kGood, "Ip: 1}", "Ip: 1, kGAy: 5, Gy: 1}"), "foundation ky / Gy with Timoshenko"},
      {replace(kGood, "type: clamped", "type: welded"), "expected clamped, pinned or free"},
      {replace(kGood, "type: clamped", "fix: [ux, uq]"), "expected DOF names among ux"},
      {replace(kGood, "Ip: 1}", "Ip: 1, ref: [1, 0, 0]}"), "reference vector not along"},
      {replace(kGood, "Ip: 1}", "Ip: 1, ref: [1, 0]}"), "expected a list of three numbers"},
      {replace(kGood, "x: 1,", "x: 0,"), "expected end points apart"},
      {replace(kGood, "kind: network", "kind: planar"), "kind: expected 'network'"},
      {std::string(kGood) + "bodies:\n  - {name: beam, at: a, m: 1}\n", "expected a unique name"},
      {std::string(kGood) + "bodies:\n  - {name: w, at: a, m: 1, Jxx: 1, Jyy: 1, Jxy: 5}\n",
       "positive semi-definite inertia tensor"},
      {std::string(kGood) + "supports:\n", "expected each key once"},
      {"solve: [uy, rq]\n" + std::string(kGood), "expected DOF names among ux"},
      {"solve: []\n" + std::string(kGood), "expected at least one DOF to solve"},
      // A plane network needs the properties of its solved motions, and only those.
      {"solve: [uy, rz]\n" + replace(kGood, "EIx: 1, ", ""), "expected EIx > 0"},
      {"solve: [ux, uy, uz]\n" + std::string(kGood), "lies out of the plane"},
      {std::string(kGood) + "tails:\n  - {name: t, at: b, direction: [1, 0, 0], EA: 1, GJ: 1, "
                            "EIx: 1, EIy: 1, m: 1, Ip: 1, F0: 2}\n",
       "unknown key 'F0'"},
      {std::string(kGood) + "tails:\n  - {name: t, at: b, EA: 1, GJ: 1, EIx: 1, EIy: 1, m: 1, "
                            "Ip: 1}\n",
       "tails[0].direction: expected the required key 'direction'"},
  };
  for (const Case& c : cases) {
    const std::string error = ErrorOf(c.text);
    EXPECT_NE(error.find(c.expected), std::string::npos)
        << "expected '" << c.expected << "' in: " << error;
  }
}

TEST(NetworkFile, PlaneNetworkSolvesItsPlaneWithItsPlanesProperties) {
  // A cantilever along x solved in (uy, rz): bending along e_x = y (EIx) and m only; the Euler
  // cantilever's roots, nothing else.
  const Network<double> net = ParseNetwork(R"(kind: network
solve: [uy, rz]
nodes:
  - {name: a, x: 0, y: 0, z: 0}
  - {name: b, x: 2, y: 0, z: 0}
members:
  - {name: beam, from: a, to: b, EIx: 3, m: 0.5}
supports:
  - {at: a, type: clamped}
)",
                                           "plane.yaml");
  EXPECT_EQ(net.solved, (std::array<bool, 6>{false, true, false, false, false, true}));
  FrequencyRequest request;
  request.count = 12;
  const FrequencyResult r = NetworkNaturalFrequencies(net, request);
  ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  ASSERT_EQ(r.omega.size(), 12u);
  for (int n = 1; n <= 12; ++n) {
    const double x = static_cast<double>(test::CantileverRoot(n));
    EXPECT_NEAR(r.omega[n - 1] / (x * x * std::sqrt(3.0 / (0.5 * 16.0))), 1.0, 1e-10) << n;
  }
}

TEST(MinimastPdemod, StudyMeetsTable1WithinATenthOfAPercent) {
  std::ostringstream out, err;
  const char* argv[] = {"minimast_pdemod", "--format", "json"};
  const int code = studies::RunMinimastPdemod(3, argv, out, err);
  EXPECT_EQ(code, 0) << out.str() << err.str();
  const std::string text = out.str();
  EXPECT_NE(text.find("\"table1_matched\": 15"), std::string::npos) << text;
  EXPECT_NE(text.find("\"kind\": \"axial\""), std::string::npos);
  EXPECT_NE(text.find("\"kind\": \"rigid\""), std::string::npos);
  std::ostringstream out2, err2;
  const char* bad[] = {"minimast_pdemod", "--model", "/nonexistent.yaml"};
  EXPECT_EQ(studies::RunMinimastPdemod(3, bad, out2, err2), 2);
  EXPECT_NE(err2.str().find("no file at this path"), std::string::npos);
}

}  // namespace
}  // namespace holzer
