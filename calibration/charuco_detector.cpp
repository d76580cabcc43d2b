#include "calibration/charuco_detector.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <opencv2/aruco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "vision/core/check_fail.h"
#include "vision/core/error.h"

namespace sv::calibration {
namespace {

cv::Point2d Apply(const cv::Matx33d& h, const cv::Point2d& p) {
  const cv::Vec3d q = h * cv::Vec3d(p.x, p.y, 1.0);
  return {q[0] / q[2], q[1] / q[2]};
}

float Sample(const cv::Mat& image, double x, double y) {
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  const float fx = static_cast<float>(x - x0), fy = static_cast<float>(y - y0);
  const float* a = image.ptr<float>(y0) + x0;
  const float* b = image.ptr<float>(y0 + 1) + x0;
  const float top = a[0] + fx * (a[1] - a[0]), bottom = b[0] + fx * (b[1] - b[0]);
  return top + fy * (bottom - top);
}

}  // namespace

std::optional<cv::Point2d> RefineSaddle(const cv::Mat& grey_f, cv::Point2d p, const cv::Matx22d& map, double square_m,
                                        double margin_m, int max_half_window_px) {
  SV_REQUIRE(grey_f.type() == CV_32F, "RefineSaddle takes a float image");
  const cv::Matx22d to_board = map.inv();
  if (!std::isfinite(to_board(0, 0))) return std::nullopt;
  // The local scale: px per m along the board's shorter-imaged axis.
  const double px_per_m = std::min(std::hypot(map(0, 0), map(1, 0)), std::hypot(map(0, 1), map(1, 1)));
  const double square_px = square_m * px_per_m;
  // The window reaches at most 0.4 of a square (the next corners are a square away along the
  // edges), at least 2 px; pixels within 1.5 px of a marker (the blur) on both axes are left out.
  // Near the image's edge the window shrinks to what the image holds.
  const double edge = std::min({p.x, p.y, grey_f.cols - 1 - p.x, grey_f.rows - 1 - p.y});
  const int half = std::min({max_half_window_px, static_cast<int>(std::floor(0.4 * square_px)),
                             static_cast<int>(std::floor(edge)) - 3});
  if (half < 2) return std::nullopt;
  const double keep_m = margin_m - 1.5 / px_per_m;
  const cv::Point2d start = p;
  for (int iteration = 0; iteration < 30; ++iteration) {
    if (p.x < half + 2 || p.y < half + 2 || p.x > grey_f.cols - half - 3 || p.y > grey_f.rows - half - 3)
      return std::nullopt;
    double a00 = 0, a01 = 0, a11 = 0, b0 = 0, b1 = 0;
    const double sigma2 = 2.0 * (0.5 * half) * (0.5 * half) + 1e-9;
    for (int dy = -half; dy <= half; ++dy)
      for (int dx = -half; dx <= half; ++dx) {
        const cv::Vec2d off = to_board * cv::Vec2d(dx, dy);
        if (std::abs(off[0]) > keep_m && std::abs(off[1]) > keep_m) continue;  // inside a square: a marker's place
        const double x = p.x + dx, y = p.y + dy;
        const double gx = 0.5 * (Sample(grey_f, x + 1, y) - Sample(grey_f, x - 1, y));
        const double gy = 0.5 * (Sample(grey_f, x, y + 1) - Sample(grey_f, x, y - 1));
        const double wgt = std::exp(-(dx * dx + dy * dy) / sigma2);
        const double gxx = wgt * gx * gx, gxy = wgt * gx * gy, gyy = wgt * gy * gy;
        a00 += gxx;
        a01 += gxy;
        a11 += gyy;
        b0 += gxx * x + gxy * y;
        b1 += gxy * x + gyy * y;
      }
    const double det = a00 * a11 - a01 * a01;
    if (!(det > 1e-9 * (a00 + a11) * (a00 + a11))) return std::nullopt;  // no saddle: flat or one edge
    const cv::Point2d next((a11 * b0 - a01 * b1) / det, (a00 * b1 - a01 * b0) / det);
    const double step = cv::norm(next - p);
    p = next;
    if (cv::norm(p - start) > std::max(1.0, 0.5 * half)) return std::nullopt;  // ran off: not this corner
    if (step < 1e-3) break;
  }
  return p;
}

bool CharucoOptions::Check(std::string* why) const {
  if (min_corners < 4 || min_corners > 10000) return vision::CheckFail(why, "min_corners: must be in [4, 10000]");
  if (max_subpix_half_window_px < 2 || max_subpix_half_window_px > 30)
    return vision::CheckFail(why, "max_subpix_half_window_px: must be in [2, 30]");
  return true;
}

CharucoDetection DetectCharuco(const cv::Mat& grey, const BoardPattern& pattern, const CharucoOptions& options,
                               const vision::CameraModel* lens) {
  std::string why;
  SV_REQUIRE(options.Check(&why), why);
  SV_REQUIRE(pattern.charuco(), "DetectCharuco needs a ChArUco board");
  SV_REQUIRE(grey.type() == CV_8UC1, "DetectCharuco takes an 8-bit grey image");
  SV_REQUIRE(!lens || lens->image_size() == grey.size(), "the lens is for another image size");
  const BoardSpec& board = pattern.board();
  const cv::Ptr<cv::aruco::CharucoBoard>& cb = pattern.charuco();
  CharucoDetection out;

  const cv::Ptr<cv::aruco::DetectorParameters> params = cv::aruco::DetectorParameters::create();
  std::vector<std::vector<cv::Point2f>> found_corners, rejected;
  std::vector<int> found_ids;
  cv::aruco::detectMarkers(grey, cb->dictionary, found_corners, found_ids, params, rejected);
  // Only the board's own markers, each once (a repeated id is a false detection of one of them).
  std::map<int, int> board_marker;  // dictionary id -> index into cb->objPoints
  for (size_t i = 0; i < cb->ids.size(); ++i) board_marker[cb->ids[i]] = static_cast<int>(i);
  std::map<int, int> count;
  for (const int id : found_ids) ++count[id];
  std::vector<int> marker_of_found;  // board marker index per kept detection
  for (size_t i = 0; i < found_ids.size(); ++i) {
    const auto it = board_marker.find(found_ids[i]);
    if (it == board_marker.end() || count[found_ids[i]] > 1) continue;
    out.marker_corners.push_back(found_corners[i]);
    out.marker_ids.push_back(found_ids[i]);
    marker_of_found.push_back(it->second);
  }
  if (out.marker_ids.empty()) return out;

  if (options.opencv_interpolation) {
    out.method = "OpenCV interpolation";
    std::vector<cv::Point2f> corners;
    std::vector<int> ids;
    cv::aruco::interpolateCornersCharuco(out.marker_corners, out.marker_ids, grey, cb, corners, ids);
    std::vector<std::pair<int, cv::Point2f>> sorted;
    for (size_t i = 0; i < ids.size(); ++i) sorted.emplace_back(ids[i], corners[i]);
    std::sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [id, c] : sorted) {
      out.ids.push_back(id);
      out.corners.push_back(c);
    }
    return out;
  }

