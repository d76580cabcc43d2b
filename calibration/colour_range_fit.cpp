#include "calibration/colour_range_fit.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "vision/core/check_fail.h"
#include "vision/core/error.h"

namespace sv::calibration {
namespace {

using vision::HsvRange;
constexpr int kHues = 180;

// The p-th percentile (0..100) of sorted values, by nearest rank.
int Percentile(const std::vector<int>& sorted, double p) {
  const double pos = p / 100.0 * static_cast<double>(sorted.size() - 1);
  return sorted[static_cast<size_t>(std::lround(pos))];
}

// Hue bounds [lo, hi] (hi may exceed 179: unwrapped) of the samples' percentiles, cut in the
// largest circular gap of their hue histogram.
std::pair<int, int> HueBounds(const std::vector<cv::Vec3b>& px, const HsvFitOptions& o) {
  std::array<int, kHues> hist{};
  for (const cv::Vec3b& p : px) ++hist[std::min<int>(p[0], kHues - 1)];
  // Largest run of empty bins, circularly; the hues start right after it.
  int best_len = -1, best_end = 0;
  for (int start = 0; start < kHues; ++start) {
    if (hist[static_cast<size_t>(start)] != 0 || hist[static_cast<size_t>((start + kHues - 1) % kHues)] == 0) continue;
    int len = 0;
    while (len < kHues && hist[static_cast<size_t>((start + len) % kHues)] == 0) ++len;
    if (len > best_len) {
      best_len = len;
      best_end = (start + len) % kHues;
    }
  }
  const int origin = best_len < 0 ? 0 : best_end;  // no gap: every hue present
  std::vector<int> unwrapped;
  unwrapped.reserve(px.size());
  for (const cv::Vec3b& p : px) unwrapped.push_back((std::min<int>(p[0], kHues - 1) - origin + kHues) % kHues);
  std::sort(unwrapped.begin(), unwrapped.end());
  return {origin + Percentile(unwrapped, o.low_percentile) - o.margin, origin + Percentile(unwrapped, o.high_percentile) + o.margin};
}

// Unwrapped bounds to a range's h_min / h_max; the whole circle when they span it.
void SetHue(HsvRange& r, int lo, int hi) {
  if (hi - lo >= kHues - 1) {
    r.h_min = 0;
    r.h_max = kHues - 1;
    return;
  }
  r.h_min = ((lo % kHues) + kHues) % kHues;
  r.h_max = ((hi % kHues) + kHues) % kHues;
}

// The hue range as an unwrapped [lo, hi] with lo in [0, 180).
std::pair<int, int> Unwrapped(const HsvRange& r) {
  return {r.h_min, r.h_min <= r.h_max ? r.h_max : r.h_max + kHues};
}

// The bound `side` (0..5: h_min, h_max, s_min, s_max, v_min, v_max) of a range.
int& Bound(HsvRange& r, int side) {
  int* b[] = {&r.h_min, &r.h_max, &r.s_min, &r.s_max, &r.v_min, &r.v_max};
  return *b[side];
}

// The range with bound `side` moved just past `pixel` (so it falls out), if that leaves the
// range non-empty; the hue bounds move along the circle.
std::optional<HsvRange> MovedPast(const HsvRange& r, int side, const cv::Vec3b& pixel) {
  HsvRange m = r;
  if (side < 2) {
    auto [lo, hi] = Unwrapped(r);
    int h = pixel[0];
    if (h < lo) h += kHues;
    if (h > hi) return std::nullopt;  // not inside
    if (side == 0) lo = h + 1; else hi = h - 1;
    if (lo > hi) return std::nullopt;
    SetHue(m, lo, hi);
    if (m.h_min == 0 && m.h_max == kHues - 1 && hi - lo < kHues - 1) return std::nullopt;
    return m;
  }
  const int channel = side / 2, value = pixel[channel];
  int& lo = Bound(m, side & ~1);
  int& hi = Bound(m, side | 1);
  if (side % 2 == 0) lo = value + 1; else hi = value - 1;
  if (lo > hi) return std::nullopt;
  return m;
}

int Count(const HsvRange& r, const std::vector<cv::Vec3b>& px) {
  return static_cast<int>(std::count_if(px.begin(), px.end(), [&](const cv::Vec3b& p) { return r.Contains(p); }));
}

int Width(const HsvRange& r) {
  auto [lo, hi] = Unwrapped(r);
  return (hi - lo) + (r.s_max - r.s_min) + (r.v_max - r.v_min);
}

}  // namespace

bool HsvFitOptions::Check(std::string* why) const {
  if (!(low_percentile >= 0 && low_percentile < 50)) return vision::CheckFail(why, "low_percentile: must be in [0, 50)");
  if (!(high_percentile > 50 && high_percentile <= 100)) return vision::CheckFail(why, "high_percentile: must be in (50, 100]");
  if (margin < 0 || margin > 50) return vision::CheckFail(why, "margin: must be in [0, 50]");
  return true;
}

HsvRange FitHsvRange(const std::vector<cv::Vec3b>& px, const HsvFitOptions& o) {
  std::string why;
  SV_REQUIRE(o.Check(&why), why);
  SV_REQUIRE(!px.empty(), "FitHsvRange needs at least one pixel");
  HsvRange r;
  const auto [hlo, hhi] = HueBounds(px, o);
  SetHue(r, hlo, hhi);
  for (int c = 1; c <= 2; ++c) {
    std::vector<int> v;
    v.reserve(px.size());
    for (const cv::Vec3b& p : px) v.push_back(p[c]);
    std::sort(v.begin(), v.end());
    Bound(r, 2 * c) = std::max(0, Percentile(v, o.low_percentile) - o.margin);
    Bound(r, 2 * c + 1) = std::min(255, Percentile(v, o.high_percentile) + o.margin);
  }
  return r;
}

HsvRange GrowToInclude(const HsvRange& range, const std::vector<cv::Vec3b>& new_pixels, const HsvFitOptions& o) {
  if (new_pixels.empty()) return range;
  const HsvRange add = FitHsvRange(new_pixels, o);
  HsvRange r = range;
  r.s_min = std::min(r.s_min, add.s_min);
  r.s_max = std::max(r.s_max, add.s_max);
  r.v_min = std::min(r.v_min, add.v_min);
  r.v_max = std::max(r.v_max, add.v_max);
  // Hue: the smallest arc holding both arcs.
  auto [alo, ahi] = Unwrapped(add);
  auto [rlo, rhi] = Unwrapped(range);
  int best_lo = 0, best_hi = kHues - 1, best = kHues * 3;
  for (int shift : {-kHues, 0, kHues}) {
    const int lo = std::min(rlo, alo + shift), hi = std::max(rhi, ahi + shift);
    if (hi - lo < best) {
      best = hi - lo;
      best_lo = lo;
      best_hi = hi;
    }
  }
  SetHue(r, best_lo, best_hi);
  return r;
}

HsvRange ShrinkToExclude(const HsvRange& range, const std::vector<cv::Vec3b>& negatives, const std::vector<cv::Vec3b>& positives) {
  HsvRange r = range;
  for (int step = 0; step < 1000; ++step) {
    std::vector<cv::Vec3b> inside;
    for (const cv::Vec3b& n : negatives)
      if (r.Contains(n)) inside.push_back(n);
    if (inside.empty()) break;
    const int pos_before = Count(r, positives);
    std::optional<HsvRange> best;
    double best_score = -1;
    int best_width = -1;
    for (int side = 0; side < 6; ++side) {
      // Moving this bound past the nearest inside negative on its side leaves out at least that one.
      std::optional<HsvRange> candidate;
      for (const cv::Vec3b& n : inside) {
        auto m = MovedPast(r, side, n);
        if (!m) continue;
        if (!candidate || Width(*m) > Width(*candidate)) candidate = m;  // the smallest move
      }
      if (!candidate) continue;
      const int left_out = static_cast<int>(inside.size()) - Count(*candidate, inside);
      const int lost = pos_before - Count(*candidate, positives);
      const double score = left_out / (lost + 1.0);
      const int width = Width(*candidate);
      if (score > best_score || (score == best_score && width > best_width)) {
        best = candidate;
        best_score = score;
        best_width = width;
      }
    }
    if (!best) break;
    r = *best;
  }
  return r;
}

std::optional<GreenSuggestion> SuggestFieldGreen(const cv::Mat& hsv, const cv::Mat& where) {
  SV_REQUIRE(hsv.type() == CV_8UC3, "SuggestFieldGreen expects an 8-bit HSV image");
  SV_REQUIRE(where.empty() || (where.type() == CV_8U && where.size() == hsv.size()), "the mask must be CV_8U of the image's size");
  std::array<int, kHues> hist{};
  int looked = 0;
  for (int y = 0; y < hsv.rows; ++y) {
    const cv::Vec3b* row = hsv.ptr<cv::Vec3b>(y);
    const uint8_t* m = where.empty() ? nullptr : where.ptr<uint8_t>(y);
    for (int x = 0; x < hsv.cols; ++x) {
      if (m && !m[x]) continue;
      ++looked;
      const cv::Vec3b& p = row[x];
      if (p[0] >= 20 && p[0] <= 100 && p[1] >= 40 && p[2] >= 25) ++hist[p[0]];
    }
  }
  if (looked == 0) return std::nullopt;
  // The mode of the hue histogram smoothed over +-3 bins.
  int mode = -1, mode_count = 0, greenish = 0;
  for (int h = 20; h <= 100; ++h) {
    greenish += hist[static_cast<size_t>(h)];
    int sum = 0;
    for (int d = -3; d <= 3; ++d) sum += hist[static_cast<size_t>(std::clamp(h + d, 0, kHues - 1))];
    if (sum > mode_count) {
      mode_count = sum;
      mode = h;
    }
  }
  if (mode < 0 || greenish < 0.02 * looked) return std::nullopt;
  std::vector<cv::Vec3b> near;
  for (int y = 0; y < hsv.rows; ++y) {
    const cv::Vec3b* row = hsv.ptr<cv::Vec3b>(y);
    const uint8_t* m = where.empty() ? nullptr : where.ptr<uint8_t>(y);
    for (int x = 0; x < hsv.cols; ++x)
      if ((!m || m[x]) && std::abs(row[x][0] - mode) <= 15 && row[x][1] >= 40 && row[x][2] >= 25) near.push_back(row[x]);
  }
  HsvFitOptions o;
  o.low_percentile = 2;
  o.high_percentile = 98;
  o.margin = 3;
  GreenSuggestion s;
  s.range = FitHsvRange(near, o);
  s.mode_hue = mode;
  s.pixels = looked;
  int held = 0;
  for (int y = 0; y < hsv.rows; ++y) {
    const cv::Vec3b* row = hsv.ptr<cv::Vec3b>(y);
    const uint8_t* m = where.empty() ? nullptr : where.ptr<uint8_t>(y);
    for (int x = 0; x < hsv.cols; ++x)
      if ((!m || m[x]) && s.range.Contains(row[x])) ++held;
  }
  s.share = static_cast<double>(held) / looked;
  return s;
}

std::vector<cv::Vec3b> PixelsInDisc(const cv::Mat& hsv, cv::Point c, int radius_px) {
  SV_REQUIRE(hsv.type() == CV_8UC3, "expected an 8-bit HSV image");
  std::vector<cv::Vec3b> out;
  const int r = std::max(0, radius_px);
  for (int y = std::max(0, c.y - r); y <= std::min(hsv.rows - 1, c.y + r); ++y)
    for (int x = std::max(0, c.x - r); x <= std::min(hsv.cols - 1, c.x + r); ++x)
      if ((x - c.x) * (x - c.x) + (y - c.y) * (y - c.y) <= r * r) out.push_back(hsv.at<cv::Vec3b>(y, x));
  return out;
}

std::vector<cv::Vec3b> PixelsInRect(const cv::Mat& hsv, cv::Rect rect) {
  SV_REQUIRE(hsv.type() == CV_8UC3, "expected an 8-bit HSV image");
  std::vector<cv::Vec3b> out;
  const cv::Rect r = rect & cv::Rect(0, 0, hsv.cols, hsv.rows);
  out.reserve(static_cast<size_t>(r.area()));
  for (int y = r.y; y < r.y + r.height; ++y)
    for (int x = r.x; x < r.x + r.width; ++x) out.push_back(hsv.at<cv::Vec3b>(y, x));
  return out;
}

}  // namespace sv::calibration
