#include "calibration/chessboard_renderer.h"

#include <cmath>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "vision/core/error.h"

namespace sv::calibration {

bool ChessboardRenderOptions::Check(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (supersampling < 1 || supersampling > 8) return fail("supersampling: must be in [1, 8]");
  if (!(black >= 0 && black <= 255)) return fail("black: must be in [0, 255]");
  if (!(white >= 0 && white <= 255 && white > black)) return fail("white: must be in [0, 255] and above black");
  if (!(background >= 0 && background <= 255)) return fail("background: must be in [0, 255]");
  if (!(border_squares >= 0 && border_squares <= 10)) return fail("border_squares: must be in [0, 10]");
  if (!(blur_sigma_px >= 0 && blur_sigma_px <= 5)) return fail("blur_sigma_px: must be in [0, 5]");
  if (!(noise_sigma >= 0 && noise_sigma <= 50)) return fail("noise_sigma: must be in [0, 50]");
  return true;
}

ChessboardRenderer::ChessboardRenderer(const vision::CameraModel& camera, const ChessboardSpec& board,
                                       const ChessboardRenderOptions& options)
    : camera_(camera), board_(board), options_(options), lut_(camera) {
  std::string why;
  SV_REQUIRE(board.Check(&why), why);
  SV_REQUIRE(options.Check(&why), why);
}

cv::Mat ChessboardRenderer::Render(const Eigen::Isometry3d& camera_from_board, uint32_t seed) const {
  const Eigen::Isometry3d board_from_camera = camera_from_board.inverse();
  const Eigen::Matrix3d r = board_from_camera.linear();
  const Eigen::Vector3d o = board_from_camera.translation();  // camera centre in the board frame
  const double s = board_.square_size_m;
  const double border = options_.border_squares * s;
  const double x_min = -s - border, x_max = board_.inner_corners.width * s + border;
  const double y_min = -s - border, y_max = board_.inner_corners.height * s + border;
  const int n = options_.supersampling;
  const double inv_samples = 1.0 / (n * n);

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
                if (x >= x_min && x < x_max && y >= y_min && y < y_max) {
                  value = options_.white;
                  if (x >= -s && y >= -s && x < board_.inner_corners.width * s && y < board_.inner_corners.height * s) {
                    const long cx = static_cast<long>(std::floor(x / s)), cy = static_cast<long>(std::floor(y / s));
                    if (((cx + cy) & 1L) == 0) value = options_.black;
                  }
                }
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

std::vector<std::optional<Eigen::Vector2d>> ChessboardRenderer::ProjectCorners(
    const Eigen::Isometry3d& camera_from_board) const {
  std::vector<std::optional<Eigen::Vector2d>> out;
  for (const cv::Point3f& p : board_.ObjectPoints())
    out.push_back(camera_.Project(camera_from_board * Eigen::Vector3d(p.x, p.y, p.z)));
  return out;
}

bool ChessboardRenderer::FullyVisible(const Eigen::Isometry3d& camera_from_board, double margin_px) const {
  const double s = board_.square_size_m;
  std::vector<Eigen::Vector3d> points;
  for (const cv::Point3f& p : board_.ObjectPoints()) points.emplace_back(p.x, p.y, p.z);
  // The squares' outline grown by up to half a square of the white border: the detectors need
  // that quiet zone around the outer squares.
  const double q = std::min(options_.border_squares, 0.5) * s;
  const double x0 = -s - q, y0 = -s - q, x1 = board_.inner_corners.width * s + q,
               y1 = board_.inner_corners.height * s + q;
  // the outline of the squares, sampled (its image is curved)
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

namespace sv::calibration {

std::vector<Eigen::Isometry3d> PlanCalibrationPoses(const ChessboardRenderer& renderer, int count, uint32_t seed,
                                                    double max_tilt_rad, double margin_px) {
  SV_REQUIRE(count >= 0, "count must be >= 0");
  const vision::CameraModel& cam = renderer.camera();
  const ChessboardSpec& board = renderer.board();
  const double s = board.square_size_m;
  const Eigen::Vector2d half_extent((board.inner_corners.width - 1) * s / 2, (board.inner_corners.height - 1) * s / 2);
  // Aim points in image fractions: the image centre, the four corners, points along the four
  // edges, then four interior points; the poses cycle through them. The board point put on the
  // aim moves with it from the board centre (aim at the image centre) to a corner of the board
  // (aim at an image corner), so the board reaches into the image's corners and edges, where the
  // lens model is least constrained, as a careful user holds it there.
  const std::vector<Eigen::Vector2d> aims{{0.5, 0.5}, {0, 0},     {1, 1},    {1, 0},    {0, 1},    {0.5, 0},
                                          {0.5, 1},   {0, 0.5},   {1, 0.5},  {0.25, 0}, {0.75, 1}, {0, 0.75},
                                          {1, 0.25},  {0.75, 0},  {0.25, 1}, {0, 0.25}, {1, 0.75}, {0.3, 0.3},
                                          {0.7, 0.7}, {0.7, 0.3}, {0.3, 0.7}};
  const double inset = margin_px + 1.0;
  const double renderer_border_squares = renderer.options().border_squares;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<Eigen::Isometry3d> poses;
  for (int k = 0; static_cast<int>(poses.size()) < count && k < 50 * count; ++k) {
    const Eigen::Vector2d& aim = aims[static_cast<size_t>(poses.size()) % aims.size()];
    const Eigen::Vector2d corner_pixel(inset + aim.x() * (cam.width() - 1 - 2 * inset) + 4.0 * uniform(rng),
                                       inset + aim.y() * (cam.height() - 1 - 2 * inset) + 4.0 * uniform(rng));
    const Eigen::Vector2d centre_pixel(cam.cx(), cam.cy());
    // The corner (or edge midpoint, or centre) of the board's quiet zone (FullyVisible) that goes
    // on the aim pixel.
    const double grow = s + std::min(renderer_border_squares, 0.5) * s;
    const Eigen::Vector3d anchor_in_board(half_extent.x() + (2.0 * aim.x() - 1.0) * (half_extent.x() + grow),
                                          half_extent.y() + (2.0 * aim.y() - 1.0) * (half_extent.y() + grow), 0.0);
    const vision::UndistortResult n = cam.Undistort(corner_pixel);
    if (!n.ok()) continue;
    const Eigen::Vector3d aim_ray = Eigen::Vector3d(n.normalized.x(), n.normalized.y(), 1.0).normalized();
    // Face the camera (board z along the ray), roll about the ray, then tilt about the board axes.
    const Eigen::Matrix3d facing =
        Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), aim_ray).toRotationMatrix();
    // (less on the image border: a rolled or tilted board's far corner would stick out).
    const bool on_border = aim.x() == 0.0 || aim.x() == 1.0 || aim.y() == 0.0 || aim.y() == 1.0;
    const double tilt = on_border ? 0.4 * max_tilt_rad : max_tilt_rad, roll = on_border ? 0.05 : 0.3;
    const Eigen::Matrix3d r = facing * Eigen::AngleAxisd(roll * uniform(rng), Eigen::Vector3d::UnitZ()) *
                              Eigen::AngleAxisd(tilt * uniform(rng), Eigen::Vector3d::UnitX()) *
                              Eigen::AngleAxisd(tilt * uniform(rng), Eigen::Vector3d::UnitY());
    // Distance: squares of about 18 px (image border) or 28..34 px (inside) at the aim, from
    // the lens' local scale there, so boards in a wide-angle image's corners are small enough to
    // bring corners close to the image corners, where the lens model needs them most. The board
    // backs off (squares down to ~55%) until it is visible, and only then is the anchor slid
    // towards the image centre (lines bend outwards near the edge of a wide-angle image).
    const Eigen::Vector2d towards_centre = (centre_pixel - corner_pixel).normalized();
    const auto ahead = cam.Undistort(corner_pixel + 2.0 * towards_centre);
    if (!ahead.ok()) continue;
    const Eigen::Vector3d ahead_ray = Eigen::Vector3d(ahead.normalized.x(), ahead.normalized.y(), 1.0).normalized();
    const double px_per_rad = 2.0 / std::max(1e-9, std::acos(std::clamp(aim_ray.dot(ahead_ray), -1.0, 1.0)));
    const double square_px = on_border ? 17.0 + 2.0 * uniform(rng) : 28.0 + 6.0 * uniform(rng);
    bool placed = false;
    const double start = s * px_per_rad / square_px;
    for (int g = 0; g <= 20 && !placed; ++g)
      for (double distance = start; !placed && distance < 1.8 * start; distance *= 1.06) {
        const Eigen::Vector2d pixel = corner_pixel + (centre_pixel - corner_pixel) * (0.025 * g);
        const vision::UndistortResult m = cam.Undistort(pixel);
        if (!m.ok()) continue;
        const Eigen::Vector3d ray = Eigen::Vector3d(m.normalized.x(), m.normalized.y(), 1.0).normalized();
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.linear() = r;
        pose.translation() = distance * ray - r * anchor_in_board;
        if (renderer.FullyVisible(pose, margin_px)) {
          poses.push_back(pose);
          placed = true;
        }
      }
  }
  return poses;
}

}  // namespace sv::calibration
