// Model files (core/io): the shipped models load and give the closed-form frequencies through
// the driver; arithmetic values; every class of bad input names the file, the line and the key.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/io/model_file.hpp"
#include "studies/driver.hpp"
#include "tests/studies/run_driver.hpp"
#include "tests/support/beam_roots.hpp"

namespace holzer {
namespace {

using test::ModelPath;
using test::RunJson;

constexpr double kClosedForm = 1e-10;  // relative, issue requirement
constexpr double kArithmetic = 1e-15;  // relative: one or two roundings
constexpr double kSeedTable = 5e-4;    // relative: seed 001 prints 4 significant digits
constexpr long double kPi = 3.141592653589793238462643383279502884L;

using test::CantileverRoot;

/// The first roots of 1 + cos x cosh x + mu x (cos x sinh x - sin x cosh x) = 0 (tip mass
/// ratio mu, no rotary inertia), divided by cosh x, by a scan and bisection in long double.
std::vector<long double> TipMassRoots(long double mu, int count) {
  auto f = [mu](long double x) {
    return 1 / std::cosh(x) + std::cos(x) + mu * x * (std::cos(x) * std::tanh(x) - std::sin(x));
  };
  std::vector<long double> roots;
  long double a = 1e-3L, fa = f(a);
  for (long double b = a + 0.01L; static_cast<int>(roots.size()) < count; b += 0.01L) {
    const long double fb = f(b);
    if ((fa < 0) != (fb < 0)) {
      long double lo = a, hi = b;
      for (int it = 0; it < 100; ++it) {
        const long double mid = (lo + hi) / 2;
        ((f(mid) < 0) == (f(lo) < 0) ? lo : hi) = mid;
      }
      roots.push_back((lo + hi) / 2);
    }
    a = b;
    fa = fb;
  }
  return roots;
}

// --- the shipped models ----------------------------------------------------------------------

TEST(ModelFile, ShippedModelsLoad) {
  const Model<double> cantilever = LoadModelFile(ModelPath("cantilever.yaml"));
  EXPECT_EQ(cantilever.name, "cantilever");
  EXPECT_EQ(cantilever.units, "length: m, mass: kg, time: s, force: N");
  ASSERT_EQ(cantilever.members.size(), 1u);
  EXPECT_EQ(cantilever.members[0].name, "beam");
  EXPECT_EQ(cantilever.nodes, (std::vector<std::string>{"root", "tip"}));
  ASSERT_EQ(cantilever.supports.size(), 1u);
  EXPECT_EQ(cantilever.supports[0].kind, SupportKind::kClamped);
  EXPECT_EQ(cantilever.supports[0].node, 0);
  EXPECT_TRUE(cantilever.bodies.empty());

  const Model<double> tip_mass = LoadModelFile(ModelPath("cantilever_tip_mass.yaml"));
  ASSERT_EQ(tip_mass.bodies.size(), 1u);
  EXPECT_EQ(tip_mass.bodies[0].node, tip_mass.FindNode("tip"));
  EXPECT_EQ(tip_mass.Parameter("tip.m"), 1.0);
  EXPECT_EQ(tip_mass.Parameter("tip.J"), 0.0);

  const Model<double> minimast = LoadModelFile(ModelPath("minimast_planar.yaml"));
  EXPECT_EQ(minimast.units, "length: ft, mass: slug, time: s, force: lbf");
  EXPECT_EQ(minimast.nodes, (std::vector<std::string>{"base", "bay10", "bay18"}));
  EXPECT_NEAR(minimast.Parameter("beam1.L"), 36.8, 36.8 * kArithmetic);
  EXPECT_NEAR(minimast.Parameter("beam2.L"), 29.44, 29.44 * kArithmetic);
  EXPECT_NEAR(minimast.Parameter("beam1.L") + minimast.Parameter("beam2.L"), 66.24,
              66.24 * kArithmetic);
  EXPECT_EQ(minimast.Parameter("beam2.EI"), 27565000.0);
  EXPECT_EQ(minimast.Parameter("beam1.m"), 0.1075);
  EXPECT_NEAR(minimast.Parameter("bay10.J"), 3.391 * 0.25, 1e-15);
  EXPECT_NEAR(minimast.Parameter("tip.J"), 10.36 * 2.25, 1e-14);
  EXPECT_EQ(minimast.bodies[1].node, minimast.FindNode("bay18"));
  EXPECT_EQ(minimast.supports[0].node, minimast.FindNode("base"));
}

TEST(ModelFile, CantileverMatchesClosedForm) {
  const nlohmann::json doc = RunJson({"modes", ModelPath("cantilever.yaml"), "--count", "10"});
  ASSERT_EQ(doc["modes"].size(), 10u);
  double worst = 0;
  for (int n = 1; n <= 10; ++n) {
    const long double x = CantileverRoot(n);
    const double hz = static_cast<double>(x * x / (2 * kPi));
    const nlohmann::json& mode = doc["modes"][n - 1];
    EXPECT_EQ(mode["n"].get<int>(), n);
    EXPECT_EQ(mode["multiplicity"].get<int>(), 1);
    const double err = std::abs(mode["hz"].get<double>() - hz) / hz;
    EXPECT_LT(err, kClosedForm) << "mode " << n;
    EXPECT_NEAR(mode["rad_s"].get<double>(), static_cast<double>(x * x),
                kClosedForm * static_cast<double>(x * x));
    worst = std::max(worst, err);
  }
  RecordProperty("worst_relative_error", std::to_string(worst));
  std::cout << "cantilever modes 1-10: worst relative error " << worst << "\n";
}

TEST(ModelFile, TipMassMatchesClosedForm) {
  const nlohmann::json doc =
      RunJson({"modes", ModelPath("cantilever_tip_mass.yaml"), "--count", "5"});
  ASSERT_EQ(doc["modes"].size(), 5u);
  const std::vector<long double> roots = TipMassRoots(1.0L, 5);
  double worst = 0;
  for (int n = 0; n < 5; ++n) {
    const double hz = static_cast<double>(roots[n] * roots[n] / (2 * kPi));
    const double err = std::abs(doc["modes"][n]["hz"].get<double>() - hz) / hz;
    EXPECT_LT(err, kClosedForm) << "mode " << n + 1;
    worst = std::max(worst, err);
  }
  std::cout << "tip mass modes 1-5: worst relative error " << worst << "\n";
}

TEST(ModelFile, MiniMastPlanarMatchesSeedTable) {
  // Seed 001, Table 1, the a priori model's bending frequencies (Hz), printed to 4 digits.
  const std::vector<double> seed = {0.7577, 6.506, 28.05, 46.27, 85.65};
  const nlohmann::json doc = RunJson({"modes", ModelPath("minimast_planar.yaml"), "--count", "5"});
  ASSERT_EQ(doc["modes"].size(), 5u);
  EXPECT_EQ(doc["units"]["length"], "ft");
  EXPECT_EQ(doc["units"]["force"], "lbf");
  for (size_t n = 0; n < seed.size(); ++n) {
    const double hz = doc["modes"][n]["hz"].get<double>();
    EXPECT_NEAR(hz, seed[n], kSeedTable * seed[n]) << "bending mode " << n + 1;
    std::cout << "Mini-MAST bending " << n + 1 << ": " << hz << " Hz, seed " << seed[n] << "\n";
  }
}

// --- arithmetic ------------------------------------------------------------------------------

TEST(ModelFile, ArithmeticValues) {
  EXPECT_NEAR(EvaluateArithmetic("66.24*10/18"), 36.8, 36.8 * kArithmetic);
  EXPECT_EQ(EvaluateArithmetic("2^3*(1+1)"), 16.0);
  EXPECT_EQ(EvaluateArithmetic(" 3.391 * 0.5^2 "), 3.391 * 0.25);
  EXPECT_EQ(EvaluateArithmetic("-2^2"), -4.0);
  EXPECT_EQ(EvaluateArithmetic("2^-1"), 0.5);
  EXPECT_EQ(EvaluateArithmetic("2^3^2"), 512.0);
  EXPECT_EQ(EvaluateArithmetic("1-2-3"), -4.0);
  EXPECT_EQ(EvaluateArithmetic("12/2/3"), 2.0);
  EXPECT_EQ(EvaluateArithmetic("2.5e7"), 2.5e7);
  EXPECT_EQ(EvaluateArithmetic(".5E-1"), 0.05);
  EXPECT_EQ(EvaluateArithmetic("27565000"), 27565000.0);
  EXPECT_EQ(EvaluateArithmetic("((1))"), 1.0);
  for (const char* bad : {"1+*2", "", "abc", "(1", "1)", "1/0", "1e", "inf", "nan", "0x10", "1e999",
                          "(-1)^0.5", "2 3", "--"}) {
    EXPECT_THROW(EvaluateArithmetic(bad), std::invalid_argument) << bad;
  }
  try {
    EvaluateArithmetic("1+*2");
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("character 3"), std::string::npos) << e.what();
  }
}

// --- errors point at the file, the line and the key -------------------------------------------

/// A valid model, one line per entry (line n of the text is kLines[n - 1]).
const std::vector<std::string> kLines = {
    "name: test",         // 1
    "members:",           // 2
    "  - name: beam",     // 3
    "    from: root",     // 4
    "    to: tip",        // 5
    "    L: 1",           // 6
    "    EI: 1",          // 7
    "    m: 1",           // 8
    "bodies:",            // 9
    "  - name: mass",     // 10
    "    at: tip",        // 11
    "    m: 1",           // 12
    "supports:",          // 13
    "  - at: root",       // 14
    "    type: clamped",  // 15
};

/// kLines with line `line` (1-based) replaced by `text` (several lines allowed) or, with
/// text == nullptr, removed.
std::string Edit(int line, const char* text) {
  std::string out;
  for (size_t i = 0; i < kLines.size(); ++i) {
    if (static_cast<int>(i) + 1 == line) {
      if (text) out += std::string(text) + "\n";
    } else {
      out += kLines[i] + "\n";
    }
  }
  return out;
}

/// Parses yaml as "inline.yaml" and checks the ModelFileError: line, key, and that the message
/// names the file, the line and the key and contains fragment.
void ExpectError(const std::string& yaml, int line, const std::string& key,
                 const std::string& fragment) {
  try {
    ParseModel(yaml, "inline.yaml");
    ADD_FAILURE() << "no error for\n" << yaml;
  } catch (const ModelFileError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.source(), "inline.yaml") << what;
    EXPECT_EQ(e.line(), line) << what;
    EXPECT_EQ(e.key(), key) << what;
    EXPECT_EQ(what.rfind("inline.yaml:" + std::to_string(line) + ":", 0), 0u) << what;
    EXPECT_NE(what.find(key), std::string::npos) << what;
    EXPECT_NE(what.find(fragment), std::string::npos) << what << "\n  lacks: " << fragment;
    const std::invalid_argument& base = e;  // callers may catch std::invalid_argument
    EXPECT_EQ(std::string(base.what()), what);
  }
}

