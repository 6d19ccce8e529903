#include "rbfnav/world/map_options.hpp"

#include <cmath>
#include <exception>
#include <string>

#include "rbfnav/base/error.hpp"

namespace rbfnav {

std::optional<Vec2> parse_target_option(const std::string& text) {
  if (text == "auto") return std::nullopt;
  const std::size_t comma = text.find(',');
  auto number = [&](const std::string& s, double& v) {
    std::size_t used = 0;
    try {
      v = std::stod(s, &used);
    } catch (const std::exception&) {
      return false;
    }
    return used == s.size() && std::isfinite(v);
  };
  Vec2 p;
  if (comma == std::string::npos || !number(text.substr(0, comma), p.x) || !number(text.substr(comma + 1), p.y))
    throw OptionError("map.target", "expected auto or X,Y (two numbers, map units), got '" + text + "'");
  return p;
}

}  // namespace rbfnav
