#include "pixsrp/eval/spin_drift.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace pixsrp::eval {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kSecondsPerDay = 86400.0;

double angleBetween_deg(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)) / kDeg; }

/// dz/dday for the spin axis z on `day`: the torque across the axis over I w, per day.
Vec3 axisRate(const SpinLookup& table, const Vec3& z, double day, double perDay) {
  const Vec3 s = sunAtDay(day);
  const double c = std::clamp(z.dot(s), -1.0, 1.0), sinGamma = std::sqrt(1.0 - c * c);
  if (sinGamma < 1e-12) return Vec3::Zero();  // Sun along the axis: no sun-spin-axis plane, no torque across it
  const Vec3 xs = (s - c * z) / sinGamma, ys = z.cross(xs);  // Eq. (4)
  const Vec3 t = table.at(std::acos(c)).torque_Nm;
  return perDay * (t.x() * xs + t.y() * ys);
}

}  // namespace

Vec3 sunAtDay(double day) {
  const double lambda = kSunMeanRate_degpday * day * kDeg, eps = kEclipticObliquity_deg * kDeg;
  return {std::cos(lambda), std::sin(lambda) * std::cos(eps), std::sin(lambda) * std::sin(eps)};
}

Vec3 eclipticFromEquatorial(const Vec3& v) {
  const double eps = kEclipticObliquity_deg * kDeg, c = std::cos(eps), s = std::sin(eps);
  return {v.x(), c * v.y() + s * v.z(), -s * v.y() + c * v.z()};
}

Vec3 eclipticPole(bool north) {
  const double eps = kEclipticObliquity_deg * kDeg;
  const Vec3 z(0.0, -std::sin(eps), std::cos(eps));
  return north ? z : Vec3(-z);
}

Vec3 fromRaDec(double ra_deg, double dec_deg) {
  return {std::cos(ra_deg * kDeg) * std::cos(dec_deg * kDeg), std::sin(ra_deg * kDeg) * std::cos(dec_deg * kDeg), std::sin(dec_deg * kDeg)};
}

