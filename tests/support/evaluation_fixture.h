#pragma once
// Hand-made rendered recordings and detection files for the scorer's tests: a small, fixed scene
// whose every object and tolerance is known, written in the exact formats the renderer and
// `detect` write (docs/formats.md).
//
// The scene (ego metres; the robot stands at field (0.5, 0) facing the opponent goal, so
// ego = field - (0.5, 0)):
//   field boundary: observable; the field is image rows 200..479 (kFieldTopRow and below)
//   balls:   [0] (320, 360) px, radius 12 px, observable; [1] (100, 300) px, radius 8, not observable
//   lines:   [0] goal area opponent front (3, -1.5)-(3, 1.5), observable (3 m)
//            [1] touch line left (0.5, 3)-(2.5, 3), observable (2 m)
//            [2] touch line right (1, -3)-(1.6, -3), not observable (0.6 m)
//   field_lines: all eleven straight lines of the default field; centre circle at (-0.5, 0), r 0.75,
//            observable; marks (through the pose): centre (-0.5, 0), penalty (2.2, 0) and (-3.2, 0)
//   goal posts: [0] (4, 1.3), [1] (4, -1.3) observable; [2] (-5, 1.3), [3] (-5, -1.3) not observable
//   robots:  [0] (2, 0.8) observable; [1] (1.5, -1.2) not observable
#include <filesystem>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <string>
#include <vector>

#include "vision/geometry/field_model.h"
#include "vision/percepts/detections.h"
#include "vision/synth/ground_truth.h"

namespace sv::test {

inline constexpr int kFieldTopRow = 200;

// The robot's pose on the field in the scene.
vision::FieldPose ScenePose();
// The scene's ground truth for frame `index` under `lighting`.
vision::FrameTruth SceneTruth(int64_t index, const std::string& lighting = "normal");
// The scene's true field mask (640x480, 255 on rows >= kFieldTopRow).
cv::Mat SceneFieldMask();
// The scene's mark crosses in ego.
std::vector<vision::FieldSegment> SceneMarks();
// Detections that find every observable object exactly and nothing else.
vision::Detections PerfectDetections(const vision::FrameTruth& truth);
// A frame with no detections (what the empty pipeline writes).
vision::Detections EmptyDetections(int64_t index);
// A boundary polygon: the image's full width, rows top_row..479.
std::vector<Eigen::Vector2d> BoundaryFromRow(double top_row);

struct HandMadeFrame {
  vision::FrameTruth truth;
  cv::Mat field_mask;                     // written to labels/field/NNNNNN.png unless empty
  std::optional<vision::FieldPose> pose;  // metadata robot_pose
  std::string metadata_lighting;          // metadata's lighting (defaults to the truth's)
};

// Writes a recording folder (recording.json, camera.yaml of the default camera, metadata.jsonl,
// ground_truth.jsonl, frames and masks) with `frames`. Returns the folder.
std::filesystem::path WriteHandMadeRecording(const std::filesystem::path& folder,
                                             const std::vector<HandMadeFrame>& frames,
                                             const std::vector<std::string>& header_lightings = {});
// n frames of the scene, with lightings cycling through `lightings`.
std::vector<HandMadeFrame> SceneFrames(int n, const std::vector<std::string>& lightings = {"normal"});
// One JSON line per Detections.
void WriteDetectionsFile(const std::filesystem::path& file, const std::vector<vision::Detections>& detections);

}  // namespace sv::test
