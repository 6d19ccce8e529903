// MovingAI and ROS map files: the shipped benchmark maps load with the right
// geometry, variants of real files are accepted, and malformed files end
// with one message naming the file, the line and what is wrong.
#include <gtest/gtest.h>

#include <png.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "rbfnav/base/error.hpp"
#include "rbfnav/world/map_loader.hpp"
#include "rbfnav/world/movingai_map.hpp"
#include "rbfnav/world/ros_map.hpp"

namespace rbfnav {
namespace {

namespace fs = std::filesystem;

class TempDir {
 public:
  TempDir() : path_(fs::temp_directory_path() / ("rbfnav_maps_" + std::to_string(::getpid()) + "_" + std::to_string(counter_++))) {
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  std::string write(const std::string& name, const std::string& content) const {
    const fs::path p = path_ / name;
    std::ofstream(p, std::ios::binary) << content;
    return p.string();
  }
  const fs::path& path() const { return path_; }

 private:
  static inline int counter_ = 0;
  fs::path path_;
};

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

fs::path shared_maps() { return fs::path(RBFNAV_SHARED_MAPS_DIR); }

#define SKIP_WITHOUT_SHARED_MAPS()                                                                     \
  if (!fs::is_directory(shared_maps()))                                                                \
  GTEST_SKIP() << "benchmark maps not found at " << shared_maps() << " (set RBFNAV_SHARED_MAPS_DIR)"

TEST(MovingAiMap, ReadsCellsWithXTheColumnAndYTheRow) {
  TempDir d;
  // CRLF, no final newline, every cell character.
  const std::string path = d.write("t.map", "type octile\r\nheight 2\r\nwidth 4\r\nmap\r\n.GS@\r\nOTW.");
  const auto g = load_movingai_grid(path);
  EXPECT_EQ(g->width(), 4);
  EXPECT_EQ(g->height(), 2);
  EXPECT_FALSE(g->cell_blocked(0, 0));
  EXPECT_FALSE(g->cell_blocked(1, 0));
  EXPECT_FALSE(g->cell_blocked(2, 0));
  EXPECT_TRUE(g->cell_blocked(3, 0));
  EXPECT_TRUE(g->cell_blocked(0, 1));
  EXPECT_TRUE(g->cell_blocked(2, 1));
  EXPECT_FALSE(g->cell_blocked(3, 1));
  EXPECT_TRUE(g->blocked({3.5, 0.5}));
  EXPECT_FALSE(g->blocked({3.5, 1.5}));
  const auto scaled = load_movingai_grid(path, 0.5);
  EXPECT_EQ(scaled->bounds().hi, (Vec2{2.0, 1.0}));
}

TEST(MovingAiMap, MalformedFilesNameTheLine) {
  TempDir d;
  EXPECT_EQ(error_of([&] { load_movingai_grid(d.write("a.map", "type octile\nheight 2\nwidth 3\nmap\n...\n..\n")); }),
            (d.path() / "a.map").string() + ":6: row 2 has 2 cells, the header says width 3");
  EXPECT_EQ(error_of([&] { load_movingai_grid(d.write("b.map", "type octile\nheight 2\nwidth 3\nmap\n...\n.x.\n")); }),
            (d.path() / "b.map").string() +
                ":6: unknown cell character 'x' in column 2 (passable: . G S; blocked: @ O T W)");
  EXPECT_EQ(error_of([&] { load_movingai_grid(d.write("c.map", "type octile\nheight 3\nwidth 3\nmap\n...\n")); }),
            (d.path() / "c.map").string() + ":6: missing row 2 of 3");
  EXPECT_EQ(error_of([&] { load_movingai_grid(d.write("e.map", "type octile\nheight two\nwidth 3\nmap\n")); }),
            (d.path() / "e.map").string() + ":2: expected a non-negative integer for height, got 'two'");
  EXPECT_EQ(error_of([&] { load_movingai_grid(d.write("f.map", "type octile\nheigth 2\n")); }),
            (d.path() / "f.map").string() +
                ":2: bad header line 'heigth 2': expected 'type NAME', 'height H', 'width W' or 'map'");
  EXPECT_EQ(error_of([&] { load_movingai_grid(d.write("g.map", "type octile\nheight 1\nwidth 1\nmap\n.\n..\n")); }),
            (d.path() / "g.map").string() + ":6: more rows than the header's height 1");
}

TEST(MovingAiScenario, ReadsBothStylesAndRejectsBadLines) {
  TempDir d;
  const auto p = load_movingai_scenario(
      d.write("s.scen", "version 1\r\n0\tmaps/dao/x.map\t4\t2\t0\t0\t3\t1\t3.41421\r\n1 x.map 4 2 1 0 2 0 1.00000000"));
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].map, "maps/dao/x.map");
  EXPECT_EQ(p[0].goal, (Cell{3, 1}));
  EXPECT_DOUBLE_EQ(p[0].optimal_length, 3.41421);
  EXPECT_EQ(p[1].optimal_text, "1.00000000");
  EXPECT_EQ(p[1].line, 3);
  EXPECT_EQ(error_of([&] { load_movingai_scenario(d.write("b.scen", "version 1\n0 x.map 4 2 0 0 3\n")); }),
            (d.path() / "b.scen").string() +
                ":2: expected 9 fields (bucket map width height start-x start-y goal-x goal-y optimal-length), got 7");
  EXPECT_EQ(error_of([&] { load_movingai_scenario(d.write("c.scen", "version 2\n")); }),
            (d.path() / "c.scen").string() + ":1: expected 'version 1' as the first line, got 'version 2'");
  const auto g = load_movingai_grid(d.write("x.map", "type octile\nheight 2\nwidth 4\nmap\n...@\n....\n"));
  const auto bad = load_movingai_scenario(d.write("d.scen", "version 1\n0 x.map 4 2 3 0 0 0 3\n"));
  EXPECT_EQ(error_of([&] { check_scenario_against(bad, *g, "d.scen"); }),
            "d.scen:2: cell (3, 0) is blocked or outside the map");
}

TEST(MovingAiMap, EveryShippedMapLoads) {
  SKIP_WITHOUT_SHARED_MAPS();
  const std::pair<const char*, int> maps[] = {{"arena", 49},          {"lak303d", 194},     {"Berlin_0_256", 256},
                                              {"random512-10-0", 512}, {"maze512-32-9", 512}, {"Boston_0_1024", 1024}};
  for (const auto& [name, side] : maps) {
    const MapSpec m = load_map(name);
    const auto* g = dynamic_cast<const GridWorld*>(m.world.get());
    ASSERT_NE(g, nullptr) << name;
    EXPECT_EQ(g->width(), side) << name;
    EXPECT_EQ(g->height(), side) << name;
    EXPECT_FALSE(m.world->blocked(m.target)) << name;
    EXPECT_GT(g->free_cells(), static_cast<std::size_t>(side) * side / 4) << name;
  }
}

std::string pgm(int w, int h, const std::vector<unsigned char>& px) {
  std::string s = "P5\n# test\n" + std::to_string(w) + " " + std::to_string(h) + "\n255\n";
  s.append(px.begin(), px.end());
  return s;
}

// A PNG that declares width x height pixels and holds almost none: its
// header chunk, an empty compressed stream and the end (the reader must
// refuse it from the header alone).
std::string png_header_only(std::uint32_t width, std::uint32_t height) {
  auto crc32 = [](const std::string& bytes) {
    std::uint32_t c = 0xffffffffu;
    for (const unsigned char b : bytes) {
      c ^= b;
      for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
    }
    return c ^ 0xffffffffu;
  };
  auto be32 = [](std::uint32_t v) {
    return std::string{static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8),
                       static_cast<char>(v)};
  };
  auto chunk = [&](const std::string& type, const std::string& data) {
    return be32(static_cast<std::uint32_t>(data.size())) + type + data + be32(crc32(type + data));
  };
  const std::string ihdr = be32(width) + be32(height) + std::string{8, 0, 0, 0, 0};  // 8-bit grey
  const std::string empty_zlib("\x78\x01\x01\x00\x00\xff\xff\x00\x00\x00\x01", 11);  // no bytes at all
  return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) + chunk("IDAT", empty_zlib) + chunk("IEND", "");
}

