# The `nusselt` Python module (issue 6): pybind11 + Debian's python3 (docs/python.md).
# Use from the build tree: PYTHONPATH=<build>/python /usr/bin/python3 -c "import nusselt";
# `pip install .` builds this target through setup.py (docs/python.md).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  # The python3 first on PATH may be a pyenv one without numpy: prefer Debian's.
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter for the nusselt module")
endif()
find_package(Python 3.8 COMPONENTS Interpreter Development.Module QUIET)
if(Python_FOUND)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(STATUS "nusselt: Python module skipped (python3 development files or pybind11 not found)")
  return()
endif()

# NO_EXTRAS: no LTO (serial LTRANS on small CI machines; the loops are in one TU anyway).
pybind11_add_module(nusselt_py NO_EXTRAS nusselt_module.cpp)
# (nusselt::core carries the GCC SLP work-around that keeps u rounded to float.)
target_link_libraries(nusselt_py PRIVATE nusselt::core nusselt_warnings)

# The renderer and the report (nusselt.render, nusselt.report: issue 32), when built. Their
# static libraries go into a shared module, so they are compiled position-independent;
# -fno-semantic-interposition keeps the code the compiler makes as for the executable
# (calls inside a library may still be inlined), so the CLI is as fast as before.
if(TARGET nusselt_render AND TARGET nusselt_report)
  target_sources(nusselt_py PRIVATE render_bindings.cpp report_bindings.cpp)
  target_link_libraries(nusselt_py PRIVATE nusselt_render nusselt_report)
  target_compile_definitions(nusselt_py PRIVATE NUSSELT_PY_HAVE_RENDER=1)
  foreach(lib nusselt_common nusselt_render nusselt_report)
    set_property(TARGET ${lib} PROPERTY POSITION_INDEPENDENT_CODE ON)
    target_compile_options(${lib} PRIVATE
      $<$<COMPILE_LANG_AND_ID:CXX,GNU,Clang>:-fno-semantic-interposition>)
  endforeach()
else()
  message(STATUS "nusselt: Python module without render/report (the renderer is not built)")
endif()
set_target_properties(nusselt_py PROPERTIES
  OUTPUT_NAME nusselt
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)

# Installed where Debian's python3 looks: <prefix>/lib/python3.X/dist-packages is on its
# sys.path for both prefixes /usr/local (the default) and /usr.
set(NUSSELT_PYTHON_INSTALL_DIR
  "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
  CACHE STRING "Install directory of the nusselt Python module, relative to the prefix")
install(TARGETS nusselt_py LIBRARY DESTINATION ${NUSSELT_PYTHON_INSTALL_DIR} COMPONENT python)
