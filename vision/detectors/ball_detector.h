#pragma once
// The ball (paper, "Ball Detection"): candidates from the white outlines (ball_candidates.h), kept
// when the HSV histograms of their disc are close enough to the ball's (Bhattacharyya distance),
// then classified by the HOG/AdaBoost cascade (boosted_cascade.h) on the candidate's window only
// (no sliding window). Several balls in one image are all reported, each with a probability from
// the cascade's margin (CascadeVerdict::probability, the kind of eqs. 1-3: 0.5 at the cascade's
// thresholds, 1 at the training positives' median), its centre on the ground (the ball's centre is
// diameter/2 above it) in ego coordinates when the pose is known. Every candidate is reported too,
// with its verdict.
#include <string>
#include <vector>

#include "vision/detectors/ball_candidates.h"
#include "vision/detectors/ball_model.h"
#include "vision/percepts/detections.h"
#include "vision/percepts/frame_context.h"

namespace sv::vision {

struct BallOptions {
  bool enabled = true;             // run the ball stage at all
  BallCandidateOptions candidates;
  int close_px = 3;                // closing of the colour mask (speckle in dim light), px; 0 = off; [0, 15]
  bool colour_check = true;        // the paper's histogram check (off: every candidate goes to the cascade)
  // The largest mean Bhattacharyya distance to the ball's histograms; 0: the model's learned one. [0, 1]
  double max_colour_distance = 0.0;
  bool cascade = true;             // the HOG cascade (off: every candidate passing the colours is a ball)
  // A candidate the cascade accepts is reported as a ball when its probability is at least this:
  // 0.5 is the cascade's own thresholds; more asks every stage for a margin (a fifth of the way to
  // the training positives' median at 0.6). [0.5, 1]
  double min_probability = 0.6;
  // Beyond the paper: a candidate whose outline covers at most partial_arc_fraction of its circle
  // (a ball partly hidden or cut by the image's edge, or a curved edge that is no ball) is reported
  // from partial_min_probability on: weaker evidence of shape asks the cascade for more. [0, 1]
  // and [0.5, 1]; partial_arc_fraction 0: off (every outline covers more), 1: every candidate.
  double partial_arc_fraction = 0.6;
  double partial_min_probability = 0.7;
  bool Check(std::string* why = nullptr) const;
};

struct BallResult {
  std::vector<BallDetection> balls;
  std::vector<BallCandidate> candidates;  // all of them, in the order found, balls included
};

// `colour_mask` (CV_8U 0/255, the frame's size) is the ball's colour class; reads also
// ctx.field_mask, ctx.field_polygon, ctx.projection, ctx.planes (H, S, V) and ctx.frame.bgr.
// `model` is the cascade and colours to apply.
BallResult DetectBalls(const FrameContext& ctx, const cv::Mat& colour_mask, const BallOptions& options, const BallModel& model);

}  // namespace sv::vision
