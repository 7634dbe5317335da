#include "energy/conduction_solver.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <string>

#include "core/check.h"
#include "core/input_error.h"
#include "energy/tridiagonal.h"

namespace urbanray::energy {
namespace {

// Cell sizes for one layer. Given a cell count: geometric growth from the surface in the
// outer layer (first cell t (r - 1) / (r^n - 1), the geometric-series sum), uniform deeper.
// Automatic: sizes start at start_m and grow by the ratio up to the cap until they fill the
// layer, then all are scaled so they sum to the thickness exactly.
std::vector<double> layer_cells(const Layer& layer, bool outer, double start_m,
                                const GridOptions& grid) {
  const double t = layer.thickness_m;
  const double r = grid.growth_ratio;
  std::vector<double> cells;
  if (layer.nodes > 0) {
    const auto n = static_cast<std::size_t>(layer.nodes);
    if (outer && r != 1.0) {
      const double first = t * (r - 1.0) / (std::pow(r, static_cast<double>(n)) - 1.0);
      for (std::size_t i = 0; i < n; ++i)
        cells.push_back(first * std::pow(r, static_cast<double>(i)));
    } else {
      cells.assign(n, t / static_cast<double>(n));
    }
  } else {
    double size = std::min(start_m, grid.max_cell_m);
    double sum = 0.0;
    while (sum < t) {
      cells.push_back(size);
      sum += size;
      size = std::min(size * r, grid.max_cell_m);
    }
    // Drop an overshooting last cell if that leaves the sizes closer to the thickness.
    if (cells.size() > 1 && sum - t > 0.5 * cells.back()) {
      sum -= cells.back();
      cells.pop_back();
    }
  }
  double sum = 0.0;
  for (double c : cells) sum += c;
  for (double& c : cells) c *= t / sum;
  return cells;
}

}  // namespace

ConductionSolver::ConductionSolver(const Construction& construction, double initial_temperature_K,
                                   InnerBoundary inner, GridOptions grid)
    : inner_(inner),
      initial_temperature_K_(initial_temperature_K),
      surface_temperature_K_(initial_temperature_K) {
  validate(construction, "conduction");
  if (!(initial_temperature_K > 0.0) || !std::isfinite(initial_temperature_K)) {
    throw InputError("initial temperature " + std::to_string(initial_temperature_K) +
                     " K: expected a positive finite temperature in kelvin");
  }
  if (!(inner.temperature_K > 0.0) || !std::isfinite(inner.temperature_K)) {
    throw InputError("inner boundary temperature " + std::to_string(inner.temperature_K) +
                     " K: expected a positive finite temperature in kelvin");
  }
  if (!(inner.resistance_m2K_W >= 0.0)) {
    throw InputError("inner boundary resistance " + std::to_string(inner.resistance_m2K_W) +
                     " m2K/W: expected 0 or more (infinity for an adiabatic inner side)");
  }
  if (!(grid.surface_cell_m > 0.0) || !(grid.growth_ratio >= 1.0) || !(grid.max_cell_m > 0.0)) {
    throw InputError(
        "conduction grid: expected surface_cell_m > 0, growth_ratio >= 1 and "
        "max_cell_m > 0");
  }

  // Step 1: the cells, layer by layer, and each cell's conductivity.
  std::vector<double> conductivity_W_mK;
  double start_m = grid.surface_cell_m;
  for (std::size_t l = 0; l < construction.layers.size(); ++l) {
    const Layer& layer = construction.layers[l];
    for (double dx : layer_cells(layer, l == 0, start_m, grid)) {
      dx_m_.push_back(dx);
      conductivity_W_mK.push_back(layer.conductivity_W_mK);
      capacity_J_m2K_.push_back(layer.heat_capacity_J_m3K() * dx);
    }
    start_m = dx_m_.back() * grid.growth_ratio;
  }
  const std::size_t n = dx_m_.size();
  double depth_m = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    centres_m_.push_back(depth_m + 0.5 * dx_m_[i]);
    depth_m += dx_m_[i];
  }

