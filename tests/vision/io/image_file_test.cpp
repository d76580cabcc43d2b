#include "vision/io/image_file.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "tests/support/test_paths.h"

namespace sv::vision {
namespace {

std::string Bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A whole PNG and JPEG read; cut short, each is refused by name before the decoder sees it (so
// libpng and libjpeg print nothing); a missing, empty or garbage file says which it is.
TEST(ImageFileTest, WholeImagesReadAndTruncatedOnesAreRefusedWithTheReason) {
  test::ScratchDir dir;
  const cv::Mat image(48, 64, CV_8UC3, cv::Scalar(10, 120, 200));
  for (const std::string ext : {".png", ".jpg"}) {
    const auto whole = dir / ("whole" + ext), cut = dir / ("cut" + ext);
    ASSERT_TRUE(cv::imwrite(whole.string(), image));
    auto read = ReadImageFile(whole);
    ASSERT_TRUE(read.ok()) << read.error();
    EXPECT_EQ(read->size(), image.size());
    const std::string bytes = Bytes(whole);
    test::WriteText(cut, bytes.substr(0, bytes.size() - 3));
    auto refused = ReadImageFile(cut);
    ASSERT_FALSE(refused.ok());
    EXPECT_EQ(refused.error(), cut.string() + (ext == ".png" ? ": truncated PNG (it ends before its IEND chunk)"
                                                             : ": truncated JPEG (it ends before its EOI marker)"));
  }
  EXPECT_NE(ReadImageFile(dir / "absent.png").error().find("no such file"), std::string::npos);
  test::WriteText(dir / "empty.png", "");
  EXPECT_EQ(ReadImageFile(dir / "empty.png").error(), (dir / "empty.png").string() + ": empty file");
  test::WriteText(dir / "garbage.png", "not an image");
  EXPECT_EQ(ReadImageFile(dir / "garbage.png").error(), (dir / "garbage.png").string() + ": cannot decode image");
}

}  // namespace
}  // namespace sv::vision
