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

TEST(JsonTest, ANumberPastTheRangeOfADoubleIsAnError) {
  // JSON has no infinity; 1e999 must not parse into one.
  for (const char* text : {"[1e999]", "{\"x\": -1e999}"}) {
    auto j = Json::Parse(text);
    ASSERT_FALSE(j.ok()) << text;
    EXPECT_NE(j.error().find("out of range"), std::string::npos) << j.error();
  }
  auto small = Json::Parse("[1e-999, 1e308]");  // underflow is a zero, not an error
  ASSERT_TRUE(small.ok()) << small.error();
  EXPECT_EQ(small->as_array()[0].as_number(), 0.0);
}

}  // namespace
}  // namespace sv::vision
