# nusselt_render: the Mitsuba-3-XML renderer behind `nusselt render` (Embree 3, TBB,
# OpenEXR, pugixml, tinyobjloader, zlib, stb_image_write).
find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(OpenEXR REQUIRED)
find_package(pugixml REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(ZLIB REQUIRED)
find_library(NUSSELT_STB_LIBRARY NAMES stb REQUIRED)
find_path(NUSSELT_STB_INCLUDE stb/stb_image_write.h REQUIRED)

# The default scene, embedded at configure time (re-run when the XML changes).
set(_default_scene ${PROJECT_SOURCE_DIR}/scenes/default.xml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_default_scene})
file(READ ${_default_scene} NUSSELT_DEFAULT_SCENE_XML)
configure_file(default_scene.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/default_scene.cpp @ONLY)

add_library(nusselt_render STATIC
  accel.cpp bsdf.cpp bsdfs/dielectric.cpp bsdfs/mask.cpp bsdfs/microfacet.cpp image_io.cpp
  parser.cpp
  parser_bsdf.cpp parser_mesh.cpp parser_xml.cpp parser_sensor.cpp parser_texture.cpp
  parser_emitter.cpp textures/texture.cpp textures/bitmap.cpp textures/checkerboard.cpp
  render.cpp sampler.cpp camera.cpp integrator.cpp direct.cpp path.cpp
  lights/light.cpp lights/sphere.cpp lights/sun.cpp lights/mesh_area.cpp lights/point.cpp
  lights/constant.cpp lights/spot.cpp lights/envmap.cpp light_bounds.cpp light_tree.cpp
  scene_gen.cpp
  spectra/spectrum.cpp spectra/cie_tables.cpp shapes/ply.cpp shapes/serialized.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/default_scene.cpp)
target_include_directories(nusselt_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  PRIVATE ${NUSSELT_STB_INCLUDE})
target_link_libraries(nusselt_render
  PUBLIC nusselt::core nusselt::common
  PRIVATE embree TBB::tbb OpenEXR::OpenEXR pugixml::pugixml tinyobjloader::tinyobjloader ZLIB::ZLIB
          ${NUSSELT_STB_LIBRARY} nusselt_warnings)
