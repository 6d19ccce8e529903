// The PRBF network: built from a map and parameters (or loaded from a
// model), V at an (N, 2) array of points through the truncated SIMD path,
// the y values as a writable numpy view, and the learner's greedy candidate
// search for a batch of positions.
#include <pybind11/stl.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "bindings.hpp"
#include "network_handle.hpp"
#include "rbfnav/experiment/model_io.hpp"
#include "rbfnav/learning/learner.hpp"
#include "rbfnav/learning/parameters.hpp"

namespace rbfnav::python {

ExperimentOptions validated_options(const std::string& preset, const std::vector<std::string>& assignments) {
  ExperimentOptions o = options_from(preset, assignments);
  validate(o);
  return o;
}

namespace {

std::shared_ptr<NetworkHandle> initial_network(const std::shared_ptr<MapSpec>& map, const std::string& preset,
                                               const std::vector<std::string>& assignments) {
  const ExperimentOptions o = validated_options(preset, assignments);
  py::gil_scoped_release free;
  auto structure = make_network_structure(*map, o);
  return std::make_shared<NetworkHandle>(map, o, make_initial_network(structure, *map, o));
}

}  // namespace

void bind_network(py::module_& m) {
  py::class_<NetworkHandle, std::shared_ptr<NetworkHandle>>(
      m, "Network",
      "V(x) as a normalized Gaussian RBF network on a lattice (rbfnav.network() builds one, a model holds one)")
      .def_property_readonly("size", [](const NetworkHandle& h) { return h.net.size(); }, "neurons")
      .def_property_readonly("map", [](const NetworkHandle& h) { return std::const_pointer_cast<MapSpec>(h.map); })
      .def_property_readonly("cutoff", [](const NetworkHandle& h) { return h.net.structure().cutoff(); },
                             "the truncation radius of every sum (map units)")
      .def(
          "value",
          [](NetworkHandle& h, const PointArray& points) {
            const auto p = as_points(points, "value");
            py::array_t<double> out(static_cast<py::ssize_t>(p.size()));
            h.net.ys_for_writing();  // y may have been written through the view: no gather of before is reused
            {
              py::gil_scoped_release free;
              h.net.values(p, {out.mutable_data(), p.size()}, h.ws);
            }
            return out;
          },
          py::arg("points"), "V at each point of an (N, 2) array (truncated sum, float SIMD kernel)")
      .def(
          "value_dense",
          [](const NetworkHandle& h, const PointArray& points) {
            return per_point<double>(points, "value_dense", [&](Vec2 p) { return h.net.value_dense(p); });
          },
          py::arg("points"), "V summed over every neuron in double: the reference (slow)")
      .def_property_readonly(
          "y",
          [](py::object self) {
            NetworkHandle& h = self.cast<NetworkHandle&>();
            const std::span<double> y = h.net.ys_for_writing();
            return py::array_t<double>({static_cast<py::ssize_t>(y.size())}, {sizeof(double)}, y.data(), self);
          },
          "the neurons' values y_p, a writable view (no copy): what is written is what value() and greedy() read")
      .def_property_readonly(
          "centres",
          [](const NetworkHandle& h) {
            const NeuronLayout& l = h.net.structure().layout();
            py::array_t<double> out({static_cast<py::ssize_t>(l.size()), py::ssize_t{2}});
            double* o = out.mutable_data();
            for (std::size_t i = 0; i < l.size(); ++i) o[2 * i] = l.cx()[i], o[2 * i + 1] = l.cy()[i];
            return out;
          },
          "(size, 2) neuron centres, map units (a copy); the last is the target's neuron")
      .def(
          "nearest",
          [](const NetworkHandle& h, const PointArray& points) {
            return per_point<std::uint32_t>(points, "nearest", [&](Vec2 p) { return h.net.nearest(p); });
          },
          py::arg("points"), "the index of the neuron nearest to each point")
      .def(
          "greedy",
          [](NetworkHandle& h, const PointArray& points) {
            const auto p = as_points(points, "greedy");
            const auto n = static_cast<py::ssize_t>(p.size());
            py::array_t<bool> found(n);
            py::array_t<std::int32_t> candidate(n);
            py::array_t<double> heading(n), value(n), point({n, py::ssize_t{2}});
            h.net.ys_for_writing();
            {
              py::gil_scoped_release free;
              for (std::size_t i = 0; i < p.size(); ++i) {
                const CandidateChoice c = h.search.choose(h.net, h.sensor, p[i], h.ws);
                found.mutable_data()[i] = c.found;
                candidate.mutable_data()[i] = c.candidate;
                heading.mutable_data()[i] = c.heading;
                value.mutable_data()[i] = c.value;
                point.mutable_data()[2 * i] = c.point.x;
                point.mutable_data()[2 * i + 1] = c.point.y;
              }
            }
            py::dict d;
            d["found"] = found;
            d["candidate"] = candidate;
            d["heading"] = heading;
            d["value"] = value;
            d["point"] = point;
            return d;
          },
          py::arg("positions"),
          "The learner's greedy step from each position of an (N, 2) array: the candidate on the circle of "
          "radius R with the largest V (among those the sensor's ray reaches, where learner.reachable_candidates). "
          "A dict of arrays: found, candidate (index k: heading 2 pi k / K), heading, value, point (N, 2).")
      .def("parameters", [](const NetworkHandle& h) { return parameter_values(h.options); },
           "every parameter of the network's options, key -> text")
      .def("__repr__", [](const NetworkHandle& h) {
        return "<rbfnav.Network of " + std::to_string(h.net.size()) + " neurons on '" + h.map->name + "'>";
      });

  // For bench/python_binding_benchmark.py: the same values() call timed in
  // C++ alone (median of `rounds`), so the binding's own cost is a ratio
  // within one run.
  m.def(
      "_time_values",
      [](NetworkHandle& h, const PointArray& points, int rounds) {
        const auto p = as_points(points, "points");
        std::vector<double> out(p.size());
        std::vector<double> seconds;
        py::gil_scoped_release free;
        for (int r = 0; r < rounds; ++r) {
          const auto t0 = std::chrono::steady_clock::now();
          h.net.values(p, out, h.ws);
          seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        }
        std::sort(seconds.begin(), seconds.end());
        return seconds[seconds.size() / 2];
      },
      py::arg("network"), py::arg("points"), py::arg("rounds"));
  m.def("_network", &initial_network, py::arg("map"), py::arg("preset"), py::arg("assignments"));
  m.def(
      "load_model",
      [](const std::string& dir) {
        LoadedModel lm = load_model(dir);
        auto map = std::make_shared<MapSpec>(lm.map);
        return std::make_shared<NetworkHandle>(map, lm.options, std::move(lm.network));
      },
      py::arg("dir"), "A learned network from a run's folder (model.json, model.bin), with its map and parameters.");
}

}  // namespace rbfnav::python
