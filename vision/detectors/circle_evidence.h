#pragma once
// Beyond the paper: does the image show a painted circle of the given centre and radius on the
// ground? Algorithm 1 sees only chords' bisectors, so pieces of straight lines (a line bent by a
// pixel of projection error, two lines meeting at a corner) can vote for a centre as well; and
// feeding it more pieces (the line stage's segments before merging: far arcs merge into a few
// chords) finds more circles and more such centres. This test looks at the circle itself:
// `samples` points around it on the ground, projected into the image; a point in view counts as
// on the line when the brightest 3x3 mean of V within +-search_px of it is at least white_contrast
// over the grass (3x3 means) just inside and outside the circle (grass_offset_m on the ground, at least grass_min_px
// in the image). A true circle shows on most points in view (robots standing on it hide some);
// a false centre's circle touches a line at a point or two.
#include <string>

#include <Eigen/Core>

#include "vision/percepts/frame_context.h"

namespace sv::vision {

struct CircleEvidenceOptions {
  int samples = 72;                  // points around the circle; [8, 720]
  int min_in_view = 12;              // fewer points in view: no evidence either way (rejected); >= 1
  double min_on_line = 0.7;          // share of the points in view on the line, at least; [0, 1]
  int white_contrast = 9;            // V over the grass; [0, 255]
  int search_px = 2;                 // half-size of the window searched for the line, px; [0, 10]
  double grass_offset_m = 0.15;      // grass reference inside and outside, on the ground, m; (0, 1]
  double grass_min_px = 4.0;         // ...and at least this far in the image, px; [1, 50]
  double max_distance_m = 6.0;       // points farther from the robot are not looked at, m; > 0
  bool Check(std::string* why = nullptr) const;
};

struct CircleEvidence {
  int in_view = 0;   // sample points in the image, inside the field, within max_distance_m
  int on_line = 0;   // of those, on a bright line
  bool Shows(const CircleEvidenceOptions& o) const { return in_view >= o.min_in_view && on_line >= o.min_on_line * in_view; }
};

// Reads ctx.planes[2] (V), ctx.field_mask, ctx.projection (posed frames).
CircleEvidence CircleEvidenceInImage(const FrameContext& ctx, const Eigen::Vector2d& center_m, double radius_m,
                                     const CircleEvidenceOptions& options);

}  // namespace sv::vision
