#pragma once
// cv::Mat <-> QImage at the boundary between the Qt-free libraries and the widgets.
#include <QImage>
#include <opencv2/core/mat.hpp>

namespace sv::widgets {

// A deep copy of a CV_8UC3 BGR or CV_8UC1 image as a QImage (RGB888 / Grayscale8).
QImage ToQImage(const cv::Mat& image);
// A QImage as a CV_8UC3 BGR deep copy.
cv::Mat ToBgrMat(const QImage& image);

}  // namespace sv::widgets
