# Black-box tests of `nusselt sample` and `nusselt cap`: the command-line contract.
add_executable(nusselt_cli_tests test_cli.cpp)
target_link_libraries(nusselt_cli_tests PRIVATE GTest::gtest_main nusselt_warnings)
target_compile_definitions(nusselt_cli_tests PRIVATE NUSSELT_EXE="$<TARGET_FILE:nusselt>")
add_dependencies(nusselt_cli_tests nusselt)
gtest_discover_tests(nusselt_cli_tests DISCOVERY_TIMEOUT 60)
