#include "calibration/board_poses.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "vision/core/check_fail.h"
#include "vision/core/error.h"

namespace sv::calibration {
namespace {

// Aim points in image fractions: the image centre, the four corners, points along the four
// edges, then four interior points.
const std::vector<Eigen::Vector2d>& Aims() {
  static const std::vector<Eigen::Vector2d> kAims{{0.5, 0.5}, {0, 0},     {1, 1},    {1, 0},    {0, 1},    {0.5, 0},
                                                  {0.5, 1},   {0, 0.5},   {1, 0.5},  {0.25, 0}, {0.75, 1}, {0, 0.75},
                                                  {1, 0.25},  {0.75, 0},  {0.25, 1}, {0, 0.25}, {1, 0.75}, {0.3, 0.3},
                                                  {0.7, 0.7}, {0.7, 0.3}, {0.3, 0.7}};
  return kAims;
}

bool OnBorder(const Eigen::Vector2d& aim) { return aim.x() == 0.0 || aim.x() == 1.0 || aim.y() == 0.0 || aim.y() == 1.0; }

Eigen::Vector3d Ray(const vision::UndistortResult& n) {
  return Eigen::Vector3d(n.normalized.x(), n.normalized.y(), 1.0).normalized();
}

// Pixels per radian at `pixel` towards the image centre: the lens' local scale there.
std::optional<double> PixelsPerRadian(const vision::CameraModel& cam, const Eigen::Vector2d& pixel) {
  const Eigen::Vector2d towards_centre = (Eigen::Vector2d(cam.cx(), cam.cy()) - pixel).normalized();
  const auto here = cam.Undistort(pixel), ahead = cam.Undistort(pixel + 2.0 * towards_centre);
  if (!here.ok() || !ahead.ok()) return std::nullopt;
  return 2.0 / std::max(1e-9, std::acos(std::clamp(Ray(here).dot(Ray(ahead)), -1.0, 1.0)));
}

// Faces the camera along `ray` (board z along it), rolled about it, then tilted about the board axes.
Eigen::Matrix3d Orientation(const Eigen::Vector3d& ray, double roll, double tilt_x, double tilt_y) {
  const Eigen::Matrix3d facing = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), ray).toRotationMatrix();
  return facing * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(tilt_x, Eigen::Vector3d::UnitX()) *
         Eigen::AngleAxisd(tilt_y, Eigen::Vector3d::UnitY());
}

}  // namespace

bool PartialPoseOptions::Check(std::string* why) const {
  if (!(max_tilt_rad >= 0 && max_tilt_rad <= 1.2)) return vision::CheckFail(why, "max_tilt_rad: must be in [0, 1.2]");
  if (!(border_square_px >= 8 && border_square_px <= 400)) return vision::CheckFail(why, "border_square_px: must be in [8, 400]");
  if (!(inside_square_px >= 8 && inside_square_px <= 400)) return vision::CheckFail(why, "inside_square_px: must be in [8, 400]");
  if (!(overhang_squares >= 0 && overhang_squares <= 10)) return vision::CheckFail(why, "overhang_squares: must be in [0, 10]");
  if (!(inset_px >= 0 && inset_px <= 100)) return vision::CheckFail(why, "inset_px: must be in [0, 100]");
  if (min_visible_points < 4 || min_visible_points > 10000) return vision::CheckFail(why, "min_visible_points: must be in [4, 10000]");
  if (!(margin_px >= 0 && margin_px <= 100)) return vision::CheckFail(why, "margin_px: must be in [0, 100]");
  return true;
}

