# Reliability tests (issue 7): the error-handling audit of the command line (one ctest per
# case of cli_errors.sh) and a small `nusselt selftest` sweep. Needs the nusselt tool.
if(NOT TARGET nusselt)
  return()
endif()
find_program(NUSSELT_BASH bash)
if(NOT NUSSELT_BASH)
  message(STATUS "tests/reliability: bash not found, CLI error audit skipped")
else()
  set(_driver ${CMAKE_CURRENT_SOURCE_DIR}/cli_errors.sh)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_driver})
  execute_process(COMMAND ${NUSSELT_BASH} ${_driver} nusselt --list
    OUTPUT_VARIABLE _cases OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _rc)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "tests/reliability: ${_driver} --list failed")
  endif()
  string(REPLACE "\n" ";" _cases "${_cases}")
  foreach(c IN LISTS _cases)
    add_test(NAME reliability.cli.${c}
      COMMAND ${NUSSELT_BASH} ${_driver} $<TARGET_FILE:nusselt> ${c})
    set_tests_properties(reliability.cli.${c} PROPERTIES LABELS "reliability;cli" TIMEOUT 60)
  endforeach()
endif()

# The adversarial sweep, small enough for the normal suite (CI runs 1e7 separately).
add_test(NAME reliability.selftest
  COMMAND $<TARGET_FILE:nusselt> selftest --samples 1000000 --examples 1)
set_tests_properties(reliability.selftest PROPERTIES LABELS "reliability" TIMEOUT 300)
