// Each named predicate of the goal-post rule chains (vision/detectors/goal_posts/post_rules.h) on
// hand-made candidates: one it must accept, one it must reject.
#include "vision/detectors/goal_posts/post_rules.h"

#include <set>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "tests/support/raycast_scene.h"
#include "vision/detectors/goal_posts/post_measures.h"
#include "vision/detectors/goal_posts/set_filters.h"
#include "vision/pipeline/pipeline.h"
#include "vision/pipeline/pipeline_stages.h"

namespace sv::vision::goal_posts {
namespace {

bool Passes(std::string_view rule, PostCandidate c, const PostRuleInputs& in) { return PostRuleNamed(rule).passes(c, in); }

TEST(GoalPostRuleTablesTest, NamesAreUniquePerChainAndSharedNamesShareTheirPredicate) {
  for (const auto* chain : {&PosedPostRules(), &ImagePostRules()}) {
    std::set<std::string_view> names;
    for (const PostRule& r : *chain) EXPECT_TRUE(names.insert(r.name).second) << r.name;
    EXPECT_EQ(chain->front().name, "base_in_field");
  }
  EXPECT_THROW(PostRuleNamed("no such rule"), std::invalid_argument);
  // The same predicate under the same name in both chains.
  for (const PostRule& p : PosedPostRules())
    for (const PostRule& i : ImagePostRules())
      if (p.name == i.name) {
        EXPECT_EQ(p.passes, i.passes) << p.name;
      }
}

// A goal in a foreign image (no pose; pinhole 640 x 480): grey hall above row 150, grass below,
// posts 9 px wide at x 196..204 and 396..404 from row 60 to 170, a crossbar along rows 60..68, a
// painted line up the field, a white board at the right (x >= 520, rows 60..150), and a
// red-and-blue striped bar (a robot's coloured parts) at x 460..468.
class ImageRulesTest : public ::testing::Test {
 protected:
  ImageRulesTest() : proj_(Camera(PinholeCamera({640, 480}, 70.0 * M_PI / 180.0)), Eigen::Isometry3d::Identity()) {
    bgr_ = cv::Mat(480, 640, CV_8UC3, cv::Scalar(150, 150, 150));
    bgr_.rowRange(150, 480).setTo(cv::Scalar(40, 140, 50));
    const cv::Scalar white(235, 235, 235);
    cv::rectangle(bgr_, cv::Rect(196, 60, 9, 111), white, cv::FILLED);
    cv::rectangle(bgr_, cv::Rect(396, 60, 9, 111), white, cv::FILLED);
    cv::rectangle(bgr_, cv::Rect(196, 60, 209, 9), white, cv::FILLED);  // as thick as the posts
    cv::line(bgr_, {300, 470}, {304, 141}, white, 5);
    cv::rectangle(bgr_, cv::Rect(520, 60, 120, 90), white, cv::FILLED);
    for (int v = 60; v < 170; v += 10) cv::rectangle(bgr_, cv::Rect(460, v, 9, 5), (v / 10) % 2 ? cv::Scalar(40, 40, 220) : cv::Scalar(220, 60, 40), cv::FILLED);
    scene_ = std::make_unique<test::SceneFrame>(bgr_, proj_, PipelineConfig{}, test::WithoutPose{});
  }
  PostRuleInputs In() const {
    PostRuleInputs in{scene_->ctx(), options_, scene_->ctx().white_mask, crossbar_ends_px_, crossbars_px_};
    in.peers = &peers_;
    return in;
  }
  static PostCandidate Between(Eigen::Vector2d base_px, Eigen::Vector2d top_px) {
    PostCandidate c;
    c.base_px = base_px;
    c.top_px = top_px;
    c.bottom_n = base_px;  // (only the posed rules and the hue points read the normalized ends)
    c.top_n = top_px;
    return c;
  }
  PostCandidate LeftPost() const {
    PostCandidate c = Between({200, 170}, {200, 60});
    const Camera& cam = proj_.camera();
    c.bottom_n = *cam.PixelToNormalized(c.base_px);
    c.top_n = *cam.PixelToNormalized(c.top_px);
    return c;
  }

