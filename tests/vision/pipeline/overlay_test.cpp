#include "vision/pipeline/overlay.h"

#include <cmath>

#include <gtest/gtest.h>

#include "tests/support/raycast_scene.h"
#include "vision/camera/camera.h"

namespace sv::vision {
namespace {

bool OnWholePixels(const std::vector<OverlayShape>& shapes) {
  for (const OverlayShape& s : shapes)
    for (const Eigen::Vector2d& p : s.points)
      if (p.x() != std::round(p.x()) || p.y() != std::round(p.y())) return false;
  return true;
}

// A field line 2 m ahead and the horizon under the default wide-angle lens: on whole pixels for
// the camera image, exact where a view maps them on (whole pixels there come out as steps).
TEST(OverlayTest, PointsAreOnWholePixelsUnlessAskedForExactOnes) {
  const Projection proj(Camera(DefaultWideAngleCamera()), test::HeadPose(0.4));
  Detections d;
  d.pose_known = true;
  LineDetection l;
  l.a_m = {2.0, -1.0};
  l.b_m = {2.0, 1.0};
  l.probability = 0.9;
  d.lines.push_back(l);
  OverlayOptions o;
  o.labels = false;
  const std::vector<OverlayShape> whole = BuildOverlay(d, proj, o);
  ASSERT_GE(whole.size(), 2u);  // the horizon and the line
  EXPECT_TRUE(OnWholePixels(whole));
  o.whole_pixels = false;
  const std::vector<OverlayShape> exact = BuildOverlay(d, proj, o);
  ASSERT_EQ(exact.size(), whole.size());
  EXPECT_FALSE(OnWholePixels(exact));
  // The same points either way, within rounding.
  for (size_t i = 0; i < exact.size(); ++i) {
    ASSERT_EQ(exact[i].points.size(), whole[i].points.size());
    for (size_t k = 0; k < exact[i].points.size(); ++k) EXPECT_LE((exact[i].points[k] - whole[i].points[k]).cwiseAbs().maxCoeff(), 0.5);
  }
}

}  // namespace
}  // namespace sv::vision
