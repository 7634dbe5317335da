#include "viewfactor/view_factors.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>
#include <span>
#include <vector>

#include "core/check.h"
#include "viewfactor/hemisphere_batch.h"
#include "viewfactor/large_vector.h"
#include "viewfactor/ordered_chunks.h"
#include "viewfactor/random_stream.h"
#include "viewfactor/tregenza_bin.h"

namespace urbanray::viewfactor {
namespace {

// Rays per chunk of elements: ~1 ms of tracing on a city, which dwarfs a chunk's pipeline
// and tracer-call overheads, while its rays and hits (~0.6 MB) stay in the core's cache
// from generation through tracing to reduction.
constexpr std::size_t kRaysPerChunk = 8192;

// Sparse factor entries reserved up front at most (1.3 GB of address space, untouched).
constexpr std::size_t kEntryReservation = std::size_t{1} << 26;

// Whole elements [first_element, end_element), whose points are [first_point, end_point):
// SamplePoints groups points by element, in element order.
struct ElementChunk {
  std::uint32_t first_element = 0;
  std::uint32_t end_element = 0;
  std::uint32_t first_point = 0;
  std::uint32_t end_point = 0;
};

std::vector<ElementChunk> plan_chunks(const std::vector<std::uint32_t>& points_per_element,
                                      std::size_t rays_per_point) {
  std::vector<ElementChunk> chunks;
  ElementChunk chunk;
  const auto element_count = static_cast<std::uint32_t>(points_per_element.size());
  for (std::uint32_t e = 0; e < element_count; ++e) {
    chunk.end_element = e + 1;
    chunk.end_point += points_per_element[e];
    if (static_cast<std::size_t>(chunk.end_point - chunk.first_point) * rays_per_point >=
        kRaysPerChunk) {
      chunks.push_back(chunk);
      chunk = {e + 1, e + 1, chunk.end_point, chunk.end_point};
    }
  }
  if (chunk.end_element > chunk.first_element) chunks.push_back(chunk);
  return chunks;
}

// Sky bins one element's rays escaped through, with their summed weights: a 145-entry sum
// kept zero between elements, and a bit per bin touched, so only those are read and reset.
class BinSums {
 public:
  void add(std::uint32_t bin, double weight) {
    sums_[bin] += weight;
    touched_[bin / 64] |= std::uint64_t{1} << (bin % 64);
  }
  // out(bin, sum) for each touched bin in increasing order (sums of 0 too); then all zero
  // again.
  template <typename Out>
  void drain(Out&& out) {
    for (std::size_t word = 0; word < touched_.size(); ++word) {
      while (touched_[word] != 0) {
        const auto bit = static_cast<std::uint32_t>(std::countr_zero(touched_[word]));
        touched_[word] &= touched_[word] - 1;
        const auto bin = static_cast<std::uint32_t>(word * 64) + bit;
        out(bin, sums_[bin]);
        sums_[bin] = 0.0;
      }
    }
  }

 private:
  std::array<double, kTregenzaPatchCount> sums_{};
  std::array<std::uint64_t, (kTregenzaPatchCount + 63) / 64> touched_{};
};

// A slot's buffers, reused by every chunk that passes through it, and the chunk's results
// per element, appended to the ViewFactors in chunk order.
struct ChunkWork {
  std::vector<rt::Ray> rays;
  std::vector<rt::Hit> hits;
  std::vector<std::uint8_t> sky_patches;     // per ray: its Tregenza patch, if it escapes
  std::vector<std::uint32_t> hit_rays;       // the rays of one point that hit a surface
  std::vector<std::uint64_t> hit_keys;       // (element hit << 32) | point, for one element
  std::vector<std::uint64_t> sorted_keys;    // hit_keys in increasing order
  std::vector<std::uint32_t> key_counts;     // counting sort's histogram
  std::vector<std::uint64_t> radix_scratch;  // radix sort's other buffer
  BinSums bins;

  std::vector<double> sky, sky_stderr, beyond, beyond_stderr;
  std::vector<std::uint32_t> patch_count;  // per element: its sky patches
  std::vector<std::uint8_t> patch_id;
  std::vector<float> patch_weight;
  std::vector<std::uint32_t> row_length;
  std::vector<std::uint32_t> to_element;
  std::vector<double> factor, factor_stderr;