  Projection proj_;
  cv::Mat bgr_;
  std::unique_ptr<test::SceneFrame> scene_;
  GoalPostOptions options_;
  std::vector<Eigen::Vector2d> crossbar_ends_px_{{196, 63}, {404, 63}};
  std::vector<Segment2> crossbars_px_{{{196, 63}, {404, 63}}};
  std::vector<PostCandidate> peers_;
};

TEST_F(ImageRulesTest, BaseInField) {
  EXPECT_TRUE(Passes("base_in_field", LeftPost(), In()));
  EXPECT_FALSE(Passes("base_in_field", Between({200, 100}, {200, 20}), In()));  // 50 px above the field's edge
}

TEST_F(ImageRulesTest, LongEnoughInPixels) {
  EXPECT_TRUE(Passes("long_enough_in_pixels", LeftPost(), In()));
  EXPECT_FALSE(Passes("long_enough_in_pixels", Between({200, 170}, {200, 150}), In()));  // 20 px < 30
}

TEST_F(ImageRulesTest, TopOutsideField) {
  EXPECT_TRUE(Passes("top_outside_field", LeftPost(), In()));
  EXPECT_FALSE(Passes("top_outside_field", Between({200, 400}, {200, 300}), In()));
}

TEST_F(ImageRulesTest, MostlyAboveField) {
  EXPECT_TRUE(Passes("mostly_above_field", LeftPost(), In()));
  EXPECT_FALSE(Passes("mostly_above_field", Between({300, 470}, {304, 141}), In()));  // the painted line
}

TEST_F(ImageRulesTest, CrossbarAtTop) {
  EXPECT_TRUE(Passes("crossbar_at_top", LeftPost(), In()));
  crossbar_ends_px_ = {{300, 63}, {404, 63}};  // a crossbar ending 100 px from the top: too far
  EXPECT_FALSE(Passes("crossbar_at_top", LeftPost(), In()));
}

TEST_F(ImageRulesTest, HueHomogeneous) {
  EXPECT_TRUE(Passes("hue_homogeneous", LeftPost(), In()));
  PostCandidate striped = LeftPost();
  striped.bottom_n = *proj_.camera().PixelToNormalized({464, 170});
  striped.top_n = *proj_.camera().PixelToNormalized({464, 60});
  EXPECT_FALSE(Passes("hue_homogeneous", striped, In()));
}

TEST_F(ImageRulesTest, BrightBar) {
  EXPECT_TRUE(Passes("bright_bar", LeftPost(), In()));
  EXPECT_FALSE(Passes("bright_bar", Between({520, 150}, {520, 60}), In()));  // the board's edge: bright on one side
}

TEST_F(ImageRulesTest, BaseNotAboveField) {
  options_.image_rules.no_pose_base_on_field = true;
  EXPECT_TRUE(Passes("base_not_above_field", LeftPost(), In()));
  // 20 px above the field's edge (row 150): more than a tenth of its 90 px.
  EXPECT_FALSE(Passes("base_not_above_field", Between({200, 130}, {200, 40}), In()));
  options_.image_rules.no_pose_base_on_field = false;
  EXPECT_TRUE(Passes("base_not_above_field", Between({200, 130}, {200, 40}), In()));
}

TEST_F(ImageRulesTest, CrossbarBarOrPartner) {
  options_.image_rules.no_pose_require_partner = false;  // the crossbar bar alone
  EXPECT_TRUE(Passes("crossbar_bar_or_partner", LeftPost(), In()));
  // The board's left edge and its top edge: a "crossbar" with the board's face under it, no bar.
  crossbars_px_ = {{{520, 60}, {639, 60}}};
  const PostCandidate board_edge = Between({520, 150}, {520, 60});
  EXPECT_FALSE(Passes("crossbar_bar_or_partner", board_edge, In()));
  // A partner instead: the right post, with the crossbar bar off, is the left post's.
  options_.image_rules.no_pose_crossbar_bar = false;
  options_.image_rules.no_pose_require_partner = true;
  EXPECT_FALSE(Passes("crossbar_bar_or_partner", LeftPost(), In()));
  peers_ = {LeftPost(), Between({400, 170}, {400, 60})};
  EXPECT_TRUE(Passes("crossbar_bar_or_partner", LeftPost(), In()));
  options_.image_rules.no_pose_require_partner = false;  // both off: passes
  EXPECT_TRUE(Passes("crossbar_bar_or_partner", board_edge, In()));
}

TEST(GoalPartnersTest, TheTwoPostsOfAGoalAreAndOtherPairsAreNot) {
  const GoalPostOptions o;  // 2.6 m wide, 1.2 m high: partners up to 2.17 + 0.3 lengths apart
  auto post = [](double u, double base_v, double length) {
    PostCandidate c;
    c.base_px = {u, base_v};
    c.top_px = {u, base_v - length};
    return c;
  };
  EXPECT_TRUE(GoalPartners(post(200, 170, 100), post(400, 170, 100), o));   // head on
  EXPECT_TRUE(GoalPartners(post(200, 190, 120), post(300, 175, 90), o));    // obliquely: the far one shorter and higher
  EXPECT_FALSE(GoalPartners(post(200, 170, 100), post(500, 170, 100), o));  // 3 lengths apart: wider than a goal
  EXPECT_FALSE(GoalPartners(post(200, 170, 100), post(210, 170, 100), o));  // two edges of one post
  EXPECT_FALSE(GoalPartners(post(200, 170, 100), post(300, 170, 25), o));   // 4 times as long
  EXPECT_FALSE(GoalPartners(post(200, 170, 100), post(300, 100, 100), o));  // as long, but its base 70 px higher
}

// A goal shows two posts: three alike, evenly spaced verticals are a fence; two, or three of
// which one is shorter, uneven or on another row, are not.
TEST(DropFencesTest, ThreeAlikeEvenlySpacedVerticalsAreAFence) {
  const GoalPostOptions o;
  auto post = [](double u, double base_v, double length) {
    GoalPostDetection d;
    d.base_px = {u, base_v};
    d.top_px = {u, base_v - length};
    return d;
  };
  std::vector<GoalPostResult::Rejection> rejected;
  EXPECT_TRUE(DropFences({post(100, 200, 80), post(160, 202, 84), post(222, 199, 78)}, o, rejected).empty());
  EXPECT_EQ(rejected.size(), 3u);
  rejected.clear();
  // In any order; a fourth, lone post far off stays.
  EXPECT_EQ(DropFences({post(222, 199, 78), post(500, 260, 150), post(100, 200, 80), post(160, 202, 84)}, o, rejected).size(), 1u);
  rejected.clear();
  EXPECT_EQ(DropFences({post(100, 200, 80), post(300, 200, 80)}, o, rejected).size(), 2u);             // a goal
  EXPECT_EQ(DropFences({post(100, 200, 80), post(160, 200, 80), post(300, 200, 80)}, o, rejected).size(), 3u);  // uneven
  EXPECT_EQ(DropFences({post(100, 200, 80), post(160, 200, 50), post(220, 200, 80)}, o, rejected).size(), 3u);  // one shorter
  EXPECT_EQ(DropFences({post(100, 200, 80), post(160, 250, 80), post(220, 200, 80)}, o, rejected).size(), 3u);  // another row
  EXPECT_TRUE(rejected.empty());
  GoalPostOptions off = o;
  off.image_rules.no_pose_fence_rule = false;
  EXPECT_EQ(DropFences({post(100, 200, 80), post(160, 202, 84), post(222, 199, 78)}, off, rejected).size(), 3u);
}

// A goal seen from the default robot (head pitched 0.35 rad, turned 0.3 rad) through the 150 deg
// lens, as in goal_post_detector_test.cpp: posts 0.1 m wide, 1.2 m high, based at (3.05, -0.3)
// and (3.05, 2.3) on a white goal line (x = 3.0), a crossbar, green carpet, a grey hall.
class PosedRulesTest : public ::testing::Test {
 protected:
  PosedRulesTest() : proj_(Camera(DefaultWideAngleCamera()), test::HeadPose(0.35, 0.3)) {
    const cv::Vec3b white(235, 235, 235);
    const std::vector<test::SceneBox> boxes = {
        {{3.0, -0.35, 0.0}, {3.1, -0.25, 1.2}, white},
        {{3.0, 2.25, 0.0}, {3.1, 2.35, 1.2}, white},
        {{3.0, -0.35, 1.1}, {3.1, 2.35, 1.2}, white},
    };
    bgr_ = test::RayCastScene(proj_, {640, 480}, boxes, [](const Eigen::Vector2d& g) -> std::optional<cv::Vec3b> {
      if (g.x() < -2 || g.x() > 4.0 || std::abs(g.y() - 1.0) > 4.0) return cv::Vec3b(120, 120, 120);
      if (std::abs(g.x() - 3.0) < 0.025) return cv::Vec3b(200, 215, 200);
      return cv::Vec3b(40, 140, 50);
    }, cv::Vec3b(150, 150, 150));
    scene_ = std::make_unique<test::SceneFrame>(bgr_, proj_);
    PrepareField(scene_->ctx(), PipelineConfig{});
  }
  PostRuleInputs In() const { return {scene_->ctx(), options_, scene_->ctx().white_mask, crossbar_ends_px_, crossbars_px_}; }
  // A candidate from the ground point `base_m` up to `height_m`, measured as the chain would
  // have it when it reaches the rule (base on the ground, the expected top, the post's width).
  PostCandidate Post(const Eigen::Vector2d& base_m, double height_m = 1.2) const {
    PostCandidate c;
    const Eigen::Vector3d base3(base_m.x(), base_m.y(), 0.0);
    c.bottom_n = *proj_.EgoToNormalized(base3);
    c.top_n = *proj_.EgoToNormalized(base3 + Eigen::Vector3d(0, 0, height_m));
    c.base_px = *proj_.camera().NormalizedToPixel(c.bottom_n);
    c.top_px = *proj_.camera().NormalizedToPixel(c.top_n);
    c.length_n = (c.top_n - c.bottom_n).norm();
    c.base_m = base_m;
    c.top_expected_n = *proj_.EgoToNormalized(base3 + Eigen::Vector3d(0, 0, options_.goal_height_m));
    c.full_n = (c.top_expected_n - c.bottom_n).norm();
    c.visible_n = c.full_n;
    c.width_px = PostWidthPx(proj_, base_m, options_.post_diameter_m);
    c.centre_px = c.base_px;
    c.centre_m = base_m;
    return c;
  }
  Eigen::Vector2d TopPx(const Eigen::Vector2d& base_m) const {
    return *proj_.EgoToPixel({base_m.x(), base_m.y(), options_.goal_height_m});
  }

