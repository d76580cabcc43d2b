#pragma once
// What the pipeline reports for one frame: every detection in image coordinates (distorted pixels
// of the frame) and egocentric coordinates (metres on the ground, frame of kinematics.h), with the
// probability the paper defines for it, plus the wall time of each stage.
// Serialised as one JSON object per frame (docs/formats.md, "Detections").
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "vision/core/json_reader.h"

namespace sv::vision {

struct FieldBoundaryDetection {
  bool found = false;
  std::vector<Eigen::Vector2d> polygon_px;  // closed polygon (last vertex connects to the first)
  double probability = 0.0;                 // see docs/formats.md: fraction of green inside the polygon
};

struct BallDetection {
  Eigen::Vector2d center_px{0, 0};
  double radius_px = 0.0;
  Eigen::Vector2d ego_m{0, 0};  // ball centre projected to the ground
  double probability = 0.0;     // from the cascade's margin (BoostedCascade::Classify)
};

// What the ball stage decided about a candidate (BallCandidate::verdict).
enum class BallVerdict {
  kBall,     // accepted: reported in Detections::balls
  kColour,   // its HSV histograms are too far from the ball's (Bhattacharyya distance)
  kCascade,  // the HOG cascade rejected it
};
const char* ToString(BallVerdict v);

// A circle the ball stage found in a white outline (the paper's first stage: at least a third of a
// circle of a ball's radius at that place), accepted or not, for overlays and for the GUI to take
// as a training sample. Image pixels of the frame.
struct BallCandidate {
  Eigen::Vector2d center_px{0, 0};
  double radius_px = 0.0;
  Eigen::Vector4d box_px{0, 0, 0, 0};  // x, y, width, height: the ball's bounding square (2 r), px
  double arc_fraction = 0.0;           // share of the full circle the white outline covers, 0..1
  double fill = 0.0;                   // share of its disc (0.8 of the radius) in the ball's colour, 0..1
  double colour_distance = -1.0;       // mean Bhattacharyya distance of its H, S, V histograms to the
                                       // ball's, 0..1 (-1: not checked)
  int stages_passed = 0;               // cascade stages it passed
  double probability = 0.0;            // the cascade's (0 when the colour check rejected it)
  BallVerdict verdict = BallVerdict::kCascade;
};

struct LineDetection {
  Eigen::Vector2d a_px{0, 0}, b_px{0, 0};  // endpoints in the image
  Eigen::Vector2d a_m{0, 0}, b_m{0, 0};    // endpoints on the ground, ego
  int v_w = 0, v_g = 0, v_e = 0;           // the paper's check counts (white, green, edge)
  double probability = 0.0;                // eq. (1)
  double length_m() const { return (b_m - a_m).norm(); }
};

struct CircleDetection {
  Eigen::Vector2d center_m{0, 0};             // ego
  bool center_in_image = false;               // whether center_px is meaningful
  Eigen::Vector2d center_px{0, 0};            // where the centre is in the image
  int points = 0;                             // |P| of Algorithm 1
  double probability = 0.0;                   // eq. (2)
};

struct GoalPostDetection {
  Eigen::Vector2d base_px{0, 0}, top_px{0, 0};
  Eigen::Vector2d base_m{0, 0};  // ego
  double probability = 0.0;      // eq. (3)
};

struct ObstacleDetection {
  Eigen::Vector2d foot_px{0, 0};        // lowest point of the black component
  Eigen::Vector2d ego_m{0, 0};          // that point on the ground
  Eigen::Vector4d box_px{0, 0, 0, 0};   // x, y, width, height of the component
  double probability = 0.0;             // see docs/formats.md
};

// Wall time per stage, ms; total covers the whole Pipeline::Process call.
struct StageTimes {
  double hsv_ms = 0, field_boundary_ms = 0, ball_ms = 0, lines_ms = 0, circle_ms = 0, goal_posts_ms = 0,
         obstacles_ms = 0, total_ms = 0;
};

struct Detections {
  int64_t frame_index = 0;
  double stamp_s = 0.0;
  std::string frame_name;
  // False for frames without a camera pose: then only image coordinates are meaningful (ego
  // coordinates are zero) and lines, circle and obstacles, which need the ground, are not run.
  bool pose_known = true;
  FieldBoundaryDetection field_boundary;
  std::vector<BallDetection> balls;
  std::vector<BallCandidate> ball_candidates;  // every candidate of the ball stage, balls included
  std::vector<LineDetection> lines;
  std::optional<CircleDetection> centre_circle;
  std::vector<GoalPostDetection> goal_posts;
  std::vector<ObstacleDetection> obstacles;
  StageTimes times;
};

Json ToJson(const Detections& d);
// Strict: a missing or mistyped field is an error naming it ("lines[2].a_m: expected [x, y]").
Result<Detections> DetectionsFromJson(const Json& j);


}  // namespace sv::vision
