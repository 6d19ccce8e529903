#include "experiment/json_input.hpp"

#include <algorithm>
#include <set>
#include <vector>

#include "rbfnav/base/error.hpp"

namespace rbfnav {

nlohmann::json parse_json_input(const std::string& text, const std::string& source) {
  std::vector<std::set<std::string>> objects;  // the keys of each object open at this point
  auto check = [&](int /*depth*/, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
    switch (event) {
      case nlohmann::json::parse_event_t::object_start:
        objects.emplace_back();
        break;
      case nlohmann::json::parse_event_t::object_end:
        if (!objects.empty()) objects.pop_back();
        break;
      case nlohmann::json::parse_event_t::key:
        if (!objects.empty() && !objects.back().insert(parsed.get<std::string>()).second)
          throw InputError(source, 0, "key '" + parsed.get<std::string>() + "' given twice in one object");
        break;
      default:
        break;
    }
    return true;
  };
  try {
    return nlohmann::json::parse(text, check);
  } catch (const nlohmann::json::parse_error& e) {
    const auto at = std::min(static_cast<std::size_t>(e.byte), text.size());
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
    throw InputError(source, line, std::string("not valid JSON: ") + e.what());
  }
}

}  // namespace rbfnav
