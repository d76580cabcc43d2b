#pragma once
// Ground truth of one rendered frame (one line of ground_truth.jsonl): every object of the scene
// in ego and image coordinates, and whether it is "expected observable" under the criteria of the
// paper's Table I (docs/evaluation.md):
//   field boundary: the field is visible in the image;
//   ball: >= 1/3 of it visible, completely within the field, <= 4 m from the robot;
//   field lines: segments >= 1 m long whose points are all <= 4.5 m from the robot;
//   centre circle: >= 1/3 of it visible;
//   goal posts: <= 5 m away, the base visible, >= 30 px from the image edges;
//   other robots: feet completely visible.
// Image coordinates are distorted pixels of the frame; ego coordinates metres on the ground.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "vision/core/json.h"

namespace sv::vision {

struct TruthFieldBoundary {
  double area_fraction = 0.0;  // share of the image covered by the field (carpet), 0..1
  std::string mask_file;       // relative to the recording: labels/field/NNNNNN.png, 255 = field
  bool observable = false;
};

struct TruthBall {
  Eigen::Vector2d ego_m{0, 0};       // ground point under the ball centre
  bool projected = true;             // center_px, radius_px meaningful: the centre is in front of the
                                     // camera and within the lens model (JSON: center_px null if not)
  Eigen::Vector2d center_px{0, 0};   // image of the ball centre (may lie outside the image)
  double radius_px = 0.0;            // apparent radius at the centre (0 when not projected)
  double visible_fraction = 0.0;     // of the ball's apparent disc, 0..1 (occlusion and image edges)
  bool in_field = false;             // completely inside the field lines' outer edge
  double distance_m = 0.0;           // from the robot (ego origin) to the ground point
  bool observable = false;
};

// A visible piece of a painted field line (the part that is in view, unoccluded, and within
// 4.5 m of the robot): the instance the evaluator looks for.
struct TruthLine {
  std::string name;                  // the field line it belongs to
  Eigen::Vector2d a_m{0, 0}, b_m{0, 0};    // centre-line endpoints of the visible piece, ego
  Eigen::Vector2d a_px{0, 0}, b_px{0, 0};  // their images
  double length_m = 0.0;
  bool observable = false;           // length_m >= 1
};

// A whole painted line in ego coordinates (straight lines; the circle is TruthCircle): what a
// detection may match without counting as a false positive.
struct TruthFieldLine {
  std::string name;
  Eigen::Vector2d a_m{0, 0}, b_m{0, 0};
};

struct TruthCircle {
  Eigen::Vector2d center_m{0, 0};
  bool center_in_image = false;
  Eigen::Vector2d center_px{0, 0};
  double radius_m = 0.75;
  double visible_fraction = 0.0;     // of the circle's circumference in view and unoccluded
  bool observable = false;
};

struct TruthGoalPost {
  Eigen::Vector2d base_m{0, 0};      // centre of the post on the ground, ego
  bool projected = true;             // base_px, top_px meaningful (JSON: both null if not)
  Eigen::Vector2d base_px{0, 0}, top_px{0, 0};  // images of the post's axis at the ground and at its top
  double distance_m = 0.0;
  bool base_visible = false;
  bool margin_ok = false;            // the post's image is >= 30 px from the image edges
  bool observable = false;
};

struct TruthRobot {
  Eigen::Vector2d ego_m{0, 0};                 // ground point between the feet
  std::vector<Eigen::Vector2d> feet_px;        // image of each foot's centre (left, right); empty
                                               // when either is behind the camera
  bool feet_visible = false;
  double distance_m = 0.0;
  bool observable = false;
};

struct FrameTruth {
  int64_t index = 0;
  std::string lighting;
  TruthFieldBoundary field_boundary;
  std::vector<TruthBall> balls;
  std::vector<TruthLine> lines;
  std::vector<TruthFieldLine> field_lines;
  std::optional<TruthCircle> centre_circle;
  std::vector<TruthGoalPost> goal_posts;
  std::vector<TruthRobot> robots;
};

Json ToJson(const FrameTruth& t);
Result<FrameTruth> FrameTruthFromJson(const Json& j);

// Reads DIR/ground_truth.jsonl; errors name the file and the line.
Result<std::vector<FrameTruth>> ReadGroundTruth(const std::string& recording_folder);

}  // namespace sv::vision