TEST(RosMap, TrinaryImageWithOriginAndRowsUpsideDown) {
  TempDir d;
  // Top row: free, occupied; bottom row: unknown (205), free.
  d.write("m.pgm", pgm(2, 2, {254, 0, 205, 254}));
  const auto g = load_ros_map(d.write("m.yaml",
                                      "image: m.pgm\nresolution: 0.5\norigin: [-1.0, 2.0, 0.0]\nnegate: 0\n"
                                      "occupied_thresh: 0.65\nfree_thresh: 0.196\n"));
  EXPECT_EQ(g->bounds().lo, (Vec2{-1.0, 2.0}));
  EXPECT_EQ(g->bounds().hi, (Vec2{0.0, 3.0}));
  // Grid row j = 1 is the image's top row.
  EXPECT_FALSE(g->cell_blocked(0, 1));
  EXPECT_TRUE(g->cell_blocked(1, 1));
  EXPECT_TRUE(g->cell_blocked(0, 0));  // unknown counts as blocked
  EXPECT_FALSE(g->cell_blocked(1, 0));
  EXPECT_FALSE(g->blocked({-0.75, 2.75}));
  EXPECT_TRUE(g->blocked({-0.25, 2.75}));
  // negate: white is occupied.
  const auto n = load_ros_map(d.write("n.yaml",
                                      "image: m.pgm\nresolution: 0.5\norigin: [0, 0, 0]\nnegate: 1\n"
                                      "occupied_thresh: 0.65\nfree_thresh: 0.196\n"));
  EXPECT_TRUE(n->cell_blocked(0, 1));
  EXPECT_FALSE(n->cell_blocked(1, 1));
}

