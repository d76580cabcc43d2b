#pragma once
// The median of a one-channel image's values under a mask, by histogram (cv::calcHist): the
// pipeline's grass statistics.
#include <opencv2/core/mat.hpp>

namespace sv::vision {

// The index of the histogram bin holding the median of `values` (CV_8U or CV_32F) where `mask`
// (CV_8U, same size) is non-zero, with `bins` equal bins over [0, range_max); -1 when fewer than
// `min_count` pixels are masked.
int MaskedMedianBin(const cv::Mat& values, const cv::Mat& mask, int bins, float range_max, double min_count);

}  // namespace sv::vision
