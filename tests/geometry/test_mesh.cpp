// Triangle meshes through assimp: a cube in OBJ, STL, PLY and glTF equals the box primitive;
// scale / rotate / translate; materials_by_name.
#include <fmt/format.h>

#include "pixsrp/geometry/model_check.h"
#include "pixsrp/trace/srp_model.h"
#include "test_util.h"

namespace pixsrp::test {
namespace {

const char* kMaterials = R"(
mass: 10
materials:
  gold: {specular: 0.5, diffuse: 0.3}
  black: {specular: 0.0, diffuse: 0.05}
)";

Spacecraft meshCube(const std::string& file, const std::string& extra = "material: gold") {
  return loadTestYaml(fmt::format("{}components:\n  - mesh: {{file: meshes/{}}}\n    {}\n", kMaterials, file, extra));
}

Spacecraft boxCube() { return loadTestYaml(std::string(kMaterials) + "components:\n  - box: {center: [0, 0, 0], size: [1, 1, 1]}\n    material: gold\n"); }

TEST(Mesh, CubeInEveryFormatEqualsTheBoxPrimitive) {
  const SrpModel box(boxCube());
  const std::vector<Vec3> suns = {Vec3(1, 1, 1).normalized(), Vec3(0.2, -0.7, 0.4).normalized(), Vec3(0, 0, -1)};
  for (const char* file : {"cube.obj", "cube.stl", "cube.ply", "cube.gltf"}) {
    const Spacecraft craft = meshCube(file);
    ASSERT_EQ(std::get<TriangleMesh>(craft.components[0].shape).size(), 12u) << file;
    EXPECT_NEAR(area_m2(craft.components[0].shape), 6.0, 1e-12) << file;
    const SrpModel mesh{Spacecraft(craft)};
    for (const Vec3& sun : suns) {
      TraceSettings s;
      s.pitch_m = 4e-3;
      const SrpResult a = mesh.compute(sun, s), b = box.compute(sun, s);
      // Same triangles, same pixel array: equal to far below the pixel error.
      EXPECT_LT(relErr(a.force_N, b.force_N), 1e-6) << file;
      EXPECT_LT((a.torque_Nm - b.torque_Nm).norm(), 1e-6 * b.force_N.norm()) << file;
    }
    // A closed, consistently wound mesh raises no warning.
    EXPECT_TRUE(checkSpacecraft(craft).warnings.empty()) << file;
  }
}

TEST(Mesh, ScaleRotateTranslate) {
  // Scale 2, rotate 90 deg about Z, translate: the same as a 2 m box at the translated centre.
  const Spacecraft moved = loadTestYaml(std::string(kMaterials) +
                                        "components:\n  - mesh: {file: meshes/cube.stl, scale: 2, rotate_deg: [0, 0, 90], "
                                        "translate: [1, 2, 3]}\n    material: gold\n");
  const Spacecraft box = loadTestYaml(std::string(kMaterials) +
                                      "components:\n  - box: {center: [1, 2, 3], size: [2, 2, 2]}\n    material: gold\n");
  const Bounds3 b = moved.bounds();
  EXPECT_LT((b.lo - Vec3(0, 1, 2)).norm(), 1e-12);
  EXPECT_LT((b.hi - Vec3(2, 3, 4)).norm(), 1e-12);
  TraceSettings s;
  s.pitch_m = 5e-3;
  const Vec3 sun = Vec3(0.3, 0.5, 0.8).normalized();
  EXPECT_LT(relErr(SrpModel(Spacecraft(moved)).compute(sun, s).force_N, SrpModel(Spacecraft(box)).compute(sun, s).force_N), 1e-6);
}

TEST(Mesh, RotationsApplyAboutBodyXThenYThenZ) {
  // tri.obj: (0,0,0), (1,0,0), (0,2,0). rotate_deg [90, 90, 0] turns about body X first, then Y:
  // (1,0,0) -X-> (1,0,0) -Y-> (0,0,-1);  (0,2,0) -X-> (0,0,2) -Y-> (2,0,0).
  const Spacecraft c = loadTestYaml(std::string(kMaterials) +
                                    "units: mm\ncomponents:\n  - mesh: {file: meshes/tri.obj, scale: 1000, rotate_deg: [90, 90, 0]}\n"
                                    "    material: gold\n");
  const auto& mesh = std::get<TriangleMesh>(c.components[0].shape);
  ASSERT_EQ(mesh.vertices_m.size(), 3u);
  EXPECT_LT((mesh.vertices_m[1] - Vec3(0, 0, -1)).norm(), 1e-12);
  EXPECT_LT((mesh.vertices_m[2] - Vec3(2, 0, 0)).norm(), 1e-12);
}

TEST(Mesh, MaterialsByName) {
  const Spacecraft craft = meshCube("cube.obj", "materials_by_name: {Gold: gold, Black: black}");
  const ModelSummary s = checkSpacecraft(craft);
  EXPECT_NEAR(s.materials[0].front_m2, 2.0, 1e-12);  // the +x and -x faces
  EXPECT_NEAR(s.materials[1].front_m2, 4.0, 1e-12);
  // Lit along +x, only the Gold face takes light: a flat-plate force with gold's optics.
  TraceSettings set;
  set.pitch_m = 5e-3;
  const SrpResult r = SrpModel(Spacecraft(craft)).compute(Vec3::UnitX(), set);
  EXPECT_LT(relErr(r.force_N, flatPlateForce(1.0, Vec3::UnitX(), Vec3::UnitX(), craft.materials[0].optics)), 1e-3);
  const SrpResult r2 = SrpModel(Spacecraft(craft)).compute(Vec3::UnitZ(), set);
  EXPECT_LT(relErr(r2.force_N, flatPlateForce(1.0, Vec3::UnitZ(), Vec3::UnitZ(), craft.materials[1].optics)), 1e-3);
}

}  // namespace
}  // namespace pixsrp::test
