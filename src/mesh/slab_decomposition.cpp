#include "mesh/slab_decomposition.h"

#include <algorithm>
#include <utility>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/check.h"

namespace urbanray::mesh {
namespace {

// Twice the signed area of the triangle (a, b, c): > 0 when c lies left of a -> b.
double orientation(Vec2 a, Vec2 b, Vec2 c) { return cross(b - a, c - a); }

bool opposite_signs(double a, double b) { return (a > 0.0 && b < 0.0) || (a < 0.0 && b > 0.0); }

}  // namespace

double SlabDecomposition::v_at(const Edge& edge, double u) {
  // Endpoints exactly, so that edges meeting at a vertex agree there bit for bit.
  if (u == edge.left.x) return edge.left.y;
  if (u == edge.right.x) return edge.right.y;
  return edge.left.y + edge.slope * (u - edge.left.x);
}

SlabDecomposition::SlabDecomposition(const FaceOutline& outline,
                                     std::vector<double> column_bounds_u)
    : column_bounds_(std::move(column_bounds_u)) {
  UR_CHECK_GE(column_bounds_.size(), 2, "a face has at least one patch column");
  UR_CHECK(std::is_sorted(column_bounds_.begin(), column_bounds_.end()), "column bounds increase");

  // Step 1: the non-vertical edges of every ring, included rings first.
  // Rings of one excluded region share a parity counter ("ring" below), so a footprint's
  // courtyard, inside the footprint's outer ring, is outside the region.
  auto add_rings = [&](const std::vector<std::vector<Vec2>>& rings, bool excluded) {
    const auto first_index = static_cast<std::uint32_t>(ring_excluded_.size());
    for (std::size_t r = 0; r < rings.size(); ++r) {
      const auto& ring = rings[r];
      const std::uint32_t ring_index =
          excluded ? first_index + outline.region_of_excluded(r) : first_index + std::uint32_t(r);
      if (ring_excluded_.size() <= ring_index) ring_excluded_.resize(ring_index + 1, 0);
      ring_excluded_[ring_index] = excluded ? 1 : 0;
      for (std::size_t i = 0; i < ring.size(); ++i) {
        Vec2 a = ring[i];
        Vec2 b = ring[(i + 1) % ring.size()];
        if (a.x == b.x) continue;
        if (b.x < a.x) std::swap(a, b);
        edges_.push_back({a, b, (b.y - a.y) / (b.x - a.x), ring_index});
      }
    }
  };
  add_rings(outline.included, false);
  add_rings(outline.excluded, true);

  // Step 2: bucket the edges by the columns whose open u interval they overlap (CSR).
  const std::size_t columns = column_count();
  auto column_range = [&](const Edge& edge) -> std::pair<std::size_t, std::size_t> {
    if (edge.right.x <= column_bounds_.front() || edge.left.x >= column_bounds_.back()) {
      return {1, 0};
    }
    const auto first_it =
        std::upper_bound(column_bounds_.begin(), column_bounds_.end(), edge.left.x);
    const auto last_it =
        std::lower_bound(column_bounds_.begin(), column_bounds_.end(), edge.right.x);
    const auto first = static_cast<std::size_t>(
        std::max<std::ptrdiff_t>(first_it - column_bounds_.begin() - 1, 0));
    const auto last = static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(
        last_it - column_bounds_.begin() - 1, 0, static_cast<std::ptrdiff_t>(columns) - 1));
    return {first, last};
  };
  column_first_edge_.assign(columns + 1, 0);
  for (const Edge& edge : edges_) {
    const auto [first, last] = column_range(edge);
    for (std::size_t c = first; c <= last && first <= last; ++c) ++column_first_edge_[c + 1];
  }
  for (std::size_t c = 0; c < columns; ++c) column_first_edge_[c + 1] += column_first_edge_[c];
  column_edges_.resize(column_first_edge_[columns]);
  std::vector<std::uint32_t> fill(column_first_edge_.begin(), column_first_edge_.end() - 1);
  for (std::size_t e = 0; e < edges_.size(); ++e) {
    const auto [first, last] = column_range(edges_[e]);
    for (std::size_t c = first; c <= last && first <= last; ++c) {
      column_edges_[fill[c]++] = static_cast<std::uint32_t>(e);
    }
  }
}

