#include "vision/io/file_sources.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "tests/support/test_paths.h"
#include "vision/io/v4l2_camera_source.h"

namespace sv::vision {
namespace {

TEST(FileSourcesTest, NaturalOrder) {
  EXPECT_TRUE(NaturalLess("frame2.png", "frame10.png"));
  EXPECT_FALSE(NaturalLess("frame10.png", "frame2.png"));
  EXPECT_TRUE(NaturalLess("a.png", "b.png"));
  EXPECT_TRUE(NaturalLess("f002.png", "f10.png"));
  EXPECT_FALSE(NaturalLess("x", "x"));
}

TEST(FileSourcesTest, ImageFolderReadsInNaturalOrderWithStampsAndPoses) {
  test::ScratchDir dir;
  for (int i : {10, 2, 1}) cv::imwrite((dir / ("frame" + std::to_string(i) + ".png")).string(), cv::Mat(8, 8, CV_8UC3, cv::Scalar(i, 0, 0)));
  test::WriteText(dir / "notes.txt", "not an image");
  FileSourceOptions o;
  o.fps = 10.0;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(0, 0, 0.8);
  o.poses = std::make_shared<FixedPoseSource>(pose);
  auto src = ImageFolderSource::Open(dir.path(), o);
  ASSERT_TRUE(src.ok()) << src.error();
  Frame f;
  std::vector<int> order;
  while ((*src)->Read(f).status == ReadStatus::kFrame) {
    order.push_back(f.bgr.at<cv::Vec3b>(0, 0)[0]);
    EXPECT_NEAR(f.stamp_s, 0.1 * (order.size() - 1), 1e-12);
    EXPECT_EQ(f.ego_from_camera.translation().z(), 0.8);
  }
  EXPECT_EQ(order, (std::vector<int>{1, 2, 10}));
}

TEST(FileSourcesTest, CorruptImageIsABadFrameAndReadingGoesOn) {
  test::ScratchDir dir;
  cv::imwrite((dir / "a.png").string(), cv::Mat(8, 8, CV_8UC3, cv::Scalar::all(1)));
  test::WriteText(dir / "b.png", "garbage");
  cv::imwrite((dir / "c.png").string(), cv::Mat(8, 8, CV_8UC1, cv::Scalar::all(3)));  // grey becomes BGR
  auto src = ImageFolderSource::Open(dir.path());
  ASSERT_TRUE(src.ok());
  Frame f;
  EXPECT_EQ((*src)->Read(f).status, ReadStatus::kFrame);
  const ReadResult bad = (*src)->Read(f);
  EXPECT_EQ(bad.status, ReadStatus::kBadFrame);
  EXPECT_NE(bad.message.find("b.png: cannot decode image"), std::string::npos) << bad.message;
  ASSERT_EQ((*src)->Read(f).status, ReadStatus::kFrame);
  EXPECT_EQ(f.bgr.type(), CV_8UC3);
  EXPECT_EQ((*src)->Read(f).status, ReadStatus::kEnd);
}

TEST(FileSourcesTest, MissingOrEmptyFolderIsAClearError) {
  test::ScratchDir dir;
  auto src = ImageFolderSource::Open(dir / "nope");
  ASSERT_FALSE(src.ok());
  EXPECT_NE(src.error().find("no such folder"), std::string::npos);
  src = ImageFolderSource::Open(dir.path());
  ASSERT_FALSE(src.ok());
  EXPECT_NE(src.error().find("no images"), std::string::npos);
}

TEST(FileSourcesTest, LoopStartsAgain) {
  test::ScratchDir dir;
  cv::imwrite((dir / "a.png").string(), cv::Mat(8, 8, CV_8UC3, cv::Scalar::all(1)));
  FileSourceOptions o;
  o.loop = true;
  auto src = ImageFolderSource::Open(dir.path(), o);
  ASSERT_TRUE(src.ok());
  Frame f;
  for (int i = 0; i < 5; ++i) EXPECT_EQ((*src)->Read(f).status, ReadStatus::kFrame);
}

TEST(FileSourcesTest, ImageFolderSeeksToAFrameAndStampsFollowThePosition) {
  test::ScratchDir dir;
  for (int i = 0; i < 5; ++i) cv::imwrite((dir / ("f" + std::to_string(i) + ".png")).string(), cv::Mat(8, 8, CV_8UC3, cv::Scalar(i, 0, 0)));
  FileSourceOptions o;
  o.fps = 10.0;
  auto src = ImageFolderSource::Open(dir.path(), o);
  ASSERT_TRUE(src.ok());
  ASSERT_EQ((*src)->FrameCount(), 5);
  EXPECT_TRUE((*src)->seekable());
  ASSERT_TRUE((*src)->Seek(3));
  Frame f;
  ASSERT_EQ((*src)->Read(f).status, ReadStatus::kFrame);
  EXPECT_EQ(f.index, 3);
  EXPECT_EQ(f.bgr.at<cv::Vec3b>(0, 0)[0], 3);
  EXPECT_NEAR(f.stamp_s, 0.3, 1e-12);
  ASSERT_TRUE((*src)->Seek(0));
  ASSERT_EQ((*src)->Read(f).status, ReadStatus::kFrame);
  EXPECT_EQ(f.index, 0);
  EXPECT_FALSE((*src)->Seek(5));   // past the end: no change
  EXPECT_FALSE((*src)->Seek(-1));
  ASSERT_EQ((*src)->Read(f).status, ReadStatus::kFrame);
  EXPECT_EQ(f.index, 1);
}

TEST(FileSourcesTest, VideoFileRoundTrip) {
  test::ScratchDir dir;
  const std::string path = (dir / "clip.avi").string();
  {
    cv::VideoWriter w(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 25.0, cv::Size(64, 48));
    if (!w.isOpened()) GTEST_SKIP() << "this OpenCV build cannot write MJPG AVI";
    for (int i = 0; i < 12; ++i) w.write(cv::Mat(48, 64, CV_8UC3, cv::Scalar(i * 20, 100, 50)));
  }
  auto src = VideoFileSource::Open(path);
  ASSERT_TRUE(src.ok()) << src.error();
  Frame f;
  int n = 0;
  double last = -1;
  while ((*src)->Read(f).status == ReadStatus::kFrame) {
    EXPECT_EQ(f.bgr.size(), cv::Size(64, 48));
    EXPECT_GT(f.stamp_s, last);
    last = f.stamp_s;
    ++n;
  }
  EXPECT_EQ(n, 12);
  // Seekable: the container states its frame count.
  ASSERT_EQ((*src)->FrameCount(), 12);
  ASSERT_TRUE((*src)->Seek(7));
  ASSERT_EQ((*src)->Read(f).status, ReadStatus::kFrame);
  EXPECT_EQ(f.index, 7);
  EXPECT_NEAR(f.bgr.at<cv::Vec3b>(0, 0)[0], 140, 12);  // frame 7's blue (MJPG is lossy)
  EXPECT_FALSE((*src)->Seek(12));
  test::WriteText(dir / "fake.avi", "not a video");
  auto bad = VideoFileSource::Open(dir / "fake.avi");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().find("fake.avi"), std::string::npos);
}

// A video that ends well before the frame count its container gives (a copy cut short) says so
// once, as a frame that cannot be read, then ends; a whole one just ends.
TEST(FileSourcesTest, AVideoCutShortSaysSoOnceThenEnds) {
  test::ScratchDir dir;
  const std::string path = (dir / "clip.avi").string();
  {
    // Noise, so that the frames and not the header make up most of the file.
    cv::Mat noise(240, 320, CV_8UC3);
    cv::randu(noise, cv::Scalar::all(0), cv::Scalar::all(255));
    cv::VideoWriter w(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 25.0, noise.size());
    if (!w.isOpened()) GTEST_SKIP() << "this OpenCV build cannot write MJPG AVI";
    for (int i = 0; i < 20; ++i) w.write(noise);
  }
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  test::WriteText(dir / "cut.avi", bytes.substr(0, bytes.size() * 4 / 10));
  auto src = VideoFileSource::Open(dir / "cut.avi");
  ASSERT_TRUE(src.ok()) << src.error();
  Frame f;
  int frames = 0;
  ReadResult r;
  while ((r = (*src)->Read(f)).status == ReadStatus::kFrame) ++frames;
  EXPECT_LT(frames, 10);
  ASSERT_EQ(r.status, ReadStatus::kBadFrame);
  EXPECT_NE(r.message.find("cut.avi: ends after " + std::to_string(frames) + " of the 20 frames its container gives"),
            std::string::npos)
      << r.message;
  EXPECT_EQ((*src)->Read(f).status, ReadStatus::kEnd);
}

TEST(V4l2CameraSourceTest, MissingDeviceIsAClearErrorNotACrash) {
  V4l2CameraOptions o;
  o.device = "/dev/video-does-not-exist";
  auto cam = V4l2CameraSource::Open(o);
  ASSERT_FALSE(cam.ok());
  EXPECT_NE(cam.error().find("/dev/video-does-not-exist: no such camera device"), std::string::npos) << cam.error();
  o.device = "/dev/null";  // a character device, but not a camera
  cam = V4l2CameraSource::Open(o);
  ASSERT_FALSE(cam.ok());
  EXPECT_NE(cam.error().find("/dev/null"), std::string::npos);
  EXPECT_EQ(V4l2DevicePath("3"), "/dev/video3");
  o.width = 5;
  cam = V4l2CameraSource::Open(o);
  ASSERT_FALSE(cam.ok());
  EXPECT_NE(cam.error().find("width"), std::string::npos);
}

}  // namespace
}  // namespace sv::vision
