// Private to the engine: an experiment or sweep file's `parameters:`
// mapping, read through the parameter table.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace rbfnav {

/// A `parameters:` mapping as KEY=VALUE strings, each key and value checked
/// (InputError at its line).
std::vector<std::string> parameters_from_yaml(const std::string& path, const YAML::Node& node);

}  // namespace rbfnav
