// Detections JSON lines (detections.h): a frame reads back the same, and a count or index that is
// no integer in its type's range is an error naming the field. Found while writing
// tests/fuzz/detections_fuzzer (reading the parser): such numbers were converted to integers
// unchecked, which is undefined behaviour.
#include "vision/percepts/detections.h"

#include <gtest/gtest.h>

namespace sv::vision {
namespace {

std::string OneFrame() {
  Detections d;
  d.frame_index = 4;
  d.frame_name = "frames/000004.png";
  LineDetection l;
  l.a_px = {10, 20};
  l.b_px = {200, 40};
  l.v_w = 12;
  l.v_g = 30;
  l.v_e = 2;
  l.probability = 0.5;
  d.lines.push_back(l);
  return ToJson(d).Dump();
}

std::string Replaced(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from << " in " << text;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

TEST(DetectionsTest, AFrameReadsBackTheSame) {
  const std::string line = OneFrame();
  auto back = DetectionsFromJson(Json::Parse(line).value());
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(ToJson(back.value()).Dump(), line);
}

TEST(DetectionsTest, IntegersOutOfRangeAreErrorsNamingTheField) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {Replaced(OneFrame(), "\"frame\":4", "\"frame\":1e300"), "frame: expected an integer"},
      {Replaced(OneFrame(), "\"frame\":4", "\"frame\":4.5"), "frame: expected an integer"},
      {Replaced(OneFrame(), "\"v_w\":12", "\"v_w\":3e9"), "lines[0].v_w: expected an integer"},
      {Replaced(OneFrame(), "\"v_e\":2", "\"v_e\":-1e19"), "lines[0].v_e: expected an integer"},
  };
  for (const auto& [text, says] : cases) {
    auto d = DetectionsFromJson(Json::Parse(text).value());
    ASSERT_FALSE(d.ok()) << text;
    EXPECT_NE(d.error().find(says), std::string::npos) << d.error();
  }
}

}  // namespace
}  // namespace sv::vision
