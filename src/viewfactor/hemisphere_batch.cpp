#include "viewfactor/hemisphere_batch.h"

#include <cmath>

#include "core/check.h"
#include "core/split_mix64.h"
#include "viewfactor/tregenza_bin.h"

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define URBANRAY_HEMISPHERE_VECTOR_KERNELS 1
#include <immintrin.h>
#endif

namespace urbanray::viewfactor {
namespace {

constexpr int kPadding = 8;    // the widest kernel's lanes
constexpr int kRayFloats = 8;  // a Ray: origin, direction, t_min, t_max
static_assert(sizeof(rt::Ray) == kRayFloats * sizeof(float), "a Ray is eight packed floats");
constexpr unsigned long long kGolden = kSplitMix64Increment;

// One point's rays, for a kernel.
struct KernelPoint {
  double tangent[3];
  double bitangent[3];
  double normal[3];
  double bound[3];  // E per component (hemisphere_batch.h)
  Vec3 tangent_v;
  Vec3 bitangent_v;
  Vec3 normal_v;
  Vec3f origin;
  std::uint64_t state;
  int count;
  double inv_side;
  const double* column;
  const double* row;
  const std::int64_t* stratified;
  rt::Ray* rays;
  std::uint8_t* sky_patches;
};

// Cephes sin.c (Moshier 1989) on [-pi/4, pi/4]: sin x = x + x^3 S(x^2), cos x = 1 - x^2/2 +
// x^4 C(x^2), highest coefficient first.
constexpr double kSin[6] = {1.58962301576546568060E-10, -2.50507477628578072866E-8,
                            2.75573136213857245213E-6,  -1.98412698295895385996E-4,
                            8.33333333332211858878E-3,  -1.66666666666666307295E-1};
constexpr double kCos[6] = {-1.13585365213876817300E-11, 2.08757008419747316778E-9,
                            -2.75573141792967388112E-7,  2.48015872888517045348E-5,
                            -1.38888888888730564116E-3,  4.16666666666665929218E-2};

// The error bound (hemisphere_batch.h), step by step, each a generous round-up:
//   |cos, sin - libm's|           <= kTrigError   (polynomial 2.2e-16, argument 1.8e-16,
//                                                  evaluation ~4e-16, libm <= 1 ulp =
//                                                  2.2e-16: glibc manual, "Errors in Math
//                                                  Functions"; ~1e-15 in all)
//   |dx, dy - scalar's|           <= kPlaneError  = kTrigError + two roundings
//   |w - scalar's| (w = 1-dx²-dy²) <= kWError     = 4 kPlaneError + six roundings
//   |z - scalar's| for w >= kMinimumW
//                                  <= kZError     = kWError / sqrt(kMinimumW) + two roundings
//   |D_i - scalar's| <= (|t_i| + |b_i|) kPlaneError + |n_i| kZError
//                       + kRoundingSlack (|t_i| + |b_i| + |n_i| + 1)
constexpr double kTrigError = 4e-15;
constexpr double kPlaneError = 4.5e-15;
constexpr double kWError = 2.5e-14;
constexpr double kMinimumW = 1e-4;
constexpr double kZError = 2.6e-12;
constexpr double kRoundingSlack = 1e-15;
static_assert(kPlaneError >= kTrigError + 2 * 0x1.0p-53);
static_assert(kWError >= 4 * kPlaneError + 6 * 0x1.0p-53);
static_assert(kZError >= kWError / 0.01 + 2 * 0x1.0p-53);  // sqrt(kMinimumW) = 0.01

// The sky patch, by tregenza_patch_of_ray's method and margins (tregenza_bin.cpp); these
// copies need only be close (the margins dwarf any last-digit difference): the exact patch
// is tregenza_patch_of's wherever the margins hold, and tregenza_patch_of_ray's elsewhere.
constexpr double kBandEdgeSine[7] = {0.20791169081775934, 0.4067366430758002, 0.5877852522924731,
                                     0.7431448254773942,  0.8660254037844386, 0.9510565162951535,
                                     0.9945218953682733};  // sin(12, 24, ..., 84 degrees)
constexpr double kBandEdgeMargin = 2e-6;
constexpr double kUnitTolerance = 1e-6;
constexpr double kAzimuthEdgeMargin = 1e-3;
constexpr double kTiny = 1e-300;
constexpr double kArctan[5] = {0.9998660, -0.3302995, 0.1801410, -0.0851330, 0.0208351};
// The binary search for the band (hemisphere_kernel.inc): after the first step the band is
// 0 or 4, and the next edge to test is kSearchEdge2[band]; after the second 0, 2, 4 or 6,
// and the last edge to test is kSearchEdge1[band]. Then the band's own edges, for the margin.
alignas(64) constexpr double kSearchEdge2[8] = {kBandEdgeSine[1], 0, 0, 0,
                                                kBandEdgeSine[5], 0, 0, 0};
alignas(64) constexpr double kSearchEdge1[8] = {kBandEdgeSine[0], 0, kBandEdgeSine[2], 0,
                                                kBandEdgeSine[4], 0, kBandEdgeSine[6], 0};
alignas(64) constexpr double kLowerEdgeOfBand[8] = {
    -1e300,           kBandEdgeSine[0], kBandEdgeSine[1], kBandEdgeSine[2],
    kBandEdgeSine[3], kBandEdgeSine[4], kBandEdgeSine[5], kBandEdgeSine[6]};
alignas(64) constexpr double kUpperEdgeOfBand[8] = {
    kBandEdgeSine[0], kBandEdgeSine[1], kBandEdgeSine[2], kBandEdgeSine[3],
    kBandEdgeSine[4], kBandEdgeSine[5], kBandEdgeSine[6], 1e300};
alignas(64) constexpr double kPatchCountOfBand[8] = {30, 30, 24, 24, 18, 12, 6, 1};
alignas(64) constexpr double kFirstPatchOfBand[8] = {0, 30, 60, 84, 108, 126, 138, 144};
alignas(64) constexpr double kPatchesPerRadianOfBand[8] = {
    30 / 6.283185307179586, 30 / 6.283185307179586, 24 / 6.283185307179586, 24 / 6.283185307179586,
    18 / 6.283185307179586, 12 / 6.283185307179586, 6 / 6.283185307179586,  1 / 6.283185307179586};

}  // namespace

#if defined(URBANRAY_HEMISPHERE_VECTOR_KERNELS)
#pragma GCC push_options
#pragma GCC target("avx2")
namespace avx2 {
namespace {
constexpr int kWidth = 4;
inline __m256d vsqrt(__m256d x) { return _mm256_sqrt_pd(x); }
// x < 2^53 to double, exactly, without AVX-512's conversion: its high and low 26 bits through
// the 2^52 exponent trick (both exact, and so is their sum).
template <typename U>
inline __m256d exact_double(U x) {
  using F = __m256d;
  constexpr unsigned long long two_52_bits = 0x4330000000000000ull;
  const F high = reinterpret_cast<F>((x >> 26) | two_52_bits) - 0x1.0p52;
  const F low = reinterpret_cast<F>((x & ((1ull << 26) - 1)) | two_52_bits) - 0x1.0p52;
  return high * 0x1.0p26 + low;
}
// Bit i set where lane i of the mask is set.
template <typename Mask>
inline int lane_bits(Mask mask) {
  return _mm256_movemask_pd(reinterpret_cast<__m256d>(mask));
}
// table[index] lane by lane, for 8-entry tables.
template <typename Index>
inline __m256d lookup8(const double* table, Index index) {
  return _mm256_i64gather_pd(table, reinterpret_cast<__m256i>(index), 8);
}
// Four rays (origin, direction, t_min = 0, t_max = infinity) from the directions' lanes:
// the rays' two 16-byte halves are the columns of two 4 x 4 transposes.
inline void store_rays(const Vec3f& origin, __m128 x, __m128 y, __m128 z, float* out) {
  __m128 o0 = _mm_set1_ps(origin.x), o1 = _mm_set1_ps(origin.y), o2 = _mm_set1_ps(origin.z);
  __m128 dx = x;
  __m128 dy = y, dz = z, t0 = _mm_setzero_ps(), t1 = _mm_set1_ps(rt::kInfinity);
  _MM_TRANSPOSE4_PS(o0, o1, o2, dx);
  _MM_TRANSPOSE4_PS(dy, dz, t0, t1);
  _mm_storeu_ps(out + 0, o0);
  _mm_storeu_ps(out + 4, dy);
  _mm_storeu_ps(out + 8, o1);
  _mm_storeu_ps(out + 12, dz);
  _mm_storeu_ps(out + 16, o2);
  _mm_storeu_ps(out + 20, t0);
  _mm_storeu_ps(out + 24, dx);
  _mm_storeu_ps(out + 28, t1);
}
// Four patch numbers (doubles holding integers below 145) as four bytes.
inline void store_patches(__m256d patch, std::uint8_t* out) {
  const __m128i words = _mm256_cvttpd_epi32(patch);
  const __m128i bytes = _mm_shuffle_epi8(
      words, _mm_setr_epi8(0, 4, 8, 12, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1));
  const int packed = _mm_cvtsi128_si32(bytes);
  __builtin_memcpy(out, &packed, sizeof packed);
}
#include "viewfactor/hemisphere_kernel.inc"
}  // namespace
}  // namespace avx2
#pragma GCC pop_options

#pragma GCC push_options
#pragma GCC target("avx512f,avx512dq")
namespace avx512 {
namespace {
constexpr int kWidth = 8;
// The masked form: _mm512_sqrt_pd starts from an undefined vector, which GCC 12 flags.
inline __m512d vsqrt(__m512d x) { return _mm512_mask_sqrt_pd(x, static_cast<__mmask8>(0xFF), x); }
// x < 2^53 to double: exact (AVX-512 DQ's unsigned conversion rounds, and x fits).
template <typename U>
inline __m512d exact_double(U x) {
  return _mm512_cvtepu64_pd(reinterpret_cast<__m512i>(x));
}
template <typename Mask>
inline int lane_bits(Mask mask) {
  return _mm512_movepi64_mask(reinterpret_cast<__m512i>(mask));
}
template <typename Index>
inline __m512d lookup8(const double* table, Index index) {
  const __m512d entries = _mm512_load_pd(table);
  return _mm512_mask_permutexvar_pd(entries, static_cast<__mmask8>(0xFF),
                                    reinterpret_cast<__m512i>(index), entries);
}
// 4 x 4 transposes within each 128-bit half of four 8-float rows.
inline void transpose_halves(__m256& r0, __m256& r1, __m256& r2, __m256& r3) {
  const __m256 a = _mm256_unpacklo_ps(r0, r1), b = _mm256_unpackhi_ps(r0, r1);
  const __m256 c = _mm256_unpacklo_ps(r2, r3), d = _mm256_unpackhi_ps(r2, r3);
  r0 = _mm256_shuffle_ps(a, c, 0x44);
  r1 = _mm256_shuffle_ps(a, c, 0xEE);
  r2 = _mm256_shuffle_ps(b, d, 0x44);
  r3 = _mm256_shuffle_ps(b, d, 0xEE);
}
// Eight rays from the directions' lanes: rows (origin x, y, z, direction x) and (direction
// y, z, t_min, t_max) transposed within 128-bit halves give each ray's two 16-byte halves.
inline void store_rays(const Vec3f& origin, __m256 x, __m256 y, __m256 z, float* out) {
  __m256 a0 = _mm256_set1_ps(origin.x), a1 = _mm256_set1_ps(origin.y),
         a2 = _mm256_set1_ps(origin.z), a3 = x;
  __m256 b0 = y, b1 = z, b2 = _mm256_setzero_ps(), b3 = _mm256_set1_ps(rt::kInfinity);
  transpose_halves(a0, a1, a2, a3);
  transpose_halves(b0, b1, b2, b3);
  const __m256 a[4] = {a0, a1, a2, a3};
  const __m256 b[4] = {b0, b1, b2, b3};
  for (int k = 0; k < 4; ++k) {
    _mm256_storeu_ps(out + 8 * k, _mm256_permute2f128_ps(a[k], b[k], 0x20));        // ray k
    _mm256_storeu_ps(out + 8 * (k + 4), _mm256_permute2f128_ps(a[k], b[k], 0x31));  // ray k + 4
  }
}
// Eight patch numbers (doubles holding integers below 145) as eight bytes.
inline void store_patches(__m512d patch, std::uint8_t* out) {
  // The zero-masked forms: the plain ones start from an undefined vector, which GCC 12 flags.
  const __m128i bytes = _mm512_maskz_cvtepi64_epi8(
      static_cast<__mmask8>(0xFF), _mm512_maskz_cvttpd_epi64(static_cast<__mmask8>(0xFF), patch));
  _mm_storel_epi64(reinterpret_cast<__m128i*>(out), bytes);
}
#include "viewfactor/hemisphere_kernel.inc"
}  // namespace
}  // namespace avx512
#pragma GCC pop_options
#endif

bool HemisphereBatch::runs_on_this_cpu(Kernel kernel) {
  switch (kernel) {
    case Kernel::scalar: return true;
#if defined(URBANRAY_HEMISPHERE_VECTOR_KERNELS)
    case Kernel::avx2: return __builtin_cpu_supports("avx2");
    case Kernel::avx512:
      return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq");
#else
    case Kernel::avx2:
    case Kernel::avx512: return false;
#endif
  }
  return false;
}

namespace {
HemisphereBatch::Kernel fastest_kernel() {
  if (HemisphereBatch::runs_on_this_cpu(HemisphereBatch::Kernel::avx512)) {
    return HemisphereBatch::Kernel::avx512;
  }
  if (HemisphereBatch::runs_on_this_cpu(HemisphereBatch::Kernel::avx2)) {
    return HemisphereBatch::Kernel::avx2;
  }
  return HemisphereBatch::Kernel::scalar;
}
}  // namespace

HemisphereBatch::HemisphereBatch(int count) : HemisphereBatch(count, fastest_kernel()) {}

HemisphereBatch::HemisphereBatch(int count, Kernel kernel)
    : count_(count), kernel_(kernel), strata_(count) {
  UR_CHECK_GE(count, 1, "at least one ray per point");
  UR_CHECK(runs_on_this_cpu(kernel), "the kernel runs on this CPU");
  // As HemisphereStrata: s = floor(sqrt(count)) strata a side.
  const int side = static_cast<int>(std::sqrt(static_cast<double>(count)));
  inv_side_ = 1.0 / static_cast<double>(side);
  const auto padded = static_cast<std::size_t>((count + kPadding - 1) / kPadding * kPadding);
  column_.assign(padded, 0.0);
  row_.assign(padded, 0.0);
  stratified_.assign(padded, 0);
  for (int index = 0; index < side * side; ++index) {
    const auto i = static_cast<std::size_t>(index);
    column_[i] = static_cast<double>(index % side);
    row_[i] = static_cast<double>(index / side);
    stratified_[i] = -1;
  }
}

std::string_view HemisphereBatch::kernel_name() const {
  switch (kernel_) {
    case Kernel::scalar: return "scalar";
    case Kernel::avx2: return "avx2";
    case Kernel::avx512: return "avx512";
  }
  return "scalar";
}

int HemisphereBatch::fill(const RandomStream& stream, const Vec3& tangent, const Vec3& bitangent,
                          const Vec3& normal, const Vec3f& origin, rt::Ray* rays,
                          std::uint8_t* sky_patches) const {
  if (kernel_ == Kernel::scalar) {
    RandomStream rng = stream;
    strata_.for_each_direction(rng, tangent, bitangent, normal, [&](int r, const Vec3& direction) {
      const Vec3f ray_direction = to_float(direction);
      rays[r] = rt::Ray{origin, ray_direction};
      sky_patches[r] = static_cast<std::uint8_t>(tregenza_patch_of_ray(to_double(ray_direction)));
    });
    return 0;
  }
#if defined(URBANRAY_HEMISPHERE_VECTOR_KERNELS)
  KernelPoint point{};
  const Vec3* frame[3] = {&tangent, &bitangent, &normal};
  double* lanes[3] = {point.tangent, point.bitangent, point.normal};
  for (int v = 0; v < 3; ++v) {
    lanes[v][0] = frame[v]->x;
    lanes[v][1] = frame[v]->y;
    lanes[v][2] = frame[v]->z;
  }
  for (int i = 0; i < 3; ++i) {
    const double in_plane = std::abs(point.tangent[i]) + std::abs(point.bitangent[i]);
    const double along_normal = std::abs(point.normal[i]);
    point.bound[i] = in_plane * kPlaneError + along_normal * kZError +
                     kRoundingSlack * (in_plane + along_normal + 1.0);
  }
  point.tangent_v = tangent;
  point.bitangent_v = bitangent;
  point.normal_v = normal;
  point.origin = origin;
  point.state = stream.state();
  point.count = count_;
  point.inv_side = inv_side_;
  point.column = column_.data();
  point.row = row_.data();
  point.stratified = stratified_.data();
  point.rays = rays;
  point.sky_patches = sky_patches;
  return kernel_ == Kernel::avx512 ? avx512::fill(point) : avx2::fill(point);
#else
  return 0;
#endif
}

}  // namespace urbanray::viewfactor