  // Which found marker sits on each square, and each found marker's board-to-image homography.
  const int w = board.grid.width;
  const double s = board.square_size_m, m = board.marker_size_m;
  std::vector<int> found_on_square(static_cast<size_t>(board.grid.area()), -1);
  std::vector<cv::Matx33d> marker_h(out.marker_ids.size());
  for (size_t f = 0; f < out.marker_ids.size(); ++f) {
    const std::vector<cv::Point3f>& obj = cb->objPoints[static_cast<size_t>(marker_of_found[f])];
    const int c = static_cast<int>(std::floor(obj[0].x / s)), r = static_cast<int>(std::floor(obj[0].y / s));
    found_on_square[static_cast<size_t>(r * w + c)] = static_cast<int>(f);
    std::vector<cv::Point2f> src;
    for (const cv::Point3f& p : obj) src.emplace_back(p.x, p.y);
    marker_h[f] = cv::getPerspectiveTransform(src, out.marker_corners[f]);
  }

  // Through the lens: one homography from the board plane to the normalized image plane.
  std::optional<cv::Matx33d> normalized_h;
  if (lens) {
    std::vector<cv::Point2f> board_pts, normalized;
    for (size_t f = 0; f < out.marker_ids.size(); ++f) {
      const std::vector<cv::Point3f>& obj = cb->objPoints[static_cast<size_t>(marker_of_found[f])];
      for (size_t k = 0; k < 4; ++k) {
        const vision::UndistortResult n = lens->Undistort({out.marker_corners[f][k].x, out.marker_corners[f][k].y});
        if (!n.ok()) continue;
        board_pts.emplace_back(obj[k].x, obj[k].y);
        normalized.emplace_back(static_cast<float>(n.normalized.x()), static_cast<float>(n.normalized.y()));
      }
    }
    if (board_pts.size() >= 8) {
      const cv::Mat h = cv::findHomography(board_pts, normalized, cv::RANSAC, 3.0 / lens->fx());
      if (!h.empty()) normalized_h = cv::Matx33d(h);
    }
  }
  out.method = normalized_h ? "markers + lens + cornerSubPix" : "markers + cornerSubPix";

