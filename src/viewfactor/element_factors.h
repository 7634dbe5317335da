// Element-to-element view factors F_ij from the hemisphere rays that hit a surface: the
// fraction of element i's cosine-weighted rays whose closest hit lies on element j (hit patch
// -> element through ElementTable::element_at at the hit's face point). A hit on the back side
// of a face counts as hitting that element too: the ray's energy lands there either way, and
// closure must hold for open (one-sided) free surfaces as well.
//
// Stored sparse in CSR form: row i lists only the elements its rays reached, sorted by j, so
// memory grows with the distinct pairs hit (at most rays), never with elements^2. Each entry
// carries its standard error (point_estimator.h).
#pragma once

#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

#include "viewfactor/point_estimator.h"
#include "viewfactor/point_outcome.h"

namespace urbanray::viewfactor {

struct ElementFactors {
  // Row i is entries [row_start[i], row_start[i + 1]); size elements + 1.
  std::vector<std::uint32_t> row_start;
  std::vector<std::uint32_t> to_element;  // j
  std::vector<double> factor;             // F_ij
  std::vector<double> factor_stderr;

  std::size_t element_count() const { return row_start.empty() ? 0 : row_start.size() - 1; }
  std::size_t entry_count() const { return to_element.size(); }
  // F_ij, 0 when row i has no entry for j (binary search in the sorted row).
  double factor_between(std::uint32_t i, std::uint32_t j) const;
  double stderr_between(std::uint32_t i, std::uint32_t j) const;
  double row_sum(std::uint32_t i) const;
};

// Fed the points in element order (SamplePoints groups them so); keeps only the open row.
class ElementFactorAccumulator {
 public:
  ElementFactorAccumulator(std::vector<std::uint32_t> points_per_element, int rays_per_point);
  void add(const PointOutcome& outcome);
  ElementFactors finish();

 private:
  void close_rows_through(std::uint32_t element);  // close rows up to and including element

  std::vector<std::uint32_t> points_per_element_;
  int rays_per_point_;
  ElementFactors result_;
  std::uint32_t open_element_ = 0;
  std::unordered_map<std::uint32_t, PointSums> open_row_;
  std::vector<std::uint32_t> scratch_;
};

}  // namespace urbanray::viewfactor
