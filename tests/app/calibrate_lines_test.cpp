// soccer-vision-cli calibrate-lines, run as a user runs it: a recording rendered with a robot whose
// torso-camera offset is off by a few cm and degrees, calibrated from zero offsets without clicks,
// gives that offset back from the pipeline's own line segments (matched to the painted lines'
// edges, where the edge detector puts them) as well as clicks do: 1 cm and 0.3 deg; --out writes
// it into a robot config.
#include <gtest/gtest.h>

#include "tests/support/cli_runner.h"
#include "tests/support/test_paths.h"
#include "vision/core/json.h"
#include "vision/geometry/robot_config.h"

namespace sv {
namespace {

namespace fs = std::filesystem;

TEST(CalibrateLinesCommandTest, FindsTheOffsetARecordingWasRenderedWith) {
  test::ScratchDir dir;
  vision::RobotConfig truth;
  truth.offset.translation_m = {0.02, -0.015, 0.01};
  truth.offset.rotation_rad = {0.02, -0.035, 0.025};
  ASSERT_TRUE(vision::WriteRobotConfig(dir / "true_robot.yaml", truth).ok());
  ASSERT_TRUE(vision::WriteRobotConfig(dir / "nominal.yaml", vision::RobotConfig{}).ok());
  const test::CliRun synth = test::RunCli({"synth", "--out", (dir / "rec").string(), "--frames", "24", "--seed", "3", "--lighting",
                                           "normal", "--robot", (dir / "true_robot.yaml").string()});
  ASSERT_EQ(synth.exit_code, 0) << synth.err;

  const test::CliRun run = test::RunCli({"calibrate-lines", (dir / "rec").string(), "--initial", (dir / "nominal.yaml").string(),
                                         "--out", (dir / "calibrated.yaml").string(), "--json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  auto j = vision::Json::Parse(run.out);
  ASSERT_TRUE(j.ok()) << j.error() << "\n" << run.out;
  for (const char* key : {"frames", "segments", "matched", "rms_before_px", "rms_after_px", "translation_m", "rotation_rad", "seconds"})
    ASSERT_NE(j->Find(key), nullptr) << key;
  EXPECT_EQ(j->Find("frames")->as_number(), 24);
  EXPECT_GT(j->Find("matched")->as_number(), 100);
  EXPECT_GT(j->Find("rms_before_px")->as_number(), 5.0);
  EXPECT_LT(j->Find("rms_after_px")->as_number(), 2.0);
  const auto& t = j->Find("translation_m")->as_array();
  const auto& r = j->Find("rotation_rad")->as_array();
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(r[i].as_number(), truth.offset.rotation_rad[static_cast<int>(i)], 0.3 * M_PI / 180) << "rotation " << i;
    EXPECT_NEAR(t[i].as_number(), truth.offset.translation_m[static_cast<int>(i)], 0.01) << "translation " << i;
  }
  // --out holds the result, and the description of the config it started from.
  auto written = vision::ReadRobotConfig(dir / "calibrated.yaml");
  ASSERT_TRUE(written.ok()) << written.error();
  EXPECT_NEAR(written->offset.rotation_rad.z(), r[2].as_number(), 1e-9);
  EXPECT_EQ(written->description.name, vision::RobotDescription{}.name);
}

TEST(CalibrateLinesCommandTest, BadInputIsOneLineAndExitTwo) {
  test::ScratchDir dir;
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"calibrate-lines", (dir / "missing").string()},
        std::vector<std::string>{"calibrate-lines"},
        std::vector<std::string>{"calibrate-lines", dir.path().string(), "--initial", (dir / "nope.yaml").string()}}) {
    test::ExpectUsageError(args, "calibrate-lines");
  }
}

}  // namespace
}  // namespace sv
