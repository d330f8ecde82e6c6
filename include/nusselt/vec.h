// Small POD vector types: the core's whole linear algebra. Convert from any renderer's
// vectors in one line: nusselt::Vec3<float>{v.x, v.y, v.z}.
#pragma once
#include <cmath>

#include "config.h"

namespace nusselt {

template <class T>
struct Vec2 {
  T x, y;
};

template <class T>
struct Vec3 {
  T x, y, z;
};

template <class T>
NUSSELT_HOST_DEVICE constexpr Vec3<T> operator+(Vec3<T> a, Vec3<T> b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class T>
NUSSELT_HOST_DEVICE constexpr Vec3<T> operator-(Vec3<T> a, Vec3<T> b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class T>
NUSSELT_HOST_DEVICE constexpr Vec3<T> operator*(T s, Vec3<T> a) {
  return {s * a.x, s * a.y, s * a.z};
}
template <class T>
NUSSELT_HOST_DEVICE constexpr T dot(Vec3<T> a, Vec3<T> b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class T>
NUSSELT_HOST_DEVICE constexpr Vec3<T> cross(Vec3<T> a, Vec3<T> b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class T>
NUSSELT_HOST_DEVICE inline T length(Vec3<T> a) {
  return ::sqrt(dot(a, a));
}
template <class U, class T>
NUSSELT_HOST_DEVICE constexpr Vec3<U> vec_cast(Vec3<T> a) {
  return {static_cast<U>(a.x), static_cast<U>(a.y), static_cast<U>(a.z)};
}
template <class T>
NUSSELT_HOST_DEVICE inline bool is_finite(Vec3<T> a) {
  return is_finite(static_cast<double>(a.x)) && is_finite(static_cast<double>(a.y)) &&
         is_finite(static_cast<double>(a.z));
}

} // namespace nusselt