  Projection proj_;
  cv::Mat bgr_;
  std::unique_ptr<test::SceneFrame> scene_;
  GoalPostOptions options_;
  std::vector<Eigen::Vector2d> crossbar_ends_px_;
  std::vector<Segment2> crossbars_px_;
  const Eigen::Vector2d left_{3.05, -0.3};
};

TEST_F(PosedRulesTest, BaseOnGround) {
  EXPECT_TRUE(Passes("base_on_ground", Post(left_), In()));
  PostCandidate c = Post(left_);
  c.bottom_n = c.top_n;  // the crossbar's height, above the camera: its ray never meets the ground ahead
  EXPECT_FALSE(Passes("base_on_ground", c, In()));
}

TEST_F(PosedRulesTest, BaseNearEnough) {
  EXPECT_TRUE(Passes("base_near_enough", Post(left_), In()));
  EXPECT_FALSE(Passes("base_near_enough", Post({6.5, 0.0}), In()));
}

TEST_F(PosedRulesTest, ExpectedTopProjects) {
  EXPECT_TRUE(Passes("expected_top_projects", Post(left_), In()));
  PostCandidate behind = Post(left_);
  behind.base_m = {-3.0, 0.0};  // behind the camera
  EXPECT_FALSE(Passes("expected_top_projects", behind, In()));
}

TEST_F(PosedRulesTest, ExtendUpWalksOnUpThePostAndNeverRejects) {
  PostCandidate half = Post(left_, 0.6);
  const double before = (half.top_px - half.base_px).norm();
  ASSERT_TRUE(PostRuleNamed("extend_up").passes(half, In()));
  EXPECT_GT((half.top_px - half.base_px).norm(), before + 5);
  options_.posed_rules.extend_up = false;  // off: the top stays
  PostCandidate stays = Post(left_, 0.6);
  ASSERT_TRUE(PostRuleNamed("extend_up").passes(stays, In()));
  EXPECT_EQ(stays.top_px, Post(left_, 0.6).top_px);
}

TEST_F(PosedRulesTest, LongEnoughForItsDistance) {
  EXPECT_TRUE(Passes("long_enough_for_its_distance", Post(left_), In()));
  PostCandidate c = Post(left_);
  c.length_n = 0.2 * c.visible_n;  // < min_length_ratio 0.3
  EXPECT_FALSE(Passes("long_enough_for_its_distance", c, In()));
}

TEST_F(PosedRulesTest, NotTooLongForItsDistance) {
  EXPECT_TRUE(Passes("not_too_long_for_its_distance", Post(left_), In()));
  PostCandidate tall = Post(left_, 2.4);
  options_.posed_rules.trim_long = false;
  EXPECT_FALSE(Passes("not_too_long_for_its_distance", tall, In()));
  options_.posed_rules.trim_long = true;  // cut at the expected top instead
  ASSERT_TRUE(PostRuleNamed("not_too_long_for_its_distance").passes(tall, In()));
  EXPECT_NEAR(tall.length_n, tall.full_n, 1e-12);
}

TEST_F(PosedRulesTest, TopHighEnough) {
  EXPECT_TRUE(Passes("top_high_enough", Post(left_), In()));
  EXPECT_FALSE(Passes("top_high_enough", Post(left_, 0.7), In()));  // a 70 cm leg, no crossbar
  crossbar_ends_px_ = {TopPx(left_)};  // ...unless a crossbar ends at the expected top
  EXPECT_TRUE(Passes("top_high_enough", Post(left_, 0.7), In()));
}

TEST_F(PosedRulesTest, TopAboveHorizon) {
  EXPECT_TRUE(Passes("top_above_horizon", Post(left_), In()));
  EXPECT_FALSE(Passes("top_above_horizon", Post(left_, 0.2), In()));  // 0.2 m: below the camera's height
}

TEST_F(PosedRulesTest, LineAtBase) {
  options_.posed_rules.line_through_min_t = 0;  // the ring alone decides
  EXPECT_TRUE(Passes("line_at_base", Post(left_), In()));
  EXPECT_FALSE(Passes("line_at_base", Post({2.5, 1.0}), In()));  // plain grass
  options_.posed_rules.line_through_min_t = 6;  // passed on to line_through_base
  EXPECT_TRUE(Passes("line_at_base", Post({2.5, 1.0}), In()));
}

TEST_F(PosedRulesTest, FieldUnderBase) {
  EXPECT_TRUE(Passes("field_under_base", Post(left_), In()));
  PostCandidate in_the_hall = Post({5.0, 1.0});  // beyond the carpet's end: grey floor under it
  EXPECT_FALSE(Passes("field_under_base", in_the_hall, In()));
}

TEST_F(PosedRulesTest, CrossbarNearExpectedTop) {
  EXPECT_FALSE(Passes("crossbar_near_expected_top", Post(left_), In()));
  crossbar_ends_px_ = {TopPx(left_) + Eigen::Vector2d(2, 1)};
  EXPECT_TRUE(Passes("crossbar_near_expected_top", Post(left_), In()));
}

TEST_F(PosedRulesTest, LineThroughBase) {
  PostCandidate on_line = Post(left_), on_grass = Post({2.5, 1.0});
  on_line.line_at_base = on_grass.line_at_base = false;
  EXPECT_TRUE(Passes("line_through_base", on_line, In()));
  EXPECT_FALSE(Passes("line_through_base", on_grass, In()));
}

TEST_F(PosedRulesTest, HueHomogeneousAndBrightBarOnThePost) {
  EXPECT_TRUE(Passes("hue_homogeneous", Post(left_), In()));
  EXPECT_TRUE(Passes("bright_bar", Post(left_), In()));
  EXPECT_FALSE(Passes("bright_bar", Post({2.5, 1.0}), In()));  // grass and hall: no bar
}

}  // namespace
}  // namespace sv::vision::goal_posts
