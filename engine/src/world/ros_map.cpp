#include "rbfnav/world/ros_map.hpp"

#include <cmath>
#include <filesystem>

#include "rbfnav/base/error.hpp"
#include "rbfnav/base/csv_format.hpp"
#include "rbfnav/world/occupancy_image.hpp"
#include "base/yaml_input.hpp"

namespace rbfnav {

namespace {

template <class T>
T scalar(const std::string& path, const YAML::Node& root, const std::string& key, const char* what) {
  const YAML::Node n = root[key];
  if (!n) throw InputError(path, 0, "missing key '" + key + "' (" + what + ")");
  try {
    return n.as<T>();
  } catch (const YAML::Exception&) {
    throw InputError(path, yaml_line(n), "key '" + key + "' must be " + what);
  }
}

}  // namespace

std::shared_ptr<const GridWorld> load_ros_map(const std::string& yaml_path) {
  namespace fs = std::filesystem;
  const YAML::Node root = load_yaml_file(yaml_path);
  if (!root.IsMap()) throw InputError(yaml_path, 0, "expected a YAML mapping of map_server keys");
  const std::string image = scalar<std::string>(yaml_path, root, "image", "the image file name");
  const double resolution = scalar<double>(yaml_path, root, "resolution", "a number (metres per pixel)");
  // 1 um to 1 km per pixel: beyond, the map's extent under- or overflows
  // what the lattice and the geometry can hold (1e308 made it infinite).
  if (!(resolution >= 1e-6 && resolution <= 1e3))
    throw InputError(yaml_path, yaml_line(root["resolution"]),
                     "key 'resolution' must be from 1e-06 to 1000 metres per pixel, got " + format_double(resolution));
  const YAML::Node origin = root["origin"];
  if (!origin) throw InputError(yaml_path, 0, "missing key 'origin' ([x, y, yaw])");
  std::vector<double> o;
  try {
    o = origin.as<std::vector<double>>();
  } catch (const YAML::Exception&) {
  }
  if (o.size() != 3 || !std::isfinite(o[0]) || !std::isfinite(o[1]))
    throw InputError(yaml_path, yaml_line(origin), "key 'origin' must be a list of 3 numbers [x, y, yaw]");
  if (o[2] != 0.0)
    throw InputError(yaml_path, yaml_line(origin), "a rotated origin (yaw " + std::to_string(o[2]) + ") is not supported");
  const int negate = root["negate"] ? scalar<int>(yaml_path, root, "negate", "0 or 1") : 0;
  if (negate != 0 && negate != 1) throw InputError(yaml_path, yaml_line(root["negate"]), "key 'negate' must be 0 or 1");
  const double occupied = scalar<double>(yaml_path, root, "occupied_thresh", "a number in [0, 1]");
  const double free = scalar<double>(yaml_path, root, "free_thresh", "a number in [0, 1]");
  if (!(occupied >= 0 && occupied <= 1))
    throw InputError(yaml_path, yaml_line(root["occupied_thresh"]), "key 'occupied_thresh' must be in [0, 1]");
  if (!(free >= 0 && free <= 1 && free <= occupied))
    throw InputError(yaml_path, yaml_line(root["free_thresh"]), "key 'free_thresh' must be in [0, occupied_thresh]");
  const std::string mode = root["mode"] ? scalar<std::string>(yaml_path, root, "mode", "trinary, scale or raw") : "trinary";
  if (mode != "trinary" && mode != "scale" && mode != "raw")
    throw InputError(yaml_path, yaml_line(root["mode"]), "key 'mode' must be trinary, scale or raw, got '" + mode + "'");

  fs::path image_path = image;
  if (image_path.is_relative()) image_path = fs::path(yaml_path).parent_path() / image_path;
  if (!fs::is_regular_file(image_path))
    throw InputError(yaml_path, yaml_line(root["image"]), "image file " + image_path.string() + " not found");
  const OccupancyImage img = read_occupancy_image(image_path.string());

  std::vector<std::uint8_t> blocked(img.value.size());
  for (int row = 0; row < img.height; ++row)
    for (int col = 0; col < img.width; ++col) {
      const std::size_t k = static_cast<std::size_t>(row) * img.width + col;
      bool is_free;
      if (mode == "raw") {
        is_free = img.value[k] < 100.0 * free;
      } else {
        const double v = negate ? 255.0 - img.value[k] : img.value[k];
        const double p = (255.0 - v) / 255.0;
        is_free = p < free && img.alpha[k] > 0;
      }
      const int j = img.height - 1 - row;
      blocked[static_cast<std::size_t>(j) * img.width + col] = is_free ? 0 : 1;
    }
  return std::make_shared<const GridWorld>(img.width, img.height, resolution, Vec2{o[0], o[1]}, std::move(blocked));
}

}  // namespace rbfnav
