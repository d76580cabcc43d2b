// The ball sample set (sample_set.h): a positive is stored with its nine augmented versions, every
// change is on disk at once (a reopened set is the same), deleting is undone by restoring what
// Delete returned, relabelling adds or removes the augmented versions, and a failed write leaves
// the index as it was and no temporary file behind.
#include "calibration/ball/sample_set.h"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "tests/support/test_paths.h"

namespace sv::calibration {
namespace {

namespace fs = std::filesystem;

cv::Mat Frame() {
  cv::Mat f(120, 160, CV_8UC3, cv::Scalar(40, 140, 40));
  cv::circle(f, {60, 50}, 10, cv::Scalar(235, 235, 235), -1);
  cv::circle(f, {62, 48}, 3, cv::Scalar(20, 20, 20), -1);
  return f;
}

// Files the set's folder holds that are neither its index nor a crop it lists.
std::vector<std::string> Strays(const SampleSet& set) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(set.folder())) {
    if (!e.is_regular_file()) continue;
    const std::string rel = fs::relative(e.path(), set.folder()).string();
    if (rel == SampleSet::kIndexFile) continue;
    bool listed = false;
    for (const SampleEntry& s : set.entries()) listed |= s.file == rel;
    if (!listed) out.push_back(rel);
  }
  return out;
}

TEST(SampleSetTest, APositiveComesWithItsNineVersionsAndEverythingIsOnDiskAtOnce) {
  test::ScratchDir dir;
  auto set = SampleSet::Create(dir / "set");
  ASSERT_TRUE(set.ok()) << set.error();
  auto added = set.value().AddPositive(Frame(), cv::Rect(50, 40, 20, 20), {"rec/frames/000003.png", 3});
  ASSERT_TRUE(added.ok()) << added.error();
  ASSERT_EQ(added->size(), 10u);
  EXPECT_FALSE(added->front().augmented);
  for (size_t k = 1; k < added->size(); ++k) {
    EXPECT_TRUE((*added)[k].augmented);
    EXPECT_EQ((*added)[k].parent, added->front().id);
    EXPECT_EQ((*added)[k].box, added->front().box);
  }
  auto neg = set.value().AddNegative(Frame(), cv::Rect(100, 80, 16, 16), {"rec/frames/000003.png", 3});
  ASSERT_TRUE(neg.ok()) << neg.error();
  EXPECT_EQ(set.value().Count(SampleLabel::kPositive), 10);
  EXPECT_EQ(set.value().Count(SampleLabel::kPositive, /*include_augmented=*/false), 1);
  EXPECT_EQ(set.value().Count(SampleLabel::kNegative), 1);
  // The crop holds 1.5 times the ball's box around it.
  auto crop = set.value().LoadCrop(added->front());
  ASSERT_TRUE(crop.ok()) << crop.error();
  EXPECT_EQ(crop->cols, 30);
  EXPECT_EQ(crop->rows, 30);
  EXPECT_TRUE(Strays(set.value()).empty());

  auto reopened = SampleSet::Open(dir / "set");
  ASSERT_TRUE(reopened.ok()) << reopened.error();
  ASSERT_EQ(reopened->entries().size(), 11u);
  for (size_t k = 0; k < 11; ++k) {
    const SampleEntry &a = reopened->entries()[k], &b = set.value().entries()[k];
    EXPECT_EQ(a.id, b.id);
    EXPECT_EQ(a.label, b.label);
    EXPECT_EQ(a.box, b.box);
    EXPECT_EQ(a.augmented, b.augmented);
    EXPECT_EQ(a.transform, b.transform);
    EXPECT_EQ(a.origin.source, b.origin.source);
    EXPECT_EQ(a.origin.frame, b.origin.frame);
  }
}

TEST(SampleSetTest, DeleteIsUndoneByRestoringWhatItReturned) {
  test::ScratchDir dir;
  auto set = SampleSet::Create(dir / "set");
  ASSERT_TRUE(set.ok());
  const auto added = set.value().AddPositive(Frame(), cv::Rect(50, 40, 20, 20), {}).value();
  const auto before = set.value().LoadCrop(added[3]).value().clone();
  auto removed = set.value().Delete({added.front().id});  // the original takes its versions with it
  ASSERT_TRUE(removed.ok()) << removed.error();
  EXPECT_EQ(removed->entries.size(), 10u);
  EXPECT_TRUE(set.value().entries().empty());
  EXPECT_FALSE(fs::exists(set.value().CropPath(added[3])));
  EXPECT_TRUE(SampleSet::Open(dir / "set")->entries().empty());
  ASSERT_TRUE(set.value().Restore(removed.value()).ok());
  ASSERT_EQ(set.value().entries().size(), 10u);
  EXPECT_EQ(set.value().entries()[3].id, added[3].id);
  EXPECT_EQ(cv::norm(set.value().LoadCrop(set.value().entries()[3]).value(), before, cv::NORM_INF), 0.0);
  EXPECT_EQ(SampleSet::Open(dir / "set")->entries().size(), 10u);
  // Restoring twice: the ids are taken.
  EXPECT_FALSE(set.value().Restore(removed.value()).ok());
  // New samples never reuse an id.
  const auto next = set.value().AddNegative(Frame(), cv::Rect(0, 0, 10, 10), {}).value();
  EXPECT_GT(next.id, added.back().id);
  EXPECT_FALSE(set.value().Delete({12345}).ok());
}

