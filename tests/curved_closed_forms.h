#pragma once
// Closed forms and quadratures of the SRP force on curved surfaces, for the tests of the native
// primitives. Notation: P = E / c; rho_s = mu nu (specular), rho_d = nu (1 - mu) (diffuse);
// s = unit vector to the Sun, d = -s; docs/conventions.md kernel per element of area dA with lit normal n and
// cos i = s.n > 0:
//   dF = P cos i [ (1 - rho_s) d - (2 rho_s cos i + (2/3) rho_d) n ] dA.            (K)
// Every surface below is convex on its lit side or is lit where nothing shadows it, so the force
// with no reflection followed is the integral of (K) over the lit part. Reflections leave these
// bodies without striking them again, so following them changes nothing.
#include <cmath>
#include <numbers>
#include <type_traits>
#include <vector>

#include "pixsrp/trace/optics.h"
#include "test_util.h"

namespace pixsrp::test {

/// Gauss-Legendre rule of n nodes on [-1, 1], nodes by Newton's method on P_n.
class GaussLegendre {
 public:
  explicit GaussLegendre(int n) {
    for (int i = 0; i < n; ++i) {
      double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5)), dp = 0.0;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1.0, p1 = x;
        for (int k = 2; k <= n; ++k) {
          const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
          p0 = p1, p1 = p2;
        }
        dp = n * (x * p1 - p0) / (x * x - 1.0);
        const double dx = p1 / dp;
        x -= dx;
        if (std::abs(dx) < 1e-16) break;
      }
      x_.push_back(x);
      w_.push_back(2.0 / ((1.0 - x * x) * dp * dp));
    }
  }
  /// Integral of f over [a, b]; f may return a double or a Vec3.
  template <class F>
  auto integrate(double a, double b, F f) const {
    using Result = std::decay_t<decltype(f(a))>;
    const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
    Result sum = f(mid) * 0.0;
    for (std::size_t i = 0; i < x_.size(); ++i) sum += w_[i] * f(mid + half * x_[i]);
    return Result(half * sum);
  }

 private:
  std::vector<double> x_, w_;
};

/// A frame for a body of revolution with unit axis a lit from s: s = sin(theta) e1 + cos(theta) a.
struct SunFrame {
  Vec3 a, e1, e2;
  double sinTheta, cosTheta;
  SunFrame(const Vec3& axis, const Vec3& sun) : a(axis.normalized()) {
    cosTheta = sun.dot(a);
    const Vec3 perp = sun - cosTheta * a;
    sinTheta = perp.norm();
    e1 = sinTheta > 1e-15 ? Vec3(perp / sinTheta) : a.unitOrthogonal();
    e2 = a.cross(e1);
  }
};

// ---- Cylinder side, facing outward, radius r, height h -------------------------------------
// With n(phi) = cos(phi) e1 + sin(phi) e2, cos i = sin(theta) cos(phi), lit for |phi| < pi/2,
// dA = r h dphi. The three integrals over the lit half:
//   int cos i dA           = 2 r h sin(theta)                 (projected area)
//   int cos i n dA         = (pi/2) r h sin(theta) e1
//   int cos^2 i n dA       = (4/3) r h sin^2(theta) e1
// give
//   F_side = -P r h { 2 (1 - rho_s) sin(theta) s + [ (8/3) rho_s sin^2(theta) + (pi/3) rho_d sin(theta) ] e1 }.
inline Vec3 cylinderSideForce(double r, double h, const Vec3& axis, const Vec3& sun, const Optics& o) {
  const SunFrame f(axis, sun);
  const double rs = o.specular(), rd = o.diffuse(), st = f.sinTheta;
  return -kP * r * h * (2.0 * (1.0 - rs) * st * sun + ((8.0 / 3.0) * rs * st * st + (std::numbers::pi / 3.0) * rd * st) * f.e1);
}

