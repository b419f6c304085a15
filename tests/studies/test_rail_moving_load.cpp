// Study regression for rail_moving_load: the critical speed against its closed form, the
// amplification at v -> 0 (= 1) and the undamped closed form 1 / sqrt(1 - alpha^2) below v_cr,
// no undamped steady state at and above v_cr, damping lowering the peak, the files and bad
// options.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "core/foundation/dynamic_closed_forms.hpp"
#include "studies/rail_moving_load.hpp"

namespace holzer::studies {
namespace {

int RunStudy(std::vector<std::string> args, std::string* out_text, std::string* err_text) {
  args.insert(args.begin(), "rail_moving_load");
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  const int code = RunRailMovingLoad(static_cast<int>(argv.size()), argv.data(), out, err);
  *out_text = out.str();
  *err_text = err.str();
  return code;
}

nlohmann::json RunJson(std::vector<std::string> args) {
  const std::string dir =
      (std::filesystem::temp_directory_path() / "holzer_rail_moving_load_test").string();
  args.insert(args.end(), {"--format", "json", "--output-dir", dir});
  std::string out, err;
  EXPECT_EQ(RunStudy(args, &out, &err), 0) << err;
  EXPECT_TRUE(std::filesystem::exists(dir + "/rail_moving_load.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/rail_moving_load.svg"));
  return nlohmann::json::parse(out);
}

TEST(RailMovingLoad, CriticalSpeedIsTheClosedForm) {
  // The rail: v_cr = (4 k EI / m^2)^(1/4) = (4 * 4e7 * 6.4e6 / 3600)^(1/4).
  const nlohmann::json j = RunJson({});
  const double v_cr = std::pow(4.0 * 4e7 * 6.4e6 / (60.0 * 60.0), 0.25);
  EXPECT_NEAR(j["critical_speed"]["m_s"].get<double>(), v_cr, 1e-12 * v_cr);
  EXPECT_NEAR(j["critical_speed"]["km_h"].get<double>(), 3.6 * v_cr, 1e-12 * v_cr);
  // Another rail through the options.
  const nlohmann::json other = RunJson({"--ei", "4.5e6", "--k", "1e8", "--m", "50"});
  const double v2 = std::pow(4.0 * 1e8 * 4.5e6 / (50.0 * 50.0), 0.25);
  EXPECT_NEAR(other["critical_speed"]["m_s"].get<double>(), v2, 1e-12 * v2);
}

TEST(RailMovingLoad, AmplificationIsOneAtRestAndTheUndampedClosedFormBelowVcr) {
  const nlohmann::json j = RunJson({});
  const auto& rows = j["rows"];
  const auto& xis = j["damping_ratios"];
  ASSERT_GT(rows.size(), 10u);
  ASSERT_EQ(xis[0].get<double>(), 0.0);
  EXPECT_EQ(rows[0]["speed_ratio"].get<double>(), 0.0);
  for (const auto& a : rows[0]["amplification"]) EXPECT_NEAR(a.get<double>(), 1.0, 1e-12);
  for (const auto& row : rows) {
    const double r = row["speed_ratio"].get<double>();
    const auto& amp = row["amplification"];
    if (r < 1.0) {
      EXPECT_NEAR(amp[0].get<double>(), 1.0 / std::sqrt(1.0 - r * r), 1e-10) << r;
      EXPECT_NEAR(row["undamped_closed_form"].get<double>(), 1.0 / std::sqrt(1.0 - r * r), 1e-14);
    } else {
      EXPECT_TRUE(amp[0].is_null()) << r;  // no undamped steady state at and above v_cr
    }
    // Damping lowers the peak at every speed > 0 (where both exist) and keeps it finite.
    for (std::size_t d = 1; d < amp.size(); ++d) {
      ASSERT_TRUE(amp[d].is_number()) << r;
      if (r > 0.0 && amp[d - 1].is_number()) {
        EXPECT_LT(amp[d].get<double>(), amp[d - 1].get<double>()) << r << " " << d;
      }
    }
  }
}

TEST(RailMovingLoad, SensitivitiesAreExactAndObeyTheSpeedRatioScaling) {
  // A depends on (alpha, xi) only, alpha = v k^(-1/4) EI^(-1/4) m^(1/2) / 4^(1/4): at fixed xi
  // the elasticities satisfy e_k = e_EI = -e_v / 4 and e_m = e_v / 2; d_v is the central
  // difference of the amplification in v.
  const nlohmann::json j = RunJson({});
  const double EI = 6.4e6, k = 4e7, m = 60.0, v_cr = j["critical_speed"]["m_s"].get<double>();
  ASSERT_EQ(j["sensitivities"].size(), 3u);
  for (const auto& s : j["sensitivities"]) {
    const double ratio = s["speed_ratio"].get<double>(), v = ratio * v_cr;
    const double A = s["amplification"].get<double>(), xi = s["xi"].get<double>();
    const double e_v = v * s["d_v"].get<double>() / A;
    EXPECT_GT(std::abs(e_v), 0.1) << ratio;
    EXPECT_NEAR(k * s["d_k"].get<double>() / A, -e_v / 4, 1e-12 * std::abs(e_v)) << ratio;
    EXPECT_NEAR(EI * s["d_EI"].get<double>() / A, -e_v / 4, 1e-12 * std::abs(e_v)) << ratio;
    EXPECT_NEAR(m * s["d_m"].get<double>() / A, e_v / 2, 1e-12 * std::abs(e_v)) << ratio;
    EXPECT_LT(s["d_xi"].get<double>(), 0.0) << ratio;  // damping lowers the peak
    const WinklerBeam<double> rail{EI, k};
    const double h = 1e-5 * v;
    const double fd = (MovingLoadDampedAmplification(rail, m, xi, (v + h) / v_cr) -
                       MovingLoadDampedAmplification(rail, m, xi, (v - h) / v_cr)) /
                      (2 * h);
    EXPECT_NEAR(s["d_v"].get<double>(), fd, 1e-7 * std::abs(fd)) << ratio;
  }
}

TEST(RailMovingLoad, TableAndBadOptions) {
  std::string out, err;
  const std::string dir =
      (std::filesystem::temp_directory_path() / "holzer_rail_moving_load_table").string();
  EXPECT_EQ(RunStudy({"--output-dir", dir}, &out, &err), 0) << err;
  EXPECT_NE(out.find("critical speed v_cr"), std::string::npos) << out;
  EXPECT_NE(out.find("xi = 0.1"), std::string::npos) << out;
  EXPECT_EQ(RunStudy({"--k", "-1"}, &out, &err), 2);
  EXPECT_EQ(RunStudy({"--format", "xml"}, &out, &err), 2);
  EXPECT_EQ(RunStudy({"--bogus"}, &out, &err), 2);
}

}  // namespace
}  // namespace holzer::studies
