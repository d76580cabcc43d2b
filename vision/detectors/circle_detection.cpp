#include "vision/detectors/circle_detection.h"

#include <algorithm>
#include <cmath>

#include "vision/core/check_fail.h"
#include "vision/core/error.h"

namespace sv::vision {

bool CircleFitOptions::Check(std::string* why) const {
  if (!(radius_m > 0)) return CheckFail(why, "radius_m: must be > 0");
  if (!(radius_tolerance_m > 0 && radius_tolerance_m < radius_m)) return CheckFail(why, "radius_tolerance_m: must be in (0, radius_m)");
  if (min_points < 1) return CheckFail(why, "min_points: must be >= 1");
  if (!(max_spread_m > 0)) return CheckFail(why, "max_spread_m: must be > 0");
  if (max_candidates < 1 || max_candidates > 100) return CheckFail(why, "max_candidates: must be in [1, 100]");
  if (max_segments < 3 || max_segments > 100000) return CheckFail(why, "max_segments: must be in [3, 100000]");
  return true;
}

namespace {

// Algorithm 1 with the options' refinements over all of `segments` (DetectCircle bounds them).
std::optional<CircleFit> Detect(const std::vector<Segment2>& segments, const CircleFitOptions& o, const CircleCheck& check) {
  auto tolerance = [&](const Segment2& s) {
    if (!o.chord_tolerance) return o.radius_tolerance_m;
    const double half = std::min(0.5 * s.Length(), o.radius_m);
    return o.radius_tolerance_m + (o.radius_m - std::sqrt(o.radius_m * o.radius_m - half * half));
  };
  std::vector<Eigen::Vector2d> points;
  std::vector<std::pair<int, int>> pairs;
  // "For all X, Y in S, X != Y": the bisector intersection is symmetric, so each unordered pair once.
  for (size_t i = 0; i < segments.size(); ++i) {
    const Line2 xb = PerpendicularBisector(segments[i]);
    const double tol_i = tolerance(segments[i]);
    for (size_t j = i + 1; j < segments.size(); ++j) {
      // Bisectors of (nearly) parallel chords meet far away or nowhere: no usable centre.
      const auto c = Intersect(xb, PerpendicularBisector(segments[j]), std::sin(5.0 * M_PI / 180.0));
      if (!c) continue;
      if (std::abs(DistanceToSegment(*c, segments[i]) - o.radius_m) < tol_i &&
          std::abs(DistanceToSegment(*c, segments[j]) - o.radius_m) < tolerance(segments[j])) {
        points.push_back(*c);
        pairs.emplace_back(static_cast<int>(i), static_cast<int>(j));
      }
    }
  }
  // The fit of the points `keep`, when they meet Algorithm 1's conditions (or the all-pairs rule).
  auto fit_of = [&](const std::vector<size_t>& keep) -> std::optional<CircleFit> {
    CircleFit fit;
    std::vector<bool> contributed(segments.size(), false);
    for (size_t k : keep) {
      fit.points.push_back(points[k]);
      contributed[static_cast<size_t>(pairs[k].first)] = contributed[static_cast<size_t>(pairs[k].second)] = true;
    }
    if (static_cast<int>(keep.size()) < o.min_points) {
      // Fewer points than Algorithm 1 asks: enough when every pair of at least three segments agrees.
      const auto n = static_cast<size_t>(std::count(contributed.begin(), contributed.end(), true));
      if (!(o.all_pairs_agree && n >= 3 && keep.size() == n * (n - 1) / 2)) return std::nullopt;
    }
    fit.spread_m = MaxPointDistance(fit.points);
    if (!(fit.spread_m < o.max_spread_m)) return std::nullopt;
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const auto& p : fit.points) mean += p;
    fit.center = mean / static_cast<double>(fit.points.size());
    for (size_t i = 0; i < segments.size(); ++i)
      if (contributed[i]) fit.segments.push_back(static_cast<int>(i));
    return fit;
  };
  // P: all points (Algorithm 1), or the largest cluster of them.
  if (!o.cluster || points.empty()) {
    std::vector<size_t> all(points.size());
    for (size_t k = 0; k < points.size(); ++k) all[k] = k;
    auto fit = fit_of(all);
    if (fit && check && !check(fit->center)) return std::nullopt;
    return fit;
  }
  // The cluster around each point (those within max_spread_m / 2 of it), largest first; with a
  // check, a point already in a tried cluster seeds no further one.
  const double radius = 0.5 * o.max_spread_m;
  auto cluster_of = [&](size_t k) {
    std::vector<size_t> near;
    for (size_t m = 0; m < points.size(); ++m)
      if ((points[m] - points[k]).norm() < radius) near.push_back(m);
    return near;
  };
  // Ranked by size. With the unmerged segments there can be thousands of points, all in one
  // cluster near a circle: beyond kExactPoints, the sizes are counted among every stride-th point
  // only (the ranking, not the clusters, is approximate).
  constexpr size_t kExactPoints = 600;
  const size_t stride = (points.size() + kExactPoints - 1) / kExactPoints;
  std::vector<size_t> sizes(points.size(), 0);
  for (size_t k = 0; k < points.size(); ++k)
    for (size_t m = 0; m < points.size(); m += stride) sizes[k] += (points[m] - points[k]).norm() < radius;
  std::vector<size_t> order(points.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return sizes[a] > sizes[b]; });
  if (!check) return fit_of(cluster_of(order[0]));
  std::vector<bool> tried(points.size(), false);
  int candidates = 0, attempts = 0;
  for (size_t k : order) {
    if (tried[k]) continue;
    if (++attempts > 4 * o.max_candidates) break;  // the rest are small clusters
    const std::vector<size_t> cluster = cluster_of(k);
    for (size_t m : cluster) tried[m] = true;
    auto fit = fit_of(cluster);
    if (!fit) continue;  // smaller clusters fail the point count too, unless all their pairs agree
    if (check(fit->center)) return fit;
    if (++candidates >= o.max_candidates) break;
  }
  return std::nullopt;
}

}  // namespace

std::optional<CircleFit> DetectCircle(const std::vector<Segment2>& segments, const CircleFitOptions& o, const CircleCheck& check) {
  std::string why;
  SV_REQUIRE(o.Check(&why), why);
  if (static_cast<int>(segments.size()) <= o.max_segments) return Detect(segments, o, check);
  // The longest max_segments, in their input order; the fit's indices map back to the input's.
  std::vector<int> kept(segments.size());
  for (size_t i = 0; i < kept.size(); ++i) kept[i] = static_cast<int>(i);
  std::stable_sort(kept.begin(), kept.end(), [&](int a, int b) {
    return segments[static_cast<size_t>(a)].Length() > segments[static_cast<size_t>(b)].Length();
  });
  kept.resize(static_cast<size_t>(o.max_segments));
  std::sort(kept.begin(), kept.end());
  std::vector<Segment2> longest;
  longest.reserve(kept.size());
  for (int i : kept) longest.push_back(segments[static_cast<size_t>(i)]);
  auto fit = Detect(longest, o, check);
  if (fit)
    for (int& i : fit->segments) i = kept[static_cast<size_t>(i)];
  return fit;
}

}  // namespace sv::vision
