// Maps and shortest paths: load_map (every format rbfnav reads), the
// world's queries vectorized over (N, 2) arrays of points, a grid map's
// occupancy and distance transform as numpy views, MovingAI scenarios, and
// the octile and any-angle shortest paths the learned paths are scored by.
#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <optional>

#include "bindings.hpp"
#include "rbfnav/world/grid_world.hpp"
#include "rbfnav/world/map_loader.hpp"
#include "rbfnav/world/movingai_map.hpp"
#include "rbfnav/world/shortest_path.hpp"

namespace rbfnav::python {

namespace {

const GridWorld& grid_of(const MapSpec& map) {
  const auto* g = dynamic_cast<const GridWorld*>(map.world.get());
  if (!g) throw py::value_error("map '" + map.name + "' is not a grid map (a text map is made of shapes)");
  return *g;
}

// A view of engine memory owned by `owner` (kept alive by the array).
template <class T>
py::array_t<T> view(std::span<const T> data, std::vector<py::ssize_t> shape, std::vector<py::ssize_t> strides,
                    std::size_t offset, py::handle owner) {
  py::array_t<T> a(shape, strides, data.data() + offset, owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

// The map and its any-angle field, kept together (the field refers to the world).
struct FieldHolder {
  MapSpec map;
  AnyAngleField field;
};

}  // namespace

void bind_maps(py::module_& m) {
  py::class_<MapSpec, std::shared_ptr<MapSpec>>(m, "Map", "A loaded map: the world (immutable) and its fixed target.")
      .def_readonly("name", &MapSpec::name)
      .def_readonly("path", &MapSpec::path)
      .def_property_readonly("target", [](const MapSpec& s) { return py::make_tuple(s.target.x, s.target.y); },
                             "the target (x, y), map units")
      .def_property_readonly(
          "bounds",
          [](const MapSpec& s) {
            const Box b = s.world->bounds();
            return py::make_tuple(b.lo.x, b.lo.y, b.hi.x, b.hi.y);
          },
          "(x_lo, y_lo, x_hi, y_hi), map units")
      .def_property_readonly("is_grid", [](const MapSpec& s) { return dynamic_cast<const GridWorld*>(s.world.get()) != nullptr; })
      .def(
          "blocked",
          [](const MapSpec& s, const PointArray& points) {
            return per_point<bool>(points, "blocked", [&](Vec2 p) { return s.world->blocked(p); });
          },
          py::arg("points"), "per point of an (N, 2) array: outside the bounds or inside an obstacle")
      .def(
          "clearance",
          [](const MapSpec& s, const PointArray& points) {
            return per_point<double>(points, "clearance", [&](Vec2 p) { return s.world->clearance(p); });
          },
          py::arg("points"), "per point: the exact distance to the nearest obstacle or bound (0 if blocked)")
      .def(
          "segment_free",
          [](const MapSpec& s, const PointArray& a, const PointArray& b) {
            const auto pa = as_points(a, "segment_free (a)");
            const auto pb = as_points(b, "segment_free (b)");
            if (pa.size() != pb.size())
              throw py::value_error("segment_free: a has " + std::to_string(pa.size()) + " points, b " +
                                    std::to_string(pb.size()));
            py::array_t<bool> out(static_cast<py::ssize_t>(pa.size()));
            bool* o = out.mutable_data();
            {
              py::gil_scoped_release free;
              for (std::size_t i = 0; i < pa.size(); ++i) o[i] = s.world->segment_free(pa[i], pb[i]);
            }
            return out;
          },
          py::arg("a"), py::arg("b"), "per pair of points: the closed segment [a_i, b_i] touches no obstacle")
      .def_property_readonly(
          "occupancy",
          [](py::object self) {
            const GridWorld& g = grid_of(self.cast<const MapSpec&>());
            const auto w = static_cast<py::ssize_t>(g.width());
            return view<std::uint8_t>(g.blocked_cells(), {g.height(), w}, {w, 1}, 0, self);
          },
          "grid maps: (height, width) uint8, 1 = blocked; [j, i] is cell (i, j), row 0 at the bottom (y = "
          "origin y). A read-only view of the map's own memory (no copy).")
      .def_property_readonly(
          "distance_transform_squared",
          [](py::object self) {
            const GridWorld& g = grid_of(self.cast<const MapSpec&>());
            const auto w = static_cast<py::ssize_t>(g.width());
            const auto row = static_cast<py::ssize_t>((w + 2) * sizeof(std::uint32_t));
            return view<std::uint32_t>(g.free_distance_squared_padded(), {g.height(), w},
                                       {row, static_cast<py::ssize_t>(sizeof(std::uint32_t))},
                                       static_cast<std::size_t>(w + 2 + 1), self);
          },
          "grid maps: (height, width) uint32, the squared distance in cells from each cell's centre to the "
          "nearest blocked cell's centre (0 where blocked; the bounds count as blocked). A read-only view "
          "(no copy); distance_transform() gives map units (a copy).")
      .def(
          "distance_transform",
          [](const MapSpec& s) {
            const GridWorld& g = grid_of(s);
            const std::span<const std::uint32_t> d2 = g.free_distance_squared_padded();
            const auto w = static_cast<std::size_t>(g.width()), h = static_cast<std::size_t>(g.height());
            py::array_t<double> out({static_cast<py::ssize_t>(h), static_cast<py::ssize_t>(w)});
            double* o = out.mutable_data();
            for (std::size_t j = 0; j < h; ++j)
              for (std::size_t i = 0; i < w; ++i)
                o[j * w + i] = std::sqrt(static_cast<double>(d2[(j + 1) * (w + 2) + i + 1])) * g.cell_size();
            return out;
          },
          "grid maps: (height, width) float64, the distance in map units from each cell's centre to the nearest "
          "blocked cell's centre (a copy: distance_transform_squared is the view)")
      .def_property_readonly("cell_size", [](const MapSpec& s) { return grid_of(s).cell_size(); })
      .def_property_readonly("origin", [](const MapSpec& s) {
        const Vec2 o = grid_of(s).origin();
        return py::make_tuple(o.x, o.y);
      })
      .def("__repr__", [](const MapSpec& s) { return "<rbfnav.Map '" + s.name + "'>"; });

  m.def(
      "load_map",
      [](const std::string& name_or_path, std::optional<std::string> target) {
        MapOptions o;
        if (target) o.target = *target;
        return std::make_shared<MapSpec>(load_map(name_or_path, o));
      },
      py::arg("map"), py::arg("target") = py::none(),
      "Loads a map by file or short name (text, MovingAI .map, ROS .yaml). target: 'X,Y' in map units, "
      "'auto' (the map's own) or None.");

  py::class_<ScenarioProblem>(m, "ScenarioProblem", "One line of a MovingAI .map.scen file (cells)")
      .def_readonly("bucket", &ScenarioProblem::bucket)
      .def_readonly("map", &ScenarioProblem::map)
      .def_property_readonly("start", [](const ScenarioProblem& p) { return py::make_tuple(p.start.i, p.start.j); })
      .def_property_readonly("goal", [](const ScenarioProblem& p) { return py::make_tuple(p.goal.i, p.goal.j); })
      .def_readonly("optimal_length", &ScenarioProblem::optimal_length)
      .def_readonly("line", &ScenarioProblem::line);
  m.def("load_scenario", &load_movingai_scenario, py::arg("path"),
        "The problems of a MovingAI .map.scen file (start and goal as grid cells (i, j), j from the bottom).");
  m.def(
      "scenario_targets",
      [](const MapSpec& map, const std::string& scen, int goals) {
        std::vector<std::tuple<double, double>> out;
        for (const Vec2& t : scenario_goal_targets(scen, grid_of(map), goals)) out.emplace_back(t.x, t.y);
        return out;
      },
      py::arg("map"), py::arg("scenario"), py::arg("goals"),
      "`goals` targets (map units) spread over the scenario file's problems, as bench-map picks them.");

  m.def(
      "octile_distance",
      [](const MapSpec& map, std::pair<int, int> start, std::pair<int, int> goal) {
        const GridWorld& g = grid_of(map);
        py::gil_scoped_release free;
        OctileSearch search(g);
        return search.distance({start.first, start.second}, {goal.first, goal.second}) * g.cell_size();
      },
      py::arg("map"), py::arg("start"), py::arg("goal"),
      "The octile shortest path (the MovingAI metric) between two cells (i, j), map units; inf if none.");

  py::class_<FieldHolder, std::shared_ptr<FieldHolder>>(
      m, "AnyAngleField", "Any-angle shortest distances from every point to the map's target (Lazy Theta*)")
      .def(
          "distance",
          [](const FieldHolder& f, const PointArray& points) {
            return per_point<double>(points, "distance", [&](Vec2 p) { return f.field.distance(p); });
          },
          py::arg("points"), "per point: the any-angle shortest distance to the target (map units; inf if none)")
      .def_property_readonly(
          "nodes",
          [](py::object self) {
            const FieldHolder& f = self.cast<const FieldHolder&>();
            const Raster& r = f.field.raster();
            return view<double>(f.field.node_distances(), {r.ny, r.nx},
                                {static_cast<py::ssize_t>(r.nx * sizeof(double)), sizeof(double)}, 0, self);
          },
          "(ny, nx) distances of the raster's nodes (grid maps: the cell corners), a read-only view; node "
          "[j, i] at origin + (i, j) * spacing")
      .def_property_readonly("origin", [](const FieldHolder& f) {
        return py::make_tuple(f.field.raster().origin.x, f.field.raster().origin.y);
      })
      .def_property_readonly("spacing", [](const FieldHolder& f) { return f.field.raster().spacing; });
  m.def(
      "any_angle_field",
      [](const MapSpec& map) {
        py::gil_scoped_release free;
        return std::make_shared<FieldHolder>(FieldHolder{map, AnyAngleField::for_map(map)});
      },
      py::arg("map"), "The any-angle field a map's paths are scored against.");
}

}  // namespace rbfnav::python