std::vector<Eigen::Isometry3d> PlanCalibrationPoses(const BoardRenderer& renderer, int count, uint32_t seed,
                                                    double max_tilt_rad, double margin_px) {
  SV_REQUIRE(count >= 0, "count must be >= 0");
  const vision::CameraModel& cam = renderer.camera();
  const BoardSpec& board = renderer.board();
  const double s = board.square_size_m;
  const cv::Rect2d outline = board.Outline();
  const Eigen::Vector2d centre(outline.x + outline.width / 2, outline.y + outline.height / 2);
  // The board point put on the aim moves with it from the board centre (aim at the image centre)
  // to a corner of the board's quiet zone (aim at an image corner), so the board reaches into the
  // image's corners and edges, where the lens model is least constrained.
  const double grow = std::min(renderer.options().border_squares, 0.5) * s;
  const Eigen::Vector2d half(outline.width / 2 + grow, outline.height / 2 + grow);
  const double inset = margin_px + 1.0;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<Eigen::Isometry3d> poses;
  for (int k = 0; static_cast<int>(poses.size()) < count && k < 50 * count; ++k) {
    const Eigen::Vector2d& aim = Aims()[static_cast<size_t>(poses.size()) % Aims().size()];
    const Eigen::Vector2d corner_pixel(inset + aim.x() * (cam.width() - 1 - 2 * inset) + 4.0 * uniform(rng),
                                       inset + aim.y() * (cam.height() - 1 - 2 * inset) + 4.0 * uniform(rng));
    const Eigen::Vector2d centre_pixel(cam.cx(), cam.cy());
    const Eigen::Vector3d anchor_in_board(centre.x() + (2.0 * aim.x() - 1.0) * half.x(),
                                          centre.y() + (2.0 * aim.y() - 1.0) * half.y(), 0.0);
    const vision::UndistortResult n = cam.Undistort(corner_pixel);
    if (!n.ok()) continue;
    const bool on_border = OnBorder(aim);
    const double tilt = on_border ? 0.4 * max_tilt_rad : max_tilt_rad, roll = on_border ? 0.05 : 0.3;
    // (drawn in the order the first version of this planner happened to draw them, so the rendered
    // sets and the figures quoted from them stay as they were)
    const double t2 = tilt * uniform(rng), t1 = tilt * uniform(rng), r0 = roll * uniform(rng);
    const Eigen::Matrix3d r = Orientation(Ray(n), r0, t1, t2);
    // Distance: squares of about 18 px (image border) or 28..34 px (inside) at the aim, so boards in
    // a wide-angle image's corners are small enough to bring points close to the image corners. The
    // board backs off (squares down to ~55%) until it is visible, and only then is the anchor slid
    // towards the image centre (lines bend outwards near the edge of a wide-angle image).
    const auto px_per_rad = PixelsPerRadian(cam, corner_pixel);
    if (!px_per_rad) continue;
    const double square_px = on_border ? 17.0 + 2.0 * uniform(rng) : 28.0 + 6.0 * uniform(rng);
    bool placed = false;
    const double start = s * *px_per_rad / square_px;
    for (int g = 0; g <= 20 && !placed; ++g)
      for (double distance = start; !placed && distance < 1.8 * start; distance *= 1.06) {
        const Eigen::Vector2d pixel = corner_pixel + (centre_pixel - corner_pixel) * (0.025 * g);
        const vision::UndistortResult m = cam.Undistort(pixel);
        if (!m.ok()) continue;
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.linear() = r;
        pose.translation() = distance * Ray(m) - r * anchor_in_board;
        if (renderer.FullyVisible(pose, margin_px)) {
          poses.push_back(pose);
          placed = true;
        }
      }
  }
  return poses;
}

std::vector<Eigen::Isometry3d> PlanPartialViewPoses(const BoardRenderer& renderer, int count, uint32_t seed,
                                                    const PartialPoseOptions& options) {
  SV_REQUIRE(count >= 0, "count must be >= 0");
  std::string why;
  SV_REQUIRE(options.Check(&why), why);
  const vision::CameraModel& cam = renderer.camera();
  const BoardSpec& board = renderer.board();
  const double s = board.square_size_m;
  const cv::Rect2d outline = board.Outline();
  const Eigen::Vector2d centre(outline.x + outline.width / 2, outline.y + outline.height / 2);
  // At a border aim, the board point on the aim pixel lies overhang_squares inside the outline's
  // matching corner or edge: the rest of the board reaches into the image from there.
  const Eigen::Vector2d half(std::max(0.0, outline.width / 2 - options.overhang_squares * s),
                             std::max(0.0, outline.height / 2 - options.overhang_squares * s));
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<Eigen::Isometry3d> poses;
  for (int k = 0; static_cast<int>(poses.size()) < count && k < 50 * count; ++k) {
    const Eigen::Vector2d& aim = Aims()[static_cast<size_t>(poses.size()) % Aims().size()];
    const bool on_border = OnBorder(aim);
    const double jitter_x = 4.0 * uniform(rng), jitter_y = 4.0 * uniform(rng);
    const double inset = on_border ? options.inset_px : 0.0;
    const Eigen::Vector2d pixel(inset + aim.x() * (cam.width() - 1 - 2 * inset) + (aim.x() == 0.0 || aim.x() == 1.0 ? 0.0 : jitter_x),
                                inset + aim.y() * (cam.height() - 1 - 2 * inset) + (aim.y() == 0.0 || aim.y() == 1.0 ? 0.0 : jitter_y));
    const vision::UndistortResult n = cam.Undistort(pixel);
    if (!n.ok()) continue;
    const Eigen::Vector3d anchor_in_board =
        on_border ? Eigen::Vector3d(centre.x() + (2.0 * aim.x() - 1.0) * half.x(), centre.y() + (2.0 * aim.y() - 1.0) * half.y(), 0.0)
                  : Eigen::Vector3d(centre.x(), centre.y(), 0.0);
    const double tilt = on_border ? 0.4 * options.max_tilt_rad : options.max_tilt_rad, roll = on_border ? 0.1 : 0.3;
    const double r0 = roll * uniform(rng), t1 = tilt * uniform(rng), t2 = tilt * uniform(rng);
    const Eigen::Matrix3d r = Orientation(Ray(n), r0, t1, t2);
    const auto px_per_rad = PixelsPerRadian(cam, pixel);
    if (!px_per_rad) continue;
    const double square_px = (on_border ? options.border_square_px : options.inside_square_px) * (1.0 + 0.1 * uniform(rng));
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = r;
    pose.translation() = (s * *px_per_rad / square_px) * Ray(n) - r * anchor_in_board;
    if (static_cast<int>(renderer.VisiblePoints(pose, options.margin_px).size()) >= options.min_visible_points)
      poses.push_back(pose);
  }
  return poses;
}

}  // namespace sv::calibration
