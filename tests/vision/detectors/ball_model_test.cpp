// The ball model file (ball_model.h): what is written reads back the same, and a wrong or broken
// file is one clear error that names it; the shipped model reads.
#include "vision/detectors/ball_model.h"

#include <gtest/gtest.h>

#include "tests/support/test_paths.h"
#include "vision/core/atomic_file.h"

namespace sv::vision {
namespace {

BallModel Example() {
  BallModel m;
  m.description = "a test model";
  CascadeStage s;
  s.stumps = {{3, 0.25f, -0.75f, 0.5f}, {200, 0.125f, 0.3f, -0.2f}};
  s.threshold = -0.1f;
  s.positive_median = 0.6f;
  m.cascade.stages = {s, s};
  m.cascade.stages[1].threshold = 0.2f;
  HsvHistograms h;
  h.h.assign(static_cast<size_t>(m.colour.bins.hue_length()), 1.f / m.colour.bins.hue_length());
  h.s.assign(static_cast<size_t>(m.colour.bins.s), 0.f);
  h.s[0] = 1.f;
  h.v.assign(static_cast<size_t>(m.colour.bins.v), 1.f / m.colour.bins.v);
  m.colour.prototypes = {h, h};
  m.colour.prototypes[1].v[5] = 0.3f;
  m.colour.max_distance = 0.4;
  return m;
}

TEST(BallModelTest, WhatIsWrittenReadsBackTheSame) {
  test::ScratchDir dir;
  const BallModel m = Example();
  ASSERT_TRUE(m.Check());
  ASSERT_TRUE(WriteBallModel(dir / "m.yaml", m).ok());
  auto back = ReadBallModel(dir / "m.yaml");
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back->layout, m.layout);
  EXPECT_EQ(back->description, m.description);
  ASSERT_EQ(back->cascade.stages.size(), 2u);
  for (size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(back->cascade.stages[k].threshold, m.cascade.stages[k].threshold);
    EXPECT_EQ(back->cascade.stages[k].positive_median, m.cascade.stages[k].positive_median);
    ASSERT_EQ(back->cascade.stages[k].stumps.size(), 2u);
    for (size_t i = 0; i < 2; ++i) {
      const Stump &a = back->cascade.stages[k].stumps[i], &b = m.cascade.stages[k].stumps[i];
      EXPECT_EQ(a.feature, b.feature);
      EXPECT_EQ(a.threshold, b.threshold);
      EXPECT_EQ(a.left, b.left);
      EXPECT_EQ(a.right, b.right);
    }
  }
  ASSERT_EQ(back->colour.prototypes.size(), 2u);
  EXPECT_EQ(back->colour.prototypes[1].v, m.colour.prototypes[1].v);
  EXPECT_EQ(back->colour.max_distance, m.colour.max_distance);
  EXPECT_EQ(FormatBallModel(back.value()), FormatBallModel(m));
}

TEST(BallModelTest, AWrongOrBrokenFileIsOneErrorNamingIt) {
  test::ScratchDir dir;
  const std::string good = FormatBallModel(Example());
  auto replace = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    const size_t at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? t : t.replace(at, from.size(), to);
  };
  BallModel bad_feature = Example();
  bad_feature.cascade.stages[0].stumps[1].feature = 900;
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"", "empty"},
      {"this: [is: not yaml", "not valid YAML"},
      {replace("soccer-vision-ball-model", "soccer-vision-recording"), "not a ball model"},
      {replace("version: 1", "version: 7"), "version 7"},
      {replace("window_px: 32", "window_px: 30"), "hog.cell_px"},
      {FormatBallModel(bad_feature), "feature 900"},
      {replace("stumps: [ 3,", "stumps: [ 1., 3,"), "4 numbers per stump"},
      {good.substr(0, good.size() / 2), "m.yaml"},
  };
  for (const auto& [text, says] : cases) {
    test::WriteText(dir / "m.yaml", text);
    auto m = ReadBallModel(dir / "m.yaml");
    ASSERT_FALSE(m.ok()) << says;
    EXPECT_NE(m.error().find((dir / "m.yaml").string()), std::string::npos) << m.error();
    EXPECT_NE(m.error().find(says), std::string::npos) << m.error();
    EXPECT_EQ(m.error().find('\n'), std::string::npos) << "one line: " << m.error();
  }
  auto missing = ReadBallModel(dir / "none.yaml");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().find("none.yaml"), std::string::npos);
}

// Found while writing tests/fuzz/ball_model_fuzzer (reading the parser): an integer or a feature
// index beyond int's range was converted (undefined behaviour) before it was checked.
TEST(BallModelTest, IntegersBeyondTheirRangeAreErrorsNamingTheKey) {
  const std::string good = FormatBallModel(Example());
  auto replace = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    const size_t at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? t : t.replace(at, from.size(), to);
  };
  const std::vector<std::pair<std::string, std::string>> cases = {
      {replace("window_px: 32", "window_px: 1e300"), "hog.window_px: expected an integer"},
      {replace("version: 1", "version: -1e300"), "version: expected an integer"},
      {replace("stumps: [ 3,", "stumps: [ 4e30,"), "stumps: a feature index"},
  };
  for (const auto& [text, says] : cases) {
    auto m = ParseBallModel(text, "m.yaml");
    ASSERT_FALSE(m.ok()) << says;
    EXPECT_NE(m.error().find(says), std::string::npos) << m.error();
  }
}

// Found by tests/fuzz/ball_model_fuzzer (the input is kept in its corpus): OpenCV's FileStorage
// threw std::length_error, not cv::Exception, on this file, and the uncaught exception ended the
// program.
TEST(BallModelTest, AFileOpenCvThrowsOnIsAnErrorNotACrash) {
  auto text = ReadWholeFile(test::SourceDir() / "tests/fuzz/corpus/ball_model_fuzzer/crash_opencv_length_error.yaml");
  ASSERT_TRUE(text.ok()) << text.error();
  Result<BallModel> m = Error{"not run"};
  EXPECT_NO_THROW(m = ParseBallModel(text.value(), "m.yaml"));
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().rfind("m.yaml: not valid YAML", 0), 0u) << m.error();
  EXPECT_EQ(m.error().find('\n'), std::string::npos) << m.error();
}

TEST(BallModelTest, TheShippedModelReads) {
  auto m = ReadBallModel(test::SourceDir() / "resources" / "models" / "ball_cascade.yaml");
  ASSERT_TRUE(m.ok()) << m.error();
  EXPECT_GE(m->cascade.stages.size(), 2u);
  EXPECT_FALSE(m->colour.empty());
  auto d = DefaultBallModel();
  ASSERT_TRUE(d.ok()) << d.error();
  EXPECT_EQ(FormatBallModel(*d.value()), FormatBallModel(m.value()));
}

}  // namespace
}  // namespace sv::vision
