// `tessellate: N` turns a curved primitive into triangles on its true surface, wound with the
// primitive's front side. The tessellated area tends to the exact one and the force to the
// native force as N grows (both errors go as 1/N^2).
#include <fmt/format.h>

#include "pixsrp/trace/srp_model.h"
#include "test_util.h"

namespace pixsrp::test {
namespace {

std::vector<Shape> curvedShapes() {
  Cylinder cyl;
  cyl.base_m = Vec3(0.0, 0.0, -0.6);
  cyl.top_m = Vec3(0.2, 0.1, 0.6);
  cyl.radius_m = 0.5;
  cyl.caps = true;
  Cone cone;
  cone.base_m = Vec3(0.0, 0.0, 0.0);
  cone.apex_m = Vec3(0.0, 0.3, 0.9);
  cone.radius_m = 0.4;
  cone.cap = true;
  Paraboloid dish;
  dish.vertex_m = Vec3(0.0, 0.0, 0.0);
  dish.rimCenter_m = Vec3(0.1, 0.0, 0.4);
  dish.radius_m = 0.8;
  Sphere sphere;
  sphere.center_m = Vec3(0.1, 0.2, 0.3);
  sphere.radius_m = 0.6;
  Disc ring;
  ring.normal = Vec3(0.3, 0.2, 1.0).normalized();
  ring.radius_m = 0.6;
  ring.innerRadius_m = 0.2;
  return {cyl, cone, dish, sphere, ring};
}

TEST(Tessellation, TrianglesFaceTheFrontAndAreaConverges) {
  for (const Shape& shape : curvedShapes()) {
    std::vector<double> areaErrors;
    for (int n : {16, 32, 64}) {
      const TriangleMesh mesh = tessellate(shape, n);
      for (std::size_t t = 0; t < mesh.size(); ++t) {
        // The triangle's own normal against the front normal where the native shape is nearest.
        const Vec3 centroid = (mesh.vertex(t, 0) + mesh.vertex(t, 1) + mesh.vertex(t, 2)) / 3.0;
        const Vec3 n_tri = mesh.areaNormal(t).normalized();
        const Vec3 front = std::visit(
            [&](const auto& s) -> Vec3 {
              if constexpr (std::is_same_v<std::decay_t<decltype(s)>, TriangleMesh>) return n_tri;
              else {
                // Pick the part whose front normal agrees best: caps are flat, the side is curved.
                Vec3 best = frontNormal(s, 0, centroid);
                for (int p = 1; p < partCount(s); ++p)
                  if (frontNormal(s, p, centroid).dot(n_tri) > best.dot(n_tri)) best = frontNormal(s, p, centroid);
                return best;
              }
            },
            shape);
        ASSERT_GT(n_tri.dot(front), 0.5) << "shape " << shape.index() << " n " << n << " triangle " << t;
      }
      areaErrors.push_back(std::abs(area_m2(mesh) - area_m2(shape)) / area_m2(shape));
    }
    SCOPED_TRACE(fmt::format("shape {}: {:.2e} {:.2e} {:.2e}", shape.index(), areaErrors[0], areaErrors[1], areaErrors[2]));
    EXPECT_LT(areaErrors[2], 0.35 * areaErrors[1]);
    EXPECT_LT(areaErrors[1], 0.35 * areaErrors[0]);
  }
}

TEST(Tessellation, ForceTendsToTheNativeForce) {
  // Flat facets (smooth angle 0) and smooth surfaces (the default: normals interpolated where
  // facets meet at up to 30 deg, so N = 8's 45 deg creases stay sharp) both tend to the native
  // force as 1/N^2. What is left at N = 32 is mostly the area the inscribed polyhedron misses,
  // which no normal recovers: about 1e-2 on the sphere either way.
  const Optics o{0.7, 0.5};
  const Vec3 sun = Vec3(0.5, -0.3, 0.8).normalized();
  TraceSettings s;
  s.pitch_m = 2e-3;
  for (const double smoothAngle_deg : {0.0, kDefaultSmoothAngle_deg})
    for (const Shape& shape : curvedShapes()) {
      const Vec3 native = SrpModel(craftOf({shape}, {o}, {{0, 0}})).compute(sun, s).force_N;
      std::vector<double> gaps;
      for (int n : {8, 16, 32}) {
        Spacecraft craft = craftOf({tessellate(shape, n)}, {o}, {{0, 0}});
        craft.components[0].smoothAngle_deg = smoothAngle_deg;
        gaps.push_back(relErr(SrpModel(std::move(craft)).compute(sun, s).force_N, native));
      }
      printErrors(fmt::format("tessellated vs native, smooth angle {}, shape {}, N 8/16/32", smoothAngle_deg, shape.index()), gaps);
      SCOPED_TRACE(fmt::format("smooth {} shape {}: {:.2e} {:.2e} {:.2e}", smoothAngle_deg, shape.index(), gaps[0], gaps[1], gaps[2]));
      EXPECT_LT(gaps[1], 0.5 * gaps[0]);
      EXPECT_LT(gaps[2], 0.5 * gaps[1]);
      EXPECT_LT(gaps[2], 1.2e-2);
    }
}

TEST(Tessellation, FromTheSpacecraftFile) {
  const std::string yaml = R"(mass: 10
materials:
  m: {reflectivity: 0.5, specularity: 0.5}
components:
  - name: tank
    sphere: {center: [0, 0, 0], radius: 0.5}
    material: m
    tessellate: 48
)";
  const Spacecraft craft = loadTestYaml(yaml);
  const auto* mesh = std::get_if<TriangleMesh>(&craft.components[0].shape);
  ASSERT_NE(mesh, nullptr);
  EXPECT_EQ(craft.components[0].tessellation, 48);
  EXPECT_EQ(craft.components[0].kind, "sphere");
  EXPECT_EQ(mesh->size(), 48u * 24u * 2u - 2u * 48u);  // quads between poles, fans at them
}

}  // namespace
}  // namespace pixsrp::test
