// Rendered recordings: the same seed gives the same files byte for byte, another seed other files;
// the folder is complete and readable by the recording and ground-truth readers.
#include "vision/synth/synth_recording.h"

#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "tests/support/test_paths.h"
#include "vision/geometry/kinematics.h"
#include "vision/io/recording.h"

namespace sv {
namespace {

namespace fs = std::filesystem;

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Relative path -> content of every file under root.
std::map<std::string, std::string> Files(const fs::path& root) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file()) out[fs::relative(e.path(), root).string()] = Slurp(e.path());
  return out;
}

vision::SynthOptions Options(const fs::path& out, uint64_t seed, int64_t frames = 4) {
  vision::SynthOptions o;
  o.out = out;
  o.frames = frames;
  o.seed = seed;
  return o;
}

TEST(SynthRecordingTest, SameSeedGivesTheSameBytesAndAnotherSeedDiffers) {
  test::ScratchDir dir;
  ASSERT_TRUE(vision::WriteSynthRecording(Options(dir / "a", 9)).ok());
  ASSERT_TRUE(vision::WriteSynthRecording(Options(dir / "b", 9)).ok());
  ASSERT_TRUE(vision::WriteSynthRecording(Options(dir / "c", 10)).ok());
  const auto a = Files(dir / "a"), b = Files(dir / "b"), c = Files(dir / "c");
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [name, content] : a) {
    ASSERT_TRUE(b.count(name)) << name;
    EXPECT_TRUE(content == b.at(name)) << name << " differs between two runs with the same seed";
  }
  ASSERT_EQ(a.size(), c.size());
  int differing = 0;
  for (const auto& [name, content] : a) differing += content != c.at(name);
  EXPECT_GE(differing, 4 + 4 + 2) << "frames, masks, metadata and truth depend on the seed";
  EXPECT_NE(a.at("frames/000000.png"), c.at("frames/000000.png"));
  EXPECT_NE(a.at("ground_truth.jsonl"), c.at("ground_truth.jsonl"));
}

TEST(SynthRecordingTest, MotionBlurIsDeterministicToo) {
  test::ScratchDir dir;
  vision::SynthOptions o = Options(dir / "a", 3, 1);
  o.motion_blur = true;
  o.lightings = {vision::Lighting::kPoor};
  ASSERT_TRUE(vision::WriteSynthRecording(o).ok());
  o.out = dir / "b";
  ASSERT_TRUE(vision::WriteSynthRecording(o).ok());
  EXPECT_TRUE(Files(dir / "a") == Files(dir / "b"));
  auto rec = vision::ReadRecording(dir / "a");
  ASSERT_TRUE(rec.ok()) << rec.error();
  EXPECT_TRUE(rec->frames[0].motion_blur);
  EXPECT_EQ(rec->frames[0].lighting, "poor");
}

TEST(SynthRecordingTest, FolderIsCompleteAndReadable) {
  test::ScratchDir dir;
  const fs::path out = dir / "rec";
  auto summary = vision::WriteSynthRecording(Options(out, 21));
  ASSERT_TRUE(summary.ok()) << summary.error();
  EXPECT_EQ(summary->frames_written, 4);
  auto rec = vision::ReadRecording(out);
  ASSERT_TRUE(rec.ok()) << rec.error();
  EXPECT_EQ(rec->header.frames, 4);
  EXPECT_EQ(rec->header.source, "synth");
  ASSERT_TRUE(rec->header.seed.has_value());
  EXPECT_EQ(*rec->header.seed, 21u);
  EXPECT_EQ(rec->header.lightings, (std::vector<std::string>{"normal", "poor", "natural", "dark"}));
  EXPECT_TRUE(rec->has_ground_truth);
  EXPECT_EQ(rec->camera.width(), 640);
  ASSERT_EQ(rec->frames.size(), 4u);
  auto truth = vision::ReadGroundTruth(out.string());
  ASSERT_TRUE(truth.ok()) << truth.error();
  ASSERT_EQ(truth->size(), 4u);
  const char* lightings[] = {"normal", "poor", "natural", "dark"};
  for (size_t i = 0; i < 4; ++i) {
    const vision::RecordedFrame& f = rec->frames[i];
    EXPECT_EQ(f.index, static_cast<int64_t>(i));
    EXPECT_EQ(f.file, "frames/" + vision::FrameStem(static_cast<int64_t>(i)) + ".png");
    EXPECT_EQ(f.lighting, lightings[i]);
    EXPECT_NEAR(f.stamp_s, static_cast<double>(i) / 30.0, 1e-9);
    ASSERT_TRUE(f.robot_pose.has_value());
    ASSERT_TRUE(f.kinematics.has_value());
    // The recorded transforms are the kinematic chain of the recorded state.
    const vision::KinematicState& k = *f.kinematics;
    EXPECT_LT(
        (f.ego_from_camera.matrix() - vision::EgoFromCamera(rec->robot.description, k, rec->robot.offset).matrix())
            .norm(),
        1e-9);
    EXPECT_LT((f.ego_from_torso.matrix() -
               vision::EgoFromTorso(k.torso_roll_rad, k.torso_pitch_rad, k.torso_height_m).matrix())
                  .norm(),
              1e-9);
    EXPECT_LE(std::abs(k.head_yaw_rad), 1.2);
    EXPECT_GE(k.head_pitch_rad, 0.1);
    EXPECT_LE(k.head_pitch_rad, 1.0);
    EXPECT_LT(std::abs(k.torso_roll_rad), 0.1);
    EXPECT_LT(std::abs(k.torso_pitch_rad), 0.15);

    const cv::Mat frame = cv::imread(rec->FramePath(i).string(), cv::IMREAD_UNCHANGED);
    ASSERT_EQ(frame.type(), CV_8UC3);
    EXPECT_EQ(frame.cols, 640);
    EXPECT_EQ(frame.rows, 480);
    const vision::FrameTruth& t = (*truth)[i];
    EXPECT_EQ(t.index, static_cast<int64_t>(i));
    EXPECT_EQ(t.lighting, lightings[i]);
    EXPECT_EQ(t.field_boundary.mask_file, "labels/field/" + vision::FrameStem(static_cast<int64_t>(i)) + ".png");
    const cv::Mat mask = cv::imread((out / t.field_boundary.mask_file).string(), cv::IMREAD_UNCHANGED);
    ASSERT_EQ(mask.type(), CV_8U);
    ASSERT_EQ(mask.size(), frame.size());
    const int on = cv::countNonZero(mask);
    EXPECT_EQ(on, cv::countNonZero(mask == 255)) << "binary mask";
    EXPECT_NEAR(t.field_boundary.area_fraction, on / (640.0 * 480.0), 1e-9);  // 10 significant digits in JSON
    EXPECT_EQ(t.goal_posts.size(), 4u);
    EXPECT_EQ(t.field_lines.size(), 11u);
    EXPECT_FALSE(t.balls.empty());
    EXPECT_GE(t.robots.size(), 2u);
  }
}

