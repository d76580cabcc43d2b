#pragma once
// Obstacles (paper, "Obstacle Detection"): black connected components inside the field boundary,
// large enough and within a distance interval; the lowest point of each, projected to the ground,
// is the obstacle. The own body is masked out (body_mask.h). The two feet of one robot, closer
// than cluster_distance_m on the ground, are reported as one obstacle. Black is judged against the
// field around each component (see ObstacleOptions::darkness_ratio).
// Without a camera pose (a foreign image) only the image-space rules apply: no body mask, distance
// interval or width; a component must stand on the field (field mask 4 px under all of its lowest
// row: the own body and its shadow reach the image's or the field's lower edge); feet are one robot
// where their boxes touch; ego_m is 0.
#include <string>
#include <vector>

#include "vision/detectors/body_mask.h"
#include "vision/percepts/detections.h"
#include "vision/percepts/frame_context.h"

namespace sv::vision {

struct ObstacleOptions {
  int min_area_px = 25;              // full-resolution px; >= 1
  double min_distance_m = 0.2;       // the paper's "predefined distance interval"; >= 0
  double max_distance_m = 7.0;       // > min_distance_m (the paper detects robots to 2 m; far feet are small but black)
  double cluster_distance_m = 0.3;   // feet closer than this are one robot; >= 0
  int touching_feet_px = 2;          // feet whose boxes come this close in the image are one robot too; -1 = off
  int open_px = 3;                   // opening kernel against speckle in the black mask; 0 = off; [0, 15]
  // Beyond the paper: black is relative. A component counts only when it is darker than this
  // fraction of the lit field around it (cast shadows are darker grass, not black; in an unlit part
  // of the field everything is "black"), and only with at least surround_min_px green pixels around.
  double darkness_ratio = 0.35;      // component mean V / surrounding green mean V, at most; (0, 1]
  int surround_min_px = 30;          // green pixels needed in the surroundings; >= 1
  double max_white_surround = 0.5;   // a component ringed mostly by white is a pattern on a ball or a body; (0, 1]
  double max_width_m = 0.7;          // wider on the ground than a robot's feet (with a far pixel's spread): not a robot; > 0
  double min_green_below = 0.3;      // share of green 2..6 px under the lowest row (feet stand on grass); [0, 1]
  // Beyond the paper: a goal post in its own shade (a dark hall, the lamp behind it) is a dark bar
  // standing on the field, as tall as a robot's legs and only as wide as a post. A component at
  // least post_min_height_m high (its top row, at its foot's distance) and at most
  // post_max_width_m wide (its widest span over its lowest sixth, at the foot row's scale), with
  // no other dark part of a robot beside it (alone in its cluster), is that post, not a robot: a
  // robot's black feet are low, a robot dark up to its knees shows two legs, and seen side on its
  // foot is longer than a post is wide. 0 = off (either).
  double post_min_height_m = 0.35;   // [0, 5]
  double post_max_width_m = 0.13;    // [0, 1]
  // Beyond the paper: pixels darker than this fraction of the lit grass around are shadow or
  // unlit floor, not a lit black foot; they are left out of the foot. [0, 1); 0 = off
  double shadow_ratio = 0.2;
  // Beyond the paper: under one hard light a robot's shadow joins its feet, and the blurred rim
  // where the shadow meets the lit grass is as bright as a lit foot. The foot's lowest point is
  // taken from its solid part instead: pixels above this fraction of the lit grass, less those
  // within 2 px of the component's deep shadow (below half that) and opened with a 3x3 square.
  // A component of 4 x min_area_px or more with less than min_area_px of solid part is a shadow
  // (only its rim was bright); a smaller one (a far foot) keeps its lit part. [0, shadow_ratio]; 0 = off
  double solid_ratio = 0.08;
  // Beyond the paper: a cast shadow is that black only where no other light fills it in, as under
  // one spot in a dark hall. With ambient light (daylight, the hall's lamps) a shadow on the grass
  // stays a darker green, and a black foot in its own shade is darker than shadow_ratio of the lit
  // grass: the two rules above would take it for a shadow. They apply only in a dark hall: when
  // at least dark_hall_share of the pixels that are not grass (sampled every 4th row and column)
  // are darker than V dark_hall_v. [0, 1]; 0 = always (they then apply in every light).
  double dark_hall_share = 0.2;
  int dark_hall_v = 16;              // [1, 255]
  // Beyond the paper: a robot stands on its feet. Five points straight above the foot's ground
  // point, at standing_low_m..standing_high_m, are projected into the image; when fewer than
  // min_standing_fraction of those inside it show a body (a row span as wide as the component,
  // 30 % neither green nor black), nothing stands there (a ball's patch, a shadow). 0 = off.
  double standing_low_m = 0.25;      // above a size-4 ball (0.2 m); (0, standing_high_m]
  double standing_high_m = 0.45;     // below a robot's hip
  double min_standing_fraction = 0.4;  // [0, 1]
  // Beyond the paper: a ball's shadow and its dark patches are black too. A component with white
  // across the middle of its columns at half the ball's height above it, and no white at one and
  // a half times that height, is capped by a ball, not a white leg; a component at most half a
  // ball across whose touching white forms a ball-sized, ball-shaped blob is one of its patches
  // (PatchOfABall in the .cpp). 0 = off (both).
  double ball_diameter_m = 0.2;      // [0, standing_low_m)
  // A component whose box's centre lies inside a ball the ball stage found (ctx.balls) is one of
  // its patches (the ball stage runs first, as in the paper).
  bool skip_balls = true;
  BodyMaskOptions body;
  bool Check(std::string* why = nullptr) const;
};

struct ObstacleResult {
  std::vector<ObstacleDetection> obstacles;
  cv::Mat body_mask;  // the mask used (for overlays)
  // The share of the pixels that are not grass darker than dark_hall_v, and whether that made
  // this frame a dark hall, where the shadow rules apply (ObstacleOptions::dark_hall_share);
  // 0 and false when shadow_ratio is 0 (not measured).
  double unlit_share = 0.0;
  bool dark_hall = false;
  // Why each black component large enough to count was rejected (for tuning panels and tests).
  struct Rejection {
    cv::Rect box_px;
    std::string reason;
  };
  std::vector<Rejection> rejected;
};

// Reads ctx.black_mask, ctx.field_mask, ctx.projection, ctx.balls.
ObstacleResult DetectObstacles(const FrameContext& ctx, const ObstacleOptions& options);

}  // namespace sv::vision
