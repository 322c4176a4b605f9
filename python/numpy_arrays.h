// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The Python module's arguments as the package's types: poses (numpy arrays of any numeric dtype and layout)
// as points, faces (an integer array or a sequence of sequences) as index lists, with messages that name the
// argument and what was expected.

#ifndef ISOMETRIC_MORPHING_PYTHON_NUMPY_ARRAYS_H
#define ISOMETRIC_MORPHING_PYTHON_NUMPY_ARRAYS_H

#include "pose_pair_io.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstddef>
#include <string>
#include <vector>

namespace isometric_morphing_python {

namespace py = pybind11;
using isometric_morph_io::Point;

typedef py::array_t<double, py::array::c_style | py::array::forcecast> Coordinates;

// `values` as a C-contiguous float64 array of `dimensions` dimensions, the last of size 3 (converted from any
// numeric dtype or layout); `name` and `shape` ("(n, 3)") in the messages.
inline Coordinates coordinates_of(const py::handle& values, const std::string& name, const std::string& shape,
                           py::ssize_t dimensions)
{
  const py::array as_array = py::array::ensure(values);
  const char kind = as_array ? as_array.dtype().kind() : '?';
  if(kind != 'f' && kind != 'i' && kind != 'u')
    throw py::type_error(name + " must be an array of numbers of shape " + shape);
  const Coordinates coordinates = Coordinates::ensure(as_array);
  if(coordinates.ndim() != dimensions || coordinates.shape(dimensions - 1) != 3)
    throw py::value_error(name + " must have shape " + shape + ", got " +
                          std::string(py::str(py::tuple(as_array.attr("shape")))));
  return coordinates;
}

// The vertices of a pose given as an (n, 3) array-like of numbers; `name` ("V0", "keys[2]") in the messages.
inline std::vector<Point> points_of(const py::handle& pose, const std::string& name)
{
  const Coordinates coordinates = coordinates_of(pose, name, "(n, 3)", 2);
  std::vector<Point> points;
  const auto c = coordinates.unchecked<2>();
  for(py::ssize_t i = 0; i < c.shape(0); ++i) points.emplace_back(c(i, 0), c(i, 1), c(i, 2));
  return points;
}

// The faces, as an (m, k) array of integers or a sequence of sequences of integers, 0-based.
inline std::vector<std::vector<std::size_t> > polygons_of(const py::handle& faces)
{
  std::vector<std::vector<std::size_t> > polygons;
  auto index = [](const py::handle& value, std::size_t f) {
    if(py::isinstance<py::float_>(value) || !(py::isinstance<py::int_>(value) || py::hasattr(value, "__index__")))
      throw py::type_error("F: face " + std::to_string(f) + " has a vertex index that is not an integer");
    const long long i = py::reinterpret_borrow<py::object>(value).cast<long long>();
    if(i < 0) throw py::value_error("F: face " + std::to_string(f) + " has the negative vertex index " + std::to_string(i));
    return std::size_t(i);
  };
  if(py::isinstance<py::array>(faces)) {
    const py::array array = py::reinterpret_borrow<py::array>(faces);
    if(array.dtype().kind() != 'i' && array.dtype().kind() != 'u')
      throw py::type_error("F must hold integers (vertex indices from 0), got dtype " + std::string(py::str(array.dtype())));
    if(array.ndim() != 2 || array.shape(1) < 3)
      throw py::value_error("F must have shape (m, k) with k >= 3, got " + std::string(py::str(py::tuple(array.attr("shape")))));
    const auto indices = py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(array);
    const auto f = indices.unchecked<2>();
    for(py::ssize_t i = 0; i < f.shape(0); ++i) {
      polygons.emplace_back();
      for(py::ssize_t k = 0; k < f.shape(1); ++k) {
        if(f(i, k) < 0)
          throw py::value_error("F: face " + std::to_string(i) + " has the negative vertex index " + std::to_string(f(i, k)));
        polygons.back().push_back(std::size_t(f(i, k)));
      }
    }
    return polygons;
  }
  if(!py::isinstance<py::sequence>(faces))
    throw py::type_error("F must be an (m, k) array of integers or a list of lists of vertex indices");
  std::size_t f = 0;
  for(const py::handle face : faces) {
    if(!py::isinstance<py::sequence>(face))
      throw py::type_error("F: face " + std::to_string(f) + " is not a sequence of vertex indices");
    polygons.emplace_back();
    for(const py::handle value : face) polygons.back().push_back(index(value, f));
    ++f;
  }
  return polygons;
}


} // namespace isometric_morphing_python

#endif
