#include "vision/detectors/obstacle_options.h"

#include "vision/core/check_fail.h"
#include "vision/detectors/option_range_check.h"

namespace sv::vision {

bool ObstacleOptions::Check(std::string* why) const {
  OptionRangeCheck range;
  VisitObstacleOptions(*this, range);
  if (!range.ok()) return CheckFail(why, range.why());
  if (!(ground_rules.max_distance_m > ground_rules.min_distance_m)) return CheckFail(why, "max_distance_m: must be > min_distance_m");
  if (!(ground_rules.standing_low_m <= ground_rules.standing_high_m)) return CheckFail(why, "standing_low_m: must be <= standing_high_m");
  if (!(image_rules.solid_ratio <= image_rules.shadow_ratio)) return CheckFail(why, "solid_ratio: must be <= shadow_ratio");
  if (!(ground_rules.ball_diameter_m < ground_rules.standing_low_m)) return CheckFail(why, "ball_diameter_m: must be < standing_low_m");
  std::string w;
  if (!body.Check(&w)) return CheckFail(why, "body." + w);
  return true;
}

}  // namespace sv::vision
