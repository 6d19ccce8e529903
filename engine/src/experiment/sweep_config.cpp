#include "rbfnav/experiment/sweep_config.hpp"

#include "rbfnav/base/error.hpp"
#include "rbfnav/learning/parameters.hpp"
#include "base/yaml_input.hpp"
#include "experiment/yaml_parameters.hpp"

namespace rbfnav {

SweepSpec load_sweep_config(const std::string& path) {
  const YAML::Node root = load_yaml_file(path);
  if (!root.IsMap()) throw InputError(path, 0, "expected a YAML mapping (map, preset, epochs, seeds, parameters, grid)");
  SweepSpec spec;
  bool epochs_given = false;
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    const YAML::Node& v = kv.second;
    if (key == "map") {
      spec.map = yaml_scalar(path, v, "map");
    } else if (key == "preset") {
      spec.preset = yaml_scalar(path, v, "preset");
    } else if (key == "epochs") {
      const std::string t = yaml_scalar(path, v, "epochs");
      try {
        std::size_t used = 0;
        spec.epochs = std::stoi(t, &used);
        if (used != t.size() || spec.epochs < 1) throw std::invalid_argument("");
      } catch (const std::exception&) {
        throw InputError(path, yaml_line(v), "epochs: expected an integer >= 1, got '" + t + "'");
      }
      epochs_given = true;
    } else if (key == "seeds") {
      const bool pair = v.IsSequence() && v.size() == 2;  // [A, B]
      const std::string a = yaml_scalar(path, pair ? v[0] : v, pair ? "a seed" : "seeds");
      const std::string t = pair ? a + "-" + yaml_scalar(path, v[1], "a seed") : a;
      const auto range = parse_seed_range(t);
      if (!range)
        throw InputError(path, yaml_line(v), "seeds: expected A-B, A or [A, B], unsigned integers, got '" +
                                                 (pair ? "[" + a + ", " + v[1].Scalar() + "]" : t) + "'");
      spec.first_seed = range->first;
      spec.last_seed = range->second;
    } else if (key == "parameters") {
      const std::vector<std::string> sets = parameters_from_yaml(path, v);
      spec.sets.insert(spec.sets.end(), sets.begin(), sets.end());
    } else if (key == "grid") {
      if (!v.IsMap()) throw InputError(path, yaml_line(v), "grid: expected a mapping of KEY: [V1, V2, ...]");
      ExperimentOptions probe;
      for (const auto& a : v) {
        SweepAxis axis{a.first.as<std::string>(), {}};
        if (!a.second.IsSequence() || a.second.size() == 0)
          throw InputError(path, yaml_line(a.second), "grid axis " + axis.key + ": expected a list of values");
        for (const auto& x : a.second) {
          axis.values.push_back(yaml_scalar(path, x, "a value of " + axis.key));
          try {
            set_parameter(probe, axis.key, axis.values.back());
          } catch (const OptionError& e) {
            throw InputError(path, yaml_line(x), e.what());
          }
        }
        spec.grid.push_back(axis);
      }
    } else {
      throw InputError(path, yaml_line(kv.first),
                       "unknown key '" + key + "' (map, preset, epochs, seeds, parameters, grid)");
    }
  }
  if (!epochs_given) spec.epochs = preset_options(spec.preset).epochs;
  return spec;
}

}  // namespace rbfnav
