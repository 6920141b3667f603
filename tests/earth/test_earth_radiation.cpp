// Earth radiation pressure against closed forms (docs/earth-radiation.md).
//
// The spacecraft is at the origin, the Earth's centre at (0, 0, r), r = R + h; the cap is seen
// within the nadir angle beta, sin(beta) = R / r. A Lambertian element of radiance L seen in the
// solid angle dOmega sends parallel light of irradiance L dOmega along -u (u: from the
// spacecraft to the element, u_z = cos(alpha)).
//
// Black plate of area A facing the Earth (front normal +Z): a beam of irradiance E from u
// pushes it with (E A cos(alpha) / c) (-u); with L = M / pi over the cap,
//   F_z = -(A M / (pi c)) int_0^2pi int_0^beta cos^2(alpha) sin(alpha) d alpha d phi
//       = -(2 M A / 3 c) (1 - cos^3 beta).
// Sphere of radius r0, infrared diffuse reflectance rho_d: each beam pushes it with
// (E pi r0^2 / c)(1 + 4/9 rho_d) along its direction (the specular part adds nothing to the
// absorbed momentum, the Lambertian part 4/9 of it: Ziebart's kernel integrated over the lit
// hemisphere); by symmetry only z survives:
//   F_z = -(pi r0^2 / c)(1 + 4/9 rho_d)(M / pi) int cos(alpha) dOmega
//       = -(pi r0^2 / c)(1 + 4/9 rho_d) M sin^2(beta).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "pixsrp/earth/cap_quadrature.h"
#include "pixsrp/earth/earth_radiation.h"
#include "pixsrp/error.h"
#include "pixsrp/sun.h"
#include "test_util.h"

