#include "pixsrp/geometry/spacecraft_loader.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

#include "pixsrp/error.h"
#include "pixsrp/geometry/mesh_import.h"
#include "pixsrp/geometry/polygon.h"

namespace pixsrp {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr int kMinSegments = 3;
constexpr int kMaxSegments = 4096;  // a sphere at 4096 is 17 million triangles

/// Reads one spacecraft document; every accessor checks the type and reports the line.
class Reader {
 public:
  Reader(std::string file, std::string baseDir) : file_(std::move(file)), baseDir_(std::move(baseDir)) {}

  Spacecraft read(const YAML::Node& root);

 private:
  [[noreturn]] void fail(const YAML::Node& at, const std::string& message) const {
    throw InputError(file_, at.IsDefined() ? at.Mark().line + 1 : 0, message);
  }
  [[noreturn]] void fail(int line, const std::string& message) const { throw InputError(file_, line, message); }

  void expectMap(const YAML::Node& node, const std::string& what) const {
    if (!node.IsMap()) fail(node, fmt::format("{} must be a mapping of keys to values", what));
  }
  void allowKeys(const YAML::Node& node, std::initializer_list<const char*> allowed, const std::string& what) const {
    expectMap(node, what);
    for (const auto& kv : node) {
      const auto key = kv.first.as<std::string>();
      bool known = false;
      for (const char* a : allowed) known = known || key == a;
      if (!known) {
        std::string list;
        for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        fail(kv.first, fmt::format("unknown key '{}' in {} (expected one of: {})", key, what, list));
      }
    }
  }
  YAML::Node required(const YAML::Node& parent, const char* key, const std::string& what) const {
    const YAML::Node node = parent[key];
    if (!node.IsDefined()) fail(parent, fmt::format("{} needs '{}'", what, key));
    return node;
  }
  double number(const YAML::Node& node, const std::string& what) const {
    if (!node.IsScalar()) fail(node, fmt::format("{} must be a number", what));
    double value = 0.0;
    try {
      value = node.as<double>();
    } catch (const YAML::Exception&) {
      fail(node, fmt::format("{} must be a number, not '{}'", what, node.Scalar()));
    }
    if (!std::isfinite(value)) fail(node, fmt::format("{} must be finite, not '{}'", what, node.Scalar()));
    return value;
  }
  double positive(const YAML::Node& node, const std::string& what) const {
    const double v = number(node, what);
    if (!(v > 0.0)) fail(node, fmt::format("{} must be positive, not {}", what, v));
    return v;
  }
  std::string text(const YAML::Node& node, const std::string& what) const {
    if (!node.IsScalar()) fail(node, fmt::format("{} must be a text value", what));
    return node.Scalar();
  }
  Vec3 vec3(const YAML::Node& node, const std::string& what) const {
    if (!node.IsSequence() || node.size() != 3) fail(node, fmt::format("{} must be a list of 3 numbers [x, y, z]", what));
    return {number(node[0], what + " x"), number(node[1], what + " y"), number(node[2], what + " z")};
  }
  Vec3 unitVector(const YAML::Node& node, const std::string& what) const {
    const Vec3 v = vec3(node, what);
    if (v.norm() < 1e-12) fail(node, fmt::format("{} must not be the zero vector", what));
    return v.normalized();
  }
  bool boolean(const YAML::Node& node, const std::string& what) const {
    bool value = false;
    if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value))
      fail(node, fmt::format("{} must be true or false, not '{}'", what, node.IsScalar() ? node.Scalar() : std::string("a list")));
    return value;
  }
  Vec3 point(const YAML::Node& node, const std::string& what) const { return scale_ * vec3(node, what); }
  double length(const YAML::Node& node, const std::string& what) const { return scale_ * positive(node, what); }
  double fraction(const YAML::Node& node, const std::string& what) const {
    const double v = number(node, what);
    if (v < 0.0 || v > 1.0) fail(node, fmt::format("{} must lie in [0, 1], not {}", what, v));
    return v;
  }

  void readMaterials(const YAML::Node& node, Spacecraft& craft);
  int materialIndex(const YAML::Node& node, const Spacecraft& craft, const std::string& what) const;
  void readComponent(const YAML::Node& node, std::size_t position, Spacecraft& craft);
  TriangleMesh readPolygon(const YAML::Node& node, const std::string& what) const;
  Disc readDisc(const YAML::Node& node, const std::string& what) const;
  Cylinder readCylinder(const YAML::Node& node, const std::string& what) const;
  Cone readCone(const YAML::Node& node, const std::string& what) const;
  Paraboloid readParaboloid(const YAML::Node& node, const std::string& what) const;
  Sphere readSphere(const YAML::Node& node, const std::string& what) const;
  Facing facing(const YAML::Node& node, Facing byDefault, const std::string& what) const;
  void distinct(const YAML::Node& at, const Vec3& a, const Vec3& b, const std::string& what) const;
  TriangleMesh readMesh(const YAML::Node& node, const YAML::Node& component, const std::string& what,
                        const Spacecraft& craft, const Component& c) const;
  void readArticulation(const YAML::Node& node, std::size_t position, Spacecraft& craft);
  ThermalModel readThermal(const YAML::Node& node, const std::string& what) const;
  void requireEmissivities(const YAML::Node& node, const Component& c, const Spacecraft& craft) const;
  void readEmitter(const YAML::Node& node, std::size_t position, Spacecraft& craft) const;

  std::string file_;
  std::string baseDir_;
  double scale_ = 1.0;  // file units -> m
};

