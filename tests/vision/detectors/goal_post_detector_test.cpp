#include "vision/detectors/goal_post_detector.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "tests/support/raycast_scene.h"
#include "vision/detectors/field_line_detector.h"
#include "vision/detectors/goal_posts/base.h"
#include "vision/geometry/kinematics.h"
#include "vision/pipeline/pipeline.h"

namespace sv::vision {
namespace {

// A hand-made goal seen from 3 m, off its centre line: white posts (0.1 m, 1.2 m high) on a white
// goal line, a crossbar, the net's back frame 0.6 m behind, green carpet beyond the line as on a
// real field, a grey hall around. Ray cast through the 150 deg lens.
class GoalPostDetectorTest : public ::testing::Test {
 protected:
  enum class Extra {
    kNone,
    kMiddleBar,  // a post-like white bar in the goal's mouth
    kThinBar,    // a thin light-grey bar there (a back frame's size and colour)
    kWallBehind,  // a white wall behind most of the post at (3.05, 2.3), standing on the floor 6 m away
    kFaintLine,   // the goal line barely brighter than the grass (as in poor light)
    kDimLine,     // the goal line 12 levels over the grass (the rendered poor light's at 5 m: 10-15)
    kPaleLine,    // the goal line 10 levels over the grass in V but far paler (S 10 against 182)
    kNoGoalLine,  // plain grass under the posts
    kRadialLine,  // no goal line; a line from under the camera runs to the left post's base
    kPillarBehind,  // a white pillar 1.5 m behind the left post, in line with it, 2.5 m high
    kDimCrossbar,  // a dark hall, and the crossbar grey (V 110: below the white range)
    kFloorBehind   // no goal line, and the carpet ends just behind the posts: light grey hall floor beyond
  };
  explicit GoalPostDetectorTest(Extra extra = Extra::kNone) : proj_(Camera(DefaultWideAngleCamera()), test::HeadPose(0.35, 0.3)) {
    const cv::Vec3b white(235, 235, 235), frame(215, 215, 215);
    std::vector<test::SceneBox> boxes = {
        {{3.0, -0.35, 0.0}, {3.1, -0.25, 1.2}, white},  // left post, base centre (3.05, -0.3)
        {{3.0, 2.25, 0.0}, {3.1, 2.35, 1.2}, white},    // right post, base centre (3.05, 2.3)
        {{3.0, -0.35, 1.1}, {3.1, 2.35, 1.2}, extra == Extra::kDimCrossbar ? cv::Vec3b(110, 110, 110) : white},  // crossbar
    };
    for (const double y : {-0.3, 2.3}) {
      boxes.push_back({{3.62, y - 0.02, 0.0}, {3.66, y + 0.02, 1.1}, frame});     // back frame vertical
      boxes.push_back({{3.1, y - 0.02, 1.08}, {3.66, y + 0.02, 1.12}, frame});    // top side bar
    }
    boxes.push_back({{3.62, -0.32, 1.08}, {3.66, 2.32, 1.12}, frame});  // back top bar
    if (extra == Extra::kMiddleBar) boxes.push_back({{3.0, 0.95, 0.0}, {3.1, 1.05, 1.2}, white});
    if (extra == Extra::kThinBar) boxes.push_back({{3.03, 0.98, 0.0}, {3.07, 1.02, 1.1}, frame});
    if (extra == Extra::kWallBehind) boxes.push_back({{6.0, 3.9, 0.0}, {6.1, 5.4, 2.5}, white});
    if (extra == Extra::kPillarBehind) boxes.push_back({{4.5, -0.52, 0.0}, {4.65, -0.37, 2.5}, white});
    const cv::Vec3b goal_line = extra == Extra::kFaintLine ? cv::Vec3b(48, 148, 58)
                                : extra == Extra::kPaleLine ? cv::Vec3b(144, 150, 144)
                                : extra == Extra::kDimLine ? cv::Vec3b(52, 152, 62)
                                                           : cv::Vec3b(200, 215, 200);
    const cv::Vec3b hall_floor = extra == Extra::kDimCrossbar ? cv::Vec3b(50, 50, 50) : cv::Vec3b(120, 120, 120);
    const bool goal_line_painted = extra != Extra::kNoGoalLine && extra != Extra::kRadialLine && extra != Extra::kFloorBehind;
    const double carpet_end_x = extra == Extra::kFloorBehind ? 3.12 : 4.0;
    const cv::Vec3b floor = extra == Extra::kFloorBehind ? cv::Vec3b(195, 195, 195) : hall_floor;
    const bool radial_line = extra == Extra::kRadialLine;
    bgr_ = test::RayCastScene(proj_, {640, 480}, boxes, [=](const Eigen::Vector2d& g) -> std::optional<cv::Vec3b> {
      if (g.x() < -2 || g.x() > carpet_end_x || std::abs(g.y() - 1.0) > 4.0) return floor;
      if (goal_line_painted && std::abs(g.x() - 3.0) < 0.025) return goal_line;
      if (radial_line && g.x() > 0.5 && g.x() < 3.05 && std::abs(g.y() - g.x() * (-0.3 / 3.05)) < 0.025) return cv::Vec3b(200, 215, 200);
      return std::abs(g.x() - 2.0) < 0.025 ? cv::Vec3b(200, 215, 200) : cv::Vec3b(40, 140, 50);  // goal area line
    }, extra == Extra::kDimCrossbar ? cv::Vec3b(60, 60, 60) : cv::Vec3b(150, 150, 150));
  }

