#pragma once
// Drawing detections onto a frame, the same way for the GUI, the docs and the CLI's overlay command.
// Colours (BGR): field boundary yellow, lines green, centre circle magenta, goal posts blue,
// obstacles red, balls orange, horizon cyan.
//
// BuildOverlay turns detections into shapes in image pixels (each tagged with its layer and the
// index of its detection, so a viewer can toggle layers and highlight one detection); DrawShapes
// rasterises them with OpenCV; the GUI paints the same shapes with QPainter, sharp at any zoom.
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "vision/geometry/projection.h"
#include "vision/percepts/detections.h"

namespace sv::vision {

enum class OverlayLayer { kHorizon, kFieldBoundary, kBall, kLines, kCircle, kGoalPosts, kObstacles };
inline constexpr int kOverlayLayerCount = 7;

struct OverlayOptions {
  bool horizon = true;
  bool field_boundary = true;
  bool ball = true;
  bool lines = true;
  bool circle = true;
  bool goal_posts = true;
  bool obstacles = true;
  bool labels = true;  // probabilities next to the detections
  int thickness = 2;   // px; [1, 10]
  // Points on whole pixels, as the camera image shows them; off: exact, for a view that maps them
  // on (the GUI's undistorted view, where a rounded curve would come out stepped).
  bool whole_pixels = true;
  bool Shows(OverlayLayer layer) const;
  void Set(OverlayLayer layer, bool on);
};

struct OverlayShape {
  enum class Kind {
    kPolyline,        // points, open
    kPolygon,         // points, closed
    kCircle,          // points[0] the centre, radius_px
    kDisc,            // filled circle: points[0], radius_px
    kCross,           // marker: points[0], size_px
    kTriangle,        // marker (point up): points[0], size_px
    kRectangle,       // points[0] top-left, points[1] bottom-right
    kSegment,         // points[0] to points[1]
    kLabel,           // text at points[0] (offset 4 px right, 4 px up), black outline
  };
  Kind kind = Kind::kPolyline;
  OverlayLayer layer = OverlayLayer::kHorizon;
  int index = -1;                        // the detection's index in its Detections vector; -1 for none
  std::vector<Eigen::Vector2d> points;   // image pixels (distorted, as the frame)
  double radius_px = 0, size_px = 0;
  cv::Scalar bgr;
  int thickness = 1;
  std::string text;
  bool operator==(const OverlayShape&) const = default;
};

// The shapes of every layer the options show, in drawing order.
std::vector<OverlayShape> BuildOverlay(const Detections& detections, const Projection& projection,
                                       const OverlayOptions& options = {});
// Rasterises shapes onto `image` (CV_8UC3).
void DrawShapes(cv::Mat& image, const std::vector<OverlayShape>& shapes);

// Draws onto `image` (CV_8UC3, the frame's size). Lines are drawn along the ground, so they bend
// with the lens as the real lines do; `projection` is the frame's.
void DrawDetections(cv::Mat& image, const Detections& detections, const Projection& projection,
                    const OverlayOptions& options = {});

}  // namespace sv::vision
