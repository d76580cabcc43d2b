// soccer-vision-cli synth, run as a user runs it: bad arguments exit 2 with one line naming the
// option; a run writes the complete recording folder.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "tests/support/cli_runner.h"
#include "tests/support/test_paths.h"

namespace sv {
namespace {

namespace fs = std::filesystem;

int Lines(const fs::path& p) {
  std::ifstream in(p);
  int n = 0;
  std::string line;
  while (std::getline(in, line)) n += !line.empty();
  return n;
}

TEST(SynthCommandTest, BadArgumentsExitWithTwoAndNameTheOption) {
  test::ScratchDir dir;
  const std::string out = (dir / "rec").string();
  test::ExpectUsageError({"synth"}, "--out");
  test::ExpectUsageError({"synth", "--out", out, "--frames", "0"}, "--frames");
  test::ExpectUsageError({"synth", "--out", out, "--frames", "many"}, "--frames");
  test::ExpectUsageError({"synth", "--out", out, "--seed", "-1"}, "--seed");
  test::ExpectUsageError({"synth", "--out", out, "--seed", "9007199254740992"}, "--seed");
  test::ExpectUsageError({"synth", "--out", out, "--lighting", "bright"}, "--lighting");
  test::ExpectUsageError({"synth", "--out", out, "--blur=yes"}, "--blur");
  test::ExpectUsageError({"synth", "--out", out, "--camera", (dir / "absent.yaml").string()}, "--camera");
  test::ExpectUsageError({"synth", "--out", out, "--frobnicate"}, "--frobnicate");
  test::ExpectUsageError({"synth", "--out", out, "extra"}, "extra");
  EXPECT_FALSE(fs::exists(dir / "rec" / "recording.json"));
  EXPECT_EQ(test::RunCli({"synth", "--help"}).exit_code, 0);
}

TEST(SynthCommandTest, WritesACompleteRecordingAndRefusesToOverwriteIt) {
  test::ScratchDir dir;
  const fs::path out = dir / "rec";
  const test::CliRun r =
      test::RunCli({"synth", "--out", out.string(), "--frames", "2", "--seed", "5", "--lighting", "dark", "--blur"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("wrote 2 frames"), std::string::npos) << r.out;
  for (const char* f : {"recording.json", "camera.yaml", "robot.yaml", "metadata.jsonl", "ground_truth.jsonl",
                        "frames/000000.png", "frames/000001.png", "labels/field/000000.png", "labels/field/000001.png"})
    EXPECT_TRUE(fs::is_regular_file(out / f)) << f;
  EXPECT_EQ(Lines(out / "metadata.jsonl"), 2);
  EXPECT_EQ(Lines(out / "ground_truth.jsonl"), 2);
  std::ifstream meta(out / "metadata.jsonl");
  std::string first;
  std::getline(meta, first);
  EXPECT_NE(first.find("\"lighting\":\"dark\""), std::string::npos) << first;
  EXPECT_NE(first.find("\"motion_blur\":true"), std::string::npos) << first;

  const test::CliRun again = test::RunCli({"synth", "--out", out.string(), "--frames", "1"});
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.err.find("--out"), std::string::npos) << again.err;
  EXPECT_NE(again.err.find("already holds a recording"), std::string::npos) << again.err;
  EXPECT_EQ(std::count(again.err.begin(), again.err.end(), '\n'), 1) << again.err;
}

}  // namespace
}  // namespace sv
