#pragma once
// Ball candidates (paper, "Ball Detection", first stage): white connected components within or
// touching the field boundary; the Ramer-Douglas-Peucker algorithm on their outlines; and at least
// a third of a full circle, of the radius a ball has at that place in the image, searched for with
// a technique like Algorithm 1's: the perpendicular bisectors of two chords of a circle meet at its
// centre, so pairs of nearby outline edges vote for centres, and the votes that agree are one
// circle. A circle is kept when the outline itself (every contour point, not only RDP's vertices)
// lies on it over at least min_arc_fraction of its circumference; it is then refined by a least-
// squares fit to those points.
//
// The radius a ball has at an image position comes from the projection: the ball's centre is
// diameter/2 above the ground on the pixel's ray, and its silhouette's radius follows from its
// distance (so it follows the lens too). Without a pose, a pixel range stands in.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/types.hpp>

#include "vision/geometry/projection.h"
#include "vision/percepts/frame_context.h"

namespace sv::vision {

// The candidates' options; their ranges are in VisitBallOptions (ball_detector.h).
struct BallCandidateOptions {
  double diameter_m = 0.2;            // FIFA size 4 (about 0.2 m)
  double contour_epsilon_px = 1.0;    // RDP tolerance on the white outlines, px
  int min_outline_px = 10;            // outlines with fewer contour points are specks
  double min_arc_fraction = 1.0 / 3;  // share of the circle the outline must cover (paper: a third)
  // With a pose: the circle's radius within this fraction of the radius a ball has there.
  double radius_tolerance = 0.3;
  // Without a pose: the radius range, px (min <= max).
  double min_radius_px = 4, max_radius_px = 60;
  // Outline points within max(1 px, this fraction of the radius) of the circle lie on it.
  double outline_tolerance = 0.15;
  int max_chord_span = 4;             // chords at most this many RDP edges apart vote together
  // Beyond the paper: at least this share of the disc of 0.8 radius inside the circle must be the
  // ball's colour (a ball, its patches and shade included, shows 0.4-0.9; an arc of a painted line
  // or of a robot's edge encloses grass). 0 = off
  double min_fill = 0.2;
  // Beyond the paper: a ball lies on the field, so the lowest point of its circle (in the image)
  // lies inside the field boundary, within field_margin_px of it (the component may only touch it:
  // a white wall or the hall floor beyond the carpet touches the field too). -1 = off
  int field_margin_px = 2;
  int max_candidates = 32;            // most circles kept per frame (by arc covered)
};

// A circle found in a white outline.
struct BallCircle {
  Eigen::Vector2d center_px{0, 0};
  double radius_px = 0.0;
  // The longest arc of the circle the outline covers (36 bins of 10 deg, gaps of up to 40 deg
  // bridged), as a share of the circumference.
  double arc_fraction = 0.0;
  double fill = 0.0;          // share of the disc of 0.8 radius inside that is the ball's colour
};

// The radius (px) a ball of `diameter_m` whose centre is seen at `center_px` has in the image:
// nullopt where that ray does not reach the ball's height in front of the camera.
std::optional<double> ExpectedBallRadiusPx(const Projection& projection, const Eigen::Vector2d& center_px, double diameter_m);

// The accepted radius range at a centre: nullopt when no ball can be there.
using RadiusRange = std::function<std::optional<std::pair<double, double>>(const Eigen::Vector2d& center_px)>;

// The circles in one closed outline (a contour of cv::findContours), each of a radius inside
// `range` (tests call it on hand-made outlines).
std::vector<BallCircle> CirclesInOutline(const std::vector<cv::Point>& outline, const RadiusRange& range,
                                         const BallCandidateOptions& options);

// The circles of every component of `colour_mask` (CV_8U 0/255, the ball's colour; closed by a
// close_px square first, 0: not) touching the field, best first, at most max_candidates, none
// within half a radius of a better one. Reads ctx.field_mask, ctx.field_polygon, ctx.projection
// (with a pose).
std::vector<BallCircle> FindBallCircles(const FrameContext& ctx, const cv::Mat& colour_mask, const BallCandidateOptions& options,
                                        int close_px = 0);

}  // namespace sv::vision
