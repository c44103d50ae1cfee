// The small JSON reader and writer `aslc run` uses for the files its runs
// exchange (driver/Json.h).
#include "driver/Json.h"

#include <gtest/gtest.h>

#include <sstream>

namespace aslc::driver {
namespace {

std::string written(const Json& json) {
  std::ostringstream out;
  writeJson(out, json);
  return out.str();
}

TEST(Json, ReadsTheHarnessStatistics) {
  auto stats = parseJson(R"({"status":1,"reasoning_cycles":280,"phases_ns":{"belief_update":{"count":280,"avg":31.8}}})");
  ASSERT_TRUE(stats);
  EXPECT_EQ(stats->number("status"), 1.0);
  EXPECT_EQ(stats->number("reasoning_cycles"), 280.0);
  const Json* phase = stats->find("phases_ns")->find("belief_update");
  ASSERT_NE(phase, nullptr);
  EXPECT_DOUBLE_EQ(*phase->number("avg"), 31.8);
  EXPECT_EQ(stats->find("missing"), nullptr);
  EXPECT_FALSE(stats->number("phases_ns"));  // not a number
}

TEST(Json, ReadsArraysBooleansNullAndEscapes) {
  auto v = parseJson(R"( {"path": [[19, 6], [15, 6]], "ok": true, "no": false, "none": null, "s": "a\"b\\c\u00e9\n"} )");
  ASSERT_TRUE(v);
  const auto& path = std::get<Json::Array>(v->find("path")->value);
  ASSERT_EQ(path.size(), 2u);
  EXPECT_EQ(std::get<double>(std::get<Json::Array>(path[1].value)[0].value), 15.0);
  EXPECT_TRUE(std::get<bool>(v->find("ok")->value));
  EXPECT_FALSE(std::get<bool>(v->find("no")->value));
  EXPECT_TRUE(std::holds_alternative<std::nullptr_t>(v->find("none")->value));
  EXPECT_EQ(std::get<std::string>(v->find("s")->value), "a\"b\\c\xc3\xa9\n");
}

TEST(Json, RefusesWhatIsNotOneValue) {
  for (const char* bad : {"", "{", "[1,]", "{\"a\" 1}", "{\"a\":1} x", "tru", "\"open", "[1 2]", "{1:2}"}) {
    EXPECT_FALSE(parseJson(bad)) << bad;
  }
  std::string deep(1000, '[');
  deep += std::string(1000, ']');
  EXPECT_FALSE(parseJson(deep));  // nesting is limited, not a stack overflow
}

TEST(Json, WritesIntegersAsIntegersAndKeepsMemberOrder) {
  Json o{Json::Object{}};
  o.set("b", Json{2.0});
  o.set("a", Json{0.5});
  o.set("b", Json{3.0});  // replaces, keeps its place
  o.set("s", Json{std::string("q\"\n")});
  o.set("p", Json{Json::Array{Json{1.0}, Json{-2.0}}});
  EXPECT_EQ(written(o), "{\n  \"b\": 3,\n  \"a\": 0.5,\n  \"s\": \"q\\\"\\u000a\",\n  \"p\": [1, -2]\n}");
}

TEST(Json, WhatItWritesItReadsBack) {
  auto v = parseJson(R"({"maze":"m.txt","reached_goal":true,"path":[[0,0],[0,3]],"phases":{"x":{"avg":12.25}}})");
  ASSERT_TRUE(v);
  auto again = parseJson(written(*v));
  ASSERT_TRUE(again);
  EXPECT_EQ(written(*again), written(*v));
  EXPECT_DOUBLE_EQ(*again->find("phases")->find("x")->number("avg"), 12.25);
}

}  // namespace
}  // namespace aslc::driver
