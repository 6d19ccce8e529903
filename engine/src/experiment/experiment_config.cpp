#include "rbfnav/experiment/experiment_config.hpp"

#include <optional>

#include "base/yaml_input.hpp"
#include "experiment/yaml_parameters.hpp"

#include "rbfnav/base/error.hpp"
#include "rbfnav/learning/parameters.hpp"

namespace rbfnav {

ExperimentConfig load_experiment_config(const std::string& path) {
  const YAML::Node root = load_yaml_file(path);
  if (!root.IsMap()) throw InputError(path, 0, "expected a YAML mapping (map, preset, epochs, seed, parameters)");
  ExperimentConfig c;
  std::string preset = "default";
  std::vector<std::string> sets;
  std::optional<std::string> epochs, seed;
  int epochs_line = 0, seed_line = 0;
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    const YAML::Node& v = kv.second;
    if (key == "map") {
      c.map = yaml_scalar(path, v, "map");
    } else if (key == "preset") {
      preset = yaml_scalar(path, v, "preset");
    } else if (key == "epochs") {
      epochs = yaml_scalar(path, v, "epochs");
      epochs_line = yaml_line(v);
    } else if (key == "seed") {
      seed = yaml_scalar(path, v, "seed");
      seed_line = yaml_line(v);
    } else if (key == "parameters") {
      sets = parameters_from_yaml(path, v);
    } else {
      throw InputError(path, yaml_line(kv.first), "unknown key '" + key + "' (map, preset, epochs, seed, parameters)");
    }
  }
  try {
    c.options = preset_options(preset);
  } catch (const OptionError& e) {
    throw InputError(path, 0, e.what());
  }
  for (const std::string& s : sets) set_parameter_assignment(c.options, s);
  try {
    if (epochs) set_parameter(c.options, "epochs", *epochs);
  } catch (const OptionError& e) {
    throw InputError(path, epochs_line, e.what());
  }
  try {
    if (seed) set_parameter(c.options, "seed", *seed);
  } catch (const OptionError& e) {
    throw InputError(path, seed_line, e.what());
  }
  try {
    validate(c.options);
  } catch (const OptionError& e) {
    throw InputError(path, 0, e.what());
  }
  return c;
}

std::string experiment_config_yaml(const std::string& map, const ExperimentOptions& options) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "map" << YAML::Value << map;
  out << YAML::Key << "preset" << YAML::Value << options.preset;
  out << YAML::Key << "epochs" << YAML::Value << options.epochs;
  out << YAML::Key << "seed" << YAML::Value << get_parameter(options, "seed");
  out << YAML::Key << "parameters" << YAML::Value << YAML::BeginMap;
  for (const ParameterInfo& p : parameter_table()) {
    if (p.key == "epochs" || p.key == "seed") continue;
    out << YAML::Key << p.key << YAML::Value << get_parameter(options, p.key);
  }
  out << YAML::EndMap << YAML::EndMap;
  return std::string("# The effective configuration of this run: `rbfnav train --config config.yaml`\n"
                     "# repeats it exactly.\n") +
         out.c_str() + "\n";
}

}  // namespace rbfnav
