#pragma once
// The quadrature of the Earth's visible cap as seen from a nadir-pointing spacecraft
// (docs/earth-radiation.md): the directions the Earth's light arrives from, each with its solid
// angle. Eigen only.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "pixsrp/vec.h"

namespace pixsrp {

/// How finely the cap is divided: `rings` nodes (a multiple of 7: panels of the 7-point
/// Gauss-Kronrod rule) from the horizon to the nadir in tau, cos(alpha) = cos(beta) + (1 -
/// cos(beta)) tau^2 (alpha the nadir angle: smooth to the horizon, and crowding there); on each
/// ring `azimuths` equally spaced nodes (even, >= 4) where the ring lies wholly in day or in
/// night, or, where the terminator crosses it, panels of the 7-point rule on its day arc and on
/// its night arc, about azimuths / 7 panels a full turn (at least one an arc).
struct CapRule {
  int rings = 7;
  int azimuths = 8;
};

/// One direction of the cap. The light of the element there arrives along -toElement_B with the
/// irradiance L solidAngle_sr (L the element's radiance towards the spacecraft). The two coarse
/// weights are those of the rules embedded in the rule (the 3-point Gauss nodes of each panel;
/// every other azimuth): the error estimate.
struct CapNode {
  Vec3 toElement_B;        // unit, from the spacecraft to the element
  Vec3 normal_B;           // the element's outward normal (from the Earth's centre)
  double solidAngle_sr = 0.0;
  double coarseRings_sr = 0.0;     // the weight in the rule with the rings' embedded Gauss rule
  double coarseAzimuths_sr = 0.0;  // the weight in the rule with the azimuths' embedded rule
  double emission_rad = 0.0;       // theta_e: the element's normal to the spacecraft
  bool day = false;                // the element sees the Sun (its normal . Sun > 0)
};

struct CapQuadrature {
  double capHalfAngle_rad = 0.0;  // beta: sin(beta) = R / r
  CapRule rule;
  std::vector<CapNode> nodes;
};

/// Throws std::invalid_argument for an altitude that is not positive and finite, a rule out of
/// range or a Sun that is not a unit vector.
void checkCap(double altitude_m, double earthRadius_m, const Vec3& sun_B, const CapRule& rule);

namespace detail {

/// The 7-point Gauss-Kronrod rule on [-1, 1] (QUADPACK's table, Piessens et al. 1983): nodes
/// -x[0] .. -x[2], 0, x[2] .. x[0] in order, their Kronrod weights, and the 3-point Gauss weights
/// of the nodes that are Gauss nodes (0 elsewhere).
inline constexpr double kKronrodX[7] = {-0.9604912687080202, -0.7745966692414834, -0.4342437493468026, 0.0,
                                        0.4342437493468026,  0.7745966692414834,  0.9604912687080202};
inline constexpr double kKronrodW[7] = {0.1046562260264672, 0.2684880898683334, 0.4013974147759622, 0.4509165386584741,
                                        0.4013974147759622, 0.2684880898683334, 0.1046562260264672};
inline constexpr double kGaussW[7] = {0.0, 0.5555555555555556, 0.0, 0.8888888888888889, 0.0, 0.5555555555555556, 0.0};

/// visit(t, w, g) for each node of `panels` equal panels of the rule over [a, b].
template <class Visit>
void forEachPanelNode(double a, double b, int panels, Visit&& visit) {
  const double width = (b - a) / panels, half = 0.5 * width;
  for (int p = 0; p < panels; ++p) {
    const double mid = a + (p + 0.5) * width;
    for (int k = 0; k < 7; ++k) visit(mid + half * kKronrodX[k], half * kKronrodW[k], half * kGaussW[k]);
  }
}

}  // namespace detail

/// Calls visit(const CapNode&) for each node of the cap of capQuadrature, in its order, without
/// allocating (for pixsrp::eval). The caller has checked the arguments (checkCap).
template <class Visit>
void forEachCapNode(double altitude_m, double earthRadius_m, const Vec3& sun_B, const CapRule& rule, Visit&& visit) {
  const double pi = std::numbers::pi;
  const double k = earthRadius_m / (earthRadius_m + altitude_m);  // sin(beta)
  // Rings in tau: cos(alpha) = cos(beta) + (1 - cos(beta)) tau^2, alpha the nadir angle, tau from
  // the horizon (0) to the nadir (1). The element's place, distance and emission angle carry
  // sqrt(cos(alpha) - cos(beta)), singular at the horizon in alpha; in tau they are smooth, and
  // the rings crowd towards the horizon. d Omega = 2 (1 - cos(beta)) tau d tau d phi.
  const double cosBeta = std::sqrt(1.0 - k * k);
  const double rho = std::hypot(sun_B.x(), sun_B.y()), phiSun = std::atan2(sun_B.y(), sun_B.x());
  detail::forEachPanelNode(0.0, 1.0, rule.rings / 7, [&](double tau, double wTau, double gTau) {
    const double cosAlpha = cosBeta + (1.0 - cosBeta) * tau * tau, sinAlpha = std::sqrt(std::max(0.0, 1.0 - cosAlpha * cosAlpha));
    // r sin(alpha) = R sin(theta_e); cos(theta_e) = sqrt(cos^2 alpha - cos^2 beta) / k, smooth in tau.
    const double cosEmission = tau * std::sqrt((1.0 - cosBeta) * (cosAlpha + cosBeta)) / k;
    const double emission = std::atan2(sinAlpha / k, cosEmission);
    const double gamma = emission - std::atan2(sinAlpha, cosAlpha);  // the central angle
    const double sinGamma = std::sin(gamma), cosGamma = std::cos(gamma);
    const double radial = 2.0 * (1.0 - cosBeta) * tau;  // d Omega = radial d tau d phi
    const auto node = [&](double phi, double wPhi, double coarsePhi) {
      CapNode n;
      const double c = std::cos(phi), s = std::sin(phi);
      n.toElement_B = Vec3(sinAlpha * c, sinAlpha * s, cosAlpha);
      n.normal_B = Vec3(sinGamma * c, sinGamma * s, -cosGamma);
      n.solidAngle_sr = radial * wTau * wPhi;
      n.coarseRings_sr = radial * gTau * wPhi;
      n.coarseAzimuths_sr = radial * wTau * coarsePhi;
      n.emission_rad = emission;
      n.day = n.normal_B.dot(sun_B) > 0.0;
      visit(static_cast<const CapNode&>(n));
    };
    // The ring is in day where cos(phi - phiSun) > c: n.s = sin(gamma) rho cos(phi - phiSun) - cos(gamma) s_z.
    const double reach = sinGamma * rho;
    const double c = reach > 0.0 ? cosGamma * sun_B.z() / reach : (cosGamma * sun_B.z() < 0.0 ? -2.0 : 2.0);
    if (c <= -1.0 || c >= 1.0) {  // wholly in day or in night: the periodic trapezoid rule, from the Sun's azimuth
      const double step = 2.0 * pi / rule.azimuths;
      for (int j = 0; j < rule.azimuths; ++j) node(phiSun + j * step, step, j % 2 == 0 ? 2.0 * step : 0.0);
    } else {  // the terminator crosses it at phiSun +- delta: panels on each arc, the radiance smooth on each
      const double delta = std::acos(c);
      const auto arc = [&](double a, double b) {
        const int panels = std::max(1, static_cast<int>(std::lround(rule.azimuths * (b - a) / (2.0 * pi) / 7.0)));
        detail::forEachPanelNode(a, b, panels, node);
      };
      arc(phiSun - delta, phiSun + delta);
      arc(phiSun + delta, phiSun + 2.0 * pi - delta);
    }
  });
}

/// The cap of a spacecraft `altitude_m` above a spherical Earth of radius `earthRadius_m`, the
/// Earth's centre along +Z_B and the Sun along unit `sun_B` (for the terminator). Throws
/// std::invalid_argument for an altitude that is not positive and finite or a rule out of range.
/// The solid angles sum to the cap's, 2 pi (1 - cos beta), to rounding.
CapQuadrature capQuadrature(double altitude_m, double earthRadius_m, const Vec3& sun_B, const CapRule& rule = {});

}  // namespace pixsrp
