#include "husky_sim/ray_scene.hpp"

#include <embree3/rtcore.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace husky_sim {

namespace {

// Triangles of one Embree geometry and, per triangle, the primitive it belongs to.
struct Mesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3i> triangles;
  std::vector<int> owner;  // per triangle: primitive index or RayHit::kTerrain

  int vertex(const Eigen::Vector3d& v) {
    vertices.push_back(v.cast<float>());
    return static_cast<int>(vertices.size()) - 1;
  }
  void triangle(int a, int b, int c, int who) {
    triangles.emplace_back(a, b, c);
    owner.push_back(who);
  }
};

constexpr int kSegments = 10;  // around cylinders, cones and spheres

void addPrimitive(const Primitive& p, int who, Mesh& m) {
  const double c = std::cos(p.yaw), s = std::sin(p.yaw);
  auto place = [&](double x, double y, double z) {
    return Eigen::Vector3d(p.base.x() + c * x - s * y, p.base.y() + s * x + c * y, p.base.z() + z);
  };
  switch (p.shape) {
    case Shape::Box: {
      const double hx = 0.5 * p.length, hy = 0.5 * p.width, h = p.height;
      int v[8];
      for (int k = 0; k < 8; ++k) {
        v[k] = m.vertex(place(k & 1 ? hx : -hx, k & 2 ? hy : -hy, k & 4 ? h : 0.0));
      }
      const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                               {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
      for (const auto& f : faces) {
        m.triangle(v[f[0]], v[f[1]], v[f[2]], who);
        m.triangle(v[f[0]], v[f[2]], v[f[3]], who);
      }
      break;
    }
    case Shape::Cylinder:
    case Shape::Cone: {
      const bool cone = p.shape == Shape::Cone;
      const int bottom_centre = m.vertex(place(0, 0, 0));
      const int top_centre = m.vertex(place(0, 0, p.height));
      int first = static_cast<int>(m.vertices.size());
      for (int k = 0; k < kSegments; ++k) {
        const double a = 2 * M_PI * k / kSegments;
        m.vertex(place(p.radius * std::cos(a), p.radius * std::sin(a), 0));
        if (!cone) m.vertex(place(p.radius * std::cos(a), p.radius * std::sin(a), p.height));
      }
      const int stride = cone ? 1 : 2;
      for (int k = 0; k < kSegments; ++k) {
        const int b0 = first + stride * k, b1 = first + stride * ((k + 1) % kSegments);
        m.triangle(bottom_centre, b1, b0, who);
        if (cone) {
          m.triangle(b0, b1, top_centre, who);
        } else {
          const int t0 = b0 + 1, t1 = b1 + 1;
          m.triangle(b0, b1, t1, who);
          m.triangle(b0, t1, t0, who);
          m.triangle(top_centre, t0, t1, who);
        }
      }
      break;
    }
    case Shape::Sphere: {
      // An ellipsoid: horizontal radius `radius`, vertical extent `height`.
      const int stacks = kSegments / 2;
      const double half_h = 0.5 * p.height;
      const int south = m.vertex(place(0, 0, 0));
      const int north = m.vertex(place(0, 0, p.height));
      const int first = static_cast<int>(m.vertices.size());
      for (int i = 1; i < stacks; ++i) {
        const double theta = M_PI * i / stacks;  // from the south pole
        for (int k = 0; k < kSegments; ++k) {
          const double a = 2 * M_PI * k / kSegments;
          m.vertex(place(p.radius * std::sin(theta) * std::cos(a),
                         p.radius * std::sin(theta) * std::sin(a),
                         half_h - half_h * std::cos(theta)));
        }
      }
      auto ring = [&](int i, int k) { return first + (i - 1) * kSegments + (k % kSegments); };
      for (int k = 0; k < kSegments; ++k) {
        m.triangle(south, ring(1, k + 1), ring(1, k), who);
        m.triangle(north, ring(stacks - 1, k), ring(stacks - 1, k + 1), who);
        for (int i = 1; i < stacks - 1; ++i) {
          m.triangle(ring(i, k), ring(i, k + 1), ring(i + 1, k + 1), who);
          m.triangle(ring(i, k), ring(i + 1, k + 1), ring(i + 1, k), who);
        }
      }
      break;
    }
  }
}

void addTerrain(const Terrain& t, Mesh& m) {
  const int nx = t.samplesX(), ny = t.samplesY();
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const Eigen::Vector2d xy = t.origin() + t.resolution() * Eigen::Vector2d(i, j);
      m.vertex(Eigen::Vector3d(xy.x(), xy.y(), t.heights()[j * nx + i]));
    }
  }
  // Same split as Bullet's default and Terrain::height().
  for (int j = 0; j + 1 < ny; ++j) {
    for (int i = 0; i + 1 < nx; ++i) {
      const int v00 = j * nx + i, v10 = v00 + 1, v01 = v00 + nx, v11 = v01 + 1;
      m.triangle(v00, v10, v01, RayHit::kTerrain);
      m.triangle(v10, v11, v01, RayHit::kTerrain);
    }
  }
}

}  // namespace

