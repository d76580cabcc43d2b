#include "vision/detectors/goal_post_options.h"

#include "vision/core/check_fail.h"
#include "vision/detectors/option_range_check.h"

namespace sv::vision {

bool GoalPostOptions::Check(std::string* why) const {
  OptionRangeCheck range;
  VisitGoalPostOptions(*this, range);
  if (!range.ok()) return CheckFail(why, range.why());
  if (!(candidates.value_canny_low <= candidates.value_canny_high)) return CheckFail(why, "value_canny_low: must be <= value_canny_high");
  if (!(set_filters.back_frame_min_m <= set_filters.back_frame_max_m))
    return CheckFail(why, "back_frame_min_m: must be <= back_frame_max_m");
  std::string w;
  if (!candidates.merge.Check(&w)) return CheckFail(why, "merge." + w);
  return true;
}

}  // namespace sv::vision
