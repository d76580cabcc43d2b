// Chessboard intrinsics against ground truth: boards rendered through a known camera
// (calibration/board_renderer.h) must give that camera back.
#include "calibration/intrinsic_calibration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "calibration/camera_difference.h"
#include "calibration/board_poses.h"
#include "calibration/board_renderer.h"
#include "tests/support/small_lens.h"
#include "tests/support/test_paths.h"
#include "vision/camera/camera.h"

namespace sv::calibration {
namespace {

BoardSpec Board96() {
  BoardSpec b;
  b.grid = {9, 6};
  b.square_size_m = 0.03;
  return b;
}

// The project's 150 deg lens with a longer focal length: the same rational model over a ~117 deg
// diagonal, a field of view whose corners a chessboard can reach.
vision::CameraModel RationalCamera117() {
  vision::CameraParameters p = vision::DefaultWideAngleCamera().parameters();
  p.fx = 400.0;
  p.fy = 399.2;
  return vision::CameraModel(p);
}

struct Rendered {
  std::vector<BoardView> views;
  std::vector<RejectedView> rejected;
  std::vector<cv::Mat> images;
};

Rendered RenderAndDetect(const vision::CameraModel& camera, const BoardSpec& board, int count, uint32_t seed,
                         bool keep_images = false) {
  const BoardRenderer renderer(camera, board);
  const BoardPattern pattern(board);
  const auto poses = PlanCalibrationPoses(renderer, count, seed);
  EXPECT_EQ(static_cast<int>(poses.size()), count);
  Rendered out;
  for (size_t i = 0; i < poses.size(); ++i) {
    const cv::Mat image = renderer.Render(poses[i], static_cast<uint32_t>(i + 1));
    ViewDetection d = DetectBoard(image, "view " + std::to_string(i), pattern);
    if (d.found())
      out.views.push_back(std::move(d.view));
    else
      out.rejected.push_back({d.view.name, d.status, d.why});
    if (keep_images) out.images.push_back(image);
  }
  return out;
}

void ExpectIntrinsicsWithin(const vision::CameraModel& truth, const vision::CameraModel& got, double fraction) {
  EXPECT_NEAR(got.fx(), truth.fx(), fraction * truth.fx());
  EXPECT_NEAR(got.fy(), truth.fy(), fraction * truth.fy());
  EXPECT_NEAR(got.cx(), truth.cx(), fraction * truth.cx());
  EXPECT_NEAR(got.cy(), truth.cy(), fraction * truth.cy());
}

double PercentError(double got, double truth) { return 100.0 * std::abs(got - truth) / truth; }

void Report(const char* what, const vision::CameraModel& truth, const IntrinsicCalibration& r,
            const CameraDifference& d) {
  std::printf(
      "[%s] views %zu, rms %.3f px; fx %.3f%% fy %.3f%% cx %.3f%% cy %.3f%%; max diff %.3f px at (%.0f, %.0f)\n", what,
      r.view_names.size(), r.rms_px, PercentError(r.camera.fx(), truth.fx()), PercentError(r.camera.fy(), truth.fy()),
      PercentError(r.camera.cx(), truth.cx()), PercentError(r.camera.cy(), truth.cy()), d.max_px, d.worst_pixel.x(),
      d.worst_pixel.y());
}

std::vector<cv::Point2f> AllCorners(const std::vector<BoardView>& views) {
  std::vector<cv::Point2f> all;
  for (const BoardView& v : views) all.insert(all.end(), v.corners.begin(), v.corners.end());
  return all;
}

// Calibrates the views of `truth` with the rational model and checks the criteria:
// fx, fy, cx, cy within 0.5 % and the lens within 0.5 px wherever the chessboard corners were
// (their convex hull). Beyond the outermost corners the model is extrapolated; that figure is
// reported, and only bounded loosely (`whole_image_px`).
void CheckRationalRecovery(const char* what, const vision::CameraModel& truth, uint32_t seed, double whole_image_px) {
  const Rendered set = RenderAndDetect(truth, Board96(), 20, seed);
  EXPECT_TRUE(set.rejected.empty()) << set.rejected.front().name << ": " << set.rejected.front().why;
  IntrinsicOptions options;
  options.board = Board96();
  auto r = CalibrateIntrinsics(set.views, options, set.rejected);
  ASSERT_TRUE(r.ok()) << r.error();
  const std::vector<cv::Point2f> seen = ConvexRegion(AllCorners(set.views));
  const CameraDifference inside = CompareCameras(truth, r->camera, 2, seen);
  const CameraDifference whole = CompareCameras(truth, r->camera, 2);
  Report(what, truth, *r, inside);
  std::printf("[%s] over the whole image: max diff %.3f px at (%.0f, %.0f); seen region %.0f%% of the image%s%s\n",
              what, whole.max_px, whole.worst_pixel.x(), whole.worst_pixel.y(),
              100.0 * cv::contourArea(seen) / (truth.width() * truth.height()), r->notes.empty() ? "" : "; ",
              r->notes.empty() ? "" : r->notes.front().c_str());
  ExpectIntrinsicsWithin(truth, r->camera, 0.005);
  EXPECT_LE(inside.max_px, 0.5) << "at " << inside.worst_pixel.transpose();
  EXPECT_GT(inside.points, truth.width() * truth.height() / 4 * 0.7);  // the views saw most of the image
  EXPECT_EQ(whole.skipped, 0) << "the estimated lens cannot undistort part of the image";
  EXPECT_LE(whole.max_px, whole_image_px);
  EXPECT_LT(r->rms_px, 0.2);
  EXPECT_EQ(vision::DistortionModelName(r->camera), "rational");
  ASSERT_EQ(r->per_view_rms_px.size(), set.views.size());
  ASSERT_EQ(r->parameters.size(), 12u);
  EXPECT_EQ(r->parameters[0].name, "fx");
  EXPECT_EQ(r->parameters[11].name, "k6");
  for (size_t i = 0; i < 4; ++i) EXPECT_TRUE(std::isfinite(r->parameters[i].std_dev) && r->parameters[i].std_dev > 0);
  // the true focal length is within a few standard deviations (plus the detector's bias) of the estimate
  EXPECT_LT(std::abs(r->camera.fx() - truth.fx()), 5 * r->parameters[0].std_dev + 0.3);
  EXPECT_GT(r->coverage.covered_fraction, 0.9);
}

TEST(IntrinsicCalibrationTest, RecoversARationalCamera) {
  CheckRationalRecovery("rational 117 deg", RationalCamera117(), 3, 0.5);
}

TEST(IntrinsicCalibrationTest, RecoversTheProjectsWideAngleLens) {
  // The ~150 deg lens: no chessboard corner comes within ~50 px of the image corners (a square and
  // the quiet zone are in the way), where the lens compresses 20 deg of view into those pixels.
  CheckRationalRecovery("rational 150 deg", vision::DefaultWideAngleCamera(), 1, 5.0);
}

TEST(IntrinsicCalibrationTest, PlumbBobAndFixedAspectRatio) {
  const vision::CameraModel truth =
      test::SmallLens();
  BoardSpec board;
  board.grid = {7, 5};
  board.square_size_m = 0.03;
  const Rendered set = RenderAndDetect(truth, board, 15, 11);
  const std::vector<cv::Point2f> seen = ConvexRegion(AllCorners(set.views));
  IntrinsicOptions options;
  options.board = board;
  options.model = IntrinsicModel::kPlumbBob;
  auto r = CalibrateIntrinsics(set.views, options);
  ASSERT_TRUE(r.ok()) << r.error();
  const CameraDifference d = CompareCameras(truth, r->camera, 2, seen);
  Report("plumb_bob", truth, *r, d);
  // 320x240 and a 7x5 board: half the pixels per square and fewer corners than the 640x480 tests
  // above, which check the 0.5 px; here 1 px.
  std::printf("[plumb_bob] over the whole image: max diff %.3f px\n", CompareCameras(truth, r->camera, 2).max_px);
  ExpectIntrinsicsWithin(truth, r->camera, 0.005);
  EXPECT_LE(d.max_px, 1.0);
  EXPECT_EQ(vision::DistortionModelName(r->camera), "plumb_bob");
  EXPECT_EQ(r->parameters.size(), 9u);

  options.fix_aspect_ratio = true;
  options.aspect_ratio = truth.fx() / truth.fy();
  auto fixed = CalibrateIntrinsics(set.views, options);
  ASSERT_TRUE(fixed.ok()) << fixed.error();
  EXPECT_NEAR(fixed->camera.fx() / fixed->camera.fy(), options.aspect_ratio, 1e-9);
  ExpectIntrinsicsWithin(truth, fixed->camera, 0.005);
  EXPECT_EQ(fixed->Record().aspect_ratio, options.aspect_ratio);
}

TEST(IntrinsicCalibrationTest, Fisheye) {
  const vision::CameraModel truth = test::SmallLens(vision::DistortionModel::kFisheye, {0.05, -0.02, 0.01, -0.002});
  BoardSpec board;
  board.grid = {7, 5};
  board.square_size_m = 0.03;
  const Rendered set = RenderAndDetect(truth, board, 15, 5);
  const std::vector<cv::Point2f> seen = ConvexRegion(AllCorners(set.views));
  IntrinsicOptions options;
  options.board = board;
  options.model = IntrinsicModel::kFisheye;
  auto r = CalibrateIntrinsics(set.views, options, set.rejected);
  ASSERT_TRUE(r.ok()) << r.error();
  const CameraDifference d = CompareCameras(truth, r->camera, 2, seen);
  Report("fisheye", truth, *r, d);
  std::printf("[fisheye] over the whole image: max diff %.3f px\n", CompareCameras(truth, r->camera, 2).max_px);
  EXPECT_EQ(r->camera.distortion_model(), vision::DistortionModel::kFisheye);
  ExpectIntrinsicsWithin(truth, r->camera, 0.005);
  EXPECT_LE(d.max_px, 1.0);  // 320x240, 7x5 board: see PlumbBobAndFixedAspectRatio
  ASSERT_EQ(r->parameters.size(), 8u);
  EXPECT_EQ(r->parameters[4].name, "k1");
  // cv::fisheye gives no standard deviations; the solve's covariance does, for every model.
  for (const EstimatedParameter& e : r->parameters) EXPECT_TRUE(std::isfinite(e.std_dev) && e.std_dev > 0) << e.name;
  EXPECT_LT(std::abs(r->camera.fx() - truth.fx()), 5 * r->parameters[0].std_dev + 0.3);
  EXPECT_LT(r->rms_px, 0.2);
}

TEST(IntrinsicCalibrationTest, BadImagesAreReportedByNameAndNeverStopTheRun) {
  const vision::CameraModel camera = test::SmallLens(vision::DistortionModel::kRational, {-0.2, 0.05, 0, 0, 0});
  BoardSpec board;
  board.grid = {7, 5};
  board.square_size_m = 0.03;
  const BoardRenderer renderer(camera, board);
  const auto poses = PlanCalibrationPoses(renderer, 8, 2);
  test::ScratchDir dir;
  std::vector<std::filesystem::path> files;
  for (size_t i = 0; i < poses.size(); ++i) {
    files.push_back(dir / ("good" + std::to_string(i) + ".png"));
    ASSERT_TRUE(cv::imwrite(files.back().string(), renderer.Render(poses[i])));
  }
  const auto blank = dir / "blank.png";
  ASSERT_TRUE(cv::imwrite(blank.string(), cv::Mat(240, 320, CV_8UC3, cv::Scalar(128, 128, 128))));
  const auto big = dir / "big.png";
  ASSERT_TRUE(cv::imwrite(big.string(), cv::Mat(480, 640, CV_8UC3, cv::Scalar(200, 200, 200))));
  const auto garbage = dir / "garbage.png";
  test::WriteText(garbage, "this is not a PNG file");
  const auto missing = dir / "missing.png";
  files.insert(files.begin() + 2, blank);
  files.insert(files.begin() + 4, big);
  files.push_back(garbage);
  files.push_back(missing);
  files.push_back(dir.path());  // a folder

  IntrinsicOptions options;
  options.board = board;
  options.model = IntrinsicModel::kPlumbBob;
  std::vector<double> progress;
  JobCallbacks callbacks;
  callbacks.progress = [&](double f, const std::string&) { progress.push_back(f); };
  auto r = CalibrateIntrinsicsFromFiles(files, options, callbacks);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r->view_names.size(), 8u);
  ASSERT_EQ(r->rejected.size(), 5u);
  EXPECT_EQ(r->rejected[0].name, blank.string());
  EXPECT_EQ(r->rejected[0].status, ViewStatus::kNoBoard);
  EXPECT_EQ(r->rejected[1].name, big.string());
  EXPECT_EQ(r->rejected[1].status, ViewStatus::kWrongSize);
  EXPECT_NE(r->rejected[1].why.find("640x480"), std::string::npos) << r->rejected[1].why;
  EXPECT_EQ(r->rejected[2].status, ViewStatus::kUnreadable);
  EXPECT_EQ(r->rejected[3].status, ViewStatus::kUnreadable);
  EXPECT_EQ(r->rejected[3].why, "no such file");
  EXPECT_EQ(r->rejected[4].status, ViewStatus::kUnreadable);
  ASSERT_FALSE(progress.empty());
  for (size_t i = 1; i < progress.size(); ++i) EXPECT_GE(progress[i], progress[i - 1]);
  EXPECT_EQ(progress.back(), 1.0);