  const cv::Size corner_grid = board.point_grid();
  const std::vector<cv::Point3f> object = board.ObjectPoints();
  const int n_corners = corner_grid.area();
  const double margin_m = (s - m) / 2.0;  // white margin between a corner and its markers, m
  // Board point -> pixel through the lens (nullopt beyond the lens model).
  auto through_lens = [&](const cv::Point2d& b) -> std::optional<cv::Point2d> {
    const cv::Vec3d q = *normalized_h * cv::Vec3d(b.x, b.y, 1.0);
    if (!(q[2] > 0.0)) return std::nullopt;
    const Eigen::Vector2d n(q[0] / q[2], q[1] / q[2]);
    if (!lens->IsInvertible(n)) return std::nullopt;
    const Eigen::Vector2d px = lens->Distort(n);
    return cv::Point2d(px.x(), px.y());
  };
  auto board_point = [&](int id) {
    return cv::Point2d(object[static_cast<size_t>(id)].x, object[static_cast<size_t>(id)].y);
  };
  // Per corner: its prediction through the lens and the lens' local map there (d pixel / d board).
  std::vector<std::optional<cv::Point2d>> lens_prediction(static_cast<size_t>(n_corners));
  std::vector<cv::Matx22d> lens_map(static_cast<size_t>(n_corners));
  if (normalized_h)
    for (int id = 0; id < n_corners; ++id) {
      const auto centre = through_lens(board_point(id));
      const auto xp = through_lens(board_point(id) + cv::Point2d(margin_m, 0)),
                 xm = through_lens(board_point(id) - cv::Point2d(margin_m, 0)),
                 yp = through_lens(board_point(id) + cv::Point2d(0, margin_m)),
                 ym = through_lens(board_point(id) - cv::Point2d(0, margin_m));
      if (!centre || !xp || !xm || !yp || !ym) continue;
      lens_prediction[static_cast<size_t>(id)] = centre;
      const cv::Point2d dx = (*xp - *xm) * (0.5 / margin_m), dy = (*yp - *ym) * (0.5 / margin_m);
      lens_map[static_cast<size_t>(id)] = cv::Matx22d(dx.x, dy.x, dx.y, dy.y);
    }
  // A marker's map at a board point: the derivative of its homography.
  auto marker_map = [&](int f, const cv::Point2d& b) {
    const cv::Matx33d& h = marker_h[static_cast<size_t>(f)];
    const double e = 1e-4;
    const cv::Point2d dx = (Apply(h, b + cv::Point2d(e, 0)) - Apply(h, b - cv::Point2d(e, 0))) * (0.5 / e);
    const cv::Point2d dy = (Apply(h, b + cv::Point2d(0, e)) - Apply(h, b - cv::Point2d(0, e))) * (0.5 / e);
    return cv::Matx22d(dx.x, dy.x, dx.y, dy.y);
  };
  cv::Mat grey_f;
  grey.convertTo(grey_f, CV_32F);

  std::vector<std::optional<cv::Point2f>> found(static_cast<size_t>(n_corners));
  // Refines a predicted corner on the image's saddle (RefineSaddle) with the local map there;
  // false when it cannot be refined (the squares too small, the image edge too close) or the
  // refinement runs off.
  auto refine = [&](int id, cv::Point2d p, const cv::Matx22d& map) {
    const auto q = RefineSaddle(grey_f, p, map, s, margin_m, options.max_subpix_half_window_px);
    if (!q) return false;
    found[static_cast<size_t>(id)] = cv::Point2f(static_cast<float>(q->x), static_cast<float>(q->y));
    return true;
  };

