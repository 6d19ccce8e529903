#include "yaml_input.hpp"

#include "rbfnav/error.hpp"
#include "rbfnav/parameters.hpp"

namespace rbfnav {

YAML::Node load_yaml_file(const std::string& path) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw InputError(path, 0, "cannot read the file");
  } catch (const YAML::ParserException& e) {
    throw InputError(path, e.mark.line + 1, "not valid YAML: " + e.msg);
  }
}

std::string yaml_scalar(const std::string& path, const YAML::Node& n, const std::string& what) {
  if (!n.IsScalar()) throw InputError(path, yaml_line(n), what + " must be a single value");
  return n.Scalar();
}

std::vector<std::string> parameters_from_yaml(const std::string& path, const YAML::Node& node) {
  if (!node.IsMap()) throw InputError(path, yaml_line(node), "parameters: expected a mapping of KEY: VALUE");
  std::vector<std::string> sets;
  ExperimentOptions probe;
  for (const auto& p : node) {
    const std::string k = p.first.as<std::string>(), value = yaml_scalar(path, p.second, "parameter " + k);
    try {
      set_parameter(probe, k, value);
    } catch (const OptionError& e) {
      throw InputError(path, yaml_line(p.first), e.what());
    }
    sets.push_back(k + "=" + value);
  }
  return sets;
}

}  // namespace rbfnav
