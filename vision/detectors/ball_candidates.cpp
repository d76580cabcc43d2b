#include "vision/detectors/ball_candidates.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Dense>
#include <opencv2/imgproc.hpp>

namespace sv::vision {
namespace {

constexpr int kArcBins = 36;  // 10 deg each
constexpr int kMaxGapBins = 4;
constexpr double kMaxChordPx = 300;  // no ball in a 640x480 frame is wider than this

struct Estimate {
  Eigen::Vector2d c;
  double r;
};

// An outline's points bucketed by 8 px cells (a counting sort), so that a circle looks only at the
// points near it: a painted line's outline has thousands of points and dozens of chord clusters.
class OutlineGrid {
 public:
  explicit OutlineGrid(const std::vector<cv::Point>& outline) {
    box_ = cv::boundingRect(outline);
    gw_ = box_.width / kCell + 1;
    gh_ = box_.height / kCell + 1;
    start_.assign(static_cast<size_t>(gw_ * gh_ + 1), 0);
    for (const cv::Point& p : outline) ++start_[Cell(p) + 1];
    for (size_t i = 1; i < start_.size(); ++i) start_[i] += start_[i - 1];
    points_.resize(outline.size());
    std::vector<int> next(start_.begin(), start_.end() - 1);
    for (const cv::Point& p : outline) points_[static_cast<size_t>(next[Cell(p)]++)] = p;
  }
  // Calls f(point) for every point in the cells overlapping the square of half-side `half` at c.
  template <typename F>
  void ForNear(const Eigen::Vector2d& c, double half, F&& f) const {
    const int x0 = std::max(0, static_cast<int>(std::floor(c.x() - half)) - box_.x) / kCell;
    const int y0 = std::max(0, static_cast<int>(std::floor(c.y() - half)) - box_.y) / kCell;
    const int x1 = std::min(gw_ - 1, (static_cast<int>(std::ceil(c.x() + half)) - box_.x) / kCell);
    const int y1 = std::min(gh_ - 1, (static_cast<int>(std::ceil(c.y() + half)) - box_.y) / kCell);
    for (int gy = y0; gy <= y1; ++gy) {
      const size_t row = static_cast<size_t>(gy * gw_);
      for (size_t k = static_cast<size_t>(start_[row + static_cast<size_t>(x0)]); x0 <= x1 && k < static_cast<size_t>(start_[row + static_cast<size_t>(x1) + 1]); ++k)
        f(points_[k]);
    }
  }

