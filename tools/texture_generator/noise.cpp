#include "texture_generator/noise.h"

#include <cmath>

namespace urbanray::texture_generator {
namespace {

// Quintic fade 6t^5 - 15t^4 + 10t^3 (Perlin 2002): C2-continuous across cell borders.
double fade(double t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }

double lerp(double a, double b, double t) { return a + (b - a) * t; }

int wrap(int i, int period) {
  const int r = i % period;
  return r < 0 ? r + period : r;
}

// Lattice coordinates of a point: the cell's corner indices (wrapped to the period) and the
// point's position inside the cell.
struct Cell {
  int i0, j0, i1, j1;
  double fx, fy;
};

Cell cell_of(Vec2 tile_uv, int cells_x, int cells_y) {
  const double x = tile_uv.x * cells_x;
  const double y = tile_uv.y * cells_y;
  const double floor_x = std::floor(x);
  const double floor_y = std::floor(y);
  const int i = static_cast<int>(std::fmod(floor_x, cells_x));
  const int j = static_cast<int>(std::fmod(floor_y, cells_y));
  return {wrap(i, cells_x),     wrap(j, cells_y), wrap(i + 1, cells_x),
          wrap(j + 1, cells_y), x - floor_x,      y - floor_y};
}

// The dot product of the hashed gradient at (i, j) with the offset (dx, dy): 8 directions,
// the axes and the diagonals (unit length), as Perlin's reduced gradient set.
double gradient_dot(int i, int j, std::uint32_t seed, double dx, double dy) {
  constexpr double kDiagonal = 0.70710678118654752;
  switch (hash_lattice(i, j, seed) & 7U) {
    case 0: return dx;
    case 1: return -dx;
    case 2: return dy;
    case 3: return -dy;
    case 4: return kDiagonal * (dx + dy);
    case 5: return kDiagonal * (dx - dy);
    case 6: return kDiagonal * (-dx + dy);
    default: return kDiagonal * (-dx - dy);
  }
}

double gradient_octave(Vec2 tile_uv, int cells_x, int cells_y, std::uint32_t seed) {
  const Cell c = cell_of(tile_uv, cells_x, cells_y);
  const double n00 = gradient_dot(c.i0, c.j0, seed, c.fx, c.fy);
  const double n10 = gradient_dot(c.i1, c.j0, seed, c.fx - 1.0, c.fy);
  const double n01 = gradient_dot(c.i0, c.j1, seed, c.fx, c.fy - 1.0);
  const double n11 = gradient_dot(c.i1, c.j1, seed, c.fx - 1.0, c.fy - 1.0);
  const double u = fade(c.fx), v = fade(c.fy);
  // The 2-D gradient noise with unit gradients stays within +-sqrt(2)/2; scale to ~[-1, 1].
  return 1.41421356237309505 * lerp(lerp(n00, n10, u), lerp(n01, n11, u), v);
}

double value_octave(Vec2 tile_uv, int cells_x, int cells_y, std::uint32_t seed) {
  const Cell c = cell_of(tile_uv, cells_x, cells_y);
  const double v00 = unit_interval(hash_lattice(c.i0, c.j0, seed));
  const double v10 = unit_interval(hash_lattice(c.i1, c.j0, seed));
  const double v01 = unit_interval(hash_lattice(c.i0, c.j1, seed));
  const double v11 = unit_interval(hash_lattice(c.i1, c.j1, seed));
  const double u = fade(c.fx), v = fade(c.fy);
  return lerp(lerp(v00, v10, u), lerp(v01, v11, u), v);
}

// The fractal sum of one octave function (Perlin 1985; "fBm" in Ebert et al., Texturing and
// Modeling, 3rd ed., ch. 16): octave k has 2^k times the cells, amplitude 2^-k, its own seed.
template <typename Octave>
double fractal_sum(Vec2 tile_uv, const NoiseSpec& spec, Octave octave) {
  double sum = 0.0, amplitude = 1.0, total = 0.0;
  int cells_x = spec.cells_x, cells_y = spec.cells_y;
  for (int k = 0; k < spec.octaves; ++k) {
    sum += amplitude * octave(tile_uv, cells_x, cells_y,
                              spec.seed + 0x9E3779B9U * static_cast<std::uint32_t>(k));
    total += amplitude;
    amplitude *= 0.5;
    cells_x *= 2;
    cells_y *= 2;
  }
  return sum / total;
}

}  // namespace

std::uint32_t hash32(std::uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  return x;
}

std::uint32_t hash_lattice(int i, int j, std::uint32_t seed) {
  return hash32(static_cast<std::uint32_t>(i) ^
                hash32(static_cast<std::uint32_t>(j) ^ hash32(seed)));
}

double unit_interval(std::uint32_t hash) { return hash / 4294967296.0; }

double gradient_noise(Vec2 tile_uv, const NoiseSpec& spec) {
  return fractal_sum(tile_uv, spec, gradient_octave);
}

double value_noise(Vec2 tile_uv, const NoiseSpec& spec) {
  return fractal_sum(tile_uv, spec, value_octave);
}

double turbulence(Vec2 tile_uv, const NoiseSpec& spec) {
  return fractal_sum(tile_uv, spec, [](Vec2 p, int cx, int cy, std::uint32_t seed) {
    return std::abs(gradient_octave(p, cx, cy, seed));
  });
}

}  // namespace urbanray::texture_generator
