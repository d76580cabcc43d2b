#include "vision/detectors/connected_components.h"

#include <algorithm>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "vision/core/byte_masks.h"

namespace sv::vision {

int ConnectedComponentsWithBoxes(const cv::Mat& mask, cv::Mat& labels, cv::Mat& stats, int connectivity) {
  const int n = cv::connectedComponents(mask, labels, connectivity, CV_32S);
  struct Box {
    int x0, y0, x1, y1, area;
  };
  std::vector<Box> boxes(static_cast<size_t>(n), Box{mask.cols, mask.rows, -1, -1, 0});
  int foreground = 0;
  // Run by run: a run of one label updates its box once (a mask's components are mostly long runs,
  // and a per-pixel update chains every pixel's min / max through the same box in memory). The
  // background is skipped on the mask, sixteen pixels at a time: a label is 0 exactly where the
  // mask is, and the mask is a quarter of the labels' bytes.
  for (int v = 0; v < labels.rows; ++v) {
    const int* row = labels.ptr<int>(v);
    const uint8_t* in = mask.ptr<uint8_t>(v);
    for (int u = 0; u < labels.cols;) {
      if (u + 16 <= labels.cols && NonZeroBytes16(in + u) == 0) {
        u += 16;
        continue;
      }
      const int l = row[u];
      if (l == 0) {
        ++u;
        continue;
      }
      const int start = u;
      while (++u < labels.cols && row[u] == l) {
      }
      Box& b = boxes[static_cast<size_t>(l)];
      b.x0 = std::min(b.x0, start);
      b.x1 = std::max(b.x1, u - 1);
      b.y0 = std::min(b.y0, v);
      b.y1 = v;  // rows are scanned top to bottom
      b.area += u - start;
      foreground += u - start;
    }
  }
  stats.create(n, 5, CV_32S);
  for (int i = 0; i < n; ++i) {
    int* s = stats.ptr<int>(i);
    const Box& b = boxes[static_cast<size_t>(i)];
    if (i == 0) {
      s[cv::CC_STAT_LEFT] = 0;
      s[cv::CC_STAT_TOP] = 0;
      s[cv::CC_STAT_WIDTH] = mask.cols;
      s[cv::CC_STAT_HEIGHT] = mask.rows;
      s[cv::CC_STAT_AREA] = mask.cols * mask.rows - foreground;
      continue;
    }
    s[cv::CC_STAT_LEFT] = b.x0;
    s[cv::CC_STAT_TOP] = b.y0;
    s[cv::CC_STAT_WIDTH] = b.x1 - b.x0 + 1;
    s[cv::CC_STAT_HEIGHT] = b.y1 - b.y0 + 1;
    s[cv::CC_STAT_AREA] = b.area;
  }
  return n;
}

}  // namespace sv::vision