void SlabDecomposition::decompose_column(std::size_t column, Scratch& scratch,
                                         std::vector<Trapezoid>& out) const {
  const double c0 = column_bounds_[column];
  const double c1 = column_bounds_[column + 1];
  if (!(c0 < c1)) return;

  // Step 1: the column's edges and their v ranges inside it.
  auto& edges = scratch.column_edges;
  edges.clear();
  for (std::uint32_t i = column_first_edge_[column]; i < column_first_edge_[column + 1]; ++i) {
    const Edge& edge = edges_[column_edges_[i]];
    if (!(edge.left.x < c1 && edge.right.x > c0)) continue;
    const double va = v_at(edge, std::max(edge.left.x, c0));
    const double vb = v_at(edge, std::min(edge.right.x, c1));
    edges.push_back({edge, column_edges_[i], std::min(va, vb), std::max(va, vb)});
  }
  if (edges.empty()) return;

  // Step 2: breakpoints: the column's sides, ring vertices inside it, and crossings of edges
  // from different rings inside it (edges of one valid ring never cross). Pairs are found by
  // sorting on v_min and sweeping, so only edges with overlapping v ranges are tested.
  auto& breaks = scratch.breakpoints;
  breaks.clear();
  breaks.push_back(c0);
  breaks.push_back(c1);
  for (const auto& ce : edges) {
    const Edge& edge = ce.edge;
    if (edge.left.x > c0 && edge.left.x < c1) breaks.push_back(edge.left.x);
    if (edge.right.x > c0 && edge.right.x < c1) breaks.push_back(edge.right.x);
  }
  if (ring_excluded_.size() > 1) {
    auto& order = scratch.by_v_min;
    order.resize(edges.size());
    for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
      return edges[a].v_min < edges[b].v_min ||
             (edges[a].v_min == edges[b].v_min && edges[a].edge_id < edges[b].edge_id);
    });
    for (std::size_t i = 0; i < order.size(); ++i) {
      const auto& ci = edges[order[i]];
      for (std::size_t j = i + 1; j < order.size() && edges[order[j]].v_min <= ci.v_max; ++j) {
        const auto& cj = edges[order[j]];
        // The lower edge index first, so the crossing's u does not depend on the order.
        const Edge& p = ci.edge_id < cj.edge_id ? ci.edge : cj.edge;
        const Edge& q = ci.edge_id < cj.edge_id ? cj.edge : ci.edge;
        if (p.ring == q.ring) continue;
        // Proper crossings only: a vertex touching another edge is a breakpoint already.
        if (!opposite_signs(orientation(p.left, p.right, q.left),
                            orientation(p.left, p.right, q.right)) ||
            !opposite_signs(orientation(q.left, q.right, p.left),
                            orientation(q.left, q.right, p.right))) {
          continue;
        }
        const Vec2 dp = p.right - p.left;
        const Vec2 dq = q.right - q.left;
        const double t = cross(q.left - p.left, dq) / cross(dp, dq);
        const double u = p.left.x + t * dp.x;
        if (u > c0 && u < c1) breaks.push_back(u);
      }
    }
  }
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());

  // Step 3: sweep each slab bottom to top; merge intervals that continue the previous slab's.
  scratch.ring_parity.assign(ring_excluded_.size(), 0);
  scratch.open_by_bottom.assign(edges.size(), -1);
  auto& previous = scratch.open_previous;
  auto& current = scratch.open_current;
  previous.clear();
  // The edges spanning a slab change little from one slab to the next: the survivors keep
  // their order but for the swaps at a crossing (an insertion sort fixes those in about
  // linear time), and the edges starting at the slab are sorted and merged in.
  auto& by_start = scratch.by_start;
  by_start.resize(edges.size());
  for (std::uint32_t i = 0; i < by_start.size(); ++i) by_start[i] = i;
  std::sort(by_start.begin(), by_start.end(), [&](std::uint32_t a, std::uint32_t b) {
    const double sa = edges[a].edge.left.x;
    const double sb = edges[b].edge.left.x;
    return sa < sb || (sa == sb && edges[a].edge_id < edges[b].edge_id);
  });
  std::size_t next_start = 0;
  auto below = [&](const Scratch::SpanningEdge& a, const Scratch::SpanningEdge& b) {
    // v at the slab's middle, doubled: edges do not cross inside a slab.
    const double a_mid = a.v0 + a.v1;
    const double b_mid = b.v0 + b.v1;
    if (a_mid != b_mid) return a_mid < b_mid;
    return a.edge_id < b.edge_id;
  };
  auto& spanning = scratch.spanning;
  spanning.clear();
  for (std::size_t s = 0; s + 1 < breaks.size(); ++s) {
    const double s0 = breaks[s];
    const double s1 = breaks[s + 1];
    // Survivors: an edge that reaches past s0 reaches s1, the next breakpoint, too.
    std::size_t kept = 0;
    for (const auto& e : spanning) {
      if (e.right_u >= s1) spanning[kept++] = e;
    }
    spanning.resize(kept);
    for (auto& e : spanning) {
      e.v0 = e.v1;  // the previous slab ended at s0
      e.v1 = v_at(edges[e.local].edge, s1);
    }
    for (std::size_t i = 1; i < spanning.size(); ++i) {
      for (std::size_t j = i; j > 0 && below(spanning[j], spanning[j - 1]); --j) {
        std::swap(spanning[j], spanning[j - 1]);
      }
    }
    // Newcomers: edges starting at or before s0 that were not yet taken.
    for (; next_start < by_start.size() && edges[by_start[next_start]].edge.left.x <= s0;
         ++next_start) {
      const auto& ce = edges[by_start[next_start]];
      const Edge& edge = ce.edge;
      if (edge.right.x >= s1) {
        spanning.push_back({by_start[next_start], ce.edge_id, edge.ring,
                            ring_excluded_[edge.ring] != 0, edge.right.x, v_at(edge, s0),
                            v_at(edge, s1)});
      }
    }
    const auto first_new = spanning.begin() + static_cast<std::ptrdiff_t>(kept);
    std::sort(first_new, spanning.end(), below);
    std::inplace_merge(spanning.begin(), first_new, spanning.end(), below);

    current.clear();
    int included_odd = 0;
    int excluded_odd = 0;
    for (std::size_t k = 0; k < spanning.size(); ++k) {
      const std::uint32_t ring = spanning[k].ring;
      scratch.ring_parity[ring] ^= 1;
      const int step = scratch.ring_parity[ring] ? 1 : -1;
      (spanning[k].excluded ? excluded_odd : included_odd) += step;
      if (k + 1 == spanning.size() || included_odd == 0 || excluded_odd != 0) continue;

      const auto& bottom = spanning[k];
      const auto& top = spanning[k + 1];
      // Edges that cross at a slab end may be out of order there by rounding.
      const double top0 = std::max(top.v0, bottom.v0);
      const double top1 = std::max(top.v1, bottom.v1);
      if (top0 == bottom.v0 && top1 == bottom.v1) continue;  // zero height: coinciding edges

      const std::int32_t open = scratch.open_by_bottom[bottom.local];
      if (open >= 0 && previous[static_cast<std::size_t>(open)].top_local == top.local) {
        auto continued = previous[static_cast<std::size_t>(open)];
        previous[static_cast<std::size_t>(open)].top_local = UINT32_MAX;  // consumed
        continued.trapezoid.u1 = s1;
        continued.trapezoid.bottom1 = bottom.v1;
        continued.trapezoid.top1 = top1;
        current.push_back(continued);
      } else {
        current.push_back({bottom.local, top.local, {s0, s1, bottom.v0, bottom.v1, top0, top1}});
      }
    }
    UR_CHECK(included_odd == 0 && excluded_odd == 0,
             "a vertical line crosses every closed ring an even number of times");

    for (const auto& p : previous) {
      scratch.open_by_bottom[p.bottom_local] = -1;
      if (p.top_local != UINT32_MAX) out.push_back(p.trapezoid);
    }
    for (std::size_t i = 0; i < current.size(); ++i) {
      scratch.open_by_bottom[current[i].bottom_local] = static_cast<std::int32_t>(i);
    }
    std::swap(previous, current);
  }
  for (const auto& p : previous) out.push_back(p.trapezoid);
}

double region_area(const FaceOutline& outline, std::vector<double> column_bounds_u) {
  const SlabDecomposition decomposition(outline, std::move(column_bounds_u));
  // Columns in parallel, each into its own slot, summed in column order: deterministic.
  std::vector<double> column_area_m2(decomposition.column_count(), 0.0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, column_area_m2.size(), 16),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      SlabDecomposition::Scratch scratch;
                      std::vector<Trapezoid> trapezoids;
                      for (std::size_t c = range.begin(); c != range.end(); ++c) {
                        trapezoids.clear();
                        decomposition.decompose_column(c, scratch, trapezoids);
                        for (const auto& t : trapezoids) column_area_m2[c] += t.area_m2();
                      }
                    });
  double area_m2 = 0.0;
  for (const double a : column_area_m2) area_m2 += a;
  return area_m2;
}

}  // namespace urbanray::mesh
