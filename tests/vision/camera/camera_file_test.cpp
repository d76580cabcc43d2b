#include "vision/camera/camera_file.h"

#include <fstream>

#include <gtest/gtest.h>
#include <opencv2/core/persistence.hpp>

#include "tests/support/test_paths.h"
#include "vision/camera/camera.h"
#include "vision/core/atomic_file.h"

namespace sv::vision {
namespace {

using test::ScratchDir;
using test::WriteText;

void ExpectSameCamera(const CameraModel& a, const CameraModel& b) {
  EXPECT_EQ(a.image_size(), b.image_size());
  EXPECT_EQ(a.fx(), b.fx());
  EXPECT_EQ(a.fy(), b.fy());
  EXPECT_EQ(a.cx(), b.cx());
  EXPECT_EQ(a.cy(), b.cy());
  EXPECT_EQ(a.distortion_model(), b.distortion_model());
  EXPECT_EQ(a.parameters().distortion, b.parameters().distortion);
}

TEST(CameraFileTest, OpenCvFileRoundTripsExactly) {
  ScratchDir dir;
  const CameraModel cam = DefaultWideAngleCamera();
  CalibrationRecord rec;
  rec.board_width = 9;
  rec.board_height = 6;
  rec.square_size = 0.025;
  rec.avg_reprojection_error = 0.231;
  rec.per_view_reprojection_errors = {0.2, 0.25, 0.19};
  ASSERT_TRUE(WriteCameraFile(dir / "cam.yaml", cam, rec).ok());
  auto back = ReadCameraFile(dir / "cam.yaml");
  ASSERT_TRUE(back.ok()) << back.error();
  ExpectSameCamera(cam, back->camera);
  EXPECT_EQ(back->format, CameraFileFormat::kOpenCv);
  EXPECT_EQ(back->record.board_width, 9);
  EXPECT_EQ(back->record.board_height, 6);
  EXPECT_EQ(back->record.square_size, 0.025);
  EXPECT_EQ(back->record.avg_reprojection_error, 0.231);
  EXPECT_EQ(back->record.per_view_reprojection_errors, rec.per_view_reprojection_errors);
}

TEST(CameraFileTest, ReadsOpenCvSampleLayoutWrittenByFileStorage) {
  // As OpenCV's calibration sample writes it (cv::FileStorage), 5 coefficients as a column.
  ScratchDir dir;
  {
    cv::FileStorage fs((dir / "sample.yml").string(), cv::FileStorage::WRITE);
    fs << "calibration_time" << "Sun Dec 13 10:00:00 2026";
    fs << "nr_of_frames" << 20 << "image_width" << 640 << "image_height" << 480;
    fs << "board_width" << 9 << "board_height" << 6 << "square_size" << 0.03;
    fs << "flags" << 0;
    fs << "camera_matrix" << (cv::Mat_<double>(3, 3) << 500, 0, 319.5, 0, 501, 239.5, 0, 0, 1);
    fs << "distortion_coefficients" << (cv::Mat_<double>(5, 1) << -0.2, 0.05, 0.001, -0.002, 0.0);
    fs << "avg_reprojection_error" << 0.3;
  }
  auto f = ReadCameraFile(dir / "sample.yml");
  ASSERT_TRUE(f.ok()) << f.error();
  EXPECT_EQ(f->camera.fx(), 500);
  EXPECT_EQ(f->camera.cy(), 239.5);
  EXPECT_EQ(f->camera.parameters().distortion.size(), 5u);
  EXPECT_EQ(f->record.nr_of_frames, 20);
  EXPECT_EQ(DistortionModelName(f->camera), "plumb_bob");
}

TEST(CameraFileTest, ReadsRosCameraInfo) {
  const std::string ros =
      "image_width: 640\n"
      "image_height: 480\n"
      "camera_name: head_camera\n"
      "camera_matrix:\n  rows: 3\n  cols: 3\n  data: [316.8, 0, 321.4, 0, 316.2, 238.3, 0, 0, 1]\n"
      "distortion_model: rational_polynomial\n"
      "distortion_coefficients:\n  rows: 1\n  cols: 8\n"
      "  data: [0.557334509, 0.043037609, 0.00021, -0.00034, 0.000247071964, 0.908203834, 0.151834717, 0.00347300114]\n"
      "rectification_matrix:\n  rows: 3\n  cols: 3\n  data: [1, 0, 0, 0, 1, 0, 0, 0, 1]\n"
      "projection_matrix:\n  rows: 3\n  cols: 4\n  data: [316.8, 0, 321.4, 0, 0, 316.2, 238.3, 0, 0, 0, 1, 0]\n";
  auto f = ParseCameraFile(ros, "head.yaml");
  ASSERT_TRUE(f.ok()) << f.error();
  EXPECT_EQ(f->format, CameraFileFormat::kRosCameraInfo);
  ExpectSameCamera(f->camera, DefaultWideAngleCamera());
}

TEST(CameraFileTest, RosExportReadsBack) {
  ScratchDir dir;
  for (const std::vector<double>& d : {std::vector<double>{0.1, -0.02, 0.001, 0.0005},
                                       std::vector<double>{0.1, -0.02, 0.001, 0.0005, 0.003},
                                       DefaultWideAngleCamera().parameters().distortion}) {
    CameraParameters p = DefaultWideAngleCamera().parameters();
    p.distortion = d;
    const CameraModel cam(p);
    ASSERT_TRUE(WriteRosCameraInfo(dir / "ros.yaml", cam, "head").ok());
    auto back = ReadCameraFile(dir / "ros.yaml");
    ASSERT_TRUE(back.ok()) << back.error();
    EXPECT_EQ(back->format, CameraFileFormat::kRosCameraInfo);
    EXPECT_EQ(back->camera.fx(), cam.fx());
    for (size_t i = 0; i < d.size(); ++i) EXPECT_EQ(back->camera.coefficients()[i], d[i]);
  }
  // The export is plain YAML that any YAML reader takes: no OpenCV directive or tags.
  std::ifstream in(dir / "ros.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text.find("%YAML"), std::string::npos);
  EXPECT_EQ(text.find("!!"), std::string::npos);
  EXPECT_NE(text.find("distortion_model: rational_polynomial"), std::string::npos);
}

// OpenCV's 4 pinhole coefficients (k1 k2 p1 p2) read as plumb_bob's 5 with k3 = 0, so that the
// OpenCV file and the ROS export (5 for plumb_bob) read back as one camera (camera_file_fuzzer
// found a 4-coefficient file whose ROS export read back as another).
TEST(CameraFileTest, FourPinholeCoefficientsReadAsFiveWithZeroK3) {
  ScratchDir dir;
  WriteText(dir / "four.yaml",
            "%YAML:1.0\n---\nimage_width: 640\nimage_height: 480\ncamera_matrix: !!opencv-matrix\n   rows: 3\n"
            "   cols: 3\n   dt: d\n   data: [ 316.8, 0, 321.4, 0, 316.2, 238.3, 0, 0, 1 ]\n"
            "distortion_coefficients: !!opencv-matrix\n   rows: 1\n   cols: 4\n   dt: d\n"
            "   data: [ 0.5, 0.9, 0.15, 0.0035 ]\n");
  auto four = ReadCameraFile(dir / "four.yaml");
  ASSERT_TRUE(four.ok()) << four.error();
  EXPECT_EQ(four->camera.parameters().distortion, (std::vector<double>{0.5, 0.9, 0.15, 0.0035, 0.0}));
  ASSERT_TRUE(WriteRosCameraInfo(dir / "ros.yaml", four->camera, "head").ok());
  auto ros = ReadCameraFile(dir / "ros.yaml");
  ASSERT_TRUE(ros.ok()) << ros.error();
  EXPECT_EQ(FormatOpenCvCameraFile(ros->camera), FormatOpenCvCameraFile(four->camera));
}

TEST(CameraFileTest, FisheyeModelRoundTrips) {
  ScratchDir dir;
  CameraParameters p = DefaultWideAngleCamera().parameters();
  p.model = DistortionModel::kFisheye;
  p.distortion = {0.01, -0.003, 0.0004, -0.0001};
  const CameraModel cam(p);
  ASSERT_TRUE(WriteCameraFile(dir / "fe.yaml", cam).ok());
  auto back = ReadCameraFile(dir / "fe.yaml");
  ASSERT_TRUE(back.ok()) << back.error();
  ExpectSameCamera(cam, back->camera);
}

struct BadCase {
  std::string text;
  const char* expect;  // a fragment of the one-line message
};

TEST(CameraFileTest, BadFilesGiveOneLineErrorsNamingFileAndField) {
  const std::string k = "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   data: [300, 0, 320, 0, 300, 240, 0, 0, 1]\n";
  const std::string d = "distortion_coefficients: !!opencv-matrix\n   rows: 5\n   cols: 1\n   dt: d\n   data: [0, 0, 0, 0, 0]\n";
  const std::string head = "%YAML:1.0\n---\nimage_width: 640\nimage_height: 480\n";
  const std::vector<BadCase> cases = {
      {"", "empty file"},
      {"%YAML:1.0\n---\nimage_width: [1, 2\n", "not valid YAML"},
      {(head + d), "camera_matrix: missing"},
      {(head + k), "distortion_coefficients: missing"},
      {("%YAML:1.0\n---\nimage_height: 480\n" + k + d), "image_width: missing"},
      {("%YAML:1.0\n---\nimage_width: abc\nimage_height: 480\n" + k + d), "image_width: expected an integer"},
      {("%YAML:1.0\n---\nimage_width: -640\nimage_height: 480\n" + k + d), "image_width: must be in"},
      {(head + "camera_matrix: !!opencv-matrix\n   rows: 2\n   cols: 3\n   dt: d\n   data: [300, 0, 320, 0, 300, 240]\n" + d),
       "camera_matrix: expected a 3x3 matrix, got 2x3"},
      {(head + "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   data: [-300, 0, 320, 0, 300, 240, 0, 0, 1]\n" + d),
       "fx must be a positive"},
      {(head + "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   data: [300, 5, 320, 0, 300, 240, 0, 0, 1]\n" + d),
       "camera_matrix: expected the form"},
      {(head + k + "distortion_coefficients: !!opencv-matrix\n   rows: 3\n   cols: 1\n   dt: d\n   data: [0, 0, 0]\n"),
       "distortion_coefficients: expected 4, 5, 8, 12 or 14 numbers, got 3"},
      {(head + k + d + "distortion_model: kannala\n"), "distortion_model: expected"},
      {(head + k + d + "focal_length: 3\n"), "focal_length: unknown key"},
      {(head + k + "distortion_coefficients: !!opencv-matrix\n   rows: 8\n   cols: 1\n   dt: d\n   data: [0, 0, 0, 0, 0, 0, 0, 0]\ndistortion_model: plumb_bob\n"),
       "plumb_bob takes 4 or 5"},
  };
  for (const BadCase& c : cases) {
    auto f = ParseCameraFile(c.text, "bad.yaml");
    ASSERT_FALSE(f.ok()) << c.text;
    EXPECT_EQ(f.error().rfind("bad.yaml: ", 0), 0u) << f.error();
    EXPECT_NE(f.error().find(c.expect), std::string::npos) << "got: " << f.error() << "\nwanted: " << c.expect;
    EXPECT_EQ(f.error().find('\n'), std::string::npos) << f.error();
  }
}

TEST(CameraFileTest, MissingFileAndFolderAreNamed) {
  ScratchDir dir;
  auto f = ReadCameraFile(dir / "nope.yaml");
  ASSERT_FALSE(f.ok());
  EXPECT_NE(f.error().find("nope.yaml: no such file"), std::string::npos) << f.error();
  f = ReadCameraFile(dir.path());
  ASSERT_FALSE(f.ok());
  EXPECT_NE(f.error().find("is a folder"), std::string::npos);
  WriteText(dir / "bin.yaml", std::string("\x89PNG\r\n\x1a\n\0\0\0", 12));
  f = ReadCameraFile(dir / "bin.yaml");
  ASSERT_FALSE(f.ok());
  EXPECT_NE(f.error().find("bin.yaml"), std::string::npos);
}

TEST(CameraFileTest, FailedSaveLeavesThePreviousFileIntact) {
  ScratchDir dir;
  const CameraModel cam = DefaultWideAngleCamera();
  ASSERT_TRUE(WriteCameraFile(dir / "cam.yaml", cam).ok());
  const auto before = ReadWholeFile(dir / "cam.yaml").value();
  // Saving into a folder that does not exist fails cleanly and touches nothing.
  const Status s = WriteCameraFile(dir / "missing" / "cam.yaml", cam);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.error().find("does not exist"), std::string::npos) << s.error();
  EXPECT_EQ(ReadWholeFile(dir / "cam.yaml").value(), before);
  // No temporary files are left behind by a successful save either.
  ASSERT_TRUE(WriteCameraFile(dir / "cam.yaml", cam).ok());
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) files += e.is_regular_file();
  EXPECT_EQ(files, 1);
}

}  // namespace
}  // namespace sv::vision
