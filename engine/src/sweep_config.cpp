#include "rbfnav/sweep_config.hpp"

#include <yaml-cpp/yaml.h>

#include "rbfnav/error.hpp"
#include "rbfnav/parameters.hpp"

namespace rbfnav {

namespace {

int line_of(const YAML::Node& n) { return n.Mark().line + 1; }

std::string scalar(const std::string& path, const YAML::Node& n, const std::string& what) {
  if (!n.IsScalar()) throw InputError(path, line_of(n), what + " must be a single value");
  return n.Scalar();
}

std::uint64_t seed_of(const std::string& path, const YAML::Node& n, const std::string& text) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos || text.size() > 19)
    throw InputError(path, line_of(n), "seeds: expected unsigned integers, got '" + text + "'");
  return std::stoull(text);
}

}  // namespace

SweepSpec load_sweep_config(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw InputError(path, 0, "cannot read the file");
  } catch (const YAML::ParserException& e) {
    throw InputError(path, e.mark.line + 1, "not valid YAML: " + e.msg);
  }
  if (!root.IsMap()) throw InputError(path, 0, "expected a YAML mapping (map, preset, epochs, seeds, parameters, grid)");
  SweepSpec spec;
  bool epochs_given = false;
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    const YAML::Node& v = kv.second;
    if (key == "map") {
      spec.map = scalar(path, v, "map");
    } else if (key == "preset") {
      spec.preset = scalar(path, v, "preset");
    } else if (key == "epochs") {
      const std::string t = scalar(path, v, "epochs");
      try {
        std::size_t used = 0;
        spec.epochs = std::stoi(t, &used);
        if (used != t.size() || spec.epochs < 1) throw std::invalid_argument("");
      } catch (const std::exception&) {
        throw InputError(path, line_of(v), "epochs: expected an integer >= 1, got '" + t + "'");
      }
      epochs_given = true;
    } else if (key == "seeds") {
      if (v.IsSequence() && v.size() == 2) {
        spec.first_seed = seed_of(path, v, scalar(path, v[0], "a seed"));
        spec.last_seed = seed_of(path, v, scalar(path, v[1], "a seed"));
      } else {
        const std::string t = scalar(path, v, "seeds");
        const auto dash = t.find('-');
        spec.first_seed = seed_of(path, v, t.substr(0, dash));
        spec.last_seed = dash == std::string::npos ? spec.first_seed : seed_of(path, v, t.substr(dash + 1));
      }
    } else if (key == "parameters") {
      if (!v.IsMap()) throw InputError(path, line_of(v), "parameters: expected a mapping of KEY: VALUE");
      ExperimentOptions probe;
      for (const auto& p : v) {
        const std::string k = p.first.as<std::string>(), value = scalar(path, p.second, "parameter " + k);
        try {
          set_parameter(probe, k, value);
        } catch (const OptionError& e) {
          throw InputError(path, line_of(p.first), e.what());
        }
        spec.sets.push_back(k + "=" + value);
      }
    } else if (key == "grid") {
      if (!v.IsMap()) throw InputError(path, line_of(v), "grid: expected a mapping of KEY: [V1, V2, ...]");
      ExperimentOptions probe;
      for (const auto& a : v) {
        SweepAxis axis{a.first.as<std::string>(), {}};
        if (!a.second.IsSequence() || a.second.size() == 0)
          throw InputError(path, line_of(a.second), "grid axis " + axis.key + ": expected a list of values");
        for (const auto& x : a.second) {
          axis.values.push_back(scalar(path, x, "a value of " + axis.key));
          try {
            set_parameter(probe, axis.key, axis.values.back());
          } catch (const OptionError& e) {
            throw InputError(path, line_of(x), e.what());
          }
        }
        spec.grid.push_back(axis);
      }
    } else {
      throw InputError(path, line_of(kv.first),
                       "unknown key '" + key + "' (map, preset, epochs, seeds, parameters, grid)");
    }
  }
  if (!epochs_given) spec.epochs = preset_options(spec.preset).epochs;
  return spec;
}

}  // namespace rbfnav
