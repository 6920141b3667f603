#pragma once
// Shared helpers of the test suite: small spacecraft built in code, and the closed forms.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "pixsrp/constants.h"
#include "pixsrp/geometry/spacecraft.h"
#include "pixsrp/geometry/spacecraft_loader.h"
#include "pixsrp/tables/table.h"
#include "pixsrp/trace/srp_model.h"

namespace pixsrp::test {

inline constexpr double kP = kDefaultFlux_Wpm2 / kSpeedOfLight_mps;  // radiation pressure at 1 AU [N/m^2]

inline double relErr(const Vec3& got, const Vec3& want) { return (got - want).norm() / want.norm(); }

/// A square plate of side `side_m` centred at `center`, front normal `normal`, in-plane edge
/// direction derived from `edge` (made perpendicular to the normal).
inline TriangleMesh squarePlate(const Vec3& center, const Vec3& normal, double side_m, const Vec3& edge = Vec3::UnitX()) {
  const Vec3 n = normal.normalized();
  Vec3 e1 = (edge - edge.dot(n) * n);
  if (e1.norm() < 1e-6) e1 = n.unitOrthogonal();
  e1.normalize();
  const Vec3 e2 = n.cross(e1);
  const double h = 0.5 * side_m;
  TriangleMesh m;
  m.vertices_m = {center - h * e1 - h * e2, center + h * e1 - h * e2, center + h * e1 + h * e2, center - h * e1 + h * e2};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

/// A spacecraft of the given components, materials named m0, m1, ... in order.
inline Spacecraft craftOf(std::vector<Shape> shapes, std::vector<Optics> optics, std::vector<std::pair<int, int>> sides,
                          double mass_kg = 100.0, Vec3 com = Vec3::Zero()) {
  Spacecraft c;
  c.name = "test";
  c.mass_kg = mass_kg;
  c.centerOfMass_m = com;
  for (std::size_t i = 0; i < optics.size(); ++i) c.materials.push_back({"m" + std::to_string(i), optics[i], {}, 0});
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    Component comp;
    comp.name = "c" + std::to_string(i);
    static const char* const kKinds[] = {"polygon", "disc", "cylinder", "cone", "paraboloid", "sphere"};
    static_assert(std::variant_size_v<Shape> == std::size(kKinds));
    comp.kind = kKinds[shapes[i].index()];
    comp.shape = std::move(shapes[i]);
    comp.frontMaterial = sides[i].first;
    comp.backMaterial = sides[i].second;
    c.components.push_back(std::move(comp));
  }
  return c;
}

/// docs/conventions.md / Ziebart 2004 Eqs. (5)-(6) integrated over a fully lit flat surface of area A with unit
/// normal n of the lit side: F = P A cos(theta) [(1 - rho_s) d - (2 rho_s cos(theta) + 2/3 rho_d) n].
inline Vec3 flatPlateForce(double area_m2, const Vec3& normalLit, const Vec3& sun_B, const Optics& o, double pressure = kP) {
  const Vec3 d = -sun_B;
  const double c = sun_B.dot(normalLit);
  return pressure * area_m2 * c * ((1.0 - o.specular()) * d - (2.0 * o.specular() * c + (2.0 / 3.0) * o.diffuse()) * normalLit);
}

/// Relative force error against `want` at the pitches 8, 4 and 1 mm, in that order: the larger of
/// the adaptive array's and the uniform array's, so that a test's tolerance holds for both.
inline std::vector<double> errorsByPitch(const SrpModel& model, const Vec3& sun, const Vec3& want, int bounces = kDefaultBounces) {
  std::vector<double> errors;
  for (double pitch : {8e-3, 4e-3, 1e-3}) {
    TraceSettings s;
    s.pitch_m = pitch;
    s.bounces = bounces;
    double worst = 0.0;
    for (bool adaptive : {true, false}) {
      s.adaptive = adaptive;
      worst = std::max(worst, relErr(model.compute(sun, s).force_N, want));
    }
    errors.push_back(worst);
  }
  return errors;
}

/// Prints a line of figures to the test log (`ctest -V`), for the README's accuracy table.
inline void printErrors(const std::string& label, const std::vector<double>& errors) {
  std::string line = "[ figures  ] " + label + ":";
  for (double e : errors) line += fmt::format(" {:.1e}", e);
  std::puts(line.c_str());
}

/// A unit sphere's mesh: an octahedron subdivided `levels` times (8 x 4^levels triangles), every
/// new vertex pushed out onto the sphere; closed, faces outward.
inline TriangleMesh subdividedOctahedron(int levels) {
  TriangleMesh m;
  m.vertices_m = {Vec3::UnitX(), -Vec3::UnitX(), Vec3::UnitY(), -Vec3::UnitY(), Vec3::UnitZ(), -Vec3::UnitZ()};
  m.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> mid;
    const auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
      const auto [it, added] = mid.emplace(std::minmax(a, b), static_cast<std::uint32_t>(m.vertices_m.size()));
      if (added) m.vertices_m.push_back((m.vertices_m[a] + m.vertices_m[b]).normalized());
      return it->second;
    };
    std::vector<std::array<std::uint32_t, 3>> next;
    next.reserve(4 * m.triangles.size());
    for (const auto& t : m.triangles) {
      const std::uint32_t ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
      next.push_back({t[0], ab, ca}), next.push_back({ab, t[1], bc}), next.push_back({ca, bc, t[2]}), next.push_back({ab, bc, ca});
    }
    m.triangles = std::move(next);
  }
  return m;
}

/// A cube of side 1 m whose face of outward normal `oddFace` has material 1, the rest material 0.
inline Spacecraft isothermalCube(const Vec3& center, const Vec3& oddFace) {
  TriangleMesh box = makeBox(center, Vec3::Ones());
  box.frontMaterialOfTriangle.resize(box.size());
  for (std::size_t t = 0; t < box.size(); ++t) box.frontMaterialOfTriangle[t] = frontNormal(box, t).dot(oddFace) > 0.99 ? 1 : 0;
  box.backMaterialOfTriangle = box.frontMaterialOfTriangle;
  const Optics o = Optics::fromSpecularDiffuse(0.2, 0.3);
  Spacecraft craft = craftOf({box}, {o, o}, {{0, 0}});
  craft.components[0].kind = "box";
  craft.components[0].thermal.kind = ThermalModel::Kind::Isothermal;
  return craft;
}

/// A table row of the given values.
inline SweepRow rowOf(const SweepDirection& d, const Vec3& force_N, const Vec3& accel_mps2, const Vec3& torque_Nm) {
  SweepRow r;
  r.direction = d;
  r.force_N = force_N, r.accel_mps2 = accel_mps2, r.torque_Nm = torque_Nm;
  return r;
}

inline Spacecraft loadTestYaml(const std::string& yaml, const std::string& name = "test.yaml") {
  return parseSpacecraft(yaml, name, PIXSRP_TEST_DATA);
}

}  // namespace pixsrp::test