  void clear_results() {
    sky.clear();
    sky_stderr.clear();
    beyond.clear();
    beyond_stderr.clear();
    patch_count.clear();
    patch_id.clear();
    patch_weight.clear();
    row_length.clear();
    to_element.clear();
    factor.clear();
    factor_stderr.clear();
  }
};

// work.hit_keys sorted into work.sorted_keys. The keys were pushed point by point, so keys
// of one hit element already come in increasing order: a stable counting sort by the element
// alone gives the fully sorted order: one counting pass when the ids hit span little more
// than their count, else a byte-wise radix sort; a comparison sort for few keys.
void sort_hit_keys(ChunkWork& work) {
  const std::vector<std::uint64_t>& keys = work.hit_keys;
  std::vector<std::uint64_t>& sorted = work.sorted_keys;
  sorted.resize(keys.size());
  if (keys.empty()) return;
  if (keys.size() < 128) {  // few hits: a comparison sort beats clearing histograms
    std::copy(keys.begin(), keys.end(), sorted.begin());
    std::sort(sorted.begin(), sorted.end());
    return;
  }
  std::uint64_t low = keys[0] >> 32, high = low;
  for (const std::uint64_t key : keys) {
    low = std::min(low, key >> 32);
    high = std::max(high, key >> 32);
  }
  const std::uint64_t range = high - low + 1;
  std::vector<std::uint32_t>& counts = work.key_counts;
  if (range <= 4 * keys.size() + 256) {
    // One counting pass over the elements' offsets from the lowest.
    counts.assign(static_cast<std::size_t>(range) + 1, 0);
    for (const std::uint64_t key : keys) ++counts[(key >> 32) - low + 1];
    for (std::size_t i = 1; i < counts.size(); ++i) counts[i] += counts[i - 1];
    for (const std::uint64_t key : keys) sorted[counts[(key >> 32) - low]++] = key;
    return;
  }
  // A wide spread: least-significant-digit radix sort of the offsets, a byte a pass, as many
  // passes as the spread has bytes; each pass is stable, so the whole is.
  std::vector<std::uint64_t>& from = work.radix_scratch;
  from.assign(keys.begin(), keys.end());
  for (int shift = 0; (range - 1) >> shift != 0; shift += 8) {
    counts.assign(257, 0);
    for (const std::uint64_t key : from) ++counts[((((key >> 32) - low) >> shift) & 0xff) + 1];
    for (std::size_t i = 1; i < counts.size(); ++i) counts[i] += counts[i - 1];
    for (const std::uint64_t key : from)
      sorted[counts[(((key >> 32) - low) >> shift) & 0xff]++] = key;
    from.swap(sorted);
  }
  from.swap(sorted);  // the last pass's output
}

class ChunkSampler {
 public:
  ChunkSampler(const mesh::Mesh& mesh, const mesh::ElementTable& elements,
               const rt::RayTracer& tracer, const ViewFactorSettings& settings,
               const SamplePoints& samples, std::uint64_t seed)
      : mesh_(mesh),
        elements_(elements),
        tracer_(tracer),
        settings_(settings),
        samples_(samples),
        seed_(seed),
        m_(static_cast<std::size_t>(settings.rays_per_point)),
        points_per_call_(std::max<std::size_t>(1, settings.rays_per_batch / m_)),
        directions_(settings.rays_per_point),
        last_patch_(elements.first_element_of_patch.size() - 1) {
    // An element of one point has estimates that depend on its ray counts alone: tabled,
    // through the very same arithmetic.
    const double m = static_cast<double>(m_);
    for (std::size_t c = 0; c <= m_; ++c) {
      PointSums sums;
      sums.add(static_cast<double>(c) / m);
      one_point_estimate_.push_back(estimate_from(sums, 1.0, m));
    }
  }