Spacecraft Reader::read(const YAML::Node& root) {
  if (!root.IsDefined() || root.IsNull()) fail(1, "the spacecraft file is empty");
  allowKeys(root, {"name", "units", "mass", "center_of_mass", "materials", "components", "articulations", "emitters"},
            "the spacecraft file");
  Spacecraft craft;
  craft.sourceFile = file_;
  if (root["name"]) craft.name = text(root["name"], "name");
  if (root["units"]) {
    const std::string units = text(root["units"], "units");
    if (units == "m") scale_ = 1.0;
    else if (units == "mm") scale_ = 1e-3;
    else fail(root["units"], fmt::format("units must be 'm' or 'mm', not '{}'", units));
  }
  craft.mass_kg = positive(required(root, "mass", "the spacecraft file"), "mass [kg]");
  if (root["center_of_mass"]) craft.centerOfMass_m = point(root["center_of_mass"], "center_of_mass");
  readMaterials(required(root, "materials", "the spacecraft file"), craft);

  const YAML::Node components = required(root, "components", "the spacecraft file");
  if (!components.IsSequence() || components.size() == 0)
    fail(components, "components must be a non-empty list");
  for (std::size_t i = 0; i < components.size(); ++i) readComponent(components[i], i, craft);

  if (const YAML::Node arts = root["articulations"]) {
    if (!arts.IsSequence()) fail(arts, "articulations must be a list");
    for (std::size_t i = 0; i < arts.size(); ++i) readArticulation(arts[i], i, craft);
  }
  for (std::size_t i = 0; i < components.size(); ++i) requireEmissivities(components[i], craft.components[i], craft);
  if (const YAML::Node emitters = root["emitters"]) {
    if (!emitters.IsSequence()) fail(emitters, "emitters must be a list");
    for (std::size_t i = 0; i < emitters.size(); ++i) readEmitter(emitters[i], i, craft);
  }
  return craft;
}

void Reader::readMaterials(const YAML::Node& node, Spacecraft& craft) {
  expectMap(node, "materials");
  for (const auto& kv : node) {
    const std::string name = kv.first.as<std::string>();
    const YAML::Node m = kv.second;
    const std::string what = fmt::format("material '{}'", name);
    allowKeys(m, {"specular", "diffuse", "reflectivity", "specularity", "emissivity", "ir_specular"}, what);
    const bool rho = m["specular"] || m["diffuse"];
    const bool numu = m["reflectivity"] || m["specularity"];
    if (rho && numu)
      fail(m, what + " mixes the two notations: give either specular/diffuse or reflectivity/specularity");
    if (!rho && !numu) fail(m, what + " needs specular/diffuse or reflectivity/specularity");
    Optics optics;
    if (rho) {
      const double s = m["specular"] ? fraction(m["specular"], what + " specular") : 0.0;
      const double d = m["diffuse"] ? fraction(m["diffuse"], what + " diffuse") : 0.0;
      if (s + d > 1.0 + 1e-12) fail(m, fmt::format("{}: specular + diffuse = {} exceeds 1", what, s + d));
      optics = Optics::fromSpecularDiffuse(s, d);
    } else {
      optics.reflectivity = fraction(required(m, "reflectivity", what), what + " reflectivity");
      optics.specularity = m["specularity"] ? fraction(m["specularity"], what + " specularity") : 0.0;
    }
    Infrared infrared;
    if (m["emissivity"]) infrared.emissivity = fraction(m["emissivity"], what + " emissivity");
    if (m["ir_specular"]) infrared.specular = fraction(m["ir_specular"], what + " ir_specular");
    if (infrared.emissivity.value_or(0.0) + infrared.specular > 1.0 + 1e-12)
      fail(m, fmt::format("{}: emissivity + ir_specular = {} exceeds 1", what, infrared.emissivity.value_or(0.0) + infrared.specular));
    craft.materials.push_back({name, optics, infrared, m.Mark().line + 1});
  }
  if (craft.materials.empty()) fail(node, "materials is empty");
}

