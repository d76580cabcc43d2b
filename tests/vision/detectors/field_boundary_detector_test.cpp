#include "vision/detectors/field_boundary_detector.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "vision/geometry/kinematics.h"

namespace sv::vision {
namespace {

// The image of a straight field edge through the 150 deg lens is a strongly bent curve. A hull of
// green pixels taken in the distorted image cuts straight across under that curve's ends, or
// bulges past it; the hull taken in the undistorted plane follows it.
TEST(UndistortedHullTest, FollowsTheCurvedImageOfAStraightFieldEdge) {
  const Camera camera(DefaultWideAngleCamera());
  KinematicState s;
  s.head_pitch_rad = 0.45;
  const Projection proj(camera, EgoFromCamera(RobotDescription{}, s));
  // The field is the ground right of a touch line 0.6 m to the robot's left (y < 0.6); in the
  // image that straight line runs from the bottom towards the horizon, strongly bent.
  std::vector<Eigen::Vector2d> edge_px;
  for (double x = 0.2; x <= 12; x += 0.02)
    if (const auto p = proj.EgoToPixel({x, 0.6, 0.0}); p && camera.model().InImage(*p, 1.0)) edge_px.push_back(*p);
  ASSERT_GT(edge_px.size(), 50u);
  // The region's outline vertices: the two ends of the edge and the image corners on the field side.
  const std::vector<Eigen::Vector2d> vertices = {edge_px.front(), edge_px.back(), {639.0, 0.0}, {639.0, 479.0}};
  const auto poly = UndistortedHull(camera, vertices, 24);
  ASSERT_GE(poly.size(), 10u);
  std::vector<cv::Point2f> contour;
  for (const auto& p : poly) contour.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()));
  auto worst_distance = [&](const std::vector<cv::Point2f>& c) {
    double worst = 0;
    for (const auto& p : edge_px)
      worst = std::max(worst, std::abs(cv::pointPolygonTest(c, cv::Point2f(static_cast<float>(p.x()), static_cast<float>(p.y())), true)));
    return worst;
  };
  // Every point of the true edge lies on the polygon's boundary (within a pixel and a half) ...
  const double ours = worst_distance(contour);
  EXPECT_LT(ours, 1.5);
  // ... while the image-space hull of the same vertices cuts straight across the curve.
  std::vector<cv::Point2f> raw;
  for (const auto& v : vertices) raw.emplace_back(static_cast<float>(v.x()), static_cast<float>(v.y()));
  std::vector<cv::Point2f> raw_hull;
  cv::convexHull(raw, raw_hull);
  EXPECT_GT(worst_distance(raw_hull), std::max(10.0, 5 * ours));
}

TEST(UndistortedHullTest, TooFewPointsGiveNothing) {
  const Camera camera(DefaultWideAngleCamera());
  EXPECT_TRUE(UndistortedHull(camera, {{1, 1}, {2, 2}}, 4).empty());
}

TEST(FieldBoundaryDetectorTest, FindsTheGreenRegionBelowTheHorizon) {
  const Camera camera(DefaultWideAngleCamera());
  KinematicState s;
  s.head_pitch_rad = 0.5;
  const Projection proj(camera, EgoFromCamera(RobotDescription{}, s));
  // A hand-made frame: the ground up to 4 m ahead is green, the rest grey.
  cv::Mat bgr(480, 640, CV_8UC3, cv::Scalar(120, 120, 120));
  for (int v = 0; v < 480; ++v)
    for (int u = 0; u < 640; ++u)
      if (const auto g = proj.PixelToGround({u, v}); g && g->x() < 4.0 && std::abs(g->y()) < 3.0) bgr.at<cv::Vec3b>(v, u) = {40, 140, 50};
  Frame frame;
  frame.bgr = bgr;
  FrameContext ctx(frame, proj);
  cv::cvtColor(bgr, ctx.hsv, cv::COLOR_BGR2HSV);
  cv::split(ctx.hsv, ctx.planes);
  cv::inRange(ctx.hsv, cv::Scalar(30, 60, 25), cv::Scalar(90, 255, 255), ctx.green_mask);
  ctx.below_horizon = proj.BelowHorizonMask();
  const FieldBoundaryResult r = DetectFieldBoundary(ctx, FieldBoundaryOptions{});
  ASSERT_TRUE(r.detection.found);
  cv::Mat inter, uni;
  cv::bitwise_and(r.field_mask, ctx.green_mask, inter);
  cv::bitwise_or(r.field_mask, ctx.green_mask, uni);
  EXPECT_GT(static_cast<double>(cv::countNonZero(inter)) / cv::countNonZero(uni), 0.97);
  EXPECT_GT(r.detection.probability, 0.95);
}

}  // namespace
}  // namespace sv::vision
