#include "vision/geometry/robot_config.h"

#include <gtest/gtest.h>

#include "tests/support/test_paths.h"

namespace sv::vision {
namespace {

TEST(RobotConfigTest, RoundTripsAndLayersOverDefaults) {
  test::ScratchDir dir;
  RobotConfig c;
  c.description.torso_height_m = 0.47;
  c.offset.translation_m = {0.01, -0.02, 0.005};
  c.offset.rotation_rad = {0.01, 0.02, -0.03};
  ASSERT_TRUE(WriteRobotConfig(dir / "robot.yaml", c).ok());
  auto back = ReadRobotConfig(dir / "robot.yaml");
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back->description.torso_height_m, 0.47);
  EXPECT_EQ(back->offset.translation_m, c.offset.translation_m);
  EXPECT_EQ(back->offset.rotation_rad, c.offset.rotation_rad);

  // A file that sets one key keeps every other default.
  auto partial = ParseRobotConfig("torso_height_m: 0.5\n", "partial.yaml");
  ASSERT_TRUE(partial.ok()) << partial.error();
  EXPECT_EQ(partial->description.torso_height_m, 0.5);
  EXPECT_EQ(partial->description.neck_in_torso_m, RobotDescription{}.neck_in_torso_m);
}

TEST(RobotConfigTest, BadKeysAreNamed) {
  auto r = ParseRobotConfig("torso_hieght_m: 0.5\n", "r.yaml");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error(), "r.yaml: torso_hieght_m: unknown key");
  r = ParseRobotConfig("neck_in_torso_m: [0, 0]\n", "r.yaml");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().find("neck_in_torso_m: expected 3 numbers, got 2"), std::string::npos) << r.error();
  r = ParseRobotConfig("offset_rotation_rad: [0, 0, 2]\n", "r.yaml");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().find("offset_rotation_rad"), std::string::npos);
  r = ParseRobotConfig("torso_height_m: 5\n", "r.yaml");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().find("torso_height_m: must be in"), std::string::npos) << r.error();
}

}  // namespace
// Found by tests/fuzz/robot_config_fuzzer (its seed partial_quoted_name.yaml): a name with a quote
// was accepted, and the file saved from it could not be read back.
TEST(RobotConfigTest, ANameThatCannotBeWrittenBackIsRefused) {
  for (const char* text : {"robot_name: \"nao \\\"v6\\\"\"\n", "robot_name: \"back\\\\slash\"\n", "robot_name: 'it\"s'\n"}) {
    auto c = ParseRobotConfig(text, "r.yaml");
    if (c.ok()) {
      auto back = ParseRobotConfig(FormatRobotConfig(c.value()), "written.yaml");
      EXPECT_TRUE(back.ok()) << text << " was accepted, but what is written from it does not read back: " << back.error();
    } else {
      EXPECT_NE(c.error().find("r.yaml: robot_name"), std::string::npos) << c.error();
    }
  }
  auto plain = ParseRobotConfig("robot_name: \"nao v6\"\n", "r.yaml");
  ASSERT_TRUE(plain.ok()) << plain.error();
  EXPECT_EQ(plain->description.name, "nao v6");
}

}  // namespace sv::vision
