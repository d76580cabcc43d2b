// soccer-vision-cli calibrate-intrinsics, run as a user runs it: chessboard images rendered through
// a known camera give it back in the camera file (and the ROS export); bad images are reported by
// name and never stop the run; bad options exit 2 with one line.
#include <gtest/gtest.h>

#include <algorithm>
#include <opencv2/imgcodecs.hpp>

#include "calibration/board_poses.h"
#include "calibration/board_renderer.h"
#include "tests/support/cli_runner.h"
#include "tests/support/small_lens.h"
#include "tests/support/test_paths.h"
#include "vision/camera/camera_file.h"
#include "vision/core/json.h"

namespace sv {
namespace {

namespace fs = std::filesystem;

// Writes `count` rendered 7x5 boards (3 cm squares) into dir; returns their paths.
std::vector<std::string> RenderBoards(const fs::path& dir, int count) {
  calibration::BoardSpec board;
  board.grid = {7, 5};
  board.square_size_m = 0.03;
  const calibration::BoardRenderer renderer(test::SmallLens(), board);
  std::vector<std::string> files;
  const auto poses = calibration::PlanCalibrationPoses(renderer, count, 4);
  for (size_t i = 0; i < poses.size(); ++i) {
    files.push_back((dir / ("board" + std::to_string(i) + ".png")).string());
    EXPECT_TRUE(cv::imwrite(files.back(), renderer.Render(poses[i], static_cast<uint32_t>(i + 1))));
  }
  return files;
}

TEST(CalibrateIntrinsicsCommandTest, WritesTheCameraAndReportsBadImagesByName) {
  test::ScratchDir dir;
  std::vector<std::string> args = {"calibrate-intrinsics",
                                   "--board",
                                   "7x5",
                                   "--square",
                                   "0.03",
                                   "--model",
                                   "plumb_bob",
                                   "--out",
                                   (dir / "camera.yaml").string(),
                                   "--ros",
                                   (dir / "ros.yaml").string(),
                                   "--json"};
  for (const std::string& f : RenderBoards(dir.path(), 12)) args.push_back(f);
  ASSERT_TRUE(cv::imwrite((dir / "blank.png").string(), cv::Mat(240, 320, CV_8UC3, cv::Scalar(90, 90, 90))));
  ASSERT_TRUE(cv::imwrite((dir / "large.png").string(), cv::Mat(480, 640, CV_8UC3, cv::Scalar(90, 90, 90))));
  test::WriteText(dir / "broken.png", "not an image");
  for (const char* f : {"blank.png", "large.png", "broken.png", "absent.png"}) args.push_back((dir / f).string());

  const test::CliRun run = test::RunCli(args);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  auto j = vision::Json::Parse(run.out);
  ASSERT_TRUE(j.ok()) << j.error() << "\n" << run.out;
  for (const char* key : {"rms", "views_used", "views_rejected", "fx", "fy", "cx", "cy", "dist", "coverage"})
    EXPECT_NE(j->Find(key), nullptr) << key;
  EXPECT_LT(j->Find("rms")->as_number(), 0.2);
  EXPECT_EQ(j->Find("views_used")->as_array().size(), 12u);
  const auto& rejected = j->Find("views_rejected")->as_array();
  ASSERT_EQ(rejected.size(), 4u);
  const std::vector<std::pair<const char*, const char*>> expected = {{"blank.png", "no board"},
                                                                     {"large.png", "wrong size"},
                                                                     {"broken.png", "unreadable"},
                                                                     {"absent.png", "unreadable"}};
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_NE(rejected[i].Find("name")->as_string().find(expected[i].first), std::string::npos);
    EXPECT_EQ(rejected[i].Find("status")->as_string(), expected[i].second);
    EXPECT_FALSE(rejected[i].Find("reason")->as_string().empty());
  }
  const vision::CameraModel truth = test::SmallLens();
  EXPECT_NEAR(j->Find("fx")->as_number(), truth.fx(), 0.005 * truth.fx());
  EXPECT_NEAR(j->Find("cy")->as_number(), truth.cy(), 0.005 * truth.cy());
  EXPECT_EQ(j->Find("dist")->as_array().size(), 5u);
  EXPECT_NE(j->Find("coverage")->Find("covered_fraction"), nullptr);

