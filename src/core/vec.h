// Small fixed-size vectors for geometry: Vec2 (face and footprint coordinates), Vec3 (world
// coordinates, double precision) and Vec3f (single precision, as the ray tracers store them).
#pragma once

#include <cmath>

namespace urbanray {

template <typename T>
struct Vector2 {
  T x{}, y{};

  constexpr Vector2 operator+(const Vector2& o) const { return {x + o.x, y + o.y}; }
  constexpr Vector2 operator-(const Vector2& o) const { return {x - o.x, y - o.y}; }
  constexpr Vector2 operator*(T s) const { return {x * s, y * s}; }
  constexpr bool operator==(const Vector2&) const = default;
};

template <typename T>
struct Vector3 {
  T x{}, y{}, z{};

  constexpr Vector3 operator+(const Vector3& o) const { return {x + o.x, y + o.y, z + o.z}; }
  constexpr Vector3 operator-(const Vector3& o) const { return {x - o.x, y - o.y, z - o.z}; }
  constexpr Vector3 operator-() const { return {-x, -y, -z}; }
  constexpr Vector3 operator*(T s) const { return {x * s, y * s, z * s}; }
  constexpr Vector3 operator/(T s) const { return {x / s, y / s, z / s}; }
  constexpr Vector3& operator+=(const Vector3& o) {
    x += o.x;
    y += o.y;
    z += o.z;
    return *this;
  }
  constexpr bool operator==(const Vector3&) const = default;
  constexpr T operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
};

using Vec2 = Vector2<double>;
using Vec3 = Vector3<double>;
using Vec3f = Vector3<float>;

template <typename T>
constexpr T dot(const Vector2<T>& a, const Vector2<T>& b) {
  return a.x * b.x + a.y * b.y;
}
// z component of the 3-D cross product: twice the signed area of the triangle (0, a, b).
template <typename T>
constexpr T cross(const Vector2<T>& a, const Vector2<T>& b) {
  return a.x * b.y - a.y * b.x;
}
template <typename T>
T length(const Vector2<T>& a) {
  return std::sqrt(dot(a, a));
}

template <typename T>
constexpr T dot(const Vector3<T>& a, const Vector3<T>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <typename T>
constexpr Vector3<T> cross(const Vector3<T>& a, const Vector3<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <typename T>
T length(const Vector3<T>& a) {
  return std::sqrt(dot(a, a));
}
template <typename T>
Vector3<T> normalize(const Vector3<T>& a) {
  return a / length(a);
}

inline Vec3f to_float(const Vec3& v) {
  return {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)};
}
inline Vec3 to_double(const Vec3f& v) { return {v.x, v.y, v.z}; }

}  // namespace urbanray