  // Generate, trace and reduce the chunk's rays into work's results.
  void run(const ElementChunk& chunk, ChunkWork& work) const {
    const std::size_t point_count = chunk.end_point - chunk.first_point;
    work.rays.resize(point_count * m_);
    work.hits.resize(point_count * m_);
    work.sky_patches.resize(point_count * m_);
    work.hit_rays.resize(m_);
    generate(chunk, work.rays, work.sky_patches);
    // Whole points per tracer call, at most settings.rays_per_batch rays where a point fits.
    for (std::size_t first = 0; first < point_count; first += points_per_call_) {
      const std::size_t count = std::min(points_per_call_, point_count - first);
      tracer_.intersect(std::span<const rt::Ray>(work.rays).subspan(first * m_, count * m_),
                        std::span<rt::Hit>(work.hits).subspan(first * m_, count * m_),
                        rt::Coherence::incoherent);
    }
    work.clear_results();
    std::size_t local_point = 0;
    for (std::uint32_t e = chunk.first_element; e < chunk.end_element; ++e) {
      const std::uint32_t points = samples_.points_per_element[e];
      reduce_element(e, chunk.first_point + local_point, local_point, points, work);
      local_point += points;
    }
  }

 private:
  // The element a hit landed on: a patch of one element is that element (element_at's answer
  // for any point of it, without the call); others ask element_at where on the patch.
  std::uint32_t element_hit(const rt::Hit& hit) const {
    const std::uint32_t first = elements_.first_element_of_patch[hit.patch_id];
    if (elements_.first_element_of_patch[hit.patch_id + 1] == first + 1) return first;
    return elements_.element_at(hit.patch_id, hit.face_uv_m);
  }

  // M stratified cosine-weighted directions per point, from the point's own random stream.
  void generate(const ElementChunk& chunk, std::vector<rt::Ray>& rays,
                std::vector<std::uint8_t>& sky_patches) const {
    for (std::uint32_t p = chunk.first_point; p < chunk.end_point; ++p) {
      const SamplePoint& point = samples_.points[p];
      const mesh::FaceFrame& frame = mesh_.face_of_patch(point.patch_id).frame;
      const Vec3f origin =
          to_float(point.position_m + point.normal * ray_origin_offset_m(point.position_m));
      const std::size_t first_ray = (p - chunk.first_point) * m_;
      directions_.fill(RandomStream(seed_, kHemisphereStream, p), frame.u_axis, frame.v_axis,
                       point.normal, origin, rays.data() + first_ray,
                       sky_patches.data() + first_ray);
    }
  }

