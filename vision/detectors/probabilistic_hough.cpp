#include "vision/detectors/probabilistic_hough.h"

#include <cmath>
#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <limits>

#include "vision/core/byte_masks.h"

#if defined(__SSE2__) || defined(_M_X64)
#include <emmintrin.h>
#define SV_HOUGH_SSE2 1
#endif

namespace sv::vision {
namespace {

constexpr int kShift = 16;  // fixed-point fraction bits of the walk along a found line

// Angles in [0, pi): one per theta step, without the one that would repeat angle 0 at pi.
int AngleCount(double theta) {
  int n = static_cast<int>(std::floor(CV_PI / theta)) + 1;
  if (n > 1 && std::fabs(CV_PI - (n - 1) * theta) < theta / 2) --n;
  return n;
}

// The angle tables, padded to a multiple of four, and the accumulator's geometry: one row per
// angle, each only as long as the rho the image's points reach at that angle (x cos + y sin over
// the image's corners, two cells spare at each end for the rounding). Summed over the angles that
// is about (2 / pi)(width + height) cells a row on average, under half of a row spanning -width to
// the diagonal for every angle, so the accumulator of a strip or a field's region stays in L1/L2.
struct Tables {
  int angles = 0, padded = 0;
  size_t cells = 0;                      // accumulator size
  std::vector<float> cos_t, sin_t;       // cos and sin of each angle over the rho step (float, as OpenCV's)
  std::vector<int> row_start;            // index of rho 0 of each angle's row
};

Tables MakeTables(int width, int height, float rho, float theta) {
  Tables t;
  const float inverse_rho = 1.0f / rho;
  t.angles = AngleCount(theta);
  t.padded = (t.angles + 3) / 4 * 4;
  t.cos_t.assign(static_cast<size_t>(t.padded), 0.0f);
  t.sin_t.assign(static_cast<size_t>(t.padded), 0.0f);
  t.row_start.assign(static_cast<size_t>(t.padded), 0);
  const double x_max = width - 1, y_max = height - 1;
  int next = 0;
  for (int n = 0; n < t.angles; ++n) {
    const float c = static_cast<float>(std::cos(static_cast<double>(n) * theta) * inverse_rho);
    const float s = static_cast<float>(std::sin(static_cast<double>(n) * theta) * inverse_rho);
    t.cos_t[static_cast<size_t>(n)] = c;
    t.sin_t[static_cast<size_t>(n)] = s;
    // x cos + y sin is linear in (x, y): its extremes over the image are at the corners.
    const double lo = std::min(0.0, c * x_max) + std::min(0.0, s * y_max);
    const double hi = std::max(0.0, c * x_max) + std::max(0.0, s * y_max);
    const int first = static_cast<int>(std::floor(lo)) - 2, last = static_cast<int>(std::ceil(hi)) + 2;
    t.row_start[static_cast<size_t>(n)] = next - first;
    next += last - first + 1;
  }
  // Padding angles compute cells that are never touched; any start keeps their sums in range.
  t.cells = static_cast<size_t>(next);
  return t;
}

// The accumulator cell of every angle for point (x, y): round(x cos + y sin) in float, rounding
// half to even (cvRound's and the SSE conversion's mode).
void CellsOf(const Tables& t, int x, int y, int* cells) {
#ifdef SV_HOUGH_SSE2
  const __m128 fx = _mm_set1_ps(static_cast<float>(x)), fy = _mm_set1_ps(static_cast<float>(y));
  for (int n = 0; n < t.padded; n += 4) {
    const __m128 r = _mm_add_ps(_mm_mul_ps(fx, _mm_loadu_ps(&t.cos_t[static_cast<size_t>(n)])),
                                _mm_mul_ps(fy, _mm_loadu_ps(&t.sin_t[static_cast<size_t>(n)])));
    const __m128i start = _mm_loadu_si128(reinterpret_cast<const __m128i*>(&t.row_start[static_cast<size_t>(n)]));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(cells + n), _mm_add_epi32(_mm_cvtps_epi32(r), start));
  }
#else
  const float fx = static_cast<float>(x), fy = static_cast<float>(y);
  for (int n = 0; n < t.padded; ++n) {
    const float r = fx * t.cos_t[static_cast<size_t>(n)] + fy * t.sin_t[static_cast<size_t>(n)];
    cells[n] = static_cast<int>(std::nearbyint(r)) + t.row_start[static_cast<size_t>(n)];
  }
#endif
}

// One vote of a point for every angle (`votes` gets each cell's new count), or its votes taken back.
// Out of line, over plain pointers, so the loop keeps its pointers in registers; four at a time.
template <typename Count>
[[gnu::noinline]] void Vote(Count* __restrict accumulator, const int* __restrict cells, Count* __restrict votes, int angles) {
  int n = 0;
  for (; n + 4 <= angles; n += 4) {
    votes[n] = ++accumulator[cells[n]];
    votes[n + 1] = ++accumulator[cells[n + 1]];
    votes[n + 2] = ++accumulator[cells[n + 2]];
    votes[n + 3] = ++accumulator[cells[n + 3]];
  }
  for (; n < angles; ++n) votes[n] = ++accumulator[cells[n]];
}

template <typename Count>
[[gnu::noinline]] void Unvote(Count* __restrict accumulator, const int* __restrict cells, int angles) {
  int n = 0;
  for (; n + 4 <= angles; n += 4) {
    --accumulator[cells[n]];
    --accumulator[cells[n + 1]];
    --accumulator[cells[n + 2]];
    --accumulator[cells[n + 3]];
  }
  for (; n < angles; ++n) --accumulator[cells[n]];
}

// Every edge point, row by row (cv::findNonZero's order), and `live`: 255 at those points, 0
// elsewhere, in one pass over the edge image that skips sixteen empty pixels at a time (it was three
// passes: countNonZero, compare and findNonZero).
void EdgePoints(const cv::Mat& edges, cv::Mat& live, std::vector<cv::Point>& points) {
  live.create(edges.size(), CV_8U);
  points.clear();
  for (int y = 0; y < edges.rows; ++y) {
    const uint8_t* in = edges.ptr<uint8_t>(y);
    uint8_t* out = live.ptr<uint8_t>(y);
    int x = 0;
    for (; x + 16 <= edges.cols; x += 16) {
      std::memset(out + x, 0, 16);
      for (unsigned bits = NonZeroBytes16(in + x); bits != 0; bits &= bits - 1) {
        const int k = x + std::countr_zero(bits);
        out[k] = 255;
        points.emplace_back(k, y);
      }
    }
    for (; x < edges.cols; ++x) {
      out[x] = in[x] != 0 ? 255 : 0;
      if (in[x] != 0) points.emplace_back(x, y);
    }
  }
}

// Counts stay within +-(number of points): 16 bits suffice for all but huge edge images. `live` and
// `points` are EdgePoints(edges)'; the points are drawn from and `live` cleared as segments take them.
template <typename Count>
void Run(const cv::Mat& edges, float rho, float theta, int threshold, int min_length, int max_gap, cv::Mat& live,
         std::vector<cv::Point>& points, std::vector<cv::Vec4i>& segments) {
  const int width = edges.cols, height = edges.rows;
  const Tables t = MakeTables(width, height, rho, theta);
  std::vector<Count> accumulator(t.cells, Count{0});
  std::vector<int> cells(static_cast<size_t>(t.padded));
  std::vector<Count> votes(static_cast<size_t>(t.angles));

  // `live` marks the edge points not yet taken by a segment.
  uint8_t* const live0 = live.ptr<uint8_t>();
  auto is_live = [&](int x, int y) -> uint8_t& { return live0[static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)]; };

