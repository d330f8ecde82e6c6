# Report tests: the helpers (JSON, metrics, map-figure data) and, end to end, a tiny report
# opened in headless Chromium (every image and plot loads, no script errors, screenshot).
if(NOT TARGET nusselt_report)
  return()
endif()

add_executable(nusselt_report_tests test_report.cpp)
target_link_libraries(nusselt_report_tests PRIVATE nusselt_report GTest::gtest_main nusselt_warnings)
gtest_discover_tests(nusselt_report_tests DISCOVERY_TIMEOUT 60)

find_program(NUSSELT_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(NUSSELT_CHROMIUM NAMES chromium chromium-browser google-chrome)
if(TARGET nusselt AND NUSSELT_SYSTEM_PYTHON)
  add_test(NAME report.plot_map
    COMMAND ${NUSSELT_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/plot_map_test.py
            --nusselt $<TARGET_FILE:nusselt> --out ${CMAKE_CURRENT_BINARY_DIR}/plot_map)
  set_tests_properties(report.plot_map PROPERTIES TIMEOUT 60 SKIP_RETURN_CODE 77)
  if(TARGET nusselt_render)
    add_test(NAME report.browser
      COMMAND ${NUSSELT_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.py
              --nusselt $<TARGET_FILE:nusselt> --chromium "${NUSSELT_CHROMIUM}"
              --out ${CMAKE_CURRENT_BINARY_DIR}/browser --scenes ${PROJECT_SOURCE_DIR}/scenes)
    set_tests_properties(report.browser PROPERTIES TIMEOUT 900 SKIP_RETURN_CODE 77)
  endif()
endif()
