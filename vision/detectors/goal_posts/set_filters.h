#pragma once
// Stage 4 of the goal-post detector (goal_post_detector.h): the filters over the set of posts that
// passed their rule chain. The two sides of a near post can survive merging as two candidates
// (duplicates); the net's back frame stands goal depth behind each post; between two posts a
// goal's width apart there is only net and back frame; eq. (3) gives them all one probability.
// DropPostsOnRobots, after the obstacle stage, is declared with the detector.
#include <vector>

#include "vision/detectors/goal_post_detector.h"
#include "vision/detectors/goal_post_options.h"
#include "vision/detectors/goal_posts/post_candidate.h"
#include "vision/percepts/detections.h"

namespace sv::vision::goal_posts {

// One post per base: longest first, a post whose base is within duplicate_distance_m (with a
// pose; without: duplicate_distance_px in the image) of a kept one's is dropped.
std::vector<GoalPostDetection> DropDuplicates(std::vector<PostCandidate> posts, bool posed, const GoalPostOptions& options);

// With a pose: of two posts back_frame_min_m..back_frame_max_m apart on the ground, the one farther
// from the robot is the back frame (dropped).
std::vector<GoalPostDetection> DropBackFrames(const std::vector<GoalPostDetection>& posts, const GoalPostOptions& options);

// With a pose and goal_mouth_rule, more than two posts: a post between two others about a goal's
// width apart (within 25 %; t in (0.1, 0.9) along the line joining them and within
// back_frame_max_m + 0.5 m of it) is net or back frame: dropped, recorded in `rejected`.
std::vector<GoalPostDetection> DropInsideGoalMouths(const std::vector<GoalPostDetection>& posts, const GoalPostOptions& options,
                                                    std::vector<GoalPostResult::Rejection>& rejected);

// Without a pose and with no_pose_goal_mouth_rule: a post whose base lies between two partners'
// (GoalPartners; 0.1-0.9 of the way across) and which is shorter than the length interpolated
// between theirs by more than a tenth stands behind the goal's line (net, back frame, something
// beyond the goal): dropped, recorded in `rejected`.
std::vector<GoalPostDetection> DropInsideImageGoalMouths(const std::vector<GoalPostDetection>& posts, const GoalPostOptions& options,
                                                         std::vector<GoalPostResult::Rejection>& rejected);

// Without a pose and with no_pose_fence_rule: runs of three or more posts (in the order of their
// bases across the image) of about one length, on about one row and about evenly spaced are a
// fence's uprights: dropped, recorded in `rejected`.
std::vector<GoalPostDetection> DropFences(const std::vector<GoalPostDetection>& posts, const GoalPostOptions& options,
                                          std::vector<GoalPostResult::Rejection>& rejected);

// Eq. (3) over the posts' bases; without a pose two posts take n = 1's 3/4 (no ground distance).
void SetGoalProbability(std::vector<GoalPostDetection>& posts, bool posed, const GoalPostOptions& options);

}  // namespace sv::vision::goal_posts