  // Element e's estimates from its `points` points (global index first_point, chunk-local
  // first_local), summed in point order and ray order exactly as a serial loop would.
  void reduce_element(std::uint32_t e, std::size_t first_point, std::size_t first_local,
                      std::uint32_t points, ChunkWork& work) const {
    const double m = static_cast<double>(m_);
    const double n = static_cast<double>(points);
    // Each escaping ray carries 1 / (M n) of the element's sky view.
    const double bin_weight = points == 0 ? 0.0 : 1.0 / (m * n);
    PointSums sky;
    PointSums beyond;
    std::size_t last_sky_rays = 0;
    std::size_t last_beyond_rays = 0;
    const bool misses_are_sky = settings_.below_horizon_miss == BelowHorizonMiss::sky;
    work.hit_keys.clear();
    for (std::uint32_t k = 0; k < points; ++k) {
      UR_CHECK_EQ(samples_.points[first_point + k].element_id, e,
                  "points arrive grouped by element, in order");
      const std::size_t first_ray = (first_local + k) * m_;
      // Where each ray went, without a branch on it (hit or miss, up or down are random): the
      // hits listed for below, every ray's weight added to its sky patch's sum, zero unless
      // it escaped upward (x + 0 = x: the sums are those of the escaping rays alone).
      std::size_t hit_count = 0;
      std::uint32_t missed = 0;
      std::uint32_t escaped_up = 0;
      for (std::size_t r = first_ray; r < first_ray + m_; ++r) {
        // The element table's entry for the hit M rays on (in a city, a cache miss each):
        // asked for now, so that the misses overlap instead of queueing.
        if (r + m_ < work.hits.size()) {
          __builtin_prefetch(&elements_.first_element_of_patch[std::min<std::size_t>(
              work.hits[r + m_].patch_id, last_patch_)]);
        }
        const bool hit = work.hits[r].hit();
        const bool up = !hit && work.rays[r].direction.z > 0.0f;
        work.hit_rays[hit_count] = static_cast<std::uint32_t>(r);
        hit_count += hit ? 1 : 0;
        missed += hit ? 0 : 1;
        escaped_up += up ? 1 : 0;
        work.bins.add(work.sky_patches[r], up ? bin_weight : 0.0);
      }
      for (std::size_t h = 0; h < hit_count; ++h) {
        const rt::Hit& hit = work.hits[work.hit_rays[h]];
        work.hit_keys.push_back((static_cast<std::uint64_t>(element_hit(hit)) << 32) | k);
      }
      // Misses below the horizon count as sky (not binned) or as beyond the domain.
      const std::uint32_t sky_rays = misses_are_sky ? missed : escaped_up;
      const std::uint32_t beyond_rays = misses_are_sky ? 0 : missed - escaped_up;
      sky.add(static_cast<double>(sky_rays) / m);
      beyond.add(static_cast<double>(beyond_rays) / m);
      last_sky_rays = sky_rays;
      last_beyond_rays = beyond_rays;
    }
    const bool one_point = points == 1;
    const Estimate sky_estimate =
        one_point ? one_point_estimate_[last_sky_rays] : estimate_from(sky, n, m);
    const Estimate beyond_estimate =
        one_point ? one_point_estimate_[last_beyond_rays] : estimate_from(beyond, n, m);
    work.sky.push_back(sky_estimate.mean);
    work.sky_stderr.push_back(sky_estimate.stderr_);
    work.beyond.push_back(beyond_estimate.mean);
    work.beyond_stderr.push_back(beyond_estimate.stderr_);

    // The sky patches the element's rays escaped by (the touched bins of rays that did not
    // escape hold 0), in increasing order.
    const std::size_t patches_before = work.patch_id.size();
    work.bins.drain([&](std::uint32_t bin, double weight) {
      if (weight == 0.0) return;
      work.patch_id.push_back(static_cast<std::uint8_t>(bin));
      work.patch_weight.push_back(static_cast<float>(weight));
    });
    work.patch_count.push_back(static_cast<std::uint32_t>(work.patch_id.size() - patches_before));

    // F_ej: per point the share of its rays that hit j (runs of equal keys), summed over the
    // points in order; sorted by j, so the row comes out sorted.
    sort_hit_keys(work);
    const std::size_t entries_before = work.to_element.size();
    const std::vector<std::uint64_t>& keys = work.sorted_keys;
    for (std::size_t a = 0; a < keys.size();) {
      const std::uint64_t j = keys[a] >> 32;
      PointSums sums;
      std::size_t last_count = 0;
      while (a < keys.size() && keys[a] >> 32 == j) {
        std::size_t b = a;
        while (b < keys.size() && keys[b] == keys[a]) ++b;
        sums.add(static_cast<double>(b - a) / m);
        last_count = b - a;
        a = b;
      }
      const Estimate estimate =
          one_point ? one_point_estimate_[last_count] : estimate_from(sums, n, m);
      work.to_element.push_back(static_cast<std::uint32_t>(j));
      work.factor.push_back(estimate.mean);
      work.factor_stderr.push_back(estimate.stderr_);
    }
    work.row_length.push_back(static_cast<std::uint32_t>(work.to_element.size() - entries_before));
  }