int Reader::materialIndex(const YAML::Node& node, const Spacecraft& craft, const std::string& what) const {
  const std::string name = text(node, what);
  for (std::size_t i = 0; i < craft.materials.size(); ++i)
    if (craft.materials[i].name == name) return static_cast<int>(i);
  fail(node, fmt::format("{} '{}' is not defined under materials", what, name));
}

void Reader::readComponent(const YAML::Node& node, std::size_t position, Spacecraft& craft) {
  static constexpr const char* kShapes[] = {"polygon", "box", "disc", "mesh", "cylinder", "cone", "paraboloid", "sphere"};
  expectMap(node, fmt::format("component {}", position + 1));
  Component c;
  c.sourceLine = node.Mark().line + 1;
  for (const char* kind : kShapes) {
    if (!node[kind]) continue;
    if (!c.kind.empty()) fail(node[kind], fmt::format("component {} has two shapes, '{}' and '{}'", position + 1, c.kind, kind));
    c.kind = kind;
  }
  if (c.kind.empty())
    fail(node, fmt::format("component {} needs a shape: polygon, box, disc, cylinder, cone, paraboloid, sphere or mesh",
                           position + 1));
  c.name = node["name"] ? text(node["name"], "component name") : fmt::format("{}#{}", c.kind, position + 1);
  for (const auto& other : craft.components)
    if (other.name == c.name) fail(node, fmt::format("two components are named '{}'", c.name));
  const std::string what = fmt::format("component '{}'", c.name);
  allowKeys(node, {"name", "material", "back_material", "materials_by_name", "tessellate", "smooth_angle_deg", "thermal", c.kind.c_str()},
            what);
  const YAML::Node shape = node[c.kind];

  if (node["materials_by_name"] && c.kind != "mesh") fail(node["materials_by_name"], what + ": materials_by_name is for meshes");
  if (node["material"]) c.frontMaterial = materialIndex(node["material"], craft, what + " material");
  else if (!node["materials_by_name"]) fail(node, what + " needs 'material'");
  c.backMaterial = node["back_material"] ? materialIndex(node["back_material"], craft, what + " back_material") : c.frontMaterial;

  if (c.kind == "polygon") c.shape = readPolygon(shape, what);
  else if (c.kind == "box") {
    allowKeys(shape, {"center", "size"}, what + " box");
    const YAML::Node size = required(shape, "size", what + " box");
    const Vec3 size_m = scale_ * vec3(size, what + " box size");
    if ((size_m.array() <= 0.0).any()) fail(size, what + ": box size must be positive along every axis");
    c.shape = makeBox(point(required(shape, "center", what + " box"), what + " box center"), size_m);
  } else if (c.kind == "disc") c.shape = readDisc(shape, what);
  else if (c.kind == "mesh") c.shape = readMesh(shape, node, what, craft, c);
  else if (c.kind == "cylinder") c.shape = readCylinder(shape, what);
  else if (c.kind == "cone") c.shape = readCone(shape, what);
  else if (c.kind == "paraboloid") c.shape = readParaboloid(shape, what);
  else c.shape = readSphere(shape, what);

  if (const YAML::Node tess = node["tessellate"]) {
    if (std::holds_alternative<TriangleMesh>(c.shape))
      fail(tess, fmt::format("{}: tessellate is for curved primitives (disc, cylinder, cone, paraboloid, sphere), "
                             "and a {} is already made of flat faces", what, c.kind));
    const double n = number(tess, what + " tessellate");
    if (n != std::floor(n) || n < kMinSegments || n > kMaxSegments)
      fail(tess, fmt::format("{}: tessellate must be a whole number of segments from {} to {}, not {}", what, kMinSegments,
                             kMaxSegments, tess.Scalar()));
    c.tessellation = static_cast<int>(n);
    c.shape = tessellate(c.shape, c.tessellation);
  }
  if (const YAML::Node smooth = node["smooth_angle_deg"]) {
    if (c.kind != "mesh" && c.tessellation == 0)
      fail(smooth, fmt::format("{}: smooth_angle_deg is for meshes and tessellated primitives (a {} has no smooth creases)", what, c.kind));
    const double deg = number(smooth, what + " smooth_angle_deg");
    if (!(deg >= 0.0 && deg < 90.0))
      fail(smooth, fmt::format("{}: smooth_angle_deg must be at least 0 and less than 90, not {}", what, smooth.Scalar()));
    c.smoothAngle_deg = deg;
  }
  if (node["thermal"]) c.thermal = readThermal(node["thermal"], what);
  craft.components.push_back(std::move(c));
}

