// loading.stop_below_peak_fraction end to end with `sphrock run`, on a coarse example 1 (292
// particles) compressed fast enough to fail within 0.2 mm: with the key the run ends (exit 0,
// status ok, a message saying why) soon after the force peak, with the same peak as the run to
// the target, and writes the state where it stopped as one frame more (its output frame lay
// beyond the stop); without it the run goes to the target; a value outside [0, 1) is refused as bad
// input naming the key, with nothing written.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "process.hpp"

namespace fs = std::filesystem;
using sphrock::testing::shell;
using sphrock::testing::slurp;

namespace {

const fs::path kBase = fs::path(SPHROCK_BINARY_DIR) / "stop_after_peak_test";

// `sphrock run` of the coarse case into kBase/name with the fraction given (nothing: the key
// left out); its exit code, its output in kBase/name.log.
int run(const std::string& name, const std::string& fraction) {
  fs::create_directories(kBase);
  std::string cmd = "'" SPHROCK_EXE "' run '" SPHROCK_SOURCE_DIR
                    "/cases/example1_inclined_crack.toml' -o '" +
                    (kBase / name).string() +
                    "' --force --quiet --threads 1 --set specimen.spacing=0.004"
                    " --set loading.displacement_per_step=1e-7"
                    " --set loading.target_displacement=2e-4 --set 'output.frames=[2e-4]'";
  if (!fraction.empty()) cmd += " --set loading.stop_below_peak_fraction=" + fraction;
  return shell(cmd + " >'" + (kBase / (name + ".log")).string() + "' 2>&1");
}

// The number after "key": in a summary.json ("" when absent).
double number(const std::string& json, const std::string& key) {
  const auto p = json.find("\"" + key + "\": ");
  return p == std::string::npos ? NAN : std::stod(json.substr(p + key.size() + 4));
}

}  // namespace

TEST(StopAfterPeak, EndsSoonAfterThePeakWithTheSamePeak) {
#ifdef SPHROCK_SANITIZED
  GTEST_SKIP() << "whole runs of the real executable: the release build runs this test";
#endif
  ASSERT_EQ(run("full", ""), 0) << slurp(kBase / "full.log");
  ASSERT_EQ(run("stopped", "0.5"), 0) << slurp(kBase / "stopped.log");
  const std::string full = slurp(kBase / "full" / "summary.json");
  const std::string stopped = slurp(kBase / "stopped" / "summary.json");
  EXPECT_EQ(number(full, "steps"), 1000) << full;  // 2e-4 m at 2e-7 m per step
  EXPECT_EQ(full.find("\"message\""), std::string::npos) << full;
  EXPECT_NE(stopped.find("\"status\": \"ok\""), std::string::npos) << stopped;
  EXPECT_NE(stopped.find("stop_below_peak_fraction"), std::string::npos) << stopped;
  EXPECT_LT(number(stopped, "steps"), 800) << stopped;
  // The same run up to the stop: the peak and where it was, exactly.
  EXPECT_EQ(number(stopped, "peak_force"), number(full, "peak_force"));
  EXPECT_EQ(number(stopped, "peak_force_displacement"), number(full, "peak_force_displacement"));
  EXPECT_GT(number(stopped, "platen_displacement"), number(stopped, "peak_force_displacement"));
  // Where it stopped, the mean platen force is below half the peak.
  const double f = 0.5 * (number(stopped, "force_top") + number(stopped, "force_bottom"));
  EXPECT_LT(f, 0.5 * number(stopped, "peak_force")) << stopped;
  // Its frame at 0.2 mm never came: the state where it stopped is written as one frame more.
  EXPECT_EQ(number(stopped, "frames"), 2) << stopped;
  EXPECT_TRUE(fs::is_regular_file(kBase / "stopped" / "frames" / "frame_0001.vtu"));
  const std::string pvd = slurp(kBase / "stopped" / "frames.pvd");
  const auto at = pvd.rfind("timestep=\"");
  ASSERT_NE(at, std::string::npos) << pvd;
  EXPECT_NEAR(std::stod(pvd.substr(at + 10)), number(stopped, "platen_displacement"), 1e-12) << pvd;
  EXPECT_EQ(number(full, "frames"), 2) << full;  // frame 0 and the one at 0.2 mm
}

TEST(StopAfterPeak, FractionOutsideZeroToOneIsBadInput) {
  for (const char* bad : {"1", "-0.1"}) {
    const std::string name = std::string("bad") + bad;
    fs::remove_all(kBase / name);
    EXPECT_EQ(run(name, bad), 2) << bad;
    const std::string log = slurp(kBase / (name + ".log"));
    EXPECT_NE(log.find("loading.stop_below_peak_fraction"), std::string::npos) << log;
    EXPECT_FALSE(fs::exists(kBase / name)) << bad;
  }
}
