#include "pixsrp/geometry/silhouette.h"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <stdexcept>
#include <vector>

#include "pixsrp/geometry/articulation.h"

namespace pixsrp {
namespace {

using K = CGAL::Exact_predicates_exact_constructions_kernel;
using Point2 = K::Point_2;
using Polygon2 = CGAL::Polygon_2<K>;
using PolygonSet = CGAL::Polygon_set_2<K>;

}  // namespace

double silhouetteArea_m2(const Spacecraft& craft, const Vec3& sun_B) {
  if (!sun_B.allFinite() || sun_B.norm() < 1e-12) throw std::invalid_argument("the Sun direction must be a non-zero vector");
  const Vec3 s = sun_B.normalized();
  const Vec3 e1 = s.unitOrthogonal(), e2 = s.cross(e1);
  const std::vector<Rigid3> pose = poseFor(craft, s);
  std::vector<Polygon2> faces;
  for (const Component& c : craft.components) {
    const auto* mesh = std::get_if<TriangleMesh>(&c.shape);
    if (!mesh) throw std::invalid_argument("the silhouette oracle needs a polyhedral model: component '" + c.name + "' is a " + c.kind);
    const Rigid3 xf = c.articulation < 0 ? Rigid3::Identity() : pose[static_cast<std::size_t>(c.articulation)];
    for (std::size_t t = 0; t < mesh->size(); ++t) {
      Polygon2 p;
      for (int k = 0; k < 3; ++k) {
        const Vec3 v = xf * mesh->vertex(t, k);
        p.push_back(Point2(v.dot(e1), v.dot(e2)));
      }
      const CGAL::Orientation o = p.orientation();
      if (o == CGAL::COLLINEAR) continue;  // edge-on: no area
      if (o == CGAL::CLOCKWISE) p.reverse_orientation();
      faces.push_back(std::move(p));
    }
  }
  PolygonSet shadow;
  shadow.join(faces.begin(), faces.end());
  std::vector<CGAL::Polygon_with_holes_2<K>> pieces;
  shadow.polygons_with_holes(std::back_inserter(pieces));
  K::FT area = 0;
  for (const auto& piece : pieces) {
    area += piece.outer_boundary().area();
    for (auto hole = piece.holes_begin(); hole != piece.holes_end(); ++hole) area += hole->area();  // holes run clockwise
  }
  return CGAL::to_double(area);
}

}  // namespace pixsrp
