// Evaluate over hand-made recording folders and detection files: perfect, empty, partial,
// per-lighting grouping, progress, and every kind of bad input (named in one line).
#include "vision/evaluation/evaluator.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "tests/support/evaluation_fixture.h"
#include "tests/support/test_paths.h"

namespace sv {
namespace {

using vision::Feature;

std::vector<vision::Detections> Perfect(const std::vector<test::HandMadeFrame>& frames) {
  std::vector<vision::Detections> out;
  for (const auto& f : frames) out.push_back(test::PerfectDetections(f.truth));
  return out;
}

vision::EvaluationResult EvaluateOk(const std::filesystem::path& dir, const std::filesystem::path& det) {
  auto r = vision::Evaluate(dir, det);
  EXPECT_TRUE(r.ok()) << r.error();
  return r.ok() ? r.value() : vision::EvaluationResult{};
}

std::string EvaluateError(const std::filesystem::path& dir, const std::filesystem::path& det) {
  auto r = vision::Evaluate(dir, det);
  EXPECT_FALSE(r.ok());
  return r.error();
}

class EvaluatorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    frames_ = test::SceneFrames(4, {"normal", "poor", "natural", "dark"});
    test::WriteHandMadeRecording(rec_, frames_, {"normal", "poor", "natural", "dark"});
  }
  test::ScratchDir dir_;
  std::filesystem::path rec_ = dir_ / "rec";
  std::filesystem::path det_ = dir_ / "det.jsonl";
  std::vector<test::HandMadeFrame> frames_;
};

TEST_F(EvaluatorTest, PerfectDetectionsScoreFullMarksWithoutFalsePositives) {
  test::WriteDetectionsFile(det_, Perfect(frames_));
  const auto r = EvaluateOk(rec_, det_);
  ASSERT_EQ(r.frames.size(), 4u);
  EXPECT_EQ(r.detection_lines, 4);
  const int64_t instances_per_frame[] = {1, 1, 2, 1, 2, 1};
  for (const Feature f : vision::kAllFeatures) {
    const auto& s = r.overall[f];
    EXPECT_DOUBLE_EQ(s.SuccessRate(), 1.0) << FeatureKey(f);
    EXPECT_EQ(s.false_positives, 0) << FeatureKey(f);
    EXPECT_EQ(s.frames, 4) << FeatureKey(f);
    EXPECT_EQ(s.instances, 4 * instances_per_frame[static_cast<int>(f)]) << FeatureKey(f);
  }
  ASSERT_EQ(r.by_lighting.size(), 4u);
  const char* order[] = {"normal", "poor", "natural", "dark"};
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(r.by_lighting[i].first, order[i]);
    for (const Feature f : vision::kAllFeatures) {
      EXPECT_EQ(r.by_lighting[i].second[f].frames, 1);
      EXPECT_DOUBLE_EQ(r.by_lighting[i].second[f].SuccessRate(), 1.0);
    }
  }
}

TEST_F(EvaluatorTest, EmptyDetectionFileScoresZeroEverywhere) {
  test::WriteText(det_, "");
  const auto r = EvaluateOk(rec_, det_);
  EXPECT_EQ(r.detection_lines, 0);
  for (const Feature f : vision::kAllFeatures) {
    EXPECT_EQ(r.overall[f].SuccessRate(), 0.0) << FeatureKey(f);
    EXPECT_EQ(r.overall[f].found, 0) << FeatureKey(f);
    EXPECT_EQ(r.overall[f].false_positives, 0) << FeatureKey(f);
    EXPECT_EQ(r.overall[f].frames, 4) << FeatureKey(f);
    for (const auto& [lighting, scores] : r.by_lighting) EXPECT_EQ(scores[f].SuccessRate(), 0.0) << lighting;
  }
}