  // Seeds: the corners next to a found marker.
  for (int rr = 0; rr < corner_grid.height; ++rr)
    for (int cc = 0; cc < corner_grid.width; ++cc) {
      const int id = rr * corner_grid.width + cc;
      // The squares around inner corner (cc, rr): (cc, rr) .. (cc + 1, rr + 1).
      std::vector<int> adjacent;
      for (int dr = 0; dr <= 1; ++dr)
        for (int dc = 0; dc <= 1; ++dc) {
          const int f = found_on_square[static_cast<size_t>((rr + dr) * w + cc + dc)];
          if (f >= 0) adjacent.push_back(f);
        }
      if (adjacent.empty()) continue;
      if (lens_prediction[static_cast<size_t>(id)]) {
        refine(id, *lens_prediction[static_cast<size_t>(id)], lens_map[static_cast<size_t>(id)]);
        continue;
      }
      cv::Point2d p(0, 0);
      for (const int f : adjacent) p += Apply(marker_h[static_cast<size_t>(f)], board_point(id));
      refine(id, p * (1.0 / static_cast<double>(adjacent.size())), marker_map(adjacent.front(), board_point(id)));
    }

  // Through the lens, the board grows from the seeds to the corners no found marker vouches for
  // (near the image's edges the markers are cut off or too small to read): each is predicted
  // through the lens, corrected by how far its found neighbours lie from their own predictions
  // (the lens may be a first calibration, least sure there), and kept when the image shows the
  // chessboard's saddle there: its two black squares darker than the white margins of the others.
  for (bool grew = normalized_h.has_value(); grew;) {
    grew = false;
    for (int id = 0; id < n_corners; ++id) {
      if (found[static_cast<size_t>(id)] || !lens_prediction[static_cast<size_t>(id)]) continue;
      const int cc = id % corner_grid.width, rr = id / corner_grid.width;
      cv::Point2d correction(0, 0);
      int neighbours = 0;
      for (int dr = -1; dr <= 1; ++dr)
        for (int dc = -1; dc <= 1; ++dc) {
          const int c2 = cc + dc, r2 = rr + dr;
          if ((dr == 0 && dc == 0) || c2 < 0 || r2 < 0 || c2 >= corner_grid.width || r2 >= corner_grid.height) continue;
          const size_t n = static_cast<size_t>(r2 * corner_grid.width + c2);
          if (!found[n] || !lens_prediction[n]) continue;
          correction += cv::Point2d(*found[n]) - *lens_prediction[n];
          ++neighbours;
        }
      if (neighbours == 0) continue;
      correction *= 1.0 / neighbours;
      const cv::Point2d p = *lens_prediction[static_cast<size_t>(id)] + correction;
      double dark = 0.0, light = 0.0;
      bool inside = true;
      for (int dr = 0; dr <= 1 && inside; ++dr)
        for (int dc = 0; dc <= 1 && inside; ++dc) {
          const cv::Point2d off((dc ? 0.5 : -0.5) * margin_m, (dr ? 0.5 : -0.5) * margin_m);
          const auto q0 = through_lens(board_point(id) + off);
          if (!q0) {
            inside = false;
            break;
          }
          const cv::Point2d q = *q0 + correction;
          if (q.x < 0 || q.y < 0 || q.x > grey.cols - 1 || q.y > grey.rows - 1) {
            inside = false;
            break;
          }
          const double value = grey.at<uint8_t>(static_cast<int>(std::lround(q.y)), static_cast<int>(std::lround(q.x)));
          const bool black_square = ((cc + dc + rr + dr) % 2) == 0;  // the board's square (0, 0) is black
          (black_square ? dark : light) += value / 2.0;
        }
      if (!inside || light - dark < 30.0) continue;
      if (refine(id, p, lens_map[static_cast<size_t>(id)])) grew = true;
    }
  }

  for (int id = 0; id < n_corners; ++id)
    if (found[static_cast<size_t>(id)]) {
      out.ids.push_back(id);
      out.corners.push_back(*found[static_cast<size_t>(id)]);
    }
  if (static_cast<int>(out.ids.size()) < options.min_corners) {
    out.corners.clear();
    out.ids.clear();
  }
  return out;
}

}  // namespace sv::calibration
