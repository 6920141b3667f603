#include "trace/surface_sampler.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace pixsrp::detail {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

/// Two unit vectors completing `a` to a right-handed frame.
void frameOf(const Vec3& a, Vec3& e1, Vec3& e2) {
  e1 = a.unitOrthogonal();
  e2 = a.cross(e1);
}

Vec3 around(const Vec3& centre, const Vec3& a, double radius, double phi) {
  Vec3 e1, e2;
  frameOf(a, e1, e2);
  return centre + radius * (std::cos(phi) * e1 + std::sin(phi) * e2);
}

/// Uniform on a disc or ring; the front normal is the disc's.
Vec3 onDisc(const Disc& d, double u, double v) {
  const double r2 = d.innerRadius_m * d.innerRadius_m + u * (d.radius_m * d.radius_m - d.innerRadius_m * d.innerRadius_m);
  return around(d.center_m, d.normal, std::sqrt(r2), kTwoPi * v);
}

}  // namespace

SurfaceSampler::SurfaceSampler(const Component& c, std::vector<SurfacePiece> pieces, const std::vector<EmittingSide>& sides)
    : component_(&c), pieces_(std::move(pieces)) {
  double sum = 0.0;
  for (const EmittingSide& s : sides) {
    if (!(s.weight > 0.0)) continue;
    sides_.push_back(s);
    sum += s.weight * pieces_[s.piece].area_m2;
    cdf_.push_back(sum);
    area_m2_ += pieces_[s.piece].area_m2;
  }
}

SideSample SurfaceSampler::sample(double u1, double u2) const {
  // The side: the first whose cumulative weight exceeds u1 x total; u1 is then reused, rescaled
  // within that side, as the first coordinate on it.
  const double target = u1 * cdf_.back();
  const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(std::upper_bound(cdf_.begin(), cdf_.end(), target) - cdf_.begin()),
                                              cdf_.size() - 1);
  const double lo = k ? cdf_[k - 1] : 0.0;
  const double u = std::clamp((target - lo) / (cdf_[k] - lo), 0.0, std::nextafter(1.0, 0.0));
  const EmittingSide& side = sides_[k];
  const SurfacePiece& piece = pieces_[side.piece];
  const Shape& shape = component_->shape;
  SideSample s{Vec3::Zero(), Vec3::UnitZ(), 1.0};
  if (const auto* mesh = std::get_if<TriangleMesh>(&shape)) {
    const double r = std::sqrt(u);  // uniform on the triangle
    const Vec3 a = mesh->vertex(piece.triangle, 0), b = mesh->vertex(piece.triangle, 1), c = mesh->vertex(piece.triangle, 2);
    s.point_m = (1.0 - r) * a + r * (1.0 - u2) * b + r * u2 * c;
    s.normal = frontNormal(*mesh, piece.triangle);
  } else if (const auto* d = std::get_if<Disc>(&shape)) {
    s.point_m = onDisc(*d, u, u2);
    s.normal = d->normal;
  } else if (const auto* cy = std::get_if<Cylinder>(&shape)) {
    if (piece.part == 0) {
      s.point_m = around(cy->base_m + u * (cy->top_m - cy->base_m), cy->axis(), cy->radius_m, kTwoPi * u2);
      s.normal = frontNormal(*cy, 0, s.point_m);
    } else {
      const Disc cap = capDisc(*cy, piece.part);
      s.point_m = onDisc(cap, u, u2);
      s.normal = cap.normal;
    }
  } else if (const auto* co = std::get_if<Cone>(&shape)) {
    if (piece.part == 0) {
      const double t = std::sqrt(u);  // from the apex: the side's area grows as t^2
      s.point_m = around(co->apex_m + t * (co->base_m - co->apex_m), co->axis(), t * co->radius_m, kTwoPi * u2);
      s.normal = frontNormal(*co, 0, s.point_m);
    } else {
      const Disc cap = capDisc(*co);
      s.point_m = onDisc(cap, u, u2);
      s.normal = cap.normal;
    }
  } else if (const auto* p = std::get_if<Paraboloid>(&shape)) {
    // z = h rho^2 / R^2: uniform in rho^2 is uniform in projected area; the surface element is
    // sqrt(1 + (2 h rho / R^2)^2) times it, whose mean over the dish is area / (pi R^2).
    const double R = p->radius_m, h = p->depth_m(), rho = R * std::sqrt(u);
    s.point_m = around(p->vertex_m + (h * u) * p->axis(), p->axis(), rho, kTwoPi * u2);
    s.normal = frontNormal(*p, 0, s.point_m);
    const double slope = 2.0 * h * rho / (R * R);
    s.weight = std::sqrt(1.0 + slope * slope) * std::numbers::pi * R * R / pixsrp::area_m2(*p);
  } else if (const auto* sp = std::get_if<Sphere>(&shape)) {
    const double z = 2.0 * u - 1.0;  // Archimedes: uniform in z is uniform in area
    const Vec3 a = Vec3::UnitZ();
    s.point_m = around(sp->center_m + sp->radius_m * z * a, a, sp->radius_m * std::sqrt(std::max(0.0, 1.0 - z * z)), kTwoPi * u2);
    s.normal = frontNormal(*sp, 0, s.point_m);
  }
  s.normal *= side.side;
  return s;
}

}  // namespace pixsrp::detail
