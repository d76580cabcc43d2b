#include "vision/detectors/masked_median.h"

#include <algorithm>
#include <array>

#include <opencv2/core.hpp>

#include "vision/core/byte_masks.h"

namespace sv::vision {
namespace {

// The bin holding the median of a histogram: the first whose running count reaches half the total.
int MedianBin(const uint64_t* hist, int bins, double total) {
  double seen = 0;
  int bin = 0;
  for (; bin < bins - 1 && seen + static_cast<double>(hist[bin]) < total / 2; ++bin) seen += static_cast<double>(hist[bin]);
  return bin;
}

}  // namespace

std::pair<int, int> MaskedMedians8U(const cv::Mat& a, const cv::Mat& b, const cv::Mat& mask1, const cv::Mat& mask2, double min_count) {
  CV_Assert(a.type() == CV_8UC1 && b.type() == CV_8UC1 && mask1.type() == CV_8UC1 && mask2.type() == CV_8UC1);
  CV_Assert(a.size() == b.size() && a.size() == mask1.size() && a.size() == mask2.size());
  // Two histograms per image, for even and odd columns: neighbouring pixels of the same value
  // would otherwise chain their increments through one counter.
  std::array<std::array<uint32_t, 256>, 2> ha{}, hb{};
  // Sixteen pixels at a time are skipped where not both masks have a pixel (outside the field
  // above its boundary, the lines, the robots): the masks' non-zero bits AND-ed, not the masks'
  // bytes (masks of 1 and 2 have no bit in common).
  for (int v = 0; v < a.rows; ++v) {
    const uint8_t *pa = a.ptr<uint8_t>(v), *pb = b.ptr<uint8_t>(v), *m1 = mask1.ptr<uint8_t>(v), *m2 = mask2.ptr<uint8_t>(v);
    for (int u0 = 0; u0 < a.cols; u0 += 16) {
      const int u1 = std::min(a.cols, u0 + 16);
      if (u1 - u0 == 16 && (NonZeroBytes16(m1 + u0) & NonZeroBytes16(m2 + u0)) == 0) continue;
      for (int u = u0; u < u1; ++u) {
        if (m1[u] == 0 || m2[u] == 0) continue;
        ++ha[static_cast<size_t>(u & 1)][pa[u]];
        ++hb[static_cast<size_t>(u & 1)][pb[u]];
      }
    }
  }
  std::array<uint64_t, 256> sa{}, sb{};
  uint64_t total = 0;
  for (size_t i = 0; i < 256; ++i) {
    sa[i] = uint64_t{ha[0][i]} + ha[1][i];
    sb[i] = uint64_t{hb[0][i]} + hb[1][i];
    total += sa[i];
  }
  const double t = static_cast<double>(total);
  if (total == 0 || t < min_count) return {-1, -1};
  return {MedianBin(sa.data(), 256, t), MedianBin(sb.data(), 256, t)};
}

}  // namespace sv::vision
