// OpenFrameSource: each kind of input becomes the right source, and bad inputs are clear errors
// with a code the GUI can translate.
#include "vision/io/open_frame_source.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "tests/support/test_paths.h"
#include "vision/synth/synth_recording.h"

namespace sv::vision {
namespace {

TEST(OpenFrameSourceTest, ARecordingFolderComesWithItsCameraAndIsSeekable) {
  test::ScratchDir dir;
  SynthOptions o;
  o.out = dir / "rec";
  o.frames = 3;
  o.lightings = {Lighting::kNormal};
  ASSERT_TRUE(WriteSynthRecording(o).ok());
  auto in = OpenFrameSource((dir / "rec").string());
  ASSERT_TRUE(in.ok()) << in.error();
  EXPECT_EQ(in->kind, InputKind::kRecording);
  ASSERT_TRUE(in->camera.has_value());
  EXPECT_EQ(in->camera->image_size(), o.camera.image_size());
  EXPECT_EQ(in->source->FrameCount(), 3);
  Frame f;
  ASSERT_TRUE(in->source->Seek(2));
  ASSERT_EQ(in->source->Read(f).status, ReadStatus::kFrame);
  EXPECT_EQ(f.index, 2);
  EXPECT_TRUE(f.has_pose);
}

TEST(OpenFrameSourceTest, AFolderOfImagesAndAVideo) {
  test::ScratchDir dir;
  std::filesystem::create_directory(dir / "imgs");
  cv::imwrite((dir / "imgs/a.png").string(), cv::Mat(8, 8, CV_8UC3, cv::Scalar::all(9)));
  OpenInputOptions options;
  options.loop = true;
  auto in = OpenFrameSource((dir / "imgs").string(), options);
  ASSERT_TRUE(in.ok()) << in.error();
  EXPECT_EQ(in->kind, InputKind::kImageFolder);
  EXPECT_FALSE(in->camera.has_value());
  Frame f;
  for (int i = 0; i < 3; ++i) ASSERT_EQ(in->source->Read(f).status, ReadStatus::kFrame);  // loops

  const std::string video = (dir / "clip.avi").string();
  {
    cv::VideoWriter w(video, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 25.0, cv::Size(32, 24));
    if (!w.isOpened()) GTEST_SKIP() << "this OpenCV build cannot write MJPG AVI";
    for (int i = 0; i < 4; ++i) w.write(cv::Mat(24, 32, CV_8UC3, cv::Scalar::all(50)));
  }
  in = OpenFrameSource(video);
  ASSERT_TRUE(in.ok()) << in.error();
  EXPECT_EQ(in->kind, InputKind::kVideo);
  EXPECT_EQ(in->source->FrameCount(), 4);
}

TEST(OpenFrameSourceTest, ACameraIsOpenedLazilyAndSaysItIsConnecting) {
  auto in = OpenFrameSource("camera:/dev/video-not-here");
  ASSERT_TRUE(in.ok()) << in.error();
  EXPECT_EQ(in->kind, InputKind::kCamera);
  EXPECT_EQ(in->device, "/dev/video-not-here");
  EXPECT_FALSE(in->source->seekable());
  Frame f;
  const ReadResult r = in->source->Read(f);
  EXPECT_EQ(r.status, ReadStatus::kRetryLater);
  EXPECT_NE(r.message.find("/dev/video-not-here"), std::string::npos) << r.message;
  EXPECT_TRUE(IsCameraInput("/dev/video0"));
  EXPECT_EQ(OpenFrameSource("camera:3")->device, "/dev/video3");
}

TEST(OpenFrameSourceTest, BadInputsAreErrorsWithACodeAndTheInputNamed) {
  test::ScratchDir dir;
  auto missing = OpenFrameSource((dir / "nothing").string());
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.failure().code, ErrorCode::kNoSuchFile);
  EXPECT_EQ(missing.failure().args.at(0), (dir / "nothing").string());
  std::filesystem::create_directory(dir / "empty");
  auto empty = OpenFrameSource((dir / "empty").string());
  ASSERT_FALSE(empty.ok());
  EXPECT_EQ(empty.failure().code, ErrorCode::kNoImages);
  EXPECT_NE(empty.error().find("no images"), std::string::npos);
  test::WriteText(dir / "notes.txt", "not a video");
  auto text = OpenFrameSource((dir / "notes.txt").string());
  ASSERT_FALSE(text.ok());
  EXPECT_EQ(text.failure().code, ErrorCode::kCannotOpenVideo);
  EXPECT_FALSE(OpenFrameSource("").ok());
}

}  // namespace
}  // namespace sv::vision
