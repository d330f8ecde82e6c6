# Renderer tests: unit tests (GoogleTest) and black-box tests of `nusselt render`.
if(NOT TARGET nusselt_render)
  return()
endif()

find_package(ZLIB REQUIRED) # the serialized-mesh tests write their files
add_executable(nusselt_render_tests test_render.cpp test_parser.cpp test_bsdf.cpp
  test_spectra_sensors.cpp test_meshes.cpp test_dielectric.cpp test_textures.cpp
  test_emitters.cpp)
target_link_libraries(nusselt_render_tests PRIVATE nusselt_render nusselt::core nusselt::common
  ZLIB::ZLIB GTest::gtest_main nusselt_warnings)
target_compile_definitions(nusselt_render_tests PRIVATE
  NUSSELT_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes"
  NUSSELT_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(nusselt_render_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS render)

if(TARGET nusselt)
  set(_cli ${CMAKE_CURRENT_SOURCE_DIR}/run_cli.cmake)
  set(_data ${CMAKE_CURRENT_SOURCE_DIR}/data)
  set(_out ${CMAKE_CURRENT_BINARY_DIR}/cli_out)
  file(MAKE_DIRECTORY ${_out})
  # name, expected exit code, stderr regex, arguments...
  function(render_cli_test name rc regex)
    add_test(NAME render_cli.${name}
      COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:nusselt> -DRC=${rc} "-DREGEX=${regex}"
              "-DARGS=${ARGN}" -DOUT=${_out} -P ${_cli})
    set_tests_properties(render_cli.${name} PROPERTIES LABELS render RESOURCE_LOCK render_cli_keep_exr)
  endfunction()
  # name, stdout regex, arguments... (exit code 0)
  function(render_cli_stdout_test name regex)
    add_test(NAME render_cli.${name}
      COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:nusselt> -DRC=0 "-DREGEX=" "-DSTDOUT_REGEX=${regex}"
              "-DARGS=${ARGN}" -DOUT=${_out} -P ${_cli})
    set_tests_properties(render_cli.${name} PROPERTIES LABELS render RESOURCE_LOCK render_cli_keep_exr)
  endfunction()
  render_cli_test(help 0 "" render --help)
  render_cli_test(default_scene 0 "samples/s" render -o ${_out}/default.png --spp 1 --width 64 --height 48)
  render_cli_test(plates 0 "samples/s" render ${PROJECT_SOURCE_DIR}/scenes/plates.xml
    -o ${_out}/plates.exr --spp 4 -D width=128 -D height=80)
  render_cli_test(plates_path 0 "samples/s" render ${_data}/path_box.xml -o ${_out}/path.pfm --spp 2)
  render_cli_test(missing_file 2 "nope\\.xml: cannot open scene file" render ${_out}/nope.xml)
  render_cli_test(unknown_plugin 2 "unknown_plugin\\.xml:6: unknown BSDF plugin \"velvet\"" render
    ${_data}/unknown_plugin.xml -o ${_out}/keep.exr)
  render_cli_test(malformed 2 "malformed\\.xml:[0-9]+: malformed XML" render ${_data}/malformed.xml
    -o ${_out}/keep.exr)
  render_cli_test(missing_obj 2 "missing_obj\\.xml:5: cannot open OBJ file" render
    ${_data}/missing_obj.xml -o ${_out}/keep.exr)
  # damaged images for a bitmap texture: one line naming the file and what is wrong, exit 2
  render_cli_test(truncated_png 2 "bad_image\\.xml:6: cannot read image '.*truncated\\.png': corrupt image"
    render ${_data}/bad_image.xml -D img=truncated.png -o ${_out}/keep.exr)
  render_cli_test(garbage_jpg 2 "bad_image\\.xml:6: cannot read image '.*garbage\\.jpg': not a supported image"
    render ${_data}/bad_image.xml -D img=garbage.jpg -o ${_out}/keep.exr)
  render_cli_test(truncated_exr 2 "bad_image\\.xml:6: .*truncated\\.exr: cannot read EXR"
    render ${_data}/bad_image.xml -D img=truncated.exr -o ${_out}/keep.exr)
  render_cli_test(truncated_hdr 2 "bad_image\\.xml:6: cannot read image '.*truncated\\.hdr': truncated image"
    render ${_data}/bad_image.xml -D img=truncated.hdr -o ${_out}/keep.exr)
  render_cli_test(nan_param 2 "nan_param\\.xml:6: value 'nan' is NaN or infinite" render
    ${_data}/nan_param.xml -D radius=nan -o ${_out}/keep.exr)
  render_cli_test(undefined_var 2 "undefined_var\\.xml:5: undefined parameter '\\$r'" render
    ${_data}/undefined_var.xml -o ${_out}/keep.exr)
  render_cli_test(bad_define 2 "-D expects name=value" render -D foo -o ${_out}/keep.exr)
  render_cli_test(bad_strategy 2 "light-sampling" render --light-sampling uniform)
  render_cli_test(bad_extension 2 "use a \\.exr, \\.pfm or \\.png" render -o ${_out}/x.jpg)
  # a published Mitsuba scene with <path> and <include>, unchanged
  render_cli_test(published_include 0 "samples/s" render ${_data}/veach/veach_mis_direct.xml
    -o ${_out}/veach.png --spp 1 --width 96 --height 64)
  # Mitsuba 3 features as published scenes use them (moment, spectra, PLY, shapegroup, crop)
  render_cli_test(mitsuba_features 0 "moment" render ${_data}/mitsuba_features.xml
    -o ${_out}/features.png)
  render_cli_test(truncated_ply 2 "truncated_ply\\.xml:5: PLY file '.*truncated\\.ply': truncated data"
    render ${_data}/truncated_ply.xml -o ${_out}/keep.exr)
  render_cli_test(undeclared_define 2 "path_box\\.xml: -D nope=1: the scene has no parameter 'nope'"
    render ${_data}/path_box.xml -D nope=1 -o ${_out}/keep.exr)
  # checked before rendering: nothing is written
  render_cli_test(reference_size 2 "reference '.*ref_2x2\\.pfm' is 2x2, the render would be 64x48"
    render --reference ${_data}/ref_2x2.pfm --width 64 --height 48 -o ${_out}/keep.exr)
  render_cli_test(bad_light_selection 2 "light-selection" render --light-selection random)
  render_cli_test(pixel_center 0 "[a-z]+ light selection" render --pixel-center --light-selection power
    --spp 1 --width 32 --height 24 -o ${_out}/pc.png)
  # issue 29: light trees, generated scenes of many lights, and bad light input
  render_cli_test(make_scene 0 "" make-scene many-lights --count 300 --seed 4 --sun
    -o ${_out}/many_lights.xml)
  set_tests_properties(render_cli.make_scene PROPERTIES FIXTURES_SETUP many_lights)
  foreach(sel bvh tree)
    render_cli_test(many_lights_${sel} 0 "${sel} light selection" render ${_out}/many_lights.xml
      --light-selection ${sel} --spp 1 -D width=32 -D height=24 -o ${_out}/many_${sel}.exr)
    set_tests_properties(render_cli.many_lights_${sel} PROPERTIES FIXTURES_REQUIRED many_lights)
  endforeach()
  render_cli_test(make_scene_kind 2 "make-scene: error: .*kind" make-scene few-lights -o ${_out}/x.xml)
  render_cli_test(no_emitters 2 "nan_param\\.xml: the scene has no emitters" render
    ${_data}/nan_param.xml -o ${_out}/keep.exr)
  render_cli_test(negative_radiance 2 "negative_radiance\\.xml:4: emitter radiance, intensity or irradiance is negative"
    render ${_data}/negative_radiance.xml -D L=-1 -o ${_out}/keep.exr)
  render_cli_test(zero_radius 2 "nan_param\\.xml:4: sphere radius must be positive" render
    ${_data}/nan_param.xml -D radius=0 -o ${_out}/keep.exr)
  render_cli_stdout_test(reference_json
    "^[{]\"light_sampling\":\"radial\",\"light_selection\":\"[a-z]+\",\"spp\":2,\"seconds\":[0-9.e+-]+,\"rmse\":[0-9.e+-]+,\"rmse_masked\":[0-9.e+-]+,\"masked_kept\":[0-9.e+-]+,\"mask\":\"[^\"]+\""
    render --spp 2 --width 2 --height 2 --reference ${_data}/ref_2x2.pfm -o ${_out}/ref_check.pfm -q)
endif()
add_executable(nusselt_render_light_tests test_lights.cpp)
target_link_libraries(nusselt_render_light_tests PRIVATE nusselt_render GTest::gtest_main nusselt_warnings)
gtest_discover_tests(nusselt_render_light_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS render)
add_executable(nusselt_render_tree_tests test_light_tree.cpp)
target_link_libraries(nusselt_render_tree_tests PRIVATE nusselt_render GTest::gtest_main nusselt_warnings)
gtest_discover_tests(nusselt_render_tree_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS render)
add_executable(nusselt_render_bench bench_render.cpp)
target_link_libraries(nusselt_render_bench PRIVATE nusselt_render nusselt_warnings)
