#pragma once
// Field lines (paper, "Field Line Detection"): Canny on the V channel inside the field boundary,
// probabilistic Hough segments of a minimum length, then for each segment ten equally spaced
// points with two ground-plane normals of about 5 cm (so their pixel length follows the
// distance), checked for white (V_W), green (V_G) and edge response (V_E) against thresholds (the
// normals run across the line in the image, 5 cm across it on the ground: see CheckLineSegment);
// accepted segments are projected to the ground and merged by Algorithms 2 and 3 (0.25 m, 15 deg);
// each line gets the probability of eq. (1). The short merged lines feed the circle detector.
// Beyond the paper (each with its switch, docs/pipeline.md "Field lines"): the channel Canny and the
// white check read weighs in the saturation (painted lines are far less saturated than grass), the
// white check wants the line paler than the grass beside it, and without a camera pose the same
// checks run in image space (normals of a length in pixels, segments merged in the image).
#include <string>
#include <vector>

#include "vision/detectors/segment_merging.h"
#include "vision/percepts/detections.h"
#include "vision/percepts/frame_context.h"

namespace sv::vision {

struct FieldLineOptions {
  int blur_px = 3;                   // Gaussian kernel on V before Canny (odd, 0 or 1 = none)
  double canny_low = 25;             // Canny hysteresis thresholds on V
  double canny_high = 75;
  double hough_rho_px = 1.0;         // HoughLinesP resolution
  double hough_theta_deg = 1.0;
  int hough_threshold = 18;          // accumulator votes
  double hough_min_length_px = 16;   // shortest segment
  double hough_max_gap_px = 4;
  int field_erode_px = 5;            // the field boundary's own edge is not a line: erode the field mask
  int check_points = 10;             // equally spaced points per segment (the paper's ten)
  // Each normal's length on the ground: the paper's "about 5 cm" reaches past a line 5 cm wide;
  // longer, it also reaches past wider and blurred ones (docs/pipeline.md).
  double normal_half_length_m = 0.08;
  // ...but at least this long in the image: far away 5 cm shrink to a pixel or two and the normal's
  // ends would sit on the line's own blurred edge.
  double min_normal_px = 4.0;
  int white_contrast = 10;           // V of the brightest normal pixel over its ends for the white check
  // ...and its S at least this far below both ends' (paint is far paler than grass; a bright blade
  // of grass is not). Beyond the paper; 0: off.
  int white_saturation_drop = 30;
  int min_v_w = 5;                   // thresholds on the counts (V_W of check_points, V_G and V_E of 2*check_points)
  int min_v_g = 11;
  int min_v_e = 10;
  double max_distance_m = 6.0;       // segments with an endpoint farther on the ground are dropped
  MergeOptions merge;                // Algorithm 3's thresholds (0.25 m, 15 deg)
  // Merged lines this short get probability 0 from eq. (1) (L <= 1): they feed the circle detector
  // but are not reported as field lines.
  double min_report_length_m = 1.0;
  // The channel Canny and the white check read: W = V + w (S_grass - S), saturated to 0..255, with
  // S_grass the median S of this frame's grass (128 when unknown) and w = saturation_weight, scaled
  // down where the grass is noisier in S than in V (by the ratio of their median gradients over the
  // field, at most 1: S's noise grows as 1 / V in dim light). Lines whose V is only a little above
  // the grass's while their S is far below it stand out in W; at the grass W equals V. 0: the
  // paper's V.
  double saturation_weight = 0.35;
  // Without a camera pose (image space): the normals' half length at the image's bottom row, px,
  // shrinking linearly to min_normal_px at the top row (a stand-in for the distance), doubled (up to
  // twice) while an end is not green (a wide line near the camera covers it); segments
  // merge within image_merge_distance_px and merge.max_angle_deg; merged lines at least
  // image_min_report_length_px long are reported, with eq. (1)'s check terms only (no length in m).
  double image_normal_half_px = 8.0;
  double image_merge_distance_px = 20.0;
  double image_min_report_length_px = 40.0;
  // Every field in VisitFieldLineOptions's range, blur_px 0, 1 or odd, canny_low <= canny_high,
  // min_v_w <= check_points, min_v_g and min_v_e <= 2 * check_points; `why` names the first bad one.
  bool Check(std::string* why = nullptr) const;
};

// Every option with its config key, range and meaning, in the config file's order: calls
// v.Int(key, field, lo, hi, doc) and v.Real(key, field, lo, hi, doc) on the fields of `l`
// (FieldLineOptions, const or not). The config file's field_lines section and
// FieldLineOptions::Check both go through it, so a range is stated once. Ranges are closed.
template <typename L, typename V>
void VisitFieldLineOptions(L& l, V& v) {
  v.Int("blur_px", l.blur_px, 0, 9, "Gaussian kernel on V before Canny (odd; 0 or 1: none)");
  v.Real("canny_low", l.canny_low, 1, 1000, "Canny hysteresis low threshold on V");
  v.Real("canny_high", l.canny_high, 1, 1000, "Canny hysteresis high threshold on V");
  v.Real("hough_rho_px", l.hough_rho_px, 0.1, 10, "HoughLinesP distance resolution, px");
  v.Real("hough_theta_deg", l.hough_theta_deg, 0.1, 10, "HoughLinesP angle resolution, deg");
  v.Int("hough_threshold", l.hough_threshold, 1, 1000, "HoughLinesP accumulator votes");
  v.Real("hough_min_length_px", l.hough_min_length_px, 1, 2000, "shortest Hough segment, px");
  v.Real("hough_max_gap_px", l.hough_max_gap_px, 0, 100, "largest gap bridged within a segment, px");
  v.Int("field_erode_px", l.field_erode_px, 0, 50, "erosion of the field mask so its own edge is not a line, px");
  v.Int("check_points", l.check_points, 2, 50, "equally spaced check points per segment (the paper's ten)");
  v.Real("normal_half_length_m", l.normal_half_length_m, 0.001, 0.5, "length of each normal on the ground (the paper: about 5 cm), m");
  v.Real("min_normal_px", l.min_normal_px, 1, 50, "...but at least this long in the image, px");
  v.Int("white_contrast", l.white_contrast, 0, 255, "white check: V of the brightest normal pixel over the normal's ends");
  v.Int("white_saturation_drop", l.white_saturation_drop, 0, 255, "white check: ...and S this far below both ends' (beyond the paper; 0: off)");
  v.Int("min_v_w", l.min_v_w, 0, 50, "V_W threshold (of check_points)");
  v.Int("min_v_g", l.min_v_g, 0, 100, "V_G threshold (of 2 * check_points)");
  v.Int("min_v_e", l.min_v_e, 0, 100, "V_E threshold (of 2 * check_points)");
  v.Real("max_distance_m", l.max_distance_m, 0.1, 50, "segments reaching farther on the ground are dropped, m");
  v.Real("merge_max_distance_m", l.merge.max_distance, 0.001, 10, "Algorithm 3: MinDistance threshold, m (paper: 0.25)");
  v.Real("merge_max_angle_deg", l.merge.max_angle_deg, 0.1, 90, "Algorithm 3: AngleDiff threshold, deg (paper: 15)");
  v.Real("min_report_length_m", l.min_report_length_m, 0.001, 100, "shorter merged lines (eq. 1 gives them 0) only feed the circle, m");
  v.Real("saturation_weight", l.saturation_weight, 0, 2, "Canny and the white check read V + this * (grass S - S) (beyond the paper; 0: V)");
  v.Real("image_normal_half_px", l.image_normal_half_px, 1, 50, "without a pose: the normals' half length at the bottom row, px");
  v.Real("image_merge_distance_px", l.image_merge_distance_px, 0.01, 100, "without a pose: segments this close merge (Algorithm 3 in the image), px");
  v.Real("image_min_report_length_px", l.image_min_report_length_px, 0.01, 10000, "without a pose: shorter merged lines are not reported, px");
}

// A checked, accepted segment before merging (kept for the circle detector and overlays).
struct LineCandidate {
  Segment2 ground;             // ego, m
  Eigen::Vector2d a_px, b_px;  // Hough endpoints
  int v_w = 0, v_g = 0, v_e = 0;
};

struct FieldLineResult {
  std::vector<LineDetection> lines;      // merged, with eq. (1); all of them, short ones included
  // The lines to report: those at least min_report_length_m long.
  std::vector<LineDetection> Reported(const FieldLineOptions& options) const;
  std::vector<LineCandidate> accepted;   // segments that passed the checks
  int hough_segments = 0;                // before the checks
  bool image_space = false;              // no pose: lines carry image coordinates only (a_m, b_m zero)
  cv::Mat channel;                       // the channel read (LineChannel), unblurred; empty without a field
};

// Reads ctx.planes[1] and [2] (S, V), ctx.grass_median_s and _v, ctx.green_mask, ctx.white_mask, ctx.field_mask, ctx.projection.
// With `field_edges` (for the GUI's edge view): Canny's edges inside the eroded field, as the Hough
// transform saw them, CV_8U 0/255 of the image's size (an empty Mat when the stage had no field).
FieldLineResult DetectFieldLines(const FrameContext& ctx, const FieldLineOptions& options, cv::Mat* field_edges = nullptr);

// The three checks of one image segment (exposed for tests): fills v_w, v_g, v_e; false when the
// segment cannot be put on the ground (above the horizon, beyond max_distance_m; with a pose).
// `value` is the channel the checks read (the blurred one Canny saw), `edges` Canny's output;
// Without a pose the normals are in pixels.
bool CheckLineSegment(const FrameContext& ctx, const cv::Mat& value, const cv::Mat& edges, const FieldLineOptions& options,
                      const Eigen::Vector2d& a_px, const Eigen::Vector2d& b_px, LineCandidate& out);

// The median L2 gradient magnitude (3x3 Sobel, as Canny computes it) of `channel` over the field
// mask's pixels inside `roi`, sampled on every second row and column, in bins of 2; 0 when the
// field has none there.
double MedianFieldGradient(const cv::Mat& channel, const cv::Mat& field_mask, const cv::Rect& roi);

// The channel the line stage reads inside `roi` (saturation_weight; the V plane itself when 0),
// CV_8U of the image's size (pixels outside roi: V).
cv::Mat LineChannel(const FrameContext& ctx, const FieldLineOptions& options, const cv::Rect& roi);

}  // namespace sv::vision