  const mesh::Mesh& mesh_;
  const mesh::ElementTable& elements_;
  const rt::RayTracer& tracer_;
  const ViewFactorSettings& settings_;
  const SamplePoints& samples_;
  std::uint64_t seed_;
  std::size_t m_;
  std::size_t points_per_call_;
  HemisphereBatch directions_;
  std::vector<Estimate> one_point_estimate_;  // [c]: of c rays of the M of a lone point
  std::size_t last_patch_;                    // the last valid index of first_element_of_patch
};

// Compressed rows: the start of each next row, from the rows' lengths.
void append_row_starts(std::vector<std::uint32_t>& row_start,
                       const std::vector<std::uint32_t>& lengths) {
  std::uint32_t end = row_start.back();
  for (const std::uint32_t length : lengths) {
    end += length;
    row_start.push_back(end);
  }
}

// Appends a chunk's results: its elements are the next ones in order.
void append_chunk(const ChunkWork& work, ViewFactors& result) {
  SkyView& sky = result.sky;
  append_large(sky.sky_view_factor, std::span<const double>(work.sky));
  append_large(sky.sky_view_stderr, std::span<const double>(work.sky_stderr));
  append_large(sky.beyond_domain_fraction, std::span<const double>(work.beyond));
  append_large(sky.beyond_domain_stderr, std::span<const double>(work.beyond_stderr));
  append_row_starts(sky.patch_start, work.patch_count);
  append_large(sky.patch_id, std::span<const std::uint8_t>(work.patch_id));
  append_large(sky.patch_weight, std::span<const float>(work.patch_weight));

  ElementFactors& factors = result.factors;
  append_row_starts(factors.row_start, work.row_length);
  append_large(factors.to_element, std::span<const std::uint32_t>(work.to_element));
  append_large(factors.factor, std::span<const double>(work.factor));
  append_large(factors.factor_stderr, std::span<const double>(work.factor_stderr));
}

}  // namespace

ViewFactorSettings view_factor_settings(const PhysicsSettings& physics) {
  ViewFactorSettings settings;
  settings.sample_grid_n = physics.sample_grid_n;
  settings.rays_per_point = physics.rays_per_point;
  settings.below_horizon_miss = physics.below_horizon;
  return settings;
}

double ray_origin_offset_m(const Vec3& position_m) {
  const double largest =
      std::max({std::abs(position_m.x), std::abs(position_m.y), std::abs(position_m.z)});
  // float epsilon is 1.2e-7; 32 ulps of the largest coordinate keep the lift above rounding.
  return 1e-4 + 32.0 * 1.2e-7 * largest;
}

ViewFactors compute_view_factors(const mesh::Mesh& mesh, const mesh::ElementTable& elements,
                                 const rt::RayTracer& tracer, const ViewFactorSettings& settings,
                                 std::uint64_t seed) {
  UR_CHECK_GE(settings.rays_per_point, 1, "at least one ray per sample point");
  ViewFactors result;
  SkyView& sky = result.sky;
  const std::size_t element_count = elements.elements.size();
  result.samples = make_sample_points(mesh, elements, settings.sample_grid_n, seed);
  const SamplePoints& samples = result.samples;
  UR_CHECK_EQ(samples.points_per_element.size(), element_count, "a point count per element");
  const auto m = static_cast<std::size_t>(settings.rays_per_point);
  const std::size_t ray_count = samples.points.size() * m;

  // The results are appended chunk by chunk into storage reserved here: exact sizes, and for
  // the sparse factors their bound, a pair per ray that hits (pages never written cost no
  // memory), up to kEntryReservation entries; past that they grow as they fill.
  reserve_large(sky.sky_view_factor, element_count);
  reserve_large(sky.sky_view_stderr, element_count);
  reserve_large(sky.beyond_domain_fraction, element_count);
  reserve_large(sky.beyond_domain_stderr, element_count);
  // Sky patches: at most min(145, its rays) per element.
  std::size_t patch_bound = 0;
  for (const std::uint32_t points : samples.points_per_element) {
    patch_bound += std::min<std::size_t>(kTregenzaPatchCount, points * m);
  }
  UR_CHECK(patch_bound <= std::numeric_limits<std::uint32_t>::max(),
           "the sky patches' row starts fit 32 bits");
  reserve_large(sky.patch_start, element_count + 1);
  reserve_large(sky.patch_id, patch_bound);
  reserve_large(sky.patch_weight, patch_bound);
  ElementFactors& factors = result.factors;
  reserve_large(factors.row_start, element_count + 1);
  factors.row_start.push_back(0);
  const std::size_t entry_guess = std::min(ray_count, kEntryReservation);
  reserve_large(factors.to_element, entry_guess);
  reserve_large(factors.factor, entry_guess);
  reserve_large(factors.factor_stderr, entry_guess);

  // Chunks of whole elements are sampled in parallel (each point draws from its own random
  // stream, each element is reduced from its own points alone) and appended in element
  // order: bit-identical results for any thread count and chunking.
  const std::vector<ElementChunk> chunks = plan_chunks(samples.points_per_element, m);
  const ChunkSampler sampler(mesh, elements, tracer, settings, samples, seed);
  std::vector<ChunkWork> slots(chunk_slot_count());
  for_each_chunk_in_order(
      chunks.size(), slots.size(),
      [&](std::size_t slot, std::size_t chunk) { sampler.run(chunks[chunk], slots[slot]); },
      [&](std::size_t slot, std::size_t /*chunk*/) { append_chunk(slots[slot], result); });
  result.rays_traced = ray_count;
  UR_CHECK_EQ(factors.row_start.size(), element_count + 1, "a row per element");
  UR_CHECK_EQ(sky.patch_start.size(), element_count + 1, "a sky-patch row per element");
  return result;
}

}  // namespace urbanray::viewfactor
