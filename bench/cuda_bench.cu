// cuda_bench: GPU throughput of projected-cap sampling (issue 6). Each thread draws N
// samples; every sample gets a new random configuration from the issue-3 mix (set-up + one
// sample, the renderer case) or, with --fixed, each thread keeps one configuration.
// Prints samples/second for cone, parallel and radial, in float and double.
//   cuda_bench [--threads T] [--samples N] [--fixed]
#include <cstdio>
#include <cstring>
#include <string>

#include "cuda_common.cuh"

namespace {

using namespace nusselt;

template <class T>
__global__ void sample_kernel(Map map, int n, int fixed, uint32_t seed, float* out) {
  const uint32_t tid = blockIdx.x * blockDim.x + threadIdx.x;
  float acc = 0;
  double a, b;
  gpu::mix_config(seed + tid, &a, &b);
  ProjectedCap<T> cap = ProjectedCap<T>::local(T(a), T(b));
  for (int j = 0; j < n; ++j) {
    const uint32_t k = tid * uint32_t(n) + uint32_t(j);
    if (!fixed) {
      gpu::mix_config(seed + k, &a, &b);
      cap = ProjectedCap<T>::local(T(a), T(b));
    }
    const Vec2<T> u{T(gpu::unit(gpu::hash32(3 * k + seed))),
                    T(gpu::unit(gpu::hash32(3 * k + seed + 1)))};
    const DirectionSample<T> s = cap.sample(map, u);
    acc += float(s.direction.x + s.direction.y + s.direction.z + s.pdf);
  }
  out[tid] = acc;
}

template <class T>
double run(Map map, int threads, int n, int fixed, float* d_out) {
  const int block = 128, grid = (threads + block - 1) / block;
  sample_kernel<T><<<grid, block>>>(map, n, fixed, 1u, d_out); // warm-up
  NUSSELT_CUDA_CHECK(cudaGetLastError());
  NUSSELT_CUDA_CHECK(cudaDeviceSynchronize());
  cudaEvent_t e0, e1;
  NUSSELT_CUDA_CHECK(cudaEventCreate(&e0));
  NUSSELT_CUDA_CHECK(cudaEventCreate(&e1));
  NUSSELT_CUDA_CHECK(cudaEventRecord(e0));
  const int reps = 3;
  for (int r = 0; r < reps; ++r) sample_kernel<T><<<grid, block>>>(map, n, fixed, 7u + r, d_out);
  NUSSELT_CUDA_CHECK(cudaEventRecord(e1));
  NUSSELT_CUDA_CHECK(cudaEventSynchronize(e1));
  float ms = 0;
  NUSSELT_CUDA_CHECK(cudaEventElapsedTime(&ms, e0, e1));
  NUSSELT_CUDA_CHECK(cudaEventDestroy(e0));
  NUSSELT_CUDA_CHECK(cudaEventDestroy(e1));
  return double(reps) * double(grid * block) * double(n) / (ms * 1e-3);
}

} // namespace

int main(int argc, char** argv) {
  int threads = 1 << 20, n = 64, fixed = 0;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--threads") && i + 1 < argc)
      threads = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--samples") && i + 1 < argc)
      n = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--fixed"))
      fixed = 1;
    else {
      std::fprintf(stderr, "usage: cuda_bench [--threads T] [--samples N] [--fixed]\n");
      return 2;
    }
  }
  int dev = 0;
  cudaDeviceProp prop;
  NUSSELT_CUDA_CHECK(cudaGetDevice(&dev));
  NUSSELT_CUDA_CHECK(cudaGetDeviceProperties(&prop, dev));
  std::printf("# %s, %d threads x %d samples, %s configuration per %s\n", prop.name, threads, n,
              fixed ? "one" : "a new", fixed ? "thread" : "sample");
  float* d_out = nullptr;
  NUSSELT_CUDA_CHECK(cudaMalloc(&d_out, sizeof(float) * size_t(threads + 128)));
  std::printf("%-9s %-7s %14s %10s\n", "map", "type", "samples/s", "vs cone");
  for (int t = 0; t < 2; ++t) {
    double cone = 0;
    for (Map m : kMaps) {
      const double r = t == 0 ? run<float>(m, threads, n, fixed, d_out)
                              : run<double>(m, threads, n, fixed, d_out);
      if (m == Map::cone) cone = r;
      std::printf("%-9s %-7s %14.4g %9.2fx\n", map_name(m), t == 0 ? "float" : "double", r,
                  cone / r);
    }
  }
  NUSSELT_CUDA_CHECK(cudaFree(d_out));
  return 0;
}