TEST_F(EvaluatorTest, FramesWithEmptyDetectionsScoreZero) {
  std::vector<vision::Detections> empty;
  for (const auto& f : frames_) empty.push_back(test::EmptyDetections(f.truth.index));
  test::WriteDetectionsFile(det_, empty);
  const auto r = EvaluateOk(rec_, det_);
  EXPECT_EQ(r.detection_lines, 4);
  for (const Feature f : vision::kAllFeatures) {
    EXPECT_EQ(r.overall[f].SuccessRate(), 0.0) << FeatureKey(f);
    EXPECT_EQ(r.overall[f].false_positives, 0) << FeatureKey(f);
  }
}

TEST_F(EvaluatorTest, FramesMissingFromTheDetectionFileCountAsMisses) {
  auto perfect = Perfect(frames_);
  test::WriteDetectionsFile(det_, {perfect[2], perfect[0]});  // any order; frames 1 and 3 absent
  const auto r = EvaluateOk(rec_, det_);
  EXPECT_EQ(r.detection_lines, 2);
  EXPECT_TRUE(r.frames[0].has_detections);
  EXPECT_FALSE(r.frames[1].has_detections);
  for (const Feature f : vision::kAllFeatures) EXPECT_DOUBLE_EQ(r.overall[f].SuccessRate(), 0.5) << FeatureKey(f);
  EXPECT_DOUBLE_EQ((*r.Lighting("natural"))[Feature::kBall].SuccessRate(), 1.0);
  EXPECT_DOUBLE_EQ((*r.Lighting("poor"))[Feature::kBall].SuccessRate(), 0.0);
}

TEST_F(EvaluatorTest, LightingGroupsFollowTheFramesInCanonicalOrder) {
  test::ScratchDir other;
  auto frames = test::SceneFrames(6, {"dark", "natural", "normal"});
  frames[5].truth.lighting = "";                                            // falls back to metadata's lighting
  frames[5].metadata_lighting = "stadium";                                  // a name outside the four
  test::WriteHandMadeRecording(other / "rec", frames, {"normal", "poor"});  // "poor": in the header, no frames
  auto det = Perfect(frames);
  det[0] = test::EmptyDetections(0);  // one dark frame missed
  test::WriteDetectionsFile(other / "det.jsonl", det);
  const auto r = EvaluateOk(other / "rec", other / "det.jsonl");
  std::vector<std::string> names;
  for (const auto& [name, scores] : r.by_lighting) names.push_back(name);
  EXPECT_EQ(names, (std::vector<std::string>{"normal", "poor", "natural", "dark", "stadium"}));
  EXPECT_DOUBLE_EQ((*r.Lighting("dark"))[Feature::kRobots].SuccessRate(), 0.5);
  EXPECT_EQ((*r.Lighting("dark"))[Feature::kRobots].frames, 2);
  EXPECT_DOUBLE_EQ((*r.Lighting("normal"))[Feature::kRobots].SuccessRate(), 1.0);
  EXPECT_EQ((*r.Lighting("poor"))[Feature::kRobots].frames, 0);
  EXPECT_EQ((*r.Lighting("poor"))[Feature::kRobots].SuccessRate(), 0.0);
  EXPECT_EQ((*r.Lighting("stadium"))[Feature::kRobots].frames, 1);
  EXPECT_EQ(r.Lighting("sunny"), nullptr);
  EXPECT_DOUBLE_EQ(r.overall[Feature::kRobots].SuccessRate(), 5.0 / 6.0);
}

TEST_F(EvaluatorTest, MarksComeFromTheRecordedPose) {
  vision::Detections d = test::EmptyDetections(0);
  vision::LineDetection on_mark;
  on_mark.a_m = {2.1, 0};
  on_mark.b_m = {2.3, 0};
  d.lines.push_back(on_mark);
  test::WriteDetectionsFile(det_, {d});
  EXPECT_EQ(EvaluateOk(rec_, det_).overall[Feature::kFieldLines].false_positives, 0);

  test::ScratchDir other;
  auto frames = test::SceneFrames(1);
  frames[0].pose.reset();
  test::WriteHandMadeRecording(other / "rec", frames);
  EXPECT_EQ(EvaluateOk(other / "rec", det_).overall[Feature::kFieldLines].false_positives, 1);
}