/// van der Ha and Lappas 2007, Table 1, "surface element parallel to the spin axis": the
/// spin-averaged force on a plate of area A, <F> = -P A { f1 x_s + f2 z_s } with
///   f1 = sin(g) [ (1 + rho/3) sin(g) / pi + sigma / 4 ],  f2 = (1 - rho) sin(g) cos(g) / pi,
/// g the solar aspect angle, x_s the Sun's direction across the spin axis z_s. Their Eq. (9a)
/// writes the diffuse term as sigma (n.s) n where docs/conventions.md has (2/3) rho_d (n.s) n, so their
/// sigma = (2/3) rho_d; their rho = rho_s.
inline Vec3 vanDerHaLappasSideForce(double area, const Vec3& spinAxis, const Vec3& sun, const Optics& o) {
  const SunFrame f(spinAxis, sun);
  const double rho = o.specular(), sigma = (2.0 / 3.0) * o.diffuse(), sg = f.sinTheta, cg = f.cosTheta;
  const double f1 = sg * ((1.0 + rho / 3.0) * sg / std::numbers::pi + sigma / 4.0);
  const double f2 = (1.0 - rho) * sg * cg / std::numbers::pi;
  return -kP * area * (f1 * f.e1 + f2 * f.a);
}

// ---- Cone side, facing outward: base radius R, height h, apex along a ----------------------
// Half-angle alpha, tan(alpha) = R / h, slant L. n(phi) = cos(alpha) (cos(phi) e1 + sin(phi) e2)
// + sin(alpha) a is constant along a generator and cos i = cos(alpha) sin(theta) cos(phi) +
// sin(alpha) cos(theta); a strip dphi wide has area int_0^L (R l / L) dl dphi = (R L / 2) dphi.
// Lit where cos(phi) > g = -tan(alpha) cot(theta): all around if g <= -1, nowhere if g >= 1.
//   F_side = P (R L / 2) int_{lit} cos i [ (1 - rho_s) d - (2 rho_s cos i + (2/3) rho_d) n ] dphi,
// a smooth integrand on the lit interval (cos i vanishes at its ends): Gauss-Legendre.
inline Vec3 coneSideForce(double R, double h, const Vec3& axis, const Vec3& sun, const Optics& o, int nodes = 64) {
  const SunFrame f(axis, sun);
  const double L = std::hypot(R, h), ca = h / L, sa = R / L;
  double phiMax = std::numbers::pi;
  if (f.sinTheta > 1e-15) {
    const double g = -sa * f.cosTheta / (ca * f.sinTheta);
    if (g >= 1.0) return Vec3::Zero();
    if (g > -1.0) phiMax = std::acos(g);
  } else if (f.cosTheta < 0.0) {
    return Vec3::Zero();
  }
  const GaussLegendre gl(nodes);
  return gl.integrate(-phiMax, phiMax, [&](double phi) -> Vec3 {
    const Vec3 n = ca * (std::cos(phi) * f.e1 + std::sin(phi) * f.e2) + sa * f.a;
    const double c = std::max(0.0, sun.dot(n));
    return 0.5 * R * L * kP * c * ((1.0 - o.specular()) * Vec3(-sun) - (2.0 * o.specular() * c + (2.0 / 3.0) * o.diffuse()) * n);
  });
}

/// The cone lit along its axis from the apex side (theta = 0): cos i = sin(alpha) everywhere and the
/// mean normal is sin(alpha) a, so with pi R L sin(alpha) = pi R^2,
///   F = -P pi R^2 [ (1 - rho_s) + 2 rho_s sin^2(alpha) + (2/3) rho_d sin(alpha) ] a.
inline Vec3 coneAxialForce(double R, double h, const Vec3& axis, const Optics& o) {
  const double sa = R / std::hypot(R, h);
  return -kP * std::numbers::pi * R * R * ((1.0 - o.specular()) + 2.0 * o.specular() * sa * sa + (2.0 / 3.0) * o.diffuse() * sa) *
         axis.normalized();
}

