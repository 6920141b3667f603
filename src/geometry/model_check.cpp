#include "pixsrp/geometry/model_check.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <set>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "geometry/mesh_checks.h"
#include "pixsrp/error.h"

namespace pixsrp {
namespace {

using Vec2 = Eigen::Vector2d;

// ---- Coplanar overlap between components.
struct PlanarFace {
  int component;
  std::vector<Vec2> outline;  // counter-clockwise in the plane's 2D frame
  double lo, hi;              // extent along the first 2D axis, for the sweep
};

bool separatedAlongEdges(const std::vector<Vec2>& a, const std::vector<Vec2>& b, double eps) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Vec2 e = a[(i + 1) % a.size()] - a[i];
    const Vec2 outward(e.y(), -e.x());
    double minB = INFINITY;
    for (const auto& p : b) minB = std::min(minB, outward.dot(p - a[i]));
    if (minB >= -eps * e.norm()) return true;  // b lies outside (or touches) edge i
  }
  return false;
}

/// Convex outlines overlap with positive area (touching edges do not count).
bool overlap(const std::vector<Vec2>& a, const std::vector<Vec2>& b, double eps) {
  return !separatedAlongEdges(a, b, eps) && !separatedAlongEdges(b, a, eps);
}

/// The flat circular parts of a shape: a disc itself, the caps of cylinders and cones.
std::vector<Disc> flatDiscs(const Shape& shape) {
  std::vector<Disc> discs;
  if (const auto* disc = std::get_if<Disc>(&shape)) discs.push_back(*disc);
  if (const auto* cyl = std::get_if<Cylinder>(&shape); cyl && cyl->caps) discs.push_back(capDisc(*cyl, 1)), discs.push_back(capDisc(*cyl, 2));
  if (const auto* cone = std::get_if<Cone>(&shape); cone && cone->cap) discs.push_back(capDisc(*cone));
  return discs;
}

void checkCoplanarOverlap(const Spacecraft& craft, double scale, std::vector<ModelWarning>& warnings) {
  // Group every planar face by its oriented plane. Faces back to back (a panel on a bus face)
  // are in contact, which is harmless; faces facing the same way on one plane are the problem.
  std::map<std::array<long long, 4>, std::vector<std::pair<int, std::vector<Vec3>>>> planes;
  auto addFace = [&](int component, const Vec3& n, std::vector<Vec3> outline) {
    const double d = n.dot(outline[0]) / scale;
    const std::array<long long, 4> key{std::llround(n.x() * 1e7), std::llround(n.y() * 1e7), std::llround(n.z() * 1e7),
                                       std::llround(d * 1e7)};
    planes[key].emplace_back(component, std::move(outline));
  };
  for (std::size_t c = 0; c < craft.components.size(); ++c) {
    const Shape& shape = craft.components[c].shape;
    if (const auto* mesh = std::get_if<TriangleMesh>(&shape)) {
      for (std::size_t t = 0; t < mesh->size(); ++t) {
        const Vec3 an = mesh->areaNormal(t);
        if (an.norm() <= 1e-14 * scale * scale) continue;
        addFace(static_cast<int>(c), an.normalized(), {mesh->vertex(t, 0), mesh->vertex(t, 1), mesh->vertex(t, 2)});
      }
    }
    for (const Disc& disc : flatDiscs(shape)) {
      const Vec3 e1 = disc.normal.unitOrthogonal(), e2 = disc.normal.cross(e1);
      std::vector<Vec3> outline;
      for (int k = 0; k < 64; ++k) {
        const double a = 2.0 * std::numbers::pi * k / 64.0;
        outline.push_back(disc.center_m + disc.radius_m * (std::cos(a) * e1 + std::sin(a) * e2));
      }
      addFace(static_cast<int>(c), disc.normal, std::move(outline));
    }
  }
  std::map<std::pair<int, int>, std::size_t> overlaps;
  for (auto& [key, faces] : planes) {
    if (faces.size() < 2) continue;
    const Vec3 n(static_cast<double>(key[0]), static_cast<double>(key[1]), static_cast<double>(key[2]));
    const Vec3 e1 = n.normalized().unitOrthogonal(), e2 = n.normalized().cross(e1);
    std::vector<PlanarFace> flat;
    for (auto& [component, outline] : faces) {
      PlanarFace f{component, {}, INFINITY, -INFINITY};
      for (const auto& p : outline) f.outline.emplace_back(p.dot(e1), p.dot(e2));
      // Make the outline counter-clockwise in this 2D frame.
      double area2 = 0.0;
      for (std::size_t i = 0; i < f.outline.size(); ++i) {
        const Vec2& a = f.outline[i];
        const Vec2& b = f.outline[(i + 1) % f.outline.size()];
        area2 += a.x() * b.y() - a.y() * b.x();
      }
      if (area2 < 0) std::reverse(f.outline.begin(), f.outline.end());
      for (const auto& p : f.outline) f.lo = std::min(f.lo, p.x()), f.hi = std::max(f.hi, p.x());
      flat.push_back(std::move(f));
    }
    std::sort(flat.begin(), flat.end(), [](const PlanarFace& a, const PlanarFace& b) { return a.lo < b.lo; });
    for (std::size_t i = 0; i < flat.size(); ++i)
      for (std::size_t j = i + 1; j < flat.size() && flat[j].lo < flat[i].hi; ++j) {
        if (flat[i].component == flat[j].component) continue;
        if (overlap(flat[i].outline, flat[j].outline, 1e-9 * scale))
          ++overlaps[{std::min(flat[i].component, flat[j].component), std::max(flat[i].component, flat[j].component)}];
      }
  }
  for (const auto& [pair, count] : overlaps)
    warnings.push_back({craft.components[pair.first].name,
                        fmt::format("overlaps component '{}' in the same plane ({} face pairs): which one a ray strikes there is arbitrary",
                                    craft.components[pair.second].name, count),
                        ModelWarning::Severity::Warning, craft.components[pair.first].sourceLine});
}

