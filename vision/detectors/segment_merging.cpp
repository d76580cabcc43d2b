#include "vision/detectors/segment_merging.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "vision/core/check_fail.h"
#include "vision/core/error.h"

namespace sv::vision {

bool MergeOptions::Check(std::string* why) const {
  if (!(max_distance > 0)) return CheckFail(why, "max_distance: must be > 0");
  if (!(max_angle_deg > 0 && max_angle_deg <= 90)) return CheckFail(why, "max_angle_deg: must be in (0, 90]");
  return true;
}

Segment2 MergeTwo(const Segment2& x, const Segment2& y) {
  const double lx = x.Length(), ly = y.Length();
  const double r = lx + ly > 0 ? lx / (lx + ly) : 0.5;
  const Eigen::Vector2d p = r * x.Midpoint() + (1 - r) * y.Midpoint();
  const Eigen::Vector2d dir = (lx >= ly ? x : y).Direction();
  double lo = 1e300, hi = -1e300;
  for (const Eigen::Vector2d& e : {x.a, x.b, y.a, y.b}) {
    const double t = (e - p).dot(dir);
    lo = std::min(lo, t);
    hi = std::max(hi, t);
  }
  return {p + lo * dir, p + hi * dir};
}

namespace {

// Whether the segments' bounding boxes are more than d apart along x or y: then so are the
// segments (a cheap test that spares most pairs the exact distance).
bool FartherApartThan(const Segment2& x, const Segment2& y, double d) {
  for (int k = 0; k < 2; ++k) {
    const double x_lo = std::min(x.a[k], x.b[k]), x_hi = std::max(x.a[k], x.b[k]);
    const double y_lo = std::min(y.a[k], y.b[k]), y_hi = std::max(y.a[k], y.b[k]);
    if (y_lo - x_hi > d || x_lo - y_hi > d) return true;
  }
  return false;
}

}  // namespace

std::vector<Segment2> MergeAll(const std::vector<Segment2>& segments, const MergeOptions& options,
                               std::vector<std::vector<int>>* sources) {
  std::string why;
  SV_REQUIRE(options.Check(&why), why);
  struct Item {
    Segment2 s;
    std::vector<int> from;
  };
  std::vector<Item> n;
  n.reserve(segments.size());
  for (size_t i = 0; i < segments.size(); ++i) n.push_back({segments[i], {static_cast<int>(i)}});
  // REPEAT ... UNTIL |N| = m: one pass merges each X with the first close Y still in M.
  while (true) {
    std::vector<Item> m = std::move(n);
    const size_t count = m.size();
    n.clear();
    // "Any element of M": we take them in order, which keeps the result deterministic.
    std::vector<bool> used(m.size(), false);
    for (size_t i = 0; i < m.size(); ++i) {
      if (used[i]) continue;
      used[i] = true;
      bool merged = false;
      for (size_t j = i + 1; j < m.size(); ++j) {
        if (used[j]) continue;
        if (!FartherApartThan(m[i].s, m[j].s, options.max_distance) && MinDistance(m[i].s, m[j].s) < options.max_distance &&
            AngleDiffDeg(m[i].s, m[j].s) < options.max_angle_deg) {
          Item q{MergeTwo(m[i].s, m[j].s), std::move(m[i].from)};
          q.from.insert(q.from.end(), m[j].from.begin(), m[j].from.end());
          n.push_back(std::move(q));
          used[j] = true;
          merged = true;
          break;
        }
      }
      if (!merged) n.push_back(std::move(m[i]));
    }
    if (n.size() == count) break;
  }
  std::vector<Segment2> out;
  out.reserve(n.size());
  if (sources) sources->clear();
  for (auto& item : n) {
    out.push_back(item.s);
    if (sources) {
      std::sort(item.from.begin(), item.from.end());
      sources->push_back(std::move(item.from));
    }
  }
  return out;
}

}  // namespace sv::vision
