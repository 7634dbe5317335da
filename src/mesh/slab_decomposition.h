// Decomposition of a face's outline region into trapezoids with vertical sides, one column
// of the patch grid at a time. It needs no triangulation library and handles concave rings,
// holes, and excluded rings that overlap each other or stick out of the included ones.
//
// The algorithm is the vertical-slab (trapezoidal) decomposition of a planar subdivision
// (D. Dobkin and R. J. Lipton, "Multidimensional searching problems", SIAM J. Comput. 5,
// 1976; M. de Berg et al., "Computational Geometry", 3rd ed., ch. 6): within a column, the
// u of every ring vertex and of every crossing of edges from different rings cut the column
// into slabs in which no two edges cross, so the edges spanning a slab are totally ordered in
// v. Sweeping them bottom to top with an even-odd parity per ring tells which intervals
// between consecutive edges are inside the region: inside when some included ring has odd
// parity and no excluded ring has. An interval bounded by the same two edges in consecutive
// slabs is one trapezoid: merging them keeps far-away vertices from slicing the column.
#pragma once

#include <cstdint>
#include <vector>

#include "core/vec.h"
#include "mesh/face.h"

namespace urbanray::mesh {

// The region between two non-crossing straight edges over [u0, u1].
struct Trapezoid {
  double u0 = 0.0;
  double u1 = 0.0;  // u0 < u1
  double bottom0 = 0.0;
  double bottom1 = 0.0;  // v of the lower side at u0 and at u1
  double top0 = 0.0;
  double top1 = 0.0;  // v of the upper side; top >= bottom at both ends

  double area_m2() const { return 0.5 * (u1 - u0) * ((top0 - bottom0) + (top1 - bottom1)); }
};

class SlabDecomposition {
 public:
  // column_bounds_u: strictly increasing, at least two values. Edges are bucketed by the
  // columns they overlap once, here, so each column only looks at its own edges.
  SlabDecomposition(const FaceOutline& outline, std::vector<double> column_bounds_u);

  std::size_t column_count() const { return column_bounds_.size() - 1; }

  // Working memory of decompose_column, reusable across columns by one thread.
  struct Scratch;

  // Appends the trapezoids covering the region within column `column` to `out`. The order
  // depends only on the outline, so results are deterministic.
  void decompose_column(std::size_t column, Scratch& scratch, std::vector<Trapezoid>& out) const;

 private:
  // A non-vertical ring edge with left.x < right.x (vertical edges bound no slab interval).
  struct Edge {
    Vec2 left;
    Vec2 right;
    double slope = 0.0;  // dv/du, computed once so every column evaluates the edge alike
    std::uint32_t ring = 0;
  };

  std::vector<Edge> edges_;
  std::vector<std::uint8_t> ring_excluded_;  // 1 for excluded rings
  std::vector<double> column_bounds_;
  std::vector<std::uint32_t> column_first_edge_;  // CSR offsets into column_edges_
  std::vector<std::uint32_t> column_edges_;       // edge indices, per column, increasing

  static double v_at(const Edge& edge, double u);
};

struct SlabDecomposition::Scratch {
  struct ColumnEdge {
    Edge edge;                  // a copy, for locality
    std::uint32_t edge_id = 0;  // index into edges_
    double v_min = 0.0;         // v range of the edge within the column
    double v_max = 0.0;
  };
  struct SpanningEdge {
    std::uint32_t local = 0;    // index into column_edges
    std::uint32_t edge_id = 0;  // index into edges_: the tie-break of the v order
    std::uint32_t ring = 0;
    bool excluded = false;
    double right_u = 0.0;
    double v0 = 0.0, v1 = 0.0;  // v at the slab's ends; v0 + v1 orders the edges
  };
  struct OpenTrapezoid {
    std::uint32_t bottom_local = 0;
    std::uint32_t top_local = 0;
    Trapezoid trapezoid;
  };
  std::vector<ColumnEdge> column_edges;
  std::vector<std::uint32_t> by_v_min;
  std::vector<std::uint32_t> by_start;
  std::vector<double> breakpoints;
  std::vector<SpanningEdge> spanning;
  std::vector<std::uint8_t> ring_parity;
  std::vector<OpenTrapezoid> open_previous;
  std::vector<OpenTrapezoid> open_current;
  std::vector<std::int32_t> open_by_bottom;  // per column edge: index into open_previous
};

// Area of the outline region, integrated column by column over the given column bounds.
double region_area(const FaceOutline& outline, std::vector<double> column_bounds_u);

}  // namespace urbanray::mesh
