// pixsrp check: summary figures and the warnings a user needs.
#include "pixsrp/error.h"
#include "pixsrp/geometry/model_check.h"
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
  EXPECT_TRUE(hasWarning(s, "sheet", "degenerate faces"));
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

bool hasError(const ModelSummary& s, const std::string& component, const std::string& text) {
  for (const auto& w : s.warnings)
    if (w.severity == ModelWarning::Severity::Error && w.component == component && w.message.find(text) != std::string::npos) return true;
  return false;
}

std::string meshComponent(const std::string& name, const std::string& file) {
  return "  - name: " + name + "\n    mesh: {file: meshes/" + file + "}\n    material: a\n";
}

// Each check of Polygon_mesh_processing, tripped by one model and passed by another.
TEST(Check, InwardClosedMeshIsAnErrorAndRefusedBeforeTracing) {
  const Spacecraft inward = loadTestYaml(std::string(kHead) + "components:\n" + meshComponent("shell", "cube_inward.obj"));
  const ModelSummary s = checkSpacecraft(inward);
  EXPECT_TRUE(hasError(s, "shell", "oriented inward"));
  EXPECT_EQ(errorCount(s), 1u);
  EXPECT_FALSE(hasWarning(s, "shell", "open mesh"));  // closed, and consistently wound
  try {
    requireTraceable(inward);
    FAIL() << "an inward mesh was accepted for tracing";
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("component 'shell': closed mesh oriented inward"), std::string::npos) << e.what();
    EXPECT_EQ(e.line(), 7);  // the component's line in the file
  }
  const Spacecraft outward = loadTestYaml(std::string(kHead) + "components:\n" + meshComponent("shell", "cube.obj"));
  EXPECT_EQ(errorCount(checkSpacecraft(outward)), 0u);
  EXPECT_NO_THROW(requireTraceable(outward));
}

TEST(Check, SelfIntersectingMesh) {
  const ModelSummary bad = checkSpacecraft(loadTestYaml(std::string(kHead) + "components:\n" + meshComponent("cross", "self_crossing.obj")));
  EXPECT_TRUE(hasWarning(bad, "cross", "self-intersecting mesh"));
  CheckOptions fast;
  fast.thorough = false;
  EXPECT_FALSE(hasWarning(checkSpacecraft(loadTestYaml(std::string(kHead) + "components:\n" + meshComponent("cross", "self_crossing.obj")), fast),
                          "cross", "self-intersecting"));
  const ModelSummary good = checkSpacecraft(loadTestYaml(std::string(kHead) + "components:\n" + meshComponent("cube", "cube.ply")));
  EXPECT_FALSE(hasWarning(good, "cube", "self-intersecting"));
}

TEST(Check, DuplicatedFaces) {
  const ModelSummary bad = checkSpacecraft(loadTestYaml(std::string(kHead) + "components:\n" + meshComponent("sheet", "duplicate_face.obj")));
  EXPECT_TRUE(hasWarning(bad, "sheet", "1 duplicated faces"));
  EXPECT_FALSE(hasWarning(bad, "sheet", "degenerate"));
  const ModelSummary good = checkSpacecraft(loadTestYaml(std::string(kHead) + "components:\n" + meshComponent("cube", "cube.stl")));
  EXPECT_TRUE(good.warnings.empty()) << good.warnings.front().message;  // an STL's unshared corners are welded first
}

TEST(Check, ComponentsWhoseFacesCross) {
  const ModelSummary bad = checkSpacecraft(loadTestYaml(std::string(kHead) +
                                                        "components:\n"
                                                        "  - {name: bus, box: {center: [0, 0, 0], size: [2, 2, 2]}, material: a}\n"
                                                        "  - {name: boom, box: {center: [1.2, 0, 0], size: [1, 0.2, 0.2]}, material: b}\n"));
  EXPECT_TRUE(hasWarning(bad, "bus", "intersects component 'boom'"));
  // Resting on a face, or touching along an edge, is contact.
  const ModelSummary good = checkSpacecraft(loadTestYaml(std::string(kHead) +
                                                         "components:\n"
                                                         "  - {name: bus, box: {center: [0, 0, 0], size: [2, 2, 2]}, material: a}\n"
                                                         "  - {name: panel, box: {center: [0, 0, 1.05], size: [1, 1, 0.1]}, material: b}\n"
                                                         "  - {name: fin, polygon: [[1, -1, 1], [2, -1, 1], [2, 1, 1], [1, 1, 1]], material: b}\n"));
  EXPECT_TRUE(good.warnings.empty()) << good.warnings.front().message;
}

TEST(Check, StrictMakesEveryWarningAnError) {
  const Spacecraft open = loadTestYaml(std::string(kHead) + "components:\n" + meshComponent("sheet", "bad_winding.obj"));
  EXPECT_EQ(errorCount(checkSpacecraft(open)), 0u);
  EXPECT_NO_THROW(requireTraceable(open));
  CheckOptions strict;
  strict.strict = true;
  const ModelSummary s = checkSpacecraft(open, strict);
  EXPECT_EQ(errorCount(s), s.warnings.size());
  EXPECT_THROW(requireTraceable(open, true), InputError);
}

TEST(Check, CleanClosedModelHasNoWarning) {
  const ModelSummary s = checkSpacecraft(loadTestYaml(std::string(kHead) + "components:\n  - mesh: {file: meshes/cube.ply}\n    material: a\n"));
  EXPECT_TRUE(s.warnings.empty());
}

}  // namespace
}  // namespace pixsrp::test
