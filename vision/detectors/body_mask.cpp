#include "vision/detectors/body_mask.h"

#include <vector>

#include <opencv2/imgproc.hpp>

#include "vision/core/check_fail.h"

namespace sv::vision {

bool BodyMaskOptions::Check(std::string* why) const {
  if (!(min_m.array() < max_m.array()).all()) return CheckFail(why, "min_m/max_m: every coordinate of min_m must be below max_m's");
  if (dilate_px < 0 || dilate_px > 50) return CheckFail(why, "dilate_px: must be in [0, 50]");
  return true;
}

cv::Mat BodyMask(const Projection& proj, const BodyMaskOptions& o) {
  const Camera& cam = proj.camera();
  cv::Mat mask = cv::Mat::zeros(cam.height(), cam.width(), CV_8U);
  // The box in the camera frame, clipped to the half-space in front of the camera (z >= eps).
  constexpr double kEps = 1e-3;
  std::vector<Eigen::Vector3d> corners;
  for (int i = 0; i < 8; ++i)
    corners.push_back(proj.camera_from_ego() * Eigen::Vector3d(i & 1 ? o.max_m.x() : o.min_m.x(), i & 2 ? o.max_m.y() : o.min_m.y(),
                                                                i & 4 ? o.max_m.z() : o.min_m.z()));
  std::vector<Eigen::Vector3d> front;
  for (const auto& c : corners)
    if (c.z() >= kEps) front.push_back(c);
  for (int i = 0; i < 8; ++i)
    for (int bit : {1, 2, 4}) {
      const int j = i | bit;
      if (j == i) continue;
      const Eigen::Vector3d& a = corners[static_cast<size_t>(i)];
      const Eigen::Vector3d& b = corners[static_cast<size_t>(j)];
      if ((a.z() - kEps) * (b.z() - kEps) < 0) front.push_back(a + (b - a) * ((kEps - a.z()) / (b.z() - a.z())));
    }
  if (front.size() < 3) return mask;
  // Its image: a convex polygon in the normalized plane (perspective keeps convexity), distorted
  // with dense edge samples; beyond the lens model's radius it is pushed to that radius.
  std::vector<cv::Point2f> normalized;
  for (const auto& p : front) normalized.emplace_back(static_cast<float>(p.x() / p.z()), static_cast<float>(p.y() / p.z()));
  std::vector<cv::Point2f> hull;
  cv::convexHull(normalized, hull);
  const double r_max = cam.model().max_radius() * 0.999;
  std::vector<cv::Point> poly;
  for (size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d a(hull[i].x, hull[i].y), b(hull[(i + 1) % hull.size()].x, hull[(i + 1) % hull.size()].y);
    for (int k = 0; k < 32; ++k) {
      Eigen::Vector2d n = a + (b - a) * (k / 32.0);
      if (n.norm() > r_max) n *= r_max / n.norm();
      const Eigen::Vector2d px = cam.model().Distort(n);
      poly.emplace_back(cvRound(px.x()), cvRound(px.y()));
    }
  }
  // Most head poses do not see the own body: skip the fill when its image misses the frame.
  const cv::Rect image(0, 0, mask.cols, mask.rows);
  if ((cv::boundingRect(poly) & image).area() == 0) return mask;
  cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{poly}, cv::Scalar(255));
  if (o.dilate_px > 0) {
    // Dilate only around the polygon: most of the image is far from it.
    const cv::Rect box = (cv::boundingRect(poly) + cv::Size(2 * o.dilate_px, 2 * o.dilate_px) - cv::Point(o.dilate_px, o.dilate_px)) & image;
    if (box.area() > 0) {
      cv::Mat roi = mask(box);
      cv::dilate(roi, roi, cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * o.dilate_px + 1, 2 * o.dilate_px + 1}));
    }
  }
  return mask;
}

}  // namespace sv::vision
