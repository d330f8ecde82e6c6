// cuda_check: the core compiled as device code against the same code on the CPU (issue 6).
// For 1e6 random (configuration, u) inputs of the issue-3 mix: directions, pdf and the
// inverse from each map, float and double; prints the largest difference in ulps of the
// type and the fraction of bit-identical results. Exit 1 on a NaN or a gross mismatch.
//   cuda_check [N]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <type_traits>
#include <vector>

#include "cuda_common.cuh"

namespace {

using namespace nusselt;

constexpr int kOut = 6; // direction x, y, z, pdf, inverse s, t

template <class T>
NUSSELT_HOST_DEVICE void evaluate(Map map, uint32_t k, T* out) {
  double a, b;
  gpu::mix_config(k, &a, &b);
  const ProjectedCap<T> cap = ProjectedCap<T>::local(T(a), T(b));
  const Vec2<T> u{T(gpu::unit(gpu::hash32(3 * k + 11))), T(gpu::unit(gpu::hash32(3 * k + 12)))};
  const DirectionSample<T> s = cap.sample(map, u);
  const Vec2<T> v = cap.invert(map, s.direction);
  out[0] = s.direction.x;
  out[1] = s.direction.y;
  out[2] = s.direction.z;
  out[3] = s.pdf;
  out[4] = v.x;
  out[5] = v.y;
}

template <class T>
__global__ void check_kernel(Map map, int n, T* out) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < n) evaluate<T>(map, uint32_t(i), out + size_t(kOut) * i);
}

// Distance in units in the last place: the number of representable values between a, b.
template <class T>
double ulps(T a, T b) {
  if (a == b) return 0;
  if (std::isnan(a) || std::isnan(b)) return INFINITY;
  using I = typename std::conditional<sizeof(T) == 4, int32_t, int64_t>::type;
  I ia, ib;
  std::memcpy(&ia, &a, sizeof a);
  std::memcpy(&ib, &b, sizeof b);
  if (ia < 0) ia = std::numeric_limits<I>::min() - ia;
  if (ib < 0) ib = std::numeric_limits<I>::min() - ib;
  return std::fabs(double(ia) - double(ib));
}

template <class T>
bool check(Map map, int n) {
  std::vector<T> gpu(size_t(kOut) * n), cpu(size_t(kOut) * n);
  T* d = nullptr;
  NUSSELT_CUDA_CHECK(cudaMalloc(&d, sizeof(T) * gpu.size()));
  check_kernel<T><<<(n + 127) / 128, 128>>>(map, n, d);
  NUSSELT_CUDA_CHECK(cudaGetLastError());
  NUSSELT_CUDA_CHECK(cudaMemcpy(gpu.data(), d, sizeof(T) * gpu.size(), cudaMemcpyDeviceToHost));
  NUSSELT_CUDA_CHECK(cudaFree(d));
  for (int i = 0; i < n; ++i) evaluate<T>(map, uint32_t(i), cpu.data() + size_t(kOut) * i);
  double worst[3] = {0, 0, 0}; // direction, pdf, inverse
  long exact = 0, nan = 0;
  for (int i = 0; i < n; ++i) {
    bool same = true;
    for (int c = 0; c < kOut; ++c) {
      const T g = gpu[size_t(kOut) * i + c], h = cpu[size_t(kOut) * i + c];
      const double e = ulps(g, h);
      if (std::isnan(g) || std::isnan(h)) ++nan;
      double& w = worst[c < 3 ? 0 : c == 3 ? 1 : 2];
      if (e > w) w = e;
      same = same && e == 0;
    }
    exact += same;
  }
  std::printf("%-9s %-7s max ulps: direction %8.0f  pdf %8.0f  inverse %8.0f   bit-identical "
              "%.4f   NaN %ld\n",
              map_name(map), sizeof(T) == 4 ? "float" : "double", worst[0], worst[1], worst[2],
              double(exact) / n, nan);
  // Device libm differs from glibc by an ulp or two per call; anything large is a bug.
  const double gross = sizeof(T) == 4 ? 4096 : 1 << 26;
  return nan == 0 && worst[0] < gross && worst[1] < gross && worst[2] < gross;
}

} // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 1000000;
  if (n <= 0) {
    std::fprintf(stderr, "usage: cuda_check [N]\n");
    return 2;
  }
  cudaDeviceProp prop;
  NUSSELT_CUDA_CHECK(cudaGetDeviceProperties(&prop, 0));
  std::printf("# %s: GPU vs CPU for %d inputs (issue-3 mix)\n", prop.name, n);
  bool ok = true;
  for (Map m : kMaps) {
    ok = check<float>(m, n) && ok;
    ok = check<double>(m, n) && ok;
  }
  std::printf("%s\n", ok ? "cuda_check: OK" : "cuda_check: FAILED");
  return ok ? 0 : 1;
}