/// The component's triangles in B at articulation angle 0 (a mesh is written in B).
const TriangleMesh* meshOf(const Component& c) { return std::get_if<TriangleMesh>(&c.shape); }

void checkMeshes(const Spacecraft& craft, const CheckOptions& options, double scale, std::vector<ModelWarning>& out) {
  using Severity = ModelWarning::Severity;
  for (const Component& c : craft.components) {
    const TriangleMesh* mesh = meshOf(c);
    if (!mesh || mesh->triangles.empty()) continue;
    const detail::MeshFindings f = detail::checkMesh(*mesh, options.thorough);
    const auto add = [&](Severity severity, std::string message) { out.push_back({c.name, std::move(message), severity, c.sourceLine}); };
    if (f.degenerateFaces) add(Severity::Warning, fmt::format("{} degenerate faces (zero area: corners on one line)", f.degenerateFaces));
    if (f.duplicatedFaces) add(Severity::Warning, fmt::format("{} duplicated faces (the same three vertices as another face)", f.duplicatedFaces));
    if (c.kind == "mesh" && f.boundaryEdges)
      add(Severity::Warning,
          fmt::format("open mesh: {} boundary edges (fine for a sheet such as a solar array; a solid must be closed)", f.boundaryEdges));
    if (f.nonManifoldEdges) add(Severity::Warning, fmt::format("non-manifold mesh: {} edges shared by more than two faces", f.nonManifoldEdges));
    if (f.misWoundEdges)
      add(Severity::Warning,
          fmt::format("inconsistently wound mesh: {} edges whose two faces run the same way (front and back materials would swap)",
                      f.misWoundEdges));
    if (f.inward)
      add(Severity::Error, "closed mesh oriented inward: its front material faces inside (reverse the winding of its faces)");
    if (f.selfIntersections != static_cast<std::size_t>(-1) && f.selfIntersections)
      add(Severity::Warning, fmt::format("self-intersecting mesh: {} face pairs intersect", f.selfIntersections));
  }
  if (!options.thorough) return;
  for (std::size_t a = 0; a < craft.components.size(); ++a)
    for (std::size_t b = a + 1; b < craft.components.size(); ++b) {
      const TriangleMesh* ma = meshOf(craft.components[a]);
      const TriangleMesh* mb = meshOf(craft.components[b]);
      if (!ma || !mb || craft.components[a].articulation != craft.components[b].articulation) continue;
      const Bounds3 ba = bounds(*ma), bb = bounds(*mb);
      const double pad = 1e-9 * scale;
      if ((ba.lo.array() > bb.hi.array() + pad).any() || (bb.lo.array() > ba.hi.array() + pad).any()) continue;
      if (const std::size_t n = detail::crossingFacePairs(ma->vertices_m, ma->triangles, mb->vertices_m, mb->triangles))
        out.push_back({craft.components[a].name,
                       fmt::format("intersects component '{}': {} face pairs cross (surfaces inside the other are traced too)",
                                   craft.components[b].name, n),
                       ModelWarning::Severity::Warning, craft.components[a].sourceLine});
    }
}

/// "0.8", or "-" for a side without emissivity.
std::string emissivityText(const Material& m) { return m.infrared.emissivity ? fmt::format("{}", *m.infrared.emissivity) : "-"; }

