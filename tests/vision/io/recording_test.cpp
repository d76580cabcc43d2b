// Reading a recording folder (recording.h): numbers in recording.json and metadata.jsonl that are
// no integer in their range are errors naming the file and the key, and a frame file outside the
// folder is refused. Found while writing tests/fuzz/recording_fuzzer (reading the parser): such
// numbers were converted to integers unchecked, which is undefined behaviour.
#include "vision/io/recording.h"

#include <gtest/gtest.h>

#include "tests/support/test_paths.h"
#include "vision/camera/camera.h"
#include "vision/camera/camera_file.h"

namespace sv::vision {
namespace {

constexpr const char* kHeader = R"({"format": "soccer-vision-recording", "version": 1, "frames": 1, "seed": 5})";

// A recording folder with the given header and metadata (and a camera.yaml, no frames on disk).
void MakeRecording(const std::filesystem::path& folder, const std::string& header, const std::string& metadata) {
  std::filesystem::create_directories(folder);
  ASSERT_TRUE(WriteCameraFile(folder / "camera.yaml", DefaultWideAngleCamera()).ok());
  test::WriteText(folder / "recording.json", header);
  test::WriteText(folder / "metadata.jsonl", metadata);
}

std::string FrameLine(const std::string& index = "0", const std::string& file = "frames/000000.png") {
  RecordedFrame f;
  f.file = file;
  std::string line = ToJson(f).Dump();
  line.replace(line.find("\"index\":0"), 9, "\"index\":" + index);
  return line + "\n";
}

TEST(RecordingTest, AWellFormedFolderReads) {
  test::ScratchDir dir;
  MakeRecording(dir / "rec", kHeader, FrameLine());
  auto rec = ReadRecording(dir / "rec");
  ASSERT_TRUE(rec.ok()) << rec.error();
  EXPECT_EQ(rec->header.frames, 1);
  EXPECT_EQ(rec->header.seed, 5u);
  ASSERT_EQ(rec->frames.size(), 1u);
  EXPECT_EQ(rec->frames[0].file, "frames/000000.png");
}

TEST(RecordingTest, NumbersThatAreNoIntegerInRangeAreErrorsNamingTheKey) {
  const std::string header_with = R"({"format": "soccer-vision-recording", "version": 1, )";
  const std::vector<std::tuple<std::string, std::string, std::string>> cases = {
      {header_with + R"("frames": 1e300})", FrameLine(), "recording.json: frames: expected an integer"},
      {header_with + R"("frames": -3})", FrameLine(), "recording.json: frames: expected an integer"},
      {header_with + R"("seed": -5})", FrameLine(), "recording.json: seed: expected an integer"},
      {header_with + R"("seed": 1e300})", FrameLine(), "recording.json: seed: expected an integer"},
      {kHeader, FrameLine("1e300"), "metadata.jsonl:1: index: expected an integer"},
      {kHeader, FrameLine("0.5"), "metadata.jsonl:1: index: expected an integer"},
      {kHeader, FrameLine("0", "../../etc/passwd"), "metadata.jsonl:1: file: must be a path inside"},
  };
  for (const auto& [header, metadata, says] : cases) {
    test::ScratchDir dir;
    MakeRecording(dir / "rec", header, metadata);
    auto rec = ReadRecording(dir / "rec");
    ASSERT_FALSE(rec.ok()) << says;
    EXPECT_NE(rec.error().find(says), std::string::npos) << rec.error();
  }
}

}  // namespace
}  // namespace sv::vision
