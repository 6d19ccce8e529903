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

/// A 1-D float64 array of n values, and a 1-D bool array.
py::array_t<double> new_doubles(std::size_t n);
py::array_t<bool> new_bools(std::size_t n);

void bind_errors(py::module_& m);
void bind_maps(py::module_& m);
void bind_network(py::module_& m);
void bind_training(py::module_& m);
void bind_environment(py::module_& m);

}  // namespace rbfnav::python
