// rbfnav._core: the compiled half of the Python package (python/rbfnav/
// holds the other, and names what a user imports).
#include <pybind11/stl.h>

#include <cmath>

#include "bindings.hpp"
#include "rbfnav/world/map_loader.hpp"

namespace rbfnav::python {

std::span<const Vec2> as_points(const PointArray& points, const char* what) {
  static_assert(sizeof(Vec2) == 2 * sizeof(double), "Vec2 must be two packed doubles");
  if (points.ndim() != 2 || points.shape(1) != 2) {
    std::string shape;
    for (py::ssize_t d = 0; d < points.ndim(); ++d) shape += (d ? ", " : "") + std::to_string(points.shape(d));
    throw py::value_error(std::string(what) + ": expected an (N, 2) array of points, got shape (" + shape + ")");
  }
  const auto n = static_cast<std::size_t>(points.shape(0));
  const double* p = points.data();
  for (std::size_t i = 0; i < 2 * n; ++i)
    if (!std::isfinite(p[i]))
      throw py::value_error(std::string(what) + ": point " + std::to_string(i / 2) + " is not finite");
  return {reinterpret_cast<const Vec2*>(p), n};
}


}  // namespace rbfnav::python

PYBIND11_MODULE(_core, m) {
  using namespace rbfnav::python;
  m.doc() = "rbfnav's engine: maps, the truncated PRBF network, training, evaluation and the robot's environment";
  m.def("set_map_search_path", &rbfnav::set_map_search_path, py::arg("folders"),
        "The folders where load_map looks up a short map name (env1, lak303d, ...), in order.");
  m.def("map_search_path", &rbfnav::map_search_path);
  m.attr("_source_maps_dir") = RBFNAV_DEFAULT_MAPS_DIR;  // (the package's policy, __init__.py, reads these)
  m.attr("_source_shared_maps_dir") = RBFNAV_DEFAULT_SHARED_MAPS_DIR;
  bind_errors(m);
  bind_maps(m);
  bind_network(m);
  bind_training(m);
  bind_environment(m);
}
