// The energy balance of one exposed surface over one time step:
//   K_abs + eps L_in - eps sigma T_s^4 - h_c (T_s - T_air) - G(T_s) = 0,
// net radiation = sensible heat + conduction into the solid, where G(T_s) is the
// conduction flux of the implicit conduction step that ends at surface temperature T_s
// (it already contains the storage of heat in the solid; the surface node itself stores
// none). The implicit step is affine in T_s (ConductionSolver::surface_response), so the
// whole balance is one scalar equation, solved by Newton's method with eps sigma T^4
// linearised about the current iterate - the same as iterating step_linearised with
// a = K + eps L + 3 eps sigma T_k^4 + h T_air, b = 4 eps sigma T_k^3 + h, but without
// re-solving the conduction per iterate. The function is decreasing and concave in T_s, so
// Newton converges from any positive start (from the first iterate on, monotonically from
// above). The step is then committed with the converged surface temperature.
#pragma once

#include "core/physical_constants.h"
#include "energy/conduction_solver.h"

namespace urbanray::energy {

struct SurfaceForcing {
  double absorbed_shortwave_W_m2 = 0.0;
  double incoming_longwave_W_m2 = 0.0;  // L_in, of which eps is absorbed (Kirchhoff)
  double emissivity = 0.9;
  double air_temperature_K = 293.15;
  double convection_coefficient_W_m2K = 10.0;
};

struct SurfaceBalance {
  double surface_temperature_K = 0.0;
  double net_radiation_W_m2 = 0.0;  // K_abs + eps L_in - eps sigma T_s^4
  double sensible_heat_W_m2 = 0.0;  // h_c (T_s - T_air), positive away from the surface
  double conduction_W_m2 = 0.0;     // into the solid at the surface
  double storage_W_m2 = 0.0;        // change of heat stored in the solid / dt
  double inner_flux_W_m2 = 0.0;     // leaving the solid at the inner side
  double residual_W_m2 = 0.0;       // net radiation - sensible - conduction
  int iterations = 0;
};

// Solves the balance for one step of dt_s and advances the solver by that step. Newton
// stops once |residual| < tolerance_W_m2 (checked against the committed step).
SurfaceBalance solve_surface_energy_balance(const SurfaceForcing& forcing, ConductionSolver& solver,
                                            double dt_s, double tolerance_W_m2 = 1e-3);

// The same balance for a perfect insulator with no heat capacity (no conduction):
// eps sigma T^4 + h (T - T_air) = K_abs + eps L_in. first_guess_K starts Newton.
SurfaceBalance solve_insulated_surface_balance(const SurfaceForcing& forcing,
                                               double first_guess_K = 293.15,
                                               double tolerance_W_m2 = 1e-3);

}  // namespace urbanray::energy
