#include "trace/embree_scene.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <stdexcept>

#include "geometry/shapes/part_hit_lanes.h"
#include "geometry/shapes/quadric_lanes.h"

namespace pixsrp::detail {

EmbreeDevice::EmbreeDevice(int threads) {
  const std::string config = threads > 0 ? fmt::format("threads={}", threads) : std::string();
  device_ = rtcNewDevice(config.c_str());
  if (!device_) throw std::runtime_error(fmt::format("Embree: cannot create a device ({})", static_cast<int>(rtcGetDeviceError(nullptr))));
  rtcSetDeviceErrorFunction(device_, &EmbreeDevice::onError, this);
}

EmbreeDevice::~EmbreeDevice() { rtcReleaseDevice(device_); }

void EmbreeDevice::onError(void* self, RTCError code, const char* message) {
  static_cast<EmbreeDevice*>(self)->lastError_ = fmt::format("code {}: {}", static_cast<int>(code), message ? message : "");
}

void EmbreeDevice::check(const char* during) {
  if (lastError_.empty()) return;
  const std::string error = std::move(lastError_);
  lastError_.clear();
  throw std::runtime_error(fmt::format("Embree error while {}: {}", during, error));
}

namespace {

// ---- Analytic surfaces as Embree user geometry: intersected in double from the float ray. ----

void boundsOf(const RTCBoundsFunctionArguments* args) {
  const auto& user = *static_cast<const UserGeometry*>(args->geometryUserPtr);
  Bounds3 b = user.parts[args->primID].bounds;
  b.lo -= user.sceneOrigin_B, b.hi -= user.sceneOrigin_B;
  const double pad = 1e-6 * (b.diagonal().norm() + b.hi.cwiseAbs().maxCoeff() + b.lo.cwiseAbs().maxCoeff());
  RTCBounds* out = args->bounds_o;
  out->lower_x = static_cast<float>(b.lo.x() - pad), out->lower_y = static_cast<float>(b.lo.y() - pad);
  out->lower_z = static_cast<float>(b.lo.z() - pad), out->upper_x = static_cast<float>(b.hi.x() + pad);
  out->upper_y = static_cast<float>(b.hi.y() + pad), out->upper_z = static_cast<float>(b.hi.z() + pad);
}

/// Tests rays first .. first + n - 1 (n <= 16) of the N that Embree hands a callback against
/// `part`, lane against lane (part_hit_lanes.h); the answers are in `lanes`.
void intersectLanes(const SurfacePart& part, const Vec3& shift_B, RTCRayN* ray, unsigned N, unsigned first, int n, PartRayLanes& lanes) {
  lanes.originX = &RTCRayN_org_x(ray, N, first), lanes.originY = &RTCRayN_org_y(ray, N, first), lanes.originZ = &RTCRayN_org_z(ray, N, first);
  lanes.dirX = &RTCRayN_dir_x(ray, N, first), lanes.dirY = &RTCRayN_dir_y(ray, N, first), lanes.dirZ = &RTCRayN_dir_z(ray, N, first);
  lanes.tMin = &RTCRayN_tnear(ray, N, first), lanes.tMax = &RTCRayN_tfar(ray, N, first);
  lanes.shift_B = shift_B;
  if (const auto* q = std::get_if<AxialQuadric>(&part.surface))
    intersectSideLanes(*q, n, lanes);
  else
    intersectDiscLanes(std::get<Disc>(part.surface), n, lanes);
}

// Embree hands a callback the rays that reached one part, N at a time (8 or 16 from a packet, 1
// from a single ray), with their valid flags; they are tested 16 at a time, each ray as the
// scalar intersect() would test it, and only the valid ones answered.
void intersectN(const RTCIntersectFunctionNArguments* args) {
  const auto& user = *static_cast<const UserGeometry*>(args->geometryUserPtr);
  const SurfacePart& part = user.parts[args->primID];
  RTCRayN* ray = RTCRayHitN_RayN(args->rayhit, args->N);
  RTCHitN* hit = RTCRayHitN_HitN(args->rayhit, args->N);
  const unsigned n = args->N;
  PartRayLanes lanes;
  for (unsigned first = 0; first < n; first += PartRayLanes::kLanes) {
    const int count = static_cast<int>(std::min<unsigned>(PartRayLanes::kLanes, n - first));
    // (The ray is in the recentred frame Embree sees; the part is where the file put it.)
    intersectLanes(part, user.sceneOrigin_B, ray, n, first, count, lanes);
    for (int k = 0; k < count; ++k) {
      const unsigned i = first + static_cast<unsigned>(k);
      if (args->valid[i] == 0 || !lanes.hit(k)) continue;
      RTCRayN_tfar(ray, n, i) = static_cast<float>(lanes.t[k]);
      // The tracer takes the normal from its own double-precision refinement, never from Embree,
      // so Ng is only a placeholder facing the ray: no normal is computed for the many hits that
      // a nearer one later replaces.
      RTCHitN_Ng_x(hit, n, i) = -RTCRayN_dir_x(ray, n, i);
      RTCHitN_Ng_y(hit, n, i) = -RTCRayN_dir_y(ray, n, i);
      RTCHitN_Ng_z(hit, n, i) = -RTCRayN_dir_z(ray, n, i);
      RTCHitN_u(hit, n, i) = 0.0f;
      RTCHitN_v(hit, n, i) = 0.0f;
      RTCHitN_primID(hit, n, i) = args->primID;
      RTCHitN_geomID(hit, n, i) = args->geomID;
      RTCHitN_instID(hit, n, i, 0) = args->context->instID[0];
    }
  }
}

void occludedN(const RTCOccludedFunctionNArguments* args) {
  const auto& user = *static_cast<const UserGeometry*>(args->geometryUserPtr);
  const SurfacePart& part = user.parts[args->primID];
  const unsigned n = args->N;
  PartRayLanes lanes;
  for (unsigned first = 0; first < n; first += PartRayLanes::kLanes) {
    const int count = static_cast<int>(std::min<unsigned>(PartRayLanes::kLanes, n - first));
    intersectLanes(part, user.sceneOrigin_B, args->ray, n, first, count, lanes);
    for (int k = 0; k < count; ++k) {
      const unsigned i = first + static_cast<unsigned>(k);
      if (args->valid[i] != 0 && lanes.hit(k)) RTCRayN_tfar(args->ray, n, i) = -INFINITY;
    }
  }
}

RTCGeometry makeTriangles(RTCDevice device, const TriangleMesh& mesh, const Vec3& sceneOrigin_B) {
  RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* v = static_cast<float*>(
      rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), mesh.vertices_m.size()));
  for (std::size_t i = 0; i < mesh.vertices_m.size(); ++i)
    for (int k = 0; k < 3; ++k) v[3 * i + k] = static_cast<float>(mesh.vertices_m[i][k] - sceneOrigin_B[k]);
  auto* idx = static_cast<unsigned*>(
      rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), mesh.size()));
  for (std::size_t t = 0; t < mesh.size(); ++t)
    for (int k = 0; k < 3; ++k) idx[3 * t + k] = mesh.triangles[t][k];
  return geom;
}

