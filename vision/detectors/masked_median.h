#pragma once
// The medians of one-channel images' values under masks, by histogram: the pipeline's grass
// statistics.
#include <utility>

#include <opencv2/core/mat.hpp>

namespace sv::vision {

// The median values of two CV_8U images (of one size with the masks) over the pixels where both
// CV_8U masks are non-zero, in one pass: for each image the first value whose running count
// reaches half the total; {-1, -1} when fewer than `min_count` pixels are counted.
std::pair<int, int> MaskedMedians8U(const cv::Mat& a, const cv::Mat& b, const cv::Mat& mask1, const cv::Mat& mask2, double min_count);

}  // namespace sv::vision