  // `found_lines`: what the field-line stage would have left in the context (ego metres).
  GoalPostResult Detect(const GoalPostOptions& o, const std::vector<Segment2>& found_lines = {}) {
    FrameContext& ctx = FieldPrepared();
    ctx.field_lines_m = found_lines;
    return DetectGoalPosts(ctx, o);
  }

  // With the field-line stage's channel in the context, as the pipeline leaves it.
  GoalPostResult DetectWithLineChannel(const GoalPostOptions& o) {
    FrameContext& ctx = FieldPrepared();
    ctx.line_channel = LineChannel(ctx, FieldLineOptions{}, cv::Rect(0, 0, bgr_.cols, bgr_.rows));
    return DetectGoalPosts(ctx, o);
  }

  // A new context of the scene with the field boundary's outputs in it.
  FrameContext& FieldPrepared() {
    scene_ = std::make_unique<test::SceneFrame>(bgr_, proj_);
    PrepareField(scene_->ctx(), PipelineConfig{});
    return scene_->ctx();
  }

  Projection proj_;
  cv::Mat bgr_;
  std::unique_ptr<test::SceneFrame> scene_;
};

TEST_F(GoalPostDetectorTest, FindsBothPostsAtTheirBasesAndNothingElse) {
  const GoalPostResult r = Detect(GoalPostOptions{});
  std::string seen;
  for (const auto& p : r.posts) seen += " (" + std::to_string(p.base_m.x()) + ", " + std::to_string(p.base_m.y()) + ")";
  ASSERT_EQ(r.posts.size(), 2u) << seen;
  for (const Eigen::Vector2d& truth : {Eigen::Vector2d(3.05, -0.3), Eigen::Vector2d(3.05, 2.3)}) {
    const bool found = std::any_of(r.posts.begin(), r.posts.end(), [&](const GoalPostDetection& p) { return (p.base_m - truth).norm() < 0.3; });
    EXPECT_TRUE(found) << truth.transpose() << " not among" << seen;
  }
  // Eq. (3) with two posts a goal's width apart: close to 1.
  EXPECT_GT(r.posts[0].probability, 0.9);
  EXPECT_EQ(r.posts[0].probability, r.posts[1].probability);
}

class FloorBehindTest : public GoalPostDetectorTest {
 protected:
  FloorBehindTest() : GoalPostDetectorTest(Extra::kFloorBehind) {}
};

TEST_F(FloorBehindTest, TheHallFloorBeyondTheFieldIsNoLineAtTheBase) {
  // Posts standing on the carpet's edge with no line painted there (as a grey wall strip between
  // spectators stands on it in the rendered hall): the ring around each base reaches the light
  // floor beyond the field's boundary, brighter than the grass as a line would be. Points beyond
  // the boundary do not count, so no line is found there.
  const GoalPostResult r = Detect(GoalPostOptions{});
  EXPECT_TRUE(r.posts.empty());
  EXPECT_TRUE(std::any_of(r.rejected.begin(), r.rejected.end(), [](const GoalPostResult::Rejection& j) {
    return j.reason == "no field line at the base (a net frame?)";
  }));
  // Counting the floor as field, the bright floor passes for the line: both are posts.
  scene_->ctx().field_mask.setTo(255);
  GoalPostResult all_field = DetectGoalPosts(scene_->ctx(), GoalPostOptions{});
  EXPECT_EQ(all_field.posts.size(), 2u);
}

class GoalMouthTest : public GoalPostDetectorTest {
 protected:
  GoalMouthTest() : GoalPostDetectorTest(Extra::kMiddleBar) {}
};

TEST_F(GoalMouthTest, APostLikeBarBetweenTwoPostsIsNotAPost) {
  // By default the bar fails the crossbar rule already: the crossbar is found whole and ends over
  // the two real posts, not over the bar.
  GoalPostResult r = Detect(GoalPostOptions{});
  ASSERT_EQ(r.posts.size(), 2u);
  for (const auto& p : r.posts) EXPECT_GT(std::abs(p.base_m.y() - 1.0), 0.5) << p.base_m.transpose();
  // With no crossbar asked for (as within crossbar_distance_m), a white bar on the goal line under
  // the crossbar passes every test a post passes; between two posts a goal's width apart it can
  // only be part of the goal.
  GoalPostOptions no_crossbar;
  no_crossbar.posed_rules.crossbar_distance_m = 10.0;
  r = Detect(no_crossbar);
  ASSERT_EQ(r.posts.size(), 2u);
  for (const auto& p : r.posts) EXPECT_GT(std::abs(p.base_m.y() - 1.0), 0.5) << p.base_m.transpose();
  const bool mouth = std::any_of(r.rejected.begin(), r.rejected.end(), [](const GoalPostResult::Rejection& j) {
    return j.reason.find("mouth") != std::string::npos;
  });
  EXPECT_TRUE(mouth);
  GoalPostOptions off = no_crossbar;
  off.set_filters.goal_mouth_rule = false;
  EXPECT_EQ(Detect(off).posts.size(), 3u);
}

class ThinBarTest : public GoalPostDetectorTest {
 protected:
  ThinBarTest() : GoalPostDetectorTest(Extra::kThinBar) {}
};

TEST_F(ThinBarTest, AThinGreyBarIsNotAPost) {
  // A bar as thin and as grey as the net's back frame, standing on the goal line under the
  // crossbar: with the goal-mouth rule off and no crossbar asked for, only the bar test tells it
  // from a post.
  GoalPostOptions o;
  o.set_filters.goal_mouth_rule = false;
  o.posed_rules.crossbar_distance_m = 10.0;
  const GoalPostResult r = Detect(o);
  EXPECT_EQ(r.posts.size(), 2u);
  for (const auto& p : r.posts) EXPECT_GT(std::abs(p.base_m.y() - 1.0), 0.5) << p.base_m.transpose();
  EXPECT_TRUE(std::any_of(r.rejected.begin(), r.rejected.end(), [](const GoalPostResult::Rejection& j) {
    return j.reason == "not a bright bar as wide as a post";
  }));
  o.appearance.min_bar_fraction = 0;
  EXPECT_EQ(Detect(o).posts.size(), 3u);
}

class WallBehindTest : public GoalPostDetectorTest {
 protected:
  WallBehindTest() : GoalPostDetectorTest(Extra::kWallBehind) {}
};

TEST_F(WallBehindTest, APostWhoseUpperPartMeetsAWhiteWallIsFoundWhole) {
  // In front of the wall the post leaves no edge in the white mask or in V: Hough finds its lowest
  // quarter only, too short for its distance, and the candidate is extended up the post to its top.
  const GoalPostResult r = Detect(GoalPostOptions{});
  const Eigen::Vector2d post(3.05, 2.3);
  auto found = [&](const GoalPostResult& x) {
    return std::any_of(x.posts.begin(), x.posts.end(), [&](const GoalPostDetection& p) { return (p.base_m - post).norm() < 0.3; });
  };
  EXPECT_TRUE(found(r));
  GoalPostOptions o;
  o.posed_rules.extend_up = false;
  EXPECT_FALSE(found(Detect(o)));
}

bool RejectedFor(const GoalPostResult& r, const std::string& reason) {
  return std::any_of(r.rejected.begin(), r.rejected.end(), [&](const GoalPostResult::Rejection& j) { return j.reason == reason; });
}

class FaintLineTest : public GoalPostDetectorTest {
 protected:
  FaintLineTest() : GoalPostDetectorTest(Extra::kFaintLine) {}
};

TEST_F(FaintLineTest, AFaintGoalLineCountsWhereTheFieldLineStageFoundIt) {
  // 8 V levels over the grass: too little for the ring alone (base_line_contrast 12). (Noiseless,
  // the line-through-base test would see it at once: off here, see NoisyFaintLineTest.)
  GoalPostOptions ring;
  ring.posed_rules.line_through_min_t = 0;
  const GoalPostResult alone = Detect(ring);
  EXPECT_TRUE(alone.posts.empty());
  EXPECT_TRUE(RejectedFor(alone, "no field line at the base (a net frame?)"));
  // The goal line as the field-line stage reports it, interrupted by the posts: both found.
  const std::vector<Segment2> goal_line = {{{3.0, -2.0}, {3.0, -0.4}}, {{3.0, -0.2}, {3.0, 2.2}}, {{3.0, 2.4}, {3.0, 4.0}}};
  EXPECT_EQ(Detect(ring, goal_line).posts.size(), 2u);
  // A found line 0.4 m away (the back frames stand 0.6 m behind the goal line) does not count...
  EXPECT_TRUE(Detect(ring, {{{2.6, -2.0}, {2.6, 4.0}}}).posts.empty());
  // ...nor does a found line with the rule off.
  GoalPostOptions off = ring;
  off.posed_rules.base_on_found_line_m = 0;
  EXPECT_TRUE(Detect(off, goal_line).posts.empty());
}

class PaleLineTest : public GoalPostDetectorTest {
 protected:
  PaleLineTest() : GoalPostDetectorTest(Extra::kPaleLine) {}
};

TEST_F(PaleLineTest, AGoalLinePalerThanTheGrassCountsOnTheLineStagesChannel) {
  // 10 V levels over the grass: too little for the ring in V (base_line_contrast 12); the line
  // stage's channel adds S's drop. The line-through-base test is off (noiseless, it sees 10 levels).
  GoalPostOptions ring;
  ring.posed_rules.line_through_min_t = 0;
  const GoalPostResult in_v = Detect(ring);  // no channel in the context: V
  EXPECT_TRUE(in_v.posts.empty());
  EXPECT_TRUE(RejectedFor(in_v, "no field line at the base (a net frame?)"));
  EXPECT_EQ(DetectWithLineChannel(ring).posts.size(), 2u);
  GoalPostOptions off = ring;
  off.posed_rules.base_line_on_line_channel = false;
  EXPECT_TRUE(DetectWithLineChannel(off).posts.empty());
}

// Sensor noise as in the rendered poor light (sigma 6 levels per channel, fixed seed).
void AddNoise(cv::Mat& bgr) {
  cv::RNG rng(7);
  cv::Mat noisy(bgr.size(), CV_16SC3), noise(bgr.size(), CV_16SC3);
  rng.fill(noise, cv::RNG::NORMAL, 0, 6);
  bgr.convertTo(noisy, CV_16SC3);
  noisy += noise;
  noisy.convertTo(bgr, CV_8UC3);
}

// The post found within 0.3 m of `base` (ego), or null.
const GoalPostDetection* PostAt(const GoalPostResult& r, const Eigen::Vector2d& base) {
  const auto it = std::find_if(r.posts.begin(), r.posts.end(), [&](const GoalPostDetection& p) { return (p.base_m - base).norm() < 0.3; });
  return it == r.posts.end() ? nullptr : &*it;
}

const Eigen::Vector2d kLeftPost(3.05, -0.3);

// Only the line-through-base test may show the goal line: the ring and the found-line rule off.
GoalPostOptions LineThroughOnly() {
  GoalPostOptions o;
  o.posed_rules.base_line_contrast = 255;
  o.posed_rules.base_on_found_line_m = 0;
  return o;
}

class NoisyDimLineTest : public GoalPostDetectorTest {
 protected:
  explicit NoisyDimLineTest(Extra extra = Extra::kDimLine) : GoalPostDetectorTest(extra) { AddNoise(bgr_); }
};

TEST_F(NoisyDimLineTest, ADimGoalLineUnderNoiseShowsAlongItsLength) {
  // 12 levels over grass with noise of 6: along half a metre each side of the post it shows.
  // (The noise breaks the crossbar's white mask near the left post's top; the crossbar rule is
  // not under test here.)
  GoalPostOptions o = LineThroughOnly();
  o.posed_rules.crossbar_distance_m = 10;
  EXPECT_EQ(Detect(o).posts.size(), 2u);
  GoalPostOptions off = o;
  off.posed_rules.line_through_min_t = 0;
  EXPECT_TRUE(Detect(off).posts.empty());
}

class NoisyGrassTest : public NoisyDimLineTest {
 protected:
  NoisyGrassTest() : NoisyDimLineTest(Extra::kNoGoalLine) {}
};

TEST_F(NoisyGrassTest, NoiseAloneIsNoLineThroughTheBase) {
  const GoalPostResult r = Detect(LineThroughOnly());
  EXPECT_TRUE(r.posts.empty());
  EXPECT_TRUE(RejectedFor(r, "no field line at the base (a net frame?)"));
}

class RadialLineTest : public GoalPostDetectorTest {
 protected:
  RadialLineTest() : GoalPostDetectorTest(Extra::kRadialLine) {}
};

TEST_F(RadialLineTest, ALineRunningAwayFromTheCameraIsNotTheGoalLine) {
  // It ends at the left post's base, but in the image it continues the post downwards, as a
  // field line under a white robot's leg does.
  EXPECT_EQ(PostAt(Detect(LineThroughOnly()), kLeftPost), nullptr);
  GoalPostOptions any_direction = LineThroughOnly();
  any_direction.posed_rules.line_through_min_angle_deg = 0;
  EXPECT_NE(PostAt(Detect(any_direction), kLeftPost), nullptr);
}

class PillarBehindTest : public GoalPostDetectorTest {
 protected:
  PillarBehindTest() : GoalPostDetectorTest(Extra::kPillarBehind) {}
};

TEST_F(PillarBehindTest, APostContinuedUpByAPillarBehindIsCutAtItsTop) {
  // In the image the pillar continues the left post upwards: the candidate on the post's left
  // edge, walked on up, runs up the pillar to twice the post's height.
  GoalPostOptions no_trim;
  no_trim.posed_rules.trim_long = false;
  EXPECT_TRUE(RejectedFor(Detect(no_trim), "too long for its distance"));
  // Cut at the expected top instead, it is judged as a post, and found with its top there.
  const GoalPostResult r = Detect(GoalPostOptions{});
  EXPECT_FALSE(RejectedFor(r, "too long for its distance"));
  const auto top = proj_.EgoToPixel({kLeftPost.x(), kLeftPost.y(), 1.2});
  ASSERT_TRUE(top);
  const GoalPostDetection* left = PostAt(r, kLeftPost);
  ASSERT_NE(left, nullptr);
  EXPECT_LT((left->top_px - *top).norm(), 10.0) << left->top_px.transpose() << " vs " << top->transpose();
  EXPECT_EQ(r.posts.size(), 2u);
}

class DimCrossbarTest : public GoalPostDetectorTest {
 protected:
  DimCrossbarTest() : GoalPostDetectorTest(Extra::kDimCrossbar) {}
};

TEST_F(DimCrossbarTest, AGreyCrossbarInADarkHallIsFoundByItsLocalBrightness) {
  // The crossbar (V 110) is below the white range: the white mask has no crossbar. The near post
  // (image left) is white only up to the crossbar's underside, its candidate's top is too low for
  // a post, and only a crossbar found at its top rescues it.
  const Eigen::Vector2d post(3.05, 2.3);
  auto found = [&](const GoalPostResult& x) {
    return std::any_of(x.posts.begin(), x.posts.end(), [&](const GoalPostDetection& p) { return (p.base_m - post).norm() < 0.3; });
  };
  GoalPostOptions global_only;
  global_only.candidates.crossbar_local_contrast = 0;
  const GoalPostResult without = Detect(global_only);
  EXPECT_FALSE(found(without));
  // Against the dark hall (V 60) the crossbar is bright: found, and the post with it.
  const GoalPostResult with = Detect(GoalPostOptions{});
  EXPECT_TRUE(found(with));
  // Those segments serve as crossbars only, never as posts.
  EXPECT_EQ(with.vertical_candidates, without.vertical_candidates);
}

// EndAtGrass on hand-made grass masks: a vertical candidate from (20, 0) down to (20, 59).
TEST(EndAtGrassTest, APostEndsAboveTheFirstRunOfGrassOnItsAxis) {
  const Eigen::Vector2d top(20, 0), base(20, 59);
  cv::Mat green(60, 40, CV_8UC1, cv::Scalar(0));
  EXPECT_FALSE(EndAtGrass(green, top, base, 3, 3).has_value());  // no grass: the base stays
  // Grass across the axis on rows 30..34 (the gap between the goal line and the next line), a
  // painted line below it: the post ends on row 29.
  green.rowRange(30, 35).setTo(255);
  const auto end = EndAtGrass(green, top, base, 3, 3);
  ASSERT_TRUE(end.has_value());
  EXPECT_NEAR(end->y(), 29.0, 1e-9);
  EXPECT_NEAR(end->x(), 20.0, 1e-9);
  // A run shorter than asked for is noise.
  EXPECT_FALSE(EndAtGrass(green, top, base, 6, 3).has_value());
  // The post curves away from the straight candidate (as through the lens at the image's side):
  // rows 30..59 are grass on the axis and 2 px left of it, the post still 3 px right of it. With
  // the axis and its neighbours only, the post would end; with +-3 px it does not.
  green.setTo(0);
  green(cv::Rect(18, 30, 5, 30)).setTo(255);
  EXPECT_TRUE(EndAtGrass(green, top, base, 3, 1).has_value());
  EXPECT_FALSE(EndAtGrass(green, top, base, 3, 3).has_value());
  // Grass right under the top (within 4 px) is no post at all, not a shorter one.
  green.setTo(0);
  green.rowRange(2, 8).setTo(255);
  EXPECT_FALSE(EndAtGrass(green, top, base, 3, 3).has_value());
}

// WalkToPostBase on hand-made planes: a post 10 px wide (columns 90..99, rows 20..180, white,
// V 220, S 10) on grass (V 100, S 150), its left edge in shade over rows 130..170 (columns 88..93,
// V 40: neither white nor as bright as the post). The candidate runs down the left edge, x = 90,
// from row 20 to row 100.
class WalkToPostBaseTest : public ::testing::Test {
 protected:
  WalkToPostBaseTest() {
    white_(cv::Rect(90, 20, 10, 161)).setTo(255);
    value_(cv::Rect(90, 20, 10, 161)).setTo(220);
    saturation_(cv::Rect(90, 20, 10, 161)).setTo(10);
  }
  void Shade() {
    white_(cv::Rect(88, 130, 6, 41)).setTo(0);
    value_(cv::Rect(88, 130, 6, 41)).setTo(40);
  }
  Eigen::Vector2d Walk(std::optional<double> width_px, bool recentre = true) const {
    GoalPostOptions o;
    o.base.recentre_base = recentre;
    return WalkToPostBase(white_, value_, saturation_, {90, 100}, {90, 20}, [&](const Eigen::Vector2d&) { return width_px; }, o);
  }
  cv::Mat white_{200, 200, CV_8UC1, cv::Scalar(0)};
  cv::Mat value_{200, 200, CV_8UC1, cv::Scalar(100)};
  cv::Mat saturation_{200, 200, CV_8UC1, cv::Scalar(150)};
};

TEST_F(WalkToPostBaseTest, AnEdgeInShadeStopsTheWalkAndTheMiddleOfThePostGoesOnToItsFoot) {
  Shade();
  // Down the edge only: the walk ends above the shade.
  const Eigen::Vector2d edge = Walk(10.0, /*recentre=*/false);
  EXPECT_NEAR(edge.y(), 129.0, 1.0);
  EXPECT_NEAR(edge.x(), 90.0, 1e-9);
  // Without the post's width (no pose) there is no second walk.
  EXPECT_NEAR(Walk(std::nullopt).y(), 129.0, 1.0);
  // Down the middle of the run across the post (columns 90..99, a fifth of the way up): its foot.
  const Eigen::Vector2d middle = Walk(10.0);
  EXPECT_NEAR(middle.y(), 180.0, 1.0);
  EXPECT_NEAR(middle.x(), 94.5, 1e-9);
  // The move is at most one post's width: with a width of 2 px the walk at x = 92 still meets
  // the shade (columns 88..93 within +-1 px) and the first base stays.
  EXPECT_NEAR(Walk(2.0).y(), 129.0, 1.0);
}

TEST_F(WalkToPostBaseTest, TheFirstBaseStaysWhenTheMiddleIsNoLowerOrTheRunIsNoPost) {
  // No shade: both walks reach the foot, and the candidate's own line is kept.
  const Eigen::Vector2d whole = Walk(10.0);
  EXPECT_NEAR(whole.y(), 180.0, 1.0);
  EXPECT_NEAR(whole.x(), 90.0, 1e-9);
  // A white board behind the post (the run across 60 px, more than twice a post's width): the
  // run's middle is not the post's, and the base stays above the shade.
  Shade();
  white_(cv::Rect(40, 90, 60, 40)).setTo(255);
  EXPECT_NEAR(Walk(10.0).y(), 129.0, 1.0);
}

// The hue-homogeneity test on hand-made 7x7 windows (r = 3).
class WindowShowsColourTest : public ::testing::Test {
 protected:
  bool Colour(const cv::Mat& bgr) {
    cv::Mat hsv;
    cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
    cv::split(hsv, planes_);
    return WindowShowsColour(bgr, planes_, {3, 3}, 3, GoalPostOptions{});
  }
  std::array<cv::Mat, 3> planes_;
};

TEST_F(WindowShowsColourTest, ANoisyGreyPostInTintedDimLightIsNotColoured) {
  // A white post under poor, tinted light (S 56 in the mean colour) with per-channel sensor noise
  // (sigma 16), in 200 windows of independent noise.
  int coloured = 0, pixels_saturated = 0;
  for (int seed = 1; seed <= 200; ++seed) {
    cv::Mat noise(7, 7, CV_16SC3), bgr;
    cv::RNG rng(static_cast<uint64_t>(seed));
    rng.fill(noise, cv::RNG::NORMAL, 0, 16);
    cv::Mat grey(7, 7, CV_16SC3, cv::Scalar(100, 112, 128));
    cv::Mat(grey + noise).convertTo(bgr, CV_8UC3);
    coloured += Colour(bgr);
    // What the test of the pixels' mean saturation (before the mean colour) saw.
    pixels_saturated += cv::mean(planes_[1])[0] >= GoalPostOptions{}.appearance.hue_saturation_min;
  }
  EXPECT_GE(pixels_saturated, 60);  // the noise makes the pixels "coloured" in a third of them or more
  EXPECT_LE(coloured, 10);          // the mean colour in 5 % at most (two noisy pixels of different hue)
}

TEST_F(WindowShowsColourTest, ARobotsColouredPartIsColoured) {
  cv::Mat bgr(7, 7, CV_8UC3, cv::Scalar(200, 40, 200));  // magenta, S 204
  EXPECT_TRUE(Colour(bgr));
  // A white body with a coloured marker over 40 % of the window: more than hue_coloured_fraction.
  bgr.setTo(cv::Scalar(230, 230, 230));
  bgr(cv::Rect(0, 0, 7, 3)).setTo(cv::Scalar(40, 200, 220));  // yellow, S 209
  EXPECT_TRUE(Colour(bgr));
  // Two small markers of different hues, 2 of 49 pixels each.
  bgr.setTo(cv::Scalar(230, 230, 230));
  bgr(cv::Rect(0, 0, 2, 1)).setTo(cv::Scalar(220, 60, 40));  // blue
  bgr(cv::Rect(5, 6, 2, 1)).setTo(cv::Scalar(40, 60, 220));  // red
  EXPECT_TRUE(Colour(bgr));
  // Dark pixels' hue is noise: a dark coloured window does not count.
  bgr.setTo(cv::Scalar(50, 10, 50));
  EXPECT_FALSE(Colour(bgr));
  // And plain white is no colour.
  bgr.setTo(cv::Scalar(235, 235, 235));
  EXPECT_FALSE(Colour(bgr));
}

// DropPostsOnRobots on hand-made detections, placed in the image through the default camera
// looking ahead: a post 3 m ahead and robots standing at given ego positions.
class DropPostsOnRobotsTest : public ::testing::Test {
 protected:
  DropPostsOnRobotsTest() : proj_(Camera(DefaultWideAngleCamera()), test::HeadPose(0.3)) {}
  GoalPostDetection PostAt(const Eigen::Vector2d& base_m) const {
    GoalPostDetection p;
    p.base_m = base_m;
    p.base_px = *proj_.EgoToPixel({base_m.x(), base_m.y(), 0.0});
    p.top_px = *proj_.EgoToPixel({base_m.x(), base_m.y(), 1.2});
    p.probability = 0.5;
    return p;
  }
  // Feet 0.2 m wide on the ground, 30 px high in the image, bottom at the ground point.
  ObstacleDetection RobotAt(const Eigen::Vector2d& ego_m) const {
    ObstacleDetection r;
    r.ego_m = ego_m;
    r.foot_px = *proj_.EgoToPixel({ego_m.x(), ego_m.y(), 0.0});
    const Eigen::Vector2d l = *proj_.EgoToPixel({ego_m.x(), ego_m.y() + 0.1, 0.0});
    const Eigen::Vector2d r_px = *proj_.EgoToPixel({ego_m.x(), ego_m.y() - 0.1, 0.0});
    const double w = std::abs(r_px.x() - l.x());
    r.box_px = {r.foot_px.x() - 0.5 * w, r.foot_px.y() - 30, w, 30};
    return r;
  }
  Projection proj_;
};

TEST_F(DropPostsOnRobotsTest, APostStandingOnANearerRobotIsItsBody) {
  std::vector<GoalPostDetection> posts = {PostAt({3.0, 0.0}), PostAt({3.0, -2.6})};
  const int dropped = DropPostsOnRobots(posts, {RobotAt({2.0, 0.05})}, proj_, GoalPostOptions{});
  EXPECT_EQ(dropped, 1);
  ASSERT_EQ(posts.size(), 1u);
  EXPECT_NEAR(posts[0].base_m.y(), -2.6, 1e-12);
  EXPECT_DOUBLE_EQ(posts[0].probability, 0.75);  // eq. (3) with n = 1 now
}

TEST_F(DropPostsOnRobotsTest, TheBodyLeansWithTheLensAtTheImagesSide) {
  // A robot to the front left: through the 150 deg lens its body leans away from its feet, so a
  // "post" seen on its body at 0.6 m height is beside the feet's box, but on the body's axis.
  const ObstacleDetection robot = RobotAt({1.2, 1.2});
  const Eigen::Vector2d on_body = *proj_.EgoToPixel({1.2, 1.2, 0.6});
  GoalPostDetection p = PostAt(*proj_.PixelToGround(on_body, 20.0));
  p.base_px = on_body;
  const GoalPostOptions o;
  ASSERT_GT(p.base_m.norm(), robot.ego_m.norm());
  const bool beside_the_feet = p.base_px.x() < robot.box_px[0] - o.set_filters.on_robot_margin_px ||
                               p.base_px.x() > robot.box_px[0] + robot.box_px[2] + o.set_filters.on_robot_margin_px;
  ASSERT_TRUE(beside_the_feet) << "the scene does not lean enough to test the axis";
  std::vector<GoalPostDetection> posts = {p};
  EXPECT_EQ(DropPostsOnRobots(posts, {robot}, proj_, o), 1);
}

TEST_F(DropPostsOnRobotsTest, ARobotsArmsReachPastItsFeet) {
  // A "post" seen on the robot's arm, 0.17 m beside its body's axis at 0.5 m height: outside the
  // feet's box and margin, inside the arms' width.
  const ObstacleDetection robot = RobotAt({1.5, 0.0});
  const Eigen::Vector2d on_arm = *proj_.EgoToPixel({1.5, 0.17, 0.5});
  GoalPostDetection p = PostAt(*proj_.PixelToGround(on_arm, 20.0));
  p.base_px = on_arm;
  GoalPostOptions o;
  ASSERT_GT(p.base_m.norm(), robot.ego_m.norm());
  ASSERT_LT(on_arm.x(), robot.box_px[0] - o.set_filters.on_robot_margin_px) << "the arm point is not beside the feet";
  std::vector<GoalPostDetection> posts = {p};
  EXPECT_EQ(DropPostsOnRobots(posts, {robot}, proj_, o), 1);
  o.set_filters.robot_half_width_m = 0;  // the feet's width alone
  posts = {p};
  EXPECT_EQ(DropPostsOnRobots(posts, {robot}, proj_, o), 0);
}

TEST_F(DropPostsOnRobotsTest, APostEndingInARobotsFeetIsItsLeg) {
  // A white robot's leg found as a post: its base is where the robot stands, at the bottom of
  // the feet's box, and its distance no more than the robot's: not on "a nearer robot", yet its leg.
  const ObstacleDetection robot = RobotAt({3.0, 0.0});
  GoalPostDetection leg = PostAt({2.95, 0.0});
  leg.base_px = robot.foot_px;
  ASSERT_LT(leg.base_m.norm(), robot.ego_m.norm());
  std::vector<GoalPostDetection> posts = {leg, PostAt({3.0, -2.6})};
  EXPECT_EQ(DropPostsOnRobots(posts, {robot}, proj_, GoalPostOptions{}), 1);
  ASSERT_EQ(posts.size(), 1u);
  EXPECT_NEAR(posts[0].base_m.y(), -2.6, 1e-12);
  // A robot standing farther, its feet elsewhere in the image, leaves the post.
  posts = {PostAt({3.0, 0.0})};
  EXPECT_EQ(DropPostsOnRobots(posts, {RobotAt({4.5, 1.0})}, proj_, GoalPostOptions{}), 0);
}

TEST_F(DropPostsOnRobotsTest, RobotsBehindOrBesideThePostLeaveIt) {
  const std::vector<ObstacleDetection> robots = {
      RobotAt({4.0, 0.0}),  // in line with it but farther: behind the post
      RobotAt({2.0, 0.8}),  // nearer, but well to the side
  };
  std::vector<GoalPostDetection> posts = {PostAt({3.0, 0.0})};
  EXPECT_EQ(DropPostsOnRobots(posts, robots, proj_, GoalPostOptions{}), 0);
  EXPECT_EQ(posts.size(), 1u);
  EXPECT_DOUBLE_EQ(posts[0].probability, 0.5);  // untouched
  // Off: nothing is dropped even where a robot stands in front.
  GoalPostOptions off;
  off.set_filters.on_robot_margin_px = -1;
  EXPECT_EQ(DropPostsOnRobots(posts, {RobotAt({2.0, 0.05})}, proj_, off), 0);
}

// Without a camera pose (a foreign image): a hand-drawn frame, green field below row 150 under a
// grey hall, a white goal standing at the field's far edge (posts at x 200 and 400 from row 60 to
// 170, 9 px wide as a 0.1 m post of a 1.2 m goal is, a crossbar along the top), and a painted line
// inside the field, near-vertical in the image, running up to just above the field's edge, where a
// white board's end lies beside its top.
class NoPoseGoalTest : public ::testing::Test {
 protected:
  NoPoseGoalTest() : proj_(Camera(PinholeCamera({640, 480}, 70.0 * M_PI / 180.0)), Eigen::Isometry3d::Identity()) {
    bgr_ = cv::Mat(480, 640, CV_8UC3, cv::Scalar(150, 150, 150));
    bgr_.rowRange(150, 480).setTo(cv::Scalar(40, 140, 50));
    const cv::Scalar white(235, 235, 235);
    cv::rectangle(bgr_, cv::Rect(196, 60, 9, 111), white, cv::FILLED);  // left post
    cv::rectangle(bgr_, cv::Rect(396, 60, 9, 111), white, cv::FILLED);  // right post
    cv::rectangle(bgr_, cv::Rect(196, 60, 209, 7), white, cv::FILLED);  // crossbar
    cv::line(bgr_, {300, 470}, {304, 141}, white, 5);                    // the painted line
    cv::rectangle(bgr_, cv::Rect(312, 138, 60, 5), white, cv::FILLED);   // a board's edge beside its top
  }

