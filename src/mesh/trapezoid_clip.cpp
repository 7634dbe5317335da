#include "mesh/trapezoid_clip.h"

#include <algorithm>
#include <cmath>

namespace urbanray::mesh {
namespace {

// Where the line through (u0, a0) and (u1, a1) crosses v = level, when it does strictly
// between u0 and u1; the same expression for every band, so shared kinks are identical.
bool crossing_u(const Trapezoid& t, double a0, double a1, double level, double& u) {
  if (!((a0 < level && a1 > level) || (a0 > level && a1 < level))) return false;
  u = t.u0 + (level - a0) * ((t.u1 - t.u0) / (a1 - a0));
  u = std::clamp(u, t.u0, t.u1);
  return true;
}

struct Kink {
  double u = 0.0;
  double v = 0.0;
};

// The kinks of one side (bottom or top line) against the band's two levels, by increasing u.
int side_kinks(const Trapezoid& t, double a0, double a1, double v_lo, double v_hi,
               Kink (&kinks)[2]) {
  int count = 0;
  double u = 0.0;
  if (crossing_u(t, a0, a1, v_lo, u)) kinks[count++] = {u, v_lo};
  if (crossing_u(t, a0, a1, v_hi, u)) kinks[count++] = {u, v_hi};
  if (count == 2 && kinks[1].u < kinks[0].u) std::swap(kinks[0], kinks[1]);
  return count;
}

// Removes vertices that repeat their predecessor (within tolerance) and vertices exactly
// collinear with their neighbours (the flat spikes clamping leaves where a side leaves the
// band), until none is left.
void remove_degenerate_vertices(ConvexPolygon& polygon, double tolerance_m) {
  bool changed = true;
  while (changed && polygon.size >= 3) {
    changed = false;
    for (std::uint8_t i = 0; i < polygon.size && polygon.size >= 3; ++i) {
      const std::uint8_t n = polygon.size;
      const Vec2 prev = polygon.vertices[(i + n - 1) % n];
      const Vec2 here = polygon.vertices[i];
      const Vec2 next = polygon.vertices[(i + 1) % n];
      const bool duplicate =
          std::abs(here.x - prev.x) <= tolerance_m && std::abs(here.y - prev.y) <= tolerance_m;
      if (duplicate || cross(here - prev, next - here) == 0.0) {
        std::copy(polygon.vertices.begin() + i + 1, polygon.vertices.begin() + n,
                  polygon.vertices.begin() + i);
        --polygon.size;
        changed = true;
        break;
      }
    }
  }
  if (polygon.size < 3) polygon.size = 0;
}

}  // namespace

ConvexPolygon clip_trapezoid_to_band(const Trapezoid& t, double v_lo, double v_hi,
                                     double tolerance_m) {
  ConvexPolygon polygon;
  auto clamp_v = [&](double v) { return std::clamp(v, v_lo, v_hi); };
  Kink kinks[2];

  // Lower side, left to right.
  polygon.push_back({t.u0, clamp_v(t.bottom0)});
  const int lower = side_kinks(t, t.bottom0, t.bottom1, v_lo, v_hi, kinks);
  for (int k = 0; k < lower; ++k) polygon.push_back({kinks[k].u, kinks[k].v});
  polygon.push_back({t.u1, clamp_v(t.bottom1)});

  // Upper side, right to left.
  polygon.push_back({t.u1, clamp_v(t.top1)});
  const int upper = side_kinks(t, t.top0, t.top1, v_lo, v_hi, kinks);
  for (int k = upper - 1; k >= 0; --k) polygon.push_back({kinks[k].u, kinks[k].v});
  polygon.push_back({t.u0, clamp_v(t.top0)});

  remove_degenerate_vertices(polygon, tolerance_m);
  return polygon;
}

}  // namespace urbanray::mesh