TEST_F(EvaluatorTest, BoundaryWithoutVisibleFieldNeedsNoMask) {
  test::ScratchDir other;
  auto frames = test::SceneFrames(1);
  frames[0].truth.field_boundary.observable = false;
  frames[0].truth.field_boundary.area_fraction = 0;
  frames[0].field_mask = cv::Mat();  // not written
  test::WriteHandMadeRecording(other / "rec", frames);
  test::WriteDetectionsFile(det_, {test::PerfectDetections(test::SceneTruth(0))});
  const auto r = EvaluateOk(other / "rec", det_);
  EXPECT_EQ(r.overall[Feature::kFieldBoundary].false_positives, 1);
  EXPECT_EQ(r.overall[Feature::kFieldBoundary].frames, 0);
}

TEST_F(EvaluatorTest, ProgressIsReportedPerFrameAndCanCancel) {
  test::WriteDetectionsFile(det_, Perfect(frames_));
  std::vector<int64_t> done;
  auto r = vision::Evaluate(rec_, det_, {}, [&](int64_t d, int64_t total) {
    EXPECT_EQ(total, 4);
    done.push_back(d);
    return true;
  });
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(done, (std::vector<int64_t>{1, 2, 3, 4}));
  r = vision::Evaluate(rec_, det_, {}, [](int64_t d, int64_t) { return d < 2; });
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error(), "evaluation cancelled");
}

TEST_F(EvaluatorTest, BadRecordingFoldersAreNamed) {
  test::WriteText(det_, "");
  EXPECT_NE(EvaluateError(dir_ / "absent", det_).find("absent: no such recording folder"), std::string::npos);
  std::filesystem::create_directories(dir_ / "plain");
  EXPECT_NE(EvaluateError(dir_ / "plain", det_).find("plain: not a recording"), std::string::npos);
  std::filesystem::remove(rec_ / "ground_truth.jsonl");
  EXPECT_NE(EvaluateError(rec_, det_).find("rec: no ground truth"), std::string::npos);
}

TEST_F(EvaluatorTest, BrokenGroundTruthIsNamed) {
  test::WriteText(det_, "");
  test::WriteText(rec_ / "ground_truth.jsonl", vision::ToJson(frames_[0].truth).Dump() + "\n{\"index\": 1}\n");
  const std::string e = EvaluateError(rec_, det_);
  EXPECT_NE(e.find("ground_truth.jsonl:2: "), std::string::npos) << e;
  test::WriteText(rec_ / "ground_truth.jsonl",
                  vision::ToJson(frames_[0].truth).Dump() + "\n" + vision::ToJson(frames_[0].truth).Dump() + "\n");
  EXPECT_NE(EvaluateError(rec_, det_).find("ground_truth.jsonl: frame 0 appears twice"), std::string::npos);
  auto t = frames_[0].truth;
  t.index = 9;
  test::WriteText(rec_ / "ground_truth.jsonl", vision::ToJson(t).Dump() + "\n");
  EXPECT_NE(EvaluateError(rec_, det_).find("frame 9 is not in metadata.jsonl"), std::string::npos);
}

