// Variety (vision/synth/variety.h): `none` renders the recording the renderer rendered before variety
// existed (hashes of one made then), `some` and `wide` are deterministic from the seed, vary what
// docs/formats.md lists within its ranges across segments and recordings, and keep the truth right
// (painted width = the truth's line width, truth lines on paint, dark robots dark with their feet).
#include "vision/synth/variety.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <set>
#include <sstream>

#include "tests/support/synth_view.h"
#include "tests/support/test_paths.h"
#include "vision/camera/camera.h"
#include "vision/io/recording.h"
#include "vision/synth/synth_recording.h"
#include "vision/synth/synth_sequence.h"

namespace sv {
namespace {

namespace fs = std::filesystem;
using vision::Variety;

uint64_t Fnv(const void* data, size_t n, uint64_t h = 1469598103934665603ULL) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ULL;
  return h;
}

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// FNV-1a of an image's pixel bytes, row by row.
uint64_t PixelHash(const fs::path& png) {
  const cv::Mat m = cv::imread(png.string(), cv::IMREAD_UNCHANGED);
  EXPECT_FALSE(m.empty()) << png;
  uint64_t h = 1469598103934665603ULL;
  for (int r = 0; r < m.rows; ++r) h = Fnv(m.ptr(r), m.cols * m.elemSize(), h);
  return h;
}

TEST(VarietyTest, NoneRendersTheRecordingMadeBeforeVarietyExisted) {
  // `soccer-vision-cli synth --frames 3 --seed 11` before variety existed: FNV-1a 64 of the decoded
  // pixels of each frame and field mask, and of the text files.
  constexpr uint64_t kFrames[3] = {0xa19a25954500220cULL, 0xdd1bac066f2f2ec9ULL, 0x231460103b4ac1bbULL};
  constexpr uint64_t kMasks[3] = {0xb27adbd3875d2c8bULL, 0xd89125b9fbf92032ULL, 0xfe2f51409d48fc09ULL};
  constexpr uint64_t kTruth = 0x38c60a6aa6492ebbULL, kMetadata = 0x01733aa7c21158fcULL,
                     kHeader = 0xa76abc03f3be6a1dULL;
  test::ScratchDir dir;
  vision::SynthOptions o;
  o.out = dir / "none";
  o.frames = 3;
  o.seed = 11;
  o.variety = Variety::kNone;
  o.lens_from_variety = true;  // ignored with none
  ASSERT_TRUE(vision::WriteSynthRecording(o).ok());
  for (int i = 0; i < 3; ++i) {
    const std::string stem = "00000" + std::to_string(i) + ".png";
    EXPECT_EQ(PixelHash(o.out / "frames" / stem), kFrames[i]) << "frame " << i;
    EXPECT_EQ(PixelHash(o.out / "labels" / "field" / stem), kMasks[i]) << "mask " << i;
  }
  auto text = [&](const char* name) {
    const std::string s = Slurp(o.out / name);
    return Fnv(s.data(), s.size());
  };
  EXPECT_EQ(text("ground_truth.jsonl"), kTruth);
  EXPECT_EQ(text("metadata.jsonl"), kMetadata);
  EXPECT_EQ(text("recording.json"), kHeader);
  const auto rec = vision::ReadRecording(o.out);
  ASSERT_TRUE(rec.ok());
  EXPECT_FALSE(rec->header.variety.has_value());
  EXPECT_FALSE(rec->header.lens.has_value());
}

vision::SynthSequenceOptions Sequence(Variety v, uint64_t seed, int64_t frames) {
  vision::SynthSequenceOptions o;
  o.frames = frames;
  o.seed = seed;
  o.variety = v;
  o.motion_blur = true;
  return o;
}

// What a frame shows, as numbers (to compare frames for equality).
std::vector<double> Digest(const vision::SynthFrameSpec& s) {
  const vision::Illumination& il = s.illumination;
  std::vector<double> d = {il.exposure,       il.white_balance[0],    il.white_balance[2], il.directional,
                           il.to_light.x(),   il.to_light.z(),        il.motion_blur_px,   s.kinematics.torso_height_m,
                           s.kinematics.head_pitch_rad, s.carpet.line_width_m, s.carpet.paint_mix,
                           s.carpet.grass_hue_shift_deg, static_cast<double>(s.scene->primitives.size()),
                           s.scene->field.line_width_m};
  for (const vision::Primitive& p : s.scene->primitives) {
    d.push_back(p.material.albedo[0]);
    d.push_back(p.half_size.z());
  }
  return d;
}

TEST(VarietyTest, NoneKeepsOneCarpetAndTheGivenField) {
  vision::SynthSequence seq(Sequence(Variety::kNone, 4, 80));
  for (int64_t i = 0; i < 80; i += 7) {
    const vision::SynthFrameSpec s = seq.Frame(i);
    EXPECT_EQ(s.carpet_block, 0);
    EXPECT_EQ(s.scene->field.line_width_m, vision::FieldDimensions{}.line_width_m);
    EXPECT_GE(s.illumination.motion_blur_px, 2.5f);
    EXPECT_LE(s.illumination.motion_blur_px, 7.0f);
  }
}

TEST(VarietyTest, SomeAndWideAreDeterministicFromTheSeedAndFramesIndependent) {
  for (const Variety v : {Variety::kSome, Variety::kWide}) {
    vision::SynthSequence a(Sequence(v, 21, 120)), b(Sequence(v, 21, 120)), c(Sequence(v, 22, 120));
    for (const int64_t i : {0, 15, 47, 119}) EXPECT_EQ(Digest(a.Frame(i)), Digest(b.Frame(i))) << ToString(v) << i;
    // Frame 95 alone (a fresh sequence) equals frame 95 after the others.
    vision::SynthSequence alone(Sequence(v, 21, 120));
    EXPECT_EQ(Digest(alone.Frame(95)), Digest(a.Frame(95)));
    int differing = 0;
    for (const int64_t i : {0, 15, 47, 119}) differing += Digest(a.Frame(i)) != Digest(c.Frame(i));
    EXPECT_EQ(differing, 4) << "another seed, other looks";
  }
}

TEST(VarietyTest, LooksSpanTheirRangesAndSomeIsNarrowerThanWide) {
  struct Range {
    double lo = 1e9, hi = -1e9;
    void Add(double x) {
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
  };
  std::map<std::string, Range> wide, some;
  int along_y = 0, no_stripes = 0, low_sun = 0;
  const int n = 400;
  for (int k = 0; k < n; ++k) {
    for (const Variety v : {Variety::kSome, Variety::kWide}) {
      auto& r = v == Variety::kWide ? wide : some;
      const vision::CarpetLook c = vision::DrawCarpetLook(v, 1000 + k % 7, k, vision::FieldDimensions{});
      r["line_width"].Add(c.line_width_m);
      r["paint_mix"].Add(c.paint_mix);
      r["wear"].Add(c.paint_wear);
      r["noise"].Add(c.fine_noise);
      r["stripe_width"].Add(c.stripe_width_m);
      r["hue"].Add(c.grass_hue_shift_deg);
      r["saturation"].Add(c.grass_saturation);
      r["value"].Add(c.grass_value);
      const vision::SegmentLook s = vision::DrawSegmentLook(v, 2000 + k % 5, k);
      r["exposure"].Add(s.light.exposure_scale);
      r["temperature"].Add(s.light.temperature);
      r["directional"].Add(s.light.directional_scale);
      r["torso"].Add(s.torso_height_offset_m);
      if (v == Variety::kWide) {
        along_y += c.stripes_along_y;
        no_stripes += c.stripe_contrast == 0.0;
        low_sun += s.light.low_sun;
      }
    }
  }
  auto spans = [&](const std::string& name, double lo, double hi) {
    const Range& r = wide.at(name);
    EXPECT_GE(r.lo, lo) << name;
    EXPECT_LE(r.hi, hi) << name;
    EXPECT_LT(r.lo, lo + 0.05 * (hi - lo)) << name << " reaches its lower end";
    EXPECT_GT(r.hi, hi - 0.05 * (hi - lo)) << name << " reaches its upper end";
    EXPECT_GT(some.at(name).lo, r.lo) << name << ": some is narrower";
    EXPECT_LT(some.at(name).hi, r.hi) << name << ": some is narrower";
  };
  spans("line_width", 0.03, 0.08);
  spans("paint_mix", 0.12, 0.55);
  spans("noise", 0.03, 0.3);
  spans("stripe_width", 0.3, 1.5);
  spans("hue", -20, 20);
  spans("saturation", 0.55, 1.2);
  spans("value", 0.65, 1.35);
  spans("exposure", 0.3, 1.4);
  spans("temperature", -1, 1);
  spans("directional", 0.5, 2.0);
  spans("torso", -0.10, 0.06);
  EXPECT_LE(wide.at("wear").hi, 0.7);
  EXPECT_GT(wide.at("wear").hi, 0.65);
  EXPECT_LE(some.at("wear").hi, 0.3);
  EXPECT_NEAR(along_y / double(n), 0.4, 0.08);
  EXPECT_NEAR(no_stripes / double(n), 0.2, 0.06);
  EXPECT_NEAR(low_sun / double(n), 0.6, 0.08);
  // None: the renderer's one look.
  const vision::CarpetLook none = vision::DrawCarpetLook(Variety::kNone, 5, 3, vision::FieldDimensions{});
  EXPECT_EQ(none.paint_mix, vision::FieldRaster::Options{}.paint_mix);
  EXPECT_EQ(none.stripe_width_m, vision::FieldRaster::Options{}.stripe_width_m);
  EXPECT_FALSE(vision::DrawSegmentLook(Variety::kNone, 5, 3).scene.enabled);
}

TEST(VarietyTest, AWideRecordingVariesAcrossSegmentsAndBlocks) {
  const int64_t frames = 160;  // 16 segments, 4 carpet blocks
  vision::SynthSequenceOptions wide = Sequence(Variety::kWide, 8, frames), none = Sequence(Variety::kNone, 8, frames);
  wide.lightings = none.lightings = {vision::Lighting::kNormal};
  vision::SynthSequence w(wide), n(none);
  std::set<double> widths, exposure_ratios, torso_offsets, blur_lengths;
  std::set<int64_t> blocks;
  for (int64_t i = 0; i < frames; i += 10) {
    const vision::SynthFrameSpec a = w.Frame(i), b = n.Frame(i);
    blocks.insert(a.carpet_block);
    widths.insert(a.scene->field.line_width_m);
    EXPECT_EQ(a.scene->field.line_width_m, a.carpet.line_width_m);
    exposure_ratios.insert(std::round(1000 * a.illumination.exposure / b.illumination.exposure));
    torso_offsets.insert(std::round(1000 * (a.kinematics.torso_height_m - b.kinematics.torso_height_m)));
    blur_lengths.insert(a.illumination.motion_blur_px);
    // The same pose as without variety: variety maps and adds, it does not move the draws.
    EXPECT_EQ(a.robot_pose.x_m, b.robot_pose.x_m);
    EXPECT_EQ(a.kinematics.head_yaw_rad, b.kinematics.head_yaw_rad);
  }
  EXPECT_EQ(blocks.size(), 4u);
  EXPECT_EQ(widths.size(), 4u) << "one line width per carpet block";
  EXPECT_GE(exposure_ratios.size(), 12u) << "the light level per segment";
  EXPECT_GE(torso_offsets.size(), 12u) << "the torso height per segment";
  EXPECT_GT(*blur_lengths.rbegin(), 7.5f) << "wide blurs longer than without variety";
}

double HorizontalFovDeg(const vision::CameraModel& m) {
  const auto l = m.Undistort({0.0, m.cy()}), r = m.Undistort({m.width() - 1.0, m.cy()});
  EXPECT_TRUE(l.ok() && r.ok());
  return (std::atan(-l.normalized.x()) + std::atan(r.normalized.x())) * 180.0 / M_PI;
}

TEST(VarietyTest, ThreeLensesDrawnPerRecording) {
  EXPECT_NEAR(HorizontalFovDeg(vision::VarietyLensByName("wide150").camera), 118.0, 3.0);
  EXPECT_NEAR(HorizontalFovDeg(vision::VarietyLensByName("rational100").camera), 98.0, 3.0);
  EXPECT_NEAR(HorizontalFovDeg(vision::VarietyLensByName("pinhole80").camera), 80.0, 4.0);
  std::map<std::string, int> wide, some;
  for (uint64_t seed = 0; seed < 300; ++seed) {
    EXPECT_EQ(vision::DrawLens(Variety::kNone, seed).name, "wide150");
    ++wide[vision::DrawLens(Variety::kWide, seed).name];
    ++some[vision::DrawLens(Variety::kSome, seed).name];
  }
  for (const char* name : {"wide150", "rational100", "pinhole80"}) {
    EXPECT_NEAR(wide[name], 100, 30) << name;
    EXPECT_GT(some[name], 30) << name;
  }
  EXPECT_GT(some["wide150"], some["rational100"]);
  EXPECT_GT(some["rational100"], some["pinhole80"]);
}

TEST(VarietyTest, RecordingStoresVarietyAndLensAndAnExplicitCameraWins) {
  test::ScratchDir dir;
  vision::SynthOptions o;
  o.frames = 2;
  o.seed = 5;
  o.variety = Variety::kWide;
  o.lens_from_variety = true;
  o.out = dir / "drawn";
  ASSERT_TRUE(vision::WriteSynthRecording(o).ok());
  auto rec = vision::ReadRecording(o.out);
  ASSERT_TRUE(rec.ok());
  EXPECT_EQ(rec->header.variety.value_or(""), "wide");
  const vision::VarietyLens lens = vision::DrawLens(Variety::kWide, 5);
  EXPECT_EQ(rec->header.lens.value_or(""), lens.name);
  EXPECT_EQ(rec->camera.fx(), lens.camera.fx()) << "camera.yaml is the lens drawn";
  o.lens_from_variety = false;
  o.camera = vision::PinholeCamera({640, 480}, 1.2);
  o.out = dir / "given";
  ASSERT_TRUE(vision::WriteSynthRecording(o).ok());
  rec = vision::ReadRecording(o.out);
  ASSERT_TRUE(rec.ok());
  EXPECT_FALSE(rec->header.lens.has_value());
  EXPECT_NEAR(rec->camera.fx(), o.camera.fx(), 1e-9);
}

TEST(VarietyTest, PaintedWidthIsTheTruthsLineWidth) {
  for (const double width : {0.03, 0.08}) {
    vision::CarpetLook look = vision::DrawCarpetLook(Variety::kWide, 3, 1, vision::FieldDimensions{});
    look.line_width_m = width;
    look.paint_wear = 0.7;  // worn as far as wide goes: thinner paint, never none
    vision::FieldDimensions field;
    field.line_width_m = look.line_width_m;
    vision::FieldRaster::Options ro;
    look.ApplyTo(ro);
    const vision::FieldRaster raster(field, ro);
    int inside = 0, beyond = 0, n = 0;
    for (double y = 1.0; y <= 2.5; y += 0.05, ++n) {  // the half-way line at x = 0, clear of the circle
      inside += raster.PaintCoverage(0.0, y) > 0.0f && raster.PaintCoverage(width / 2 - 0.01, y) > 0.0f &&
                raster.PaintCoverage(-width / 2 + 0.01, y) > 0.0f;
      beyond += raster.PaintCoverage(width / 2 + 0.015, y) > 0.0f || raster.PaintCoverage(-width / 2 - 0.015, y) > 0.0f;
    }
    EXPECT_EQ(inside, n) << width;
    EXPECT_EQ(beyond, 0) << width;
  }
}

TEST(VarietyTest, TruthLinesOfWideFramesLandOnPaint) {
  vision::SynthSequenceOptions so = Sequence(Variety::kWide, 31, 200);
  so.lightings = {vision::Lighting::kNormal};
  so.motion_blur = false;
  vision::SynthSequence seq(so);
  const vision::Camera camera(vision::DefaultWideAngleCamera());
  int lines = 0, samples = 0, painted = 0, on_carpet = 0;
  std::set<double> widths;
  for (int64_t i = 5; i < 200 && (lines < 6 || widths.size() < 2); i += 10) {
    const vision::SynthFrameSpec s = seq.Frame(i);
    vision::Renderer::Options ro;
    s.carpet.ApplyTo(ro.field_raster);
    const vision::Renderer renderer(camera, s.scene->field, ro);
    const vision::RenderOutput out = renderer.Render(*s.scene, s.field_from_camera, s.illumination, s.own_body);
    const vision::Projection projection(camera, s.ego_from_camera);
    const vision::FrameTruth truth = vision::BuildFrameTruth(*s.scene, projection, s.robot_pose, out);
    for (const vision::TruthLine& l : truth.lines) {
      if (!l.observable) continue;
      ++lines;
      widths.insert(s.scene->field.line_width_m);
      for (int k = 1; k < 20; ++k) {
        const Eigen::Vector2d e = l.a_m + (l.b_m - l.a_m) * (k / 20.0);
        const Eigen::Vector3d f = s.robot_pose.FieldFromEgo3d() * Eigen::Vector3d(e.x(), e.y(), 0.0);
        ++samples;
        painted += renderer.field_raster().PaintCoverage(f.x(), f.y()) > 0.0f;
        const auto px = projection.EgoToPixel({e.x(), e.y(), 0.0});
        if (!px) continue;
        const int u = static_cast<int>(std::lround(px->x())), v = static_cast<int>(std::lround(px->y()));
        if (u >= 0 && v >= 0 && u < out.object_ids.cols && v < out.object_ids.rows)
          on_carpet += out.object_ids.at<uint16_t>(v, u) == vision::kIdCarpet;
      }
    }
  }
  ASSERT_GE(lines, 3);
  EXPECT_GE(widths.size(), 2u) << "lines of more than one carpet";
  EXPECT_EQ(painted, samples) << "every truth line's centre is painted";
  EXPECT_GE(on_carpet, 0.95 * samples) << "and is seen as carpet where the truth says it is";
}

// Mean HSV value (max channel) of the pixels showing id.
double MeanValueOf(const test::SynthView& v, uint16_t id, int* count) {
  double sum = 0;
  *count = 0;
  for (int r = 0; r < v.out.bgr.rows; ++r)
    for (int c = 0; c < v.out.bgr.cols; ++c)
      if (v.out.object_ids.at<uint16_t>(r, c) == id) {
        const cv::Vec3b p = v.out.bgr.at<cv::Vec3b>(r, c);
        sum += std::max({p[0], p[1], p[2]});
        ++*count;
      }
  return *count ? sum / *count : 0.0;
}

TEST(VarietyTest, DarkRobotsRenderDarkAndKeepTheirFeetInTruth) {
  auto view = [](const vision::RobotLook& look) {
    vision::Scene s = vision::MakeFieldScene(vision::FieldDimensions{});
    vision::AddRobot(s, {0.3, 0.0, M_PI}, look);
    return test::RenderView(std::move(s), {-1.2, 0.0, 0.0}, 0.0, 0.5);
  };
  vision::RobotLook dark;
  dark.body_albedo = vision::AlbedoFromSrgb(30, 30, 32);
  dark.limb_albedo = vision::AlbedoFromSrgb(20, 20, 20);
  dark.height_scale = 1.12;
  dark.width_scale = 1.3;
  dark.foot_half_size = {0.125, 0.062, 0.02};
  const test::SynthView d = view(dark), w = view(vision::RobotLook{});
  int nd = 0, nw = 0;
  const vision::SceneRobot& rd = d.scene.robots.at(0);
  const double vd = MeanValueOf(d, rd.body_id, &nd), vw = MeanValueOf(w, w.scene.robots.at(0).body_id, &nw);
  ASSERT_GT(nd, 500);
  ASSERT_GT(nw, 500);
  EXPECT_LT(vd, 70.0) << "a dark robot's body is dark";
  EXPECT_GT(vw, 120.0) << "a default robot's body is light";
  EXPECT_GT(nd, nw) << "taller and wider: more pixels";
  EXPECT_EQ(rd.foot_half_size, dark.foot_half_size);
  for (const vision::Primitive& p : d.scene.primitives)
    if (p.id == rd.foot_ids[0] || p.id == rd.foot_ids[1]) {
      EXPECT_EQ(p.half_size, dark.foot_half_size);
    }
  const vision::TruthRobot& t = d.truth.robots.at(0);
  ASSERT_EQ(t.feet_px.size(), 2u);
  EXPECT_TRUE(t.feet_visible);
  for (size_t f = 0; f < 2; ++f) {
    const cv::Point px(static_cast<int>(std::lround(t.feet_px[f].x())), static_cast<int>(std::lround(t.feet_px[f].y())));
    EXPECT_EQ(d.out.object_ids.at<uint16_t>(px), rd.foot_ids[f]) << "the truth's foot is where the foot is drawn";
  }
}

TEST(VarietyTest, WideScenesHaveDarkAndOtherShapedRobotsAndWhiteThingsBeyondTheCarpet) {
  const vision::FieldDimensions field;
  const double cx = field.length_m / 2 + field.border_strip_m, cy = field.width_m / 2 + field.border_strip_m;
  int robots = 0, dark = 0, tall_white = 0, tall_white_none = 0;
  std::size_t prims_wide = 0, prims_none = 0;
  std::set<double> foot_lengths;
  for (int k = 0; k < 40; ++k) {
    const vision::SegmentLook look = vision::DrawSegmentLook(Variety::kWide, 77, k);
    vision::Rng a(100 + k), b(100 + k);
    const vision::Scene wide = vision::GenerateScene(field, a, {0, 0, 0}, 0.0, look.scene);
    const vision::Scene none = vision::GenerateScene(field, b, {0, 0, 0}, 0.0);
    EXPECT_EQ(wide.robots.size(), none.robots.size()) << "the scene's own draws stay";
    prims_wide += wide.primitives.size();
    prims_none += none.primitives.size();
    for (const vision::SceneRobot& r : wide.robots) {
      ++robots;
      foot_lengths.insert(r.foot_half_size.x());
      int parts = 0, dark_parts = 0;  // the team markers stay bright
      for (const vision::Primitive& p : wide.primitives)
        if (p.id == r.body_id) {
          ++parts;
          dark_parts += p.material.albedo.maxCoeff() < 0.1f;
        }
      dark += 2 * dark_parts > parts;
    }
    auto count_tall_white = [&](const vision::Scene& s) {
      int n = 0;
      for (const vision::Primitive& p : s.primitives) {
        const Eigen::Vector3d c = p.field_from_local.translation();
        const bool beyond = std::abs(c.x()) > cx || std::abs(c.y()) > cy;
        n += beyond && p.material.albedo.minCoeff() > 0.7f && c.z() + p.half_size.z() > 1.7;
      }
      return n;
    };
    tall_white += count_tall_white(wide);
    tall_white_none += count_tall_white(none);
  }
  ASSERT_GT(robots, 60);
  EXPECT_NEAR(dark / double(robots), 0.45, 0.15) << "dark robots";
  EXPECT_GT(foot_lengths.size(), 50u) << "feet of many sizes";
  EXPECT_GT(*foot_lengths.rbegin(), 0.12);
  EXPECT_LT(*foot_lengths.begin(), 0.08);
  EXPECT_EQ(tall_white_none, 0);
  EXPECT_GE(tall_white, 40) << "white trusses and boards taller than 1.7 m";
  EXPECT_GT(prims_wide, prims_none + 40 * 5) << "more people and things";
}

}  // namespace
}  // namespace sv
