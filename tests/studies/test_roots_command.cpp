// holzer roots through RunHolzer: the viscously damped cantilever's roots and their
// derivatives in JSON against the closed form (s = -c / 2m + i sqrt(omega_n^2 - (c / 2m)^2):
// d Re s / dc = -1 / 2m), the CSV and table outputs, and exit 2 with a message for bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/studies/run_driver.hpp"

namespace holzer {
namespace {

using test::ModelPath;
using test::RunDriver;
using test::RunResult;
using test::TemporaryModel;

const char* const kViscousCantilever = R"(kind: network
name: viscous
nodes:
  - {name: root, x: 0, y: 0, z: 0}
  - {name: tip, x: 0, y: 0, z: 1}
members:
  - {name: beam, from: root, to: tip, EIx: 1, EIy: 2.3, EA: 50, GJ: 8, m: 1, Ip: 0.1,
     cx: 3, cy: 3, ref: [1, 0, 0]}
supports:
  - {at: root, type: clamped}
)";

TEST(RootsCommand, ViscousCantileverRootsAndDerivativesInJson) {
  const TemporaryModel model("viscous.yaml", kViscousCantilever);
  const std::string& path = model.path();
  const RunResult r =
      RunDriver({"roots", path, "--fmax", "10", "--wrt", "beam.c*,beam.m", "--format", "json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc.at("region").at("count"), doc.at("region").at("found"));
  int bending = 0;
  for (const nlohmann::json& q : doc.at("roots")) {
    const std::string kind = q.at("kind");
    if (kind != "bending-x" && kind != "bending-y") continue;
    ++bending;
    EXPECT_NEAR(q.at("re").get<double>(), -1.5, 1e-10) << q;
    EXPECT_NEAR(q.at("zeta").get<double>(),
                1.5 / std::hypot(q.at("re").get<double>(), q.at("im").get<double>()), 1e-12);
    // d Re s / dc of the plane's own damping is -1 / 2m; the other plane's is 0.
    const std::string own = kind == "bending-x" ? "beam.cx" : "beam.cy";
    const std::string other = kind == "bending-x" ? "beam.cy" : "beam.cx";
    EXPECT_NEAR(q.at("d_re").at(own).get<double>(), -0.5, 1e-9) << q;
    EXPECT_NEAR(q.at("d_re").at(other).get<double>(), 0.0, 1e-9) << q;
    // |s|^2 = omega_n^2 ~ 1 / m: d|s|^2 / dm = -|s|^2 / m, and Re s = -c / 2m: d Re / dm = 1.5.
    EXPECT_NEAR(q.at("d_re").at("beam.m").get<double>(), 1.5, 1e-9) << q;
    EXPECT_FALSE(q.at("defective").get<bool>());
  }
  EXPECT_GE(bending, 4);
  const RunResult csv = RunDriver({"roots", path, "--fmax", "10", "--format", "csv"});
  ASSERT_EQ(csv.code, 0) << csv.err;
  EXPECT_EQ(csv.out.rfind("n,re,im,hz,zeta,multiplicity,kind,defective,precision\n", 0), 0u);
  const RunResult table = RunDriver({"roots", path, "--fmax", "10"});
  ASSERT_EQ(table.code, 0) << table.err;
  EXPECT_NE(table.out.find("count"), std::string::npos);
}

const char* const kAbsorberBeam = R"(kind: network
name: absorbers
nodes:
  - {name: a, x: 0, y: 0, z: 0}
  - {name: b, x: 0, y: 0, z: 2}
members:
  - {name: beam, from: a, to: b, EIx: 1, EIy: 2, EA: 50, GJ: 3, m: 1, Ip: 0.5, ref: [1, 1, 0],
     phi_a: 0.3, omega_a: 20, zeta_a: 0.05}
supports:
  - {at: a, fix: [ux, uy, uz, rz]}
  - {at: b, fix: [ux, uy, uz, rz]}
)";

TEST(RootsCommand, AbsorbersRootsAreLeftOutAndSaidSo) {
  // The square around s_a = 20 (-0.05 + i sqrt(1 - 0.05^2)) in JSON and in the table; the
  // roots found outside it with d/d zeta_a; --exclude widens it.
  const TemporaryModel model("absorbers.yaml", kAbsorberBeam);
  const std::string& path = model.path();
  const RunResult r =
      RunDriver({"roots", path, "--fmax", "5", "--wrt", "beam.zeta_a", "--format", "json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc.at("region").at("count"), doc.at("region").at("found"));
  ASSERT_EQ(doc.at("excluded").size(), 1u) << doc.at("excluded");
  const nlohmann::json& e = doc.at("excluded")[0];
  EXPECT_NEAR(e.at("re").get<double>(), -1.0, 1e-12);
  EXPECT_NEAR(e.at("im").get<double>(), 20.0 * std::sqrt(1.0 - 0.0025), 1e-12);
  EXPECT_NEAR(e.at("half_width").get<double>(), 0.2, 1e-12);
  EXPECT_NE(e.at("what").get<std::string>().find("beam"), std::string::npos);
  EXPECT_GT(e.at("roots_near").get<int>(), 0);
  EXPECT_GT(doc.at("roots").size(), 10u);
  for (const nlohmann::json& q : doc.at("roots")) {
    const double re = q.at("re"), im = q.at("im");
    EXPECT_FALSE(std::abs(re + 1.0) <= 0.2 && std::abs(im - e.at("im").get<double>()) <= 0.2);
    EXPECT_TRUE(q.at("d_re").contains("beam.zeta_a")) << q;
  }
  const RunResult wide = RunDriver({"roots", path, "--fmax", "5", "--exclude", "0.05"});
  ASSERT_EQ(wide.code, 0) << wide.err;
  EXPECT_NE(wide.out.find("left out: the square"), std::string::npos) << wide.out;
  EXPECT_NE(wide.out.find("s_a = -1+19.975i"), std::string::npos) << wide.out;
  const nlohmann::json w = nlohmann::json::parse(
      RunDriver({"roots", path, "--fmax", "5", "--exclude", "0.05", "--format", "json"}).out);
  // 5 % of |s_a| = 1, grown by 10 % steps where det D cannot be followed along it.
  EXPECT_GE(w.at("excluded")[0].at("half_width").get<double>(), 1.0 - 1e-12);
  EXPECT_LE(w.at("excluded")[0].at("half_width").get<double>(), 1.4);
  for (const char* bad : {"0.5", "0", "nan"}) {
    const RunResult b = RunDriver({"roots", path, "--fmax", "5", "--exclude", bad});
    EXPECT_EQ(b.code, 2) << bad;
    EXPECT_NE(b.err.find("--exclude"), std::string::npos) << b.err;
  }
}

const char* const kTipLoop = R"(kind: network
name: loop
nodes:
  - {name: root, x: 0, y: 0, z: 0}
  - {name: tip, x: 0, y: 0, z: 1}
members:
  - {name: beam, from: root, to: tip, EIx: 1, EIy: 2.3, EA: 50, GJ: 8, m: 1, Ip: 0.1,
     cy: 0.05, cz: 0.05, crz: 0.005, ref: [1, 0, 0]}
supports:
  - {at: root, type: clamped}
actuators:
  - {name: push, at: tip, force: [1, 0, 0]}
  - {name: twist, at: tip, torque: [0, 0, 1]}
sensors:
  - {name: rate, at: tip, measures: velocity, direction: [1, 0, 0]}
  - {name: spin, at: tip, measures: angular_velocity, direction: [0, 0, 1]}
  - {name: offset, at: tip, measures: displacement, direction: [0, 1, 0]}
controllers:
  - {name: damp, actuator: push, sensor: rate, gain: 0.5}
  - {name: spin_damp, actuator: twist, sensor: spin, gain: 0.02, delay: 0.001}
)";

TEST(RootsCommand, ControllersCloseTheLoopAndSayItIsStable) {
  // Collocated rate loops: the tip dashpot's roots, all stable; d s / d gain in JSON; the
  // table's verdict; bad loops exit 2 naming the key.
  const TemporaryModel model("loop.yaml", kTipLoop);
  const std::string& path = model.path();
  const RunResult r = RunDriver(
      {"roots", path, "--fmax", "5", "--wrt", "damp.gain,spin_damp.gain", "--format", "json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc.at("region").at("count"), doc.at("region").at("found"));
  EXPECT_EQ(doc.at("unstable").get<int>(), 0);
  ASSERT_FALSE(doc.at("notes").empty());
  EXPECT_NE(doc.at("notes").back().get<std::string>().find("'spin_damp' is delayed"),
            std::string::npos)
      << doc.at("notes");
  int x_modes = 0;
  for (const nlohmann::json& q : doc.at("roots")) {
    EXPECT_LT(q.at("re").get<double>(), 0.0) << q;
    if (q.at("kind") == "bending-x") {
      ++x_modes;
      // A dashpot at the tip only removes energy: more gain, more damping (from small gains).
      EXPECT_LT(q.at("d_re").at("damp.gain").get<double>(), 0.0) << q;
    }
  }
  EXPECT_GE(x_modes, 2);
  const RunResult table = RunDriver({"roots", path, "--fmax", "5"});
  ASSERT_EQ(table.code, 0) << table.err;
  EXPECT_NE(table.out.find("stable in the region"), std::string::npos) << table.out;
  const std::string text = kTipLoop;
  const struct {
    std::string from, to, message;
  } bad[] = {
      {"sensor: rate, gain", "sensor: nothing, gain", "expected one of the sensors"},
      {"measures: velocity", "measures: speed", "expected one of displacement"},
      {"force: [1, 0, 0]}", "force: [1, 0, 0], torque: [1, 0, 0]}", "exactly one of 'force'"},
      {"gain: 0.5", "gain: .nan", "gain"},
      {"delay: 0.001", "delay: -1", "delay tau >= 0"},
      {"direction: [0, 1, 0]", "direction: [0, 0, 0]", "nonzero direction"},
  };
  for (const auto& b : bad) {
    std::string changed = text;
    const size_t at = changed.find(b.from);
    ASSERT_NE(at, std::string::npos) << b.from;
    changed.replace(at, b.from.size(), b.to);
    const TemporaryModel bad_model("loop_bad.yaml", changed);
    const RunResult e = RunDriver({"roots", bad_model.path(), "--fmax", "5"});
    EXPECT_EQ(e.code, 2) << b.to << "\n" << e.out;
    EXPECT_NE(e.err.find(b.message), std::string::npos) << e.err;
    EXPECT_NE(e.err.find("loop_bad.yaml"), std::string::npos) << e.err;
  }
}

TEST(RootsCommand, BadInputIsExitTwoWithAMessage) {
  const TemporaryModel model("viscous_bad.yaml", kViscousCantilever);
  const std::string& path = model.path();
  const struct {
    std::vector<std::string> args;
    std::string message;
  } cases[] = {
      {{"roots", path}, "--fmax"},
      {{"roots", path, "--region", "1,0,10"}, "SIGMA_MIN < SIGMA_MAX"},
      {{"roots", path, "--region", "-1,1"}, "SIGMA_MIN,SIGMA_MAX,OMEGA_MAX"},
      {{"roots", path, "--fmax", "10", "--wrt", "nothing.*"}, "--wrt"},
      {{"modes", path}, "holzer roots"},
      {{"roots", ModelPath("rail_tails.yaml"), "--fmax", "10"}, "tails"},
  };
  for (const auto& c : cases) {
    const RunResult r = RunDriver(c.args);
    EXPECT_EQ(r.code, 2) << c.args.back() << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
  }
}

}  // namespace
}  // namespace holzer
