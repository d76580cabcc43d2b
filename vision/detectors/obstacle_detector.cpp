#include "vision/detectors/obstacle_detector.h"

#include <opencv2/imgproc.hpp>

#include "vision/detectors/connected_components.h"
#include "vision/detectors/obstacles/feet_to_robots.h"
#include "vision/detectors/obstacles/obstacle_measures.h"
#include "vision/detectors/obstacles/obstacle_rules.h"

namespace sv::vision {

ObstacleResult DetectObstacles(const FrameContext& ctx, const ObstacleOptions& o) {
  using namespace obstacles;
  ObstacleResult out;
  if (ctx.field_mask.empty()) return out;
  // Obstacles stand inside the field: work in its bounding box.
  const cv::Rect image(0, 0, ctx.field_mask.cols, ctx.field_mask.rows);
  const cv::Rect roi = ctx.field_polygon.empty() ? image : cv::boundingRect(ctx.field_polygon) & image;
  if (roi.area() == 0) return out;
  // Without a pose (a foreign image) the ground is unknown: the rules in metres are skipped, feet
  // are one robot only where they touch in the image, and a foot's ego position is left at 0.
  const bool posed = ctx.frame.has_pose;
  out.body_mask = posed ? BodyMask(ctx.projection, o.body) : cv::Mat::zeros(ctx.field_mask.size(), CV_8U);
  // White as the goal posts see it: relative to the field in dim light (a ball there is grey).
  const cv::Mat& white_mask = ctx.white_relative_mask.empty() ? ctx.white_mask : ctx.white_relative_mask;
  // The shadow rules only in a dark hall (ObstacleImageRuleOptions::dark_hall_share).
  const ObstacleImageRuleOptions& r = o.image_rules;
  if (r.shadow_ratio > 0) {
    out.unlit_share = UnlitShare(ctx, r.dark_hall_v);
    out.dark_hall = out.unlit_share >= r.dark_hall_share;
  }
  // Candidates: the black components inside the field, less the own body.
  cv::Mat black;
  cv::bitwise_and(ctx.black_mask(roi), ctx.field_mask(roi), black);
  black.setTo(0, out.body_mask(roi));
  const int open_px = o.candidates.open_px;
  if (open_px > 0) cv::morphologyEx(black, black, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, {open_px, open_px}));
  cv::Mat labels, stats;
  const int n = ConnectedComponentsWithBoxes(black, labels, stats);
  const FootRuleInputs in{ctx, o, white_mask, labels, roi, out.dark_hall ? r.shadow_ratio : 0.0, out.dark_hall ? r.solid_ratio : 0.0};
  const std::vector<FootRule>& rules = posed ? PosedFootRules() : ImageFootRules();
  std::vector<Foot> feet, wide;
  for (int i = 1; i < n; ++i) {
    FootCandidate c;
    c.label = i;
    c.area = stats.at<int>(i, cv::CC_STAT_AREA);
    if (c.area < o.candidates.min_area_px) continue;
    c.local = cv::Rect(stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP), stats.at<int>(i, cv::CC_STAT_WIDTH),
                       stats.at<int>(i, cv::CC_STAT_HEIGHT));
    // Lowest point: the mean column of the component's pixels in its bottom row.
    c.row = c.local.y + c.local.height - 1;
    const int* lab = labels.ptr<int>(c.row);
    for (int u = c.local.x; u < c.local.x + c.local.width; ++u)
      if (lab[u] == i) {
        c.sum += u;
        ++c.count;
      }
    if (c.count == 0) continue;
    c.box = c.local + roi.tl();
    if (const FootRule* failed = FirstFailedRule(rules, c, in)) {
      out.rejected.push_back({c.box, std::string(failed->rejection)});
      if (o.grouping.stacked_on_wide_parts && failed->name == "not_wider_than_feet") wide.push_back({c.px, c.ground, c.box, c.area, false});
      continue;
    }
    feet.push_back({c.px, c.ground, c.foot_box, c.area, c.post_like});
  }
  out.obstacles = FeetToRobots(DropStackedFeet(feet, wide, posed, out.rejected), posed, o, out.rejected);
  return out;
}

}  // namespace sv::vision
