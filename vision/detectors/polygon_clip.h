#pragma once
// Clipping a polygon to the image rectangle (Sutherland-Hodgman; the window is convex, the polygon
// need not be).
#include <vector>

#include <Eigen/Core>

namespace sv::vision {

std::vector<Eigen::Vector2d> ClipToRect(const std::vector<Eigen::Vector2d>& polygon, double x0, double y0, double x1,
                                        double y1);

}  // namespace sv::vision
