#include "rbfnav/world/movingai_map.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "rbfnav/base/atomic_file.hpp"
#include "rbfnav/base/error.hpp"

namespace rbfnav {

namespace {

// Splits text into lines, dropping a trailing '\r' from each.
std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(std::move(line));
    start = end + 1;
  }
  return lines;
}

std::vector<std::string> words_of(const std::string& s) {
  std::vector<std::string> w;
  std::istringstream in(s);
  for (std::string x; in >> x;) w.push_back(x);
  return w;
}

int parse_int(const std::string& path, int line, const std::string& word, const std::string& what) {
  std::size_t used = 0;
  long v = -1;
  try {
    v = std::stol(word, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != word.size() || v < 0 || v > 1000000)
    throw InputError(path, line, "expected a non-negative integer for " + what + ", got '" + word + "'");
  return static_cast<int>(v);
}

}  // namespace

bool looks_like_movingai_map(const std::string& path) {
  std::ifstream in(path);
  std::string first;
  if (!std::getline(in, first)) return false;
  const auto w = words_of(first);
  return !w.empty() && w[0] == "type";
}

std::shared_ptr<const GridWorld> load_movingai_grid(const std::string& path, double cell_size) {
  const std::vector<std::string> lines = split_lines(read_file(path));
  int width = -1, height = -1;
  std::size_t k = 0;
  bool saw_type = false, saw_map = false;
  for (; k < lines.size() && !saw_map; ++k) {
    const auto w = words_of(lines[k]);
    const int line = static_cast<int>(k) + 1;
    if (w.empty()) continue;
    if (w[0] == "type" && w.size() == 2) {
      saw_type = true;
    } else if (w[0] == "height" && w.size() == 2) {
      height = parse_int(path, line, w[1], "height");
    } else if (w[0] == "width" && w.size() == 2) {
      width = parse_int(path, line, w[1], "width");
    } else if (w[0] == "map" && w.size() == 1) {
      saw_map = true;
    } else {
      throw InputError(path, line, "bad header line '" + lines[k] +
                                       "': expected 'type NAME', 'height H', 'width W' or 'map'");
    }
  }
  if (!saw_type) throw InputError(path, 1, "not a MovingAI map: no 'type' line in the header");
  if (!saw_map) throw InputError(path, static_cast<int>(lines.size()), "header has no 'map' line");
  if (width <= 0 || height <= 0)
    throw InputError(path, static_cast<int>(k), "header needs 'height H' and 'width W', both > 0");
  // The cells grow with the rows the file holds, each checked first: a
  // header's size (up to 10^6 x 10^6) allocates nothing the file does not
  // back (a 50-byte file declaring 100000 x 100000 took 9.8 GB and 18 s
  // to be refused).
  std::size_t row_bytes = 0;
  for (std::size_t r = k; r < lines.size(); ++r) row_bytes += lines[r].size();
  std::vector<std::uint8_t> blocked;
  blocked.reserve(std::min(static_cast<std::size_t>(width) * height, row_bytes));
  for (int row = 0; row < height; ++row, ++k) {
    const int line = static_cast<int>(k) + 1;
    if (k >= lines.size())
      throw InputError(path, line, "missing row " + std::to_string(row + 1) + " of " + std::to_string(height));
    const std::string& s = lines[k];
    if (static_cast<int>(s.size()) != width)
      throw InputError(path, line, "row " + std::to_string(row + 1) + " has " + std::to_string(s.size()) +
                                       " cells, the header says width " + std::to_string(width));
    for (int x = 0; x < width; ++x) {
      const char c = s[x];
      std::uint8_t b;
      switch (c) {
        case '.': case 'G': case 'S': b = 0; break;
        case '@': case 'O': case 'T': case 'W': b = 1; break;
        default:
          throw InputError(path, line, "unknown cell character '" + std::string(1, c) + "' in column " +
                                           std::to_string(x + 1) + " (passable: . G S; blocked: @ O T W)");
      }
      blocked.push_back(b);
    }
  }
  for (; k < lines.size(); ++k)
    if (!words_of(lines[k]).empty())
      throw InputError(path, static_cast<int>(k) + 1,
                       "more rows than the header's height " + std::to_string(height));
  return std::make_shared<const GridWorld>(width, height, cell_size, Vec2{0.0, 0.0}, std::move(blocked));
}

std::vector<ScenarioProblem> load_movingai_scenario(const std::string& path) {
  const std::vector<std::string> lines = split_lines(read_file(path));
  std::vector<ScenarioProblem> problems;
  bool saw_version = false;
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const int line = static_cast<int>(k) + 1;
    const auto w = words_of(lines[k]);
    if (w.empty()) continue;
    if (!saw_version) {
      if (w.size() != 2 || w[0] != "version" || (w[1] != "1" && w[1] != "1.0"))
        throw InputError(path, line, "expected 'version 1' as the first line, got '" + lines[k] + "'");
      saw_version = true;
      continue;
    }
    if (w.size() != 9)
      throw InputError(path, line, "expected 9 fields (bucket map width height start-x start-y goal-x "
                                   "goal-y optimal-length), got " + std::to_string(w.size()));
    ScenarioProblem p;
    p.line = line;
    p.bucket = parse_int(path, line, w[0], "the bucket");
    p.map = w[1];
    p.map_width = parse_int(path, line, w[2], "the map width");
    p.map_height = parse_int(path, line, w[3], "the map height");
    p.start = {parse_int(path, line, w[4], "start x"), parse_int(path, line, w[5], "start y")};
    p.goal = {parse_int(path, line, w[6], "goal x"), parse_int(path, line, w[7], "goal y")};
    std::size_t used = 0;
    try {
      p.optimal_length = std::stod(w[8], &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != w[8].size() || !std::isfinite(p.optimal_length) || p.optimal_length < 0)
      throw InputError(path, line, "expected a length >= 0 for the optimal length, got '" + w[8] + "'");
    p.optimal_text = w[8];
    problems.push_back(std::move(p));
  }
  if (!saw_version) throw InputError(path, 1, "empty scenario file (expected 'version 1')");
  return problems;
}

void check_scenario_against(const std::vector<ScenarioProblem>& problems, const GridWorld& grid,
                            const std::string& scenario_path) {
  for (const ScenarioProblem& p : problems) {
    if (p.map_width != grid.width() || p.map_height != grid.height())
      throw InputError(scenario_path, p.line,
                       "problem is for a " + std::to_string(p.map_width) + " x " + std::to_string(p.map_height) +
                           " map, the map is " + std::to_string(grid.width()) + " x " + std::to_string(grid.height()));
    for (const Cell c : {p.start, p.goal})
      if (grid.cell_blocked(c.i, c.j))
        throw InputError(scenario_path, p.line,
                         "cell (" + std::to_string(c.i) + ", " + std::to_string(c.j) + ") is blocked or outside the map");
  }
}

std::vector<Vec2> scenario_goal_targets(const std::string& scenario_path, const GridWorld& grid, int goals) {
  const auto problems = load_movingai_scenario(scenario_path);
  check_scenario_against(problems, grid, scenario_path);
  if (problems.empty()) throw InputError(scenario_path, 0, "no problems");
  std::vector<Vec2> out;
  for (int g = 0; g < goals; ++g) {
    const std::size_t k = (problems.size() - 1) * static_cast<std::size_t>(2 * g + 1) / static_cast<std::size_t>(2 * goals);
    const Vec2 t = grid.cell_centre(problems[k].goal);
    if (std::find(out.begin(), out.end(), t) == out.end()) out.push_back(t);
  }
  return out;
}

}  // namespace rbfnav
