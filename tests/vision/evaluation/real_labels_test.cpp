// Reading the real frames' labels: YOLO boxes (normalised centre and size to pixels, strict about
// malformed lines), the Bit-Bots segmentation masks (grey or equal colour channels, values 0..2,
// the image's size) and the datasets' layouts.
#include "vision/evaluation/real_labels.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "tests/support/test_paths.h"

namespace sv::vision {
namespace {

namespace fs = std::filesystem;

TEST(RealLabelsTest, YoloBoxesAreConvertedToPixels) {
  test::ScratchDir dir;
  test::WriteText(dir / "a.txt", "1 0.5 0.25 0.1 0.5\n\n0 0 1 0.2 0.2\r\n");
  const auto boxes = ReadYoloLabels(dir / "a.txt", cv::Size(200, 100));
  ASSERT_TRUE(boxes.ok()) << boxes.error();
  ASSERT_EQ(boxes->size(), 2u);
  EXPECT_EQ((*boxes)[0].class_id, 1);
  EXPECT_DOUBLE_EQ((*boxes)[0].rect_px.x, 90.0);
  EXPECT_DOUBLE_EQ((*boxes)[0].rect_px.y, 0.0);
  EXPECT_DOUBLE_EQ((*boxes)[0].rect_px.width, 20.0);
  EXPECT_DOUBLE_EQ((*boxes)[0].rect_px.height, 50.0);
  // A box may reach past the border (centre on the corner).
  EXPECT_EQ((*boxes)[1].class_id, 0);
  EXPECT_DOUBLE_EQ((*boxes)[1].rect_px.x, -20.0);
  EXPECT_DOUBLE_EQ((*boxes)[1].rect_px.y, 90.0);
  // An empty file is a frame without objects.
  test::WriteText(dir / "empty.txt", "");
  const auto none = ReadYoloLabels(dir / "empty.txt", cv::Size(200, 100));
  ASSERT_TRUE(none.ok()) << none.error();
  EXPECT_TRUE(none->empty());
}

TEST(RealLabelsTest, MalformedYoloLinesAreErrorsNamingFileAndLine) {
  test::ScratchDir dir;
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"0 0.5 0.5 0.1\n", "five numbers"},        {"0 0.5 0.5 0.1 0.1 7\n", "five numbers"},
      {"ball 0.5 0.5 0.1 0.1\n", "five numbers"}, {"1.5 0.5 0.5 0.1 0.1\n", "class"},
      {"-1 0.5 0.5 0.1 0.1\n", "class"},          {"0 0.5 0.5 -0.1 0.1\n", "negative"},
      {"0 nan 0.5 0.1 0.1\n", "five numbers"},  // the stream takes no nan
  };
  for (const auto& [text, why] : bad) {
    test::WriteText(dir / "l.txt", "0 0.5 0.5 0.1 0.1\n" + text);
    const auto r = ReadYoloLabels(dir / "l.txt", cv::Size(100, 100));
    ASSERT_FALSE(r.ok()) << text;
    EXPECT_NE(r.error().find("l.txt:2:"), std::string::npos) << r.error();
    EXPECT_NE(r.error().find(why), std::string::npos) << r.error();
  }
  const auto missing = ReadYoloLabels(dir / "none.txt", cv::Size(100, 100));
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().find("none.txt"), std::string::npos);
}

TEST(RealLabelsTest, SegmentationMasksKeepTheirClassValues) {
  test::ScratchDir dir;
  cv::Mat grey = cv::Mat::zeros(20, 30, CV_8U);
  grey(cv::Rect(0, 10, 30, 10)).setTo(kSegmentationField);
  grey(cv::Rect(0, 14, 30, 2)).setTo(kSegmentationLines);
  ASSERT_TRUE(cv::imwrite((dir / "grey.png").string(), grey));
  cv::Mat colour;
  cv::cvtColor(grey, colour, cv::COLOR_GRAY2BGR);
  ASSERT_TRUE(cv::imwrite((dir / "colour.png").string(), colour));
  for (const char* name : {"grey.png", "colour.png"}) {
    const auto m = ReadSegmentationMask(dir / name, grey.size());
    ASSERT_TRUE(m.ok()) << m.error();
    ASSERT_EQ(m->type(), CV_8UC1);
    EXPECT_EQ(cv::countNonZero(*m != grey), 0) << name;
  }
  // Wrong size, a value past 2, channels that differ: errors naming the file.
  const auto size = ReadSegmentationMask(dir / "grey.png", cv::Size(31, 20));
  ASSERT_FALSE(size.ok());
  EXPECT_NE(size.error().find("grey.png"), std::string::npos);
  EXPECT_NE(size.error().find("does not match"), std::string::npos);
  cv::Mat bad = grey.clone();
  bad.at<uchar>(3, 4) = 255;
  ASSERT_TRUE(cv::imwrite((dir / "bad.png").string(), bad));
  const auto value = ReadSegmentationMask(dir / "bad.png", grey.size());
  ASSERT_FALSE(value.ok());
  EXPECT_NE(value.error().find("value 255 at (4, 3)"), std::string::npos) << value.error();
  colour.at<cv::Vec3b>(0, 0) = cv::Vec3b(0, 1, 0);
  ASSERT_TRUE(cv::imwrite((dir / "mixed.png").string(), colour));
  const auto mixed = ReadSegmentationMask(dir / "mixed.png", grey.size());
  ASSERT_FALSE(mixed.ok());
  EXPECT_NE(mixed.error().find("channels differ"), std::string::npos) << mixed.error();
}