  cv::RNG rng(std::numeric_limits<uint64_t>::max());
  for (int remaining = static_cast<int>(points.size()); remaining > 0; --remaining) {
    // Take a random point out of the pool.
    const int pick = rng.uniform(0, remaining);
    const cv::Point p = points[static_cast<size_t>(pick)];
    points[static_cast<size_t>(pick)] = points[static_cast<size_t>(remaining - 1)];
    if (!is_live(p.x, p.y)) continue;

    // Vote, and find the angle with the most votes (the first of equals).
    // (The increments are independent, the maximum a reduction the compiler vectorises; a running
    // "best so far" would chain every angle's compare to the previous one's.)
    CellsOf(t, p.x, p.y, cells.data());
    Vote(accumulator.data(), cells.data(), votes.data(), t.angles);
    Count best = votes[0];
    for (int n = 1; n < t.angles; ++n) best = std::max(best, votes[static_cast<size_t>(n)]);
    if (best < threshold) continue;
    int best_angle = 0;
    while (votes[static_cast<size_t>(best_angle)] != best) ++best_angle;

    // Walk from the point both ways along that line (fixed point, one pixel per step along the
    // major axis) to the last live pixel before a gap longer than max_gap or the image's edge.
    const float a = -t.sin_t[static_cast<size_t>(best_angle)], b = t.cos_t[static_cast<size_t>(best_angle)];
    const bool x_major = std::fabs(a) > std::fabs(b);
    int x0 = p.x, y0 = p.y, dx0 = 0, dy0 = 0;
    if (x_major) {
      dx0 = a > 0 ? 1 : -1;
      dy0 = cvRound(b * static_cast<float>(1 << kShift) / std::fabs(a));
      y0 = (y0 << kShift) + (1 << (kShift - 1));
    } else {
      dy0 = b > 0 ? 1 : -1;
      dx0 = cvRound(a * static_cast<float>(1 << kShift) / std::fabs(b));
      x0 = (x0 << kShift) + (1 << (kShift - 1));
    }
    auto pixel = [&](int x, int y) { return x_major ? cv::Point(x, y >> kShift) : cv::Point(x >> kShift, y); };
    cv::Point end[2] = {p, p};
    for (int k = 0; k < 2; ++k) {
      const int dx = k == 0 ? dx0 : -dx0, dy = k == 0 ? dy0 : -dy0;
      int gap = 0;
      for (int x = x0, y = y0;; x += dx, y += dy) {
        const cv::Point q = pixel(x, y);
        if (q.x < 0 || q.x >= width || q.y < 0 || q.y >= height) break;
        if (is_live(q.x, q.y)) {
          gap = 0;
          end[k] = q;
        } else if (++gap > max_gap) {
          break;
        }
      }
    }
    const bool long_enough = std::abs(end[1].x - end[0].x) >= min_length || std::abs(end[1].y - end[0].y) >= min_length;

    // Take the walked pixels out of the pool; a segment's pixels also take back their votes (every
    // live pixel on the walk, as OpenCV does, including ones not yet drawn).
    for (int k = 0; k < 2; ++k) {
      const int dx = k == 0 ? dx0 : -dx0, dy = k == 0 ? dy0 : -dy0;
      for (int x = x0, y = y0;; x += dx, y += dy) {
        const cv::Point q = pixel(x, y);
        if (q.x < 0 || q.x >= width || q.y < 0 || q.y >= height) break;  // never reached: the walk ends at end[k]
        uint8_t& alive = is_live(q.x, q.y);
        if (alive) {
          if (long_enough) {
            CellsOf(t, q.x, q.y, cells.data());
            Unvote(accumulator.data(), cells.data(), t.angles);
          }
          alive = 0;
        }
        if (q == end[k]) break;
      }
    }
    if (long_enough) segments.emplace_back(end[0].x, end[0].y, end[1].x, end[1].y);
  }
}

}  // namespace

void ProbabilisticHough(const cv::Mat& edges, std::vector<cv::Vec4i>& segments, double rho, double theta, int threshold,
                        double min_length, double max_gap) {
  CV_Assert(edges.type() == CV_8UC1 && rho > 0 && theta > 0);
  segments.clear();
  if (edges.empty()) return;
  // OpenCV takes rho and theta as float, the lengths rounded to pixels.
  const float rho_f = static_cast<float>(rho), theta_f = static_cast<float>(theta);
  const int length = cvRound(min_length), gap = cvRound(max_gap);
  cv::Mat live;
  std::vector<cv::Point> points;
  EdgePoints(edges, live, points);
  if (points.size() < static_cast<size_t>(std::numeric_limits<int16_t>::max())) {
    Run<int16_t>(edges, rho_f, theta_f, threshold, length, gap, live, points, segments);
  } else {
    Run<int32_t>(edges, rho_f, theta_f, threshold, length, gap, live, points, segments);
  }
}

}  // namespace sv::vision
