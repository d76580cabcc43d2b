#pragma once
// Scores the detections of one frame against its ground truth: the per-frame counts that add up
// to Table II (rules: docs/evaluation.md).
//
//  - Field boundary: one instance in frames where truth.field_boundary.observable; found when the
//    detected polygon's IoU with the true field mask is >= boundary_min_iou; a found boundary
//    whose IoU is < boundary_false_positive_iou is a false positive (in any frame).
//  - Ball (image pixels), centre circle, goal posts and robots (ego metres): greedy nearest
//    one-to-one matching (MatchNearest) against every true instance, observable or not; an
//    observable instance with a match is found; a detection within tolerance of no true instance
//    is a false positive; the other detections (matched to an unobservable instance, or
//    duplicates of a matched one) count neither way.
//  - Field lines: each detected segment is credited to the one true piece (TruthLine) it covers
//    the most (CoveredInterval); an observable piece is found when the union of its credited
//    intervals covers >= line_min_coverage of it; a detection is a false positive when less than
//    line_min_on_field_share of it lies on a true straight line, the centre circle or a mark.
#include <opencv2/core/mat.hpp>
#include <optional>
#include <vector>

#include "vision/evaluation/evaluation_options.h"
#include "vision/evaluation/feature_score.h"
#include "vision/geometry/field_model.h"
#include "vision/percepts/detections.h"
#include "vision/synth/ground_truth.h"

namespace sv::vision {

struct FrameScore {
  FeatureScores features;
  std::optional<double> boundary_iou;  // IoU of the found boundary with the true field, when one was found
};

// A detections object with pose_known = false has no meaningful ego coordinates: its lines, circle,
// goal posts and obstacles are then ignored (scored as not detected, never as false positives).
// Balls whose truth is not projected (centre behind the camera) match no detection.
// field_mask: the true field region of the frame (CV_8UC1, 255 = field); required (non-empty)
// when detections.field_boundary.found, unused otherwise. marks_in_ego: the mark crosses' arms in
// ego metres (empty when the robot pose is unknown). options must pass Check().
FrameScore ScoreFrame(const FrameTruth& truth, const Detections& detections, const cv::Mat& field_mask,
                      const std::vector<FieldSegment>& marks_in_ego, const EvaluationOptions& options);

// The mark crosses of `field` in the ego frame of a robot standing at `pose`.
std::vector<FieldSegment> MarksInEgo(const FieldDimensions& field, const FieldPose& pose);

}  // namespace sv::vision