 private:
  static constexpr int kCell = 8;
  size_t Cell(const cv::Point& p) const { return static_cast<size_t>((p.y - box_.y) / kCell * gw_ + (p.x - box_.x) / kCell); }
  cv::Rect box_;
  int gw_ = 1, gh_ = 1;
  std::vector<int> start_;
  std::vector<cv::Point> points_;
};

// The share of kArcBins directions around (c, r) in which some outline point lies on the circle
// (within tol_px of it), the longest such arc; the points that do, into `inliers`.
double ArcFraction(const OutlineGrid& outline, const Eigen::Vector2d& c, double r, double tol_px,
                   std::vector<cv::Point>* inliers = nullptr) {
  std::array<bool, kArcBins> bins{};
  if (inliers) inliers->clear();
  const double lo = std::max(0.0, r - tol_px), hi = r + tol_px;
  const double lo2 = lo * lo, hi2 = hi * hi;
  outline.ForNear(c, hi, [&](const cv::Point& p) {
    const double dx = p.x - c.x(), dy = p.y - c.y();
    const double d2 = dx * dx + dy * dy;
    if (d2 < lo2 || d2 > hi2) return;
    const double a = std::atan2(dy, dx) + M_PI;
    bins[static_cast<size_t>(std::min(kArcBins - 1, static_cast<int>(a / (2 * M_PI) * kArcBins)))] = true;
    if (inliers) inliers->push_back(p);
  });
  // The longest run around the circle, across gaps of up to kMaxGapBins empty bins (a dark patch on
  // the ball's rim dents its outline by 30-40 deg): "a third of a full circle" is one arc, not
  // pieces of the outline scattered around a circle.
  if (std::count(bins.begin(), bins.end(), true) == kArcBins) return 1.0;
  int start = 0;
  while (bins[static_cast<size_t>(start)]) ++start;  // an empty bin: runs start after it
  int best = 0, run = 0, gap = 0;
  for (int k = 1; k <= kArcBins; ++k) {
    if (bins[static_cast<size_t>((start + k) % kArcBins)]) {
      run += gap + 1;
      gap = 0;
      best = std::max(best, run);
    } else if (run > 0 && ++gap > kMaxGapBins) {
      run = 0;
      gap = 0;
    }
  }
  return static_cast<double>(best) / kArcBins;
}

// Algebraic least-squares circle (Kasa): x^2 + y^2 + D x + E y + F = 0.
std::optional<Estimate> FitCircle(const std::vector<cv::Point>& pts) {
  if (pts.size() < 5) return std::nullopt;
  Eigen::MatrixXd a(pts.size(), 3);
  Eigen::VectorXd b(pts.size());
  for (size_t i = 0; i < pts.size(); ++i) {
    a(static_cast<Eigen::Index>(i), 0) = pts[i].x;
    a(static_cast<Eigen::Index>(i), 1) = pts[i].y;
    a(static_cast<Eigen::Index>(i), 2) = 1.0;
    b(static_cast<Eigen::Index>(i)) = -(static_cast<double>(pts[i].x) * pts[i].x + static_cast<double>(pts[i].y) * pts[i].y);
  }
  const Eigen::Vector3d s = a.colPivHouseholderQr().solve(b);
  const Eigen::Vector2d c(-s[0] / 2, -s[1] / 2);
  const double r2 = c.squaredNorm() - s[2];
  if (!(r2 > 0) || !c.allFinite()) return std::nullopt;
  return Estimate{c, std::sqrt(r2)};
}

// Where the perpendicular bisectors of chords (a0, a1) and (b0, b1) meet, with the mean distance
// of the four ends from there; nullopt for near-parallel chords or ends not on one circle.
std::optional<Estimate> BisectorCentre(const Eigen::Vector2d& a0, const Eigen::Vector2d& a1, const Eigen::Vector2d& b0,
                                       const Eigen::Vector2d& b1) {
  const Eigen::Vector2d da = a1 - a0, db = b1 - b0;
  const double la = da.norm(), lb = db.norm();
  const double cross = da.x() * db.y() - da.y() * db.x();
  if (std::abs(cross) < std::sin(10.0 * M_PI / 180.0) * la * lb) return std::nullopt;
  // Bisector of a: points p with (p - ma) . da = 0; same for b. Solve [da; db] p = [da.ma; db.mb].
  const Eigen::Vector2d ma = 0.5 * (a0 + a1), mb = 0.5 * (b0 + b1);
  Eigen::Matrix2d m;
  m << da.x(), da.y(), db.x(), db.y();
  const Eigen::Vector2d rhs(da.dot(ma), db.dot(mb));
  const Eigen::Vector2d c = m.inverse() * rhs;
  if (!c.allFinite()) return std::nullopt;
  const std::array<double, 4> d = {(a0 - c).norm(), (a1 - c).norm(), (b0 - c).norm(), (b1 - c).norm()};
  const double mean = (d[0] + d[1] + d[2] + d[3]) / 4;
  const auto [lo, hi] = std::minmax_element(d.begin(), d.end());
  if (*hi - *lo > 0.2 * mean + 1.5) return std::nullopt;
  return Estimate{c, mean};
}

// The share of the disc's pixels (inside the image) that are set in `mask`.
double DiscFill(const cv::Mat& mask, const Eigen::Vector2d& c, double r) {
  int in = 0, all = 0;
  const int y0 = std::max(0, static_cast<int>(std::floor(c.y() - r))), y1 = std::min(mask.rows - 1, static_cast<int>(std::ceil(c.y() + r)));
  for (int y = y0; y <= y1; ++y) {
    const double dy = y - c.y();
    if (dy * dy > r * r) continue;
    const double dx = std::sqrt(r * r - dy * dy);
    const int x0 = std::max(0, static_cast<int>(std::ceil(c.x() - dx))), x1 = std::min(mask.cols - 1, static_cast<int>(std::floor(c.x() + dx)));
    const uint8_t* row = mask.ptr<uint8_t>(y);
    for (int x = x0; x <= x1; ++x) in += row[x] != 0;
    all += std::max(0, x1 - x0 + 1);
  }
  return all > 0 ? static_cast<double>(in) / all : 0.0;
}

bool InRange(const std::optional<std::pair<double, double>>& range, double r, double widen = 1.0) {
  return range && r >= range->first / widen && r <= range->second * widen;
}

}  // namespace

std::optional<double> ExpectedBallRadiusPx(const Projection& projection, const Eigen::Vector2d& center_px, double diameter_m) {
  const double r = diameter_m / 2;
  const auto ray = projection.PixelToRay(center_px);
  if (!ray) return std::nullopt;
  const Eigen::Vector3d cam = projection.camera_position_in_ego();
  if (std::abs(ray->z()) < 1e-9) return std::nullopt;
  const double t = (r - cam.z()) / ray->z();
  if (!(t > r)) return std::nullopt;  // behind the camera, or the camera inside the ball
  const Eigen::Vector3d p = cam + t * *ray;
  Eigen::Vector3d u1 = ray->cross(Eigen::Vector3d::UnitZ());
  if (u1.norm() < 1e-6) u1 = ray->cross(Eigen::Vector3d::UnitX());
  u1.normalize();
  const Eigen::Vector3d u2 = ray->cross(u1).normalized();
  double sum = 0;
  int n = 0;
  for (const Eigen::Vector3d& u : {u1, Eigen::Vector3d(-u1), u2, Eigen::Vector3d(-u2)}) {
    const auto px = projection.EgoToPixel(p + r * u);
    if (!px) continue;
    sum += (*px - center_px).norm();
    ++n;
  }
  if (n == 0) return std::nullopt;
  return sum / n;
}

std::vector<BallCircle> CirclesInOutline(const std::vector<cv::Point>& outline, const RadiusRange& range, const BallCandidateOptions& o) {
  std::vector<BallCircle> out;
  if (static_cast<int>(outline.size()) < o.min_outline_px) return out;
  std::vector<cv::Point> poly;
  cv::approxPolyDP(outline, poly, o.contour_epsilon_px, /*closed=*/true);
  const int n = static_cast<int>(poly.size());
  if (n < 3) return out;
  auto vertex = [&](int i) { return Eigen::Vector2d(poly[static_cast<size_t>((i % n + n) % n)].x, poly[static_cast<size_t>((i % n + n) % n)].y); };
  // Votes: pairs of chords (RDP edges) up to max_chord_span apart along the outline.
  std::vector<Estimate> votes;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d a0 = vertex(i), a1 = vertex(i + 1);
    const double la = (a1 - a0).norm();
    if (la < 2.0 || la > 2 * kMaxChordPx) continue;
    for (int k = 1; k <= o.max_chord_span && k < n; ++k) {
      const Eigen::Vector2d b0 = vertex(i + k), b1 = vertex(i + k + 1);
      const double lb = (b1 - b0).norm();
      if (lb < 2.0 || lb > 2 * kMaxChordPx) continue;
      const auto e = BisectorCentre(a0, a1, b0, b1);
      if (e && InRange(range(e->c), e->r, 1.25)) votes.push_back(*e);
    }
  }
  // Votes that agree are one circle (greedy clusters around running means).
  struct Cluster {
    Eigen::Vector2d c{0, 0};
    double r = 0;
    int n = 0;
  };
  std::vector<Cluster> clusters;
  for (const Estimate& e : votes) {
    Cluster* joined = nullptr;
    for (Cluster& cl : clusters)
      if ((e.c - cl.c).norm() <= 0.25 * cl.r + 1.0 && std::abs(e.r - cl.r) <= 0.25 * cl.r + 1.0) {
        joined = &cl;
        break;
      }
    if (!joined) joined = &clusters.emplace_back();
    joined->c = (joined->c * joined->n + e.c) / (joined->n + 1);
    joined->r = (joined->r * joined->n + e.r) / (joined->n + 1);
    ++joined->n;
  }
  std::vector<cv::Point> inliers;
  const OutlineGrid grid(outline);
  for (const Cluster& cl : clusters) {
    const auto tol = [&](double r) { return std::max(1.0, o.outline_tolerance * r); };
    Estimate best{cl.c, cl.r};
    double arc = ArcFraction(grid, best.c, best.r, tol(best.r), &inliers);
    if (arc < o.min_arc_fraction) continue;
    // Refine on the outline points that lie on it, once (kept when it covers as much and is a
    // ball's size: the fit shrinks towards a blob that is only the ball's lit part).
    if (const auto fit = FitCircle(inliers)) {
      const double refit_arc = ArcFraction(grid, fit->c, fit->r, tol(fit->r));
      if (refit_arc >= arc && InRange(range(fit->c), fit->r)) {
        best = *fit;
        arc = refit_arc;
      }
    }
    if (!InRange(range(best.c), best.r)) continue;
    out.push_back({best.c, best.r, arc});
  }
  return out;
}