TEST(RosMap, ReadsPngImages) {
  TempDir d;
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  image.width = 3;
  image.height = 1;
  image.format = PNG_FORMAT_GRAY;
  const unsigned char px[3] = {255, 0, 255};
  const std::string png_path = (d.path() / "m.png").string();
  ASSERT_TRUE(png_image_write_to_file(&image, png_path.c_str(), 0, px, 0, nullptr));
  const auto g = load_ros_map(d.write("m.yaml",
                                      "image: m.png\nresolution: 1\norigin: [0, 0, 0]\nnegate: 0\n"
                                      "occupied_thresh: 0.65\nfree_thresh: 0.25\nmode: trinary\n"));
  EXPECT_FALSE(g->cell_blocked(0, 0));
  EXPECT_TRUE(g->cell_blocked(1, 0));
  EXPECT_FALSE(g->cell_blocked(2, 0));
}

TEST(RosMap, MalformedFilesNameTheKey) {
  TempDir d;
  d.write("m.pgm", pgm(1, 1, {254}));
  const std::string ok_rest = "resolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.2\n";
  const std::string y = (d.path() / "y.yaml").string();
  d.write("y.yaml", "image: missing.pgm\n" + ok_rest);
  EXPECT_EQ(error_of([&] { load_ros_map(y); }), y + ":1: image file " + (d.path() / "missing.pgm").string() + " not found");
  d.write("y.yaml", "image: m.pgm\nresolution: fine\norigin: [0, 0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.2\n");
  EXPECT_EQ(error_of([&] { load_ros_map(y); }), y + ":2: key 'resolution' must be a number (metres per pixel)");
  d.write("y.yaml", "image: m.pgm\nresolution: 1e308\norigin: [0, 0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.2\n");
  EXPECT_EQ(error_of([&] { load_ros_map(y); }),
            y + ":2: key 'resolution' must be from 1e-06 to 1000 metres per pixel, got 1e+308");
  d.write("y.yaml", "image: m.pgm\nresolution: 0.05\norigin: [0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.2\n");
  EXPECT_EQ(error_of([&] { load_ros_map(y); }), y + ":3: key 'origin' must be a list of 3 numbers [x, y, yaw]");
  d.write("y.yaml", "image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nfree_thresh: 0.2\n");
  EXPECT_EQ(error_of([&] { load_ros_map(y); }), y + ": missing key 'occupied_thresh' (a number in [0, 1])");
  d.write("y.yaml", "image: m.pgm\nresolution: [0.05\n");
  EXPECT_NE(error_of([&] { load_ros_map(y); }).find(y + ":"), std::string::npos);
  EXPECT_NE(error_of([&] { load_ros_map(y); }).find("not valid YAML"), std::string::npos);
  d.write("y.yaml", "image: m.pgm\n" + ok_rest + "mode: fuzzy\n");
  EXPECT_EQ(error_of([&] { load_ros_map(y); }), y + ":7: key 'mode' must be trinary, scale or raw, got 'fuzzy'");
  d.write("y.yaml", "image: m.pgm\n" + ok_rest + "resolution: 0.1\n");  // the first one won
  EXPECT_EQ(error_of([&] { load_ros_map(y); }), y + ":7: key 'resolution' given twice");
  d.write("bad.pgm", "P5\n4 4\n255\n\x01\x02");
  d.write("y.yaml", "image: bad.pgm\n" + ok_rest);
  EXPECT_EQ(error_of([&] { load_ros_map(y); }),
            (d.path() / "bad.pgm").string() + ": truncated PGM: 2 bytes of pixels cannot hold 4 x 4 values");
  // Declared sizes are checked before anything that size is allocated: past
  // the documented maximum, or more than the file holds (binary and ASCII).
  d.write("bad.pgm", "P5\n100000000 20\n255\n" + std::string(6000, '\0'));
  EXPECT_EQ(error_of([&] { load_ros_map(y); }), (d.path() / "bad.pgm").string() +
                                                   ": PGM of 100000000 x 20 pixels: more than the 268435456 (2^28) a "
                                                   "map image may have");
  d.write("bad.pgm", "P5\n10000 10000\n255\n" + std::string(6000, '\0'));
  EXPECT_EQ(error_of([&] { load_ros_map(y); }),
            (d.path() / "bad.pgm").string() + ": truncated PGM: 6000 bytes of pixels cannot hold 10000 x 10000 values");
  d.write("big.png", png_header_only(20000, 20000));
  d.write("y.yaml", "image: big.png\n" + ok_rest);
  EXPECT_EQ(error_of([&] { load_ros_map(y); }), (d.path() / "big.png").string() +
                                                   ": PNG of 20000 x 20000 pixels: more than the 268435456 (2^28) a "
                                                   "map image may have");
  d.write("y.yaml", "image: bad.pgm\n" + ok_rest);
  d.write("bad.pgm", "P2\n10000 10000\n255\n0 0 0\n");
  EXPECT_EQ(error_of([&] { load_ros_map(y); }),
            (d.path() / "bad.pgm").string() + ": truncated PGM: 7 bytes of pixels cannot hold 10000 x 10000 values");
}

