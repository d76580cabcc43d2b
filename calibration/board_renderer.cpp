#include "calibration/board_renderer.h"

#include <cmath>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "vision/core/check_fail.h"
#include "vision/core/error.h"

namespace sv::calibration {

bool BoardRenderOptions::Check(std::string* why) const {
  if (supersampling < 1 || supersampling > 8) return vision::CheckFail(why, "supersampling: must be in [1, 8]");
  if (!(black >= 0 && black <= 255)) return vision::CheckFail(why, "black: must be in [0, 255]");
  if (!(white >= 0 && white <= 255 && white > black)) return vision::CheckFail(why, "white: must be in [0, 255] and above black");
  if (!(background >= 0 && background <= 255)) return vision::CheckFail(why, "background: must be in [0, 255]");
  if (!(border_squares >= 0 && border_squares <= 10)) return vision::CheckFail(why, "border_squares: must be in [0, 10]");
  if (!(blur_sigma_px >= 0 && blur_sigma_px <= 5)) return vision::CheckFail(why, "blur_sigma_px: must be in [0, 5]");
  if (!(noise_sigma >= 0 && noise_sigma <= 50)) return vision::CheckFail(why, "noise_sigma: must be in [0, 50]");
  return true;
}

BoardRenderer::BoardRenderer(const vision::CameraModel& camera, const BoardSpec& board,
                             const BoardRenderOptions& options)
    : camera_(camera), pattern_(board), options_(options), lut_(camera) {
  std::string why;
  SV_REQUIRE(options.Check(&why), why);
}

cv::Mat BoardRenderer::Render(const Eigen::Isometry3d& camera_from_board, uint32_t seed) const {
  const Eigen::Isometry3d board_from_camera = camera_from_board.inverse();
  const Eigen::Matrix3d r = board_from_camera.linear();
  const Eigen::Vector3d o = board_from_camera.translation();  // camera centre in the board frame
  const cv::Rect2d outline = board().Outline();
  const double border = options_.border_squares * board().square_size_m;
  const double x_min = outline.x - border, x_max = outline.x + outline.width + border;
  const double y_min = outline.y - border, y_max = outline.y + outline.height + border;
  const int n = options_.supersampling;
  const double inv_samples = 1.0 / (n * n);
  const double black = options_.black, span = options_.white - options_.black;

  cv::Mat grey(camera_.height(), camera_.width(), CV_32F);
  cv::parallel_for_(cv::Range(0, camera_.height()), [&](const cv::Range& rows) {
    for (int v = rows.start; v < rows.end; ++v) {
      float* row = grey.ptr<float>(v);
      for (int u = 0; u < camera_.width(); ++u) {
        double sum = 0.0;
        for (int j = 0; j < n; ++j)
          for (int i = 0; i < n; ++i) {
            const Eigen::Vector2d pixel(u + (i + 0.5) / n - 0.5, v + (j + 0.5) / n - 0.5);
            Eigen::Vector2d nrm;
            double value = options_.background;
            if (lut_.Undistort(pixel, nrm)) {
              const Eigen::Vector3d d = r * Eigen::Vector3d(nrm.x(), nrm.y(), 1.0);
              const double lambda = d.z() != 0.0 ? -o.z() / d.z() : -1.0;
              if (lambda > 0.0) {
                const double x = o.x() + lambda * d.x(), y = o.y() + lambda * d.y();
                if (x >= x_min && x < x_max && y >= y_min && y < y_max) value = black + span * pattern_.Shade(x, y);
              }
            }
            sum += value;
          }
        row[u] = static_cast<float>(sum * inv_samples);
      }
    }
  });
  if (options_.blur_sigma_px > 0.0) cv::GaussianBlur(grey, grey, cv::Size(0, 0), options_.blur_sigma_px);
  if (options_.noise_sigma > 0.0) {
    std::mt19937 rng(seed);
    std::normal_distribution<float> noise(0.0f, static_cast<float>(options_.noise_sigma));
    for (int v = 0; v < grey.rows; ++v) {
      float* row = grey.ptr<float>(v);
      for (int u = 0; u < grey.cols; ++u) row[u] += noise(rng);
    }
  }
  cv::Mat grey8, bgr;
  grey.convertTo(grey8, CV_8U);  // rounds and saturates
  cv::cvtColor(grey8, bgr, cv::COLOR_GRAY2BGR);
  return bgr;
}

std::vector<std::optional<Eigen::Vector2d>> BoardRenderer::ProjectPoints(
    const Eigen::Isometry3d& camera_from_board) const {
  std::vector<std::optional<Eigen::Vector2d>> out;
  for (const cv::Point3f& p : board().ObjectPoints())
    out.push_back(camera_.Project(camera_from_board * Eigen::Vector3d(p.x, p.y, p.z)));
  return out;
}

std::vector<int> BoardRenderer::VisiblePoints(const Eigen::Isometry3d& camera_from_board, double margin_px) const {
  std::vector<int> ids;
  const auto points = ProjectPoints(camera_from_board);
  for (size_t i = 0; i < points.size(); ++i)
    if (points[i] && camera_.InImage(*points[i], margin_px)) ids.push_back(static_cast<int>(i));
  return ids;
}

bool BoardRenderer::FullyVisible(const Eigen::Isometry3d& camera_from_board, double margin_px) const {
  const double s = board().square_size_m;
  std::vector<Eigen::Vector3d> points;
  for (const cv::Point3f& p : board().ObjectPoints()) points.emplace_back(p.x, p.y, p.z);
  // The pattern's outline grown by up to half a square of the white border: the detectors need
  // that quiet zone around the outer squares.
  const double q = std::min(options_.border_squares, 0.5) * s;
  const cv::Rect2d outline = board().Outline();
  const double x0 = outline.x - q, y0 = outline.y - q, x1 = outline.x + outline.width + q,
               y1 = outline.y + outline.height + q;
  // the outline, sampled (its image is curved)
  for (int k = 0; k <= 20; ++k) {
    const double f = k / 20.0;
    points.emplace_back(x0 + f * (x1 - x0), y0, 0.0);
    points.emplace_back(x0 + f * (x1 - x0), y1, 0.0);
    points.emplace_back(x0, y0 + f * (y1 - y0), 0.0);
    points.emplace_back(x1, y0 + f * (y1 - y0), 0.0);
  }
  for (const Eigen::Vector3d& p : points) {
    const auto px = camera_.Project(camera_from_board * p);
    if (!px || !camera_.InImage(*px, margin_px)) return false;
  }
  return true;
}

}  // namespace sv::calibration