namespace pixsrp::test {
namespace {

constexpr double kGnssAltitude_m = 20'200e3, kLowAltitude_m = 500e3;

double capHalfAngle(double h) { return std::asin(kEarthRadius_m / (kEarthRadius_m + h)); }

/// One material black in the visible and in the infrared, or with the infrared optics given.
Spacecraft withInfrared(Spacecraft craft, double emissivity, double irSpecular = 0.0) {
  for (auto& m : craft.materials) m.infrared = {emissivity, irSpecular};
  return craft;
}

Spacecraft blackPlateFacingEarth(double side_m, double z_m = 0.0) {
  return withInfrared(craftOf({squarePlate({0, 0, z_m}, Vec3::UnitZ(), side_m)}, {Optics{}}, {{0, 0}}), 1.0);
}

TraceSettings at(double pitch_m, bool adaptive = true) {
  TraceSettings s;
  s.pitch_m = pitch_m;
  s.adaptive = adaptive;
  return s;
}

ErpGeometry geometry(double altitude_m, const Vec3& sun_B) {
  ErpGeometry g;
  g.altitude_m = altitude_m;
  g.sun_B = sun_B.normalized();
  return g;
}

TEST(CapQuadrature, IntegratesTheCapsMoments) {
  for (double h : {kLowAltitude_m, kGnssAltitude_m})
    for (const Vec3& sun : {Vec3(0, 0, -1), Vec3(1, 0, 0), Vec3(0.6, 0.3, 0.2).normalized()})
      for (int rings : {7, 14, 28}) {
        const CapQuadrature q = capQuadrature(h, kEarthRadius_m, sun, {rings, 8});
        const double beta = capHalfAngle(h), cb = std::cos(beta);
        double w = 0.0, w1 = 0.0, w2 = 0.0;
        for (const CapNode& n : q.nodes) {
          w += n.solidAngle_sr, w1 += n.solidAngle_sr * n.toElement_B.z(), w2 += n.solidAngle_sr * std::pow(n.toElement_B.z(), 2);
          EXPECT_NEAR(std::cos(n.emission_rad), n.normal_B.dot(-n.toElement_B), 1e-12);  // the element faces the spacecraft so
          // The element lies on the sphere: |r u t - C| = R along u.
          const Vec3 centre(0, 0, kEarthRadius_m + h);
          const double t = (centre + kEarthRadius_m * n.normal_B).dot(n.toElement_B);
          EXPECT_NEAR((t * n.toElement_B - centre).norm() / kEarthRadius_m, 1.0, 1e-9);
        }
        const double tol = 1e-12;
        EXPECT_NEAR(w / (2 * std::numbers::pi * (1 - cb)), 1.0, tol);
        EXPECT_NEAR(w1 / (std::numbers::pi * std::pow(std::sin(beta), 2)), 1.0, tol);
        EXPECT_NEAR(w2 / (2 * std::numbers::pi * (1 - cb * cb * cb) / 3), 1.0, tol);
      }
}

TEST(CapQuadrature, RejectsBadRules) {
  EXPECT_THROW(capQuadrature(-1.0, kEarthRadius_m, Vec3::UnitX()), std::invalid_argument);
  EXPECT_THROW(capQuadrature(500e3, kEarthRadius_m, Vec3::UnitX(), {8, 8}), std::invalid_argument);
  EXPECT_THROW(capQuadrature(500e3, kEarthRadius_m, Vec3::UnitX(), {15, 8}), std::invalid_argument);
  EXPECT_THROW(capQuadrature(500e3, kEarthRadius_m, Vec3::UnitX(), {7, 5}), std::invalid_argument);
  EXPECT_THROW(capQuadrature(500e3, kEarthRadius_m, Vec3(1, 1, 0)), std::invalid_argument);
}

TEST(InfraredResponse, IsTheTraceInInfraredOptics) {
  // The infrared response on the bundled box-wing (thermal models, two bounces of specular cells)
  // equals a trace of the same spacecraft whose materials have their infrared optics and whose
  // cells make no electricity; the sunlight's force is unchanged.
  Spacecraft craft = loadSpacecraft(std::string(PIXSRP_MODELS) + "/gnss_boxwing.yaml");
  Spacecraft inIr = craft;
  for (auto& m : inIr.materials) {
    const double eps = *m.infrared.emissivity;
    m.optics = Optics::fromSpecularDiffuse(m.infrared.specular, 1.0 - eps - m.infrared.specular);
  }
  for (auto& c : inIr.components) c.thermal.electricalEfficiency = 0.0;
  inIr.emitters.clear();
  const SrpModel model(craft), irModel(inIr);
  for (const Vec3& sun : {Vec3(0.3, 0.2, 0.9).normalized(), Vec3(0.9, -0.1, 0.4).normalized()}) {
    TraceSettings s = at(10e-3, false);
    const SrpResult plain = model.compute(sun, s);
    s.infraredResponse = true;
    const SrpResult both = model.compute(sun, s);
    const SrpResult want = irModel.compute(sun, at(10e-3, false));
    EXPECT_LT(relErr(both.force_N, plain.force_N), 1e-12);
    EXPECT_LT(relErr(both.infrared.force_N, want.force_N), 1e-12);
    EXPECT_LT(relErr(both.infrared.torque_Nm, want.torque_Nm), 1e-11);
    EXPECT_EQ(both.rays, plain.rays);  // the same rays: the cells reflect both kinds specularly
  }
}

TEST(InfraredResponse, NeedsEmissivitiesAndNoScatteredRays) {
  const SrpModel bare(craftOf({squarePlate({0, 0, 0}, Vec3::UnitZ(), 1.0)}, {Optics{}}, {{0, 0}}));
  TraceSettings s;
  s.infraredResponse = true;
  EXPECT_THROW(bare.compute(Vec3::UnitZ(), s), InputError);
  const SrpModel black(blackPlateFacingEarth(1.0));
  s.diffuseRays = 4;
  EXPECT_THROW(black.compute(Vec3::UnitZ(), s), std::invalid_argument);
}

TEST(EarthRadiation, BlackPlateInInfraredErrorShrinks) {
  const double side = 1.3, area = side * side, M = 239.0;
  const SrpModel model(blackPlateFacingEarth(side));
  const EarthModel earth = EarthModel::uniform(0.0, M);
  for (double h : {kLowAltitude_m, kGnssAltitude_m}) {
    const double cb = std::cos(capHalfAngle(h));
    const Vec3 want(0, 0, -(2 * M * area / (3 * kSpeedOfLight_mps)) * (1 - cb * cb * cb));
    std::vector<double> errors;
    for (double pitch : {40e-3, 10e-3, 2.5e-3}) {
      const ErpResult r = computeEarthRadiation(model, geometry(h, {1, 0, 0}), earth, at(pitch), {14, 16});
      errors.push_back(relErr(r.total.force_N, want));
      EXPECT_EQ(r.albedo.force_N, Vec3::Zero());
      if (pitch < 3e-3) {
        EXPECT_LT(r.estimatedError_N, 1e-4 * want.norm());  // the traces' own spread at coarse pitches
      }
    }
    printErrors(fmt::format("ERP black plate IR, h = {:.0f} km", h / 1e3), errors);
    EXPECT_LT(errors.back(), 1e-3);
    EXPECT_LE(errors[2], errors[0]);
  }
}

TEST(EarthRadiation, SphereInInfraredErrorShrinks) {
  const double r0 = 0.7, M = 239.0, eps = 0.6, irSpec = 0.15, rhoD = 1.0 - eps - irSpec;
  Spacecraft craft = craftOf({Sphere{{0, 0, 0}, r0, Facing::Outward}}, {Optics{}}, {{0, 0}});
  craft.components[0].kind = "sphere";
  const SrpModel model(withInfrared(craft, eps, irSpec));
  const EarthModel earth = EarthModel::uniform(0.0, M);
  for (double h : {kLowAltitude_m, kGnssAltitude_m}) {
    const double sb = std::sin(capHalfAngle(h));
    const Vec3 want(0, 0, -(std::numbers::pi * r0 * r0 / kSpeedOfLight_mps) * (1 + 4.0 / 9.0 * rhoD) * M * sb * sb);
    std::vector<double> errors;
    for (double pitch : {40e-3, 10e-3, 2.5e-3}) {
      const ErpResult r = computeEarthRadiation(model, geometry(h, {0.3, 0, 0.95}), earth, at(pitch), {7, 8});
      errors.push_back(relErr(r.total.force_N, want));
    }
    printErrors(fmt::format("ERP sphere IR, h = {:.0f} km", h / 1e3), errors);
    EXPECT_LT(errors.back(), 1e-3);
    EXPECT_LT(errors[2], errors[0]);
  }
}

/// The albedo force on a black plate facing the Earth with the Sun at the sub-spacecraft
/// point's zenith, by the test's own quadrature over the Earth's surface: central angle gamma
/// from the sub-point (cos zeta = cos gamma there), area R^2 sin(gamma) d gamma d phi, each
/// element a beam of irradiance L cos(theta_e) dA / d^2 from its direction. By symmetry only z.
double albedoOnNadirPlateZenithSun(double h, double area, double albedo, double E) {
  const double R = kEarthRadius_m, r = R + h, gammaMax = std::acos(R / r);
  const int n = 200000;
  double fz = 0.0;
  for (int i = 0; i < n; ++i) {
    const double gamma = (i + 0.5) * gammaMax / n;
    const Vec3 element(R * std::sin(gamma), 0.0, r - R * std::cos(gamma));  // from the spacecraft (origin)
    const Vec3 normal(std::sin(gamma), 0.0, -std::cos(gamma));
    const double d = element.norm();
    const Vec3 u = element / d;
    const double cosEmission = normal.dot(-u), L = albedo * E * std::cos(gamma) / std::numbers::pi;
    const double irradiance = L * cosEmission * R * R * std::sin(gamma) * (gammaMax / n) * 2 * std::numbers::pi / (d * d);
    fz -= irradiance * area * u.z() * u.z() / kSpeedOfLight_mps;
  }
  return fz;
}

TEST(EarthRadiation, AlbedoWithTheSunAtTheZenith) {
  const double side = 1.1, a = 0.3, E = 1361.0;
  const SrpModel model(blackPlateFacingEarth(side));
  const EarthModel earth = EarthModel::uniform(a, 0.0);
  for (double h : {kLowAltitude_m, kGnssAltitude_m}) {
    const double want = albedoOnNadirPlateZenithSun(h, side * side, a, E);
    const ErpResult r = computeEarthRadiation(model, geometry(h, {0, 0, -1}), earth, at(2.5e-3), {14, 16});
    EXPECT_NEAR(r.albedo.force_N.z() / want, 1.0, 1e-4) << h;
    EXPECT_LT(std::hypot(r.albedo.force_N.x(), r.albedo.force_N.y()), 1e-6 * std::abs(want));
    EXPECT_EQ(r.ir.force_N, Vec3::Zero());
  }
}

/// The lit area of the square plate of half-side `s` at z = 0 behind the square of half-side
/// `S` at z = `gap` (both centred on the Z axis), in light arriving from direction u: the front
/// square's shadow on the plane z = 0 is itself shifted by -gap tan(alpha) (cos phi, sin phi).
double litArea(double s, double S, double gap, const Vec3& u) {
  const double shiftX = gap * u.x() / u.z(), shiftY = gap * u.y() / u.z();
  const auto overlap = [](double a0, double a1, double b0, double b1) { return std::max(0.0, std::min(a1, b1) - std::max(a0, b0)); };
  return 4 * s * s - overlap(-s, s, -S + shiftX, S + shiftX) * overlap(-s, s, -S + shiftY, S + shiftY);
}

TEST(EarthRadiation, ShadowedCapConverges) {
  // A 0.5 m plate 0.6 m behind a 2 m plate nearer the Earth, in the Earth's infrared at 500 km:
  // it receives only the cap the front plate leaves it. Its force is that of both plates less
  // that of the front plate alone (all black: nothing reflects between them).
  const double s = 0.25, S = 1.0, gap = 0.6, M = 239.0, h = kLowAltitude_m;
  Spacecraft both = craftOf({squarePlate({0, 0, gap}, Vec3::UnitZ(), 2 * S), squarePlate({0, 0, 0}, Vec3::UnitZ(), 2 * s)},
                            {Optics{}}, {{0, 0}, {0, 0}});
  Spacecraft front = craftOf({squarePlate({0, 0, gap}, Vec3::UnitZ(), 2 * S)}, {Optics{}}, {{0, 0}});
  const SrpModel bothModel(withInfrared(both, 1.0)), frontModel(withInfrared(front, 1.0));
  const EarthModel earth = EarthModel::uniform(0.0, M);
  const ErpGeometry g = geometry(h, {1, 0, 0});
  const auto behindAt = [&](const CapRule& rule, double pitch) {
    return Vec3(computeEarthRadiation(bothModel, g, earth, at(pitch), rule).total.force_N -
                computeEarthRadiation(frontModel, g, earth, at(pitch), rule).total.force_N);
  };
  // Its lit area is only continuous in the direction (a kink where each shadow edge crosses a plate
  // edge), so the cap's rule converges slowly here: 0.5 % at the default 7 x 8, 0.2 % at 28 x 64,
  // 1.4e-5 at 56 x 128 (1 mm). A fine rule checks the physics.
  const Vec3 behind = behindAt({56, 128}, 2e-3);
  // The test's own sum over a fine grid of the cap in nadir angle and azimuth.
  const double beta = capHalfAngle(h);
  const int na = 2000, nphi = 720;
  Vec3 want = Vec3::Zero();
  for (int i = 0; i < na; ++i) {
    const double alpha = (i + 0.5) * beta / na;
    for (int j = 0; j < nphi; ++j) {
      const double phi = (j + 0.5) * 2 * std::numbers::pi / nphi;
      const Vec3 u(std::sin(alpha) * std::cos(phi), std::sin(alpha) * std::sin(phi), std::cos(alpha));
      const double dOmega = std::sin(alpha) * (beta / na) * (2 * std::numbers::pi / nphi);
      want -= (M / std::numbers::pi) * dOmega * litArea(s, S, gap, u) * u.z() / kSpeedOfLight_mps * u;
    }
  }
  const double unshadowed = (2 * M * 4 * s * s / (3 * kSpeedOfLight_mps)) * (1 - std::pow(std::cos(beta), 3));
  EXPECT_LT(want.norm(), 0.5 * unshadowed);  // the shadow matters
  EXPECT_LT(relErr(behind, want), 2e-4) << behind.transpose() << " / " << want.transpose();
  // At GNSS altitude the 14 deg cap is wholly behind the front plate.
  const ErpGeometry high = geometry(kGnssAltitude_m, {1, 0, 0});
  const Vec3 frontAlone = computeEarthRadiation(frontModel, high, earth, at(5e-3)).total.force_N;
  const Vec3 hidden = computeEarthRadiation(bothModel, high, earth, at(5e-3)).total.force_N - frontAlone;
  EXPECT_LT(hidden.norm(), 1e-5 * frontAlone.norm());  // the two traces refine the front plate alike to 1e-5
}

TEST(EarthRadiation, CapQuadratureConverges) {
  // Albedo at 500 km with the terminator across the cap, on a tilted diffuse plate: the error
  // against the finest rule falls as the rule grows, and the estimate bounds it. The response has
  // a kink where the plate is seen edge-on (its back is lit past it), so the rule converges
  // algebraically, not as for a smooth integrand: 1.8e-4 at 7 x 8 and 14 x 16, 4.5e-6 at 28 x 32.
  Spacecraft craft = withInfrared(craftOf({squarePlate({0, 0, 0}, Vec3(0.4, 0.2, 1.0).normalized(), 1.0)}, {Optics::fromSpecularDiffuse(0.0, 0.5)}, {{0, 0}}), 0.9);
  const SrpModel model(craft);
  const EarthModel earth = EarthModel::uniform(0.3, 239.0);
  const ErpGeometry g = geometry(kLowAltitude_m, {0.8, 0.3, 0.1});
  const TraceSettings s = at(1e-3);
  const Vec3 reference = computeEarthRadiation(model, g, earth, s, {56, 128}).total.force_N;
  std::vector<double> errors;
  for (const CapRule rule : {CapRule{7, 8}, CapRule{14, 16}, CapRule{28, 32}}) {
    const ErpResult r = computeEarthRadiation(model, g, earth, s, rule);
    const double error = (r.total.force_N - reference).norm();
    std::printf("[ figures  ] cap rule %d x %d: %zu directions, error %.2e, estimate %.2e (of %.3e N)\n", rule.rings, rule.azimuths, r.nodes,
                error / reference.norm(), r.estimatedError_N / reference.norm(), reference.norm());
    EXPECT_GE(r.estimatedError_N, error);
    errors.push_back(error);
  }
  EXPECT_LT(errors.back(), 0.1 * errors.front());
  EXPECT_LT(errors.back(), 2e-5 * reference.norm());
}

TEST(EarthRadiation, ResultsDoNotDependOnThreads) {
  const SrpModel model(loadSpacecraft(std::string(PIXSRP_MODELS) + "/gnss_boxwing.yaml"));
  const ErpGeometry g = geometry(kGnssAltitude_m, sunFromEps(70.0));
  const ErpResult one = computeEarthRadiation(model, g, EarthModel::uniform(), at(20e-3), {}, 1);
  const ErpResult two = computeEarthRadiation(model, g, EarthModel::uniform(), at(20e-3), {}, 2);
  EXPECT_EQ(one.total.force_N, two.total.force_N);
  EXPECT_EQ(one.total.torque_Nm, two.total.torque_Nm);
  EXPECT_EQ(one.estimatedError_N, two.estimatedError_N);
}

TEST(EarthModel, KnockeIsOrekitsSeries) {
  // At the reference epoch the seasonal terms are c1 = 0.10 and k1 = -0.07 (cos 0 = 1).
  const EarthModel k = EarthModel::knocke(0.0);
  EXPECT_NEAR(k.albedo(0.0), 0.34 - 0.29 / 2, 1e-15);
  EXPECT_NEAR(k.albedo(1.0), 0.34 + 0.10 + 0.29, 1e-15);
  EXPECT_NEAR(k.exitance_Wpm2(-1.0, 1361.0), (0.68 + 0.07 - 0.18) * 1361.0 / 4, 1e-12);
  // Half a year on, the seasonal term has turned over.
  EXPECT_NEAR(EarthModel::knocke(365.25 / 2).albedo(1.0), 0.34 - 0.10 + 0.29, 1e-12);
  EXPECT_DOUBLE_EQ(knockeDays(unixDays("1981-12-22")), 0.0);
  EXPECT_DOUBLE_EQ(knockeDays(unixDays("1982-12-22T12:00:00Z")), 365.5);
  EXPECT_THROW(unixDays("2026-02-30"), std::invalid_argument);
  EXPECT_THROW(unixDays("2026-01-01T25:00"), std::invalid_argument);
  EXPECT_THROW(unixDays("yesterday"), std::invalid_argument);
}

TEST(EarthModel, PlaceFromTheDate) {
  // At the March equinox near noon at Greenwich, the sub-solar point is near (0, 0): a spacecraft
  // above it sees the Sun behind it (eps near 180 deg), and above the north pole north is -Z_B.
  const double noon = unixDays("2026-03-20T12:00:00");
  const EarthPlace below = earthPlace(noon, 0.0, 0.0);
  EXPECT_LT(below.sun_B.z(), -0.99);
  const EarthPlace pole = earthPlace(noon, 90.0, 0.0);
  EXPECT_NEAR(pole.north_B.z(), -1.0, 1e-12);
  EXPECT_NEAR(pole.sun_B.y(), 0.0, 1e-12);  // yaw steering: the Sun in X-Z, x >= 0
  EXPECT_GE(pole.sun_B.x(), 0.0);
  const EarthPlace mid = earthPlace(noon, 40.0, 100.0);
  EXPECT_NEAR(mid.north_B.dot(Vec3(0, 0, -1)), std::sin(40.0 * std::numbers::pi / 180), 1e-12);
  // Another Sun azimuth about Z_B turns north with it; another nadir angle is refused.
  const Vec3 turned(mid.sun_B.x() * std::cos(0.5), mid.sun_B.x() * std::sin(0.5), mid.sun_B.z());
  const Vec3 north = northForSun(mid, turned);
  EXPECT_NEAR(north.dot(turned), mid.north_B.dot(mid.sun_B), 1e-12);
  EXPECT_THROW(northForSun(mid, Vec3(0, 0, 1)), std::invalid_argument);
}

/// The force on a black plate of area `area` facing the Earth, by a sum over the Earth's surface
/// (central angle gamma from the sub-point, azimuth phi; area R^2 sin(gamma) d gamma d phi) of
/// beams of irradiance L cos(theta_e) dA / d^2, L = radiance(element normal).
template <class Radiance>
Vec3 onNadirPlate(double h, double area, Radiance radiance) {
  const double R = kEarthRadius_m, r = R + h, gammaMax = std::acos(R / r);
  const int n = 4000, m = 720;
  Vec3 f = Vec3::Zero();
  for (int i = 0; i < n; ++i) {
    const double gamma = (i + 0.5) * gammaMax / n;
    for (int j = 0; j < m; ++j) {
      const double phi = (j + 0.5) * 2 * std::numbers::pi / m;
      const Vec3 normal(std::sin(gamma) * std::cos(phi), std::sin(gamma) * std::sin(phi), -std::cos(gamma));
      const Vec3 element = Vec3(0, 0, r) + R * normal;
      const double d = element.norm();
      const Vec3 u = element / d;
      const double dA = R * R * std::sin(gamma) * (gammaMax / n) * (2 * std::numbers::pi / m);
      f -= radiance(normal) * normal.dot(-u) * dA / (d * d) * area * u.z() / kSpeedOfLight_mps * u;
    }
  }
  return f;
}

TEST(EarthRadiation, KnockeAgainstASumOverTheEarth) {
  // The Knocke Earth on a black plate facing it at GNSS altitude (its cap reaches 76 deg of
  // central angle: latitudes from -76 to 76 deg about an equatorial sub-point), the Sun
  // 30 deg from the zenith: albedo and infrared each against the test's own sum. The terminator
  // crosses the cap; the default 7 x 8 rule leaves 9e-4 of the albedo there, 14 x 16 under 2e-4.
  const double side = 1.0, E = 1361.0, h = kGnssAltitude_m;
  const SrpModel model(blackPlateFacingEarth(side));
  ErpGeometry g = geometry(h, Vec3(0.5, 0, -std::sqrt(0.75)));
  g.north_B = Vec3(0, 1, 0);
  const EarthModel knocke = EarthModel::knocke(knockeDays(unixDays("2026-06-21")));
  const ErpResult k = computeEarthRadiation(model, g, knocke, at(5e-3), {14, 16});
  const Vec3 albedo = onNadirPlate(h, side * side, [&](const Vec3& n) {
    const double c = n.dot(g.sun_B);
    return c > 0.0 ? knocke.albedo(n.dot(g.north_B)) * E * c / std::numbers::pi : 0.0;
  });
  const Vec3 ir = onNadirPlate(h, side * side, [&](const Vec3& n) { return knocke.exitance_Wpm2(n.dot(g.north_B), E) / std::numbers::pi; });
  EXPECT_LT(relErr(k.albedo.force_N, albedo), 2e-4) << k.albedo.force_N.transpose() << " / " << albedo.transpose();
  EXPECT_LT(relErr(k.ir.force_N, ir), 2e-4) << k.ir.force_N.transpose() << " / " << ir.transpose();
  // Not the uniform Earth: the latitudes and the season matter.
  const ErpResult u = computeEarthRadiation(model, g, EarthModel::uniform(0.3, 239.0), at(5e-3));
  EXPECT_GT(relErr(k.total.force_N, u.total.force_N), 0.01);
  // Without the north pole the Knocke Earth has no latitudes.
  EXPECT_THROW(computeEarthRadiation(model, geometry(h, {0, 0, -1}), knocke, at(10e-3)), std::invalid_argument);
}

}  // namespace
}  // namespace pixsrp::test
