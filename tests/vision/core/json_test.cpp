#include "vision/core/json.h"

#include <gtest/gtest.h>

namespace sv::vision {
namespace {

TEST(JsonTest, RoundTripsAndKeepsKeyOrder) {
  Json j = Json::MakeObject();
  j.Set("b", 1);
  j.Set("a", Json::ArrayOf(std::vector<double>{0.5, -2.25, 1e-12}));
  j.Set("s", "line\n\"quoted\"");
  j.Set("n", Json());
  j.Set("t", true);
  const std::string text = j.Dump();
  EXPECT_EQ(text.rfind("{\"b\":1,\"a\":[0.5,-2.25,1e-12]", 0), 0u) << text;
  auto back = Json::Parse(text);
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back->Dump(), text);
  EXPECT_EQ(back->Find("s")->as_string(), "line\n\"quoted\"");
  EXPECT_TRUE(back->Find("n")->is_null());
  EXPECT_EQ(Json::Parse(j.Dump(2))->Dump(), text);
}

TEST(JsonTest, ErrorsSayWhere) {
  auto r = Json::Parse("{\"a\": [1, 2,]}");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().find("line 1, column 13"), std::string::npos) << r.error();
  EXPECT_FALSE(Json::Parse("").ok());
  EXPECT_FALSE(Json::Parse("{} x").ok());
  EXPECT_FALSE(Json::Parse("\"abc").ok());
  EXPECT_FALSE(Json::Parse("01x").ok());
}

TEST(JsonTest, NonFiniteNumbersBecomeNull) {
  Json j = Json::MakeArray();
  j.Push(std::numeric_limits<double>::infinity());
  EXPECT_EQ(j.Dump(), "[null]");
}

}  // namespace
}  // namespace sv::vision
