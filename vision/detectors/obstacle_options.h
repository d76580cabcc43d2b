#pragma once
// The obstacle detector's options, nested by stage (obstacle_detector.h: candidates -> the foot
// rules in the image -> those on the ground (with a pose) -> grouping feet into robots), and their
// one key table: VisitObstacleOptions lists every field with its config key, range and meaning. The
// pipeline config's reader, writer and parameter list (vision/pipeline/pipeline_config_keys.h) and
// ObstacleOptions::Check both go through it, so a range is stated once. The keys are those of the
// config file's obstacles section (flat: they predate the nesting).
#include <string>

#include "vision/detectors/body_mask.h"

namespace sv::vision {

// Candidates: the black mask's connected components inside the field boundary, less the own body.
struct ObstacleCandidateOptions {
  int min_area_px = 25;              // full-resolution px; [1, 1000000]
  int open_px = 3;                   // opening kernel against speckle in the black mask; 0 = off; [0, 15]
};

// The rules in the image (both chains; ObstacleRules in obstacles/obstacle_rules.h).
struct ObstacleImageRuleOptions {
  // A component whose box's centre lies inside a ball the ball stage found (ctx.balls) is one of
  // its patches (the ball stage runs first, as in the paper).
  bool skip_balls = true;
  // Beyond the paper: a component that starts inside such a ball and stays within 1.5 radii of its
  // centre sideways and this many radii below it is the ball's patch joined to its shadow. [0, 10];
  // 0 = off
  double ball_shadow_reach = 2.5;
  double min_green_below = 0.3;      // share of green 2..6 px under the lowest row (feet stand on grass); [0, 1]
  // Beyond the paper: black is relative. A component counts only when it is darker than this
  // fraction of the lit field around it (cast shadows are darker grass, not black; in an unlit part
  // of the field everything is "black"), and only with at least surround_min_px green pixels around.
  double darkness_ratio = 0.35;      // component mean V / surrounding green mean V, at most; [0.01, 1]
  int surround_min_px = 30;          // green pixels needed in the surroundings; [1, 1000000]
  double max_white_surround = 0.5;   // a component ringed mostly by white is a pattern on a ball or a body; [0.01, 1]
  // Beyond the paper: pixels darker than this fraction of the lit grass around are shadow or
  // unlit floor, not a lit black foot; they are left out of the foot. [0, 0.99]; 0 = off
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
};

// The rules on the ground (with a pose only).
struct ObstacleGroundRuleOptions {
  double min_distance_m = 0.2;       // the paper's "predefined distance interval"; [0, 50]
  double max_distance_m = 7.0;       // [0.01, 50], > min_distance_m (the paper detects robots to 2 m; far feet are small but black)
  double max_width_m = 0.7;          // wider on the ground than a robot's feet (with a far pixel's spread): not a robot; [0.01, 10]
  // Beyond the paper: that width is the component's widest span over the rows up to feet_height_m
  // above its foot's ground point (at least 3 rows), not its box's, so that a dark robot joined to
  // its own body, arms and all, is measured at its feet; a flat dark patch on the grass lies
  // entirely below that height and keeps its whole width. Not in a dark hall (dark_hall_share),
  // where the unlit floor and shadows join feet into ragged components. [0, 1] m; 0 = the box.
  double feet_height_m = 0.15;
  // Beyond the paper: a robot stands on its feet. Five points straight above the foot's ground
  // point, at standing_low_m..standing_high_m, are projected into the image; when fewer than
  // min_standing_fraction of those inside it show a body (a row span as wide as the component,
  // 30 % neither green nor black), nothing stands there (a ball's patch, a shadow). 0 = off.
  double standing_low_m = 0.25;      // above a size-4 ball (0.2 m); [0.01, 2], <= standing_high_m
  double standing_high_m = 0.45;     // below a robot's hip; [0.01, 2]
  double min_standing_fraction = 0.4;  // [0, 1]
  // Beyond the paper: a ball's shadow and its dark patches are black too. A component with white
  // across the middle of its columns at half the ball's height above it, and no white at one and
  // a half times that height, is capped by a ball, not a white leg; a component at most half a
  // ball across whose touching white forms a ball-sized, ball-shaped blob is one of its patches
  // (PatchOfABall). 0 = off (both).
  double ball_diameter_m = 0.2;      // [0, 0.5], < standing_low_m
};

// Feet into robots.
struct ObstacleGroupingOptions {
  double cluster_distance_m = 0.3;   // feet closer than this on the ground are one robot; [0, 5]
  int touching_feet_px = 2;          // feet whose boxes come this close in the image are one robot too; [-1, 50], -1 = off
  // Beyond the paper (with a pose): a group joined by touching boxes holds the robot's dark body
  // too, whose lowest row projects far behind the robot: the robot stands at the mean of the feet
  // within cluster_distance_m of its nearest one, not at all of theirs. Off: all of them.
  bool position_from_nearest_feet = true;
  // Beyond the paper: a dark component that stands on a larger dark one (rejected only as wider
  // than a robot's feet: a body joined to its feet, which every shadow and ball rule passed) is
  // that body's arm or torso, cut off by the field boundary, not a robot of its own. Off: only
  // the feet that pass every rule count as parts below.
  bool stacked_on_wide_parts = true;
  // Beyond the paper: a goal post in its own shade (a dark hall, the lamp behind it) is a dark bar
  // standing on the field, as tall as a robot's legs and only as wide as a post. A component at
  // least post_min_height_m high (its top row, at its foot's distance) and at most
  // post_max_width_m wide (its widest span over its lowest sixth, at the foot row's scale), with
  // no other dark part of a robot beside it (alone in its cluster), is that post, not a robot: a
  // robot's black feet are low, a robot dark up to its knees shows two legs, and seen side on its
  // foot is longer than a post is wide. 0 = off (either).
  double post_min_height_m = 0.35;   // [0, 5]
  double post_max_width_m = 0.13;    // [0, 1]
};

struct ObstacleOptions {
  ObstacleCandidateOptions candidates;
  ObstacleImageRuleOptions image_rules;
  ObstacleGroundRuleOptions ground_rules;
  ObstacleGroupingOptions grouping;
  BodyMaskOptions body;
  // Every field in VisitObstacleOptions's range, min_distance_m < max_distance_m, standing_low_m <=
  // standing_high_m, solid_ratio <= shadow_ratio, ball_diameter_m < standing_low_m, body.Check();
  // `why` names the first bad field.
  bool Check(std::string* why = nullptr) const;
};

// Every option with its config key, range and meaning, in the config file's order: calls v.Int,
// v.Real, v.Bool (as VisitGoalPostOptions) and v.Vec3(key, field, doc) on the fields of `o`
// (ObstacleOptions, const or not). Ranges are closed intervals.
template <typename O, typename V>
void VisitObstacleOptions(O& o, V& v) {
  auto& c = o.candidates;
  auto& i = o.image_rules;
  auto& g = o.ground_rules;
  auto& k = o.grouping;
  v.Int("min_area_px", c.min_area_px, 1, 1000000, "smaller black components are ignored, px");
  v.Real("min_distance_m", g.min_distance_m, 0, 50, "nearest obstacle distance, m");
  v.Real("max_distance_m", g.max_distance_m, 0.01, 50, "farthest obstacle distance, m");
  v.Real("cluster_distance_m", k.cluster_distance_m, 0, 5, "feet closer than this are one robot, m");
  v.Int("touching_feet_px", k.touching_feet_px, -1, 50, "components whose boxes come this close in the image are one robot, px (-1: off)");
  v.Bool("position_from_nearest_feet", k.position_from_nearest_feet, "a robot stands at its nearest feet, not at all its dark parts (beyond the paper)");
  v.Bool("stacked_on_wide_parts", k.stacked_on_wide_parts, "a dark part above one wider than feet is part of that body (beyond the paper)");
  v.Int("open_px", c.open_px, 0, 15, "opening kernel against speckle in the black mask (0: off)");
  v.Real("darkness_ratio", i.darkness_ratio, 0.01, 1, "a component's mean V over the surrounding green's, at most");
  v.Int("surround_min_px", i.surround_min_px, 1, 1000000, "green pixels needed around a component");
  v.Real("max_white_surround", i.max_white_surround, 0.01, 1, "components ringed by more white than this are patterns, not feet");
  v.Real("max_width_m", g.max_width_m, 0.01, 10, "components wider on the ground than this are not robots, m");
  v.Real("feet_height_m", g.feet_height_m, 0, 1, "...measured over its rows up to this high above its foot, m (beyond the paper; 0: its box)");
  v.Real("min_green_below", i.min_green_below, 0, 1, "share of green 2..6 px under a component's lowest row (feet stand on grass)");
  v.Real("post_min_height_m", k.post_min_height_m, 0, 5, "a component this tall (at its foot's distance)... (0: off)");
  v.Real("post_max_width_m", k.post_max_width_m, 0, 1, "...and at most this wide on the ground is a goal post in its own shade, m (0: off)");
  v.Real("shadow_ratio", i.shadow_ratio, 0, 0.99, "pixels darker than this fraction of the lit grass around are shadow, not foot (0: off)");
  v.Real("solid_ratio", i.solid_ratio, 0, 0.99, "a foot's lowest point comes from its pixels above this fraction of the lit grass, opened 3x3 (0: off)");
  v.Real("dark_hall_share", i.dark_hall_share, 0, 1, "the two shadow rules apply when this share of what is not grass is unlit (0: always)");
  v.Int("dark_hall_v", i.dark_hall_v, 1, 255, "pixels darker than this V are unlit, for dark_hall_share");
  v.Real("standing_low_m", g.standing_low_m, 0.01, 2, "lowest of the points checked above a foot for a standing body, m");
  v.Real("standing_high_m", g.standing_high_m, 0.01, 2, "highest of the points checked above a foot, m");
  v.Real("min_standing_fraction", g.min_standing_fraction, 0, 1, "share of those points off the green, at least (0: off)");
  v.Bool("skip_balls", i.skip_balls, "black components inside a ball the ball stage found are its patches");
  v.Real("ball_shadow_reach", i.ball_shadow_reach, 0, 10, "...or starting inside it, within 1.5 radii sideways and this many below its centre (its shadow; 0: off)");
  v.Real("ball_diameter_m", g.ball_diameter_m, 0, 0.5, "white at half this height above it and none at 1.5 times: a ball's shadow (0: off)");
  v.Vec3("body_min_m", o.body.min_m, "own body box, ego frame: lower corner [x, y, z], m");
  v.Vec3("body_max_m", o.body.max_m, "own body box, ego frame: upper corner [x, y, z], m");
  v.Int("body_dilate_px", o.body.dilate_px, 0, 50, "grow the own-body mask by this much, px");
}

}  // namespace sv::vision
