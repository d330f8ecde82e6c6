# pytest suite of the nusselt Python module (issue 6). tests/ is configured before python/,
# so this refers to the module by its output directory (python/CMakeLists.txt puts it in
# <build>/python); without the module pytest collects nothing and exits 5: "skipped".
if(NOT NUSSELT_BUILD_PYTHON)
  return()
endif()
if(DEFINED Python_EXECUTABLE)
  set(_nusselt_python "${Python_EXECUTABLE}")
elseif(EXISTS /usr/bin/python3)
  set(_nusselt_python /usr/bin/python3) # Debian's, with numpy and pytest
else()
  find_program(_nusselt_python NAMES python3)
endif()
if(NOT _nusselt_python)
  message(STATUS "nusselt: Python tests skipped (no python3)")
  return()
endif()
set(_nusselt_cli "")
if(TARGET nusselt)
  set(_nusselt_cli "$<TARGET_FILE:nusselt>")
endif()
add_test(NAME python.pytest
  COMMAND ${CMAKE_COMMAND} -E env
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python"
    "NUSSELT_CLI=${_nusselt_cli}"
    "PYTHONDONTWRITEBYTECODE=1"
    ${_nusselt_python} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python.pytest PROPERTIES TIMEOUT 300 LABELS python SKIP_RETURN_CODE 5)
