// Renderer images <-> numpy arrays of shape (H, W, 3), float32, row-major, top row first
// (the layout of render::Image, so the conversions are one copy, or none).
#pragma once
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <render.h>

#include "array_args.h"

namespace nusselt::python {

namespace py = pybind11;

// Hands the pixels to numpy without a copy (the array owns them).
inline py::array_t<float> image_to_array(render::Image&& image) {
  auto* rgb = new std::vector<float>(std::move(image.rgb));
  py::capsule owner(rgb, [](void* p) { delete static_cast<std::vector<float>*>(p); });
  return py::array_t<float>({py::ssize_t(image.height), py::ssize_t(image.width), py::ssize_t(3)},
                            rgb->data(), owner);
}

// Anything numpy turns into an (H, W, 3) array of finite numbers, rounded to float32 as the
// renderer's images are; ValueError naming `what` otherwise.
inline render::Image array_to_image(const py::object& obj, const char* what) {
  using Floats = py::array_t<float, py::array::c_style | py::array::forcecast>;
  Floats a = Floats::ensure(obj);
  if (!a) {
    PyErr_Clear();
    throw py::value_error(std::string(what) + " must be an array of numbers");
  }
  if (a.ndim() != 3 || a.shape(2) != 3)
    throw py::value_error(std::string(what) + " must have shape (H, W, 3), got " +
                          shape_str({a.shape(), a.shape() + a.ndim()}, 0));
  render::Image im;
  im.height = int(a.shape(0));
  im.width = int(a.shape(1));
  im.rgb.assign(a.data(), a.data() + a.size());
  for (float v : im.rgb)
    if (!std::isfinite(v)) throw py::value_error(std::string(what) + " contains NaN or infinity");
  return im;
}

// A per-pixel bool array of shape (H, W) as a flat row-major mask.
inline std::vector<bool> array_to_mask(const py::object& obj, int width, int height) {
  using Bools = py::array_t<bool, py::array::c_style | py::array::forcecast>;
  Bools a = Bools::ensure(obj);
  if (!a) {
    PyErr_Clear();
    throw py::value_error("mask must be an array of booleans");
  }
  if (a.ndim() != 2 || a.shape(0) != height || a.shape(1) != width)
    throw py::value_error("mask must have shape (H, W) = (" + std::to_string(height) + ", " +
                          std::to_string(width) + ") of the images");
  return std::vector<bool>(a.data(), a.data() + a.size());
}

} // namespace nusselt::python
