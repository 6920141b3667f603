#pragma once
// Embree side of the tracer (internal): RAII device and scenes, the spacecraft's surfaces as
// Embree geometry, articulated groups as instances, and the double-precision refinement of a hit.
#include <embree3/rtcore.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "pixsrp/geometry/shapes/disc.h"
#include "pixsrp/geometry/spacecraft.h"
#include "geometry/shapes/surface_part.h"
#include "trace/edge_ties.h"
#include "trace/outline.h"

namespace pixsrp::detail {

/// Owns an RTCDevice; Embree errors are recorded by the callback and thrown by check().
class EmbreeDevice {
 public:
  explicit EmbreeDevice(int threads);
  ~EmbreeDevice();
  EmbreeDevice(const EmbreeDevice&) = delete;
  EmbreeDevice& operator=(const EmbreeDevice&) = delete;

  RTCDevice get() const { return device_; }
  /// Throws std::runtime_error if Embree reported an error since the last call.
  void check(const char* during);

 private:
  static void onError(void* self, RTCError code, const char* message);
  RTCDevice device_ = nullptr;
  std::string lastError_;
};

/// Owns an RTCScene.
class EmbreeScene {
 public:
  EmbreeScene() = default;
  explicit EmbreeScene(RTCDevice device) : scene_(rtcNewScene(device)) {}
  ~EmbreeScene() {
    if (scene_) rtcReleaseScene(scene_);
  }
  EmbreeScene(EmbreeScene&& o) noexcept : scene_(o.scene_) { o.scene_ = nullptr; }
  EmbreeScene& operator=(EmbreeScene&& o) noexcept {
    std::swap(scene_, o.scene_);
    return *this;
  }
  RTCScene get() const { return scene_; }

 private:
  RTCScene scene_ = nullptr;
};

/// A hit rebuilt in double in the body frame.
struct SurfaceHit {
  double t = 0.0;
  Vec3 point_B;
  Vec3 frontNormal_B;  // unit: the surface's own (a triangle's plane)
  /// On a smooth surface of a mesh (OutlineMesh::smoothOf): the normal interpolated from its
  /// corners, unit, on the front side; else frontNormal_B.
  Vec3 shadingNormal_B;
  bool smooth = false;
};

struct TrianglePlane {
  Vec3 normal;    // unit front normal
  double offset;  // normal . x on the plane
};

/// What refining a hit on one triangle of a smooth surface needs (RayScene::smoothTriangle): its
/// plane, barycentric map and corner normals, in the component's frame.
struct SmoothTriangle {
  TrianglePlane plane;
  OutlineMesh::Barycentric barycentric;
  Vec3 cornerNormal[3];  // unit, front side

  /// The hit of the ray (origin, dir) on the triangle's plane, with the normal interpolated at it;
  /// point_B is the hit point in the frame the triangle is given in. RayScene::refine strikes a
  /// smooth triangle with this arithmetic; the facet tally's lanes (smooth_strikes.cpp) restate
  /// it component by component, bit for bit (SmoothStrikes.EveryLaneIsOnePixelsStrikeBitForBit):
  /// a change here is a change there.
  SurfaceHit strike(const Vec3& origin, const Vec3& dir) const {
    SurfaceHit h;
    h.t = (plane.offset - plane.normal.dot(origin)) / plane.normal.dot(dir);
    h.frontNormal_B = plane.normal;
    h.shadingNormal_B = plane.normal;
    // Barycentric weights of the hit point in the triangle, then its corners' normals.
    const Vec3 q = origin + h.t * dir - barycentric.corner0;
    const double w1 = std::clamp(barycentric.toCorner1.dot(q), 0.0, 1.0), w2 = std::clamp(barycentric.toCorner2.dot(q), 0.0, 1.0 - w1);
    const Vec3 n = (1.0 - w1 - w2) * cornerNormal[0] + w1 * cornerNormal[1] + w2 * cornerNormal[2];
    if (n.squaredNorm() > 0.0) {
      h.shadingNormal_B = n.normalized();
      h.smooth = true;
    }
    h.point_B = origin + h.t * dir;
    return h;
  }
};

/// What Embree's callbacks of one user geometry need: its parts, and the shift of the frame Embree
/// traverses in.
struct UserGeometry {
  const SurfacePart* parts;
  Vec3 sceneOrigin_B;
};

/// The spacecraft as Embree sees it. Embree geometry ID = component index. Components fixed to the
/// body are in the top scene. An articulated group of triangle meshes only is flattened: its
/// meshes are in the top scene too, their vertices posed in double by setPose, so that Embree
/// traverses one level (an instance costs its rays a transform and a second traversal). A group
/// with a curved part, or of more than 4 096 triangles (rebuilt at every pose), stays a child
/// scene, instance `components.size() + k` of the top scene for
/// articulation k. Either way a hit on an articulated component is reported as that instance
/// (hitInstance), so that the tracer's bookkeeping does not depend on which it was.
class RayScene {
 public:
  /// `outlines` (one per component, outlineOf), when given, supply the smooth surfaces' corner
  /// normals: refine() then interpolates them. Without, every triangle is struck flat.
  /// `robust` = false leaves out Embree's robust mode (for the bench's plain-loop yardstick only:
  /// without it rays slip through shared edges).
  RayScene(const Spacecraft& craft, int threads, const std::vector<OutlineMesh>* outlines = nullptr, bool robust = true);
  ~RayScene();
  RayScene(const RayScene&) = delete;
  RayScene& operator=(const RayScene&) = delete;

