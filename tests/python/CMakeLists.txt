# pytest suite of the nusselt Python module (issue 6). Needs the module (python/) and
# Debian's python3 with pytest; compares against the CLI when it is built.
if(NOT TARGET nusselt_py)
  message(STATUS "nusselt: Python tests skipped (module not built)")
  return()
endif()
set(_nusselt_cli "")
if(TARGET nusselt)
  set(_nusselt_cli "$<TARGET_FILE:nusselt>")
endif()
add_test(NAME python.pytest
  COMMAND ${CMAKE_COMMAND} -E env
    "PYTHONPATH=$<TARGET_FILE_DIR:nusselt_py>"
    "NUSSELT_CLI=${_nusselt_cli}"
    "PYTHONDONTWRITEBYTECODE=1"
    ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python.pytest PROPERTIES TIMEOUT 300 LABELS python)