TriangleMesh Reader::readPolygon(const YAML::Node& node, const std::string& what) const {
  if (!node.IsSequence()) fail(node, what + ": polygon must be a list of [x, y, z] vertices");
  TriangleMesh mesh;
  for (std::size_t i = 0; i < node.size(); ++i) mesh.vertices_m.push_back(point(node[i], fmt::format("{} vertex {}", what, i + 1)));
  try {
    mesh.triangles = triangulatePolygon(mesh.vertices_m);
  } catch (const std::invalid_argument& e) {
    fail(node, fmt::format("{}: {}", what, e.what()));
  }
  return mesh;
}

Disc Reader::readDisc(const YAML::Node& node, const std::string& what) const {
  allowKeys(node, {"center", "normal", "radius", "inner_radius"}, what + " disc");
  Disc disc;
  disc.center_m = point(required(node, "center", what + " disc"), what + " disc center");
  disc.normal = unitVector(required(node, "normal", what + " disc"), what + " disc normal");
  disc.radius_m = length(required(node, "radius", what + " disc"), what + " disc radius");
  if (const YAML::Node inner = node["inner_radius"]) {
    disc.innerRadius_m = scale_ * number(inner, what + " disc inner_radius");
    if (disc.innerRadius_m < 0.0 || disc.innerRadius_m >= disc.radius_m)
      fail(inner, what + ": inner_radius must be at least 0 and less than radius");
  }
  return disc;
}

Facing Reader::facing(const YAML::Node& node, Facing byDefault, const std::string& what) const {
  if (!node) return byDefault;
  const std::string f = text(node, what + " facing");
  if (f == "outward") return Facing::Outward;
  if (f == "inward") return Facing::Inward;
  fail(node, fmt::format("{}: facing must be 'outward' or 'inward', not '{}'", what, f));
}

void Reader::distinct(const YAML::Node& at, const Vec3& a, const Vec3& b, const std::string& what) const {
  if ((a - b).norm() <= 1e-12 * std::max({1.0, a.norm(), b.norm()})) fail(at, what);
}

Cylinder Reader::readCylinder(const YAML::Node& node, const std::string& what) const {
  const std::string w = what + " cylinder";
  allowKeys(node, {"base", "top", "radius", "facing", "caps"}, w);
  Cylinder c;
  c.base_m = point(required(node, "base", w), w + " base");
  c.top_m = point(required(node, "top", w), w + " top");
  distinct(node["top"], c.base_m, c.top_m, w + ": base and top must differ (the cylinder has no height)");
  c.radius_m = length(required(node, "radius", w), w + " radius");
  c.facing = facing(node["facing"], Facing::Outward, w);
  if (node["caps"]) c.caps = boolean(node["caps"], w + " caps");
  return c;
}

Cone Reader::readCone(const YAML::Node& node, const std::string& what) const {
  const std::string w = what + " cone";
  allowKeys(node, {"base", "apex", "radius", "facing", "cap"}, w);
  Cone c;
  c.base_m = point(required(node, "base", w), w + " base");
  c.apex_m = point(required(node, "apex", w), w + " apex");
  distinct(node["apex"], c.base_m, c.apex_m, w + ": base and apex must differ (the cone has no height)");
  c.radius_m = length(required(node, "radius", w), w + " radius");
  c.facing = facing(node["facing"], Facing::Outward, w);
  if (node["cap"]) c.cap = boolean(node["cap"], w + " cap");
  return c;
}

