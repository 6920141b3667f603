#include "pixsrp/earth/cap_quadrature.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace pixsrp {

namespace {

/// A Gauss-Kronrod pair on [-1, 1]: the Kronrod nodes x (x >= 0, the rest by symmetry; the
/// Gauss nodes are the odd entries counted from the first) with their weights, and the Gauss
/// weights of the odd entries. QUADPACK's tables (Piessens et al. 1983).
struct KronrodRule {
  std::vector<double> x, kronrod, gauss;  // gauss[i]: of x[i], 0 where x[i] is not a Gauss node
};

const KronrodRule& kronrod(int nodes) {
  static const KronrodRule k7{{0.9604912687080202, 0.7745966692414834, 0.4342437493468026, 0.0},
                              {0.1046562260264672, 0.2684880898683334, 0.4013974147759622, 0.4509165386584741},
                              {0.0, 0.5555555555555556, 0.0, 0.8888888888888889}};
  static const KronrodRule k15{
      {0.991455371120812639, 0.949107912342758525, 0.864864423359769073, 0.741531185599394440, 0.586087235467691130,
       0.405845151377397167, 0.207784955007898468, 0.0},
      {0.022935322010529225, 0.063092092629978553, 0.104790010322250184, 0.140653259715525919, 0.169004726639267903,
       0.190350578064785410, 0.204432940075298892, 0.209482141084727828},
      {0.0, 0.129484966168869693, 0.0, 0.279705391489276668, 0.0, 0.381830050505118945, 0.0, 0.417959183673469388}};
  return nodes == 15 ? k15 : k7;
}

/// The rule's nodes on [a, b]: points t, Kronrod weights w, Gauss weights g (0 off the Gauss nodes).
void nodesOn(const KronrodRule& k, double a, double b, std::vector<double>& t, std::vector<double>& w, std::vector<double>& g) {
  t.clear(), w.clear(), g.clear();
  const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
  const std::size_t n = k.x.size();
  for (std::size_t i = 0; i < n; ++i) {  // -x[0] .. -x[n-2], then 0, then x[n-2] .. x[0]
    t.push_back(mid - half * k.x[i]), w.push_back(half * k.kronrod[i]), g.push_back(half * k.gauss[i]);
  }
  for (std::size_t i = n - 1; i-- > 0;) t.push_back(mid + half * k.x[i]), w.push_back(half * k.kronrod[i]), g.push_back(half * k.gauss[i]);
}

/// `panels` equal panels of the rule over [a, b], appended.
void panelsOn(const KronrodRule& k, double a, double b, int panels, std::vector<double>& t, std::vector<double>& w, std::vector<double>& g) {
  std::vector<double> pt, pw, pg;
  t.clear(), w.clear(), g.clear();
  for (int p = 0; p < panels; ++p) {
    nodesOn(k, a + (b - a) * p / panels, a + (b - a) * (p + 1) / panels, pt, pw, pg);
    t.insert(t.end(), pt.begin(), pt.end()), w.insert(w.end(), pw.begin(), pw.end()), g.insert(g.end(), pg.begin(), pg.end());
  }
}

}  // namespace

