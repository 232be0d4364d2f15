// Units and scale (doc/model.md 3).
//
// The network lives in the dimensionless RVE of side 1. Its physical side s follows from the
// collagen volume fraction phi = c / rho and the fibre cross-section A = pi r^2: the fibres
// fill phi of the RVE, A (s L) = phi s^3 with L the total dimensionless fibre length, so
//     s = sqrt(A L / phi).
// The solver works in natural units: length s, force E_f A, stress E_f A / s^2, energy E_f A s.
#pragma once

namespace fibnet {

// In SI units; the defaults are the parameters' (parameters.cpp: the paper's values).
struct Physical {
  Physical();
  double fibre_modulus;      // E_f [Pa]
  double fibre_radius;       // r [m]
  double concentration;      // c [kg/m^3] (= mg/mL)
  double collagen_density;   // rho [kg/m^3]
  double side_given = 0;     // s [m] if given (--side), else 0: from the volume fraction

  double area() const;                             // A [m^2]
  double volume_fraction() const { return concentration / collagen_density; }
  double side(double total_length) const;          // s [m]: side_given, or sqrt(A L / phi)
  double stress_unit(double side) const;           // E_f A / s^2 [Pa]
};

}  // namespace fibnet
