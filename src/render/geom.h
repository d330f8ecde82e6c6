// Small double-precision linear algebra for the renderer (internal).
#pragma once
#include <algorithm>
#include <cmath>

#include <nusselt/vec.h>

namespace nusselt::render {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInvPi = 1 / kPi;

struct V3 {
  double x = 0, y = 0, z = 0;
  constexpr V3() = default;
  constexpr V3(double a, double b, double c) : x(a), y(b), z(c) {}
  explicit constexpr V3(double a) : x(a), y(a), z(a) {}
  double operator[](int i) const { return i == 0 ? x : i == 1 ? y : z; }
  double& operator[](int i) { return i == 0 ? x : i == 1 ? y : z; }
};
using Rgb = V3;

inline V3 operator+(V3 a, V3 b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
inline V3 operator-(V3 a, V3 b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
inline V3 operator-(V3 a) {
  return {-a.x, -a.y, -a.z};
}
inline V3 operator*(V3 a, V3 b) {
  return {a.x * b.x, a.y * b.y, a.z * b.z};
}
inline V3 operator/(V3 a, V3 b) {
  return {a.x / b.x, a.y / b.y, a.z / b.z};
}
inline V3 operator*(double s, V3 a) {
  return {s * a.x, s * a.y, s * a.z};
}
inline V3 operator*(V3 a, double s) {
  return {s * a.x, s * a.y, s * a.z};
}
inline V3 operator/(V3 a, double s) {
  return {a.x / s, a.y / s, a.z / s};
}
inline V3& operator+=(V3& a, V3 b) {
  return a = a + b;
}
inline V3& operator*=(V3& a, V3 b) {
  return a = a * b;
}
inline V3& operator*=(V3& a, double s) {
  return a = a * s;
}
inline double dot(V3 a, V3 b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline V3 cross(V3 a, V3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double length(V3 a) {
  return std::sqrt(dot(a, a));
}
inline V3 normalize(V3 a) {
  return a / length(a);
}
inline double max_comp(V3 a) {
  return std::max(a.x, std::max(a.y, a.z));
}
inline double mean(V3 a) {
  return (a.x + a.y + a.z) / 3;
}
inline bool is_black(V3 a) {
  return a.x == 0 && a.y == 0 && a.z == 0;
}
inline bool finite(V3 a) {
  return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
}
inline V3 vmin(V3 a, V3 b) {
  return {std::min(a.x, b.x), std::min(a.y, b.y), std::min(a.z, b.z)};
}
inline V3 vmax(V3 a, V3 b) {
  return {std::max(a.x, b.x), std::max(a.y, b.y), std::max(a.z, b.z)};
}

inline Vec3<double> to_core(V3 a) {
  return {a.x, a.y, a.z};
}
inline V3 from_core(Vec3<double> a) {
  return {a.x, a.y, a.z};
}

// Orthonormal basis around unit n (Duff et al. 2017).
struct Basis {
  V3 s, t, n;
  explicit Basis(V3 nn) : n(nn) {
    const double sign = std::copysign(1.0, n.z);
    const double a = -1 / (sign + n.z), b = n.x * n.y * a;
    s = {1 + sign * n.x * n.x * a, sign * b, -sign * n.x};
    t = {b, sign + n.y * n.y * a, -n.y};
  }
  V3 to_local(V3 v) const { return {dot(v, s), dot(v, t), dot(v, n)}; }
  V3 to_world(V3 v) const { return v.x * s + v.y * t + v.z * n; }
};

// Row-major 4x4 affine transform.
struct Mat4 {
  double m[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
  static Mat4 translate(V3 t) {
    Mat4 r;
    r.m[0][3] = t.x, r.m[1][3] = t.y, r.m[2][3] = t.z;
    return r;
  }
  static Mat4 scale(V3 s) {
    Mat4 r;
    r.m[0][0] = s.x, r.m[1][1] = s.y, r.m[2][2] = s.z;
    return r;
  }
  // Right-handed rotation by `degrees` about `axis`.
  static Mat4 rotate(V3 axis, double degrees) {
    const V3 a = normalize(axis);
    const double th = degrees * kPi / 180, c = std::cos(th), s = std::sin(th), C = 1 - c;
    Mat4 r;
    r.m[0][0] = c + a.x * a.x * C, r.m[0][1] = a.x * a.y * C - a.z * s,
    r.m[0][2] = a.x * a.z * C + a.y * s;
    r.m[1][0] = a.y * a.x * C + a.z * s, r.m[1][1] = c + a.y * a.y * C,
    r.m[1][2] = a.y * a.z * C - a.x * s;
    r.m[2][0] = a.z * a.x * C - a.y * s, r.m[2][1] = a.z * a.y * C + a.x * s,
    r.m[2][2] = c + a.z * a.z * C;
    return r;
  }
  // Mitsuba's look-at: columns (left, up', dir, origin); camera looks along local +z.
  static Mat4 lookat(V3 origin, V3 target, V3 up) {
    const V3 dir = normalize(target - origin);
    const V3 left = normalize(cross(up, dir));
    const V3 nup = cross(dir, left);
    Mat4 r;
    for (int i = 0; i < 3; ++i) {
      r.m[i][0] = left[i], r.m[i][1] = nup[i], r.m[i][2] = dir[i], r.m[i][3] = origin[i];
    }
    return r;
  }
  Mat4 operator*(const Mat4& b) const {
    Mat4 r;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        double s = 0;
        for (int k = 0; k < 4; ++k) s += m[i][k] * b.m[k][j];
        r.m[i][j] = s;
      }
    return r;
  }
  V3 point(V3 p) const {
    return {m[0][0] * p.x + m[0][1] * p.y + m[0][2] * p.z + m[0][3],
            m[1][0] * p.x + m[1][1] * p.y + m[1][2] * p.z + m[1][3],
            m[2][0] * p.x + m[2][1] * p.y + m[2][2] * p.z + m[2][3]};
  }
  V3 vector(V3 v) const {
    return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z,
            m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
            m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
  }
  double det3() const {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
           m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  }
};

} // namespace nusselt::render
