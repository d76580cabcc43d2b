// The frame-reading commands (detect, bench, overlay) take what the GUI takes: a recording, a
// folder of images or a video, with --config, --camera and --hfov-deg. Run as a user runs them:
// a folder's detections name their images and carry no pose; a recording's keep theirs; bad
// inputs exit 2 with one line naming the input and the problem.
#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "tests/support/cli_runner.h"
#include "tests/support/test_paths.h"
#include "vision/core/json.h"

namespace sv {
namespace {

namespace fs = std::filesystem;

class FrameInputsTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::ScratchDir();
    const test::CliRun r = test::RunCli({"synth", "--out", Recording(), "--frames", "3", "--seed", "7"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    // A folder of foreign images: two of the recording's frames under other names, and one of
    // another size (it gets the pinhole stand-in).
    fs::create_directories(Images());
    const cv::Mat a = cv::imread((fs::path(Recording()) / "frames" / "000000.png").string());
    const cv::Mat b = cv::imread((fs::path(Recording()) / "frames" / "000001.png").string());
    ASSERT_FALSE(a.empty());
    cv::Mat small;
    cv::resize(b, small, cv::Size(), 0.5, 0.5, cv::INTER_AREA);
    ASSERT_TRUE(cv::imwrite((fs::path(Images()) / "shot10.png").string(), a));
    ASSERT_TRUE(cv::imwrite((fs::path(Images()) / "shot2.png").string(), b));
    ASSERT_TRUE(cv::imwrite((fs::path(Images()) / "small.jpg").string(), small));
    fs::create_directories(dir_->path() / "empty");
    test::WriteText(dir_->path() / "notes.txt", "not a video\n");
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static std::string Recording() { return (dir_->path() / "rec").string(); }
  static std::string Images() { return (dir_->path() / "images").string(); }
  static std::string Path(const std::string& name) { return (dir_->path() / name).string(); }
  static test::ScratchDir* dir_;
};
test::ScratchDir* FrameInputsTest::dir_ = nullptr;

// The detections file's lines as JSON objects.
std::vector<vision::Json> ReadLines(const std::string& path) {
  std::vector<vision::Json> out;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    auto j = vision::Json::Parse(line);
    EXPECT_TRUE(j.ok()) << j.error();
    if (j.ok()) out.push_back(j.value());
  }
  return out;
}

std::string Name(const vision::Json& j) {
  return j.Find("name") && j.Find("name")->is_string() ? j.Find("name")->as_string() : "?";
}
bool PoseKnown(const vision::Json& j) { return j.Find("pose_known") && j.Find("pose_known")->as_bool(); }

TEST_F(FrameInputsTest, DetectOnAnImageFolderNamesEachImageAndHasNoPose) {
  const std::string out = Path("folder.jsonl");
  const test::CliRun r = test::RunCli({"detect", Images(), "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("3 frames (image folder, no pose)"), std::string::npos) << r.out;
  const auto lines = ReadLines(out);
  ASSERT_EQ(lines.size(), 3u);
  // Natural name order, as the GUI lists them.
  EXPECT_EQ(Name(lines[0]), "shot2.png");
  EXPECT_EQ(Name(lines[1]), "shot10.png");
  EXPECT_EQ(Name(lines[2]), "small.jpg");
  for (const auto& l : lines) EXPECT_FALSE(PoseKnown(l)) << Name(l);
  // The rendered frames show the field: its boundary is found without a pose too.
  const vision::Json* fb = lines[1].Find("field_boundary");
  ASSERT_NE(fb, nullptr);
  EXPECT_TRUE(fb->Find("found") && fb->Find("found")->as_bool());

  // --camera: the recording's own camera for the images of its size; --hfov-deg for the others.
  const test::CliRun cam =
      test::RunCli({"detect", Images(), "--out", Path("cam.jsonl"), "--camera",
                    (fs::path(Recording()) / "camera.yaml").string(), "--hfov-deg", "90", "--quiet"});
  ASSERT_EQ(cam.exit_code, 0) << cam.err;
  EXPECT_TRUE(cam.out.empty()) << cam.out;
  EXPECT_EQ(ReadLines(Path("cam.jsonl")).size(), 3u);
}

TEST_F(FrameInputsTest, DetectOnARecordingKeepsItsPoses) {
  const std::string out = Path("rec.jsonl");
  const test::CliRun r = test::RunCli({"detect", Recording(), "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto lines = ReadLines(out);
  ASSERT_EQ(lines.size(), 3u);
  for (const auto& l : lines) EXPECT_TRUE(PoseKnown(l)) << Name(l);
  // And evaluate still takes them.
  const test::CliRun e = test::RunCli({"evaluate", Recording(), "--detections", out});
  EXPECT_EQ(e.exit_code, 0) << e.err;
}

TEST_F(FrameInputsTest, DetectOnAVideo) {
  const std::string video = Path("clip.avi");
  {
    const cv::Mat a = cv::imread((fs::path(Recording()) / "frames" / "000000.png").string());
    cv::VideoWriter w(video, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10.0, a.size());
    if (!w.isOpened()) GTEST_SKIP() << "no MJPG writer in this OpenCV build";
    for (int i = 0; i < 2; ++i) w.write(a);
  }
  const test::CliRun r = test::RunCli({"detect", video, "--out", Path("video.jsonl")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto lines = ReadLines(Path("video.jsonl"));
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(Name(lines[0]), "clip.avi#0");
  EXPECT_FALSE(PoseKnown(lines[0]));
  const test::CliRun b = test::RunCli({"bench", video, "--json"});
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_NE(b.out.find("\"frames\":2"), std::string::npos) << b.out;
}

TEST_F(FrameInputsTest, BenchAndOverlayTakeImageFolders) {
  const test::CliRun b = test::RunCli({"bench", Images(), "--json", "--frames", "2"});
  ASSERT_EQ(b.exit_code, 0) << b.err;
  auto j = vision::Json::Parse(b.out);
  ASSERT_TRUE(j.ok()) << j.error() << b.out;
  ASSERT_NE(j->Find("frames"), nullptr);
  EXPECT_EQ(j->Find("frames")->as_number(), 2.0);
  const test::CliRun all = test::RunCli({"bench", Images(), "--json"});
  ASSERT_EQ(all.exit_code, 0) << all.err;
  EXPECT_EQ(vision::Json::Parse(all.out).value().Find("frames")->as_number(), 3.0);

  const test::CliRun o = test::RunCli({"overlay", Images(), "--out", Path("overlay"), "--config",
                                       (test::SourceDir() / "resources" / "configs" / "bitbots_yoeo.yaml").string()});
  ASSERT_EQ(o.exit_code, 0) << o.err;
  for (const char* f : {"shot2.png", "shot10.png", "small.png"})
    EXPECT_TRUE(fs::is_regular_file(dir_->path() / "overlay" / f)) << f;
}

TEST_F(FrameInputsTest, BadInputsExitWithTwoAndNameTheInput) {
  for (const std::string command : {"detect", "bench", "overlay"}) {
    std::vector<std::string> tail;
    if (command != "bench") tail = {"--out", Path(command + ".out")};
    auto with = [&](std::vector<std::string> args) {
      args.insert(args.begin(), command);
      args.insert(args.end(), tail.begin(), tail.end());
      return args;
    };
    test::ExpectUsageError(with({Path("absent")}), "absent: no such file or folder");
    test::ExpectUsageError(with({Path("empty")}), "empty: no images");
    test::ExpectUsageError(with({Path("notes.txt")}), "notes.txt: cannot open as a video");
    test::ExpectUsageError(with({"camera:0"}), "not a camera");
    test::ExpectUsageError(with({Images(), "--camera", Path("absent.yaml")}), "absent.yaml");
    test::ExpectUsageError(with({Images(), "--hfov-deg", "0"}), "--hfov-deg");
    test::ExpectUsageError(with({Images(), "--config", Path("none.yaml")}), "none.yaml");
    test::ExpectUsageError(with({}), "expected one recording, image folder or video");
  }
}

}  // namespace
}  // namespace sv
