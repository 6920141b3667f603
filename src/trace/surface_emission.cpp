#include "trace/surface_emission.h"

#include <numbers>

#include "geometry/mesh_checks.h"
#include "pixsrp/constants.h"

namespace pixsrp::detail {
namespace {

constexpr double kPi = std::numbers::pi;

/// One piece of surface as seen from its front: area, vector area, moment.
struct Piece {
  double area_m2;
  Vec3 vectorArea_m2, moment_m3;
  int frontMaterial, backMaterial;
};

Piece flat(double area, const Vec3& vectorArea, const Vec3& point, int front, int back) {
  return {area, vectorArea, point.cross(vectorArea), front, back};
}

/// The front-side pieces of a shape, and whether it is closed with its fronts outside (+1),
/// inside (-1), or open (0).
std::vector<Piece> piecesOf(const Component& c, int& closed) {
  std::vector<Piece> out;
  const int f = c.frontMaterial, b = c.backMaterial;
  closed = 0;
  if (const auto* mesh = std::get_if<TriangleMesh>(&c.shape)) {
    for (std::size_t t = 0; t < mesh->size(); ++t) {
      const Vec3 va = 0.5 * mesh->areaNormal(t);
      const Vec3 centroid = (mesh->vertex(t, 0) + mesh->vertex(t, 1) + mesh->vertex(t, 2)) / 3.0;
      out.push_back(flat(va.norm(), va, centroid, c.materialOf(t, true), c.materialOf(t, false)));
    }
    const MeshFindings m = checkMesh(*mesh, false);
    if (m.closed) closed = m.inward ? -1 : 1;
  } else if (const auto* d = std::get_if<Disc>(&c.shape)) {
    const double a = area_m2(*d);
    out.push_back(flat(a, a * d->normal, d->center_m, f, b));
  } else if (const auto* cy = std::get_if<Cylinder>(&c.shape)) {
    out.push_back({partArea_m2(*cy, 0), Vec3::Zero(), Vec3::Zero(), f, b});  // two opposite rims
    for (int part = 1; part < partCount(*cy); ++part) {
      const Disc cap = capDisc(*cy, part);
      const double a = area_m2(cap);
      out.push_back(flat(a, a * cap.normal, cap.center_m, f, b));
    }
    if (cy->caps) closed = cy->facing == Facing::Outward ? 1 : -1;
  } else if (const auto* co = std::get_if<Cone>(&c.shape)) {
    // The side's one rim is the base circle; its outward side has the vector area of the base
    // seen from the apex.
    const double rim = kPi * co->radius_m * co->radius_m;
    out.push_back(flat(partArea_m2(*co, 0), sign(co->facing) * rim * co->axis(), co->base_m, f, b));
    if (co->cap) {
      const Disc cap = capDisc(*co);
      out.push_back(flat(rim, rim * cap.normal, cap.center_m, f, b));
      closed = co->facing == Facing::Outward ? 1 : -1;
    }
  } else if (const auto* p = std::get_if<Paraboloid>(&c.shape)) {
    // The concave side looks out through the rim: vector area pi R^2 along the axis.
    const double rim = kPi * p->radius_m * p->radius_m;
    out.push_back(flat(area_m2(*p), -sign(p->facing) * rim * p->axis(), p->vertex_m, f, b));
  } else if (const auto* s = std::get_if<Sphere>(&c.shape)) {
    out.push_back({area_m2(*s), Vec3::Zero(), Vec3::Zero(), f, b});
    closed = s->facing == Facing::Outward ? 1 : -1;
  }
  return out;
}

void add(EmissionMoments& m, double weight, const Piece& p, double side) {
  m.area_m2 += weight * p.area_m2;
  m.vectorArea_m2 += (weight * side) * p.vectorArea_m2;
  m.moment_m3 += (weight * side) * p.moment_m3;
}

}  // namespace

void EmissionMoments::recoil(double power_W, const Rigid3& bodyFromComponent, const Vec3& centerOfMass_m, Vec3& force_N,
                             Vec3& torque_Nm) const {
  force_N.setZero();
  torque_Nm.setZero();
  if (!(power_W > 0.0) || !(area_m2 > 0.0)) return;
  const double scale = -(2.0 / 3.0) * power_W / kSpeedOfLight_mps / area_m2;  // [N / m^2]
  const Mat3 R = bodyFromComponent.linear();
  const Vec3 vectorArea_B = R * vectorArea_m2;
  // r_B = R r + t: integral r_B x n_B dA = R (integral r x n dA) + t x (R integral n dA).
  const Vec3 moment_B = R * moment_m3 + (bodyFromComponent.translation() - centerOfMass_m).cross(vectorArea_B);
  force_N = scale * vectorArea_B;
  torque_Nm = scale * moment_B;
}

EmissionMoments frontSides(const Component& c) {
  int closed = 0;
  EmissionMoments m;
  for (const Piece& p : piecesOf(c, closed)) add(m, 1.0, p, 1.0);
  return m;
}

EmissionMoments isothermalSides(const Component& c, const std::vector<Material>& materials) {
  int closed = 0;
  const std::vector<Piece> pieces = piecesOf(c, closed);
  const auto eps = [&](int material) { return materials[static_cast<std::size_t>(material)].infrared.emissivity.value_or(0.0); };
  EmissionMoments m;
  for (const Piece& p : pieces) {
    if (closed >= 0) add(m, eps(p.frontMaterial), p, 1.0);
    if (closed <= 0) add(m, eps(p.backMaterial), p, -1.0);
  }
  return m;
}

}  // namespace pixsrp::detail
