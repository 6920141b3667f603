#pragma once
// Where a component's projected image can change abruptly (internal): the edges the adaptive pixel
// array must refine along. A triangle mesh's feature edges are its boundary edges and the edges
// between triangles that are neither one flat, one-material facet nor one smooth surface (a crease
// of at most Component::smoothAngle_deg, one material: counted, as a curved shape's edges are,
// only where it lies on the contour for the Sun direction at hand); a curved shape is handled through
// a fine tessellation of it, whose boundary edges (rims) always count and whose other edges count
// when they lie on the contour for the Sun direction at hand (adjacent triangles facing opposite
// ways along it). `margin_m` bounds how far the tessellated outline lies from the true one.
#include <array>
#include <cstdint>
#include <vector>

#include "pixsrp/trace/optics.h"
#include "pixsrp/geometry/spacecraft.h"

namespace pixsrp::detail {

struct OutlineMesh {
  struct Edge {
    std::uint32_t a, b;   // vertices
    std::int32_t t0, t1;  // adjacent triangles; t1 = -1 on a boundary
    bool always;          // a boundary, a crease or a material change: refined from every direction
    bool smooth = false;  // a smooth crease of a mesh: refined where it lies on the contour
  };
  std::vector<Vec3> vertices_m;  // in the component's own frame, welded
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<Vec3> normals;     // unit, per triangle
  std::vector<Edge> edges;
  /// Per triangle of a mesh component: the flat one-material facet it belongs to (the smallest
  /// triangle index in it). Empty for curved shapes, whose primitives are their parts.
  std::vector<std::uint32_t> facetOf;
  /// Per triangle of a mesh with smooth creases: the smooth surface it belongs to (the smallest
  /// triangle index in it), or -1 where it is a flat facet bounded by sharp edges. Empty when the
  /// mesh has no smooth crease. A smooth surface's triangles are struck as a curved shape's parts:
  /// with the normal interpolated from `shadingNormals` (per corner: `cornerNormalOf`), and
  /// refined by the force tolerance.
  std::vector<std::int32_t> smoothOf;
  std::vector<std::array<std::uint32_t, 3>> cornerNormalOf;
  std::vector<Vec3> shadingNormals;  // unit, in the component's own frame
  /// Per triangle of a smooth surface: the barycentric weights of corners 1 and 2 at a point p of
  /// its plane are toCorner1 . (p - corner0) and toCorner2 . (p - corner0).
  struct Barycentric {
    Vec3 corner0, toCorner1, toCorner2;
  };
  std::vector<Barycentric> barycentric;
  double margin_m = 0.0;
  bool curved = false;
  /// Every edge between exactly two triangles: the surface encloses a volume, and outwardSign
  /// (+1 or -1) turns the triangles' front normals outward.
  bool closed = false;
  double outwardSign = 1.0;

  /// A flat facet of a mesh that reflects specularly on at least one side: what is seen in it
  /// changes along the mirror images of every outline edge (Footprint marks those too).
  struct Mirror {
    Vec3 normal;    // unit front normal
    double offset;  // normal . x on the plane
    bool frontSpecular, backSpecular;
    Bounds3 bounds;
    std::vector<std::uint32_t> vertices;  // of its triangles, each once
  };
  std::vector<Mirror> mirrors;
  std::vector<std::int32_t> mirrorOf;  // per triangle: its mirror, or -1
  /// A closed convex mesh cannot be struck by light it reflects itself (checked up to
  /// kConvexCheckTriangles triangles; larger meshes count as not convex).
  bool convex = false;
  /// Per triangle of a smooth surface (empty when there is none, or when the mesh has more than
  /// kConvexCheckTriangles triangles): bit 0 when no vertex of the mesh lies in front of the
  /// triangle's plane, bit 1 when none lies behind it. Light that side reflects strictly away from
  /// that plane cannot strike the mesh again: the outer side of a dish, a nozzle or an open tube.
  std::vector<std::uint8_t> supports;
  static constexpr std::uint8_t kSupportsFront = 1, kSupportsBack = 2;
  /// A mesh with smooth surfaces that is the graph of a function over the plane normal to `axis`,
  /// on a convex domain: every triangle faces along `axis`, and its one boundary loop projects to
  /// a convex polygon. `slope` bounds the rise of the surface over the plane per unit of distance
  /// in it (the tangent of its steepest triangle's tilt). A ray leaving the surface that rises (or
  /// falls) over the plane faster than `slope` cannot strike it again: the inside of a dish.
  struct HeightField {
    bool valid = false;
    Vec3 axis = Vec3::UnitZ();  // unit, in the component's own frame
    double slope = 0.0;
    /// +1 when the whole mesh lies on or in front of every triangle's front plane (a bowl opening
    /// along `axis`: the surface is a convex function over the plane), -1 when on or behind every
    /// one (a bowl opening against it), 0 otherwise or when not checked (more than
    /// kConvexCheckTriangles triangles). Light leaving a bowl's inside cannot strike it again if it
    /// passes above the rim where it crosses it (the height along the ray is then convex).
    int bowl = 0;
    /// The boundary loop's edges, for that test: their ends (vertices), the outward normal of
    /// their projection on the plane (unit, normal to `axis`, in the component's frame), and the
    /// steepest rise per unit distance over the plane of the triangle they bound.
    struct Rim {
      std::uint32_t a, b;
      Vec3 outward;
      double slope;
    };
    std::vector<Rim> rim;
  };
  HeightField heightField;
};

inline constexpr std::size_t kConvexCheckTriangles = 8192;

/// Segments around each circle of the tessellation a curved shape's outline is taken from.
inline constexpr int kOutlineSegments = 128;

/// Every outline's vertices placed in B (`bodyFromComponent[c]` for component c): computed once per
/// direction for the footprint and the mirror test.
std::vector<std::vector<Vec3>> posedVertices(const std::vector<OutlineMesh>& outlines, const std::vector<Rigid3>& bodyFromComponent);

/// `optics`: of the spacecraft's materials, by index, to find the mirrors.
OutlineMesh outlineOf(const Component& component, const std::vector<Optics>& optics);

/// `outline` (of `component`) with its mirrors found again for other optics; its geometry is
/// kept, so its posed vertices are those of the original.
OutlineMesh withMirrorsFor(OutlineMesh outline, const Component& component, const std::vector<Optics>& optics);

}  // namespace pixsrp::detail
