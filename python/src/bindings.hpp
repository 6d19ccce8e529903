// The pieces of the rbfnav Python module (_core), one file per part of the
// engine it exposes; module.cpp calls each. Shared here: how an (N, 2)
// array of points enters the engine.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <span>
#include <string>

#include "rbfnav/base/geometry.hpp"

namespace rbfnav::python {

namespace py = pybind11;

/// A C-contiguous float64 array, as the engine reads points.
using PointArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// The points of an (N, 2) array (N may be 0), as the engine's Vec2: no copy
/// where the array is already C-contiguous float64 (forcecast copies
/// otherwise). Throws ValueError naming `what` for another shape or a
/// non-finite coordinate. Valid while `points` lives.
std::span<const Vec2> as_points(const PointArray& points, const char* what);

/// f(p) for every point p of an (N, 2) array (as_points), into a new 1-D
/// array of N values; f runs without the GIL, so it may only read engine
/// state.
template <class T, class F>
py::array_t<T> per_point(const PointArray& points, const char* what, F&& f) {
  const std::span<const Vec2> p = as_points(points, what);
  py::array_t<T> out(static_cast<py::ssize_t>(p.size()));
  T* const o = out.mutable_data();
  py::gil_scoped_release free;
  for (std::size_t i = 0; i < p.size(); ++i) o[i] = f(p[i]);
  return out;
}

void bind_errors(py::module_& m);
void bind_maps(py::module_& m);
void bind_network(py::module_& m);
void bind_training(py::module_& m);
void bind_environment(py::module_& m);

}  // namespace rbfnav::python
