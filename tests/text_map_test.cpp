// The text map format: a good file, the shipped maps, and malformed files
// each giving one message with the file and line.
#include <gtest/gtest.h>

#include <string>

#include "rbfnav/base/error.hpp"
#include "rbfnav/world/text_map.hpp"

namespace rbfnav {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_text_map(text, "bad.map");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(TextMap, ParsesEveryDirective) {
  const MapSpec m = parse_text_map(
      "# a comment\r\nname demo\r\nbounds 0 0 10 8\ntarget 9 7  # trailing comment\n"
      "rect 1 1 2 2\ncircle 5 5 1\npolygon 6 1 8 1 7 3\n\n",
      "demo.map");
  EXPECT_EQ(m.name, "demo");
  EXPECT_EQ(m.target, (Vec2{9, 7}));
  EXPECT_EQ(m.world->bounds().hi, (Vec2{10, 8}));
  EXPECT_TRUE(m.world->blocked({1.5, 1.5}));
  EXPECT_TRUE(m.world->blocked({5, 5.5}));
  EXPECT_TRUE(m.world->blocked({7, 2}));
  EXPECT_FALSE(m.world->blocked({3, 3}));
}

TEST(TextMap, MalformedFilesNameTheLine) {
  EXPECT_EQ(error_of("bounds 0 0 10 10\ntarget 1 1\nrect 1 2 3\n"),
            "bad.map:3: 'rect' takes 4 numbers (X0 Y0 X1 Y1), got 3");
  EXPECT_EQ(error_of("bounds 0 0 10 10\ntarget 1 x\n"),
            "bad.map:2: expected a number for target, got 'x'");
  EXPECT_EQ(error_of("bounds 0 0 10 10\ntarget 1 1\nsquare 1 1 2\n"),
            "bad.map:3: unknown directive 'square' (expected name, bounds, target, rect, circle or polygon)");
  EXPECT_EQ(error_of("bounds 0 0 10 10\ntarget 5 5\ncircle 5 5 1\n"),
            "bad.map:2: target is inside the obstacle of line 3");
  EXPECT_EQ(error_of("bounds 0 0 10 10\ntarget 11 5\n"), "bad.map:2: target is outside the bounds");
  EXPECT_EQ(error_of("target 1 1\n"), "bad.map: no 'bounds' line");
  EXPECT_EQ(error_of("bounds 0 0 10 10\n"), "bad.map: no 'target' line");
  EXPECT_EQ(error_of("bounds 0 0 10 10\ntarget 1 1\ncircle 5 5 -1\n"),
            "bad.map:3: 'circle' radius must be > 0");
  EXPECT_EQ(error_of("bounds 0 0 10 10\ntarget 1 1\npolygon 2 2 4 4 4 2 2 4\n"),
            "bad.map:3: 'polygon' edges cross: the polygon must be simple");
  EXPECT_EQ(error_of("bounds 0 0 10 10\ntarget 1 1\npolygon 2 2 4 4 4\n"),
            "bad.map:3: 'polygon' needs pairs of numbers X Y, got an odd count");
  EXPECT_EQ(error_of("bounds 10 0 0 10\n"), "bad.map:1: 'bounds' needs X0 < X1 and Y0 < Y1");
  EXPECT_EQ(error_of("bounds 0 0 10 10\nbounds 0 0 10 10\n"), "bad.map:2: 'bounds' given twice");
}

TEST(TextMap, MissingFile) {
  EXPECT_THROW(load_text_map("/nonexistent/none.map"), InputError);
}

TEST(TextMap, ShippedMapsLoad) {
  for (const char* name : {"env1", "env2", "env3"}) {
    const MapSpec m = load_text_map(std::string(RBFNAV_TEST_MAPS_DIR) + "/" + name + ".map");
    EXPECT_EQ(m.name, name);
    EXPECT_FALSE(m.world->blocked(m.target));
  }
}

}  // namespace
}  // namespace rbfnav