TEST(ModelFileErrors, TheBaseModelIsValid) {
  const Model<double> model = ParseModel(Edit(0, nullptr), "dir/inline.yaml");
  EXPECT_EQ(model.name, "test");
  EXPECT_EQ(model.bodies.size(), 1u);
  // Without `name:` the file stem names the model.
  EXPECT_EQ(ParseModel(Edit(1, nullptr), "dir/my_beam.yaml").name, "my_beam");
}

TEST(ModelFileErrors, UnknownKeys) {
  ExpectError(Edit(7, "    EIx: 1"), 7, "members[0].EIx",
              "expected one of the keys name, type, from, to, L, EI, m, k, F0, G for a member of "
              "type euler_bernoulli");
  ExpectError(Edit(7, "    EIx: 1"), 7, "members[0].EIx", "did you mean 'EI'?");
  ExpectError(Edit(2, "member:"), 2, "member", "did you mean 'members'?");
  ExpectError(Edit(12, "    mass: 1"), 12, "bodies[0].mass", "unknown key 'mass'");
  ExpectError(Edit(15, "    kind: clamped"), 15, "supports[0].kind", "at, type");
  ExpectError(Edit(1, "name: test\nunits: {length: m, lenght: kg}"), 2, "units.lenght",
              "did you mean 'length'?");
}