TEST(SampleSetTest, RelabellingAddsOrRemovesTheAugmentedVersions) {
  test::ScratchDir dir;
  auto set = SampleSet::Create(dir / "set");
  ASSERT_TRUE(set.ok());
  const auto added = set.value().AddPositive(Frame(), cv::Rect(50, 40, 20, 20), {}).value();
  const int id = added.front().id;
  EXPECT_FALSE(set.value().Relabel(added[2].id, SampleLabel::kNegative).ok()) << "augmented ones follow their original";
  auto to_negative = set.value().Relabel(id, SampleLabel::kNegative);
  ASSERT_TRUE(to_negative.ok()) << to_negative.error();
  EXPECT_EQ(to_negative->removed.entries.size(), 9u);
  EXPECT_EQ(set.value().entries().size(), 1u);
  EXPECT_EQ(set.value().Find(id)->label, SampleLabel::kNegative);
  auto to_positive = set.value().Relabel(id, SampleLabel::kPositive);
  ASSERT_TRUE(to_positive.ok()) << to_positive.error();
  EXPECT_EQ(to_positive->added.size(), 9u);
  EXPECT_EQ(set.value().AugmentedOf(id).size(), 9u);
  EXPECT_EQ(SampleSet::Open(dir / "set")->Count(SampleLabel::kPositive), 10);
  EXPECT_TRUE(Strays(set.value()).empty());
}

TEST(SampleSetTest, AugmentAllAddsTheVersionsOnlyWhereMissing) {
  test::ScratchDir dir;
  auto set = SampleSet::Create(dir / "set");
  ASSERT_TRUE(set.ok());
  std::vector<NewSample> batch;
  for (int k = 0; k < 3; ++k) batch.push_back({SampleLabel::kPositive, CutSampleCrop(Frame(), {50, 40, 20, 20}), {50, 40, 20, 20}, {}});
  batch.push_back({SampleLabel::kNegative, CutSampleCrop(Frame(), {0, 0, 20, 20}), {0, 0, 20, 20}, {}});
  ASSERT_TRUE(set.value().AddMany(batch).ok());
  auto versions = set.value().AugmentAll();
  ASSERT_TRUE(versions.ok()) << versions.error();
  EXPECT_EQ(versions->size(), 27u);
  EXPECT_EQ(set.value().AugmentAll()->size(), 0u);
  EXPECT_EQ(SampleSet::Open(dir / "set")->Count(SampleLabel::kPositive), 30);
  EXPECT_TRUE(Strays(set.value()).empty());
}

TEST(SampleSetTest, AFailedWriteLeavesTheIndexAsItWasAndNoTemporaryFile) {
  test::ScratchDir dir;
  auto set = SampleSet::Create(dir / "set");
  ASSERT_TRUE(set.ok());
  ASSERT_TRUE(set.value().AddNegative(Frame(), cv::Rect(0, 0, 10, 10), {}).ok());
  const std::string index_before = [&] {
    std::ifstream in(dir / "set" / SampleSet::kIndexFile);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }();
  // The crops folder replaced by a file: no crop can be written.
  fs::remove_all(dir / "set" / "crops");
  test::WriteText(dir / "set" / "crops", "not a folder");
  auto added = set.value().AddPositive(Frame(), cv::Rect(50, 40, 20, 20), {});
  EXPECT_FALSE(added.ok());
  std::ifstream in(dir / "set" / SampleSet::kIndexFile);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), index_before);
  for (const auto& e : fs::directory_iterator(dir / "set"))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

TEST(SampleSetTest, OpeningSaysWhatIsWrong) {
  test::ScratchDir dir;
  EXPECT_NE(SampleSet::Open(dir / "none").error().find("none"), std::string::npos);
  fs::create_directories(dir / "other");
  test::WriteText(dir / "other" / "x.txt", "x");
  EXPECT_NE(SampleSet::Open(dir / "other").error().find("not a sample set"), std::string::npos);
  EXPECT_FALSE(SampleSet::Create(dir / "other").ok()) << "not empty";
  auto set = SampleSet::Create(dir / "set");
  ASSERT_TRUE(set.ok());
  const SampleEntry e = set.value().AddNegative(Frame(), cv::Rect(0, 0, 10, 10), {}).value();
  fs::remove(set.value().CropPath(e));
  const std::string why = SampleSet::Open(dir / "set").error();
  EXPECT_NE(why.find(e.file), std::string::npos) << why;
  test::WriteText(dir / "set" / SampleSet::kIndexFile, "{\"format\": \"something else\"}");
  EXPECT_NE(SampleSet::Open(dir / "set").error().find("index.json"), std::string::npos);
}

