#include "vision/detectors/ball_detector.h"

#include <algorithm>

#include "vision/detectors/option_range_check.h"

namespace sv::vision {

bool BallOptions::Check(std::string* why) const {
  OptionRangeCheck range;
  VisitBallOptions(*this, range);
  std::string bad = range.why();
  if (bad.empty() && candidates.max_radius_px < candidates.min_radius_px) bad = "max_radius_px: must be >= min_radius_px";
  if (why && !bad.empty()) *why = bad;
  return bad.empty();
}

BallResult DetectBalls(const FrameContext& ctx, const cv::Mat& colour_mask, const BallOptions& o, const BallModel& model) {
  BallResult out;
  if (!o.enabled) return out;
  const double max_distance = o.max_colour_distance > 0 ? o.max_colour_distance : model.colour.max_distance;
  for (const BallCircle& circle : FindBallCircles(ctx, colour_mask, o.candidates, o.close_px)) {
    BallCandidate c;
    c.center_px = circle.center_px;
    c.radius_px = circle.radius_px;
    c.box_px = {circle.center_px.x() - circle.radius_px, circle.center_px.y() - circle.radius_px, 2 * circle.radius_px,
                2 * circle.radius_px};
    c.arc_fraction = circle.arc_fraction;
    c.fill = circle.fill;
    bool pass = true;
    if (o.colour_check && !model.colour.empty()) {
      const HsvHistograms h = DiscHistograms(ctx.planes, c.center_px, model.colour.disc_fraction * c.radius_px, model.colour.bins);
      c.colour_distance = model.colour.Distance(h);
      if (c.colour_distance > max_distance) {
        c.verdict = BallVerdict::kColour;
        pass = false;
      }
    }
    if (pass && o.cascade) {
      const cv::Mat window = BallWindow(ctx.frame.bgr, c.center_px, std::max(1.0, c.radius_px), model.layout);
      const std::vector<float> x = HogFeatures(window, model.layout);
      const CascadeVerdict v = model.cascade.Classify(x.data());
      c.stages_passed = v.stages_passed;
      c.probability = v.probability;
      const double min_probability =
          c.arc_fraction <= o.partial_arc_fraction ? std::max(o.min_probability, o.partial_min_probability) : o.min_probability;
      pass = v.accepted && v.probability >= min_probability;
      if (!pass) c.verdict = BallVerdict::kCascade;
    } else if (pass) {
      c.probability = 1.0;
    }
    if (pass) {
      c.verdict = BallVerdict::kBall;
      BallDetection b;
      b.center_px = c.center_px;
      b.radius_px = c.radius_px;
      b.probability = c.probability;
      if (ctx.frame.has_pose)
        if (const auto p = ctx.projection.PixelToPlane(c.center_px, o.candidates.diameter_m / 2)) b.ego_m = p->head<2>();
      out.balls.push_back(b);
    }
    out.candidates.push_back(c);
  }
  return out;
}

}  // namespace sv::vision