TEST(ModelFileErrors, RepeatedKeys) {
  ExpectError(Edit(7, "    EI: 1\n    EI: 2"), 8, "members[0].EI", "first given at line 7");
}

TEST(ModelFileErrors, MissingRequiredKeys) {
  // A missing key is reported at the start of the mapping that lacks it.
  ExpectError(Edit(8, nullptr), 3, "members[0].m", "expected the required key 'm'");
  ExpectError(Edit(4, nullptr), 3, "members[0].from", "required key 'from'");
  ExpectError(Edit(11, nullptr), 10, "bodies[0].at", "required key 'at'");
  ExpectError(Edit(15, nullptr), 14, "supports[0].type", "required key 'type'");
  ExpectError("name: x\nbodies: []\n", 1, "members", "required key 'members'");
  ExpectError("members: []\n", 1, "members", "expected a non-empty list of members");
}

TEST(ModelFileErrors, WrongTypes) {
  ExpectError(Edit(6, "    L: [1, 2]"), 6, "members[0].L", "expected a number, got a list");
  ExpectError(Edit(7, "    EI:"), 7, "members[0].EI", "expected a number, got nothing");
  ExpectError("name: x\nmembers: beam\n", 2, "members", "expected a list of members, got 'beam'");
  ExpectError("members:\n  - {name: b, from: a, to: c, L: 1, EI: 1, m: 1}\nbodies:\n  - mass\n", 4,
              "bodies[0]", "expected a body (a mapping with name, at, m");
  ExpectError(Edit(5, "    to: {a: 1}"), 5, "members[0].to", "expected a node name");
  ExpectError("- 1\n- 2\n", 1, "", "expected a mapping at the top level");
  ExpectError(Edit(1, "holzer: 2"), 1, "holzer", "expected schema version 1, got '2'");
  ExpectError(Edit(1, "units: SI"), 1, "units", "expected a mapping such as");
  ExpectError(Edit(15, "    type: clampd"), 15, "supports[0].type",
              "expected a support kind (clamped, pinned, sliding, free), got 'clampd'");
  ExpectError(Edit(3, "  - name: beam\n    type: timoshenko"), 4, "members[0].type",
              "expected a member type (euler_bernoulli), got 'timoshenko'");
  ExpectError(Edit(3, "  - name: beam.1"), 3, "members[0].name",
              "made of letters, digits, '_' and '-'");
  ExpectError(Edit(7, "    EI: 1+*2"), 7, "members[0].EI", "character 3 of '1+*2'");
}