TEST_F(EvaluatorTest, BadDetectionFilesNameTheFileAndLine) {
  const auto perfect = Perfect(frames_);
  EXPECT_NE(EvaluateError(rec_, dir_ / "absent.jsonl").find("absent.jsonl: no such file"), std::string::npos);

  test::WriteText(det_, vision::ToJson(perfect[0]).Dump() + "\n{\"frame\": 1, oops}\n");
  std::string e = EvaluateError(rec_, det_);
  EXPECT_NE(e.find("det.jsonl:2: "), std::string::npos) << e;

  test::WriteText(det_, "\n{\"frame\": 1, \"field_boundary\": {\"found\": false, \"polygon_px\": []}, \"balls\": 3}\n");
  e = EvaluateError(rec_, det_);
  EXPECT_NE(e.find("det.jsonl:2: balls: expected a list"), std::string::npos) << e;

  auto stray = perfect[0];
  stray.frame_index = 99;
  stray.frame_name.clear();
  test::WriteDetectionsFile(det_, {perfect[0], stray});
  e = EvaluateError(rec_, det_);
  EXPECT_NE(e.find("det.jsonl:2: frame 99 is not a frame of the recording"), std::string::npos) << e;
  EXPECT_NE(e.find("0..3"), std::string::npos) << e;

  test::WriteDetectionsFile(det_, {perfect[1], perfect[0], perfect[1]});
  e = EvaluateError(rec_, det_);
  EXPECT_NE(e.find("det.jsonl:3: frame 1 appears twice (first on line 1)"), std::string::npos) << e;

  auto renamed = perfect[2];
  renamed.frame_name = "frames/000007.png";
  test::WriteDetectionsFile(det_, {renamed});
  e = EvaluateError(rec_, det_);
  EXPECT_NE(e.find("det.jsonl:1: frame 2 is \"frames/000007.png\" here but \"frames/000002.png\""), std::string::npos)
      << e;
  // A path that ends in the recorded file name is the same frame.
  renamed.frame_name = (rec_ / "frames/000002.png").string();
  test::WriteDetectionsFile(det_, {renamed});
  EXPECT_TRUE(vision::Evaluate(rec_, det_).ok());
}

// Detections in memory (the Samples panel's scoring) score as the same detections in a file, and
// their errors name them by position.
TEST_F(EvaluatorTest, DetectionsInMemoryScoreAsTheirFile) {
  auto perfect = Perfect(frames_);
  perfect[1] = test::EmptyDetections(frames_[1].truth.index);
  test::WriteDetectionsFile(det_, perfect);
  const auto from_file = EvaluateOk(rec_, det_);
  const auto in_memory = vision::Evaluate(rec_, perfect);
  ASSERT_TRUE(in_memory.ok()) << in_memory.error();
  EXPECT_EQ(in_memory->detection_lines, from_file.detection_lines);
  ASSERT_EQ(in_memory->frames.size(), from_file.frames.size());
  for (const Feature f : vision::kAllFeatures) {
    EXPECT_EQ(in_memory->overall[f].found, from_file.overall[f].found) << FeatureKey(f);
    EXPECT_EQ(in_memory->overall[f].instances, from_file.overall[f].instances) << FeatureKey(f);
    EXPECT_EQ(in_memory->overall[f].false_positives, from_file.overall[f].false_positives) << FeatureKey(f);
  }
  EXPECT_LT(in_memory->overall[Feature::kBall].SuccessRate(), 1.0);  // the emptied frame counts
  auto twice = perfect;
  twice.push_back(perfect[0]);
  const auto bad = vision::Evaluate(rec_, twice);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().find("detections:5: frame 0 appears twice (first on line 1)"), std::string::npos) << bad.error();
}

TEST_F(EvaluatorTest, MissingOrWrongSizeFieldMaskIsNamedWhenNeeded) {
  test::WriteDetectionsFile(det_, {test::EmptyDetections(0)});
  std::filesystem::remove(rec_ / "labels/field/000000.png");
  EXPECT_TRUE(vision::Evaluate(rec_, det_).ok());  // no boundary found: the mask is not needed
  test::WriteDetectionsFile(det_, {test::PerfectDetections(frames_[0].truth)});
  std::string e = EvaluateError(rec_, det_);
  EXPECT_NE(e.find("labels/field/000000.png: no such file"), std::string::npos) << e;
  cv::imwrite((rec_ / "labels/field/000000.png").string(), cv::Mat::zeros(10, 10, CV_8UC1));
  e = EvaluateError(rec_, det_);
  EXPECT_NE(e.find("000000.png: field mask is 10x10, the camera's images are 640x480"), std::string::npos) << e;
}

}  // namespace
}  // namespace sv