  /// Sets every articulation's body-from-group transform and commits the top scene.
  void setPose(const std::vector<Rigid3>& bodyFromGroup);

  RTCScene top() const { return top_.get(); }
  /// Whether this machine's Embree traverses 8-ray packets natively and not 16-ray ones (no
  /// AVX-512): the tracer then casts its 16-ray primary packets as two 8-ray ones (primary_cast.h).
  bool castsHalves() const { return castsHalves_; }
  /// The instance ID a hit on component `geomID` stands for: `components.size() + k` for a
  /// component of articulation k, whether flattened or instanced; `embreeInstID` (invalid) for
  /// one fixed to the body.
  unsigned hitInstance(unsigned embreeInstID, unsigned geomID) const {
    return embreeInstID != RTC_INVALID_GEOMETRY_ID ? embreeInstID : flatInstance_[geomID];
  }
  const Spacecraft& craft() const { return craft_; }
  /// Where each component's own frame is in B for the present pose.
  const std::vector<Rigid3>& bodyFromComponent() const { return bodyFromComponent_; }
  /// Bounds of the posed spacecraft in B.
  const Bounds3& posedBounds() const { return posedBounds_; }
  /// Where the frame Embree traverses in has its origin, in B (the centre of the model's bounds):
  /// rays are given to Embree from `origin_B - sceneOrigin_B()`.
  const Vec3& sceneOrigin_B() const { return sceneOrigin_B_; }
  /// Distance a secondary ray's origin is pushed off the surface: above the float error of
  /// Embree's traversal for a model of this size, far below any feature of it.
  double launchOffset_m() const { return launchOffset_m_; }

