// soccer-vision-cli bench-undistort, run as a user runs it. Only accuracy is asserted here (it is
// deterministic); speed is what the command reports, not what a unit test checks.
#include <gtest/gtest.h>

#include "tests/support/cli_runner.h"
#include "tests/support/test_paths.h"
#include "vision/camera/camera.h"
#include "vision/camera/camera_file.h"
#include "vision/core/json.h"

namespace sv {
namespace {

TEST(BenchUndistortTest, JsonHasEveryKeyAndTheSolversAreAccurate) {
  test::ScratchDir dir;
  ASSERT_TRUE(vision::WriteCameraFile(dir / "wide.yaml", vision::DefaultWideAngleCamera()).ok());
  const test::CliRun run = test::RunCli({"bench-undistort", "--camera", (dir / "wide.yaml").string(), "--json", "--repeats", "1"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  auto j = vision::Json::Parse(run.out);
  ASSERT_TRUE(j.ok()) << j.error() << "\n" << run.out;
  for (const char* key : {"newton_max_px", "lut_max_px", "opencv_max_px", "opencv_iter_max_px", "newton_ns", "lut_ns",
                          "opencv_ns", "opencv_iter_ns"}) {
    const vision::Json* v = j->Find(key);
    ASSERT_NE(v, nullptr) << key;
    ASSERT_TRUE(v->is_number()) << key;
    EXPECT_GE(v->as_number(), 0.0) << key;
  }
  EXPECT_LE(j->Find("newton_max_px")->as_number(), 1e-6);
  EXPECT_LE(j->Find("lut_max_px")->as_number(), 0.01);
  EXPECT_EQ(j->Find("invertible_points")->as_number(), 640 * 480);
  EXPECT_EQ(j->Find("lut_failed_points")->as_number(), 0);
  // The paper's reason for its own solver: OpenCV's default criteria leave pixel-sized errors.
  EXPECT_GT(j->Find("opencv_max_px")->as_number(), 1.0);
}

TEST(BenchUndistortTest, BadCameraFileExitsWithTwoAndNamesFileAndField) {
  test::ScratchDir dir;
  test::WriteText(dir / "broken.yaml",
                  "%YAML:1.0\n---\nimage_width: 640\nimage_height: 480\n"
                  "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 2\n   dt: d\n   data: [1, 2, 3, 4, 5, 6]\n"
                  "distortion_coefficients: [0, 0, 0, 0]\n");
  const test::CliRun run = test::RunCli({"bench-undistort", "--camera", (dir / "broken.yaml").string()});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("broken.yaml: camera_matrix: expected a 3x3 matrix"), std::string::npos) << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  EXPECT_TRUE(run.out.empty());

  const test::CliRun missing = test::RunCli({"bench-undistort", "--camera", (dir / "absent.yaml").string()});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("absent.yaml: no such file"), std::string::npos) << missing.err;
}

TEST(CliTest, UnknownCommandsAndOptionsExitWithTwo) {
  EXPECT_EQ(test::RunCli({"no-such-command"}).exit_code, 2);
  const test::CliRun r = test::RunCli({"bench-undistort", "--frobnicate"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown option --frobnicate"), std::string::npos) << r.err;
  EXPECT_EQ(test::RunCli({"bench-undistort", "--repeats", "many"}).exit_code, 2);
  EXPECT_EQ(test::RunCli({"--help"}).exit_code, 0);
}

}  // namespace
}  // namespace sv

namespace sv {
namespace {

// A fisheye lens whose image circle lies inside the frame: the tables stay small and say what
// they cover; the table query still round-trips inside the image circle.
TEST(BenchUndistortTest, FisheyeTablesAreBoundedAndTheRegionIsReported) {
  const test::CliRun run = test::RunCli({"bench-undistort", "--lens", "fisheye", "--json", "--repeats", "1"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  auto j = vision::Json::Parse(run.out);
  ASSERT_TRUE(j.ok()) << j.error();
  EXPECT_LE(j->Find("table_bytes")->as_number(), 64.0 * 1048576);
  EXPECT_GT(j->Find("load_ms")->as_number(), 0.0);
  const vision::Json* region = j->Find("distortion_lut_region");
  ASSERT_NE(region, nullptr);
  EXPECT_TRUE(region->Find("clipped")->as_bool());
  EXPECT_EQ(region->Find("max_off_axis_deg")->as_number(), 80.0);
  EXPECT_GT(region->Find("image_off_axis_deg")->as_number(), 88.0);
  EXPECT_LE(j->Find("lut_max_px")->as_number(), 0.01);
  EXPECT_LT(j->Find("invertible_points")->as_number(), 960 * 600);  // the corners see nothing
  const test::CliRun text = test::RunCli({"bench-undistort", "--lens", "fisheye", "--repeats", "1"});
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("the distortion table covers"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("bounded to 80 deg"), std::string::npos) << text.out;
  test::ExpectUsageError({"bench-undistort", "--lens", "pinhole"}, "--lens");
  test::ExpectUsageError({"bench-undistort", "--lens", "wide", "--camera", "x.yaml"}, "--camera or --lens");
}

}  // namespace
}  // namespace sv
