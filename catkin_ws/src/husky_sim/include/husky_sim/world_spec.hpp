// The world description: terrain, geofence, object classes and default sensors,
// loaded from a YAML world file (hip_bringup/worlds/*.yaml). Everything a world
// contains is data here; a new obstacle class needs a new YAML entry, not code.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace husky_sim {

// Thrown for any problem with a world file; the message names the file and the key.
class WorldFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

using Rng = std::mt19937_64;

// A closed interval a value is drawn from uniformly; min == max is a constant.
struct Range {
  double min = 0.0;
  double max = 0.0;
  double sample(Rng& rng) const;
};

enum class Shape { Box, Cylinder, Sphere, Cone };
enum class Texture { None, Noise, Stripes, Checker };

const char* toString(Shape shape);
const char* toString(Texture texture);

// One primitive of an object, e.g. a tree's trunk or its canopy. Sizes in metres.
struct PartSpec {
  Shape shape = Shape::Cylinder;
  Range radius;  // cylinder, sphere, cone
  Range length;  // box, along its local x
  Range width;   // box, along its local y
  Range height;  // box, cylinder, cone; sphere: vertical diameter (2*radius if unset)
  Range z;       // height of the part's base above the ground under the object
  Eigen::Vector3f color{0.5f, 0.5f, 0.5f};  // linear RGB albedo, 0..1
  Texture texture = Texture::None;
  double texture_scale = 0.2;     // m, size of one texture feature
  double texture_contrast = 0.3;  // 0..1, how far the texture darkens the albedo
  bool collides = true;           // part of the physics body of a rigid class
};

enum class Placement { Uniform, Patches, Fixed };

struct PlacementSpec {
  Placement type = Placement::Uniform;
  double density = 0.0;  // instances per m^2 (uniform: over the terrain; patches: inside a patch)
  int patches = 0;       // patches: how many
  Range patch_radius;    // patches: m
  std::vector<Eigen::Vector2d> positions;  // fixed: where
  double min_spacing = 0.0;                // m between instances of this class (uniform/patches)
};

struct ObjectClassSpec {
  std::string name;           // unique within the world, e.g. "bush"
  std::string label;          // free-form, e.g. "rigid obstacle" or "traversable vegetation"
  bool rigid = true;          // stops the robot; false: the robot drives through
  double speed_factor = 1.0;  // passable classes: max speed multiplier inside them
  bool random_yaw = true;
  bool seen_by_lidar = true;
  bool seen_by_camera = true;
  PlacementSpec placement;
  std::vector<PartSpec> parts;
};

// Gaussian hills h*exp(-r^2 / (2 s^2)); the steepest slope is 0.61*h/s.
struct HillSpec {
  int count = 0;                      // random hills (ignored when `at` is given)
  std::optional<Eigen::Vector2d> at;  // one hill at a fixed centre
  Range height;                       // m, may be negative (a hollow)
  Range radius;                       // m, the Gaussian's s
};

struct TerrainSpec {
  Eigen::Vector2d size{40.0, 40.0};  // m, extent in x and y, centred on the origin
  double resolution = 0.5;           // m per heightfield cell
  std::vector<HillSpec> hills;
  Eigen::Vector3f color{0.4f, 0.33f, 0.22f};
  Texture texture = Texture::Noise;
  double texture_scale = 0.5;
  double texture_contrast = 0.3;
};

struct CameraSpec {
  int width = 100, height = 100;  // pixels
  double hfov_deg = 100.0;        // horizontal field of view
  double rate_hz = 5.0;
  double max_range = 30.0;                // m; farther is +inf depth
  Eigen::Vector3d mount{0.3, 0.0, 0.55};  // m in base_link (top plate, front)
  double pitch_deg = 10.0;                // down tilt
};

struct LidarSpec {
  int beams = 16;
  double vfov_min_deg = -15.0, vfov_max_deg = 15.0;  // VLP-16
  int horizontal_samples = 360;
  double rate_hz = 10.0;
  double max_range = 25.0;                // m
  Eigen::Vector3d mount{0.0, 0.0, 0.75};  // m in base_link (top plate, mast)
};

struct SimSpec {
  double frame_rate_hz = 30.0;     // simulator frame (paper Table I)
  double physics_rate_hz = 120.0;  // internal physics steps
  CameraSpec camera;
  LidarSpec lidar;
};

struct WorldSpec {
  std::string name;
  std::string source;  // file it came from, for messages
  TerrainSpec terrain;
  std::array<double, 4> geofence{-15, 15, -15, 15};  // x_min, x_max, y_min, y_max (m)
  std::vector<ObjectClassSpec> classes;
  SimSpec sim;

  const ObjectClassSpec* findClass(const std::string& name) const;
};

// Loads and validates a world file; throws WorldFileError naming the file and key.
WorldSpec loadWorldSpec(const std::string& path);
// The same from YAML text; `source` names it in messages.
WorldSpec parseWorldSpec(const std::string& yaml_text, const std::string& source);

}  // namespace husky_sim