  // Step 2: conductances: half cells in series, so interfaces between layers get the
  // harmonic mean that keeps the flux continuous.
  auto half_resistance = [&](std::size_t i) { return 0.5 * dx_m_[i] / conductivity_W_mK[i]; };
  for (std::size_t i = 0; i + 1 < n; ++i) {
    conductance_W_m2K_.push_back(1.0 / (half_resistance(i) + half_resistance(i + 1)));
  }
  surface_conductance_W_m2K_ = 1.0 / half_resistance(0);
  // 1 / (finite + inf) is 0: an adiabatic inner side.
  inner_conductance_W_m2K_ = 1.0 / (half_resistance(n - 1) + inner.resistance_m2K_W);
  last_half_resistance_m2K_W_ = half_resistance(n - 1);

  temperature_K_.assign(n, initial_temperature_K);
}

void ConductionSolver::solve_increment(double dt_s, double p_W_m2, double q_W_m2K,
                                       std::vector<double>& increment_K) const {
  UR_CHECK(dt_s > 0.0 && std::isfinite(dt_s), "a positive finite time step");
  const std::size_t n = temperature_K_.size();
  // Work arrays of the solve: one set per thread, not per solver, so that a city of solvers
  // does not hold them all (they are half a solver's memory otherwise).
  thread_local std::vector<double> lower, diagonal, upper, rhs, scratch;
  lower.assign(n, 0.0);
  upper.assign(n, 0.0);
  diagonal.resize(n);
  rhs.resize(n);
  const std::vector<double>& t = temperature_K_;
  // Row i: C_i/dt dT_i = (flux in) - (flux out), both at T_old + dT; the old-time part of
  // each flux goes to the right side, the increment part to the matrix.
  for (std::size_t i = 0; i < n; ++i) {
    diagonal[i] = capacity_J_m2K_[i] / dt_s;
    rhs[i] = 0.0;
  }
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double g = conductance_W_m2K_[i];
    const double flux = g * (t[i] - t[i + 1]);
    diagonal[i] += g;
    diagonal[i + 1] += g;
    upper[i] = -g;
    lower[i + 1] = -g;
    rhs[i] -= flux;
    rhs[i + 1] += flux;
  }
  diagonal[0] += q_W_m2K;
  rhs[0] += p_W_m2 - q_W_m2K * t[0];
  diagonal[n - 1] += inner_conductance_W_m2K_;
  rhs[n - 1] -= inner_conductance_W_m2K_ * (t[n - 1] - inner_.temperature_K);
  solve_tridiagonal(lower, diagonal, upper, rhs, increment_K, scratch);
}

void ConductionSolver::commit(const std::vector<double>& increment_K, double p_W_m2,
                              double q_W_m2K) {
  const std::size_t n = temperature_K_.size();
  for (std::size_t i = 0; i < n; ++i) temperature_K_[i] += increment_K[i];
  surface_flux_W_m2_ = p_W_m2 - q_W_m2K * temperature_K_[0];
  inner_flux_W_m2_ = inner_conductance_W_m2K_ * (temperature_K_[n - 1] - inner_.temperature_K);
  // The surface node has no heat capacity: the flux reaching it equals the flux through the
  // half cell, q_s = (2k/dx)(T_s - T_0).
  surface_temperature_K_ = temperature_K_[0] + surface_flux_W_m2_ / surface_conductance_W_m2K_;
}

void ConductionSolver::step(double dt_s, double surface_flux_in_W_m2) {
  UR_CHECK(std::isfinite(surface_flux_in_W_m2), "a finite surface flux");
  std::vector<double> increment_K;
  solve_increment(dt_s, surface_flux_in_W_m2, 0.0, increment_K);
  commit(increment_K, surface_flux_in_W_m2, 0.0);
}

