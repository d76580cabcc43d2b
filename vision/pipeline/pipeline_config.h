#pragma once
// PipelineConfig: every parameter of the pipeline in one value, read from one OpenCV FileStorage
// YAML file (docs/formats.md, "Pipeline config"; `soccer-vision-cli config-defaults` prints every
// key with its default and meaning). Defaults are in code; a file overrides only the keys it sets;
// unknown keys and out-of-range values are errors naming the key.
#include <filesystem>
#include <memory>
#include <string>

#include "vision/core/result.h"
#include "vision/detectors/ball_detector.h"
#include "vision/detectors/body_mask.h"
#include "vision/detectors/circle_detection.h"
#include "vision/detectors/circle_evidence.h"
#include "vision/detectors/field_boundary_detector.h"
#include "vision/detectors/field_line_detector.h"
#include "vision/detectors/goal_post_detector.h"
#include "vision/detectors/obstacle_detector.h"
#include "vision/pipeline/hsv_range.h"

namespace sv::vision {

struct CentreCircleOptions {
  double max_segment_length_m = 1.2;  // merged lines shorter than this feed Algorithm 1; > 0
  // Beyond the paper: the line stage's accepted segments before merging (as short) feed it too: a
  // far circle's arcs merge into two or three chords, too few for Algorithm 1's five points.
  bool unmerged_segments = true;
  // Beyond the paper: a candidate centre must show as a circle in the image (circle_evidence.h).
  bool check_image = true;
  CircleEvidenceOptions evidence;
  CircleFitOptions fit;
  bool Check(std::string* why = nullptr) const;
};

// Beyond the paper: white relative to the field. With fixed camera settings a dim hall makes white
// posts grey; the white range's v_min is lowered, for this frame, to factor times the field's
// median V (never below v_floor, never above white.v_min).
struct RelativeWhiteOptions {
  bool enabled = true;
  double factor = 1.3;  // of the median V of the green pixels inside the field boundary; [1, 5]
  int v_floor = 60;     // lowest v_min this may give; [0, 255]
  bool Check(std::string* why = nullptr) const;
};

// Beyond the paper: black's v_max follows the field's brightness in dim light, lowered to factor
// times the grass's median V when that is lower (in a dim hall the grass itself reaches the
// absolute black range, and its dark pixels join the feet).
struct RelativeBlackOptions {
  bool enabled = true;
  double factor = 0.4;  // of the median V of the green pixels inside the field boundary; [0.05, 1]
  bool Check(std::string* why = nullptr) const;
};

struct PipelineConfig {
  // The user's colour classes (tuned once per venue; the same for every lighting at that venue).
  HsvRange green{30, 90, 60, 255, 25, 255};
  HsvRange white{0, 179, 0, 70, 150, 255};
  HsvRange black{0, 179, 0, 255, 0, 45};
  // The ball's main colour, whose outlines give the ball candidates. For a white ball, what is
  // unsaturated and not dark: in tinted dim light a white ball shows S 50-90 and, in a dark hall or
  // in shade, V below the lit grass's (grass: S 160-200), so neither the white range nor a
  // brightness relative to the field holds it. A venue with coloured balls sets its colour here.
  HsvRange ball_colour{0, 179, 0, 90, 50, 255};
  RelativeWhiteOptions relative_white;
  RelativeBlackOptions relative_black;
  FieldBoundaryOptions field_boundary;
  BallOptions ball;
  FieldLineOptions field_lines;
  CentreCircleOptions centre_circle;
  GoalPostOptions goal_posts;
  ObstacleOptions obstacles;
  // The ball stage's cascade and colours (ball_model.h). Not a key of the file: null means the
  // model shipped in resources/models/ball_cascade.yaml (DefaultBallModel), read when a Pipeline
  // is built; the GUI puts a freshly trained model here and builds a new Pipeline with it, the
  // CLI a --ball-model FILE. Copies of the config share the model.
  std::shared_ptr<const BallModel> ball_model;
  bool Check(std::string* why = nullptr) const;
};

Result<PipelineConfig> ReadPipelineConfig(const std::filesystem::path& path);
Result<PipelineConfig> ParsePipelineConfig(const std::string& text, const std::string& name,
                                           const PipelineConfig& defaults = {});
// Every key, each with a comment giving its meaning and range.
std::string FormatPipelineConfig(const PipelineConfig& config);
Status WritePipelineConfig(const std::filesystem::path& path, const PipelineConfig& config);

}  // namespace sv::vision
