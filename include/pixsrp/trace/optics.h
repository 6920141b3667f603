#pragma once
#include "pixsrp/vec.h"

namespace pixsrp {

/// Optical properties of one side of a surface in Ziebart's notation (see docs/conventions.md):
/// reflectivity nu (fraction of incident energy reflected) and specularity mu
/// (fraction of the reflected energy reflected specularly).
struct Optics {
  double reflectivity = 0.0;  // nu
  double specularity = 0.0;   // mu

  double specular() const { return specularity * reflectivity; }        // rho_s = mu nu
  double diffuse() const { return reflectivity * (1.0 - specularity); } // rho_d = nu (1 - mu)
  double absorbed() const { return 1.0 - reflectivity; }

  /// From rho_s and rho_d. The caller validates the ranges.
  static Optics fromSpecularDiffuse(double specular, double diffuse) {
    const double nu = specular + diffuse;
    return {nu, nu > 0.0 ? specular / nu : 0.0};
  }
};

/// What one ray does at the surface it strikes.
struct Interaction {
  Vec3 force_N;             // on the spacecraft
  Vec3 reflectedDir;        // specular direction r = d - 2 (d.n) n
  double reflectedPower_W;  // W mu nu, carried by the specular ray
};

/// Ziebart 2004 Eqs. (5)-(6) in vector form (see docs/conventions.md), for a ray of power `power_W` travelling
/// along unit `dir` that strikes a side with unit normal `normalLit` (dir . normalLit < 0):
///   F = (W / c) [ (1 - mu nu) d - (2 mu nu cos(theta) + (2/3) nu (1 - mu)) n ],  cos(theta) = -d.n
Interaction interact(const Optics& optics, const Vec3& normalLit, const Vec3& dir, double power_W);

}  // namespace pixsrp
