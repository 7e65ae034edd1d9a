#include "husky_sim/sensors.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace husky_sim {

namespace {

constexpr double kDeg = M_PI / 180.0;

// Deterministic hash of an integer lattice point to [0, 1).
float hash3(int x, int y, int z) {
  std::uint32_t h = static_cast<std::uint32_t>(x) * 73856093u ^
                    static_cast<std::uint32_t>(y) * 19349663u ^
                    static_cast<std::uint32_t>(z) * 83492791u;
  h ^= h >> 13;
  h *= 0x5bd1e995u;
  h ^= h >> 15;
  return (h & 0xffffffu) / 16777216.0f;
}

// Texture darkening in [0, 1] at world point p.
float texture(Texture t, double scale, const Eigen::Vector3f& p) {
  const int x = static_cast<int>(std::floor(p.x() / scale));
  const int y = static_cast<int>(std::floor(p.y() / scale));
  const int z = static_cast<int>(std::floor(p.z() / scale));
  switch (t) {
    case Texture::None:
      return 0.f;
    case Texture::Noise:
      return hash3(x, y, z);
    case Texture::Stripes:  // horizontal bands
      return (z & 1) ? 1.f : 0.f;
    case Texture::Checker:
      return ((x + y + z) & 1) ? 1.f : 0.f;
  }
  return 0.f;
}

const Eigen::Vector3f kSun = Eigen::Vector3f(0.4f, 0.3f, 0.87f).normalized();

Eigen::Vector3f sky(const Eigen::Vector3f& direction) {
  const float up = std::clamp(direction.z(), 0.f, 1.f);
  return Eigen::Vector3f(0.75f, 0.82f, 0.92f) * (1 - up) + Eigen::Vector3f(0.45f, 0.62f, 0.9f) * up;
}

// Casts `directions` (unit, base_link frame) from `mount` on a robot at `base_pose`.
void castFromRobot(const RayScene& scene, const Eigen::Isometry3d& base_pose,
                   const Eigen::Vector3d& mount, const std::vector<Eigen::Vector3d>& directions,
                   unsigned mask, double max_range, std::vector<Ray>& rays,
                   std::vector<RayHit>& hits) {
  const Eigen::Vector3f origin = (base_pose * mount).cast<float>();
  const Eigen::Matrix3d rotation = base_pose.linear();
  rays.resize(directions.size());
  for (std::size_t i = 0; i < rays.size(); ++i) {
    rays[i] = {origin, (rotation * directions[i]).cast<float>()};
  }
  scene.cast(rays, mask, static_cast<float>(max_range), hits);
}

}  // namespace

Eigen::Vector3f shade(const World& world, const Ray& ray, const RayHit& hit) {
  if (!hit.hit()) return sky(ray.direction);
  const Eigen::Vector3f p = ray.origin + hit.distance * ray.direction;
  Eigen::Vector3f albedo;
  Texture tex;
  double scale, contrast;
  if (hit.primitive == RayHit::kTerrain) {
    const TerrainSpec& t = world.spec().terrain;
    albedo = t.color;
    tex = t.texture;
    scale = t.texture_scale;
    contrast = t.texture_contrast;
  } else {
    const Primitive& prim = world.primitives()[hit.primitive];
    const PartSpec& part = world.spec().classes[prim.class_index].parts[prim.part_index];
    albedo = part.color;
    tex = part.texture;
    scale = part.texture_scale;
    contrast = part.texture_contrast;
  }
  albedo *= 1.f - static_cast<float>(contrast) * texture(tex, scale, p);
  const float light = 0.45f + 0.55f * std::max(0.f, hit.normal.dot(kSun));
  const float haze = 1.f - std::exp(-hit.distance / 80.f);
  return (albedo * light) * (1 - haze) + sky(ray.direction) * haze;
}

Camera::Camera(const CameraSpec& spec) : spec_(spec) {
  fx_ = 0.5 * spec.width / std::tan(0.5 * spec.hfov_deg * kDeg);
  fy_ = fx_;
  // Optical (x right, y down, z forward) to camera body (x forward, y left, z up),
  // then pitched down about +y and placed at the mount.
  Eigen::Matrix3d optical_to_body;
  optical_to_body << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  const Eigen::Matrix3d pitch =
      Eigen::AngleAxisd(spec.pitch_deg * kDeg, Eigen::Vector3d::UnitY()).toRotationMatrix();
  optical_in_base_ = Eigen::Isometry3d::Identity();
  optical_in_base_.linear() = pitch * optical_to_body;
  optical_in_base_.translation() = spec.mount;
  for (int v = 0; v < spec.height; ++v) {
    for (int u = 0; u < spec.width; ++u) {
      const Eigen::Vector3d ray_optical((u + 0.5 - cx()) / fx_, (v + 0.5 - cy()) / fy_, 1.0);
      const Eigen::Vector3d unit = ray_optical.normalized();
      directions_.push_back(optical_in_base_.linear() * unit);
      axial_.push_back(static_cast<float>(unit.z()));
    }
  }
}

void Camera::render(const RayScene& scene, const Eigen::Isometry3d& base_pose,
                    CameraFrame& out) const {
  std::vector<Ray> rays;
  std::vector<RayHit> hits;
  castFromRobot(scene, base_pose, spec_.mount, directions_, kCameraMask, spec_.max_range, rays,
                hits);
  out.width = spec_.width;
  out.height = spec_.height;
  out.rgb.resize(rays.size() * 3);
  out.depth.resize(rays.size());
  out.primitive.resize(rays.size());
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const Eigen::Vector3f c = shade(scene.world(), rays[i], hits[i]);
    for (int k = 0; k < 3; ++k) {
      out.rgb[3 * i + k] =
          static_cast<std::uint8_t>(std::lround(255.f * std::clamp(c[k], 0.f, 1.f)));
    }
    out.depth[i] = hits[i].distance * axial_[i];  // inf stays inf
    out.primitive[i] = hits[i].primitive;
  }
}

Lidar::Lidar(const LidarSpec& spec) : spec_(spec) {
  for (int b = 0; b < spec.beams; ++b) {
    const double t = spec.beams > 1 ? static_cast<double>(b) / (spec.beams - 1) : 0.5;
    const double elevation =
        (spec.vfov_min_deg + t * (spec.vfov_max_deg - spec.vfov_min_deg)) * kDeg;
    for (int k = 0; k < spec.horizontal_samples; ++k) {
      const double azimuth = 2 * M_PI * k / spec.horizontal_samples;
      directions_.emplace_back(std::cos(elevation) * std::cos(azimuth),
                               std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
    }
  }
}

Eigen::Isometry3d Lidar::sensorInBase() const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = spec_.mount;
  return t;
}

void Lidar::scan(const RayScene& scene, const Eigen::Isometry3d& base_pose, LidarScan& out) const {
  std::vector<Ray> rays;
  std::vector<RayHit> hits;
  castFromRobot(scene, base_pose, spec_.mount, directions_, kLidarMask, spec_.max_range, rays,
                hits);
  out.points.clear();
  out.primitive.clear();
  out.ring.clear();
  for (std::size_t i = 0; i < rays.size(); ++i) {
    if (!hits[i].hit()) continue;
    out.points.push_back((directions_[i] * hits[i].distance).cast<float>());
    out.primitive.push_back(hits[i].primitive);
    out.ring.push_back(static_cast<std::uint16_t>(i / spec_.horizontal_samples));
  }
}

}  // namespace husky_sim