// An index with one sample whose fields are `fields` (JSON members, e.g. "\"id\": 0").
std::string IndexWith(const std::string& fields) {
  return R"({"format": "soccer-vision-ball-samples", "version": 1, "samples": [{)" + fields + "}]}";
}
const char* kGoodFields = R"("label": "negative", "box": [0, 0, 8, 8], "augmented": false)";

// Found while writing tests/fuzz/sample_set_fuzzer (reading the parser): an index could name a
// crop outside the set's folder (which Delete then removed), and numbers beyond int's range were
// converted unchecked (undefined behaviour).
TEST(SampleSetTest, AnIndexNamingACropOutsideTheSetIsRefused) {
  test::ScratchDir dir;
  fs::create_directories(dir / "set" / "crops");
  test::WriteText(dir / "outside.png", "not to be deleted");
  for (const std::string& file : {std::string("../outside.png"), std::string("crops/../../outside.png"), (dir / "outside.png").string()}) {
    test::WriteText(dir / "set" / SampleSet::kIndexFile, IndexWith(std::string(kGoodFields) + R"(, "id": 0, "file": ")" + file + "\""));
    const auto set = SampleSet::Open(dir / "set");
    ASSERT_FALSE(set.ok()) << file;
    EXPECT_NE(set.error().find("samples[0].file: must be a path inside the sample set's folder"), std::string::npos) << set.error();
  }
  EXPECT_TRUE(fs::exists(dir / "outside.png"));
}

TEST(SampleSetTest, NumbersBeyondTheirRangeAreErrorsNamingTheField) {
  test::ScratchDir dir;
  fs::create_directories(dir / "set" / "crops");
  test::WriteText(dir / "set" / "crops" / "000000.png", "");
  const std::string crop = R"(, "file": "crops/000000.png")";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {IndexWith(std::string(kGoodFields) + R"(, "id": 1e300)" + crop), "samples[0].id: expected a non-negative integer"},
      {IndexWith(std::string(kGoodFields) + R"(, "id": 0, "frame": 1e300)" + crop), "samples[0].frame: expected an integer"},
      {IndexWith(std::string(kGoodFields) + R"(, "id": 0, "parent": -1e300)" + crop), "samples[0].parent: expected"},
      {IndexWith(R"("label": "negative", "box": [0, 0, 1e300, 8], "augmented": false, "id": 0)" + crop), "samples[0].box"},
      {R"({"format": "soccer-vision-ball-samples", "version": 1, "next_id": 1e300, "samples": []})", "next_id: expected"},
  };
  for (const auto& [index, says] : cases) {
    test::WriteText(dir / "set" / SampleSet::kIndexFile, index);
    const auto set = SampleSet::Open(dir / "set");
    ASSERT_FALSE(set.ok()) << index;
    EXPECT_NE(set.error().find(says), std::string::npos) << set.error();
  }
}

// Found while writing the kill -9 test: a harvested crop (AddMany) was written with an ofstream
// whose last bytes, flushed only when it closed, were never checked, so on a full disk a
// truncated crop went into the set. Here a file size limit stands in for the full disk.
TEST(SampleSetTest, AHarvestOntoAFullDiskFailsAndLeavesNoBrokenCrop) {
  test::ScratchDir dir;
  ASSERT_TRUE(SampleSet::Create(dir / "set").ok());
  cv::Mat noise(16, 16, CV_8UC3);
  cv::randu(noise, cv::Scalar::all(0), cv::Scalar::all(255));
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // A crop's PNG is about 800 bytes (held in the stream's buffer until it closes); the index
    // with one sample is under 400.
    std::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{400, 400};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    auto set = SampleSet::Open(dir / "set");
    const bool added = set.ok() && set.value().AddMany({{SampleLabel::kNegative, noise, {0, 0, 8, 8}, {}}}).ok();
    ::_exit(added ? 0 : 1);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1) << "the harvest onto a full disk should fail";
  const auto set = SampleSet::Open(dir / "set");
  ASSERT_TRUE(set.ok()) << set.error();
  for (const SampleEntry& e : set.value().entries()) EXPECT_TRUE(set.value().LoadCrop(e).ok()) << e.file << " does not decode";
}

}  // namespace
}  // namespace sv::calibration
