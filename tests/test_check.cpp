// pixsrp check: summary figures and the warnings a user needs.
#include "pixsrp/model_check.h"
#include "test_util.h"

namespace pixsrp::test {
namespace {

bool hasWarning(const ModelSummary& s, const std::string& component, const std::string& text) {
  for (const auto& w : s.warnings)
    if (w.component == component && w.message.find(text) != std::string::npos) return true;
  return false;
}

const char* kHead = "mass: 10\ncenter_of_mass: [0, 0, 0]\nmaterials:\n  a: {specular: 0.1}\n  b: {diffuse: 0.3}\n";

TEST(Check, SummaryOfTheBundledModel) {
  const ModelSummary s = checkSpacecraft(loadSpacecraft(std::string(PIXSRP_MODELS) + "/gnss_boxwing.yaml"));
  EXPECT_EQ(s.components.size(), 7u);
  EXPECT_EQ(s.triangles, 32u);
  EXPECT_NEAR(s.mass_kg, 1080.0, 1e-12);
  EXPECT_NEAR(s.components[0].area_m2, 2 * (1.9 * 1.7 + 1.7 * 2.0 + 1.9 * 2.0), 1e-12);
  EXPECT_EQ(s.components[4].kind, "cylinder");  // the L-band antenna, capped: side and two caps
  EXPECT_EQ(s.components[4].primitives, 3u);
  EXPECT_NEAR(s.components[4].area_m2, 2 * M_PI * 0.45 * 0.25 + 2 * M_PI * 0.45 * 0.45, 1e-12);
  EXPECT_EQ(s.components[5].articulation, "solar_arrays");
  EXPECT_TRUE(s.warnings.empty()) << s.warnings.front().message;  // panels back to back are contact, not overlap
}

TEST(Check, AreasPerMaterialBothSides) {
  const ModelSummary s = checkSpacecraft(loadTestYaml(std::string(kHead) +
                                                      "components:\n  - polygon: [[0, 0, 0], [2, 0, 0], [2, 1, 0], [0, 1, 0]]\n"
                                                      "    material: a\n    back_material: b\n"
                                                      "  - disc: {center: [5, 0, 0], normal: [0, 0, 1], radius: 1, inner_radius: 0.5}\n"
                                                      "    material: b\n"));
  EXPECT_NEAR(s.materials[0].front_m2, 2.0, 1e-12);
  EXPECT_NEAR(s.materials[0].back_m2, 0.0, 1e-12);
  EXPECT_NEAR(s.materials[1].front_m2, 0.75 * M_PI, 1e-12);
  EXPECT_NEAR(s.materials[1].back_m2, 2.0 + 0.75 * M_PI, 1e-12);
}

TEST(Check, OpenInconsistentAndZeroAreaMesh) {
  const ModelSummary s = checkSpacecraft(loadTestYaml(std::string(kHead) + "components:\n  - name: sheet\n    mesh: {file: meshes/bad_winding.obj}\n    material: a\n"));
  EXPECT_TRUE(hasWarning(s, "sheet", "open mesh"));
  EXPECT_TRUE(hasWarning(s, "sheet", "inconsistently wound"));
  EXPECT_TRUE(hasWarning(s, "sheet", "zero-area faces"));
}

TEST(Check, CoplanarOverlapOfComponents) {
  const ModelSummary s = checkSpacecraft(loadTestYaml(std::string(kHead) +
                                                      "components:\n"
                                                      "  - {name: p1, polygon: [[0, 0, 0], [2, 0, 0], [2, 2, 0], [0, 2, 0]], material: a}\n"
                                                      "  - {name: p2, polygon: [[1, 1, 0], [3, 1, 0], [3, 3, 0], [1, 3, 0]], material: b}\n"
                                                      "  - {name: p3, polygon: [[2, 0, 0], [4, 0, 0], [4, -2, 0], [2, -2, 0]], material: a}\n"
                                                      "  - {name: box, box: {center: [0, 0, 1.5], size: [1, 1, 1]}, material: a}\n"
                                                      "  - {name: lid, polygon: [[-0.2, -0.2, 2], [0.2, -0.2, 2], [0.2, 0.2, 2], [-0.2, 0.2, 2]], material: b}\n"));
  EXPECT_TRUE(hasWarning(s, "p1", "overlaps component 'p2'"));
  EXPECT_FALSE(hasWarning(s, "p1", "'p3'"));  // p3 faces -z and only touches p1's corner
  EXPECT_TRUE(hasWarning(s, "box", "overlaps component 'lid'"));
}

TEST(Check, CleanClosedModelHasNoWarning) {
  const ModelSummary s = checkSpacecraft(loadTestYaml(std::string(kHead) + "components:\n  - mesh: {file: meshes/cube.ply}\n    material: a\n"));
  EXPECT_TRUE(s.warnings.empty());
}

}  // namespace
}  // namespace pixsrp::test
