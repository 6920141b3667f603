#include "trace/surface_emission.h"

#include <numbers>

#include "geometry/mesh_checks.h"
#include "pixsrp/constants.h"

namespace pixsrp::detail {
namespace {

constexpr double kPi = std::numbers::pi;

using Piece = SurfacePiece;

Piece flat(double area, const Vec3& vectorArea, const Vec3& point, int front, int back, int part, std::size_t triangle = 0) {
  return {area, vectorArea, point.cross(vectorArea), front, back, part, triangle};
}

void add(EmissionMoments& m, double weight, const Piece& p, double side) {
  m.area_m2 += weight * p.area_m2;
  m.vectorArea_m2 += (weight * side) * p.vectorArea_m2;
  m.moment_m3 += (weight * side) * p.moment_m3;
}

}  // namespace

EmissionMoments momentsOf(const std::vector<SurfacePiece>& pieces, const std::vector<EmittingSide>& sides) {
  EmissionMoments m;
  for (const EmittingSide& s : sides) add(m, s.weight, pieces[s.piece], s.side);
  return m;
}

std::vector<SurfacePiece> surfacePieces(const Component& c, int& closed) {
  std::vector<Piece> out;
  const int f = c.frontMaterial, b = c.backMaterial;
  closed = 0;
  if (const auto* mesh = std::get_if<TriangleMesh>(&c.shape)) {
    for (std::size_t t = 0; t < mesh->size(); ++t) {
      const Vec3 va = 0.5 * mesh->areaNormal(t);
      const Vec3 centroid = (mesh->vertex(t, 0) + mesh->vertex(t, 1) + mesh->vertex(t, 2)) / 3.0;
      out.push_back(flat(va.norm(), va, centroid, c.materialOf(t, true), c.materialOf(t, false), -1, t));
    }
    const MeshFindings m = checkMesh(*mesh, false);
    if (m.closed) closed = m.inward ? -1 : 1;
  } else if (const auto* d = std::get_if<Disc>(&c.shape)) {
    const double a = area_m2(*d);
    out.push_back(flat(a, a * d->normal, d->center_m, f, b, 0));
  } else if (const auto* cy = std::get_if<Cylinder>(&c.shape)) {
    out.push_back({partArea_m2(*cy, 0), Vec3::Zero(), Vec3::Zero(), f, b, 0, 0});  // two opposite rims
    for (int part = 1; part < partCount(*cy); ++part) {
      const Disc cap = capDisc(*cy, part);
      const double a = area_m2(cap);
      out.push_back(flat(a, a * cap.normal, cap.center_m, f, b, part));
    }
    if (cy->caps) closed = cy->facing == Facing::Outward ? 1 : -1;
  } else if (const auto* co = std::get_if<Cone>(&c.shape)) {
    // The side's one rim is the base circle; its outward side has the vector area of the base
    // seen from the apex.
    const double rim = kPi * co->radius_m * co->radius_m;
    out.push_back(flat(partArea_m2(*co, 0), sign(co->facing) * rim * co->axis(), co->base_m, f, b, 0));
    if (co->cap) {
      const Disc cap = capDisc(*co);
      out.push_back(flat(rim, rim * cap.normal, cap.center_m, f, b, 1));
      closed = co->facing == Facing::Outward ? 1 : -1;
    }
  } else if (const auto* p = std::get_if<Paraboloid>(&c.shape)) {
    // The concave side looks out through the rim: vector area pi R^2 along the axis.
    const double rim = kPi * p->radius_m * p->radius_m;
    out.push_back(flat(area_m2(*p), -sign(p->facing) * rim * p->axis(), p->vertex_m, f, b, 0));
  } else if (const auto* s = std::get_if<Sphere>(&c.shape)) {
    out.push_back({area_m2(*s), Vec3::Zero(), Vec3::Zero(), f, b, 0, 0});
    closed = s->facing == Facing::Outward ? 1 : -1;
  }
  return out;
}

std::vector<EmittingSide> isothermalSideList(const std::vector<SurfacePiece>& pieces, int closed, const std::vector<Material>& materials) {
  const auto eps = [&](int material) { return materials[static_cast<std::size_t>(material)].infrared.emissivity.value_or(0.0); };
  std::vector<EmittingSide> out;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    if (closed >= 0) out.push_back({i, 1.0, eps(pieces[i].frontMaterial)});
    if (closed <= 0) out.push_back({i, -1.0, eps(pieces[i].backMaterial)});
  }
  return out;
}

std::vector<EmittingSide> frontSideList(const std::vector<SurfacePiece>& pieces) {
  std::vector<EmittingSide> out;
  for (std::size_t i = 0; i < pieces.size(); ++i) out.push_back({i, 1.0, 1.0});
  return out;
}

void EmissionMoments::recoil(double power_W, const Rigid3& bodyFromComponent, const Vec3& centerOfMass_m, Vec3& force_N,
                             Vec3& torque_Nm) const {
  force_N.setZero();
  torque_Nm.setZero();
  if (power_W == 0.0 || !(area_m2 > 0.0)) return;  // (negative power: a derivative's)
  const double scale = -(2.0 / 3.0) * power_W / kSpeedOfLight_mps / area_m2;  // [N / m^2]
  const Mat3 R = bodyFromComponent.linear();
  const Vec3 vectorArea_B = R * vectorArea_m2;
  // r_B = R r + t: integral r_B x n_B dA = R (integral r x n dA) + t x (R integral n dA).
  const Vec3 moment_B = R * moment_m3 + (bodyFromComponent.translation() - centerOfMass_m).cross(vectorArea_B);
  force_N = scale * vectorArea_B;
  torque_Nm = scale * moment_B;
}

}  // namespace pixsrp::detail