struct RayScene::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::vector<std::vector<int>> owners;  // by geometry id
  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

RayScene::RayScene(const World& world) : world_(world), impl_(std::make_unique<Impl>()) {
  impl_->device = rtcNewDevice("threads=1");
  if (!impl_->device) {
    throw std::runtime_error("Embree: cannot create a device (error " +
                             std::to_string(rtcGetDeviceError(nullptr)) + ")");
  }
  impl_->scene = rtcNewScene(impl_->device);
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);

  // One mesh per visibility mask (camera, lidar, both), plus the terrain.
  Mesh by_mask[4];
  addTerrain(world.terrain(), by_mask[kCameraMask | kLidarMask]);
  for (int k = 0; k < static_cast<int>(world.primitives().size()); ++k) {
    const Primitive& p = world.primitives()[k];
    const ObjectClassSpec& cls = world.spec().classes[p.class_index];
    const unsigned mask =
        (cls.seen_by_camera ? kCameraMask : 0u) | (cls.seen_by_lidar ? kLidarMask : 0u);
    if (mask) addPrimitive(p, k, by_mask[mask]);
  }
  for (unsigned mask = 1; mask < 4; ++mask) {
    Mesh& m = by_mask[mask];
    if (m.triangles.empty()) continue;
    RTCGeometry geom = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
        geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), m.vertices.size()));
    for (std::size_t i = 0; i < m.vertices.size(); ++i) {
      v[3 * i] = m.vertices[i].x();
      v[3 * i + 1] = m.vertices[i].y();
      v[3 * i + 2] = m.vertices[i].z();
    }
    auto* idx = static_cast<unsigned*>(
        rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                3 * sizeof(unsigned), m.triangles.size()));
    for (std::size_t i = 0; i < m.triangles.size(); ++i) {
      for (int c = 0; c < 3; ++c) idx[3 * i + c] = static_cast<unsigned>(m.triangles[i][c]);
    }
    rtcSetGeometryMask(geom, mask);
    rtcCommitGeometry(geom);
    const unsigned id = rtcAttachGeometry(impl_->scene, geom);
    rtcReleaseGeometry(geom);
    if (impl_->owners.size() <= id) impl_->owners.resize(id + 1);
    impl_->owners[id] = std::move(m.owner);
    triangle_count_ += m.triangles.size();
  }
  rtcCommitScene(impl_->scene);
}

RayScene::~RayScene() = default;

void RayScene::cast(const std::vector<Ray>& rays, unsigned mask, float max_range,
                    std::vector<RayHit>& hits) const {
  hits.resize(rays.size());
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  RTCRayHit rh;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const Ray& r = rays[i];
    rh.ray.org_x = r.origin.x();
    rh.ray.org_y = r.origin.y();
    rh.ray.org_z = r.origin.z();
    rh.ray.dir_x = r.direction.x();
    rh.ray.dir_y = r.direction.y();
    rh.ray.dir_z = r.direction.z();
    rh.ray.tnear = 0.f;
    rh.ray.tfar = max_range;
    rh.ray.time = 0.f;
    rh.ray.mask = mask;
    rh.ray.id = 0;
    rh.ray.flags = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(impl_->scene, &context, &rh);
    RayHit& out = hits[i];
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) {
      out.distance = std::numeric_limits<float>::infinity();
      out.primitive = RayHit::kMiss;
      continue;
    }
    out.distance = rh.ray.tfar;
    out.primitive = impl_->owners[rh.hit.geomID][rh.hit.primID];
    Eigen::Vector3f n(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z);
    n.normalize();
    if (n.dot(r.direction) > 0) n = -n;
    out.normal = n;
  }
}

RayHit RayScene::cast(const Ray& ray, unsigned mask, float max_range) const {
  std::vector<RayHit> hits;
  cast(std::vector<Ray>{ray}, mask, max_range, hits);
  return hits[0];
}

}  // namespace husky_sim
