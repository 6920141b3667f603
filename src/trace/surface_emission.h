#pragma once
// Lambertian emission summed over a component's surfaces without occlusion (internal): the
// recoil of isothermal re-radiation and of a Lambertian radiator. Power Q leaving sides that
// share it as weight w x area has the recoil
//   F = -(2/3) (Q / c) (sum w integral n dA) / (sum w A),
//   T = -(2/3) (Q / c) (sum w integral (r - r_cm) x n dA) / (sum w A),
// so three moments of the sides, taken once in the component's frame, give both for any pose.
// On a surface of revolution, integral n dA depends only on the rims (it is the vector area
// (1/2) loop r x dl) and integral r x n dA = p x integral n dA for any point p of the axis:
// exact for every native primitive, not a tessellation.
#include <vector>

#include "pixsrp/geometry/spacecraft.h"

namespace pixsrp::detail {

/// One piece of a component's surface as seen from its front: a mesh triangle or a part of a
/// curved shape, with its area, vector area and moment.
struct SurfacePiece {
  double area_m2;
  Vec3 vectorArea_m2, moment_m3;
  int frontMaterial, backMaterial;
  int part;              // of a curved shape (SurfacePart order), -1 for a triangle
  std::size_t triangle;  // of a mesh
};

/// The pieces of a component, and whether it is closed with its fronts outside (+1), inside (-1),
/// or open (0).
std::vector<SurfacePiece> surfacePieces(const Component& c, int& closed);

/// A piece's emitting side and its weight: the front (+1) or back (-1) with weight w (emissivity,
/// or 1).
struct EmittingSide {
  std::size_t piece;
  double side, weight;
};
/// The sides isothermalSides and frontSides sum over.
std::vector<EmittingSide> isothermalSideList(const std::vector<SurfacePiece>& pieces, int closed, const std::vector<Material>& materials);
std::vector<EmittingSide> frontSideList(const std::vector<SurfacePiece>& pieces);

/// Weighted moments of some sides of a component, in its own frame (articulation angle 0).
struct EmissionMoments {
  double area_m2 = 0.0;              // sum w A
  Vec3 vectorArea_m2 = Vec3::Zero(); // sum w integral n dA, n the emitting side's outward normal
  Vec3 moment_m3 = Vec3::Zero();     // sum w integral r x n dA

  /// Recoil of `power_W` leaving these sides, the component posed by `bodyFromComponent`;
  /// torque about `centerOfMass_m`. Zero power or area give zero; linear in the power (a
  /// derivative's may be negative).
  void recoil(double power_W, const Rigid3& bodyFromComponent, const Vec3& centerOfMass_m, Vec3& force_N, Vec3& torque_Nm) const;
};

/// The moments of `sides` of `pieces`: a Lambertian radiator's front sides (frontSideList), or
/// the sides an isothermal component radiates from, weighted by emissivity (isothermalSideList:
/// both sides of an open surface, the outer side only of a closed one, whose inner sides see only
/// each other).
EmissionMoments momentsOf(const std::vector<SurfacePiece>& pieces, const std::vector<EmittingSide>& sides);

}  // namespace pixsrp::detail
