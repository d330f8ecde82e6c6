# Benchmarks (issue 3): built by default, never run by ctest. See docs/performance.md.
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "nusselt: Google Benchmark not found, nusselt_bench skipped")
else()
  add_executable(nusselt_bench nusselt_bench.cpp)
  target_link_libraries(nusselt_bench PRIVATE nusselt::core nusselt::common benchmark::benchmark
    nusselt_warnings)
  if(TARGET nusselt_render)
    # issue 29: light trees against the number of lights
    add_executable(nusselt_light_tree_bench light_tree_bench.cpp)
    target_link_libraries(nusselt_light_tree_bench PRIVATE nusselt_render benchmark::benchmark
      nusselt_warnings)
  endif()
endif()

# Callgrind driver and Newton-iteration sweep (needs only valgrind's header).
find_path(NUSSELT_VALGRIND_INCLUDE valgrind/callgrind.h)
if(NUSSELT_VALGRIND_INCLUDE)
  add_executable(nusselt_bench_profile profile.cpp profile_setup.cpp)
  target_include_directories(nusselt_bench_profile PRIVATE ${NUSSELT_VALGRIND_INCLUDE})
  target_link_libraries(nusselt_bench_profile PRIVATE nusselt::core nusselt::common
    nusselt_warnings)
endif()

# CUDA: cuda_bench (throughput) and cuda_check (GPU vs CPU, in ulps). Compile and link
# without a GPU; running them needs one.
if(NUSSELT_CUDA)
  if(NOT CMAKE_CUDA_COMPILER AND EXISTS /usr/local/cuda/bin/nvcc)
    set(CMAKE_CUDA_COMPILER /usr/local/cuda/bin/nvcc)
  endif()
  if(NOT DEFINED CMAKE_CUDA_ARCHITECTURES)
    # H100 code plus PTX for anything newer (JIT-compiled by the driver).
    set(CMAKE_CUDA_ARCHITECTURES 90-real 90-virtual)
  endif()
  enable_language(CUDA)
  find_package(CUDAToolkit REQUIRED)
  foreach(t cuda_bench cuda_check)
    add_executable(${t} ${t}.cu)
    set_target_properties(${t} PROPERTIES CUDA_STANDARD 17 CUDA_STANDARD_REQUIRED ON)
    target_link_libraries(${t} PRIVATE nusselt::core nusselt::common CUDA::cudart)
    target_compile_options(${t} PRIVATE $<$<COMPILE_LANGUAGE:CUDA>:-Xcompiler=-Wall,-Wextra>)
  endforeach()
endif()