/// The emissivities of a component's sides ("front 0.8, back 0.88"; per mesh material), and a
/// warning where a component that re-radiates has a side without one.
void describeThermal(const Spacecraft& craft, const Component& c, ComponentSummary& cs, std::vector<ModelWarning>& out) {
  cs.thermal = c.thermal.kind == ThermalModel::Kind::TwoSided ? fmt::format("two_sided eta={}", c.thermal.electricalEfficiency)
                                                              : thermalName(c.thermal.kind);
  std::vector<std::string> sides;
  std::vector<std::string> missing;
  std::set<std::pair<int, int>> pairs;
  for (std::size_t p = 0; p < primitiveCount(c.shape); ++p) pairs.insert({c.materialOf(p, true), c.materialOf(p, false)});
  for (const auto& [f, b] : pairs) {
    const Material& front = craft.materials[static_cast<std::size_t>(f)];
    const Material& back = craft.materials[static_cast<std::size_t>(b)];
    sides.push_back(fmt::format("front {}, back {}", emissivityText(front), emissivityText(back)));
    for (const Material* m : {&front, &back})
      if (!m->infrared.emissivity && std::find(missing.begin(), missing.end(), m->name) == missing.end()) missing.push_back(m->name);
  }
  cs.emissivity = fmt::format("{}", fmt::join(sides, "; "));
  if (c.thermal.on())
    for (const std::string& name : missing)
      out.push_back({c.name,
                     fmt::format("thermal {}: material '{}' has no emissivity; its side re-emits what it absorbs all the same, but "
                                 "absorbs no infrared, and --thermal-rays refuses the model until it has one",
                                 thermalName(c.thermal.kind), name),
                     ModelWarning::Severity::Warning, c.sourceLine});
}

}  // namespace

ModelSummary checkSpacecraft(const Spacecraft& craft, const CheckOptions& options) {
  ModelSummary s;
  s.name = craft.name;
  s.mass_kg = craft.mass_kg;
  s.centerOfMass_m = craft.centerOfMass_m;
  s.bounds = craft.bounds();
  const double scale = std::max(s.bounds.diagonal().norm(), 1e-300);
  for (const auto& m : craft.materials) s.materials.push_back({m.name, 0.0, 0.0});

  for (const auto& c : craft.components) {
    const std::string kind = c.tessellation ? fmt::format("{} (tessellate {})", c.kind, c.tessellation) : c.kind;
    ComponentSummary cs{c.name, kind, primitiveCount(c.shape), area_m2(c.shape),
                        c.articulation >= 0 ? craft.articulations[c.articulation].name : std::string(), {}, {}};
    describeThermal(craft, c, cs, s.warnings);
    s.triangles += std::holds_alternative<TriangleMesh>(c.shape) ? cs.primitives : 0;
    s.area_m2 += cs.area_m2;
    for (std::size_t p = 0; p < cs.primitives; ++p) {
      const double a = primitiveArea_m2(c.shape, p);
      s.materials[c.materialOf(p, true)].front_m2 += a;
      s.materials[c.materialOf(p, false)].back_m2 += a;
    }
    s.components.push_back(std::move(cs));
  }
  s.thermal = craft.hasThermal();
  for (const Emitter& e : craft.emitters)
    s.emitters.push_back({e.name, e.kind == Emitter::Kind::Beam ? "beam" : "lambertian", e.power_W,
                          e.kind == Emitter::Kind::Beam ? fmt::format("direction [{}, {}, {}]", e.direction.x(), e.direction.y(), e.direction.z())
                                                        : fmt::format("component {}", craft.components[static_cast<std::size_t>(e.component)].name)});
  checkMeshes(craft, options, scale, s.warnings);
  if (craft.centerOfMass_m.x() < s.bounds.lo.x() || craft.centerOfMass_m.y() < s.bounds.lo.y() ||
      craft.centerOfMass_m.z() < s.bounds.lo.z() || craft.centerOfMass_m.x() > s.bounds.hi.x() ||
      craft.centerOfMass_m.y() > s.bounds.hi.y() || craft.centerOfMass_m.z() > s.bounds.hi.z())
    s.warnings.push_back({"", "the centre of mass lies outside the model's bounding box"});
  checkCoplanarOverlap(craft, scale, s.warnings);
  if (options.strict)
    for (auto& w : s.warnings) w.severity = ModelWarning::Severity::Error;
  return s;
}

std::size_t errorCount(const ModelSummary& summary) {
  return static_cast<std::size_t>(std::count_if(summary.warnings.begin(), summary.warnings.end(),
                                                [](const ModelWarning& w) { return w.severity == ModelWarning::Severity::Error; }));
}

void requireTraceable(const Spacecraft& craft, bool strict) {
  CheckOptions options;
  options.strict = strict;
  options.thorough = false;
  const ModelSummary s = checkSpacecraft(craft, options);
  const std::size_t errors = errorCount(s);
  for (const ModelWarning& w : s.warnings) {
    if (w.severity != ModelWarning::Severity::Error) continue;
    const std::string more = errors > 1 ? fmt::format(" ({} errors in all: see pixsrp check)", errors) : std::string();
    throw InputError(craft.sourceFile, w.line,
                     (w.component.empty() ? std::string() : fmt::format("component '{}': ", w.component)) + w.message + more);
  }
}

}  // namespace pixsrp
