// Bad spacecraft files: each gives one InputError naming the file and the line of the culprit.
#include <gtest/gtest.h>

#include <fstream>

#include "pixsrp/error.h"
#include "pixsrp/geometry/spacecraft_loader.h"

namespace pixsrp {
namespace {

struct BadCase {
  const char* what;
  const char* yaml;
  int line;             // expected line, 0 = none
  const char* message;  // expected part of the message
};

// Line 1 is the first line of each document.
const char* kGood = "mass: 10\nmaterials:\n  m: {specular: 0.1, diffuse: 0.2}\n";

const BadCase kCases[] = {
    {"YAML syntax", "mass: 10\nmaterials: {m: [1, 2\ncomponents: []\n", 3, "YAML syntax"},
    {"unknown top key", "mass: 10\nmaterial: {}\n", 2, "unknown key 'material'"},
    {"unknown component key", "mass: 10\nmaterials:\n  m: {specular: 0.1}\ncomponents:\n  - box: {center: [0, 0, 0], size: [1, 1, 1]}\n    material: m\n    colour: red\n", 7, "unknown key 'colour'"},
    {"wrong type", "mass: heavy\nmaterials:\n  m: {specular: 0.1}\ncomponents: []\n", 1, "mass [kg] must be a number"},
    {"vector length", "mass: 10\nmaterials:\n  m: {specular: 0.1}\ncomponents:\n  - box: {center: [0, 0], size: [1, 1, 1]}\n    material: m\n", 5, "list of 3 numbers"},
    {"undefined material", "mass: 10\nmaterials:\n  m: {specular: 0.1}\ncomponents:\n  - box: {center: [0, 0, 0], size: [1, 1, 1]}\n    material: gold\n", 6, "'gold' is not defined"},
    {"optics out of range", "mass: 10\nmaterials:\n  m: {specular: 1.2, diffuse: 0}\n", 3, "must lie in [0, 1]"},
    {"optics sum over one", "mass: 10\nmaterials:\n  m: {specular: 0.7, diffuse: 0.5}\n", 3, "exceeds 1"},
    {"mixed notations", "mass: 10\nmaterials:\n  m: {specular: 0.2, reflectivity: 0.5}\n", 3, "mixes the two notations"},
    {"degenerate polygon", "mass: 10\nmaterials:\n  m: {specular: 0.1}\ncomponents:\n  - polygon: [[0, 0, 0], [1, 0, 0], [2, 0, 0]]\n    material: m\n", 5, "zero area"},
    {"non-planar polygon", "mass: 10\nmaterials:\n  m: {specular: 0.1}\ncomponents:\n  - polygon: [[0, 0, 0], [1, 0, 0], [1, 1, 0.2], [0, 1, 0]]\n    material: m\n", 5, "non-planar"},
    {"self-intersecting polygon", "mass: 10\nmaterials:\n  m: {specular: 0.1}\ncomponents:\n  - polygon: [[0, 0, 0], [3, 1, 0], [3, 0, 0], [0, 2, 0]]\n    material: m\n", 5, "self-intersecting"},
    {"zero mass", "mass: 0\nmaterials:\n  m: {specular: 0.1}\n", 1, "must be positive"},
    {"negative mass", "mass: -5\nmaterials:\n  m: {specular: 0.1}\n", 1, "must be positive"},
    {"missing mass", "materials:\n  m: {specular: 0.1}\ncomponents: []\n", 1, "needs 'mass'"},
    {"NaN", "mass: 10\nmaterials:\n  m: {specular: 0.1}\ncomponents:\n  - box: {center: [0, .nan, 0], size: [1, 1, 1]}\n    material: m\n", 5, "must be finite"},
    {"infinity", "mass: 10\nmaterials:\n  m: {specular: 0.1}\ncomponents:\n  - disc: {center: [0, 0, 0], normal: [0, 0, 1], radius: .inf}\n    material: m\n", 5, "must be finite"},
    // Thermal models and emitters (docs/thermal.md).
    {"emissivity out of range", "mass: 10\nmaterials:\n  m: {specular: 0.1, emissivity: 1.5}\n", 3, "emissivity must lie in [0, 1]"},
    {"emissivity + ir_specular over one", "mass: 10\nmaterials:\n  m: {specular: 0.1, emissivity: 0.8, ir_specular: 0.3}\n", 3, "exceeds 1"},
    {"unknown thermal model", "mass: 10\nmaterials:\n  m: {specular: 0.1}\ncomponents:\n  - box: {center: [0, 0, 0], size: [1, 1, 1]}\n    material: m\n    thermal: warm\n", 7, "thermal must be none, insulated"},
    {"two_sided without emissivity", "mass: 10\nmaterials:\n  m: {specular: 0.1}\ncomponents:\n  - polygon: [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]\n    material: m\n    thermal: {two_sided: {electrical_efficiency: 0.1}}\n", 7, "material 'm' (line 3) needs 'emissivity'"},
    {"isothermal without emissivity", "mass: 10\nmaterials:\n  m: {specular: 0.1}\ncomponents:\n  - box: {center: [0, 0, 0], size: [1, 1, 1]}\n    material: m\n    thermal: isothermal\n", 7, "needs 'emissivity'"},
    {"efficiency over absorptance", "mass: 10\nmaterials:\n  m: {specular: 0.5, diffuse: 0.4, emissivity: 0.8}\ncomponents:\n  - polygon: [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]\n    material: m\n    thermal: {two_sided: {electrical_efficiency: 0.2}}\n", 7, "exceeds the absorptance"},
    {"emitter needs a kind", "mass: 10\nmaterials:\n  m: {specular: 0.1}\ncomponents:\n  - box: {center: [0, 0, 0], size: [1, 1, 1]}\n    material: m\nemitters:\n  - {name: a, power_W: 10}\n", 8, "exactly one of 'direction'"},
    {"emitter negative power", "mass: 10\nmaterials:\n  m: {specular: 0.1}\ncomponents:\n  - box: {center: [0, 0, 0], size: [1, 1, 1]}\n    material: m\nemitters:\n  - {name: a, power_W: -1, direction: [0, 0, 1]}\n", 8, "must not be negative"},
    {"emitter zero direction", "mass: 10\nmaterials:\n  m: {specular: 0.1}\ncomponents:\n  - box: {center: [0, 0, 0], size: [1, 1, 1]}\n    material: m\nemitters:\n  - {name: a, power_W: 5, direction: [0, 0, 0]}\n", 8, "must not be the zero vector"},
    {"radiator of no component", "mass: 10\nmaterials:\n  m: {specular: 0.1}\ncomponents:\n  - box: {center: [0, 0, 0], size: [1, 1, 1]}\n    material: m\nemitters:\n  - {name: a, power_W: 5, component: radiator}\n", 8, "no component is named 'radiator'"},
    {"beam of no articulation", "mass: 10\nmaterials:\n  m: {specular: 0.1}\ncomponents:\n  - box: {center: [0, 0, 0], size: [1, 1, 1]}\n    material: m\nemitters:\n  - {name: a, power_W: 5, direction: [1, 0, 0], articulation: arrays}\n", 8, "no articulation is named 'arrays'"},
    {"non-planar mesh face", "mass: 10\nmaterials:\n  m: {specular: 0.1}\ncomponents:\n  - mesh: {file: meshes/warped_quad.obj}\n    material: m\n", 5, "1 non-planar polygon face"},
    {"mesh assimp cannot read", "mass: 10\nmaterials:\n  m: {specular: 0.1}\ncomponents:\n  - mesh: {file: meshes/garbage.stl}\n    material: m\n", 5, "assimp cannot read it"},
    {"empty mesh", "mass: 10\nmaterials:\n  m: {specular: 0.1}\ncomponents:\n  - mesh: {file: meshes/empty.obj}\n    material: m\n", 5, "no triangles"},
    {"missing mesh file", "mass: 10\nmaterials:\n  m: {specular: 0.1}\ncomponents:\n  - mesh: {file: meshes/nowhere.obj}\n    material: m\n", 5, "not found"},
    {"zero box size", "mass: 10\nmaterials:\n  m: {specular: 0.1}\ncomponents:\n  - box: {center: [0, 0, 0], size: [1, 0, 1]}\n    material: m\n", 5, "positive along every axis"},
    {"ring inner radius", "mass: 10\nmaterials:\n  m: {specular: 0.1}\ncomponents:\n  - disc: {center: [0, 0, 0], normal: [0, 0, 1], radius: 1, inner_radius: 2}\n    material: m\n", 5, "inner_radius"},
    {"zero normal", "mass: 10\nmaterials:\n  m: {specular: 0.1}\ncomponents:\n  - disc: {center: [0, 0, 0], normal: [0, 0, 0], radius: 1}\n    material: m\n", 5, "zero vector"},
    {"units", "units: inches\nmass: 10\n", 1, "units must be"},
    {"two shapes", "mass: 10\nmaterials:\n  m: {specular: 0.1}\ncomponents:\n  - box: {center: [0, 0, 0], size: [1, 1, 1]}\n    disc: {center: [0, 0, 0], normal: [0, 0, 1], radius: 1}\n    material: m\n", 6, "two shapes"},
    {"no shape", "mass: 10\nmaterials:\n  m: {specular: 0.1}\ncomponents:\n  - material: m\n", 5, "needs a shape"},
    {"duplicate name", "mass: 10\nmaterials:\n  m: {specular: 0.1}\ncomponents:\n  - {name: a, box: {center: [0, 0, 0], size: [1, 1, 1]}, material: m}\n  - {name: a, box: {center: [3, 0, 0], size: [1, 1, 1]}, material: m}\n", 6, "two components are named 'a'"},
    {"articulation of unknown component", "mass: 10\nmaterials:\n  m: {specular: 0.1}\ncomponents:\n  - {name: a, box: {center: [0, 0, 0], size: [1, 1, 1]}, material: m}\narticulations:\n  - {components: [b], axis: [0, 1, 0], normal: [1, 0, 0], mode: sun_tracking}\n", 7, "no component is named 'b'"},
    {"articulation mode", "mass: 10\nmaterials:\n  m: {specular: 0.1}\ncomponents:\n  - {name: a, box: {center: [0, 0, 0], size: [1, 1, 1]}, material: m}\narticulations:\n  - {components: [a], axis: [0, 1, 0], normal: [1, 0, 0], mode: spinning}\n", 7, "mode must be"},
    {"normal along axis", "mass: 10\nmaterials:\n  m: {specular: 0.1}\ncomponents:\n  - {name: a, box: {center: [0, 0, 0], size: [1, 1, 1]}, material: m}\narticulations:\n  - {components: [a], axis: [0, 1, 0], normal: [0, 2, 0], mode: sun_tracking}\n", 7, "parallel to the axis"},
    {"cylinder without height", "mass: 10\nmaterials:\n  m: {specular: 0.1}\ncomponents:\n  - cylinder: {base: [0, 0, 1], top: [0, 0, 1], radius: 1}\n    material: m\n", 5, "no height"},
    {"cone radius", "mass: 10\nmaterials:\n  m: {specular: 0.1}\ncomponents:\n  - cone: {base: [0, 0, 0], apex: [0, 0, 1], radius: -1}\n    material: m\n", 5, "radius must be positive"},
    {"paraboloid depth", "mass: 10\nmaterials:\n  m: {specular: 0.1}\ncomponents:\n  - paraboloid: {rim_center: [0, 0, 0], vertex: [0, 0, 0], radius: 1}\n    material: m\n", 5, "no depth"},
    {"sphere radius missing", "mass: 10\nmaterials:\n  m: {specular: 0.1}\ncomponents:\n  - sphere: {center: [0, 0, 0]}\n    material: m\n", 5, "needs 'radius'"},
    {"facing", "mass: 10\nmaterials:\n  m: {specular: 0.1}\ncomponents:\n  - sphere: {center: [0, 0, 0], radius: 1, facing: up}\n    material: m\n", 5, "facing must be"},
    {"caps not boolean", "mass: 10\nmaterials:\n  m: {specular: 0.1}\ncomponents:\n  - cylinder: {base: [0, 0, 0], top: [0, 0, 1], radius: 1, caps: 2}\n    material: m\n", 5, "true or false"},
    {"unknown cone key", "mass: 10\nmaterials:\n  m: {specular: 0.1}\ncomponents:\n  - cone: {base: [0, 0, 0], apex: [0, 0, 1], radius: 1, caps: true}\n    material: m\n", 5, "unknown key 'caps'"},
    {"tessellate a box", "mass: 10\nmaterials:\n  m: {specular: 0.1}\ncomponents:\n  - box: {center: [0, 0, 0], size: [1, 1, 1]}\n    material: m\n    tessellate: 16\n", 7, "tessellate is for curved"},
    {"tessellate too coarse", "mass: 10\nmaterials:\n  m: {specular: 0.1}\ncomponents:\n  - sphere: {center: [0, 0, 0], radius: 1}\n    material: m\n    tessellate: 2\n", 7, "whole number of segments"},
    {"smooth angle on a box", "mass: 10\nmaterials:\n  m: {specular: 0.1}\ncomponents:\n  - box: {center: [0, 0, 0], size: [1, 1, 1]}\n    material: m\n    smooth_angle_deg: 20\n", 7, "smooth_angle_deg is for meshes"},
    {"smooth angle of 90", "mass: 10\nmaterials:\n  m: {specular: 0.1}\ncomponents:\n  - sphere: {center: [0, 0, 0], radius: 1}\n    material: m\n    tessellate: 16\n    smooth_angle_deg: 90\n", 8, "less than 90"},
    {"smooth angle not a number", "mass: 10\nmaterials:\n  m: {specular: 0.1}\ncomponents:\n  - sphere: {center: [0, 0, 0], radius: 1}\n    material: m\n    tessellate: 16\n    smooth_angle_deg: sharp\n", 8, "smooth_angle_deg"},
    {"tessellate fractional", "mass: 10\nmaterials:\n  m: {specular: 0.1}\ncomponents:\n  - sphere: {center: [0, 0, 0], radius: 1}\n    material: m\n    tessellate: 12.5\n", 7, "whole number of segments"},
    {"empty file", "", 1, "empty"},
};

TEST(InputErrors, EachNamesFileAndLine) {
  for (const BadCase& c : kCases) {
    try {
      parseSpacecraft(c.yaml, "bad.yaml", PIXSRP_TEST_DATA);
      ADD_FAILURE() << c.what << ": accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "bad.yaml") << c.what;
      EXPECT_EQ(e.line(), c.line) << c.what << ": " << e.what();
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << c.what << ": " << e.what();
      const std::string expectedStart = "bad.yaml:" + std::to_string(c.line) + ": error: ";
      EXPECT_EQ(std::string(e.what()).rfind(expectedStart, 0), 0u) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "one line: " << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << c.what << ": not an InputError: " << e.what();
    }
  }
}

TEST(InputErrors, MissingFile) {
  try {
    loadSpacecraft("/nonexistent/craft.yaml");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/craft.yaml: error: cannot open the spacecraft file");
  }
}

TEST(InputErrors, GoodPrefixParses) {
  EXPECT_NO_THROW(parseSpacecraft(std::string(kGood) + "components:\n  - box: {center: [0, 0, 0], size: [1, 1, 1]}\n    material: m\n",
                                  "good.yaml", PIXSRP_TEST_DATA));
}

}  // namespace
}  // namespace pixsrp
