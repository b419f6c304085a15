// holzer frf through RunHolzer: a mass on a spring and dashpot with a rate loop, force to
// displacement, against G = 1 / (k - M w^2 + i (c + g) w) closed and without g open, in JSON
// and CSV, with dG/d gain = -i w G^2; bad requests are exit 2 naming the option.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/studies/run_driver.hpp"

namespace holzer {
namespace {

using test::RunDriver;
using test::RunResult;
using test::TemporaryModel;

const char* const kLoop = R"(kind: network
name: sdof
solve: [uz]
nodes:
  - {name: ground, x: 0, y: 0, z: 0}
  - {name: mass, x: 0, y: 0, z: 1}
members:
  - {name: rod, from: ground, to: mass, EA: 300, m: 0}
bodies:
  - {name: body, at: mass, m: 2}
springs:
  - {name: dashpot, at: mass, cz: 0.8}
supports:
  - {at: ground, type: clamped}
actuators:
  - {name: push, at: mass, force: [0, 0, 1]}
sensors:
  - {name: z, at: mass, measures: displacement, direction: [0, 0, 1]}
  - {name: rate, at: mass, measures: velocity, direction: [0, 0, 1]}
controllers:
  - {name: loop, actuator: push, sensor: rate, gain: 3}
)";

TEST(FrfCommand, MassSpringDashpotLoopClosedAndOpen) {
  const TemporaryModel model("frf.yaml", kLoop);
  const std::string& path = model.path();
  for (const bool open : {false, true}) {
    std::vector<std::string> args = {"frf",   path,        "--from",   "push",     "--to",
                                     "z",     "--fmax",    "10",       "--points", "7",
                                     "--wrt", "loop.gain", "--format", "json"};
    if (open) args.push_back("--open-loop");
    const RunResult r = RunDriver(args);
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json doc = nlohmann::json::parse(r.out);
    EXPECT_EQ(doc.at("loop"), open ? "open" : "closed");
    ASSERT_EQ(doc.at("points").size(), 7u);
    for (const nlohmann::json& p : doc.at("points")) {
      const double w = 2.0 * M_PI * p.at("hz").get<double>();
      const std::complex<double> iw(0.0, w);
      const std::complex<double> g = 1.0 / (300.0 - 2.0 * w * w + iw * (0.8 + (open ? 0.0 : 3.0)));
      const std::complex<double> got(p.at("re").get<double>(), p.at("im").get<double>());
      EXPECT_LT(std::abs(got - g), 1e-12 * std::abs(g)) << p;
      // Closed: dG/dg = -i w G^2; open: the gain does not enter.
      const std::complex<double> d(p.at("d_re").at("loop.gain").get<double>(),
                                   p.at("d_im").at("loop.gain").get<double>());
      const std::complex<double> exact = open ? 0.0 : -iw * g * g;
      EXPECT_LT(std::abs(d - exact), 1e-9 * std::abs(g * g) * w) << p;
    }
  }
  const RunResult csv = RunDriver({"frf", path, "--from", "push", "--to", "rate", "--fmax", "10",
                                   "--points", "3", "--format", "csv"});
  ASSERT_EQ(csv.code, 0) << csv.err;
  EXPECT_EQ(csv.out.rfind("hz,re,im,abs,phase_deg\n", 0), 0u) << csv.out;
  const struct {
    std::vector<std::string> args;
    std::string message;
  } bad[] = {
      {{"frf", path, "--from", "pull", "--to", "z", "--fmax", "10"}, "--from"},
      {{"frf", path, "--from", "push", "--to", "z", "--fmax", "-1"}, "--fmax"},
      {{"frf", path, "--from", "push", "--to", "z", "--fmax", "10", "--fmin", "20"}, "--fmin"},
      {{"frf", path, "--from", "push", "--to", "z", "--fmax", "10", "--fmin", "-1"}, "--fmin"},
      {{"frf", path, "--from", "push", "--to", "z", "--fmax", "10", "--fmin", "nan"}, "--fmin"},
      {{"frf", path, "--from", "push", "--to", "z", "--fmax", "10", "--points", "1"}, "--points"},
      {{"frf", path, "--from", "push", "--to", "z", "--fmax", "10", "--wrt", "no.*"}, "--wrt"},
  };
  for (const auto& b : bad) {
    const RunResult e = RunDriver(b.args);
    EXPECT_EQ(e.code, 2) << b.message << "\n" << e.out;
    EXPECT_NE(e.err.find(b.message), std::string::npos) << e.err;
  }
}

}  // namespace
}  // namespace holzer
