// Private to the engine: reading the YAML input files (experiment and
// sweep files, ROS map files) with errors that name the file and line.
// (An experiment file's `parameters:` mapping: experiment/yaml_parameters.hpp.)
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace rbfnav {

/// Parses a YAML file (InputError: unreadable, "not valid YAML" at the line,
/// or a key given twice in one mapping, at its second line).
YAML::Node load_yaml_file(const std::string& path);
/// The 1-based line of a node.
inline int yaml_line(const YAML::Node& n) { return n.Mark().line + 1; }
/// A scalar node's text; InputError "WHAT must be a single value" otherwise.
std::string yaml_scalar(const std::string& path, const YAML::Node& n, const std::string& what);

}  // namespace rbfnav
