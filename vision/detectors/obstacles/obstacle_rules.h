#pragma once
// Stage 2 of the obstacle detector (obstacle_detector.h): the rule chains a black component goes
// through to be a robot's foot, as tables of named predicates. A component passes its chain when
// every rule passes, in order; the first that fails rejects it with that rule's reason
// (ObstacleResult::rejected). Some rules measure what later ones need (the lit field around, the
// foot's lit part and its lowest point, the ground point): the order is part of the chain.
//
// Both chains: not a patch of a ball the ball stage found; grass under it and beside it; lit field
// around it, against which it is dark enough and not ringed by white; in a dark hall not a shadow
// (its lit part) nor a shadow's rim (its solid part). Then without a pose (ImageFootRules): the
// field under all of its lowest row. With one (PosedFootRules): on the ground, within the distance
// interval, something standing on it, no ball on it, not a ball's patch, not wider than a robot's
// feet; and whether it is tall and thin like a post (measured for the grouping, not a rejection).
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "vision/detectors/obstacle_options.h"
#include "vision/percepts/frame_context.h"

namespace sv::vision::obstacles {

// One black component (label `label` of `labels`, which covers the search region `roi`).
struct FootCandidate {
  int label = 0;
  cv::Rect local;  // its box in the region's frame
  cv::Rect box;    // its box in the image
  int area = 0;    // pixels
  int row = 0;     // its lowest row, region's frame
  double sum = 0;  // the column sum (region's frame) and count of its pixels in that row
  int count = 0;
  // Set by the rules: the mean V of the lit field around it; the foot's lowest row (region's
  // frame), its column sum and count, its box (image) once shadow and rim are left out; its lowest
  // point (image px) and, with a pose, on the ground (ego m); its width on the ground (m); whether
  // it is tall and thin as a goal post (ObstacleGroupingOptions::post_min_height_m).
  double grass_v = 0, inside_v = 0;
  int around_n = 0, inside_n = 0, white_n = 0, ring_n = 0;
  int foot_row = 0;
  double foot_sum = 0;
  int foot_count = 0;
  cv::Rect foot_box;
  Eigen::Vector2d px{0, 0}, ground{0, 0};
  double width_m = 0;
  bool post_like = false;
};

// What every rule may read besides the candidate.
struct FootRuleInputs {
  const FrameContext& ctx;
  const ObstacleOptions& options;
  const cv::Mat& white_mask;  // white as the goal posts see it (relative in dim light)
  const cv::Mat& labels;      // CV_32S component labels over roi
  cv::Rect roi;               // the search region (the field's bounding box), image px
  double shadow_ratio = 0.0;  // the options' shadow_ratio and solid_ratio in a dark hall, else 0
  double solid_ratio = 0.0;
};

struct FootRule {
  std::string_view name;       // the predicate's name (tests)
  std::string_view rejection;  // the reason recorded when it fails; empty: it always passes (a measurement)
  bool (*passes)(FootCandidate& candidate, const FootRuleInputs& in);
};

const std::vector<FootRule>& PosedFootRules();
const std::vector<FootRule>& ImageFootRules();

// The rule `name` of either chain; throws std::invalid_argument for an unknown name (tests).
const FootRule& FootRuleNamed(std::string_view name);

// Runs `rules` on `candidate` in order: nullptr when it passes them all, else the rule that failed.
const FootRule* FirstFailedRule(const std::vector<FootRule>& rules, FootCandidate& candidate, const FootRuleInputs& in);

}  // namespace sv::vision::obstacles
