#include "vision/detectors/polygon_clip.h"

namespace sv::vision {

std::vector<Eigen::Vector2d> ClipToRect(const std::vector<Eigen::Vector2d>& polygon, double x0, double y0, double x1,
                                        double y1) {
  std::vector<Eigen::Vector2d> out = polygon;
  // One pass per window edge: inside(p) and the crossing point with the edge.
  auto pass = [&out](auto inside, auto cross) {
    std::vector<Eigen::Vector2d> in;
    in.swap(out);
    if (in.empty()) return;
    Eigen::Vector2d prev = in.back();
    for (const Eigen::Vector2d& cur : in) {
      const bool ci = inside(cur), pi = inside(prev);
      if (ci) {
        if (!pi) out.push_back(cross(prev, cur));
        out.push_back(cur);
      } else if (pi) {
        out.push_back(cross(prev, cur));
      }
      prev = cur;
    }
  };
  auto at_x = [](double x) {
    return [x](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
      const double t = (x - a.x()) / (b.x() - a.x());
      return Eigen::Vector2d(x, a.y() + t * (b.y() - a.y()));
    };
  };
  auto at_y = [](double y) {
    return [y](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
      const double t = (y - a.y()) / (b.y() - a.y());
      return Eigen::Vector2d(a.x() + t * (b.x() - a.x()), y);
    };
  };
  pass([x0](const Eigen::Vector2d& p) { return p.x() >= x0; }, at_x(x0));
  pass([x1](const Eigen::Vector2d& p) { return p.x() <= x1; }, at_x(x1));
  pass([y0](const Eigen::Vector2d& p) { return p.y() >= y0; }, at_y(y0));
  pass([y1](const Eigen::Vector2d& p) { return p.y() <= y1; }, at_y(y1));
  return out;
}

}  // namespace sv::vision
