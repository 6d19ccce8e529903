// Private to the engine: reading the JSON input files (model.json,
// checkpoint.json, sweep.json) with errors that name the file.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace rbfnav {

/// Parses JSON text read from `source` (a file path, for messages).
/// InputError "not valid JSON" at the line of a syntax error, or "key 'K'
/// given twice" where one object names a key twice (nlohmann keeps the last
/// one silently).
nlohmann::json parse_json_input(const std::string& text, const std::string& source);

}  // namespace rbfnav
