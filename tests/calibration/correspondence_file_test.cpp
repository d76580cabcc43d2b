// The correspondence file (docs/formats.md): round trip, and one-line errors naming file and field.
#include "calibration/correspondence_file.h"

#include <gtest/gtest.h>

#include "calibration/synthetic_samples.h"
#include "tests/support/test_paths.h"
#include "vision/camera/camera.h"
#include "vision/camera/camera_file.h"

namespace sv::calibration {
namespace {

const char* kIdentityTorso = "[1,0,0,0, 0,1,0,0, 0,0,1,0.45, 0,0,0,1]";

std::string OneSample(const std::string& fields) {
  return std::string("{\"camera\": \"camera.yaml\", \"samples\": [{") + fields + "}]}";
}

std::string ErrorOf(const std::string& text) {
  auto r = ParseCorrespondences(text, "clicks.json");
  return r.ok() ? std::string("(parsed)") : r.error();
}

TEST(CorrespondenceFileTest, RoundTripKeepsEverySample) {
  CorrespondenceSet set;
  set.camera = "cam/camera.yaml";
  set.robot = std::filesystem::path("robot.yaml");
  set.samples =
      MakeSyntheticSamples(vision::DefaultWideAngleCamera(), vision::RobotDescription{}, SyntheticSampleOptions{});
  CorrespondenceSample direct = set.samples[0];
  direct.head_yaw_rad.reset();
  direct.head_pitch_rad.reset();
  direct.torso_from_camera = vision::TorsoFromCamera(vision::RobotDescription{}, 0.2, 0.4);
  direct.name.clear();
  set.samples.push_back(direct);
  auto back = ParseCorrespondences(FormatCorrespondences(set), "x.json");
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back->camera, set.camera);
  EXPECT_EQ(back->robot, set.robot);
  ASSERT_EQ(back->samples.size(), set.samples.size());
  for (size_t i = 0; i < set.samples.size(); ++i) {
    const CorrespondenceSample &a = set.samples[i], &b = back->samples[i];
    EXPECT_EQ(a.name, b.name);
    // vision::Json writes 10 significant digits
    EXPECT_LT((a.pixel - b.pixel).norm(), 1e-6);
    EXPECT_LT((a.field_in_ego - b.field_in_ego).norm(), 1e-8);
    EXPECT_TRUE(a.ego_from_torso.isApprox(b.ego_from_torso, 1e-9));
    EXPECT_NEAR(a.head_yaw_rad.value_or(9), b.head_yaw_rad.value_or(9), 1e-9);
    EXPECT_NEAR(a.head_pitch_rad.value_or(9), b.head_pitch_rad.value_or(9), 1e-9);
    EXPECT_EQ(a.torso_from_camera.has_value(), b.torso_from_camera.has_value());
  }
  const auto samples = ToKinematicSamples(back->samples, vision::RobotDescription{});
  EXPECT_EQ(samples.back().name, "sample 20");
  EXPECT_TRUE(samples.back().torso_from_camera.isApprox(*direct.torso_from_camera, 1e-9));
}

TEST(CorrespondenceFileTest, NestedRowsAreAcceptedToo) {
  auto r =
      ParseCorrespondences(OneSample("\"T_ego_torso\": [[1,0,0,0],[0,1,0,0],[0,0,1,0.45],[0,0,0,1]], \"head_yaw\": 0,"
                                     " \"head_pitch\": 0.5, \"pixel\": [320, 400], \"field\": [1, 0]"),
                           "n.json");
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_DOUBLE_EQ(r->samples[0].ego_from_torso.translation().z(), 0.45);
}

TEST(CorrespondenceFileTest, ErrorsNameTheFileAndTheField) {
  const std::string torso = std::string("\"T_ego_torso\": ") + kIdentityTorso;
  EXPECT_EQ(ErrorOf(OneSample(torso + ", \"head_yaw\": 0, \"head_pitch\": 0.5, \"pixel\": [1], \"field\": [1, 0]")),
            "clicks.json: samples[0].pixel: expected [u, v] (2 numbers)");
  EXPECT_EQ(ErrorOf(OneSample(torso + ", \"head_yaw\": 0, \"head_pitch\": 0.5, \"pixel\": [1, 2]")),
            "clicks.json: samples[0].field: missing (required)");
  EXPECT_EQ(ErrorOf(OneSample(torso + ", \"head_yaw\": 0, \"pixel\": [1, 2], \"field\": [1, 0]")),
            "clicks.json: samples[0].head_pitch: missing (head_yaw needs head_pitch)");
  EXPECT_EQ(ErrorOf(OneSample(torso + ", \"pixel\": [1, 2], \"field\": [1, 0]")),
            "clicks.json: samples[0]: no camera kinematics: give head_yaw and head_pitch, or T_torso_camera");
  EXPECT_EQ(ErrorOf(OneSample(torso + ", \"head_yaw\": 0, \"head_pitch\": 0, \"T_torso_camera\": " + kIdentityTorso +
                              ", \"pixel\": [1, 2], \"field\": [1, 0]")),
            "clicks.json: samples[0]: give either head_yaw and head_pitch or T_torso_camera, not both");
  EXPECT_EQ(
      ErrorOf(OneSample("\"T_ego_torso\": [2,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1], \"head_yaw\": 0, \"head_pitch\": 0,"
                        " \"pixel\": [1, 2], \"field\": [1, 0]")),
      "clicks.json: samples[0].T_ego_torso: not a rigid transform (the rotation part is not orthonormal with "
      "determinant 1)");
  EXPECT_EQ(ErrorOf(OneSample(
                "\"T_ego_torso\": [1,0,0], \"head_yaw\": 0, \"head_pitch\": 0, \"pixel\": [1, 2], \"field\": [1, 0]")),
            "clicks.json: samples[0].T_ego_torso: expected a 4x4 transform (16 numbers row-major, or 4 rows of 4)");
  EXPECT_EQ(
      ErrorOf(OneSample(torso + ", \"head_yaw\": \"left\", \"head_pitch\": 0, \"pixel\": [1, 2], \"field\": [1, 0]")),
      "clicks.json: samples[0].head_yaw: expected a number");
  EXPECT_EQ(ErrorOf(OneSample(
                torso + ", \"head_yaw\": 0, \"head_pitch\": 0, \"pixel\": [1, 2], \"field\": [1, 0], \"colour\": 1")),
            "clicks.json: samples[0].colour: unknown key");
  EXPECT_EQ(ErrorOf("{\"samples\": []}"), "clicks.json: camera: missing (required)");
  EXPECT_EQ(ErrorOf("{\"camera\": \"c.yaml\", \"samples\": [], \"extra\": 1}"), "clicks.json: extra: unknown key");
  // A key with a line break in it (found by correspondence_file_fuzzer) still gives one line.
  EXPECT_EQ(ErrorOf("{\"camera\": \"c.yaml\", \"samples\": [], \"a\\nb\\tc\": 1}"), "clicks.json: a\\nb\\tc: unknown key");
  EXPECT_EQ(ErrorOf("{\"camera\": \"c.yaml\", \"version\": 2, \"samples\": []}"),
            "clicks.json: version: only version 1 is known");
  EXPECT_EQ(ErrorOf("[1, 2]"), "clicks.json: expected a JSON object at the top");
  EXPECT_NE(ErrorOf("{\"camera\": ").find("clicks.json: not valid JSON: line 1"), std::string::npos);
}

TEST(CorrespondenceFileTest, LoadResolvesPathsAgainstTheFilesFolder) {
  test::ScratchDir dir;
  std::filesystem::create_directories(dir / "cams");
  ASSERT_TRUE(vision::WriteCameraFile(dir / "cams" / "c.yaml", vision::DefaultWideAngleCamera()).ok());
  vision::RobotConfig robot;
  robot.offset.translation_m = {0.01, 0, 0};
  robot.description.torso_height_m = 0.5;
  ASSERT_TRUE(vision::WriteRobotConfig(dir / "r.yaml", robot).ok());
  CorrespondenceSet set;
  set.camera = "cams/c.yaml";
  set.robot = std::filesystem::path("r.yaml");
  set.samples = MakeSyntheticSamples(vision::DefaultWideAngleCamera(), robot.description, SyntheticSampleOptions{});
  ASSERT_TRUE(WriteCorrespondenceFile(dir / "s.json", set).ok());
  auto p = LoadKinematicProblem(dir / "s.json");
  ASSERT_TRUE(p.ok()) << p.error();
  EXPECT_EQ(p->samples.size(), 20u);
  EXPECT_DOUBLE_EQ(p->robot.offset.translation_m.x(), 0.01);
  EXPECT_DOUBLE_EQ(p->robot.description.torso_height_m, 0.5);

  set.camera = "missing.yaml";
  ASSERT_TRUE(WriteCorrespondenceFile(dir / "s2.json", set).ok());
  auto bad = LoadKinematicProblem(dir / "s2.json");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().find("s2.json: camera: "), std::string::npos) << bad.error();
  EXPECT_NE(bad.error().find("missing.yaml: no such file"), std::string::npos) << bad.error();
}

}  // namespace
}  // namespace sv::calibration
