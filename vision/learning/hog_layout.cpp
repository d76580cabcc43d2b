#include "vision/learning/hog_layout.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include "vision/core/check_fail.h"
#include "vision/core/error.h"

namespace sv::vision {
namespace {

// The square crop `rect` of `image`, the parts outside it replicating its border.
cv::Mat CropWithBorder(const cv::Mat& image, const cv::Rect& rect) {
  const cv::Rect inside = rect & cv::Rect(0, 0, image.cols, image.rows);
  if (inside == rect) return image(rect);
  cv::Mat out;
  if (inside.area() == 0) {
    // Wholly outside: the nearest border pixel everywhere.
    const int x = std::clamp(rect.x, 0, image.cols - 1), y = std::clamp(rect.y, 0, image.rows - 1);
    cv::copyMakeBorder(image(cv::Rect(x, y, 1, 1)), out, 0, rect.height - 1, 0, rect.width - 1, cv::BORDER_REPLICATE);
    return out;
  }
  cv::copyMakeBorder(image(inside), out, inside.y - rect.y, rect.br().y - inside.br().y, inside.x - rect.x,
                     rect.br().x - inside.br().x, cv::BORDER_REPLICATE);
  return out;
}

cv::Mat Resized(const cv::Mat& crop, int side) {
  cv::Mat out;
  cv::resize(crop, out, cv::Size(side, side), 0, 0, crop.cols > side ? cv::INTER_AREA : cv::INTER_LINEAR);
  return out;
}

}  // namespace

int HogLayout::FeatureCount() const {
  const int blocks = (window_px - block_px) / block_stride_px + 1;
  const int cells = block_px / cell_px;
  const int grid = energy_cell_px > 0 ? window_px / energy_cell_px : 0;
  return blocks * blocks * cells * cells * bins + 2 * grid * grid;
}

bool HogLayout::Check(std::string* why) const {
  if (window_px < 8 || window_px > 128) return CheckFail(why, "window_px: must be in [8, 128]");
  if (cell_px < 2 || cell_px > window_px || window_px % cell_px != 0) return CheckFail(why, "cell_px: must divide window_px, at least 2");
  if (block_px < cell_px || block_px > window_px || block_px % cell_px != 0)
    return CheckFail(why, "block_px: must be a multiple of cell_px, at most window_px");
  if (block_stride_px < cell_px || block_stride_px % cell_px != 0 || (window_px - block_px) % block_stride_px != 0)
    return CheckFail(why, "block_stride_px: must be a multiple of cell_px that tiles window_px - block_px");
  if (bins < 2 || bins > 36) return CheckFail(why, "bins: must be in [2, 36]");
  if (!(context >= 1.0 && context <= 1.5)) return CheckFail(why, "context: must be in [1, 1.5]");
  if (energy_cell_px < 0 || (energy_cell_px > 0 && (energy_cell_px < 2 || window_px % energy_cell_px != 0)))
    return CheckFail(why, "energy_cell_px: must be 0 or at least 2 and divide window_px");
  return true;
}

cv::Mat BallWindow(const cv::Mat& bgr, const Eigen::Vector2d& center_px, double radius_px, const HogLayout& layout) {
  SV_REQUIRE(!bgr.empty(), "BallWindow: empty image");
  SV_REQUIRE(radius_px >= 1.0 && std::isfinite(radius_px), "BallWindow: radius below 1 px");
  const int side = std::max(2, static_cast<int>(std::lround(2.0 * layout.context * radius_px)));
  const cv::Rect rect(static_cast<int>(std::lround(center_px.x() - side / 2.0)), static_cast<int>(std::lround(center_px.y() - side / 2.0)),
                      side, side);
  return Resized(CropWithBorder(bgr, rect), layout.window_px);
}

cv::Mat WindowFromCrop(const cv::Mat& crop, double crop_context, const HogLayout& layout) {
  SV_REQUIRE(!crop.empty(), "WindowFromCrop: empty crop");
  SV_REQUIRE(crop_context >= layout.context, "WindowFromCrop: the crop holds less context than the layout needs");
  const int side = std::max(2, static_cast<int>(std::lround(std::min(crop.cols, crop.rows) * layout.context / crop_context)));
  const cv::Rect rect((crop.cols - side) / 2, (crop.rows - side) / 2, side, side);
  return Resized(crop(rect), layout.window_px);
}

std::vector<float> HogFeatures(const cv::Mat& window, const HogLayout& layout) {
  SV_REQUIRE(window.cols == layout.window_px && window.rows == layout.window_px, "HogFeatures: the window is not window_px square");
  // One descriptor per layout and thread (building one allocates; compute() keeps no state).
  thread_local HogLayout cached;
  thread_local std::unique_ptr<cv::HOGDescriptor> hog;
  if (!hog || !(cached == layout)) {
    hog = std::make_unique<cv::HOGDescriptor>(cv::Size(layout.window_px, layout.window_px), cv::Size(layout.block_px, layout.block_px),
                                              cv::Size(layout.block_stride_px, layout.block_stride_px),
                                              cv::Size(layout.cell_px, layout.cell_px), layout.bins, 1, -1,
                                              cv::HOGDescriptor::L2Hys, 0.2, false, cv::HOGDescriptor::DEFAULT_NLEVELS,
                                              layout.signed_gradient);
    cached = layout;
  }
  std::vector<float> out;
  hog->compute(window, out);
  if (layout.energy_cell_px > 0) {
    cv::Mat grey, gx, gy, mag;
    if (window.channels() == 3) cv::cvtColor(window, grey, cv::COLOR_BGR2GRAY);
    else grey = window;
    cv::Sobel(grey, gx, CV_32F, 1, 0, 1);
    cv::Sobel(grey, gy, CV_32F, 0, 1, 1);
    cv::magnitude(gx, gy, mag);
    const int e = layout.energy_cell_px, grid = layout.window_px / e;
    const double total_energy = cv::sum(mag)[0] + 1e-6, total_light = cv::sum(grey)[0] / (grid * grid) + 1e-6;
    for (int cy = 0; cy < grid; ++cy)
      for (int cx = 0; cx < grid; ++cx) {
        const cv::Rect cell(cx * e, cy * e, e, e);
        out.push_back(static_cast<float>(cv::sum(mag(cell))[0] / total_energy));
        out.push_back(static_cast<float>(cv::sum(grey(cell))[0] / total_light));
      }
  }
  SV_REQUIRE(static_cast<int>(out.size()) == layout.FeatureCount(), "HogFeatures: unexpected descriptor size");
  return out;
}

}  // namespace sv::vision
