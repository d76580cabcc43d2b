#include "vision/detectors/field_line_detector.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "vision/camera/camera.h"
#include "vision/geometry/kinematics.h"
#include "vision/pipeline/hsv_range.h"

namespace sv::vision {
namespace {

// A hand-made frame without a pose: grass of the given HSV everywhere (the whole image is the
// field), with Gaussian noise of sigma_v on V and sigma_s on S, and bands painted by `paint`.
struct SyntheticField {
  cv::Mat hsv = cv::Mat(480, 640, CV_8UC3);
  Frame frame;
  Camera camera{DefaultWideAngleCamera()};
  Projection projection{camera, Eigen::Isometry3d::Identity()};
  std::unique_ptr<FrameContext> ctx;

  SyntheticField(int s, int v, double sigma_s, double sigma_v, uint64_t seed = 7) {
    hsv.setTo(cv::Scalar(60, s, v));
    cv::RNG rng(seed);
    cv::Mat noise_s(hsv.size(), CV_32F), noise_v(hsv.size(), CV_32F);
    rng.fill(noise_s, cv::RNG::NORMAL, 0, sigma_s);
    rng.fill(noise_v, cv::RNG::NORMAL, 0, sigma_v);
    noise_s_ = noise_s;
    noise_v_ = noise_v;
  }
  // A straight band from a to b, `width` px wide, of the given S and V (before the noise).
  void Paint(cv::Point a, cv::Point b, int width, int s, int v) { cv::line(hsv, a, b, cv::Scalar(60, s, v), width); }
  // Adds the noise, converts, and fills the context as the pipeline's colour and field stages do.
  const FrameContext& Context() {
    std::vector<cv::Mat> planes;
    cv::split(hsv, planes);
    for (int c : {1, 2}) {
      cv::Mat f;
      planes[static_cast<size_t>(c)].convertTo(f, CV_32F);
      f += (c == 1 ? noise_s_ : noise_v_);
      f.convertTo(planes[static_cast<size_t>(c)], CV_8U);
    }
    cv::Mat noisy;
    cv::merge(planes, noisy);
    cv::cvtColor(noisy, frame.bgr, cv::COLOR_HSV2BGR);
    frame.has_pose = false;
    ctx = std::make_unique<FrameContext>(frame, projection);
    cv::cvtColor(frame.bgr, ctx->hsv, cv::COLOR_BGR2HSV);
    cv::split(ctx->hsv, ctx->planes);
    InRange(ctx->planes, HsvRange{30, 90, 150, 255, 25, 255}, ctx->green_mask);
    InRange(ctx->planes, HsvRange{0, 179, 0, 70, 150, 255}, ctx->white_mask);
    ctx->field_mask = cv::Mat(hsv.size(), CV_8U, cv::Scalar(255));
    ctx->grass_median_s = 220;
    ctx->grass_median_v = 120;
    return *ctx;
  }

