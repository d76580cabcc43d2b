// soccer-vision-cli calibrate-kinematics, run as a user runs it: a correspondence file of clicks
// with a known offset gives the offset back (both methods), --out writes it into the robot config
// keeping its other keys, and bad files exit 2 with one line naming file and field.
#include <gtest/gtest.h>

#include <algorithm>

#include "calibration/correspondence_file.h"
#include "calibration/synthetic_samples.h"
#include "tests/support/cli_runner.h"
#include "tests/support/test_paths.h"
#include "vision/camera/camera.h"
#include "vision/camera/camera_file.h"
#include "vision/core/json.h"
#include "vision/geometry/robot_config.h"

namespace sv {
namespace {

namespace fs = std::filesystem;

// camera.yaml, robot.yaml and samples.json (20 clicks, 1 px noise, the default true offset).
fs::path WriteProblem(const test::ScratchDir& dir, int count = 20) {
  EXPECT_TRUE(vision::WriteCameraFile(dir / "camera.yaml", vision::DefaultWideAngleCamera()).ok());
  EXPECT_TRUE(vision::WriteRobotConfig(dir / "robot.yaml", vision::RobotConfig{}).ok());
  calibration::SyntheticSampleOptions o;
  o.count = count;
  o.head_poses = std::min(5, count);
  calibration::CorrespondenceSet set;
  set.camera = "camera.yaml";
  set.robot = fs::path("robot.yaml");
  set.samples = calibration::MakeSyntheticSamples(vision::DefaultWideAngleCamera(), vision::RobotDescription{}, o);
  EXPECT_TRUE(calibration::WriteCorrespondenceFile(dir / "samples.json", set).ok());
  return dir / "samples.json";
}

TEST(CalibrateKinematicsCommandTest, BothMethodsFindTheOffsetAndJsonHasEveryKey) {
  test::ScratchDir dir;
  const fs::path samples = WriteProblem(dir);
  const vision::KinematicOffset truth = calibration::SyntheticSampleOptions::DefaultTrueOffset();
  for (const char* method : {"hill", "ceres"}) {
    const test::CliRun run =
        test::RunCli({"calibrate-kinematics", "--samples", samples.string(), "--method", method, "--json"});
    ASSERT_EQ(run.exit_code, 0) << run.err;
    auto j = vision::Json::Parse(run.out);
    ASSERT_TRUE(j.ok()) << j.error() << "\n" << run.out;
    for (const char* key :
         {"rms_before_px", "rms_after_px", "translation_m", "rotation_rad", "seconds", "iterations", "residuals_px"})
      EXPECT_NE(j->Find(key), nullptr) << key;
    EXPECT_EQ(j->Find("method")->as_string(), method);
    EXPECT_GT(j->Find("rms_before_px")->as_number(), 10.0);
    EXPECT_LT(j->Find("rms_after_px")->as_number(), 2.0);
    EXPECT_EQ(j->Find("residuals_px")->as_array().size(), 20u);
    EXPECT_GE(j->Find("seconds")->as_number(), 0.0);
    const auto& t = j->Find("translation_m")->as_array();
    const auto& r = j->Find("rotation_rad")->as_array();
    ASSERT_EQ(t.size(), 3u);
    ASSERT_EQ(r.size(), 3u);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(t[static_cast<size_t>(i)].as_number(), truth.translation_m[i], 0.01) << method;
      EXPECT_NEAR(r[static_cast<size_t>(i)].as_number(), truth.rotation_rad[i], 0.3 * M_PI / 180) << method;
    }
  }
  const test::CliRun text = test::RunCli({"calibrate-kinematics", "--samples", samples.string(), "--method", "hill"});
  ASSERT_EQ(text.exit_code, 0) << text.err;
  for (const char* s :
       {"RMS before", "offset translation", "offset rotation", "residuals (px, before -> after)", "sample 19"})
    EXPECT_NE(text.out.find(s), std::string::npos) << s << "\n" << text.out;
}

TEST(CalibrateKinematicsCommandTest, OutWritesTheOffsetsKeepingTheOtherKeys) {
  test::ScratchDir dir;
  const fs::path samples = WriteProblem(dir);
  // a new file: the correspondence file's robot config with the offsets
  const fs::path fresh = dir / "fresh.yaml";
  ASSERT_EQ(test::RunCli({"calibrate-kinematics", "--samples", samples.string(), "--out", fresh.string()}).exit_code,
            0);
  auto written = vision::ReadRobotConfig(fresh);
  ASSERT_TRUE(written.ok()) << written.error();
  const vision::KinematicOffset truth = calibration::SyntheticSampleOptions::DefaultTrueOffset();
  EXPECT_LT((written->offset.translation_m - truth.translation_m).norm(), 0.01);
  // an existing config: its other keys stay
  vision::RobotConfig other;
  other.description.name = "robot seven";
  other.description.head_yaw_limit_rad = 1.5;
  const fs::path existing = dir / "seven.yaml";
  ASSERT_TRUE(vision::WriteRobotConfig(existing, other).ok());
  ASSERT_EQ(test::RunCli({"calibrate-kinematics", "--samples", samples.string(), "--out", existing.string()}).exit_code,
            0);
  auto kept = vision::ReadRobotConfig(existing);
  ASSERT_TRUE(kept.ok()) << kept.error();
  EXPECT_EQ(kept->description.name, "robot seven");
  EXPECT_EQ(kept->description.head_yaw_limit_rad, 1.5);
  EXPECT_LT((kept->offset.rotation_rad - truth.rotation_rad).norm(), 0.3 * M_PI / 180);
}

TEST(CalibrateKinematicsCommandTest, BadInputExitsWithTwoNamingFileAndField) {
  test::ScratchDir dir;
  const fs::path samples = WriteProblem(dir);
  test::ExpectUsageError({"calibrate-kinematics"}, "--samples is required");
  test::ExpectUsageError({"calibrate-kinematics", "--samples", samples.string(), "--method", "newton"}, "--method");
  test::ExpectUsageError({"calibrate-kinematics", "--samples", (dir / "absent.json").string()}, "absent.json: no such file");

  test::WriteText(
      dir / "bad.json",
      "{\"camera\": \"camera.yaml\", \"samples\": [{\"T_ego_torso\": [1,0,0,0, 0,1,0,0, 0,0,1,0.45, 0,0,0,1],"
      " \"head_yaw\": 0, \"head_pitch\": 0.5, \"pixel\": [320], \"field\": [1, 0]}]}");
  test::ExpectUsageError({"calibrate-kinematics", "--samples", (dir / "bad.json").string()},
                   "bad.json: samples[0].pixel: expected [u, v]");
  test::WriteText(dir / "nocam.json", "{\"camera\": \"nothere.yaml\", \"samples\": []}");
  test::ExpectUsageError({"calibrate-kinematics", "--samples", (dir / "nocam.json").string()}, "nothere.yaml: no such file");

  // Fewer than 4 usable samples: a clear error naming what was skipped.
  auto set = calibration::ReadCorrespondenceFile(samples);
  ASSERT_TRUE(set.ok()) << set.error();
  set.value().samples.resize(4);
  set.value().samples[2].pixel = {900.0, 10.0};
  ASSERT_TRUE(calibration::WriteCorrespondenceFile(dir / "few.json", set.value()).ok());
  test::ExpectUsageError({"calibrate-kinematics", "--samples", (dir / "few.json").string()},
                   "needs at least 4 usable samples, got 3 of 4 (skipped: sample 2: pixel (900.0, 10.0) outside");

  // A skipped sample among enough good ones is reported, not fatal.
  auto more = calibration::ReadCorrespondenceFile(samples);
  more.value().samples[5].field_in_ego = {-4.0, 0.5};
  ASSERT_TRUE(calibration::WriteCorrespondenceFile(dir / "one_bad.json", more.value()).ok());
  const test::CliRun r = test::RunCli({"calibrate-kinematics", "--samples", (dir / "one_bad.json").string(), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = vision::Json::Parse(r.out);
  ASSERT_TRUE(j.ok());
  ASSERT_EQ(j->Find("samples_skipped")->as_array().size(), 1u);
  EXPECT_EQ(j->Find("samples_skipped")->as_array()[0].Find("name")->as_string(), "sample 5");
  EXPECT_NE(j->Find("samples_skipped")->as_array()[0].Find("reason")->as_string().find("behind the camera"),
            std::string::npos);
  EXPECT_EQ(j->Find("residuals_px")->as_array().size(), 19u);
}

}  // namespace
}  // namespace sv
