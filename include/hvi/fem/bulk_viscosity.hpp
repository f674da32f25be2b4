#pragma once
// Bulk viscosity and the critical time step of a solid element (thesis 3.2.16-17, LS-DYNA's
// *CONTROL_BULK_VISCOSITY). Both act in compression only (tr D < 0) and use the same two
// coefficients: `linear` (Q1, the thesis's C_1) and `quadratic` (Q2, the thesis's C_0).
namespace hvi::fem {

// q = rho L_e (Q2 L_e (tr D)^2 - Q1 c tr D) for tr D < 0, else 0 (Pa). It spreads a shock over a few
// elements; it is added to the pressure in the nodal forces and does work -q d(1/rho) on the energy.
double bulk_viscosity(double linear, double quadratic, double density, double sound_speed, double length,
                      double volumetric_rate);

// dt_e = L_e / (Q + sqrt(Q^2 + c^2)) with Q = Q1 c + Q2 L_e |tr D| in compression, Q = 0 otherwise
// (3.2.17; the thesis's "volumetric strain rate" is tr D). Without viscosity it is L_e / c (3.2.16).
double element_time_step(double linear, double quadratic, double sound_speed, double length,
                         double volumetric_rate);

}  // namespace hvi::fem