  // Too few usable views: an error that names the rejected ones.
  auto few = CalibrateIntrinsicsFromFiles({files[0], blank, garbage}, options);
  ASSERT_FALSE(few.ok());
  EXPECT_NE(few.error().find("at least 3 views"), std::string::npos) << few.error();
  EXPECT_NE(few.error().find("blank.png (no board)"), std::string::npos) << few.error();
  EXPECT_NE(few.error().find("garbage.png (unreadable)"), std::string::npos) << few.error();

  // Cancel between images.
  int seen = 0;
  JobCallbacks cancel;
  cancel.cancel = [&] { return ++seen > 2; };
  auto cancelled = CalibrateIntrinsicsFromFiles(files, options, cancel);
  ASSERT_FALSE(cancelled.ok());
  EXPECT_EQ(cancelled.error(), kCancelledMessage);
}

TEST(IntrinsicCalibrationTest, OptionsNameTheBadField) {
  IntrinsicOptions o;
  std::string why;
  EXPECT_TRUE(o.Check(&why)) << why;
  o.board.square_size_m = 0.0;
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("square_size_m"), std::string::npos);
  o = {};
  o.model = IntrinsicModel::kFisheye;
  o.fix_aspect_ratio = true;
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("fix_aspect_ratio"), std::string::npos);
  EXPECT_EQ(ParseIntrinsicModel("plumb_bob"), IntrinsicModel::kPlumbBob);
  EXPECT_FALSE(ParseIntrinsicModel("pinhole").has_value());
  EXPECT_THROW(CalibrateIntrinsics({}, o), vision::ContractError);
}

}  // namespace
}  // namespace sv::calibration
