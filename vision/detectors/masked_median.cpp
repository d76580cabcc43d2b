#include "vision/detectors/masked_median.h"

#include <opencv2/imgproc.hpp>

namespace sv::vision {

int MaskedMedianBin(const cv::Mat& values, const cv::Mat& mask, int bins, float range_max, double min_count) {
  const int channels[] = {0};
  const int sizes[] = {bins};
  const float range[] = {0, range_max};
  const float* ranges[] = {range};
  cv::Mat hist;
  cv::calcHist(&values, 1, channels, mask, hist, 1, sizes, ranges);
  const double total = cv::sum(hist)[0];
  if (total <= 0 || total < min_count) return -1;
  double seen = 0;
  int bin = 0;
  for (; bin < bins - 1 && seen + hist.at<float>(bin) < total / 2; ++bin) seen += hist.at<float>(bin);
  return bin;
}

}  // namespace sv::vision
