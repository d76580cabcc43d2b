// Ball candidates (ball_candidates.h) on hand-made outlines: a whole circle and a third of one are
// found where they are, a square and a long bar give no circle of a ball's size, a radius outside
// the range gives none; and the radius a ball has through a pinhole camera follows its distance.
#include "vision/detectors/ball_candidates.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace sv::vision {
namespace {

std::vector<cv::Point> Outline(const cv::Mat& mask) {
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  size_t best = 0;
  for (size_t k = 1; k < contours.size(); ++k)
    if (contours[k].size() > contours[best].size()) best = k;
  return contours.empty() ? std::vector<cv::Point>{} : contours[best];
}

RadiusRange Range(double lo, double hi) {
  return [=](const Eigen::Vector2d&) { return std::make_optional(std::make_pair(lo, hi)); };
}

TEST(BallCandidatesTest, AWholeCircleIsFoundWhereItIs) {
  for (const double r : {6.0, 12.0, 30.0}) {
    cv::Mat mask = cv::Mat::zeros(120, 120, CV_8U);
    cv::circle(mask, {57, 63}, static_cast<int>(r), cv::Scalar(255), -1);
    const auto circles = CirclesInOutline(Outline(mask), Range(4, 40), BallCandidateOptions{});
    ASSERT_FALSE(circles.empty()) << r;
    const BallCircle& c = circles.front();
    EXPECT_NEAR(c.center_px.x(), 57, 1.0) << r;
    EXPECT_NEAR(c.center_px.y(), 63, 1.0) << r;
    EXPECT_NEAR(c.radius_px, r, 1.0) << r;
    EXPECT_GT(c.arc_fraction, 0.9) << r;
  }
}

TEST(BallCandidatesTest, AThirdOfACircleIsEnoughAndLessIsNot) {
  // The top part of a disc of radius 20 at (60, 60) above a horizontal chord: 135 deg of its circle
  // (the chord 7.7 px above the centre) and 90 deg (14.1 px above).
  for (const auto& [cut_y, expect] : {std::pair{52, true}, std::pair{46, false}}) {
    cv::Mat mask = cv::Mat::zeros(120, 120, CV_8U);
    cv::circle(mask, {60, 60}, 20, cv::Scalar(255), -1);
    mask.rowRange(cut_y, 120).setTo(0);
    const auto circles = CirclesInOutline(Outline(mask), Range(15, 25), BallCandidateOptions{});
    bool found = false;
    for (const BallCircle& c : circles)
      found |= (c.center_px - Eigen::Vector2d(60, 60)).norm() < 3 && std::abs(c.radius_px - 20) < 2;
    EXPECT_EQ(found, expect) << "chord at row " << cut_y;
  }
}

TEST(BallCandidatesTest, NoBallSizedCircleInASquareOrABarOrOutsideTheRange) {
  cv::Mat square = cv::Mat::zeros(120, 120, CV_8U);
  cv::rectangle(square, {30, 30}, {70, 70}, cv::Scalar(255), -1);
  EXPECT_TRUE(CirclesInOutline(Outline(square), Range(10, 40), BallCandidateOptions{}).empty());
  cv::Mat bar = cv::Mat::zeros(120, 120, CV_8U);
  cv::rectangle(bar, {10, 55}, {110, 62}, cv::Scalar(255), -1);
  EXPECT_TRUE(CirclesInOutline(Outline(bar), Range(4, 40), BallCandidateOptions{}).empty());
  cv::Mat disc = cv::Mat::zeros(120, 120, CV_8U);
  cv::circle(disc, {60, 60}, 12, cv::Scalar(255), -1);
  EXPECT_TRUE(CirclesInOutline(Outline(disc), Range(20, 40), BallCandidateOptions{}).empty());
  const RadiusRange nowhere = [](const Eigen::Vector2d&) { return std::optional<std::pair<double, double>>{}; };
  EXPECT_TRUE(CirclesInOutline(Outline(disc), nowhere, BallCandidateOptions{}).empty());
}

TEST(BallCandidatesTest, TheExpectedRadiusFollowsTheDistance) {
  // A pinhole camera 0.6 m above the ground looking along ego +x, level: a 0.2 m ball whose centre
  // lies at range D, an angle theta below the optical axis, is an ellipse in the image with semi-axes
  // f * 0.1 / (D cos theta) across and f * 0.1 / (D cos^2 theta) along the radial direction; the
  // expected radius is their mean.
  const CameraModel model = PinholeCamera(cv::Size(640, 480), 90.0 * M_PI / 180.0);
  const double f = model.fx();
  Eigen::Isometry3d ego_from_camera = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d r;
  r << 0, 0, 1, -1, 0, 0, 0, -1, 0;  // camera z forward = ego x, camera x right = ego -y, camera y down = ego -z
  ego_from_camera.linear() = r;
  ego_from_camera.translation() = Eigen::Vector3d(0, 0, 0.6);
  const Projection projection(Camera(model), ego_from_camera);
  for (const double d : {1.0, 2.0, 4.0}) {
    const auto px = projection.EgoToPixel({d, 0.0, 0.1});
    ASSERT_TRUE(px);
    const auto radius = ExpectedBallRadiusPx(projection, *px, 0.2);
    ASSERT_TRUE(radius) << d;
    const double range = std::hypot(d, 0.5);
    const double cos_theta = d / range;
    const double expected = 0.5 * (f * 0.1 / (range * cos_theta) + f * 0.1 / (range * cos_theta * cos_theta));
    EXPECT_NEAR(*radius, expected, 0.02 * expected) << d;
  }
  // Above the horizon no ball lies.
  EXPECT_FALSE(ExpectedBallRadiusPx(projection, {320, 100}, 0.2));
}

}  // namespace
}  // namespace sv::vision