Paraboloid Reader::readParaboloid(const YAML::Node& node, const std::string& what) const {
  const std::string w = what + " paraboloid";
  allowKeys(node, {"rim_center", "vertex", "radius", "facing"}, w);
  Paraboloid p;
  p.rimCenter_m = point(required(node, "rim_center", w), w + " rim_center");
  p.vertex_m = point(required(node, "vertex", w), w + " vertex");
  distinct(node["vertex"], p.rimCenter_m, p.vertex_m, w + ": rim_center and vertex must differ (the dish has no depth)");
  p.radius_m = length(required(node, "radius", w), w + " radius");
  p.facing = facing(node["facing"], Facing::Inward, w);
  return p;
}

Sphere Reader::readSphere(const YAML::Node& node, const std::string& what) const {
  const std::string w = what + " sphere";
  allowKeys(node, {"center", "radius", "facing"}, w);
  Sphere s;
  s.center_m = point(required(node, "center", w), w + " center");
  s.radius_m = length(required(node, "radius", w), w + " radius");
  s.facing = facing(node["facing"], Facing::Outward, w);
  return s;
}

TriangleMesh Reader::readMesh(const YAML::Node& node, const YAML::Node& component, const std::string& what,
                              const Spacecraft& craft, const Component& c) const {
  allowKeys(node, {"file", "scale", "rotate_deg", "translate"}, what + " mesh");
  const YAML::Node fileNode = required(node, "file", what + " mesh");
  const std::string meshFile = text(fileNode, what + " mesh file");
  const std::filesystem::path path = std::filesystem::path(baseDir_) / meshFile;
  if (!std::filesystem::is_regular_file(path)) fail(fileNode, fmt::format("{}: mesh file '{}' not found", what, path.string()));
  ImportedMesh imported;
  try {
    imported = importMesh(path.string());
  } catch (const std::runtime_error& e) {
    fail(fileNode, fmt::format("{}: mesh file '{}': {}", what, meshFile, e.what()));
  }
  const double scale = node["scale"] ? positive(node["scale"], what + " mesh scale") : 1.0;
  const Vec3 rotate_deg = node["rotate_deg"] ? vec3(node["rotate_deg"], what + " mesh rotate_deg") : Vec3::Zero();
  const Vec3 translate = node["translate"] ? point(node["translate"], what + " mesh translate") : Vec3::Zero();
  // Scale, then rotate about body X, Y, Z in turn (fixed axes), then translate.
  const Mat3 rotation = (Eigen::AngleAxisd(rotate_deg.z() * kDeg, Vec3::UnitZ()) *
                         Eigen::AngleAxisd(rotate_deg.y() * kDeg, Vec3::UnitY()) *
                         Eigen::AngleAxisd(rotate_deg.x() * kDeg, Vec3::UnitX()))
                            .toRotationMatrix();
  TriangleMesh mesh = std::move(imported.mesh);
  for (auto& v : mesh.vertices_m) {
    v = rotation * (scale_ * scale * v) + translate;
    if (!v.allFinite()) fail(fileNode, fmt::format("{}: mesh file '{}' has a vertex that is not finite", what, meshFile));
  }

  if (const YAML::Node byName = component["materials_by_name"]) {
    expectMap(byName, what + " materials_by_name");
    std::map<std::string, int> map;
    for (const auto& kv : byName) map[kv.first.as<std::string>()] = materialIndex(kv.second, craft, what + " materials_by_name");
    std::vector<int> frontOfMeshMaterial(imported.materialNames.size(), -1);
    for (std::size_t m = 0; m < imported.materialNames.size(); ++m) {
      auto it = map.find(imported.materialNames[m]);
      if (it != map.end()) frontOfMeshMaterial[m] = it->second;
    }
    mesh.frontMaterialOfTriangle.resize(mesh.size());
    mesh.backMaterialOfTriangle.resize(mesh.size());
    for (std::size_t t = 0; t < mesh.size(); ++t) {
      const int m = imported.materialOfTriangle[t];
      int front = frontOfMeshMaterial[m];
      if (front < 0) front = c.frontMaterial;
      if (front < 0)
        fail(byName, fmt::format("{}: mesh material '{}' is not in materials_by_name and the component has no 'material'",
                                 what, imported.materialNames[m]));
      mesh.frontMaterialOfTriangle[t] = front;
      mesh.backMaterialOfTriangle[t] = component["back_material"] ? c.backMaterial : front;
    }
  }
  return mesh;
}