  // The camera file: OpenCV's sample layout, with the calibration's record; the ROS export reads back.
  auto file = vision::ReadCameraFile(dir / "camera.yaml");
  ASSERT_TRUE(file.ok()) << file.error();
  EXPECT_NEAR(file->camera.fx(), j->Find("fx")->as_number(), 1e-6);  // JSON prints 10 significant digits
  EXPECT_EQ(file->record.board_width, 7);
  EXPECT_EQ(file->record.board_height, 5);
  EXPECT_EQ(file->record.square_size, 0.03);
  EXPECT_EQ(file->record.per_view_reprojection_errors.size(), 12u);
  ASSERT_TRUE(file->record.avg_reprojection_error.has_value());
  EXPECT_NEAR(*file->record.avg_reprojection_error, j->Find("rms")->as_number(), 1e-9);
  EXPECT_EQ(vision::DistortionModelName(file->camera), "plumb_bob");
  auto ros = vision::ReadCameraFile(dir / "ros.yaml");
  ASSERT_TRUE(ros.ok()) << ros.error();
  EXPECT_EQ(ros->format, vision::CameraFileFormat::kRosCameraInfo);
  EXPECT_NEAR(ros->camera.cx(), file->camera.cx(), 1e-6);

  // Text output names the rejected images too.
  args.erase(std::find(args.begin(), args.end(), "--json"));
  const test::CliRun text = test::RunCli(args);
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("blank.png: no board"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("absent.png: unreadable (no such file)"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("wrote "), std::string::npos);
}

TEST(CalibrateIntrinsicsCommandTest, BadOptionsAndHopelessInputsExitWithTwo) {
  test::ScratchDir dir;
  const std::string out = (dir / "c.yaml").string();
  test::WriteText(dir / "broken.png", "not an image");
  const std::string img = (dir / "broken.png").string();
  test::ExpectUsageError({"calibrate-intrinsics", "--board", "9", "--square", "0.03", "--out", out, img}, "--board");
  test::ExpectUsageError({"calibrate-intrinsics", "--board", "1x6", "--square", "0.03", "--out", out, img}, "--board");
  test::ExpectUsageError({"calibrate-intrinsics", "--board", "9x6", "--square", "-1", "--out", out, img}, "--square");
  test::ExpectUsageError({"calibrate-intrinsics", "--board", "9x6", "--out", out, img}, "--square is required");
  test::ExpectUsageError({"calibrate-intrinsics", "--board", "9x6", "--square", "0.03", img}, "--out is required");
  test::ExpectUsageError({"calibrate-intrinsics", "--board", "9x6", "--square", "0.03", "--out", out}, "no images");
  test::ExpectUsageError(
      {"calibrate-intrinsics", "--board", "9x6", "--square", "0.03", "--model", "pinhole", "--out", out, img},
      "--model");
  test::ExpectUsageError({"calibrate-intrinsics", "--board", "9x6", "--square", "0.03", "--model", "fisheye", "--fix-aspect",
                    "--out", out, img},
                   "fix_aspect_ratio");
  // Only bad images: the error names them; nothing is written.
  test::ExpectUsageError(
      {"calibrate-intrinsics", "--board", "9x6", "--square", "0.03", "--out", out, img, (dir / "absent.png").string()},
      "broken.png (unreadable)");
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace sv

namespace sv {
namespace {

// A ChArUco board seen in part, through a 320x240 lens: --board charuco:7x5 with its square, marker
// and dictionary; the corners are located again through the calibrated lens.
TEST(CalibrateIntrinsicsCommandTest, ChArUcoViewsSeenInPart) {
  test::ScratchDir dir;
  calibration::BoardSpec board;
  board.kind = calibration::BoardKind::kCharuco;
  board.grid = {7, 5};
  board.square_size_m = 0.04;
  board.marker_size_m = 0.03;
  board.dictionary = "DICT_5X5_50";
  calibration::BoardRenderOptions render;
  render.supersampling = 3;
  const calibration::BoardRenderer renderer(test::SmallLens(), board, render);
  calibration::PartialPoseOptions poses_options;
  poses_options.border_square_px = 36;
  poses_options.inside_square_px = 32;
  const auto poses = calibration::PlanPartialViewPoses(renderer, 14, 3, poses_options);
  ASSERT_EQ(poses.size(), 14u);
  std::vector<std::string> args = {"calibrate-intrinsics", "--board", "charuco:7x5", "--square", "0.04", "--marker", "0.03",
                                   "--dict", "DICT_5X5_50", "--model", "plumb_bob", "--out", (dir / "c.yaml").string(), "--json"};
  for (size_t i = 0; i < poses.size(); ++i) {
    args.push_back((dir / ("v" + std::to_string(i) + ".png")).string());
    ASSERT_TRUE(cv::imwrite(args.back(), renderer.Render(poses[i], static_cast<uint32_t>(i + 1))));
  }
  const test::CliRun run = test::RunCli(args);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  auto j = vision::Json::Parse(run.out);
  ASSERT_TRUE(j.ok()) << j.error();
  EXPECT_EQ(j->Find("board")->as_string(), "charuco:7x5");
  EXPECT_GE(j->Find("views_used")->as_array().size(), 12u);
  EXPECT_GE(j->Find("lens_passes")->as_number(), 1);
  const vision::CameraModel truth = test::SmallLens();
  EXPECT_NEAR(j->Find("fx")->as_number(), truth.fx(), 0.005 * truth.fx());
  EXPECT_NEAR(j->Find("cx")->as_number(), truth.cx(), 0.005 * truth.cx());
  for (const char* p : {"fx", "fy", "cx", "cy", "k1", "k2", "p1", "p2", "k3"})
    EXPECT_TRUE(j->Find("std_dev")->Find(p)->is_number()) << p;
  auto file = vision::ReadCameraFile(dir / "c.yaml");
  ASSERT_TRUE(file.ok()) << file.error();
  EXPECT_EQ(file->record.board_kind, "charuco");
  EXPECT_EQ(file->record.marker_size, 0.03);
  EXPECT_EQ(file->record.dictionary, "DICT_5X5_50");
  EXPECT_EQ(file->record.board_width, 7);
}

TEST(CalibrateIntrinsicsCommandTest, BoardFormsAndTheirErrors) {
  test::ScratchDir dir;
  const std::string out = (dir / "c.yaml").string();
  test::WriteText(dir / "broken.png", "not an image");
  const std::string img = (dir / "broken.png").string();
  auto run = [&](std::vector<std::string> board_args, const std::string& names) {
    std::vector<std::string> a = {"calibrate-intrinsics"};
    a.insert(a.end(), board_args.begin(), board_args.end());
    a.insert(a.end(), {"--out", out, img});
    test::ExpectUsageError(a, names);
  };
  run({"--board", "charuco:7x5", "--square", "0.04"}, "--marker is required");
  run({"--board", "charuco:7x5", "--square", "0.04", "--marker", "0.05"}, "marker_size_m");
  run({"--board", "charuco:7x5", "--square", "0.04", "--marker", "0.03", "--dict", "DICT_9X9_1"}, "unknown ArUco dictionary");
  run({"--board", "charuco:2x5", "--square", "0.04", "--marker", "0.03"}, "--board");
  run({"--board", "chessboard:9x6", "--square", "0.03", "--marker", "0.02"}, "--marker");
  run({"--board", "squares:9x6", "--square", "0.03"}, "unknown board kind 'squares'");
  run({"--board", "circles:4", "--square", "0.03"}, "--board");
  // The forms that parse get as far as the images (all unreadable here).
  for (const std::vector<std::string>& ok : {std::vector<std::string>{"--board", "9x6", "--square", "0.03"},
                                           {"--board", "chessboard:9x6", "--square", "0.03"},
                                           {"--board", "circles:4x11", "--square", "0.03"},
                                           {"--board", "acircles:4x11", "--square", "0.02"},
                                           {"--board", "charuco:7x5", "--square", "0.04", "--marker", "0.03"}})
    run(ok, "broken.png (unreadable)");
}

}  // namespace
}  // namespace sv