std::vector<BallCircle> FindBallCircles(const FrameContext& ctx, const cv::Mat& white, const BallCandidateOptions& o, int close_px) {
  std::vector<BallCircle> all;
  if (ctx.field_mask.empty() || white.empty()) return all;
  const cv::Rect image(0, 0, white.cols, white.rows);
  const int margin = static_cast<int>(std::ceil(o.max_radius_px));
  cv::Rect roi = ctx.field_polygon.empty() ? image : cv::boundingRect(ctx.field_polygon);
  roi = cv::Rect(roi.x - margin, roi.y - margin, roi.width + 2 * margin, roi.height + 2 * margin) & image;
  if (roi.area() == 0) return all;

  // The radius range at a centre, cached on an 8 px grid (it changes slowly across the image).
  constexpr int kCell = 8;
  const int gw = (white.cols + kCell - 1) / kCell, gh = (white.rows + kCell - 1) / kCell;
  std::vector<std::optional<std::pair<double, double>>> cache(static_cast<size_t>(gw * gh));
  std::vector<bool> known(cache.size(), false);
  const bool posed = ctx.frame.has_pose;
  const RadiusRange range = [&](const Eigen::Vector2d& c) -> std::optional<std::pair<double, double>> {
    if (!posed) return std::make_pair(o.min_radius_px, o.max_radius_px);
    const int gx = std::clamp(static_cast<int>(c.x()) / kCell, 0, gw - 1), gy = std::clamp(static_cast<int>(c.y()) / kCell, 0, gh - 1);
    const size_t k = static_cast<size_t>(gy * gw + gx);
    if (!known[k]) {
      known[k] = true;
      const Eigen::Vector2d cell((gx + 0.5) * kCell, (gy + 0.5) * kCell);
      if (const auto r = ExpectedBallRadiusPx(ctx.projection, cell, o.diameter_m))
        cache[k] = std::make_pair(*r * (1 - o.radius_tolerance), *r * (1 + o.radius_tolerance));
    }
    return cache[k];
  };

  std::vector<std::vector<cv::Point>> contours;
  cv::Mat mask = white(roi);
  if (close_px > 1) {
    cv::Mat closed;
    cv::morphologyEx(mask, closed, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, {close_px, close_px}));
    mask = closed;
  }
  // Every outline, the holes' too: a ball joined to a painted line that loops around it is part of
  // the line's component, and its edge against the grass is the boundary of that loop's hole.
  cv::findContours(mask, contours, cv::RETR_LIST, cv::CHAIN_APPROX_NONE, roi.tl());
  for (const auto& contour : contours) {
    if (static_cast<int>(contour.size()) < o.min_outline_px) continue;
    // Within or touching the field boundary: some point of the outline lies inside it.
    bool touches = false;
    for (size_t i = 0; i < contour.size() && !touches; i += 2) touches = ctx.field_mask.at<uint8_t>(contour[i]) != 0;
    if (!touches) continue;
    for (const BallCircle& c : CirclesInOutline(contour, range, o)) all.push_back(c);
  }
  if (o.field_margin_px >= 0) {
    // The lowest point of the circle, or a field pixel within the margin of it.
    const auto on_field = [&](const BallCircle& c) {
      const int u = static_cast<int>(std::lround(c.center_px.x())), v = static_cast<int>(std::lround(c.center_px.y() + c.radius_px));
      for (int dv = -o.field_margin_px; dv <= o.field_margin_px; ++dv)
        for (int du = -o.field_margin_px; du <= o.field_margin_px; ++du) {
          const int x = u + du, y = v + dv;
          if (x >= 0 && y >= 0 && x < ctx.field_mask.cols && y < ctx.field_mask.rows && ctx.field_mask.at<uint8_t>(y, x)) return true;
        }
      return false;
    };
    all.erase(std::remove_if(all.begin(), all.end(), [&](const BallCircle& c) { return !on_field(c); }), all.end());
  }
  for (BallCircle& c : all) c.fill = DiscFill(white, c.center_px, 0.8 * c.radius_px);
  all.erase(std::remove_if(all.begin(), all.end(), [&](const BallCircle& c) { return c.fill < o.min_fill; }), all.end());
  // Best first; none within half a radius of a better one.
  std::sort(all.begin(), all.end(), [](const BallCircle& a, const BallCircle& b) { return a.arc_fraction > b.arc_fraction; });
  std::vector<BallCircle> out;
  for (const BallCircle& c : all) {
    if (static_cast<int>(out.size()) >= o.max_candidates) break;
    const bool near = std::any_of(out.begin(), out.end(), [&](const BallCircle& k) {
      return (k.center_px - c.center_px).norm() < 0.5 * std::max(k.radius_px, c.radius_px);
    });
    if (!near) out.push_back(c);
  }
  return out;
}

}  // namespace sv::vision
