#pragma once
// Connected components with per-component statistics, computed over the foreground only.
// OpenCV 4.6's connectedComponentsWithStats also accumulates statistics for every background pixel,
// which costs ~15x the labelling itself on our sparse masks (1.6 ms against 0.1 ms for a 640x400
// black mask); here the labelling is OpenCV's and the statistics a scan of the labels.
#include <opencv2/core.hpp>

namespace sv::vision {

// Labels the 8-connected (or 4-connected) components of the non-zero pixels of `mask` (CV_8U) into
// `labels` (CV_32S, 0 = background) and writes `stats`, an n x 5 CV_32S matrix laid out like
// cv::connectedComponentsWithStats' (CC_STAT_LEFT, _TOP, _WIDTH, _HEIGHT, _AREA). Row 0 (the
// background) holds the whole image's box and the count of zero pixels. Returns n (labels + 1).
int ConnectedComponentsWithBoxes(const cv::Mat& mask, cv::Mat& labels, cv::Mat& stats, int connectivity = 8);

}  // namespace sv::vision