CapQuadrature capQuadrature(double altitude_m, double earthRadius_m, const Vec3& sun_B, const CapRule& rule) {
  if (!(altitude_m > 0.0) || !std::isfinite(altitude_m)) throw std::invalid_argument("the altitude must be positive and finite");
  if (!(earthRadius_m > 0.0) || !std::isfinite(earthRadius_m)) throw std::invalid_argument("the Earth's radius must be positive");
  if (rule.rings < 7 || rule.rings % 7 != 0 || rule.rings > 700)
    throw std::invalid_argument("the cap's rings must be a multiple of 7 (panels of the 7-point Gauss-Kronrod rule), up to 700, not " +
                                std::to_string(rule.rings));
  if (rule.azimuths < 4 || rule.azimuths % 2 != 0 || rule.azimuths > 720)
    throw std::invalid_argument("the cap's azimuths must be even, from 4 to 720, not " + std::to_string(rule.azimuths));
  if (!sun_B.allFinite() || std::abs(sun_B.norm() - 1.0) > 1e-9) throw std::invalid_argument("the Sun direction must be a unit vector");
  const double pi = std::numbers::pi;
  const double k = earthRadius_m / (earthRadius_m + altitude_m);  // sin(beta)
  CapQuadrature q;
  q.capHalfAngle_rad = std::asin(k);
  q.rule = rule;
  const KronrodRule& kr = kronrod(7);
  // Rings in tau: cos(alpha) = cos(beta) + (1 - cos(beta)) tau^2, alpha the nadir angle, tau from
  // the horizon (0) to the nadir (1). The element's place, distance and emission angle carry
  // sqrt(cos(alpha) - cos(beta)), singular at the horizon in alpha; in tau they are smooth, and
  // the rings crowd towards the horizon. d Omega = 2 (1 - cos(beta)) tau d tau d phi.
  std::vector<double> te, wt, gt, ph, wp, gp;
  panelsOn(kr, 0.0, 1.0, rule.rings / 7, te, wt, gt);
  const double cosBeta = std::sqrt(1.0 - k * k);
  const double rho = std::hypot(sun_B.x(), sun_B.y()), phiSun = std::atan2(sun_B.y(), sun_B.x());
  for (std::size_t i = 0; i < te.size(); ++i) {
    const double tau = te[i], cosAlpha = cosBeta + (1.0 - cosBeta) * tau * tau;
    const double alpha = std::acos(cosAlpha);
    // r sin(alpha) = R sin(theta_e); cos(theta_e) = sqrt(cos^2 alpha - cos^2 beta) / k, smooth in tau.
    const double cosEmission = tau * std::sqrt((1.0 - cosBeta) * (cosAlpha + cosBeta)) / k;
    const double emission = std::atan2(std::sin(alpha) / k, cosEmission), gamma = emission - alpha;  // gamma: the central angle
    const double radial = 2.0 * (1.0 - cosBeta) * tau;  // d Omega = radial d tau d phi
    // The ring is in day where cos(phi - phiSun) > c: n.s = sin(gamma) rho cos(phi - phiSun) - cos(gamma) s_z.
    const double reach = std::sin(gamma) * rho;
    const double c = reach > 0.0 ? std::cos(gamma) * sun_B.z() / reach : (std::cos(gamma) * sun_B.z() < 0.0 ? -2.0 : 2.0);
    const auto add = [&](double phi, double wPhi, double coarsePhi) {
      CapNode n;
      n.toElement_B = Vec3(std::sin(alpha) * std::cos(phi), std::sin(alpha) * std::sin(phi), std::cos(alpha));
      n.normal_B = Vec3(std::sin(gamma) * std::cos(phi), std::sin(gamma) * std::sin(phi), -std::cos(gamma));
      n.solidAngle_sr = radial * wt[i] * wPhi;
      n.coarseRings_sr = radial * gt[i] * wPhi;
      n.coarseAzimuths_sr = radial * wt[i] * coarsePhi;
      n.emission_rad = emission;
      n.day = n.normal_B.dot(sun_B) > 0.0;
      q.nodes.push_back(n);
    };
    if (c <= -1.0 || c >= 1.0) {  // wholly in day or in night: the periodic trapezoid rule, from the Sun's azimuth
      const double step = 2.0 * pi / rule.azimuths;
      for (int j = 0; j < rule.azimuths; ++j) add(phiSun + j * step, step, j % 2 == 0 ? 2.0 * step : 0.0);
    } else {  // the terminator crosses it at phiSun +- delta: panels on each arc, the radiance smooth on each
      const double delta = std::acos(c);
      const auto arc = [&](double a, double b) {
        const int panels = std::max(1, static_cast<int>(std::lround(rule.azimuths * (b - a) / (2.0 * pi) / 7.0)));
        panelsOn(kr, a, b, panels, ph, wp, gp);
        for (std::size_t j = 0; j < ph.size(); ++j) add(ph[j], wp[j], gp[j]);
      };
      arc(phiSun - delta, phiSun + delta);
      arc(phiSun + delta, phiSun + 2.0 * pi - delta);
    }
  }
  return q;
}

}  // namespace pixsrp
