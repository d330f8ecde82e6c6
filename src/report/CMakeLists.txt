# nusselt_report: the comparison report (`nusselt report`) and the map figures
# (`nusselt plot-map`). Plots are drawn by tools/nusselt_plots.py (matplotlib), which is
# embedded in the library so an installed binary needs no source tree.
set(NUSSELT_PLOTS_SCRIPT ${PROJECT_SOURCE_DIR}/tools/nusselt_plots.py)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${NUSSELT_PLOTS_SCRIPT})
file(READ ${NUSSELT_PLOTS_SCRIPT} NUSSELT_PLOTS_PY)
if(NUSSELT_PLOTS_PY MATCHES "\\)NUSSELT_PY")
  message(FATAL_ERROR "tools/nusselt_plots.py must not contain the raw-string delimiter")
endif()
configure_file(embedded_scripts.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_scripts.cpp @ONLY)

find_package(nlohmann_json 3 REQUIRED)
add_library(nusselt_report STATIC map_figure.cpp python_tools.cpp cone_variance.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_scripts.cpp)
target_include_directories(nusselt_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(nusselt_report PUBLIC nusselt::core nusselt::common nlohmann_json::nlohmann_json
  PRIVATE nusselt_warnings)

# The comparison report needs the renderer; without it only the map figures are built.
if(TARGET nusselt_render)
  # The phases (render_set, measure, outputs) over one ReportResult; JSON and HTML from it.
  target_sources(nusselt_report PRIVATE metrics.cpp progress.cpp render_set.cpp measure.cpp
    outputs.cpp results_json.cpp html.cpp html_tables.cpp report.cpp findings.cpp suite.cpp
    html_suite.cpp)
  target_link_libraries(nusselt_report PUBLIC nusselt_render)
  target_compile_definitions(nusselt_report PUBLIC NUSSELT_HAVE_RENDER=1)
  # The built-in suite's scenes (scenes/suite): the source tree's, else the installed copy.
  set_property(SOURCE suite.cpp APPEND PROPERTY COMPILE_DEFINITIONS
    NUSSELT_SOURCE_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes"
    NUSSELT_INSTALLED_SCENES_DIR="${CMAKE_INSTALL_FULL_DATADIR}/nusselt/scenes")
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenes/suite DESTINATION ${CMAKE_INSTALL_DATADIR}/nusselt/scenes)
endif()

install(FILES ${NUSSELT_PLOTS_SCRIPT} DESTINATION ${CMAKE_INSTALL_DATADIR}/nusselt/tools)