  GoalPostResult Detect(const GoalPostOptions& o) {
    PipelineConfig config;
    config.goal_posts = o;
    test::SceneFrame scene(bgr_, proj_, config, test::WithoutPose{});
    return DetectGoalPosts(scene.ctx(), o);
  }

  static bool PostAt(const GoalPostResult& r, double x) {
    return std::any_of(r.posts.begin(), r.posts.end(), [x](const GoalPostDetection& p) { return std::abs(p.base_px.x() - x) < 8; });
  }

  Projection proj_;
  cv::Mat bgr_;
};

TEST_F(NoPoseGoalTest, APaintedLineMostlyInsideTheFieldIsNoPost) {
  const GoalPostResult r = Detect(GoalPostOptions{});
  EXPECT_TRUE(PostAt(r, 200));
  EXPECT_TRUE(PostAt(r, 400));
  EXPECT_FALSE(PostAt(r, 301));
  EXPECT_TRUE(std::any_of(r.rejected.begin(), r.rejected.end(),
                          [](const GoalPostResult::Rejection& j) { return j.reason == "mostly inside the field (a painted line?)"; }));
  // Without the rule, and without the bright-bar test (the line is 5 px wide; a post 330 px long
  // would be 27 px), the line passes every other image-space test. (Its "crossbar" is the board's
  // end; the locally bright crossbar search would merge the board with the hall's bright rim along
  // the field's edge beside it, a crossbar ending elsewhere, so it is off here too; that "crossbar"
  // is no bar and the line has no partner, so crossbar_bar_or_partner is off as well.)
  GoalPostOptions off;
  off.image_rules.no_pose_min_above_field = 0;
  off.image_rules.no_pose_bar_test = false;
  off.image_rules.no_pose_crossbar_bar = false;
  off.image_rules.no_pose_require_partner = false;
  off.candidates.crossbar_local_contrast = 0;
  EXPECT_TRUE(PostAt(Detect(off), 301));
}

// A white board standing along the field's far edge (rows 60-150, from x 480 to the image's right
// edge), its top edge a horizontal segment: its left end is a vertical white edge that rises above
// the field with a "crossbar" at its top, but it is bright on one side only, no post-wide bar.
TEST_F(NoPoseGoalTest, ABoardsEdgeIsNoBrightBarAsWideAsAPost) {
  cv::rectangle(bgr_, cv::Rect(480, 60, 160, 90), cv::Scalar(235, 235, 235), cv::FILLED);
  const GoalPostResult r = Detect(GoalPostOptions{});
  EXPECT_TRUE(PostAt(r, 200));
  EXPECT_TRUE(PostAt(r, 400));
  EXPECT_FALSE(PostAt(r, 480));
  EXPECT_TRUE(std::any_of(r.rejected.begin(), r.rejected.end(), [](const GoalPostResult::Rejection& j) {
    return j.reason == "not a bright bar as wide as a post" && std::abs(j.bottom_px.x() - 480) < 8;
  }));
  // Without the rule the board's edge passes every other image-space test.
  GoalPostOptions off;
  off.image_rules.no_pose_bar_test = false;
  EXPECT_TRUE(PostAt(Detect(off), 480));
}

// The same goal in a dimmer hall (V 90) with a grey crossbar (V 130, below the white range):
// against the hall it is locally bright, and without a pose the rows down to the field's far edge
// are searched for such crossbars, so the posts have theirs.
TEST_F(NoPoseGoalTest, AGreyCrossbarIsFoundByItsLocalBrightness) {
  bgr_.rowRange(0, 150).setTo(cv::Scalar(90, 90, 90));
  const cv::Scalar white(235, 235, 235);
  cv::rectangle(bgr_, cv::Rect(196, 60, 9, 111), white, cv::FILLED);
  cv::rectangle(bgr_, cv::Rect(396, 60, 9, 111), white, cv::FILLED);
  cv::rectangle(bgr_, cv::Rect(205, 60, 191, 7), cv::Scalar(130, 130, 130), cv::FILLED);
  const GoalPostResult r = Detect(GoalPostOptions{});
  EXPECT_TRUE(PostAt(r, 200));
  EXPECT_TRUE(PostAt(r, 400));
  GoalPostOptions off;
  off.candidates.crossbar_local_contrast = 0;
  const GoalPostResult r_off = Detect(off);
  EXPECT_FALSE(PostAt(r_off, 200));
  EXPECT_FALSE(PostAt(r_off, 400));
  EXPECT_TRUE(std::any_of(r_off.rejected.begin(), r_off.rejected.end(),
                          [](const GoalPostResult::Rejection& j) { return j.reason == "no crossbar near the top"; }));
}

// A shorter white bar between the two posts (the net's pole behind the goal line) is inside the
// goal: the no-pose goal mouth rule drops it.
TEST_F(NoPoseGoalTest, AShorterBarBetweenTwoPartnersIsInsideTheGoal) {
  cv::rectangle(bgr_, cv::Rect(248, 95, 5, 55), cv::Scalar(235, 235, 235), cv::FILLED);  // rows 95..149, on the field's edge
  cv::rectangle(bgr_, cv::Rect(248, 95, 50, 5), cv::Scalar(235, 235, 235), cv::FILLED);  // its own "crossbar"
  GoalPostOptions off;
  off.image_rules.no_pose_goal_mouth_rule = false;
  const GoalPostResult r_off = Detect(off);
  ASSERT_TRUE(PostAt(r_off, 250)) << "the pole must pass the chain for the test to mean anything";
  const GoalPostResult r = Detect(GoalPostOptions{});
  EXPECT_TRUE(PostAt(r, 200));
  EXPECT_TRUE(PostAt(r, 400));
  EXPECT_FALSE(PostAt(r, 250));
  EXPECT_TRUE(std::any_of(r.rejected.begin(), r.rejected.end(), [](const GoalPostResult::Rejection& j) {
    return j.reason == "inside a goal's mouth (net, back frame or beyond)";
  }));
}

// The walk down a post reads the pixel a step rounds to. A post that runs to the image's last row
// once stepped to y = rows - 0.4, which rounds to the row below the image (AddressSanitizer found
// the read past the buffer). Here the image is the top of a larger one whose next row is white, so
// a read below the image would extend the post there; the base must be a pixel of the image.
TEST(GoalPostBaseTest, TheWalkDownNeverLeavesTheImage) {
  cv::Mat parent(60, 40, CV_8UC1, cv::Scalar(0));
  parent.row(50).setTo(255);  // just below the image
  cv::Mat white = parent.rowRange(0, 50);
  white.col(20).setTo(255);
  const cv::Mat value(50, 40, CV_8UC1, cv::Scalar(200)), saturation(50, 40, CV_8UC1, cv::Scalar(250));
  for (const double y : {48.6, 48.5, 49.0, 49.4}) {
    const Eigen::Vector2d base = goal_posts::ExtendDown(white, value, saturation, {20.0, y}, {20.0, 10.0}, 3, 60);
    EXPECT_LT(cvRound(base.y()), white.rows) << "from y = " << y << ": " << base.transpose();
    EXPECT_GE(base.y(), y - 1e-9) << "the walk only goes down";
  }
}

}  // namespace
}  // namespace sv::vision
