// A cube (box primitive) against closed forms, lit along a face normal and along its body diagonal.
//
// Closed form. A convex body has no secondary hits, so the force is the sum over the lit faces of
// the flat-plate force F_i = P A cos(theta_i) [(1 - rho_s) d - (2 rho_s cos(theta_i) + 2/3 rho_d) n_i],
// d = -s, for a cube of edge a (face area A = a^2):
//  - along a face normal (s = n_1): one face, cos = 1:
//        F = P a^2 (1 + rho_s + 2/3 rho_d) d
//  - along the body diagonal s = (1, 1, 1)/sqrt 3: three faces, cos = 1/sqrt 3 each, and
//    n_1 + n_2 + n_3 = (1, 1, 1) = sqrt 3 s = -sqrt 3 d, so
//        F = P a^2 (1/sqrt 3) [3 (1 - rho_s) + sqrt 3 (2 rho_s / sqrt 3 + 2/3 rho_d)] d
//          = P a^2 [sqrt 3 (1 - rho_s) + (2/sqrt 3) rho_s + (2/3) rho_d] d.
// In both cases the force lies along d (no lateral part) and passes through the centre, so the
// torque about the centre is zero; the intercepted area is a^2 and sqrt 3 a^2.
#include <fmt/format.h>

#include "pixsrp/trace/srp_model.h"
#include "test_util.h"

namespace pixsrp::test {
namespace {

const double kEdge = 1.0;

Vec3 cubeFaceForce(const Optics& o, const Vec3& sun) {
  return kP * kEdge * kEdge * (1.0 + o.specular() + (2.0 / 3.0) * o.diffuse()) * (-sun);
}

Vec3 cubeDiagonalForce(const Optics& o, const Vec3& sun) {
  const double r3 = std::sqrt(3.0);
  return kP * kEdge * kEdge * (r3 * (1.0 - o.specular()) + (2.0 / r3) * o.specular() + (2.0 / 3.0) * o.diffuse()) * (-sun);
}

struct CubeResult {
  double forceError, lateral, torque, areaError;
};

CubeResult runCube(const Optics& o, const Vec3& sun, double pitch_m, const Vec3& want, double wantArea) {
  Spacecraft craft = craftOf({makeBox(Vec3(0.3, -0.1, 0.2), Vec3::Constant(kEdge))}, {o}, {{0, 0}}, 100.0, Vec3(0.3, -0.1, 0.2));
  const SrpModel model(std::move(craft));
  TraceSettings s;
  s.pitch_m = pitch_m;
  const SrpResult r = model.compute(sun, s);
  const Vec3 lateral = r.force_N - r.force_N.dot(sun) * sun;
  return {relErr(r.force_N, want), lateral.norm() / want.norm(), r.torque_Nm.norm() / (want.norm() * kEdge),
          std::abs(r.interceptedArea_m2 - wantArea) / wantArea};
}

const std::vector<Optics> kOptics = {{0.0, 0.0}, {1.0, 1.0}, {0.6, 0.0}, {0.5, 0.4}};

TEST(Cube, LitAlongFaceNormal) {
  const Vec3 sun = Vec3::UnitX();
  for (const Optics& o : kOptics) {
    const CubeResult coarse = runCube(o, sun, 4e-3, cubeFaceForce(o, sun), kEdge * kEdge);
    const CubeResult fine = runCube(o, sun, 1e-3, cubeFaceForce(o, sun), kEdge * kEdge);
    SCOPED_TRACE(fmt::format("nu {} mu {}: force errors {:.2e} {:.2e}", o.reflectivity, o.specularity, coarse.forceError,
                             fine.forceError));
    EXPECT_LT(fine.forceError, 0.5 * coarse.forceError);
    EXPECT_LT(fine.forceError, 1e-4);
    EXPECT_LT(fine.areaError, 1e-4);
    EXPECT_LT(fine.lateral, 1e-12);  // the side faces are edge-on: nothing but the lit face
    EXPECT_LT(fine.torque, 1e-3);
  }
}

TEST(Cube, LitAlongBodyDiagonal) {
  const Vec3 sun = Vec3(1, 1, 1).normalized();
  for (const Optics& o : kOptics) {
    const Vec3 want = cubeDiagonalForce(o, sun);
    const CubeResult coarse = runCube(o, sun, 8e-3, want, std::sqrt(3.0));
    const CubeResult mid = runCube(o, sun, 2e-3, want, std::sqrt(3.0));
    const CubeResult fine = runCube(o, sun, 1e-3, want, std::sqrt(3.0));
    SCOPED_TRACE(fmt::format("nu {} mu {}: force errors {:.2e} {:.2e} {:.2e}", o.reflectivity, o.specularity,
                             coarse.forceError, mid.forceError, fine.forceError));
    EXPECT_LT(fine.forceError, 0.5 * coarse.forceError);
    EXPECT_LT(fine.forceError, 1e-3);
    EXPECT_LT(fine.areaError, 1e-3);
    // Symmetry: no lateral force, no torque about the centre, to within the pixel error.
    EXPECT_LT(fine.lateral, 1e-3);
    EXPECT_LT(fine.torque, 1e-3);
    EXPECT_LT(fine.torque, coarse.torque + 1e-12);
  }
}

}  // namespace
}  // namespace pixsrp::test
