// Units and scale (doc/model.md 3).
//
// The network lives in the dimensionless RVE of side 1. Its physical side s follows from the
// collagen volume fraction phi = c / rho and the fibre cross-section A = pi r^2: the fibres
// fill phi of the RVE, A (s L) = phi s^3 with L the total dimensionless fibre length, so
//     s = sqrt(A L / phi).
// The solver works in natural units: length s, force E_f A, stress E_f A / s^2, energy E_f A s.
#pragma once

namespace fibnet {

struct Physical {
  double fibre_modulus = 6.5e6;       // E_f [Pa], paper (Model Formulation)
  double fibre_radius = 35e-9;        // r [m], paper (fibre diameter 70 nm)
  double concentration = 1.0;         // c [kg/m^3] = 1.0 mg/mL, paper
  double collagen_density = 1340.0;   // rho [kg/m^3] = 1.34 g/mL, paper

  double area() const;                             // A [m^2]
  double volume_fraction() const { return concentration / collagen_density; }
  double side(double total_length) const;          // s [m]
  double stress_unit(double side) const;           // E_f A / s^2 [Pa]
};

}  // namespace fibnet