TEST(RosMap, EveryShippedMapLoads) {
  SKIP_WITHOUT_SHARED_MAPS();
  struct Expect {
    const char* name;
    int w, h;
    double res;
    Vec2 origin;
  };
  for (const Expect& e : {Expect{"tb3_sandbox", 384, 384, 0.05, {-10, -10}}, Expect{"depot", 604, 307, 0.05, {0, 0}},
                          Expect{"warehouse", 1006, 1674, 0.03, {-15.1, -25}}}) {
    const MapSpec m = load_map(e.name);
    const auto* g = dynamic_cast<const GridWorld*>(m.world.get());
    ASSERT_NE(g, nullptr) << e.name;
    EXPECT_EQ(g->width(), e.w) << e.name;
    EXPECT_EQ(g->height(), e.h) << e.name;
    EXPECT_DOUBLE_EQ(g->cell_size(), e.res) << e.name;
    EXPECT_EQ(g->origin(), e.origin) << e.name;
    EXPECT_GT(g->free_cells(), 1000u) << e.name;
    EXPECT_LT(g->free_cells(), static_cast<std::size_t>(e.w) * e.h) << e.name;
    EXPECT_FALSE(m.world->blocked(m.target)) << e.name;
  }
}

TEST(MapLoader, TargetOptionOverridesAndIsChecked) {
  SKIP_WITHOUT_SHARED_MAPS();
  MapOptions o;
  o.target = "1.5,11.5";
  EXPECT_EQ(load_map("arena", o).target, (Vec2{1.5, 11.5}));
  o.target = "0.5,0.5";  // a tree in the corner of arena
  try {
    load_map("arena", o);
    ADD_FAILURE() << "a blocked target was accepted";
  } catch (const OptionError& e) {
    EXPECT_EQ(e.key(), "map.target");
  }
}

}  // namespace
}  // namespace rbfnav
