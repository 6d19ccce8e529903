#include "rbfnav/experiment/model_io.hpp"

#include <bit>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "base/checksum.hpp"
#include "experiment/json_input.hpp"
#include "rbfnav/base/atomic_file.hpp"
#include "rbfnav/base/error.hpp"
#include "rbfnav/learning/learner.hpp"
#include "rbfnav/world/map_loader.hpp"
#include "rbfnav/learning/parameters.hpp"

namespace rbfnav {

static_assert(std::endian::native == std::endian::little, "model.bin is little-endian");


void save_model(const std::string& dir, const MapSpec& map, const ExperimentOptions& options,
                const PrbfNetwork& net) {
  std::string bin(net.size() * sizeof(double), '\0');
  std::memcpy(bin.data(), net.ys().data(), bin.size());
  nlohmann::ordered_json j;
  j["format"] = "rbfnav-model";
  j["version"] = 1;
  j["map"] = map.path;
  j["neurons"] = net.size();
  j["values_file"] = "model.bin";
  j["values_fnv1a64"] = hex64(fnv1a64(bin));
  nlohmann::ordered_json params;
  for (const ParameterInfo& p : parameter_table()) params[p.key] = get_parameter(options, p.key);
  j["preset"] = options.preset;
  j["parameters"] = params;
  write_file_atomic((std::filesystem::path(dir) / "model.bin").string(), bin);
  write_file_atomic((std::filesystem::path(dir) / "model.json").string(), j.dump(2) + "\n");
}

LoadedModel load_model(const std::string& dir) {
  const std::string json_path = (std::filesystem::path(dir) / "model.json").string();
  const std::string bin_path = (std::filesystem::path(dir) / "model.bin").string();
  const nlohmann::json j = parse_json_input(read_file(json_path), json_path);
  if (!json_format_is(j, "rbfnav-model", 1))
    throw InputError(json_path, 0, "not an rbfnav model (format rbfnav-model, version 1)");
  ExperimentOptions options;
  try {
    options.preset = j.at("preset").get<std::string>();
    for (const auto& [key, value] : j.at("parameters").items())
      set_parameter(options, key, value.get<std::string>());
    validate(options);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(json_path, 0, std::string("bad model parameters: ") + e.what());
  } catch (const OptionError& e) {
    throw InputError(json_path, 0, e.what());
  }
  std::string map_path, checksum;
  std::size_t n = 0;
  try {
    map_path = j.at("map").get<std::string>();
    checksum = j.at("values_fnv1a64").get<std::string>();
    // Checked before it sizes anything: 1 .. the most a layout holds (+ the
    // target's neuron).
    n = json_integer<std::size_t>(j, "neurons", 1, static_cast<std::size_t>(NeuronLayout::kMaxLatticeSize) + 1,
                                  json_path);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(json_path, 0, std::string("bad model: ") + e.what());
  }
  MapSpec map = load_map(map_path, options.map);
  const std::string bin = read_file(bin_path);
  if (bin.size() != n * sizeof(double))
    throw InputError(bin_path, 0, "holds " + std::to_string(bin.size()) + " bytes, expected " +
                                      std::to_string(n * sizeof(double)));
  if (hex64(fnv1a64(bin)) != checksum)
    throw InputError(bin_path, 0, "checksum does not match model.json");
  std::vector<double> y(n);
  std::memcpy(y.data(), bin.data(), bin.size());
  std::shared_ptr<const NetworkStructure> structure;
  try {
    structure = make_network_structure(map, options);  // its parameters may admit no truncation bound
  } catch (const OptionError& e) {
    throw InputError(json_path, 0, e.what());
  }
  if (structure->layout().size() != n)
    throw InputError(json_path, 0, "the map and parameters give " +
                                       std::to_string(structure->layout().size()) +
                                       " neurons, the model has " + std::to_string(n));
  PrbfNetwork net(std::move(structure), std::move(y));
  return {std::move(map), std::move(options), std::move(net)};
}

}  // namespace rbfnav
