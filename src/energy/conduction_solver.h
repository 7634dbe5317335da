// Transient 1-D heat conduction through a multilayer construction, by implicit finite
// volumes (Patankar 1980, "Numerical Heat Transfer and Fluid Flow", ch. 4).
//
// Grid: each layer is cut into cells that never straddle a layer interface. In the outer
// layer cells grow geometrically from the surface (the daily wave is steepest there), and
// every later layer starts from the previous layer's last cell size and keeps growing up to
// a cap. Temperatures live at the cell centres; the exposed surface is a node of zero heat
// capacity joined to the first centre by the half-cell conductance 2k/dx, so a surface
// flux enters the first cell exactly. Neighbouring centres are joined by the series
// ("harmonic-mean") conductance 1 / (dx_i/2k_i + dx_j/2k_j), which makes the steady
// flux through any stack of layers exactly (T_s - T_in) / (sum t/k + R_in).
//
// Time: backward Euler. It is L-stable and its matrix is an M-matrix, so the 2 mm surface
// cells (Fourier numbers of ~1000 at hourly steps) neither oscillate nor overshoot, which
// Crank-Nicolson would (its amplification factor tends to -1 for stiff modes) - and an
// oscillating surface temperature would feed the sigma T^4 term of the energy balance.
// The price is first-order time error: for a periodic forcing of angular frequency omega,
// backward Euler damps the wave as if its depth exponent were (1 + omega dt / 4) x/d and
// lags its phase by about (omega dt / 4) x/d, so steps of 10-20 minutes are used for the
// daily cycle (0.5 % of A at x = d for dt = 600 s).
//
// Energy: one step conserves sum_i rho c dx (T_new - T_old) = dt (q_surface - q_inner)
// to round-off, with q_surface and q_inner the new-time fluxes the solver reports (the
// interior fluxes cancel in pairs). The solve is for the temperature increment, which keeps
// that round-off small.
#pragma once

#include <vector>

#include "materials/construction.h"

namespace urbanray::energy {

// Constructions are material data (materials/construction.h); conduction works on them.
using materials::Construction;
using materials::Layer;

// The side away from the exposed surface: a fixed temperature behind a film resistance.
struct InnerBoundary {
  double temperature_K = 293.15;
  // m2 K / W between the last layer and temperature_K; 0 pins the inner face itself,
  // +infinity makes the inner face adiabatic.
  double resistance_m2K_W = 0.0;

  // Indoor air through the inside surface resistance of ISO 6946:2017 Table 7
  // (R_si = 0.13 m2K/W, horizontal heat flow, i.e. walls).
  static InnerBoundary indoor_air(double temperature_K, double resistance_m2K_W = 0.13) {
    return InnerBoundary{temperature_K, resistance_m2K_W};
  }
  // The deep-soil temperature applied at the bottom face of a ground construction.
  static InnerBoundary deep_soil(double temperature_K) { return InnerBoundary{temperature_K, 0.0}; }
};

// How automatic cell counts (Layer::nodes == 0) are chosen.
struct GridOptions {
  double surface_cell_m = 0.002;  // first cell at the exposed surface
  double growth_ratio = 1.2;      // size ratio of neighbouring cells
  double max_cell_m = 0.05;       // cap on any automatic cell
};

// Conduction into the solid at the surface (positive inward) after one implicit step with
// the surface held at T_s: q(T_s) = conductance_W_m2K * T_s - offset_W_m2. It is affine
// because the step is linear in its boundary value; conductance is the step's effective
// surface conductance (large for short steps, sum t/k + R_in inverse for long ones).
struct SurfaceResponse {
  double conductance_W_m2K = 0.0;
  double offset_W_m2 = 0.0;
  double flux_W_m2(double surface_temperature_K) const {
    return conductance_W_m2K * surface_temperature_K - offset_W_m2;
  }
};

class ConductionSolver {
 public:
  // Validates the construction (InputError) and starts at a uniform temperature.
  ConductionSolver(const Construction& construction, double initial_temperature_K,
                   InnerBoundary inner, GridOptions grid = {});

  // One implicit step of dt_s with a given heat flux into the solid at the surface.
  void step(double dt_s, double surface_flux_in_W_m2);
  // One implicit step with the surface held at a given temperature over the step.
  void step_surface_temperature(double dt_s, double surface_temperature_K);
  // One implicit step with the linearised surface condition q_in = a - b T_s (W/m2, b >= 0
  // in W/m2K), solved together with the conduction; the energy balance's linearisation.
  void step_linearised(double dt_s, double a_W_m2, double b_W_m2K);
  // What step_surface_temperature(dt_s, T_s) would give as conduction flux, for every T_s,
  // without stepping: lets a surface balance be solved exactly before committing the step.
  SurfaceResponse surface_response(double dt_s) const;

  double surface_temperature_K() const { return surface_temperature_K_; }
  // Heat flux into the solid at the exposed surface over the last step, W/m2.
  double conduction_flux_W_m2() const { return surface_flux_W_m2_; }
  // Heat flux leaving the solid at the inner side over the last step, W/m2.
  double inner_flux_W_m2() const { return inner_flux_W_m2_; }
  // Heat stored since construction: sum rho c dx (T - T_initial), J/m2.
  double stored_energy_J_m2() const;
  // Heap and object bytes this solver holds (for memory reports).
  std::size_t memory_bytes() const;

  // Temperature at a depth below the surface, linear between the surface node, the cell
  // centres and the inner face.
  double temperature_at_depth_K(double depth_m) const;
  const std::vector<double>& cell_centres_m() const { return centres_m_; }
  const std::vector<double>& cell_temperatures_K() const { return temperature_K_; }
  std::size_t cell_count() const { return temperature_K_.size(); }
  const InnerBoundary& inner_boundary() const { return inner_; }
  void set_inner_temperature_K(double temperature_K) { inner_.temperature_K = temperature_K; }

 private:
  // The backward-Euler increment dT of the cell temperatures when the flux into the first
  // cell is q_s = p - q T_0 at the new time (p in W/m2, q in W/m2K).
  void solve_increment(double dt_s, double p_W_m2, double q_W_m2K,
                       std::vector<double>& increment_K) const;
  void commit(const std::vector<double>& increment_K, double p_W_m2, double q_W_m2K);

  InnerBoundary inner_;
  double initial_temperature_K_;
  std::vector<double> dx_m_;
  std::vector<double> centres_m_;
  std::vector<double> capacity_J_m2K_;       // rho c dx per cell
  std::vector<double> conductance_W_m2K_;    // between cell i and i+1 (size n-1)
  double surface_conductance_W_m2K_ = 0.0;   // surface node to first centre, 2k/dx
  double inner_conductance_W_m2K_ = 0.0;     // last centre to the inner temperature
  double last_half_resistance_m2K_W_ = 0.0;  // last centre to the inner face
  std::vector<double> temperature_K_;
  double surface_temperature_K_;
  double surface_flux_W_m2_ = 0.0;
  double inner_flux_W_m2_ = 0.0;
};

}  // namespace urbanray::energy
