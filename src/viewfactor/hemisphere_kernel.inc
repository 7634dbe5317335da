// The vector kernel of hemisphere_batch.cpp (see hemisphere_batch.h for the method and its
// error bound). Included there inside `namespace avx2` and `namespace avx512`, each under its
// `#pragma GCC target`, with kWidth (lanes), vsqrt, exact_double, lane_bits, lookup8,
// store_rays and store_patches defined. Plain code only: nothing here instantiates a library
// template or constructs a class type, so no shared (inline) code gets built for a wider ISA.

using F = double __attribute__((vector_size(8 * kWidth)));
using U = unsigned long long __attribute__((vector_size(8 * kWidth)));
using Mask = decltype(F{} < F{});
using H = float __attribute__((vector_size(4 * kWidth)));

// SplitMix64's output function (core/split_mix64.h: split_mix64_mix without its increment),
// lane by lane.
inline U finalize(U z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// The top 53 bits of a draw times 2^-53, as RandomStream::uniform.
// (exact_double: x < 2^53 to double, exactly, defined per instruction set.)
inline F uniform_of(U draw) { return exact_double(draw >> 11) * 0x1.0p-53; }

inline F load(const double* p) {
  F v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}
inline Mask load_mask(const std::int64_t* p) {
  Mask v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}

inline F vabs(F x) { return reinterpret_cast<F>(reinterpret_cast<U>(x) & 0x7FFFFFFFFFFFFFFFull); }

// Whether double d rounds to the same float as every value within `bound` of it: where
// f = float(d) is a normal float other than a power of two (the gaps to its neighbours are
// then both ulp(f)), where |d - f| + bound < ulp(f) / 2. d - f is exact (Sterbenz), and the
// bound's slack covers the rounding of the sum.
inline Mask rounds_alike(F d, F f, double bound) {
  const U bits = reinterpret_cast<U>(f);
  const U exponent = bits & 0x7FF0000000000000ull;
  // ulp(f) / 2 = 2^(e - 24) for f = 1.m x 2^e: the double of exponent e - 24.
  const F half_ulp = reinterpret_cast<F>(exponent - (24ull << 52));
  const Mask normal = exponent >= ((1023ull - 125ull) << 52);
  const Mask not_power_of_two = (bits & 0x000FFFFFFFFFFFFFull) != 0;
  return normal & not_power_of_two & (vabs(d - f) + bound < half_ulp);
}

inline F copy_sign(F magnitude, F sign) {
  constexpr unsigned long long sign_bit = 0x8000000000000000ull;
  return reinterpret_cast<F>((reinterpret_cast<U>(magnitude) & ~sign_bit) |
                             (reinterpret_cast<U>(sign) & sign_bit));
}

// The Tregenza patch of ray directions by tregenza_patch_of_ray's method (tregenza_bin.cpp:
// the band by the sines of its edges, the azimuth by the arctangent of Abramowitz & Stegun
// 4.4.49 unfolded by the signs), as doubles holding small integers. `sure` is clear where a
// patch edge is within the margins or the direction is not nearly unit: there, and only
// there, tregenza_patch_of_ray itself must decide.
inline F sky_patch_of(F x, F y, F z, Mask& sure) {
  // The band, the count of edges below z: a binary search over the 7 edges in 3 steps; z is
  // near an edge exactly where it is near the band's lower or upper edge (edges lie far more
  // than the margin apart).
  const Mask up4 = z > kBandEdgeSine[3];
  Mask band = up4 & 4;
  band += (z > lookup8(kSearchEdge2, band)) & 2;
  band += (z > lookup8(kSearchEdge1, band)) & 1;
  const Mask near_edge = (vabs(z - lookup8(kLowerEdgeOfBand, band)) < kBandEdgeMargin) |
                         (vabs(z - lookup8(kUpperEdgeOfBand, band)) < kBandEdgeMargin);
  const F count = lookup8(kPatchCountOfBand, band);
  const F first = lookup8(kFirstPatchOfBand, band);
  const F scale = lookup8(kPatchesPerRadianOfBand, band);
  constexpr double pi = 0x1.921fb54442d18p+1;
  const F ax = vabs(x);
  const F ay = vabs(y);
  const F larger = ax > ay ? ax : ay;
  const F smaller = ax > ay ? ay : ax;
  const F ratio = smaller / (larger > kTiny ? larger : kTiny);
  const F ratio2 = ratio * ratio;
  const F tail = kArctan[2] + ratio2 * (kArctan[3] + ratio2 * kArctan[4]);
  F angle = ratio * (kArctan[0] + ratio2 * (kArctan[1] + ratio2 * tail));
  angle = angle < 0.25 * pi ? angle : 0.25 * pi;
  const F from_north = 0.25 * pi - copy_sign(0.25 * pi - angle, ay - ax);
  const F half_turn = 0.5 * pi - copy_sign(0.5 * pi - from_north, y);
  const F azimuth = pi - copy_sign(pi - half_turn, x);
  F position = azimuth * scale + 0.5;
  position = position > 0.0 ? position : F{};  // and NaN to 0
  position = position < 64.0 ? position : 64.0 + F{};
  // floor: round to an integer through 2^52, then down a step where that rounded up.
  const F rounded = (position + 0x1.0p52) - 0x1.0p52;
  const F whole = rounded > position ? rounded - 1.0 : rounded;
  const F fraction = position - whole;
  const F k = whole >= count ? whole - count : whole;
  const F length_squared = x * x + y * y + z * z;
  const Mask one_patch = count == 1.0;
  sure = ~near_edge & (vabs(length_squared - 1.0) < kUnitTolerance) & (larger > 0.0) &
         (one_patch | ((fraction >= kAzimuthEdgeMargin) & (fraction <= 1.0 - kAzimuthEdgeMargin)));
  return first + (one_patch ? F{} : k);
}

// Fills p.rays[0, p.count); returns how many rays took the scalar fallback.
int fill(const KernelPoint& p) {
  int fallbacks = 0;
  constexpr double quarter_pi = 0x1.921fb54442d18p-1;  // std::numbers::pi / 4
  // Draws 2r + 1 and 2r + 2 of the point's stream feed ray r.
  U state_u1;
  for (int lane = 0; lane < kWidth; ++lane) {
    state_u1[lane] = p.state + (2ull * static_cast<unsigned long long>(lane) + 1ull) * kGolden;
  }
  U state_u2 = state_u1 + kGolden;
  const unsigned long long step = 2ull * static_cast<unsigned long long>(kWidth) * kGolden;
  for (int first = 0; first < p.count; first += kWidth) {
    F u1 = uniform_of(finalize(state_u1));
    F u2 = uniform_of(finalize(state_u2));
    state_u1 += step;
    state_u2 += step;
    // Stratification, as HemisphereStrata: (column + u1) / s, (row + u2) / s.
    const Mask stratified = load_mask(p.stratified + first);
    u1 = stratified ? (load(p.column + first) + u1) * p.inv_side : u1;
    u2 = stratified ? (load(p.row + first) + u2) * p.inv_side : u2;
    // Concentric map, as concentric_disk: the same radius and ratio; theta = pi/4 * ratio
    // in the first wedge, pi/2 - pi/4 * ratio in the second, where cos(theta) = sin(phi)
    // and sin(theta) = cos(phi) with phi = pi/4 * ratio (a rounding of theta's apart,
    // covered by the bound).
    const F a = 2.0 * u1 - 1.0;
    const F b = 2.0 * u2 - 1.0;
    const Mask centre = (a == 0.0) & (b == 0.0);
    const Mask a_wedge = vabs(a) > vabs(b);
    const F radius = a_wedge ? a : b;
    const F ratio = (a_wedge ? b : a) / (a_wedge ? a : b);
    const F phi = quarter_pi * ratio;
    const F phi2 = phi * phi;
    const F sin_phi =
        phi +
        phi * phi2 *
            (((((kSin[0] * phi2 + kSin[1]) * phi2 + kSin[2]) * phi2 + kSin[3]) * phi2 + kSin[4]) *
                 phi2 +
             kSin[5]);
    const F cos_phi =
        1.0 - 0.5 * phi2 +
        phi2 * phi2 *
            (((((kCos[0] * phi2 + kCos[1]) * phi2 + kCos[2]) * phi2 + kCos[3]) * phi2 + kCos[4]) *
                 phi2 +
             kCos[5]);
    const F cos_theta = a_wedge ? cos_phi : sin_phi;
    const F sin_theta = a_wedge ? sin_phi : cos_phi;
    const F dx = centre ? F{} : radius * cos_theta;
    const F dy = centre ? F{} : radius * sin_theta;
    // Malley's projection, as cosine_hemisphere_direction.
    const F w = (1.0 - dx * dx) - dy * dy;
    const F dz = vsqrt(w > 0.0 ? w : F{});
    const F x = (p.tangent[0] * dx + p.bitangent[0] * dy) + p.normal[0] * dz;
    const F y = (p.tangent[1] * dx + p.bitangent[1] * dy) + p.normal[1] * dz;
    const F z = (p.tangent[2] * dx + p.bitangent[2] * dy) + p.normal[2] * dz;
    // Proven only where every value within the bound of D rounds to float(D).
    const H fx = __builtin_convertvector(x, H);
    const H fy = __builtin_convertvector(y, H);
    const H fz = __builtin_convertvector(z, H);
    const Mask proven = (w >= kMinimumW) &
                        rounds_alike(x, __builtin_convertvector(fx, F), p.bound[0]) &
                        rounds_alike(y, __builtin_convertvector(fy, F), p.bound[1]) &
                        rounds_alike(z, __builtin_convertvector(fz, F), p.bound[2]);
    const int lanes = p.count - first < kWidth ? p.count - first : kWidth;
    if (lanes == kWidth) {
      store_rays(p.origin, fx, fy, fz, reinterpret_cast<float*>(p.rays + first));
    } else {
      // The last, partial block: through a buffer, so nothing is written past the rays.
      alignas(64) float buffer[kRayFloats * kWidth];
      store_rays(p.origin, fx, fy, fz, buffer);
      __builtin_memcpy(p.rays + first, buffer, sizeof(rt::Ray) * static_cast<unsigned>(lanes));
    }
    Mask patch_sure;
    const F patch = sky_patch_of(__builtin_convertvector(fx, F), __builtin_convertvector(fy, F),
                                 __builtin_convertvector(fz, F), patch_sure);
    if (lanes == kWidth) {
      store_patches(patch, p.sky_patches + first);
    } else {
      std::uint8_t buffer[kWidth];
      store_patches(patch, buffer);
      for (int lane = 0; lane < lanes; ++lane) p.sky_patches[first + lane] = buffer[lane];
    }
    const int proven_bits = lane_bits(proven);
    const int sure_bits = lane_bits(proven & patch_sure);
    if (sure_bits != (1 << kWidth) - 1) {
      for (int lane = 0; lane < lanes; ++lane) {
        rt::Ray& ray = p.rays[first + lane];
        if ((proven_bits >> lane & 1) == 0) {
          ++fallbacks;
          ray.direction = to_float(cosine_hemisphere_direction_reference(
              u1[lane], u2[lane], p.tangent_v, p.bitangent_v, p.normal_v));
        }
        if ((sure_bits >> lane & 1) == 0) {
          p.sky_patches[first + lane] =
              static_cast<std::uint8_t>(tregenza_patch_of_ray(to_double(ray.direction)));
        }
      }
    }
  }
  return fallbacks;
}
