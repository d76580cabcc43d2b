#pragma once
// The progressive probabilistic Hough transform (Matas, Galambos, Kittler 2000), giving exactly the
// segments cv::HoughLinesP gives for the same input and parameters, in the same order.
//
// OpenCV 4.6 votes each point into all angles one scalar at a time over a 32-bit accumulator sized
// for twice the image's perimeter; the field-line and goal-post stages spend a third of the
// pipeline's time there. Here the rho of four angles is computed at once (the same float arithmetic
// and rounding), and the accumulator is 16-bit whenever the point count allows, each angle's row
// only as long as the rho the image reaches at that angle, so it stays in the cache.
// Points are visited in the same random order (cv::RNG with OpenCV's seed), so the result is
// cv::HoughLinesP's, which a test checks.
#include <vector>

#include <opencv2/core.hpp>

namespace sv::vision {

// Arguments as cv::HoughLinesP's: `edges` CV_8U (non-zero = edge point); `segments` replaced by
// the found (x1, y1, x2, y2) in `edges`' coordinates; rho in pixels, theta in radians (both > 0),
// threshold in votes, min_length and max_gap in pixels.
void ProbabilisticHough(const cv::Mat& edges, std::vector<cv::Vec4i>& segments, double rho, double theta, int threshold,
                        double min_length, double max_gap);

}  // namespace sv::vision