void ConductionSolver::step_surface_temperature(double dt_s, double surface_temperature_K) {
  UR_CHECK(std::isfinite(surface_temperature_K), "a finite surface temperature");
  const double g = surface_conductance_W_m2K_;
  std::vector<double> increment_K;
  solve_increment(dt_s, g * surface_temperature_K, g, increment_K);
  commit(increment_K, g * surface_temperature_K, g);
  surface_temperature_K_ = surface_temperature_K;  // exact, not through the round trip
}

void ConductionSolver::step_linearised(double dt_s, double a_W_m2, double b_W_m2K) {
  UR_CHECK(std::isfinite(a_W_m2) && b_W_m2K >= 0.0 && std::isfinite(b_W_m2K),
           "a finite linearised surface condition with b >= 0");
  // Eliminate the zero-capacity surface node: a - b T_s = g (T_s - T_0) gives
  // T_s = (a + g T_0) / (b + g) and q_s = g (a - b T_0) / (b + g).
  const double g = surface_conductance_W_m2K_;
  const double p = g * a_W_m2 / (b_W_m2K + g);
  const double q = g * b_W_m2K / (b_W_m2K + g);
  std::vector<double> increment_K;
  solve_increment(dt_s, p, q, increment_K);
  commit(increment_K, p, q);
}

SurfaceResponse ConductionSolver::surface_response(double dt_s) const {
  // The step is linear in the surface temperature: dT = u + T_s w, with u the increment for
  // T_s = 0 and w the response to a unit surface temperature (by superposition,
  // w = (increment for T_s = 1) - u). Then q = g (T_s - T_0 - u_0 - T_s w_0).
  const double g = surface_conductance_W_m2K_;
  std::vector<double> u, unit;
  solve_increment(dt_s, 0.0, g, u);
  solve_increment(dt_s, g, g, unit);
  const double w0 = unit[0] - u[0];
  return SurfaceResponse{g * (1.0 - w0), g * (temperature_K_[0] + u[0])};
}

double ConductionSolver::stored_energy_J_m2() const {
  double sum = 0.0;
  for (std::size_t i = 0; i < temperature_K_.size(); ++i) {
    sum += capacity_J_m2K_[i] * (temperature_K_[i] - initial_temperature_K_);
  }
  return sum;
}

double ConductionSolver::temperature_at_depth_K(double depth_m) const {
  const std::size_t n = temperature_K_.size();
  if (depth_m <= 0.0) return surface_temperature_K_;
  if (depth_m < centres_m_[0]) {
    const double f = depth_m / centres_m_[0];
    return surface_temperature_K_ + f * (temperature_K_[0] - surface_temperature_K_);
  }
  for (std::size_t i = 0; i + 1 < n; ++i) {
    if (depth_m <= centres_m_[i + 1]) {
      const double f = (depth_m - centres_m_[i]) / (centres_m_[i + 1] - centres_m_[i]);
      return temperature_K_[i] + f * (temperature_K_[i + 1] - temperature_K_[i]);
    }
  }
  // Below the last centre: toward the inner face, whose temperature follows from the flux
  // through the last half cell.
  const double half_m = 0.5 * dx_m_[n - 1];
  const double inner_flux_W_m2 =
      inner_conductance_W_m2K_ * (temperature_K_[n - 1] - inner_.temperature_K);
  const double face_K = temperature_K_[n - 1] - inner_flux_W_m2 * last_half_resistance_m2K_W_;
  const double f = std::min(1.0, (depth_m - centres_m_[n - 1]) / half_m);
  return temperature_K_[n - 1] + f * (face_K - temperature_K_[n - 1]);
}

std::size_t ConductionSolver::memory_bytes() const {
  std::size_t bytes = sizeof(*this);
  const std::initializer_list<const std::vector<double>*> arrays = {
      &dx_m_, &centres_m_, &capacity_J_m2K_, &conductance_W_m2K_, &temperature_K_};
  for (const std::vector<double>* array : arrays) bytes += array->capacity() * sizeof(double);
  return bytes;
}

}  // namespace urbanray::energy
