// The parts of the `nusselt` module beyond the samplers, each in its own file; registered by
// nusselt_module.cpp when the renderer is built (NUSSELT_PY_HAVE_RENDER).
#pragma once
#include <pybind11/pybind11.h>

#include <string>

namespace nusselt::python {

// A scene argument that is XML text rather than a path: its first non-blank is '<'.
inline bool is_xml_text(const std::string& s) {
  const size_t first = s.find_first_not_of(" \t\r\n");
  return first != std::string::npos && s[first] == '<';
}

// render, read_image, write_image, rmse, default_scene_xml, SceneError (render_bindings.cpp).
void bind_render(pybind11::module_& m);
// report (report_bindings.cpp).
void bind_report(pybind11::module_& m);

} // namespace nusselt::python