RTCGeometry makeUser(RTCDevice device, const UserGeometry& user, std::size_t count) {
  RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
  rtcSetGeometryUserPrimitiveCount(geom, static_cast<unsigned>(count));
  rtcSetGeometryUserData(geom, const_cast<UserGeometry*>(&user));
  rtcSetGeometryBoundsFunction(geom, &boundsOf, nullptr);
  rtcSetGeometryIntersectFunction(geom, &intersectN);
  rtcSetGeometryOccludedFunction(geom, &occludedN);
  return geom;
}

/// Unit front normal and offset (n . x = offset) of every triangle, so that refining a hit costs
/// one dot product and a division.
std::vector<TrianglePlane> planesOf(const Shape& shape) {
  std::vector<TrianglePlane> planes;
  if (const auto* mesh = std::get_if<TriangleMesh>(&shape))
    for (std::size_t t = 0; t < mesh->size(); ++t) {
      const Vec3 n = frontNormal(*mesh, t);
      planes.push_back({n, n.dot(mesh->vertex(t, 0))});
    }
  return planes;
}

/// The most triangles an articulated group of meshes may have to be flattened into the top scene.
constexpr std::size_t kFlattenTriangles = 4096;

void commit(RTCScene scene, bool robust) {
  rtcSetSceneFlags(scene, robust ? RTC_SCENE_FLAG_ROBUST : RTC_SCENE_FLAG_NONE);
  rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_HIGH);
  rtcCommitScene(scene);
}

}  // namespace

void RayScene::addGeometry(RTCScene scene, int c) {
  const Shape& shape = craft_.components[c].shape;
  RTCGeometry geom = std::holds_alternative<TriangleMesh>(shape)
                         ? makeTriangles(device_.get(), std::get<TriangleMesh>(shape), sceneOrigin_B_)
                         : makeUser(device_.get(), userGeometry_[static_cast<std::size_t>(c)], parts_[static_cast<std::size_t>(c)].size());
  rtcCommitGeometry(geom);
  rtcAttachGeometryByID(scene, geom, static_cast<unsigned>(c));
  rtcReleaseGeometry(geom);
}

