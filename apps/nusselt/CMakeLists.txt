find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_executable(nusselt main.cpp cli_util.cpp cmd_sample.cpp cmd_cap.cpp cmd_render.cpp
  cmd_report.cpp cmd_plot_map.cpp cmd_selftest.cpp cmd_make_scene.cpp)
target_link_libraries(nusselt PRIVATE nusselt::core nusselt::common nusselt::selftest
  CLI11::CLI11 nlohmann_json::nlohmann_json nusselt_warnings)
if(TARGET nusselt_render)
  target_link_libraries(nusselt PRIVATE nusselt_render)
endif()
if(TARGET nusselt_report)
  target_link_libraries(nusselt PRIVATE nusselt_report)
endif()
install(TARGETS nusselt RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