  /// The hit Embree reported (found in float at ray parameter tHint), recomputed in double along the
  /// double ray.
  SurfaceHit refine(unsigned instID, unsigned geomID, unsigned primID, double tHint, const Vec3& origin_B,
                    const Vec3& dir_B) const;
  /// Whether some component is a closed mesh whose edge ties settleTie() settles (outlines given).
  bool settlesTies() const { return ties_.any(); }
  /// Whether component geomID is one.
  bool settlesTiesOf(unsigned geomID) const { return ties_.closed(geomID); }
  /// Whether some articulation stays an instance (hits through it report Ng in its frame).
  bool instances() const {
    return std::any_of(instances_.begin(), instances_.end(), [](RTCGeometry g) { return g != nullptr; });
  }
  /// The triangle of component geomID (a closed mesh; hit through instance instID, hitInstance)
  /// that the ray (origin_B, unit dir_B) enters by where Embree reported triangle primID
  /// (EdgeTies::settle, up to a launch offset of float error).
  unsigned settleTie(unsigned instID, unsigned geomID, unsigned primID, const Vec3& origin_B, const Vec3& dir_B) const;
  /// One hit for refineAll: refine()'s arguments.
  struct HitQuery {
    unsigned instID, geomID, primID;
    double tHint;
    Vec3 origin_B, dir_B;
  };
  /// refine() of each of `n` hits (n <= 16, a packet's), into out[0 .. n-1], bit for bit: the
  /// sides of curved primitives fixed to the body refined together, lane against lane
  /// (quadric_lanes.h), the rest one by one.
  void refineAll(const HitQuery* hits, int n, SurfaceHit* out) const;
  /// refine()'s point of hits on one flat surface, rays along one direction: the plane and the
  /// direction in its frame set up once, then each hit in a dot product, a division and a
  /// multiply-add (after taking the ray's origin into the group's frame, for a component of an
  /// articulation), the same arithmetic as refine() (the same bits). For a flat triangle or a
  /// disc or ring; `form` None for anything else (refine() it).
  struct FlatRefinement {
    enum class Form : unsigned char { None, Triangle, Disc };
    Form form = Form::None;
    bool inGroup = false;  // the surface is an articulation's, in its group's frame
    Rigid3 groupFromBody;  // (read only inGroup)
    Vec3 normal = Vec3::Zero(), center_m = Vec3::Zero();  // in the surface's frame (the disc's centre)
    double offset = 0.0;  // the triangle's plane: normal . x = offset
    double denom = 0.0;   // normal . the direction, in the surface's frame
    /// refine(..., tHint, origin_B, dir_B).point_B (form not None; dir_B the direction set up).
    Vec3 point_B(const Vec3& origin_B, const Vec3& dir_B, double tHint) const {
      const double t = inGroup ? tFrom(groupFromBody * origin_B, tHint) : tFrom(origin_B, tHint);
      return origin_B + t * dir_B;
    }
    /// The ray parameter from `origin` in the surface's frame.
    double tFrom(const Vec3& origin, double tHint) const {
      return form == Form::Triangle ? (offset - normal.dot(origin)) / denom : discPlaneT(normal, center_m, origin, denom, tHint);
    }
  };
  /// The FlatRefinement of triangle or part primID of component geomID (hit through instance
  /// instID) for rays along dir_B.
  FlatRefinement flatRefinement(unsigned instID, unsigned geomID, unsigned primID, const Vec3& dir_B) const;
  /// Triangle `primID` of mesh component `geomID`, on a smooth surface (OutlineMesh::smoothOf;
  /// outlines given), for SmoothTriangle::strike in the component's frame: the body frame for a
  /// component fixed to the body (hitInstance invalid).
  SmoothTriangle smoothTriangle(unsigned geomID, unsigned primID) const;
  /// Whether part primID of component geomID, a curved shape, is flat (a disc or a ring: one
  /// normal for all its hits).
  bool flatPart(unsigned geomID, unsigned primID) const { return std::holds_alternative<Disc>(parts_[geomID][primID].surface); }
  /// The parts of component geomID (a curved shape's; none for a mesh), in its own frame.
  const std::vector<SurfacePart>& parts(unsigned geomID) const { return parts_[geomID]; }

 private:
  void addGeometry(RTCScene scene, int componentIndex);
  /// An articulated mesh in the top scene: its Embree geometry and vertex buffer.
  struct FlatComponent {
    int component;
    RTCGeometry geometry;
    float* vertices;
  };
  /// Writes the vertices of `f`, posed by `sceneFromGroup`, into its Embree buffer.
  void poseFlat(const FlatComponent& f, const Rigid3& sceneFromGroup);
  /// A direction in B turned into articulation k's frame (k: the instance's index past the
  /// components; refine, settleTie, flatRefinement). Points go by groupFromBody_[k].
  Vec3 dirInGroup(std::size_t k, const Vec3& dir_B) const { return bodyFromGroup_[k].linear().transpose() * dir_B; }
  /// refine() in the frame the component is written in.
  SurfaceHit refineLocal(unsigned geomID, unsigned primID, double tHint, const Vec3& origin, const Vec3& dir) const;

  const Spacecraft& craft_;
  const std::vector<OutlineMesh>* outlines_;
  EmbreeDevice device_;
  EmbreeScene top_;
  std::vector<EmbreeScene> groups_;
  std::vector<RTCGeometry> instances_;             // per articulation; null where flattened
  std::vector<FlatComponent> flat_;
  std::vector<unsigned> flatInstance_;              // per component: hitInstance of a flattened one, else invalid
  std::vector<Rigid3> bodyFromGroup_;
  std::vector<Rigid3> groupFromBody_;
  std::vector<Rigid3> bodyFromComponent_;
  std::vector<Bounds3> groupBounds_;
  std::vector<std::vector<TrianglePlane>> planes_;  // per component, per triangle
  std::vector<std::vector<SurfacePart>> parts_;    // per component, per part of an analytic shape
  std::vector<UserGeometry> userGeometry_;          // per component, handed to Embree
  EdgeTies ties_;                                   // (outlines given)
  bool robust_ = true;
  bool castsHalves_ = false;
  Vec3 sceneOrigin_B_ = Vec3::Zero();
  Bounds3 staticBounds_;
  Bounds3 posedBounds_;
  double launchOffset_m_ = 0.0;
};

}  // namespace pixsrp::detail