TEST(ModelFileErrors, DuplicateNames) {
  ExpectError(Edit(10, "  - name: beam"), 10, "bodies[0].name",
              "expected a name unique among members and bodies, got 'beam', already used at "
              "line 3");
  ExpectError(Edit(8,
                   "    m: 1\n  - name: beam\n    from: tip\n    to: end\n    L: 1\n"
                   "    EI: 1\n    m: 1"),
              9, "members[1].name", "already used at line 3");
}

TEST(ModelFileErrors, NodesNoMemberTouches) {
  ExpectError(Edit(11, "    at: tipp"), 11, "bodies[0].at",
              "expected a node that a member touches (root, tip), got 'tipp'");
  ExpectError(Edit(14, "  - at: middle"), 14, "supports[0].at", "got 'middle'");
  ExpectError(Edit(5, "    to: root"), 5, "members[0].to", "expected a node other than from");
  // Two bodies or two supports at one node.
  ExpectError(Edit(12, "    m: 1\n  - name: other\n    at: tip\n    m: 2"), 14, "bodies[1].at",
              "at most one body per node");
  ExpectError(Edit(15, "    type: clamped\n  - at: root\n    type: pinned"), 16, "supports[1].at",
              "at most one support per node");
  // A declared node list: member ends must be listed, listed nodes must be used.
  ExpectError(Edit(1, "nodes:\n  - name: root\n  - name: tip\n  - name: spare"), 4, "nodes[2].name",
              "'spare' that no member touches");
  ExpectError(Edit(1, "nodes:\n  - name: root"), 6, "members[0].to",
              "expected a node listed under nodes (root), got 'tip'");
  ExpectError(Edit(1, "nodes:\n  - {name: root, x: 0}"), 2, "nodes[0].x",
              "coordinates x, y, z are not supported yet");
  const Model<double> declared =
      ParseModel(Edit(1, "nodes:\n  - name: tip\n  - name: root"), "inline.yaml");
  EXPECT_EQ(declared.nodes, (std::vector<std::string>{"tip", "root"}));
}

TEST(ModelFileErrors, ValuesRejectedByValidate) {
  ExpectError(Edit(7, "    EI: -1"), 7, "members[0].EI", "expected a finite value > 0");
  ExpectError(Edit(6, "    L: 0"), 6, "members[0].L", "expected a finite value > 0");
  ExpectError(Edit(8, "    m: 2-3"), 8, "members[0].m", "expected a finite value >= 0");
  ExpectError(Edit(12, "    m: -1"), 12, "bodies[0].m", "expected a finite value >= 0");
  ExpectError(Edit(12, "    m: 1\n    J: -0.5"), 13, "bodies[0].J", "expected a finite value >= 0");
}

TEST(ModelFileErrors, YamlSyntax) {
  ExpectError(Edit(6, "    L: [1, 2"), 7, "", "expected valid YAML, got a syntax error");
  ExpectError(Edit(7, "      EI: 1"), 7, "", "syntax error");
  ExpectError(Edit(15, "    type: clamped\n---\nname: second"), 17, "",
              "expected one YAML document");
  ExpectError("", 1, "", "got an empty document");
  ExpectError("# nothing but a comment\n", 1, "", "got an empty document");
}

TEST(ModelFileErrors, MissingOrUnreadableFile) {
  const std::string missing = "/nonexistent/holzer/model.yaml";
  try {
    LoadModelFile(missing);
    ADD_FAILURE() << "no error";
  } catch (const ModelFileError& e) {
    EXPECT_EQ(e.line(), 0);
    EXPECT_EQ(std::string(e.what()).rfind(missing + ": ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("no file"), std::string::npos) << e.what();
  }
  const std::string directory = HOLZER_MODELS_DIR;
  try {
    LoadModelFile(directory);
    ADD_FAILURE() << "no error";
  } catch (const ModelFileError& e) {
    EXPECT_NE(std::string(e.what()).find(directory), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("a directory"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace holzer
