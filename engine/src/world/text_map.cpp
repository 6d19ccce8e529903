#include "rbfnav/world/text_map.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <vector>

#include "rbfnav/base/error.hpp"

namespace rbfnav {

namespace {

struct LineReader {
  const std::string& source;
  int line;
  [[noreturn]] void fail(const std::string& message) const {
    throw InputError(source, line, message);
  }
};

std::vector<std::string> split_words(const std::string& s) {
  std::vector<std::string> words;
  std::istringstream in(s);
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

double parse_number(const LineReader& at, const std::string& word, const char* what) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(word, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != word.size() || !std::isfinite(v))
    at.fail(std::string("expected a number for ") + what + ", got '" + word + "'");
  return v;
}

std::vector<double> parse_numbers(const LineReader& at, const std::vector<std::string>& words,
                                  const char* what) {
  std::vector<double> v;
  for (std::size_t i = 1; i < words.size(); ++i) v.push_back(parse_number(at, words[i], what));
  return v;
}

void expect_count(const LineReader& at, const std::vector<double>& v, std::size_t n,
                  const std::string& directive, const char* layout) {
  if (v.size() != n)
    at.fail("'" + directive + "' takes " + std::to_string(n) + " numbers (" + layout + "), got " +
            std::to_string(v.size()));
}

// A 'polygon' line: at least 3 vertices, a simple polygon.
PolygonObstacle parse_polygon(const LineReader& at, const std::vector<std::string>& words) {
  const auto v = parse_numbers(at, words, "polygon");
  if (v.size() % 2 != 0) at.fail("'polygon' needs pairs of numbers X Y, got an odd count");
  if (v.size() < 6) at.fail("'polygon' needs at least 3 vertices");
  PolygonObstacle g;
  for (std::size_t i = 0; i < v.size(); i += 2) g.vertices.push_back({v[i], v[i + 1]});
  for (std::size_t i = 0, j = g.vertices.size() - 1; i < g.vertices.size(); j = i++)
    for (std::size_t k = 0, l = g.vertices.size() - 1; k < g.vertices.size(); l = k++) {
      // Non-adjacent edges must not meet: the polygon must be simple.
      if (i == k || i == l || j == k || j == l) continue;
      if (segments_intersect(g.vertices[j], g.vertices[i], g.vertices[l], g.vertices[k]))
        at.fail("'polygon' edges cross: the polygon must be simple");
    }
  return g;
}

// The target inside the bounds and outside every obstacle (named by line).
void check_target(const std::string& source, const Box& bounds, Vec2 target, int target_line,
                  const std::vector<Obstacle>& obstacles, const std::vector<int>& obstacle_lines) {
  if (!bounds.contains(target)) throw InputError(source, target_line, "target is outside the bounds");
  for (std::size_t i = 0; i < obstacles.size(); ++i)
    if (obstacle_contains(obstacles[i], target))
      throw InputError(source, target_line,
                       "target is inside the obstacle of line " + std::to_string(obstacle_lines[i]));
}

}  // namespace

MapSpec parse_text_map(const std::string& text, const std::string& source) {
  MapSpec spec;
  std::optional<Box> bounds;
  std::optional<Vec2> target;
  int target_line = 0;
  std::vector<Obstacle> obstacles;
  std::vector<int> obstacle_lines;

  std::istringstream in(text);
  std::string raw;
  int line_no = 0;
  while (std::getline(in, raw)) {
    ++line_no;
    const LineReader at{source, line_no};
    if (const auto hash = raw.find('#'); hash != std::string::npos) raw.erase(hash);
    const auto words = split_words(raw);
    if (words.empty()) continue;
    const std::string& d = words[0];
    if (d == "name") {
      if (words.size() != 2) at.fail("'name' takes one word");
      spec.name = words[1];
    } else if (d == "bounds") {
      if (bounds) at.fail("'bounds' given twice");
      const auto v = parse_numbers(at, words, "bounds");
      expect_count(at, v, 4, d, "X0 Y0 X1 Y1");
      if (!(v[0] < v[2] && v[1] < v[3])) at.fail("'bounds' needs X0 < X1 and Y0 < Y1");
      bounds = Box{{v[0], v[1]}, {v[2], v[3]}};
    } else if (d == "target") {
      if (target) at.fail("'target' given twice");
      const auto v = parse_numbers(at, words, "target");
      expect_count(at, v, 2, d, "X Y");
      target = Vec2{v[0], v[1]};
      target_line = line_no;
    } else if (d == "rect") {
      const auto v = parse_numbers(at, words, "rect");
      expect_count(at, v, 4, d, "X0 Y0 X1 Y1");
      if (!(v[0] < v[2] && v[1] < v[3])) at.fail("'rect' needs X0 < X1 and Y0 < Y1");
      obstacles.push_back(RectObstacle{Box{{v[0], v[1]}, {v[2], v[3]}}});
      obstacle_lines.push_back(line_no);
    } else if (d == "circle") {
      const auto v = parse_numbers(at, words, "circle");
      expect_count(at, v, 3, d, "X Y R");
      if (!(v[2] > 0.0)) at.fail("'circle' radius must be > 0");
      obstacles.push_back(CircleObstacle{{v[0], v[1]}, v[2]});
      obstacle_lines.push_back(line_no);
    } else if (d == "polygon") {
      obstacles.push_back(parse_polygon(at, words));
      obstacle_lines.push_back(line_no);
    } else {
      at.fail("unknown directive '" + d +
              "' (expected name, bounds, target, rect, circle or polygon)");
    }
  }
  if (!bounds) throw InputError(source, 0, "no 'bounds' line");
  if (!target) throw InputError(source, 0, "no 'target' line");
  check_target(source, *bounds, *target, target_line, obstacles, obstacle_lines);
  if (spec.name.empty()) spec.name = std::filesystem::path(source).stem().string();
  spec.world = std::make_shared<VectorWorld>(*bounds, std::move(obstacles));
  spec.target = *target;
  return spec;
}

MapSpec load_text_map(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open the map file");
  std::ostringstream text;
  text << in.rdbuf();
  MapSpec spec = parse_text_map(text.str(), path);
  spec.path = path;
  return spec;
}

}  // namespace rbfnav
