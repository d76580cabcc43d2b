#include "vision/detectors/field_line_detector.h"

#include <array>
#include <cmath>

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

// The sampled median gradient (every second row and column) is the median of every field pixel's
// gradient to within a bin of 2, on grass of several textures, in a part of the image too.
TEST(FieldLineDetectorTest, SampledMedianGradientIsTheFullMedian) {
  for (const double sigma : {1.0, 4.0, 12.0}) {
    SyntheticField f(200, 120, sigma, sigma);
    const FrameContext& ctx = f.Context();
    for (const cv::Rect roi : {cv::Rect(0, 0, 640, 480), cv::Rect(101, 37, 300, 211)}) {
      for (const int plane : {1, 2}) {
        cv::Mat gx, gy, magnitude;
        cv::Sobel(ctx.planes[plane](roi), gx, CV_32F, 1, 0, 3);
        cv::Sobel(ctx.planes[plane](roi), gy, CV_32F, 0, 1, 3);
        cv::magnitude(gx, gy, magnitude);
        std::vector<float> values;
        for (int v = 0; v < roi.height; ++v)
          for (int u = 0; u < roi.width; ++u)
            if (ctx.field_mask(roi).at<uint8_t>(v, u) != 0) values.push_back(magnitude.at<float>(v, u));
        ASSERT_GT(values.size(), 1000u);
        std::nth_element(values.begin(), values.begin() + static_cast<long>(values.size() / 2), values.end());
        const double full = values[values.size() / 2];
        EXPECT_NEAR(MedianFieldGradient(ctx.planes[plane], ctx.field_mask, roi), full, 2.0)
            << "sigma " << sigma << ", plane " << plane << ", roi " << roi;
      }
    }
  }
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

// The checks of one segment along a white band (the value channel and Canny's edges as
// DetectFieldLines makes them with saturation_weight 0), and what each vote sees.
struct BandChecks {
  SyntheticField field{220, 110, 1.0, 1.0};
  FieldLineOptions options;
  cv::Mat value, edges;
  const Eigen::Vector2d a{120, 300}, b{520, 300};
  BandChecks() {
    field.Paint({100, 300}, {540, 300}, 6, 30, 220);
    const FrameContext& ctx = field.Context();
    options.saturation_weight = 0;
    cv::GaussianBlur(ctx.planes[2], value, cv::Size(options.blur_px, options.blur_px), 0);
    cv::Canny(value, edges, options.canny_low, options.canny_high, 3, true);
  }
  bool Check(LineCandidate& c) const { return CheckLineSegment(*field.ctx, value, edges, options, a, b, c); }
};

// All three votes succeed at every one of the ten points on a clean painted line.
TEST(FieldLineChecksTest, APaintedLineWinsEveryVote) {
  BandChecks band;
  LineCandidate c;
  EXPECT_TRUE(band.Check(c));
  EXPECT_EQ(c.v_w, 10);
  EXPECT_EQ(c.v_g, 20);
  EXPECT_EQ(c.v_e, 20);
}

// Nothing brighter than the normals' ends and nothing in the white class: V_W = 0 rejects a
// segment whose green and edge votes pass. (With a flat channel the brightest pixel is each
// normal's first, so both edges count on its + side only: V_E = 10, at the threshold.)
TEST(FieldLineChecksTest, TheWhiteVoteAloneRejects) {
  BandChecks band;
  band.value.setTo(110);
  band.field.ctx->white_mask.setTo(0);
  LineCandidate c;
  EXPECT_FALSE(band.Check(c));
  EXPECT_EQ(c.v_w, 0);
  EXPECT_EQ(c.v_g, 20);
  EXPECT_EQ(c.v_e, 10);
  ASSERT_GE(c.v_e, band.options.min_v_e);
  band.options.min_v_w = 0;
  EXPECT_TRUE(band.Check(c));
}

// No green at the normals' ends: V_G = 0 rejects.
TEST(FieldLineChecksTest, TheGreenVoteAloneRejects) {
  BandChecks band;
  band.field.ctx->green_mask.setTo(0);
  LineCandidate c;
  EXPECT_FALSE(band.Check(c));
  EXPECT_EQ(c.v_g, 0);
  EXPECT_GE(c.v_w, band.options.min_v_w);
  EXPECT_GE(c.v_e, band.options.min_v_e);
  band.options.min_v_g = 0;
  EXPECT_TRUE(band.Check(c));
}

// No edge under the normals: V_E = 0 rejects. An edge on one side of the brightest pixel only
// counts once per point (a pair is two): with the band's lower edge gone, V_E is 10.
TEST(FieldLineChecksTest, TheEdgeVoteAloneRejectsAndAPairCountsTwo) {
  BandChecks band;
  cv::Mat all_edges = band.edges.clone();
  band.edges.setTo(0);
  LineCandidate c;
  EXPECT_FALSE(band.Check(c));
  EXPECT_EQ(c.v_e, 0);
  EXPECT_EQ(c.v_w, 10);
  EXPECT_EQ(c.v_g, 20);
  band.options.min_v_e = 0;
  EXPECT_TRUE(band.Check(c));
  // Only the edges above the band's centre row (its upper border).
  band.edges = all_edges.clone();
  band.edges.rowRange(300, band.edges.rows).setTo(0);
  band.Check(c);
  EXPECT_EQ(c.v_e, 10);
}

// A posed frame: the default robot's camera pitched 0.5 rad down over flat grass (the whole
// image is the field), with white lines painted where ground segments project.
struct PosedField {
  Camera camera{DefaultWideAngleCamera()};
  Frame frame;
  Projection projection;
  cv::Mat hsv = cv::Mat(480, 640, CV_8UC3, cv::Scalar(60, 220, 110));
  std::unique_ptr<FrameContext> ctx;

  PosedField() : projection(camera, EgoFromCamera(RobotDescription{}, PitchedHead())) {
    frame.has_pose = true;
    frame.ego_from_camera = projection.ego_from_camera();
  }
  static KinematicState PitchedHead() {
    KinematicState s;
    s.head_pitch_rad = 0.5;
    return s;
  }
  // The image of the ground polyline through `points_m` (each edge sampled every cm).
  std::vector<cv::Point> ImageOf(const std::vector<Eigen::Vector2d>& points_m) const {
    std::vector<cv::Point> out;
    for (size_t i = 0; i + 1 < points_m.size(); ++i) {
      const int n = static_cast<int>(std::ceil((points_m[i + 1] - points_m[i]).norm() / 0.01));
      for (int k = 0; k <= n; ++k) {
        const Eigen::Vector2d g = points_m[i] + (points_m[i + 1] - points_m[i]) * (static_cast<double>(k) / n);
        const auto p = projection.EgoToPixel({g.x(), g.y(), 0.0});
        if (p) out.emplace_back(cvRound(p->x()), cvRound(p->y()));
      }
    }
    return out;
  }
  void PaintLine(const Eigen::Vector2d& a_m, const Eigen::Vector2d& b_m, int width_px) {
    cv::polylines(hsv, ImageOf({a_m, b_m}), false, cv::Scalar(60, 30, 220), width_px);
  }
  const FrameContext& Context() {
    cv::cvtColor(hsv, frame.bgr, cv::COLOR_HSV2BGR);
    ctx = std::make_unique<FrameContext>(frame, projection);
    cv::cvtColor(frame.bgr, ctx->hsv, cv::COLOR_BGR2HSV);
    cv::split(ctx->hsv, ctx->planes);
    InRange(ctx->planes, HsvRange{30, 90, 150, 255, 25, 255}, ctx->green_mask);
    InRange(ctx->planes, HsvRange{0, 179, 0, 70, 150, 255}, ctx->white_mask);
    ctx->field_mask = cv::Mat(hsv.size(), CV_8U, cv::Scalar(255));
    ctx->grass_median_s = 220;
    ctx->grass_median_v = 110;
    return *ctx;
  }
};

// Eq. (1) by hand from a line's own length and (rounded) counts: V_G/20 * V_E/20 * (L-1)/3 for
// 1 < L < 3, V_G/20 for L >= 3.
double EquationOne(const LineDetection& l) {
  const double g = l.v_g / 20.0, e = l.v_e / 20.0, length = l.length_m();
  return length >= 3.0 ? g : g * e * (length - 1.0) / 3.0;
}

// Three posed lines: 2 m at x = 1.2 m (eq. 1's short case), 4 m at x = 2 m with the grass beyond
// its left half taken out of the green class (V_G well below V_E), 4 m at x = 3 m (full counts).
TEST(FieldLineDetectorTest, PosedLinesGetEquationOneOfTheirLengthAndCounts) {
  PosedField f;
  f.PaintLine({1.2, -1.0}, {1.2, 1.0}, 5);
  f.PaintLine({2.0, -2.0}, {2.0, 2.0}, 5);
  f.PaintLine({3.0, -2.0}, {3.0, 2.0}, 5);
  f.Context();
  std::vector<std::vector<cv::Point>> not_green = {f.ImageOf({{2.03, 0.0}, {2.4, 0.0}, {2.4, 2.2}, {2.03, 2.2}, {2.03, 0.0}})};
  cv::fillPoly(f.ctx->green_mask, not_green, cv::Scalar(0));
  FieldLineOptions o;
  o.min_v_g = 0;  // keep the segments whose far ends lost their green
  const FieldLineResult r = DetectFieldLines(*f.ctx, o);
  ASSERT_FALSE(r.image_space);
  const LineDetection* at[3] = {nullptr, nullptr, nullptr};
  const std::vector<LineDetection> reported = r.Reported(o);  // `at` points into it
  for (const LineDetection& l : reported) {
    const double x = 0.5 * (l.a_m.x() + l.b_m.x());
    for (int k = 0; k < 3; ++k)
      if (std::abs(x - std::array{1.2, 2.0, 3.0}[static_cast<size_t>(k)]) < 0.1) {
        EXPECT_EQ(at[k], nullptr) << "two lines at x = " << x;
        at[k] = &l;
      }
  }
  for (const LineDetection* l : at) ASSERT_NE(l, nullptr);
  EXPECT_GT(at[0]->length_m(), 1.5);
  EXPECT_LT(at[0]->length_m(), 2.5);
  EXPECT_GE(at[1]->length_m(), 3.0);
  EXPECT_GE(at[2]->length_m(), 3.0);
  // The counts that make the case tell V_G from V_E (x = 2 m) and one line from another.
  ASSERT_LE(at[1]->v_g + 3, at[1]->v_e);
  ASSERT_GE(at[2]->v_g, at[1]->v_g + 2);
  // A line's counts are the means over its segments, rounded: half a count (0.025) of slack in V_G
  // and in V_E, so at most 0.025 for L >= 3 and 0.05 (L-1)/3 below.
  for (const LineDetection* l : at) {
    const double slack = l->length_m() >= 3.0 ? 0.025 : 0.05 * (l->length_m() - 1.0) / 3.0;
    EXPECT_NEAR(l->probability, EquationOne(*l), slack + 1e-9) << l->a_m.transpose();
  }
}

}  // namespace
}  // namespace sv::vision
