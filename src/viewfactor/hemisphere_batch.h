// All M hemisphere rays of one sample point at once: exactly (bit for bit) the rays
// HemisphereStrata(M).for_each_direction gives, converted to float, several times faster.
//
// Why: at the benchmark's ~100 ns of Embree time per ray, drawing a direction one ray at a
// time (two SplitMix64 draws, the concentric map's sin and cos through libm, a sqrt) cost
// a quarter as much again. Where the CPU has AVX-512 (F, DQ) or AVX2, M rays are drawn in
// vector lanes: the draws, the stratification, the wedge choice and the division exactly as
// the scalar code does them (IEEE operations, the same in every lane), sin and cos by the
// Cephes polynomials (Moshier 1989, "Methods and Programs for Mathematical Functions",
// sin.c: |error| < 2.2e-16 on [-pi/4, pi/4]) instead of libm. The direction is then within a
// proven bound E of what the scalar code computes in double (|sin, cos error| <= 4e-15 in
// all, against libm's <= 1 ulp; propagated through the products, the sqrt for z >= 0.01 and
// the frame sums), so where rounding D - E and D + E to float gives the same float, that
// float is the scalar code's float too; the few rays where it does not (a component within
// ~3e-12 of a float rounding boundary, or z < 0.01: about one in a thousand) are recomputed
// by the scalar code. Tests compare the two on millions of rays.
//
// The same kernel bins each direction into its Tregenza sky patch (tregenza_bin.h) while the
// direction is in vector lanes, by tregenza_patch_of_ray's branch-free method, handing the
// lanes near a patch edge to tregenza_patch_of_ray itself: the patch of every ray, for the
// rays that escape, at a fraction of the scalar cost.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "core/vec.h"
#include "rt/ray.h"
#include "viewfactor/hemisphere_sampling.h"
#include "viewfactor/random_stream.h"

namespace urbanray::viewfactor {

class HemisphereBatch {
 public:
  enum class Kernel : std::uint8_t { scalar, avx2, avx512 };

  // `count` rays per point; the fastest kernel this CPU runs, or `kernel` where it runs it.
  explicit HemisphereBatch(int count);
  HemisphereBatch(int count, Kernel kernel);

  int count() const { return count_; }
  Kernel kernel() const { return kernel_; }
  std::string_view kernel_name() const;
  static bool runs_on_this_cpu(Kernel kernel);

  // rays[0, count): from `origin`, the directions of
  // HemisphereStrata(count).for_each_direction(stream, tangent, bitangent, normal), each
  // converted to float; t_min = 0, t_max = infinity. sky_patches[0, count): the Tregenza
  // patch of each, tregenza_patch_of_ray(to_double(direction)) (meaningful where z > 0).
  // Returns how many directions the vector kernel could not prove and recomputed with the
  // scalar code (0 for the scalar kernel).
  int fill(const RandomStream& stream, const Vec3& tangent, const Vec3& bitangent,
           const Vec3& normal, const Vec3f& origin, rt::Ray* rays, std::uint8_t* sky_patches) const;

 private:
  int count_;
  Kernel kernel_;
  HemisphereStrata strata_;
  double inv_side_ = 1.0;  // 1 / s, for s x s strata
  // Per ray, padded to a multiple of 8: the stratum's column and row, and whether the ray is
  // stratified (all ones) or not (zero).
  std::vector<double> column_;
  std::vector<double> row_;
  std::vector<std::int64_t> stratified_;
};

// cosine_hemisphere_direction compiled for the baseline instruction set and never inlined:
// the scalar reference the vector kernels fall back to (inlined into a function compiled for
// AVX2 or AVX-512 its products and sums could be fused, changing the last bits).
Vec3 cosine_hemisphere_direction_reference(double u1, double u2, const Vec3& tangent,
                                           const Vec3& bitangent, const Vec3& normal);

}  // namespace urbanray::viewfactor
