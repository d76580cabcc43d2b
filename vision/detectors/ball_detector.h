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

// The ball stage's options; their ranges are in VisitBallOptions below.
struct BallOptions {
  bool enabled = true;             // run the ball stage at all
  BallCandidateOptions candidates;
  int close_px = 3;                // closing of the colour mask (speckle in dim light), px; 0 = off
  bool colour_check = true;        // the paper's histogram check (off: every candidate goes to the cascade)
  // The largest mean Bhattacharyya distance to the ball's histograms; 0: the model's learned one.
  double max_colour_distance = 0.0;
  bool cascade = true;             // the HOG cascade (off: every candidate passing the colours is a ball)
  // A candidate the cascade accepts is reported as a ball when its probability is at least this:
  // 0.5 is the cascade's own thresholds; more asks every stage for a margin (a fifth of the way to
  // the training positives' median at 0.6).
  double min_probability = 0.6;
  // Beyond the paper: a candidate whose outline covers at most partial_arc_fraction of its circle
  // (a ball partly hidden or cut by the image's edge, or a curved edge that is no ball) is reported
  // from partial_min_probability on: weaker evidence of shape asks the cascade for more.
  // partial_arc_fraction 0: off (every outline covers more), 1: every candidate.
  double partial_arc_fraction = 0.6;
  double partial_min_probability = 0.7;
  // Every field in VisitBallOptions's range and max_radius_px >= min_radius_px; `why` names the
  // first bad one.
  bool Check(std::string* why = nullptr) const;
};

// Every option with its config key, range and meaning, in the config file's order: calls
// v.Int(key, field, lo, hi, doc), v.Real(...) and v.Bool(key, field, doc) on the fields of `b`
// (BallOptions, const or not). The config file's ball section and BallOptions::Check both go
// through it, so a range is stated once. Ranges are closed.
template <typename B, typename V>
void VisitBallOptions(B& b, V& v) {
  v.Bool("enabled", b.enabled, "run the ball stage");
  v.Real("diameter_m", b.candidates.diameter_m, 0.01, 1, "the ball's diameter (FIFA size 4: about 0.2), m");
  v.Real("contour_epsilon_px", b.candidates.contour_epsilon_px, 0, 10, "Ramer-Douglas-Peucker tolerance on the white outlines, px");
  v.Int("min_outline_px", b.candidates.min_outline_px, 3, 10000, "white outlines with fewer contour points are ignored");
  v.Real("min_arc_fraction", b.candidates.min_arc_fraction, 0.01, 1, "share of the circle the outline must cover (paper: a third)");
  v.Real("radius_tolerance", b.candidates.radius_tolerance, 0.01, 0.99, "with a pose: the radius within this fraction of a ball's there");
  v.Real("min_radius_px", b.candidates.min_radius_px, 1, 500, "without a pose: smallest ball radius, px");
  v.Real("max_radius_px", b.candidates.max_radius_px, 1, 500, "without a pose: largest ball radius, px");
  v.Real("outline_tolerance", b.candidates.outline_tolerance, 0.01, 0.5, "outline points this close to the circle (fraction of the radius) lie on it");
  v.Int("max_chord_span", b.candidates.max_chord_span, 1, 20, "chords at most this many outline edges apart vote for a centre together");
  v.Int("field_margin_px", b.candidates.field_margin_px, -1, 100, "the circle's lowest point inside the field, within this, px (beyond the paper; -1: off)");
  v.Real("min_fill", b.candidates.min_fill, 0, 1, "share of the circle's inner disc in the ball's colour, at least (beyond the paper; 0: off)");
  v.Int("max_candidates", b.candidates.max_candidates, 1, 1000, "most candidates per frame (by arc covered)");
  v.Int("close_px", b.close_px, 0, 15, "closing of the ball's colour mask against speckle in dim light, px (0: off)");
  v.Bool("colour_check", b.colour_check, "candidates' HSV histograms must be close to the ball's (Bhattacharyya)");
  v.Real("max_colour_distance", b.max_colour_distance, 0, 1, "largest mean Bhattacharyya distance (0: the model's learned one)");
  v.Real("partial_arc_fraction", b.partial_arc_fraction, 0, 1, "candidates covering less of their circle need more of the cascade (beyond the paper; 0: off)");
  v.Real("partial_min_probability", b.partial_min_probability, 0.5, 1, "...and are reported from this probability on");
  v.Bool("cascade", b.cascade, "the HOG/AdaBoost cascade classifies the candidates");
  v.Real("min_probability", b.min_probability, 0.5, 1, "balls the cascade accepts are reported from this probability on (0.5: its thresholds)");
}

struct BallResult {
  std::vector<BallDetection> balls;
  std::vector<BallCandidate> candidates;  // all of them, in the order found, balls included
};

// `colour_mask` (CV_8U 0/255, the frame's size) is the ball's colour class; reads also
// ctx.field_mask, ctx.field_polygon, ctx.projection, ctx.planes (H, S, V) and ctx.frame.bgr.
// `model` is the cascade and colours to apply.
BallResult DetectBalls(const FrameContext& ctx, const cv::Mat& colour_mask, const BallOptions& options, const BallModel& model);

}  // namespace sv::vision