TEST(RealLabelsTest, DatasetsAreListedWithTheirLabelFiles) {
  test::ScratchDir dir;
  const cv::Mat img = cv::Mat::zeros(8, 8, CV_8UC3);
  // Bit-Bots layout.
  const fs::path bb = dir / "bb";
  fs::create_directories(bb / "images");
  fs::create_directories(bb / "labels");
  fs::create_directories(bb / "yoeo_segmentations");
  for (const char* stem : {"f10", "f2"}) {
    ASSERT_TRUE(cv::imwrite((bb / "images" / (std::string(stem) + ".png")).string(), img));
    test::WriteText(bb / "labels" / (std::string(stem) + ".txt"), "");
    ASSERT_TRUE(
        cv::imwrite((bb / "yoeo_segmentations" / (std::string(stem) + ".png")).string(), cv::Mat::zeros(8, 8, CV_8U)));
  }
  const auto frames = ListRealFrames(bb, RealDataset::kBitBots);
  ASSERT_TRUE(frames.ok()) << frames.error();
  ASSERT_EQ(frames->size(), 2u);
  EXPECT_EQ((*frames)[0].image.filename(), "f2.png");  // natural order
  EXPECT_EQ((*frames)[1].labels, bb / "labels" / "f10.txt");
  EXPECT_EQ((*frames)[1].segmentation, bb / "yoeo_segmentations" / "f10.png");
  fs::remove(bb / "yoeo_segmentations" / "f2.png");
  const auto no_mask = ListRealFrames(bb, RealDataset::kBitBots);
  ASSERT_FALSE(no_mask.ok());
  EXPECT_NE(no_mask.error().find("f2.png"), std::string::npos) << no_mask.error();
  // MSL layout: images anywhere below, labels beside them, no masks.
  const fs::path msl = dir / "msl";
  fs::create_directories(msl / "day" / "r5");
  ASSERT_TRUE(cv::imwrite((msl / "day" / "r5" / "a.jpg").string(), img));
  test::WriteText(msl / "day" / "r5" / "a.txt", "0 0.5 0.5 0.1 0.1\n");
  const auto m = ListRealFrames(msl, RealDataset::kMsl);
  ASSERT_TRUE(m.ok()) << m.error();
  ASSERT_EQ(m->size(), 1u);
  EXPECT_EQ((*m)[0].labels, msl / "day" / "r5" / "a.txt");
  EXPECT_TRUE((*m)[0].segmentation.empty());
  // A Bit-Bots listing of the MSL folder, a missing folder, an image without labels.
  EXPECT_FALSE(ListRealFrames(msl, RealDataset::kBitBots).ok());
  EXPECT_FALSE(ListRealFrames(dir / "absent", RealDataset::kMsl).ok());
  fs::remove(msl / "day" / "r5" / "a.txt");
  const auto unlabelled = ListRealFrames(msl, RealDataset::kMsl);
  ASSERT_FALSE(unlabelled.ok());
  EXPECT_NE(unlabelled.error().find("no label file"), std::string::npos) << unlabelled.error();
}

TEST(RealLabelsTest, DatasetNamesAndClassMaps) {
  EXPECT_EQ(ParseRealDataset("bitbots").value(), RealDataset::kBitBots);
  EXPECT_EQ(ParseRealDataset("msl").value(), RealDataset::kMsl);
  EXPECT_FALSE(ParseRealDataset("spl").ok());
  EXPECT_EQ(ClassMapOf(RealDataset::kBitBots).goal_post, 1);
  EXPECT_EQ(ClassMapOf(RealDataset::kBitBots).robot, 2);
  EXPECT_EQ(ClassMapOf(RealDataset::kMsl).goal_post, 4);
  EXPECT_EQ(ClassMapOf(RealDataset::kMsl).robot, 1);
}

}  // namespace
}  // namespace sv::vision
