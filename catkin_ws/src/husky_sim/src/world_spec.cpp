#include "husky_sim/world_spec.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace husky_sim {

double Range::sample(Rng& rng) const {
  if (max <= min) return min;
  return std::uniform_real_distribution<double>(min, max)(rng);
}

const char* toString(Shape shape) {
  switch (shape) {
    case Shape::Box:
      return "box";
    case Shape::Cylinder:
      return "cylinder";
    case Shape::Sphere:
      return "sphere";
    case Shape::Cone:
      return "cone";
  }
  return "?";
}

const char* toString(Texture texture) {
  switch (texture) {
    case Texture::None:
      return "none";
    case Texture::Noise:
      return "noise";
    case Texture::Stripes:
      return "stripes";
    case Texture::Checker:
      return "checker";
  }
  return "?";
}

const ObjectClassSpec* WorldSpec::findClass(const std::string& name) const {
  for (const auto& c : classes) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

namespace {

// A YAML mapping read strictly: every key must be read or it is reported as
// unknown, and every error names the file and the dotted key path.
class Reader {
 public:
  Reader(YAML::Node node, std::string path, const std::string& source)
      : node_(std::move(node)), path_(std::move(path)), source_(source) {
    if (!node_.IsMap()) fail("must be a mapping");
  }

  [[noreturn]] void fail(const std::string& what) const { failAt(path_, what); }
  [[noreturn]] void failAt(const std::string& key, const std::string& what) const {
    throw WorldFileError("world file " + source_ + ": " + (key.empty() ? "top level" : key) + ": " +
                         what);
  }
  std::string keyPath(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
  }

  bool has(const std::string& key) {
    used_.insert(key);
    return static_cast<bool>(node_[key]);
  }
  YAML::Node raw(const std::string& key) {
    if (!has(key)) failAt(keyPath(key), "missing");
    return node_[key];
  }
  Reader child(const std::string& key) { return Reader(raw(key), keyPath(key), source_); }
  // The mappings of a list under `key`, each a Reader of its own.
  std::vector<Reader> list(const std::string& key, bool allow_empty = false) {
    YAML::Node n = raw(key);
    if (!n.IsSequence() || (!allow_empty && n.size() == 0)) {
      failAt(keyPath(key), allow_empty ? "must be a list" : "must be a non-empty list");
    }
    std::vector<Reader> out;
    for (std::size_t i = 0; i < n.size(); ++i) {
      out.emplace_back(n[i], keyPath(key) + "[" + std::to_string(i) + "]", source_);
    }
    return out;
  }

  template <typename T>
  T require(const std::string& key) {
    return convert<T>(raw(key), keyPath(key));
  }
  template <typename T>
  T get(const std::string& key, const T& fallback) {
    return has(key) ? convert<T>(node_[key], keyPath(key)) : fallback;
  }
  double positive(const std::string& key, double fallback) {
    const double v = get<double>(key, fallback);
    if (!(v > 0.0) || !std::isfinite(v)) failAt(keyPath(key), "must be positive, got " + str(v));
    return v;
  }
  Range range(const std::string& key, std::optional<Range> fallback, double lo, double hi) {
    if (!has(key)) {
      if (!fallback) failAt(keyPath(key), "missing");
      return *fallback;
    }
    const YAML::Node n = node_[key];
    const std::string k = keyPath(key);
    Range r;
    if (n.IsScalar()) {
      r.min = r.max = convert<double>(n, k);
    } else if (n.IsSequence() && n.size() == 2) {
      r.min = convert<double>(n[0], k);
      r.max = convert<double>(n[1], k);
    } else {
      failAt(k, "must be a number or [min, max]");
    }
    if (!(r.min <= r.max)) failAt(k, "min " + str(r.min) + " is above max " + str(r.max));
    if (r.min < lo || r.max > hi) {
      failAt(k, "must lie within [" + str(lo) + ", " + str(hi) + "], got [" + str(r.min) + ", " +
                    str(r.max) + "]");
    }
    return r;
  }
  Eigen::Vector3f color(const std::string& key, const Eigen::Vector3f& fallback) {
    if (!has(key)) return fallback;
    auto v = vector(node_[key], keyPath(key), 3);
    for (double c : v) {
      if (!(c >= 0.0 && c <= 1.0)) failAt(keyPath(key), "colour components must be in [0, 1]");
    }
    return Eigen::Vector3f(v[0], v[1], v[2]);
  }
  std::vector<double> vector(const YAML::Node& n, const std::string& k, std::size_t size) const {
    if (!n.IsSequence() || n.size() != size) {
      failAt(k, "must be a list of " + std::to_string(size) + " numbers");
    }
    std::vector<double> out;
    for (const auto& e : n) out.push_back(convert<double>(e, k));
    return out;
  }
  // Reports the first key that was never read.
  void finish() const {
    for (const auto& kv : node_) {
      const std::string key = kv.first.as<std::string>();
      if (!used_.count(key)) {
        std::string known;
        for (const auto& u : used_) known += (known.empty() ? "" : ", ") + u;
        failAt(keyPath(key), "unknown key (known here: " + known + ")");
      }
    }
  }

  template <typename T>
  T convert(const YAML::Node& n, const std::string& k) const {
    try {
      if (!n.IsScalar()) failAt(k, "must be a single value");
      return n.as<T>();
    } catch (const YAML::Exception&) {
      failAt(k, "cannot read '" + n.as<std::string>("?") + "' as " + typeName<T>());
    }
  }

 private:
  template <typename T>
  static const char* typeName() {
    if (std::is_same<T, bool>::value) return "true/false";
    if (std::is_same<T, int>::value) return "an integer";
    if (std::is_same<T, double>::value) return "a number";
    return "a string";
  }
  static std::string str(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  }

  YAML::Node node_;
  std::string path_;
  const std::string& source_;
  std::set<std::string> used_;
};

template <typename E>
E parseEnum(Reader& r, const std::string& key, E fallback,
            const std::vector<std::pair<const char*, E>>& names) {
  if (!r.has(key)) return fallback;
  const auto value = r.require<std::string>(key);
  std::string options;
  for (const auto& [name, e] : names) {
    if (value == name) return e;
    options += (options.empty() ? "" : ", ") + std::string(name);
  }
  r.failAt(r.keyPath(key), "'" + value + "' is not one of " + options);
}

Texture parseTexture(Reader& r, Texture fallback) {
  return parseEnum<Texture>(r, "texture", fallback,
                            {{"none", Texture::None},
                             {"noise", Texture::Noise},
                             {"stripes", Texture::Stripes},
                             {"checker", Texture::Checker}});
}

PartSpec parsePart(Reader r) {
  PartSpec p;
  p.shape = parseEnum<Shape>(r, "shape", Shape::Cylinder,
                             {{"box", Shape::Box},
                              {"cylinder", Shape::Cylinder},
                              {"sphere", Shape::Sphere},
                              {"cone", Shape::Cone}});
  if (!r.has("shape")) r.failAt(r.keyPath("shape"), "missing");
  constexpr double kMaxSize = 100.0;
  if (p.shape == Shape::Box) {
    p.length = r.range("length", std::nullopt, 1e-3, kMaxSize);
    p.width = r.range("width", std::nullopt, 1e-3, kMaxSize);
    p.height = r.range("height", std::nullopt, 1e-3, kMaxSize);
  } else {
    p.radius = r.range("radius", std::nullopt, 1e-3, kMaxSize);
    if (p.shape == Shape::Sphere) {
      p.height = r.range("height", Range{-1.0, -1.0}, -1.0, kMaxSize);  // -1: 2*radius
    } else {
      p.height = r.range("height", std::nullopt, 1e-3, kMaxSize);
    }
  }
  p.z = r.range("z", Range{0.0, 0.0}, -kMaxSize, kMaxSize);
  p.color = r.color("color", p.color);
  p.texture = parseTexture(r, Texture::None);
  p.texture_scale = r.positive("texture_scale", p.texture_scale);
  p.texture_contrast = r.range("texture_contrast", Range{0.3, 0.3}, 0.0, 1.0).min;
  p.collides = r.get<bool>("collides", true);
  r.finish();
  return p;
}

PlacementSpec parsePlacement(Reader r) {
  PlacementSpec p;
  p.type = parseEnum<Placement>(r, "type", Placement::Uniform,
                                {{"uniform", Placement::Uniform},
                                 {"patches", Placement::Patches},
                                 {"fixed", Placement::Fixed}});
  if (p.type == Placement::Fixed) {
    YAML::Node list = r.raw("positions");
    const std::string key = r.keyPath("positions");
    if (!list.IsSequence() || list.size() == 0) r.failAt(key, "must be a list of [x, y]");
    for (const auto& e : list) {
      auto v = r.vector(e, key, 2);
      p.positions.emplace_back(v[0], v[1]);
    }
  } else {
    p.density = r.positive("density", 1.0);
    if (!r.has("density")) r.failAt(r.keyPath("density"), "missing");
    p.min_spacing = r.get<double>("min_spacing", 0.0);
    if (p.min_spacing < 0) r.failAt(r.keyPath("min_spacing"), "must be >= 0");
    if (p.type == Placement::Patches) {
      p.patches = r.require<int>("patches");
      if (p.patches < 0) r.failAt(r.keyPath("patches"), "must be >= 0");
      p.patch_radius = r.range("patch_radius", std::nullopt, 1e-3, 1000.0);
    }
  }
  r.finish();
  return p;
}

ObjectClassSpec parseClass(Reader r) {
  ObjectClassSpec c;
  c.name = r.require<std::string>("name");
  c.label = r.get<std::string>("label", c.name);
  c.rigid = r.require<bool>("rigid");
  c.speed_factor = r.range("speed_factor", Range{1.0, 1.0}, 0.0, 1.0).min;
  if (c.rigid && c.speed_factor != 1.0) {
    r.failAt(r.keyPath("speed_factor"), "only passable (rigid: false) classes slow the robot");
  }
  c.random_yaw = r.get<bool>("random_yaw", true);
  c.seen_by_lidar = r.get<bool>("seen_by_lidar", true);
  c.seen_by_camera = r.get<bool>("seen_by_camera", true);
  c.placement = parsePlacement(r.child("placement"));
  for (Reader& part : r.list("parts")) c.parts.push_back(parsePart(std::move(part)));
  r.finish();
  return c;
}

HillSpec parseHill(Reader r) {
  HillSpec h;
  if (r.has("at")) {
    auto v = r.vector(r.raw("at"), r.keyPath("at"), 2);
    h.at = Eigen::Vector2d(v[0], v[1]);
    h.count = 1;
  } else {
    h.count = r.require<int>("count");
    if (h.count < 0) r.failAt(r.keyPath("count"), "must be >= 0");
  }
  h.height = r.range("height", std::nullopt, -50.0, 50.0);
  h.radius = r.range("radius", std::nullopt, 0.1, 1000.0);
  r.finish();
  return h;
}

TerrainSpec parseTerrain(Reader r) {
  TerrainSpec t;
  auto size = r.vector(r.raw("size"), r.keyPath("size"), 2);
  if (!(size[0] > 0 && size[1] > 0)) r.failAt(r.keyPath("size"), "must be positive");
  t.size = Eigen::Vector2d(size[0], size[1]);
  t.resolution = r.positive("resolution", t.resolution);
  if (t.resolution > std::min(size[0], size[1]) / 2) {
    r.failAt(r.keyPath("resolution"), "is coarser than half the terrain");
  }
  if (r.has("hills")) {
    for (Reader& hill : r.list("hills", true)) t.hills.push_back(parseHill(std::move(hill)));
  }
  t.color = r.color("color", t.color);
  t.texture = parseTexture(r, t.texture);
  t.texture_scale = r.positive("texture_scale", t.texture_scale);
  t.texture_contrast = r.range("texture_contrast", Range{0.3, 0.3}, 0.0, 1.0).min;
  r.finish();
  return t;
}

Eigen::Vector3d parseVector3(Reader& r, const std::string& key, const Eigen::Vector3d& fallback) {
  if (!r.has(key)) return fallback;
  auto v = r.vector(r.raw(key), r.keyPath(key), 3);
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

int positiveInt(Reader& r, const std::string& key, int fallback) {
  const int v = r.get<int>(key, fallback);
  if (v <= 0) r.failAt(r.keyPath(key), "must be a positive integer");
  return v;
}

CameraSpec parseCamera(Reader r) {
  CameraSpec c;
  c.width = positiveInt(r, "width", c.width);
  c.height = positiveInt(r, "height", c.height);
  c.hfov_deg = r.range("hfov_deg", Range{c.hfov_deg, c.hfov_deg}, 1.0, 170.0).min;
  c.rate_hz = r.positive("rate_hz", c.rate_hz);
  c.max_range = r.positive("max_range", c.max_range);
  c.mount = parseVector3(r, "mount", c.mount);
  c.pitch_deg = r.range("pitch_deg", Range{c.pitch_deg, c.pitch_deg}, -89.0, 89.0).min;
  r.finish();
  return c;
}

LidarSpec parseLidar(Reader r) {
  LidarSpec l;
  l.beams = positiveInt(r, "beams", l.beams);
  const Range vfov = r.range("vfov_deg", Range{l.vfov_min_deg, l.vfov_max_deg}, -90.0, 90.0);
  l.vfov_min_deg = vfov.min;
  l.vfov_max_deg = vfov.max;
  l.horizontal_samples = positiveInt(r, "horizontal_samples", l.horizontal_samples);
  l.rate_hz = r.positive("rate_hz", l.rate_hz);
  l.max_range = r.positive("max_range", l.max_range);
  l.mount = parseVector3(r, "mount", l.mount);
  r.finish();
  return l;
}

SimSpec parseSim(Reader r) {
  SimSpec s;
  s.frame_rate_hz = r.positive("frame_rate_hz", s.frame_rate_hz);
  s.physics_rate_hz = r.positive("physics_rate_hz", s.physics_rate_hz);
  const double ratio = s.physics_rate_hz / s.frame_rate_hz;
  if (std::abs(ratio - std::round(ratio)) > 1e-9 || ratio < 1) {
    r.failAt(r.keyPath("physics_rate_hz"), "must be a whole multiple of frame_rate_hz");
  }
  if (r.has("camera")) s.camera = parseCamera(r.child("camera"));
  if (r.has("lidar")) s.lidar = parseLidar(r.child("lidar"));
  r.finish();
  return s;
}

WorldSpec parseRoot(Reader r, const std::string& source) {
  WorldSpec w;
  w.source = source;
  w.name = r.require<std::string>("name");
  w.terrain = parseTerrain(r.child("terrain"));
  {
    Reader g = r.child("geofence");
    const Range x = g.range("x", std::nullopt, -1e4, 1e4);
    const Range y = g.range("y", std::nullopt, -1e4, 1e4);
    g.finish();
    w.geofence = {x.min, x.max, y.min, y.max};
    const Eigen::Vector2d half = w.terrain.size / 2;
    if (x.min < -half.x() || x.max > half.x() || y.min < -half.y() || y.max > half.y()) {
      r.failAt("geofence", "must lie inside the terrain (+-" + std::to_string(half.x()) + ", +-" +
                               std::to_string(half.y()) + " m)");
    }
    if (x.max - x.min < 1.0 || y.max - y.min < 1.0) r.failAt("geofence", "is too small");
  }
  if (r.has("classes")) {
    for (Reader& c : r.list("classes", true)) w.classes.push_back(parseClass(std::move(c)));
  }
  std::set<std::string> names;
  for (const auto& c : w.classes) {
    if (!names.insert(c.name).second) r.failAt("classes", "class name '" + c.name + "' repeats");
  }
  if (r.has("sim")) w.sim = parseSim(r.child("sim"));
  r.finish();
  return w;
}

}  // namespace

WorldSpec parseWorldSpec(const std::string& yaml_text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw WorldFileError("world file " + source + ": not valid YAML: " + e.what());
  }
  if (!root.IsMap()) throw WorldFileError("world file " + source + ": must be a YAML mapping");
  return parseRoot(Reader(root, "", source), source);
}

WorldSpec loadWorldSpec(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw WorldFileError("world file " + path + ": cannot be opened");
  std::stringstream text;
  text << file.rdbuf();
  return parseWorldSpec(text.str(), path);
}

}  // namespace husky_sim
