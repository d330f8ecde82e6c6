find_package(GTest REQUIRED)
include(GoogleTest)

# Core library tests: one executable, every test registered with ctest.
add_executable(nusselt_core_tests
  reference_integral.cpp
  test_band.cpp
  test_geometry.cpp
  test_heights.cpp
  test_lune_area.cpp
  test_maps.cpp
  test_uniformity.cpp
  test_world.cpp)
# nusselt::selftest: the invariant checks shared with `nusselt selftest` and the fuzzers
target_link_libraries(nusselt_core_tests PRIVATE nusselt::core nusselt::common nusselt::selftest
  GTest::gtest_main nusselt_warnings)
# test_band.cpp's, test_heights.cpp's and test_lune_area.cpp's 113-bit reference: GCC's libquadmath (part of every Debian GCC)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_link_libraries(nusselt_core_tests PRIVATE quadmath)
  target_compile_definitions(nusselt_core_tests PRIVATE NUSSELT_TEST_QUADMATH=1)
endif()
gtest_discover_tests(nusselt_core_tests DISCOVERY_TIMEOUT 60)

# Black-box tests of the command line: one GoogleTest harness that runs the executable.
if(TARGET nusselt)
  add_subdirectory(cli)
endif()

# Component test folders owned by their components.
foreach(sub common render report python reliability install)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