DriftResult integrateDrift(const SpinLookup& table, const DriftSettings& st) {
  if (!(st.inertia_kgm2 > 0.0)) throw std::invalid_argument(fmt::format("the moment of inertia must be positive, not {}", st.inertia_kgm2));
  if (!(st.spin_radps > 0.0)) throw std::invalid_argument(fmt::format("the spin rate must be positive, not {} rad/s", st.spin_radps));
  if (!(st.distance_au > 0.0)) throw std::invalid_argument(fmt::format("the Sun distance must be positive, not {} AU", st.distance_au));
  if (!(st.step_day > 0.0) || !(st.outputStep_day > 0.0)) throw std::invalid_argument("the integration and output steps must be positive");
  if (!(st.days >= 0.0)) throw std::invalid_argument(fmt::format("the number of days must not be negative, not {}", st.days));
  if (!st.axis0.allFinite() || st.axis0.norm() < 1e-12) throw std::invalid_argument("the starting spin axis must be a non-zero vector");
  const Vec3 z0 = st.axis0.normalized();
  const double perDay = kSecondsPerDay / (st.inertia_kgm2 * st.spin_radps * st.distance_au * st.distance_au);
  const double sunRate_radpday = kSunMeanRate_degpday * kDeg;

  DriftResult r;
  // Mean solar aspect angle of the fixed axis over one year of the Sun model.
  constexpr int kYearSamples = 3600;
  const double year_days = 360.0 / kSunMeanRate_degpday;
  double sum = 0.0;
  for (int k = 0; k < kYearSamples; ++k) sum += std::acos(std::clamp(z0.dot(sunAtDay(st.startDay + year_days * k / kYearSamples)), -1.0, 1.0));
  const double gammaAve = sum / kYearSamples;
  r.gammaAve_deg = gammaAve / kDeg;
  // Eq. (52) with the table's torque: dz/dt = Q sin(gamma) (s x z), Q = -T_y / (I w sin^2 gamma).
  const auto qAt = [&](double gamma) {
    const double s = std::sin(gamma);
    return s > 1e-12 ? -table.at(gamma).torque_Nm.y() * perDay / (s * s) : 0.0;  // rad/day
  };
  r.W = qAt(gammaAve) * std::sin(gammaAve) / sunRate_radpday;
  r.eq60MaxExcursion_deg = 2.0 * qAt(std::numbers::pi / 2.0) / sunRate_radpday / kDeg;
  const double eps = kEclipticObliquity_deg * kDeg, lambda0 = sunRate_radpday * st.startDay;
  const auto analytic = [&](double day) {  // Eq. (55)
    const double lambda = sunRate_radpday * day;
    const double S = std::sin(lambda) - std::sin(lambda0), C = std::cos(lambda) - std::cos(lambda0);
    return Vec3(z0 + r.W * Vec3(S, -C * std::cos(eps), -C * std::sin(eps)).cross(z0));
  };

  const auto record = [&](double day, const Vec3& z) {
    DriftPoint p;
    p.day = day;
    p.axis = z;
    p.ra_deg = std::atan2(z.y(), z.x()) / kDeg;
    if (p.ra_deg < 0.0) p.ra_deg += 360.0;
    p.dec_deg = std::asin(std::clamp(z.z(), -1.0, 1.0)) / kDeg;
    p.ecliptic = eclipticFromEquatorial(z);
    p.gamma_deg = std::acos(std::clamp(z.dot(sunAtDay(day)), -1.0, 1.0)) / kDeg;
    p.excursion_deg = angleBetween_deg(z, z0);
    p.analyticExcursion_deg = angleBetween_deg(analytic(day), z0);
    r.track.push_back(p);
  };
  const auto steps = static_cast<long>(std::ceil(st.days / st.step_day - 1e-9));
  const double h = steps > 0 ? st.days / static_cast<double>(steps) : 0.0;
  const auto every = std::max(1L, std::lround(st.outputStep_day / std::max(h, 1e-300)));
  Vec3 z = z0;
  record(st.startDay, z);
  for (long k = 0; k < steps; ++k) {
    const double d = st.startDay + h * static_cast<double>(k);
    const Vec3 k1 = axisRate(table, z, d, perDay);
    const Vec3 k2 = axisRate(table, (z + 0.5 * h * k1).normalized(), d + 0.5 * h, perDay);
    const Vec3 k3 = axisRate(table, (z + 0.5 * h * k2).normalized(), d + 0.5 * h, perDay);
    const Vec3 k4 = axisRate(table, (z + h * k3).normalized(), d + h, perDay);
    z = (z + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)).normalized();
    const double day = st.startDay + h * static_cast<double>(k + 1);
    const double excursion = angleBetween_deg(z, z0), analyticExcursion = angleBetween_deg(analytic(day), z0);
    if (excursion > r.maxExcursion_deg) r.maxExcursion_deg = excursion, r.dayOfMax = day;
    if (analyticExcursion > r.analyticMaxExcursion_deg) r.analyticMaxExcursion_deg = analyticExcursion, r.analyticDayOfMax = day;
    if ((k + 1) % every == 0 || k + 1 == steps) record(day, z);
  }
  return r;
}


void writeDriftCsv(std::ostream& out, const DriftResult& result, const std::vector<std::pair<std::string, std::string>>& metadata) {
  for (const auto& [key, value] : metadata) out << fmt::format("# {}: {}\n", key, value);
  out << "day,ra_deg,dec_deg,xi,eta,zeta,gamma_deg,excursion_deg,analytic_excursion_deg\n";
  for (const DriftPoint& p : result.track)
    out << fmt::format("{},{},{},{},{},{},{},{},{}\n", p.day, p.ra_deg, p.dec_deg, p.ecliptic.x(), p.ecliptic.y(), p.ecliptic.z(),
                       p.gamma_deg, p.excursion_deg, p.analyticExcursion_deg);
}

}  // namespace pixsrp::eval
