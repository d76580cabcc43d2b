// Boards: the --board forms, the point layouts (OpenCV's, so its tools agree), and the pattern the
// renderer and the printer draw (the same ChArUco board OpenCV draws).
#include "calibration/board.h"

#include <gtest/gtest.h>

#include <opencv2/aruco/charuco.hpp>
#include <opencv2/imgproc.hpp>

#include "calibration/board_pattern.h"

namespace sv::calibration {
namespace {

TEST(BoardTest, TheBoardFormsParse) {
  auto plain = ParseBoardSpec("9x6");
  ASSERT_TRUE(plain.ok()) << plain.error();
  EXPECT_EQ(plain->kind, BoardKind::kChessboard);
  EXPECT_EQ(plain->grid, cv::Size(9, 6));
  EXPECT_EQ(ParseBoardSpec("chessboard:7x5")->grid, cv::Size(7, 5));
  EXPECT_EQ(ParseBoardSpec("circles:4x11")->kind, BoardKind::kCircles);
  EXPECT_EQ(ParseBoardSpec("acircles:4x11")->kind, BoardKind::kAsymmetricCircles);
  const auto charuco = ParseBoardSpec("charuco:7x5");
  ASSERT_TRUE(charuco.ok());
  EXPECT_EQ(charuco->kind, BoardKind::kCharuco);
  EXPECT_EQ(charuco->point_grid(), cv::Size(6, 4));
  EXPECT_EQ(charuco->Name(), "charuco:7x5");
  EXPECT_TRUE(charuco->Check());
  for (const char* bad : {"9", "x6", "9x", "1x6", "101x6", "9x6x2", "squares:9x6", "charuco:2x5", "chessboard:", "9 x 6"}) {
    const auto r = ParseBoardSpec(bad);
    EXPECT_FALSE(r.ok()) << bad;
    EXPECT_NE(r.error().find(bad), std::string::npos) << r.error();
  }
}

TEST(BoardTest, ChecksNameTheBadField) {
  BoardSpec b;
  std::string why;
  b.kind = BoardKind::kCharuco;
  b.grid = {7, 5};
  b.marker_size_m = 0.0;
  EXPECT_FALSE(b.Check(&why));
  EXPECT_NE(why.find("marker_size_m"), std::string::npos);
  b.marker_size_m = 0.02;
  b.dictionary = "DICT_NONE";
  EXPECT_FALSE(b.Check(&why));
  EXPECT_NE(why.find("dictionary"), std::string::npos);
  b.dictionary = "DICT_4X4_50";
  b.grid = {12, 10};  // 60 markers
  EXPECT_FALSE(b.Check(&why));
  EXPECT_NE(why.find("holds 50 markers"), std::string::npos) << why;
  b.dictionary = "DICT_4X4_100";
  EXPECT_TRUE(b.Check(&why)) << why;
  BoardSpec chess;
  chess.marker_size_m = 0.01;
  EXPECT_FALSE(chess.Check(&why));
  EXPECT_NE(why.find("only ChArUco"), std::string::npos);
  EXPECT_EQ(ArucoDictionaryId("DICT_APRILTAG_36h11"), cv::aruco::DICT_APRILTAG_36h11);
  EXPECT_EQ(ArucoDictionaryNames().size(), 21u);
}

TEST(BoardTest, PointLayoutsAreOpenCvs) {
  BoardSpec acircles;
  acircles.kind = BoardKind::kAsymmetricCircles;
  acircles.grid = {4, 11};
  acircles.square_size_m = 0.02;
  const auto a = acircles.ObjectPoints();
  ASSERT_EQ(a.size(), 44u);
  // OpenCV's calibration sample: ((2 j + i % 2) s, i s) for row i, column j.
  EXPECT_FLOAT_EQ(a[1 * 4 + 2].x, (2 * 2 + 1) * 0.02f);
  EXPECT_FLOAT_EQ(a[1 * 4 + 2].y, 1 * 0.02f);
  BoardSpec charuco;
  charuco.kind = BoardKind::kCharuco;
  charuco.grid = {5, 4};
  charuco.square_size_m = 0.04;
  charuco.marker_size_m = 0.03;
  const BoardPattern pattern(charuco);
  const auto ours = charuco.ObjectPoints();
  ASSERT_EQ(ours.size(), pattern.charuco()->chessboardCorners.size());
  for (size_t i = 0; i < ours.size(); ++i) {
    EXPECT_NEAR(ours[i].x, pattern.charuco()->chessboardCorners[i].x, 1e-6) << i;
    EXPECT_NEAR(ours[i].y, pattern.charuco()->chessboardCorners[i].y, 1e-6) << i;
  }
  BoardView partial;
  partial.ids = {3, 0};
  partial.corners = {{1, 1}, {2, 2}};
  EXPECT_FALSE(partial.complete(charuco));
  EXPECT_FLOAT_EQ(partial.ObjectPoints(charuco)[0].x, ours[3].x);
  EXPECT_TRUE(CompleteView("v", {640, 480}, std::vector<cv::Point2f>(12)).complete(charuco));
}

// The pattern, sampled on OpenCV's drawing grid, is OpenCV's CharucoBoard::draw image: the same
// squares, the same markers, the same orientation (up to the pixels on edges).
TEST(BoardTest, TheChArUcoPatternIsTheBoardOpenCvDraws) {
  BoardSpec charuco;
  charuco.kind = BoardKind::kCharuco;
  charuco.grid = {5, 4};
  charuco.square_size_m = 0.04;
  charuco.marker_size_m = 0.03;
  const BoardPattern pattern(charuco);
  const int px_per_square = 80;  // markers of 60 px: cells of 10 px, on the pixel grid
  cv::Mat drawn;
  pattern.charuco()->draw(cv::Size(5 * px_per_square, 4 * px_per_square), drawn, 0, 1);
  int differ = 0;
  for (int v = 0; v < drawn.rows; ++v)
    for (int u = 0; u < drawn.cols; ++u) {
      const double shade = pattern.Shade((u + 0.5) * 0.04 / px_per_square, (v + 0.5) * 0.04 / px_per_square);
      if ((shade > 0.5) != (drawn.at<uint8_t>(v, u) > 127)) ++differ;
    }
  EXPECT_LT(differ, drawn.total() / 500) << differ << " of " << drawn.total() << " pixels differ";
  EXPECT_EQ(pattern.Shade(-0.01, 0.02), 1.0);  // white paper outside the outline
  EXPECT_EQ(pattern.Shade(0.02, 0.02), 0.0);   // square (0, 0) is black
}

TEST(BoardTest, CircleGridsAreBlackDiscsOnWhite) {
  BoardSpec circles;
  circles.kind = BoardKind::kCircles;
  circles.grid = {4, 3};
  circles.square_size_m = 0.02;
  const BoardPattern p(circles);
  EXPECT_EQ(p.Shade(0.02, 0.02), 0.0);                              // a centre
  EXPECT_EQ(p.Shade(0.02 + 0.0049, 0.02), 0.0);                     // inside the 5 mm radius
  EXPECT_EQ(p.Shade(0.02 + 0.0051, 0.02), 1.0);                     // just outside
  EXPECT_EQ(p.Shade(0.01, 0.01), 1.0);                              // between circles
}

}  // namespace
}  // namespace sv::calibration