 private:
  cv::Mat noise_s_, noise_v_;
};

double LongestPx(const std::vector<LineDetection>& lines) {
  double longest = 0;
  for (const LineDetection& l : lines) longest = std::max(longest, (l.b_px - l.a_px).norm());
  return longest;
}

// The Bit-Bots frame's lines: V only 15 above the grass's, S far below it. Canny on V alone misses
// them; the saturation-weighted channel sees them.
TEST(FieldLineDetectorTest, FaintPaleLineIsFoundThroughTheSaturation) {
  SyntheticField f(220, 120, 2.0, 2.0);
  f.Paint({100, 400}, {540, 300}, 6, 110, 135);
  const FrameContext& ctx = f.Context();
  FieldLineOptions paper;
  paper.saturation_weight = 0;
  paper.white_saturation_drop = 0;
  EXPECT_LT(LongestPx(DetectFieldLines(ctx, paper).Reported(paper)), 100);
  const FieldLineOptions o;  // defaults
  const FieldLineResult r = DetectFieldLines(ctx, o);
  EXPECT_TRUE(r.image_space);
  EXPECT_GT(LongestPx(r.Reported(o)), 300);
}

// Grass whose saturation is far noisier than its brightness (real turf): S's weight falls so that
// the channel's texture stays near V's own.
TEST(FieldLineDetectorTest, SaturationWeightFallsWithTheGrassSaturationNoise) {
  SyntheticField f(200, 120, 12.0, 2.0);
  const FrameContext& ctx = f.Context();
  const cv::Rect all(0, 0, 640, 480);
  FieldLineOptions o;
  o.saturation_weight = 2.0;
  const double g_v = MedianFieldGradient(ctx.planes[2], ctx.field_mask, all);
  const double g_w = MedianFieldGradient(LineChannel(ctx, o, all), ctx.field_mask, all);
  const double g_s = MedianFieldGradient(ctx.planes[1], ctx.field_mask, all);
  ASSERT_GT(g_s, 4 * g_v);
  // Unscaled, W's noise would be ~sqrt(1 + 4 * 36) = 12x V's; scaled, at most sqrt(1 + 4) of it.
  EXPECT_LT(g_w, 2.5 * g_v);
  EXPECT_GT(g_w, 1.1 * g_v);  // but S still counts
  // With weight 0 the channel is V itself.
  o.saturation_weight = 0;
  EXPECT_EQ(LineChannel(ctx, o, all).data, ctx.planes[2].data);
}

// A bright band of grass that is as saturated as the grass beside it is not paint.
TEST(FieldLineDetectorTest, BrightButSaturatedBandIsNotALine) {
  SyntheticField f(220, 110, 1.0, 1.0);
  f.Paint({100, 400}, {540, 300}, 6, 220, 170);
  const FrameContext& ctx = f.Context();
  FieldLineOptions o;
  o.saturation_weight = 0;
  EXPECT_TRUE(DetectFieldLines(ctx, o).Reported(o).empty());
  o.white_saturation_drop = 0;
  EXPECT_GT(LongestPx(DetectFieldLines(ctx, o).Reported(o)), 300);
}

// Without a pose the normals have a length in pixels; a line wider than them near the bottom of
// the image still gets green ends (the normals grow past its white run).
TEST(FieldLineDetectorTest, WideLineNearTheBottomIsFoundWithoutAPose) {
  SyntheticField f(220, 110, 1.0, 1.0);
  f.Paint({40, 440}, {600, 440}, 24, 30, 220);
  const FrameContext& ctx = f.Context();
  const FieldLineOptions o;
  ASSERT_LT(2 * o.image_normal_half_px, 24);
  const FieldLineResult all = DetectFieldLines(ctx, o);
  const auto lines = all.Reported(o);
  ASSERT_FALSE(lines.empty());
  EXPECT_GT(LongestPx(lines), 250);
  // The image-space probability is eq. (1)'s check terms alone: V_G / V_Gm times V_E / V_Em.
  for (const LineDetection& l : lines) {
    EXPECT_GT(l.probability, 0.0);
    EXPECT_LE(l.probability, 1.0);
    EXPECT_EQ(l.a_m, Eigen::Vector2d::Zero());
  }
}

TEST(FieldLineDetectorTest, ImageSpaceProbabilityIsTheProductOfTheCheckShares) {
  SyntheticField f(220, 110, 1.0, 1.0);
  f.Paint({100, 300}, {540, 300}, 6, 30, 220);
  const FrameContext& ctx = f.Context();
  const FieldLineOptions o;
  const FieldLineResult r = DetectFieldLines(ctx, o);
  ASSERT_EQ(r.lines.size(), 1u);
  // One merged line: its counts are the length-weighted means of its segments' counts.
  double w = 0, vg = 0, ve = 0;
  for (const LineCandidate& c : r.accepted) {
    const double len = (c.b_px - c.a_px).norm();
    w += len;
    vg += len * c.v_g;
    ve += len * c.v_e;
  }
  const double m = 2.0 * o.check_points;
  EXPECT_NEAR(r.lines[0].probability, std::min(1.0, vg / w / m) * std::min(1.0, ve / w / m), 1e-9);
}

}  // namespace
}  // namespace sv::vision