// RecordingSource::Seek: the next Read is the frame asked for; past the end nothing changes.
TEST(SynthRecordingTest, ASourceSeeksToAFrame) {
  test::ScratchDir dir;
  const fs::path out = dir / "rec";
  ASSERT_TRUE(vision::WriteSynthRecording(Options(out, 21)).ok());
  auto source = vision::RecordingSource::Open(out);
  ASSERT_TRUE(source.ok()) << source.error();
  vision::Frame f;
  ASSERT_TRUE((*source)->Seek(2));
  ASSERT_EQ((*source)->Read(f).status, vision::ReadStatus::kFrame);
  EXPECT_EQ(f.index, 2);
  EXPECT_FALSE((*source)->Seek(4));  // four frames: 0..3
  ASSERT_EQ((*source)->Read(f).status, vision::ReadStatus::kFrame);
  EXPECT_EQ(f.index, 3);
  EXPECT_EQ((*source)->Read(f).status, vision::ReadStatus::kEnd);
  ASSERT_TRUE((*source)->Seek(0));
  ASSERT_EQ((*source)->Read(f).status, vision::ReadStatus::kFrame);
  EXPECT_EQ(f.index, 0);
}

TEST(SynthRecordingTest, RefusesAFolderThatHoldsARecording) {
  test::ScratchDir dir;
  ASSERT_TRUE(vision::WriteSynthRecording(Options(dir / "rec", 1, 1)).ok());
  auto again = vision::WriteSynthRecording(Options(dir / "rec", 2, 1));
  ASSERT_FALSE(again.ok());
  EXPECT_NE(again.error().find("already holds a recording"), std::string::npos) << again.error();
}

TEST(SynthRecordingTest, ProgressCanStopTheRecording) {
  test::ScratchDir dir;
  auto s = vision::WriteSynthRecording(Options(dir / "rec", 1, 3), [](int64_t done, int64_t) { return done < 1; });
  ASSERT_TRUE(s.ok()) << s.error();
  EXPECT_TRUE(s->cancelled);
  EXPECT_EQ(s->frames_written, 1);
  auto rec = vision::ReadRecording(dir / "rec");
  ASSERT_TRUE(rec.ok()) << rec.error();
  EXPECT_EQ(rec->header.frames, 1);
  EXPECT_EQ(rec->frames.size(), 1u);
}

TEST(SynthRecordingTest, OptionsNameTheBadField) {
  std::string why;
  vision::SynthOptions o = Options("x", 1);
  o.frames = 0;
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("frames"), std::string::npos) << why;
  o = Options("x", vision::kMaxSynthSeed + 1);
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("seed"), std::string::npos) << why;
  o = Options("", 1);
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("out"), std::string::npos) << why;
  o = Options("x", 1);
  o.lightings = {vision::Lighting::kDark, vision::Lighting::kDark};
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("lightings"), std::string::npos) << why;
  EXPECT_TRUE(Options("x", 1).Check(&why)) << why;
}

}  // namespace
}  // namespace sv
