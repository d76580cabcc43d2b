#include "vision/core/yaml_io.h"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

namespace sv::vision {
namespace {

TEST(YamlIoTest, ReadsPlainYamlAndReportsUnknownKeys) {
  auto doc = YamlDocument::Parse("a: 1\nb: 2.5\nc: [1, 2, 3]\nnested:\n  x: 3\n", "t.yaml");
  ASSERT_TRUE(doc.ok()) << doc.error();
  YamlReader r(doc->root(), "t.yaml");
  int a = 0;
  double b = 0;
  std::vector<double> c;
  r.Get("a", a, 0, 10);
  r.Get("b", b);
  r.Get("c", c, {3});
  auto nested = r.Child("nested");
  ASSERT_TRUE(nested.has_value());
  int x = 0;
  nested->Get("x", x);
  r.Absorb(nested->Finish());
  EXPECT_TRUE(r.Finish().ok());
  EXPECT_EQ(a, 1);
  EXPECT_EQ(b, 2.5);
  EXPECT_EQ(c.size(), 3u);
  EXPECT_EQ(x, 3);

  YamlReader r2(doc->root(), "t.yaml");
  r2.Get("a", a);
  const Status s = r2.Finish();
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error(), "t.yaml: b: unknown key");
}

TEST(YamlIoTest, RangeAndTypeErrorsNameTheKey) {
  auto doc = YamlDocument::Parse("a: 11\nb: text\n", "t.yaml");
  ASSERT_TRUE(doc.ok());
  YamlReader r(doc->root(), "t.yaml");
  int a = 0;
  double b = 0;
  r.Get("a", a, 0, 10);
  r.Get("b", b);
  const Status s = r.Finish();
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error(), "t.yaml: a: must be in [0, 10], got 11");
  EXPECT_EQ(a, 0);  // untouched
}

TEST(YamlIoTest, ParseErrorsGiveTheLine) {
  auto doc = YamlDocument::Parse("a: 1\nb: [1, 2\n", "t.yaml");
  ASSERT_FALSE(doc.ok());
  EXPECT_EQ(doc.error().rfind("t.yaml: not valid YAML", 0), 0u) << doc.error();
}

// Found by tests/fuzz/camera_file_fuzzer (its seed edge_huge_matrix.yaml): OpenCV allocates an
// !!opencv-matrix's rows x cols before reading its data, so 200 bytes asked for 80 GB.
TEST(YamlIoTest, AMatrixWhoseSizeDisagreesWithItsDataIsRefusedBeforeOpenCvReadsIt) {
  const std::string huge = "m: !!opencv-matrix\n   rows: 100000\n   cols: 100000\n   dt: d\n   data: [ 1, 2, 3 ]\n";
  auto doc = YamlDocument::Parse(huge, "t.yaml");
  ASSERT_TRUE(doc.ok()) << doc.error();
  YamlReader r(doc->root(), "t.yaml");
  Eigen::MatrixXd m;
  r.GetMatrix("m", m, 3, 3);
  const Status s = r.Finish();
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().find("t.yaml: m: rows x cols differs from the number of data values"), std::string::npos) << s.error();
  YamlReader v(doc->root(), "t.yaml");
  std::vector<double> values;
  v.Get("m", values);
  EXPECT_FALSE(v.Finish().ok());
}

}  // namespace
}  // namespace sv::vision

namespace sv::vision {
namespace {

// OpenCV 4.6's YAML parser loops for ever when a line is indented less than the first key (found by
// robot_config_fuzzer: tests/fuzz/corpus/robot_config_fuzzer/opencv_yaml_hang.yaml). Such text is
// refused before OpenCV reads it; if the guard were gone, this test would never end.
TEST(YamlIoTest, TextThatWouldHangOpenCvsParserIsRefusedNamingTheLine) {
  for (const std::string& text : {std::string(" AML:1.0\n-r-\n-o\xc2" "bot\x8a_gus HumO#"), std::string(" a: 1\n-r\n-o"),
                                 std::string("%YAML:1.0\n  a: 1\n\n # note\n b: 2\n"),
                                 std::string("%Y&ML:[.0\n---%YAML:1.0\n-z)-\nrot_orso_m:")}) {
    auto doc = YamlDocument::Parse(text, "trap.yaml");
    ASSERT_FALSE(doc.ok());
    EXPECT_NE(doc.error().find("trap.yaml: line "), std::string::npos) << doc.error();
    EXPECT_TRUE(doc.error().find("indented less than the first key") != std::string::npos ||
                doc.error().find("text after the document marker ---") != std::string::npos)
        << doc.error();
  }
  // The third way to end the first document early: a "..." end marker with text after it. Each of
  // these hangs OpenCV 4.6 (tried with a time limit); the guard names the line.
  for (const auto& [text, line] : std::vector<std::pair<std::string, std::string>>{
           {"a: 1\n...\n-x\n-y\n", "line 3 follows the document end marker ..."},
           {"---\n...\n-x\n-y\n", "line 3 follows the document end marker ..."},
           {"- 1\n...\n-x\n-y\n", "line 3 follows the document end marker ..."},
           {"a: {b: 1}\n  ... -\n-x\n", "line 2 has text after the document end marker ..."},
           {"a: 1\n...-\n-y\n", "line 2 has text after the document end marker ..."}}) {
    auto doc = YamlDocument::Parse(text, "end.yaml");
    ASSERT_FALSE(doc.ok()) << text;
    EXPECT_EQ(doc.error(), "end.yaml: " + line);
  }
  // An end marker with nothing but comments after it is a whole document.
  EXPECT_TRUE(YamlDocument::Parse("a: 1\n...\n# done\n\n", "end.yaml").ok());
  // Indented continuation lines, comments and directives are fine.
  EXPECT_EQ(YamlParserTrap("%YAML:1.0\n---\n# c\na: [1,\n   2]\nb:\n  c: 3\n"), "");
  EXPECT_EQ(YamlParserTrap("  a: 1\n  b: 2\n"), "");
  EXPECT_EQ(YamlParserTrap("%YAML:1.0\n--- \na: 1\n"), "");
  EXPECT_TRUE(YamlDocument::Parse("%YAML:1.0\n---\na: [1,\n   2]\nb:\n  c: 3\n", "fine.yaml").ok());
}

}  // namespace
}  // namespace sv::vision

namespace sv::vision {
namespace {

// robot_config_fuzzer found a config with "-0." whose written form "-0" read back as the integer 0,
// so a second write differed from the first: FormatDouble keeps the sign of zero.
TEST(YamlIoTest, FormattedNumbersReadBackAsTheSameDouble) {
  for (const double v : {-0.0, 0.0, 1.2, -0.45000000000000001, 1e-300, -1e300, 3.0}) {
    auto doc = YamlDocument::Parse("a: " + FormatDouble(v) + "\n", "n.yaml");
    ASSERT_TRUE(doc.ok()) << doc.error();
    YamlReader r(doc->root(), "n.yaml");
    double back = 7;
    r.Get("a", back);
    ASSERT_TRUE(r.Finish().ok()) << FormatDouble(v);
    EXPECT_EQ(back, v) << FormatDouble(v);
    EXPECT_EQ(std::signbit(back), std::signbit(v)) << FormatDouble(v);
    EXPECT_EQ(FormatDouble(back), FormatDouble(v));
  }
}

}  // namespace
}  // namespace sv::vision
