// The silhouette oracle (CGAL 2D Booleans) against the pixel array: a fully absorbing model feels
// exactly F = -P A_sil s, A_sil the area of the union of its faces projected along the Sun line,
// however its parts shadow one another. Random concave meshes (bumpy spheres whose radii vary
// face to face, so that bumps shadow their neighbours), a cluster of them with a plate, at three
// pitches: the traced force must approach the oracle's with the pitch, both arrays.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "pixsrp/geometry/silhouette.h"
#include "test_util.h"

namespace pixsrp::test {
namespace {

/// An octahedron subdivided `levels` times, each vertex pushed to a random radius in
/// [0.55, 1] r about `centre`: closed, outward, star-shaped and concave.
TriangleMesh bumpySphere(const Vec3& centre, double r, int levels, unsigned seed) {
  TriangleMesh m = subdividedOctahedron(levels);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> radius(0.55, 1.0);
  for (Vec3& v : m.vertices_m) v = centre + r * radius(rng) * v;
  return m;
}

void expectOracleMatches(const Spacecraft& craft, const Vec3& sun) {
  const SrpModel model(craft);
  const double area = silhouetteArea_m2(craft, sun);
  const Vec3 exact = -kP * area * sun.normalized();
  for (const bool adaptive : {true, false}) {
    std::vector<double> errors;
    for (double pitch : {8e-3, 4e-3, 2e-3}) {
      TraceSettings s;
      s.pitch_m = pitch;
      s.adaptive = adaptive;
      errors.push_back(relErr(model.compute(sun, s).force_N, exact));
    }
    const std::string line = fmt::format("{}: silhouette {:.6f} m^2, force errors at 8/4/2 mm {:.2e} {:.2e} {:.2e}",
                                         adaptive ? "adaptive" : "uniform", area, errors[0], errors[1], errors[2]);
    std::puts(line.c_str());
    SCOPED_TRACE(line);
    EXPECT_LT(errors[2], 2e-4);
    EXPECT_LT(errors[2], errors[0]);
  }
}

TEST(Silhouette, OracleMatchesTheTracedForceOnRandomConcaveMeshes) {
  const Optics black = Optics::fromSpecularDiffuse(0.0, 0.0);
  for (unsigned seed : {1u, 2u, 3u}) {
    const Spacecraft craft = craftOf({bumpySphere(Vec3::Zero(), 0.5, 3, seed)}, {black}, {{0, 0}});
    expectOracleMatches(craft, Vec3(0.3 + 0.2 * seed, -0.5, 0.8).normalized());
  }
}

TEST(Silhouette, OracleMatchesWhereMeshesShadowOneAnother) {
  const Optics black = Optics::fromSpecularDiffuse(0.0, 0.0);
  const Spacecraft craft = craftOf({bumpySphere(Vec3::Zero(), 0.4, 2, 7), bumpySphere(Vec3(0.5, 0.3, 0.6), 0.3, 2, 8),
                                    squarePlate(Vec3(0.2, 0.1, -0.7), Vec3(0.2, 0.3, 1.0), 1.2)},
                                   {black}, {{0, 0}, {0, 0}, {0, 0}});
  expectOracleMatches(craft, Vec3(0.1, 0.2, 1.0).normalized());   // the plate behind both spheres
  expectOracleMatches(craft, Vec3(-0.7, 0.4, -0.5).normalized());  // the plate in front
}

TEST(Silhouette, ExactOnSimpleShapesAndRefusesCurvedOnes) {
  const Optics black = Optics::fromSpecularDiffuse(0.0, 0.0);
  Spacecraft cube = craftOf({makeBox(Vec3::Zero(), Vec3(1.0, 2.0, 3.0))}, {black}, {{0, 0}});
  EXPECT_NEAR(silhouetteArea_m2(cube, Vec3::UnitZ()), 2.0, 1e-12);
  const Vec3 s = Vec3(1.0, 1.0, 1.0).normalized();  // |s_x| A_yz + |s_y| A_xz + |s_z| A_xy
  EXPECT_NEAR(silhouetteArea_m2(cube, s), (6.0 + 3.0 + 2.0) / std::sqrt(3.0), 1e-12);
  const Spacecraft curved = craftOf({Sphere{Vec3::Zero(), 1.0}}, {black}, {{0, 0}});
  EXPECT_THROW(silhouetteArea_m2(curved, Vec3::UnitZ()), std::invalid_argument);
}

}  // namespace
}  // namespace pixsrp::test