void Reader::readArticulation(const YAML::Node& node, std::size_t position, Spacecraft& craft) {
  const std::string what0 = fmt::format("articulation {}", position + 1);
  allowKeys(node, {"name", "components", "axis", "pivot", "normal", "mode"}, what0);
  Articulation art;
  art.name = node["name"] ? text(node["name"], what0 + " name") : fmt::format("articulation#{}", position + 1);
  const std::string what = fmt::format("articulation '{}'", art.name);
  const YAML::Node comps = required(node, "components", what);
  if (!comps.IsSequence() || comps.size() == 0) fail(comps, what + ": components must be a non-empty list of component names");
  for (std::size_t i = 0; i < comps.size(); ++i) {
    const std::string name = text(comps[i], what + " component");
    int found = -1;
    for (std::size_t k = 0; k < craft.components.size(); ++k)
      if (craft.components[k].name == name) found = static_cast<int>(k);
    if (found < 0) fail(comps[i], fmt::format("{}: no component is named '{}'", what, name));
    if (craft.components[found].articulation >= 0)
      fail(comps[i], fmt::format("{}: component '{}' is already in another articulation", what, name));
    craft.components[found].articulation = static_cast<int>(craft.articulations.size());
    art.components.push_back(found);
  }
  art.axis = unitVector(required(node, "axis", what), what + " axis");
  art.pivot_m = node["pivot"] ? point(node["pivot"], what + " pivot") : Vec3::Zero();
  art.normal = unitVector(required(node, "normal", what), what + " normal");
  if (art.normal.cross(art.axis).norm() < 1e-9) fail(node["normal"], what + ": normal must not be parallel to the axis");
  const YAML::Node mode = required(node, "mode", what);
  if (mode.IsScalar()) {
    if (mode.Scalar() != "sun_tracking") fail(mode, fmt::format("{}: mode must be sun_tracking or {{fixed_deg: ANGLE}}, not '{}'", what, mode.Scalar()));
    art.mode = Articulation::Mode::SunTracking;
  } else {
    allowKeys(mode, {"fixed_deg"}, what + " mode");
    art.mode = Articulation::Mode::Fixed;
    art.fixedAngle_rad = number(required(mode, "fixed_deg", what + " mode"), what + " fixed_deg") * kDeg;
  }
  craft.articulations.push_back(std::move(art));
}

ThermalModel Reader::readThermal(const YAML::Node& node, const std::string& what) const {
  ThermalModel t;
  if (node.IsScalar()) {
    const std::string k = node.Scalar();
    if (k == "none") t.kind = ThermalModel::Kind::None;
    else if (k == "insulated") t.kind = ThermalModel::Kind::Insulated;
    else if (k == "isothermal") t.kind = ThermalModel::Kind::Isothermal;
    else if (k == "two_sided") t.kind = ThermalModel::Kind::TwoSided;
    else fail(node, fmt::format("{}: thermal must be none, insulated, isothermal or {{two_sided: {{electrical_efficiency: ETA}}}}, not '{}'", what, k));
    return t;
  }
  allowKeys(node, {"two_sided"}, what + " thermal");
  t.kind = ThermalModel::Kind::TwoSided;
  const YAML::Node ts = node["two_sided"];
  if (ts.IsNull()) return t;
  allowKeys(ts, {"electrical_efficiency"}, what + " thermal two_sided");
  if (ts["electrical_efficiency"]) t.electricalEfficiency = fraction(ts["electrical_efficiency"], what + " electrical_efficiency");
  return t;
}

