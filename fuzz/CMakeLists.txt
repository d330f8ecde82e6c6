# libFuzzer targets (issue 7). Configure a separate build with clang:
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -DNUSSELT_FUZZ=ON -DNUSSELT_BUILD_TESTS=OFF \
#     -DNUSSELT_BUILD_BENCH=OFF -DNUSSELT_BUILD_PYTHON=OFF \
#     -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined"
# (fuzz/run.sh does exactly this). The targets: fuzz_core (core API), fuzz_scene (scene
# parser) and fuzz_mesh (PLY and serialized mesh readers; both only when the renderer is built).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "NUSSELT_FUZZ=ON needs clang (libFuzzer): CC=clang CXX=clang++ cmake ...")
endif()

set(_fuzz_warn -Wall -Wextra)
set(_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)

add_executable(fuzz_core fuzz_core.cpp)
# the per-sample checks of `nusselt selftest` (src/selftest/selftest_checks.h)
target_link_libraries(fuzz_core PRIVATE nusselt::core nusselt::selftest)
target_compile_options(fuzz_core PRIVATE ${_fuzz_flags} ${_fuzz_warn})
target_link_options(fuzz_core PRIVATE ${_fuzz_flags})

if(TARGET nusselt_render AND EXISTS ${PROJECT_SOURCE_DIR}/src/render/render.h)
  add_executable(fuzz_scene fuzz_scene.cpp)
  target_link_libraries(fuzz_scene PRIVATE nusselt_render)
  target_compile_options(fuzz_scene PRIVATE ${_fuzz_flags} ${_fuzz_warn})
  target_link_options(fuzz_scene PRIVATE ${_fuzz_flags})
  add_executable(fuzz_mesh fuzz_mesh.cpp)
  target_link_libraries(fuzz_mesh PRIVATE nusselt_render)
  target_compile_options(fuzz_mesh PRIVATE ${_fuzz_flags} ${_fuzz_warn})
  target_link_options(fuzz_mesh PRIVATE ${_fuzz_flags})
endif()
