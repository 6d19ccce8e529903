// Private to the engine: reading the JSON input files (model.json,
// checkpoint.json, sweep.json) with errors that name the file.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>

#include "rbfnav/base/error.hpp"

namespace rbfnav {

/// Parses JSON text read from `source` (a file path, for messages).
/// InputError "not valid JSON" at the line of a syntax error, or "key 'K'
/// given twice" where one object names a key twice (nlohmann keeps the last
/// one silently).
nlohmann::json parse_json_input(const std::string& text, const std::string& source);

/// v as an integer in [lo, hi], checked before the cast (1e308 or -3 read
/// into a count is undefined, or wraps): InputError naming the source and
/// `name` (the key, or "seeds[0]") otherwise.
template <class T>
T integer_value(const nlohmann::json& v, const std::string& name, T lo, T hi, const std::string& source) {
  const bool fits = v.is_number_integer() &&
                    (v.is_number_unsigned() ? v.get<std::uint64_t>() <= static_cast<std::uint64_t>(hi) &&
                                                  static_cast<long double>(v.get<std::uint64_t>()) >= static_cast<long double>(lo)
                                            : v.get<std::int64_t>() >= static_cast<std::int64_t>(lo) &&
                                                  static_cast<long double>(v.get<std::int64_t>()) <= static_cast<long double>(hi));
  if (!fits)
    throw InputError(source, 0, "'" + name + "' must be an integer from " + std::to_string(lo) + " to " +
                                    std::to_string(hi) + ", got " + v.dump());
  return v.get<T>();
}

/// j[key] through integer_value.
template <class T>
T json_integer(const nlohmann::json& j, const char* key, T lo, T hi, const std::string& source) {
  return integer_value<T>(j.at(key), key, lo, hi, source);
}

/// Whether j is an object with this "format" string and this integer
/// "version" (a version of 17e23 was cast to int undefined: found by the
/// sweep fuzz target).
inline bool json_format_is(const nlohmann::json& j, const char* format, std::int64_t version) {
  if (!j.is_object()) return false;
  const auto f = j.find("format"), v = j.find("version");
  return f != j.end() && f->is_string() && f->get<std::string>() == format && v != j.end() &&
         v->is_number_integer() &&
         (v->is_number_unsigned() ? version >= 0 && v->get<std::uint64_t>() == static_cast<std::uint64_t>(version)
                                  : v->get<std::int64_t>() == version);
}

}  // namespace rbfnav