// ---- Paraboloid dish: rim radius R, depth h, z = kappa rho^2 with kappa = h / R^2 ----------
// Outer (convex-side) normal n_out = (2 kappa rho e_rho - a) / g, g = sqrt(1 + 4 kappa^2 rho^2),
// dA = rho g drho dphi.
//
// Lit on its concave side along the axis (s = a): cos i = 1 / g everywhere, nothing shadows, and
// by symmetry only the a-components of n_in = -n_out (1 / g) survive:
//   F = -2 pi P a [ (1 - rho_s) R^2 / 2 + 2 rho_s I1 + (2/3) rho_d I2 ],
//   I1 = int_0^R rho / g^2 drho = ln(1 + 4 kappa^2 R^2) / (8 kappa^2),
//   I2 = int_0^R rho / g drho   = (sqrt(1 + 4 kappa^2 R^2) - 1) / (4 kappa^2).
// A shallow dish (focal length R^2 / 4h > h) sends every reflection out through the focus and
// past the rim without striking itself again.
inline Vec3 dishAxialForce(double R, double h, const Vec3& axis, const Optics& o) {
  const double k = h / (R * R), q = 4.0 * k * k * R * R;
  const double I1 = std::log1p(q) / (8.0 * k * k), I2 = (std::sqrt(1.0 + q) - 1.0) / (4.0 * k * k);
  return -2.0 * std::numbers::pi * kP * ((1.0 - o.specular()) * 0.5 * R * R + 2.0 * o.specular() * I1 + (2.0 / 3.0) * o.diffuse() * I2) *
         axis.normalized();
}

/// Lit on its convex side from behind (s.a < 0): cos i = (2 kappa rho sin(theta) cos(phi) -
/// cos(theta)) / g, lit for cos(phi) > c(rho) = cos(theta) / (2 kappa rho sin(theta)): all around
/// for rho < rho_t = -cos(theta) / (2 kappa sin(theta)), an arc beyond. The convex side is never
/// shadowed by the dish. Double Gauss-Legendre: phi over the lit arc, rho over [0, rho_t] and
/// over [rho_t, R] with rho = rho_t + (R - rho_t) u^2, which makes the arc's start (where the
/// phi-integral goes like (rho - rho_t)^(3/2)) smooth in u.
inline Vec3 dishBackForce(double R, double h, const Vec3& axis, const Vec3& sun, const Optics& o, int nodes = 64) {
  const SunFrame f(axis, sun);
  const double k = h / (R * R);
  const GaussLegendre gl(nodes);
  auto ring = [&](double rho) -> Vec3 {  // d F / d rho
    double phiMax = std::numbers::pi;
    if (f.sinTheta > 1e-15 && rho > 0.0) {
      const double c = f.cosTheta / (2.0 * k * rho * f.sinTheta);
      if (c >= 1.0) return Vec3::Zero();
      if (c > -1.0) phiMax = std::acos(c);
    }
    const double g = std::sqrt(1.0 + 4.0 * k * k * rho * rho);
    return gl.integrate(-phiMax, phiMax, [&](double phi) -> Vec3 {
      const Vec3 n = (2.0 * k * rho * (std::cos(phi) * f.e1 + std::sin(phi) * f.e2) - f.a) / g;
      const double ci = std::max(0.0, sun.dot(n));
      return kP * ci * ((1.0 - o.specular()) * Vec3(-sun) - (2.0 * o.specular() * ci + (2.0 / 3.0) * o.diffuse()) * n) * rho * g;
    });
  };
  const double rhoT = f.sinTheta > 1e-15 ? std::min(R, -f.cosTheta / (2.0 * k * f.sinTheta)) : R;
  Vec3 total = gl.integrate(0.0, rhoT, ring);
  if (rhoT < R)
    total += gl.integrate(0.0, 1.0, [&](double u) -> Vec3 { return ring(rhoT + (R - rhoT) * u * u) * (2.0 * (R - rhoT) * u); });
  return total;
}

/// A sphere of radius r: F = -P pi r^2 (1 + (4/9) rho_d) s (specular light leaves a sphere with no net push).
inline Vec3 sphereForce(double r, const Vec3& sun, const Optics& o) {
  return -kP * std::numbers::pi * r * r * (1.0 + (4.0 / 9.0) * o.diffuse()) * sun;
}

}  // namespace pixsrp::test