RayScene::RayScene(const Spacecraft& craft, int threads, const std::vector<OutlineMesh>* outlines, bool robust)
    : craft_(craft), outlines_(outlines), device_(threads), top_(device_.get()), robust_(robust) {
  const int nComponents = static_cast<int>(craft.components.size());
  castsHalves_ = rtcGetDeviceProperty(device_.get(), RTC_DEVICE_PROPERTY_NATIVE_RAY16_SUPPORTED) == 0 &&
                 rtcGetDeviceProperty(device_.get(), RTC_DEVICE_PROPERTY_NATIVE_RAY8_SUPPORTED) != 0;
  // Embree traverses in float in a frame centred on the model (B shifted by sceneOrigin_B_), so
  // that a model written far from its frame's origin keeps float precision at its own scale.
  const Bounds3 all = craft.bounds();
  sceneOrigin_B_ = 0.5 * (all.lo + all.hi);
  for (const auto& c : craft.components) {
    planes_.push_back(planesOf(c.shape));
    parts_.push_back(surfacePartsOf(c.shape));  // complete before Embree is handed pointers into it
  }
  for (const auto& parts : parts_) userGeometry_.push_back({parts.data(), sceneOrigin_B_});
  for (int c = 0; c < nComponents; ++c)
    if (craft.components[c].articulation < 0) {
      addGeometry(top_.get(), c);
      staticBounds_.extend(bounds(craft.components[c].shape));
    }
  flatInstance_.assign(static_cast<std::size_t>(nComponents), RTC_INVALID_GEOMETRY_ID);
  for (std::size_t k = 0; k < craft.articulations.size(); ++k) {
    const std::vector<int>& members = craft.articulations[k].components;
    Bounds3 b;
    for (int c : members) b.extend(bounds(craft.components[c].shape));
    groupBounds_.push_back(b);
    // Flattened, its meshes are rebuilt into the top scene's BVH at every pose: worth it for the
    // few triangles of a solar array (an instance would cost every ray of the pass), not for a
    // large mesh (about 2 us a triangle to build here: kFlattenTriangles costs at most ~8 ms).
    std::size_t triangles = 0;
    bool meshesOnly = true;
    for (int c : members) {
      const auto* mesh = std::get_if<TriangleMesh>(&craft.components[c].shape);
      meshesOnly = meshesOnly && mesh;
      if (mesh) triangles += mesh->size();
    }
    if (meshesOnly && triangles <= kFlattenTriangles) {
      for (int c : members) {
        RTCGeometry geom = makeTriangles(device_.get(), std::get<TriangleMesh>(craft.components[c].shape), sceneOrigin_B_);
        rtcCommitGeometry(geom);
        rtcAttachGeometryByID(top_.get(), geom, static_cast<unsigned>(c));
        auto* vertices = static_cast<float*>(rtcGetGeometryBufferData(geom, RTC_BUFFER_TYPE_VERTEX, 0));
        flat_.push_back({c, geom, vertices});
        flatInstance_[static_cast<std::size_t>(c)] = static_cast<unsigned>(static_cast<std::size_t>(nComponents) + k);
      }
      instances_.push_back(nullptr);
      groups_.emplace_back();
      continue;
    }
    EmbreeScene group(device_.get());
    for (int c : members) addGeometry(group.get(), c);
    commit(group.get(), robust_);
    RTCGeometry inst = rtcNewGeometry(device_.get(), RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(inst, group.get());
    rtcAttachGeometryByID(top_.get(), inst, static_cast<unsigned>(nComponents + k));
    instances_.push_back(inst);
    groups_.push_back(std::move(group));
  }
  device_.check("building the scene");
  // Eight float ulps of the model's largest coordinate in the recentred frame: Embree's float test
  // of a ray leaving the surface then sees it start clearly off the plane, and the light path
  // shifts by ~1e-6 x size. Articulated groups may swing out to twice the model's extent.
  const double scale = 2.0 * all.diagonal().norm();
  launchOffset_m_ = 8.0 * FLT_EPSILON * scale;
  if (outlines) ties_ = EdgeTies(*outlines);
  setPose(std::vector<Rigid3>(craft.articulations.size(), Rigid3::Identity()));
}

RayScene::~RayScene() {
  for (RTCGeometry inst : instances_)
    if (inst) rtcReleaseGeometry(inst);
  for (const FlatComponent& f : flat_) rtcReleaseGeometry(f.geometry);
}

void RayScene::poseFlat(const FlatComponent& f, const Rigid3& sceneFromGroup) {
  const TriangleMesh& mesh = std::get<TriangleMesh>(craft_.components[static_cast<std::size_t>(f.component)].shape);
  for (std::size_t i = 0; i < mesh.vertices_m.size(); ++i) {
    const Vec3 v = sceneFromGroup * mesh.vertices_m[i];
    for (int k = 0; k < 3; ++k) f.vertices[3 * i + k] = static_cast<float>(v[k]);
  }
  rtcUpdateGeometryBuffer(f.geometry, RTC_BUFFER_TYPE_VERTEX, 0);
  rtcCommitGeometry(f.geometry);
}

void RayScene::setPose(const std::vector<Rigid3>& bodyFromGroup) {
  if (bodyFromGroup.size() != instances_.size()) throw std::invalid_argument("setPose: one transform per articulation");
  bodyFromGroup_ = bodyFromGroup;
  groupFromBody_.clear();
  for (const auto& xf : bodyFromGroup) groupFromBody_.push_back(xf.inverse());
  posedBounds_ = staticBounds_;
  // Flattened meshes: their vertices, posed in double, in the recentred frame.
  for (const FlatComponent& f : flat_) {
    const int k = craft_.components[static_cast<std::size_t>(f.component)].articulation;
    poseFlat(f, Eigen::Translation3d(-sceneOrigin_B_) * bodyFromGroup[static_cast<std::size_t>(k)]);
  }
  for (std::size_t k = 0; k < instances_.size(); ++k) {
    posedBounds_.extend(groupBounds_[k].transformed(bodyFromGroup[k]));
    if (!instances_[k]) continue;  // flattened, posed above
    // In the recentred frame: shift out of it, place the group, shift back.
    const Rigid3 sceneFromGroup = Eigen::Translation3d(-sceneOrigin_B_) * bodyFromGroup[k] * Eigen::Translation3d(sceneOrigin_B_);
    const Eigen::Matrix<float, 3, 4> m = sceneFromGroup.matrix().topRows<3>().cast<float>();
    float columnMajor[12];
    for (int col = 0; col < 4; ++col)
      for (int row = 0; row < 3; ++row) columnMajor[3 * col + row] = m(row, col);
    rtcSetGeometryTransform(instances_[k], 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, columnMajor);
    rtcCommitGeometry(instances_[k]);
  }
  commit(top_.get(), robust_);
  device_.check("committing the scene");
  bodyFromComponent_.clear();
  for (const auto& c : craft_.components)
    bodyFromComponent_.push_back(c.articulation < 0 ? Rigid3::Identity() : bodyFromGroup[static_cast<std::size_t>(c.articulation)]);
}

SurfaceHit RayScene::refineLocal(unsigned geomID, unsigned primID, double tHint, const Vec3& origin, const Vec3& dir) const {
  const Shape& shape = craft_.components[geomID].shape;
  if (std::holds_alternative<TriangleMesh>(shape)) {  // the common case: one dot product and a division
    if (outlines_) {
      const OutlineMesh& o = (*outlines_)[geomID];
      if (!o.smoothOf.empty() && o.smoothOf[primID] >= 0) return smoothTriangle(geomID, primID).strike(origin, dir);
    }
    const TrianglePlane& p = planes_[geomID][primID];
    SurfaceHit h;
    h.t = (p.offset - p.normal.dot(origin)) / p.normal.dot(dir);
    h.frontNormal_B = p.normal;
    h.shadingNormal_B = p.normal;
    return h;
  }
  const SurfacePart& part = parts_[geomID][primID];
  SurfaceHit h;
  if (const auto* q = std::get_if<AxialQuadric>(&part.surface)) {  // (one lane of a packet's: refineAll)
    QuadricHitLanes one;
    one.set(0, *q, part.frontSign, origin, dir, tHint);
    refineQuadricLanes(1, one);
    h.t = one.t[0];
    h.frontNormal_B = one.normal(0);
  } else {
    const Disc& disc = std::get<Disc>(part.surface);
    h.t = refineHit(disc, 0, origin, dir, tHint);
    h.frontNormal_B = disc.normal;
  }
  h.shadingNormal_B = h.frontNormal_B;
  return h;
}

void RayScene::refineAll(const HitQuery* hits, int n, SurfaceHit* out) const {
  QuadricHitLanes lanes;
  std::array<int, QuadricHitLanes::kLanes> slot{};
  int m = 0;
  for (int i = 0; i < n; ++i) {
    const HitQuery& q = hits[i];
    if (q.instID == RTC_INVALID_GEOMETRY_ID && !std::holds_alternative<TriangleMesh>(craft_.components[q.geomID].shape)) {
      const SurfacePart& part = parts_[q.geomID][q.primID];
      if (const auto* side = std::get_if<AxialQuadric>(&part.surface)) {
        lanes.set(m, *side, part.frontSign, q.origin_B, q.dir_B, q.tHint);
        slot[static_cast<std::size_t>(m++)] = i;
        continue;
      }
    }
    out[i] = refine(q.instID, q.geomID, q.primID, q.tHint, q.origin_B, q.dir_B);
  }
  if (m == 0) return;
  refineQuadricLanes(m, lanes);
  for (int k = 0; k < m; ++k) {
    const HitQuery& q = hits[slot[static_cast<std::size_t>(k)]];
    SurfaceHit& h = out[slot[static_cast<std::size_t>(k)]];
    h = SurfaceHit{};
    h.t = lanes.t[k];
    h.point_B = q.origin_B + h.t * q.dir_B;
    h.frontNormal_B = lanes.normal(k);
    h.shadingNormal_B = h.frontNormal_B;
  }
}

RayScene::FlatRefinement RayScene::flatRefinement(unsigned instID, unsigned geomID, unsigned primID, const Vec3& dir_B) const {
  FlatRefinement f;
  Vec3 dir = dir_B;  // (refine()'s, in the surface's frame)
  if (instID != RTC_INVALID_GEOMETRY_ID) {
    const std::size_t k = instID - craft_.components.size();
    f.inGroup = true;
    f.groupFromBody = groupFromBody_[k];
    dir = dirInGroup(k, dir_B);
  }
  const Shape& shape = craft_.components[geomID].shape;
  if (std::holds_alternative<TriangleMesh>(shape)) {
    if (outlines_) {
      const OutlineMesh& o = (*outlines_)[geomID];
      if (!o.smoothOf.empty() && o.smoothOf[primID] >= 0) return f;
    }
    const TrianglePlane& p = planes_[geomID][primID];
    f.form = FlatRefinement::Form::Triangle;
    f.normal = p.normal;
    f.offset = p.offset;
    f.denom = p.normal.dot(dir);
    return f;
  }
  const auto* disc = std::get_if<Disc>(&parts_[geomID][primID].surface);
  if (!disc) return f;
  f.form = FlatRefinement::Form::Disc;  // (refineHit's arithmetic for a disc)
  f.normal = disc->normal;
  f.center_m = disc->center_m;
  f.denom = disc->normal.dot(dir);
  return f;
}

SmoothTriangle RayScene::smoothTriangle(unsigned geomID, unsigned primID) const {
  const OutlineMesh& o = (*outlines_)[geomID];
  const auto& corner = o.cornerNormalOf[primID];
  return {planes_[geomID][primID], o.barycentric[primID], {o.shadingNormals[corner[0]], o.shadingNormals[corner[1]], o.shadingNormals[corner[2]]}};
}

SurfaceHit RayScene::refine(unsigned instID, unsigned geomID, unsigned primID, double tHint, const Vec3& origin_B,
                            const Vec3& dir_B) const {
  if (instID == RTC_INVALID_GEOMETRY_ID) {
    SurfaceHit h = refineLocal(geomID, primID, tHint, origin_B, dir_B);
    h.point_B = origin_B + h.t * dir_B;
    return h;
  }
  const std::size_t k = instID - craft_.components.size();
  const Rigid3& xf = bodyFromGroup_[k];
  SurfaceHit h = refineLocal(geomID, primID, tHint, groupFromBody_[k] * origin_B, dirInGroup(k, dir_B));
  h.point_B = origin_B + h.t * dir_B;
  h.frontNormal_B = xf.linear() * h.frontNormal_B;
  h.shadingNormal_B = xf.linear() * h.shadingNormal_B;
  return h;
}

unsigned RayScene::settleTie(unsigned instID, unsigned geomID, unsigned primID, const Vec3& origin_B, const Vec3& dir_B) const {
  if (instID == RTC_INVALID_GEOMETRY_ID) return ties_.settle(geomID, primID, origin_B, dir_B, launchOffset_m_);
  const std::size_t k = instID - craft_.components.size();
  return ties_.settle(geomID, primID, groupFromBody_[k] * origin_B, dirInGroup(k, dir_B), launchOffset_m_);
}

}  // namespace pixsrp::detail