// Emissivity is needed by two_sided (to share the power between the sides) and isothermal (to
// share it over the surfaces); insulated re-emits all it absorbs whatever the emissivity.
void Reader::requireEmissivities(const YAML::Node& node, const Component& c, const Spacecraft& craft) const {
  if (c.thermal.kind != ThermalModel::Kind::TwoSided && c.thermal.kind != ThermalModel::Kind::Isothermal) return;
  const YAML::Node at = node["thermal"];
  std::set<std::pair<int, int>> sidePairs;  // (front, back) material of each primitive
  const std::size_t n = primitiveCount(c.shape);
  for (std::size_t p = 0; p < n; ++p) sidePairs.insert({c.materialOf(p, true), c.materialOf(p, false)});
  for (const auto& [front, back] : sidePairs) {
    for (const int m : {front, back}) {
      const Material& mat = craft.materials[static_cast<std::size_t>(m)];
      if (!mat.infrared.emissivity)
        fail(at, fmt::format("component '{}' (thermal {}): material '{}' (line {}) needs 'emissivity'", c.name, thermalName(c.thermal.kind),
                             mat.name, mat.sourceLine));
      if (c.thermal.kind == ThermalModel::Kind::TwoSided && c.thermal.electricalEfficiency > mat.optics.absorbed() + 1e-12)
        fail(at, fmt::format("component '{}': electrical_efficiency {} exceeds the absorptance {} of material '{}'", c.name,
                             c.thermal.electricalEfficiency, mat.optics.absorbed(), mat.name));
    }
    const double sum = *craft.materials[static_cast<std::size_t>(front)].infrared.emissivity +
                       *craft.materials[static_cast<std::size_t>(back)].infrared.emissivity;
    if (c.thermal.kind == ThermalModel::Kind::TwoSided && !(sum > 0.0))
      fail(at, fmt::format("component '{}' (thermal two_sided): materials '{}' and '{}' both have emissivity 0, so the plate cannot radiate",
                           c.name, craft.materials[static_cast<std::size_t>(front)].name, craft.materials[static_cast<std::size_t>(back)].name));
  }
}

void Reader::readEmitter(const YAML::Node& node, std::size_t position, Spacecraft& craft) const {
  const std::string what0 = fmt::format("emitter {}", position + 1);
  allowKeys(node, {"name", "power_W", "direction", "position", "articulation", "component"}, what0);
  Emitter e;
  e.sourceLine = node.Mark().line + 1;
  e.name = node["name"] ? text(node["name"], what0 + " name") : fmt::format("emitter#{}", position + 1);
  for (const auto& other : craft.emitters)
    if (other.name == e.name) fail(node, fmt::format("two emitters are named '{}'", e.name));
  const std::string what = fmt::format("emitter '{}'", e.name);
  e.power_W = number(required(node, "power_W", what), what + " power_W");
  if (e.power_W < 0.0) fail(node["power_W"], fmt::format("{}: power_W must not be negative, not {}", what, e.power_W));
  if (node["direction"].IsDefined() == node["component"].IsDefined())
    fail(node, what + " needs exactly one of 'direction' (a beam) and 'component' (a Lambertian radiator)");
  if (node["direction"]) {
    e.kind = Emitter::Kind::Beam;
    e.direction = unitVector(node["direction"], what + " direction");
    if (node["position"]) e.position_m = point(node["position"], what + " position");
    if (const YAML::Node art = node["articulation"]) {
      const std::string name = text(art, what + " articulation");
      for (std::size_t a = 0; a < craft.articulations.size(); ++a)
        if (craft.articulations[a].name == name) e.articulation = static_cast<int>(a);
      if (e.articulation < 0) fail(art, fmt::format("{}: no articulation is named '{}'", what, name));
    }
  } else {
    e.kind = Emitter::Kind::Lambertian;
    for (const char* key : {"position", "articulation"})
      if (node[key]) fail(node[key], fmt::format("{}: '{}' is for a beam; a radiator leaves from its component's surfaces", what, key));
    const std::string name = text(node["component"], what + " component");
    for (std::size_t k = 0; k < craft.components.size(); ++k)
      if (craft.components[k].name == name) e.component = static_cast<int>(k);
    if (e.component < 0) fail(node["component"], fmt::format("{}: no component is named '{}'", what, name));
  }
  craft.emitters.push_back(std::move(e));
}

}  // namespace

Spacecraft parseSpacecraft(const std::string& yamlText, const std::string& fileName, const std::string& baseDir) {
  YAML::Node root;
  try {
    root = YAML::Load(yamlText);
  } catch (const YAML::ParserException& e) {
    throw InputError(fileName, e.mark.line + 1, "YAML syntax: " + e.msg);
  }
  try {
    return Reader(fileName, baseDir).read(root);
  } catch (const YAML::Exception& e) {  // anything the checks above did not foresee
    throw InputError(fileName, e.mark.is_null() ? 0 : e.mark.line + 1, e.msg);
  }
}

Spacecraft loadSpacecraft(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open the spacecraft file");
  std::stringstream text;
  text << in.rdbuf();
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return parseSpacecraft(text.str(), path, dir.empty() ? "." : dir);
}

}  // namespace pixsrp
