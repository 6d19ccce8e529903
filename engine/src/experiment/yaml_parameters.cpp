#include "experiment/yaml_parameters.hpp"

#include "base/yaml_input.hpp"
#include "rbfnav/base/error.hpp"
#include "rbfnav/learning/parameters.hpp"

namespace rbfnav {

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
