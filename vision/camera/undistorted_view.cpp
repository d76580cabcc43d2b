#include "vision/camera/undistorted_view.h"

#include <opencv2/imgproc.hpp>

namespace sv::vision {

UndistortedView::UndistortedView(const Camera& camera)
    : camera_(camera),
      size_(camera.width(), camera.height()),
      fx_(camera.model().fx()),
      fy_(camera.model().fy()),
      cx_(camera.model().cx()),
      cy_(camera.model().cy()) {
  map_x_.create(size_, CV_32F);
  map_y_.create(size_, CV_32F);
  for (int v = 0; v < size_.height; ++v) {
    float* mx = map_x_.ptr<float>(v);
    float* my = map_y_.ptr<float>(v);
    for (int u = 0; u < size_.width; ++u) {
      const auto p = ToDistorted({u, v});
      mx[u] = p ? static_cast<float>(p->x()) : -1.f;
      my[u] = p ? static_cast<float>(p->y()) : -1.f;
    }
  }
}

cv::Mat UndistortedView::Apply(const cv::Mat& distorted) const {
  cv::Mat out;
  if (distorted.empty()) return out;
  cv::remap(distorted, out, map_x_, map_y_, distorted.depth() == CV_8U && distorted.channels() == 1 ? cv::INTER_NEAREST : cv::INTER_LINEAR,
            cv::BORDER_CONSTANT, cv::Scalar::all(0));
  return out;
}

std::optional<Eigen::Vector2d> UndistortedView::ToUndistorted(const Eigen::Vector2d& distorted_px) const {
  const auto n = camera_.PixelToNormalized(distorted_px);
  if (!n) return std::nullopt;
  return Eigen::Vector2d(cx_ + fx_ * n->x(), cy_ + fy_ * n->y());
}

std::optional<Eigen::Vector2d> UndistortedView::ToDistorted(const Eigen::Vector2d& undistorted_px) const {
  const Eigen::Vector2d n((undistorted_px.x() - cx_) / fx_, (undistorted_px.y() - cy_) / fy_);
  const auto p = camera_.NormalizedToPixel(n);
  if (!p || p->x() < 0 || p->y() < 0 || p->x() > size_.width - 1 || p->y() > size_.height - 1) return std::nullopt;
  return p;
}

}  // namespace sv::vision
