// The robot as a step-by-step environment (navigation_environment.hpp):
// the compiled half of rbfnav.NavigationEnv. An observation is one float64
// array: x, y, heading (radians, in [0, 2 pi)), then the scan's sensor.beams ray lengths.
#include <pybind11/stl.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <numbers>

#include "bindings.hpp"
#include "network_handle.hpp"
#include "rbfnav/learning/navigation_environment.hpp"

namespace rbfnav::python {

namespace {

py::array_t<double> observation(const NavigationEnvironment& env) {
  py::array_t<double> obs(3 + env.beams());
  double* o = obs.mutable_data();
  o[0] = env.position().x;
  o[1] = env.position().y;
  const double turn = 2.0 * std::numbers::pi;  // (a reflex turns the heading past 2 pi or below 0)
  o[2] = env.heading() - turn * std::floor(env.heading() / turn);
  if (o[2] >= turn) o[2] = 0.0;
  env.scan({o + 3, static_cast<std::size_t>(env.beams())});
  return obs;
}

py::tuple step_result(const NavigationEnvironment& env, const EnvironmentStep& s) {
  py::dict info;
  info["reflexes"] = s.reflexes;
  info["simulation_steps"] = s.simulation_steps;
  return py::make_tuple(observation(env), s.reward, s.terminated, s.truncated, info);
}

}  // namespace

void bind_environment(py::module_& m) {
  py::class_<NavigationEnvironment, std::shared_ptr<NavigationEnvironment>>(m, "_Environment")
      .def(py::init([](const std::shared_ptr<MapSpec>& map, const std::string& preset,
                       const std::vector<std::string>& assignments) {
             return std::make_shared<NavigationEnvironment>(*map, validated_options(preset, assignments));
           }),
           py::arg("map"), py::arg("preset"), py::arg("assignments"))
      .def("seed", &NavigationEnvironment::seed, py::arg("seed"))
      .def("reset",
           [](NavigationEnvironment& env) {
             env.reset();
             return observation(env);
           })
      .def(
          "reset_at",
          [](NavigationEnvironment& env, double x, double y) {
            env.reset_at({x, y});
            return observation(env);
          },
          py::arg("x"), py::arg("y"))
      .def(
          "step", [](NavigationEnvironment& env, double heading) { return step_result(env, env.step(heading)); },
          py::arg("heading"))
      .def(
          "step_candidate",
          [](NavigationEnvironment& env, int k) { return step_result(env, env.step(env.candidate_heading(k))); },
          py::arg("k"))
      .def("observation", &observation)
      // For bench/python_binding_benchmark.py: n steps (candidate k mod K,
      // a new episode where one ends) in C++ alone, with the observation's
      // scan as step() makes it: seconds per step.
      .def(
          "_time_steps",
          [](NavigationEnvironment& env, int n) {
            std::vector<double> ranges(static_cast<std::size_t>(env.beams()));
            py::gil_scoped_release free;
            const auto t0 = std::chrono::steady_clock::now();
            for (int k = 0; k < n; ++k) {
              if (env.done()) env.reset();
              env.step(env.candidate_heading(k % env.candidates()));
              env.scan(ranges);
            }
            return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / n;
          },
          py::arg("n"))
      .def_property_readonly("candidates", &NavigationEnvironment::candidates)
      .def_property_readonly("beams", &NavigationEnvironment::beams)
      .def_property_readonly("range", [](const NavigationEnvironment& e) { return e.options().sensor.range; })
      .def_property_readonly("done", &NavigationEnvironment::done)
      .def_property_readonly("max_simulation_steps", &NavigationEnvironment::max_simulation_steps)
      .def_property_readonly("position",
                             [](const NavigationEnvironment& e) { return py::make_tuple(e.position().x, e.position().y); })
      .def_property_readonly("learning_steps", [](const NavigationEnvironment& e) { return e.stats().learning_steps; })
      .def_property_readonly("path_length", [](const NavigationEnvironment& e) { return e.stats().path_length; })
      .def_property_readonly("map", [](const NavigationEnvironment& e) { return std::make_shared<MapSpec>(e.map()); });
}

}  // namespace rbfnav::python
