// Python module husky_sim._core over the C++ simulator (pybind11). Results come back
// as bound read-only structs (typed in husky_sim/_core.pyi), arrays as numpy arrays;
// the Python package husky_sim re-exports these names.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>

#include "husky_sim/simulator.hpp"

namespace py = pybind11;
using namespace husky_sim;

namespace {

// Pinhole intrinsics of the camera's optical frame, as camera_intrinsics() gives them.
struct CameraIntrinsics {
  double fx = 0, fy = 0, cx = 0, cy = 0;  // pixels
  int width = 0, height = 0;
};

// What a picture or a marker array needs of a world: terrain, geofence, classes and
// primitives. The lists are built once, so that indexing them in a loop is cheap.
struct WorldInfo {
  std::string name, source;
  std::uint64_t layout_seed = 0;
  py::array_t<float> heights;  // (samples y, samples x), m
  Eigen::Vector2d terrain_origin = Eigen::Vector2d::Zero();
  double terrain_resolution = 0;
  Eigen::Vector3f terrain_color = Eigen::Vector3f::Zero();
  std::array<double, 4> geofence{};
  py::list classes;     // ObjectClassSpec, by class index
  py::list primitives;  // Primitive, by World::primitives() index
};

WorldInfo worldInfo(const World& w) {
  const Terrain& t = w.terrain();
  WorldInfo info;
  info.name = w.spec().name;
  info.source = w.spec().source;
  info.layout_seed = w.layoutSeed();
  info.heights = py::array_t<float>({t.samplesY(), t.samplesX()});
  std::copy(t.heights().begin(), t.heights().end(), info.heights.mutable_data());
  info.terrain_origin = t.origin();
  info.terrain_resolution = t.resolution();
  info.terrain_color = w.spec().terrain.color;
  info.geofence = w.spec().geofence;
  for (const ObjectClassSpec& c : w.spec().classes) info.classes.append(py::cast(c));
  for (const Primitive& p : w.primitives()) info.primitives.append(py::cast(p));
  return info;
}

// Returns a copy: numpy arrays of a struct's Eigen members are the caller's own.
template <typename T, typename M>
auto copyOf(M T::*member) {
  return [member](const T& t) { return M(t.*member); };
}

py::tuple vfov(const LidarSpec& l) { return py::make_tuple(l.vfov_min_deg, l.vfov_max_deg); }

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "husky_sim: Bullet + Embree off-road Husky simulator (C++ core)";
  py::register_exception<WorldFileError>(m, "WorldFileError", PyExc_ValueError);

  py::class_<SimulatorOptions>(m, "SimulatorOptions")
      .def(py::init<>())
      .def_readwrite("odometry_noise", &SimulatorOptions::odometry_noise)
      .def_readwrite("start_clearance", &SimulatorOptions::start_clearance)
      .def_readwrite("start_max_slope", &SimulatorOptions::start_max_slope)
      .def_property(
          "capsize_angle", [](const SimulatorOptions& o) { return o.heuristics.capsize_angle; },
          [](SimulatorOptions& o, double v) { o.heuristics.capsize_angle = v; });

  py::class_<RobotState>(m, "RobotState",
                         "The robot's true state: base_link in the world (map) frame. Read-only.")
      .def_property_readonly("x", [](const RobotState& s) { return s.pose.translation().x(); })
      .def_property_readonly("y", [](const RobotState& s) { return s.pose.translation().y(); })
      .def_property_readonly("z", [](const RobotState& s) { return s.pose.translation().z(); })
      .def_readonly("roll", &RobotState::roll)
      .def_readonly("pitch", &RobotState::pitch)
      .def_readonly("yaw", &RobotState::yaw)
      .def_readonly("forward_speed", &RobotState::forward_speed)
      .def_readonly("yaw_rate", &RobotState::yaw_rate)
      .def_readonly("on_ground", &RobotState::on_ground)
      .def_property_readonly(
          "pose", [](const RobotState& s) { return Eigen::Matrix4d(s.pose.matrix()); },
          "4x4 pose of base_link in the world (a new array at each read).")
      .def("__repr__", [](const RobotState& s) {
        const Eigen::Vector3d p = s.pose.translation();
        return py::str("RobotState(x={:.3f}, y={:.3f}, z={:.3f}, yaw={:.3f})")
            .format(p.x(), p.y(), p.z(), s.yaw);
      });

  py::class_<Odometry>(m, "Odometry",
                       "Wheel odometry in the odom frame (starts at the origin at reset). "
                       "Read-only.")
      .def_readonly("x", &Odometry::x)
      .def_readonly("y", &Odometry::y)
      .def_readonly("yaw", &Odometry::yaw)
      .def_readonly("v", &Odometry::v)
      .def_readonly("w", &Odometry::w)
      .def("__repr__", [](const Odometry& o) {
        return py::str("Odometry(x={:.3f}, y={:.3f}, yaw={:.3f}, v={:.3f}, w={:.3f})")
            .format(o.x, o.y, o.yaw, o.v, o.w);
      });

  py::class_<ImuReading>(m, "ImuReading", "The IMU of base_link at this frame. Read-only.")
      .def_property_readonly(
          "orientation_xyzw",
          [](const ImuReading& i) {
            return Eigen::Vector4d(i.orientation.x(), i.orientation.y(), i.orientation.z(),
                                   i.orientation.w());
          },
          "Quaternion (x, y, z, w) of base_link in the world.")
      .def_property_readonly("angular_velocity", copyOf(&ImuReading::angular_velocity),
                             "rad/s in base_link.")
      .def_property_readonly("linear_acceleration", copyOf(&ImuReading::linear_acceleration),
                             "m/s^2 in base_link, gravity included.");

  py::dict event_codes;  // hip_msgs/CollisionEvent.type by name
  for (EventType type : kEventTypes) event_codes[toString(type)] = static_cast<int>(type);
  m.attr("EVENT_CODES") = event_codes;
  py::list heuristics;
  for (EventType type : kHeuristicEvents) heuristics.append(toString(type));
  m.attr("HEURISTIC_EVENTS") = py::tuple(heuristics);

  py::class_<Event>(m, "Event",
                    "A collision heuristic that fired (stuck, trapped, capsized) or a rigid "
                    "part first touched (contact). Read-only.")
      .def_property_readonly(
          "type", [](const Event& e) { return toString(e.type); },
          "stuck, trapped, capsized or contact.")
      .def_readonly("time", &Event::time, "s, simulation time.")
      .def_property_readonly("x", [](const Event& e) { return e.position.x(); })
      .def_property_readonly("y", [](const Event& e) { return e.position.y(); })
      .def_readonly("value", &Event::value, "The quantity that crossed its threshold (contact: 0).")
      .def_readonly("label", &Event::label, "contact: the touched part's class label; else ''.")
      .def_readonly("part", &Event::part,
                    "contact: the touched part's index in world_info().primitives; else -1.")
      .def("__repr__", [](const Event& e) {
        return py::str("Event(type='{}', time={:.3f}, x={:.3f}, y={:.3f})")
            .format(toString(e.type), e.time, e.position.x(), e.position.y());
      });

  py::class_<CollisionHeuristics>(
      m, "CollisionHeuristics",
      "The paper's stuck / trapped / capsized heuristics on their own, fed with a pose "
      "and the roll and pitch (odometry and IMU, e.g. from a rosbag): what the simulator "
      "runs at every frame. Each type fires at most once until reset().")
      .def(py::init([](double capsize_angle) {
             CollisionHeuristicsParams p;
             p.capsize_angle = capsize_angle;
             p.validate();
             return CollisionHeuristics(p);
           }),
           py::arg("capsize_angle") = CollisionHeuristicsParams().capsize_angle)
      .def(
          "reset",
          [](CollisionHeuristics& h, double time, double x, double y) {
            h.reset(time, Eigen::Vector2d(x, y));
          },
          py::arg("time"), py::arg("x"), py::arg("y"),
          "Restarts every window at (time, x, y): nothing fires on evidence from before.")
      .def(
          "update",
          [](CollisionHeuristics& h, double time, double x, double y, double roll, double pitch) {
            return h.update(time, Eigen::Vector2d(x, y), roll, pitch);
          },
          py::arg("time"), py::arg("x"), py::arg("y"), py::arg("roll"), py::arg("pitch"),
          "The Events that fired at this update (usually none).")
      .def_property_readonly("params", [](const CollisionHeuristics& h) {
        const CollisionHeuristicsParams& p = h.params();
        py::dict d;
        d["stuck_time"] = p.stuck_time;
        d["stationary_radius"] = p.stationary_radius;
        d["trapped_window"] = p.trapped_window;
        d["trapped_distance"] = p.trapped_distance;
        d["capsize_angle"] = p.capsize_angle;
        return d;
      });

  py::class_<FrameResult>(m, "FrameResult", "What one step() produced. Read-only.")
      .def_readonly("events", &FrameResult::events, "The Events of this frame (usually none).")
      .def_readonly("rigid_contacts", &FrameResult::rigid_contacts,
                    "Rigid parts touched this frame (ground truth; every frame a touch lasts).")
      .def_readonly("camera_due", &FrameResult::camera_due,
                    "A camera frame falls on this frame (by the camera rate).")
      .def_readonly("lidar_due", &FrameResult::lidar_due,
                    "A LiDAR scan falls on this frame (by the LiDAR rate).");

  py::class_<CameraIntrinsics>(m, "CameraIntrinsics",
                               "Pinhole intrinsics of the camera's optical frame, pixels. "
                               "Read-only.")
      .def_readonly("fx", &CameraIntrinsics::fx)
      .def_readonly("fy", &CameraIntrinsics::fy)
      .def_readonly("cx", &CameraIntrinsics::cx)
      .def_readonly("cy", &CameraIntrinsics::cy)
      .def_readonly("width", &CameraIntrinsics::width)
      .def_readonly("height", &CameraIntrinsics::height);

  py::class_<CameraSpec>(m, "CameraSpec", "The world's RGB-D camera (its sim.camera). Read-only.")
      .def_readonly("width", &CameraSpec::width)
      .def_readonly("height", &CameraSpec::height)
      .def_readonly("hfov_deg", &CameraSpec::hfov_deg)
      .def_readonly("rate_hz", &CameraSpec::rate_hz)
      .def_readonly("max_range", &CameraSpec::max_range)
      .def_readonly("pitch_deg", &CameraSpec::pitch_deg)
      .def_property_readonly("mount", copyOf(&CameraSpec::mount), "m in base_link.");

  py::class_<LidarSpec>(m, "LidarSpec", "The world's LiDAR (its sim.lidar). Read-only.")
      .def_readonly("beams", &LidarSpec::beams)
      .def_property_readonly("vfov_deg", &vfov, "(lowest, highest) beam elevation.")
      .def_readonly("horizontal_samples", &LidarSpec::horizontal_samples)
      .def_readonly("rate_hz", &LidarSpec::rate_hz)
      .def_readonly("max_range", &LidarSpec::max_range)
      .def_property_readonly("mount", copyOf(&LidarSpec::mount), "m in base_link.");

  py::class_<SimSpec>(m, "SimSpec",
                      "The world's frame and physics rates and sensors, as benchmarks report "
                      "them. Read-only.")
      .def_readonly("frame_rate_hz", &SimSpec::frame_rate_hz)
      .def_readonly("physics_rate_hz", &SimSpec::physics_rate_hz)
      .def_readonly("camera", &SimSpec::camera)
      .def_readonly("lidar", &SimSpec::lidar)
      .def(
          "to_dict",
          [](const SimSpec& sim) {
            py::dict camera, lidar, d;
            camera["width"] = sim.camera.width;
            camera["height"] = sim.camera.height;
            camera["hfov_deg"] = sim.camera.hfov_deg;
            camera["rate_hz"] = sim.camera.rate_hz;
            camera["max_range"] = sim.camera.max_range;
            camera["pitch_deg"] = sim.camera.pitch_deg;
            camera["mount"] = sim.camera.mount;
            lidar["beams"] = sim.lidar.beams;
            lidar["vfov_deg"] = vfov(sim.lidar);
            lidar["horizontal_samples"] = sim.lidar.horizontal_samples;
            lidar["rate_hz"] = sim.lidar.rate_hz;
            lidar["max_range"] = sim.lidar.max_range;
            lidar["mount"] = sim.lidar.mount;
            d["frame_rate_hz"] = sim.frame_rate_hz;
            d["physics_rate_hz"] = sim.physics_rate_hz;
            d["camera"] = camera;
            d["lidar"] = lidar;
            return d;
          },
          "The same as nested dicts (mounts as numpy arrays), for a JSON report.");

  py::class_<ObjectClassSpec>(m, "ObjectClass",
                              "An object class of the world file: what pictures need of it. "
                              "Read-only.")
      .def_readonly("name", &ObjectClassSpec::name)
      .def_readonly("label", &ObjectClassSpec::label)
      .def_readonly("rigid", &ObjectClassSpec::rigid)
      .def_property_readonly(
          "part_colors",
          [](const ObjectClassSpec& c) {
            std::vector<Eigen::Vector3f> colors;
            for (const PartSpec& p : c.parts) colors.push_back(p.color);
            return colors;
          },
          "Linear RGB albedo (float32) of each part, by part index.");

  py::class_<Primitive>(m, "Primitive", "One placed part of an object; sizes in m. Read-only.")
      .def_property_readonly(
          "shape", [](const Primitive& p) { return toString(p.shape); },
          "box, cylinder, sphere or cone.")
      .def_property_readonly("base", copyOf(&Primitive::base),
                             "Centre of its bottom in the world frame.")
      .def_readonly("yaw", &Primitive::yaw)
      .def_readonly("radius", &Primitive::radius)
      .def_readonly("length", &Primitive::length)
      .def_readonly("width", &Primitive::width)
      .def_readonly("height", &Primitive::height)
      .def_readonly("class_index", &Primitive::class_index)
      .def_readonly("part_index", &Primitive::part_index)
      .def_readonly("object_index", &Primitive::object_index)
      .def_readonly("rigid", &Primitive::rigid, "It stops the robot.");

  py::class_<WorldInfo>(m, "WorldInfo",
                        "What a picture or a marker array needs of a world: terrain, geofence, "
                        "classes and primitives. Read-only.")
      .def_readonly("name", &WorldInfo::name)
      .def_readonly("source", &WorldInfo::source)
      .def_readonly("layout_seed", &WorldInfo::layout_seed)
      .def_readonly("heights", &WorldInfo::heights,
                    "float32 (samples y, samples x) terrain heights, m.")
      .def_property_readonly("terrain_origin", copyOf(&WorldInfo::terrain_origin),
                             "(x, y) of heights[0, 0].")
      .def_readonly("terrain_resolution", &WorldInfo::terrain_resolution)
      .def_property_readonly("terrain_color", copyOf(&WorldInfo::terrain_color))
      .def_property_readonly(
          "geofence",
          [](const WorldInfo& i) {
            const auto& g = i.geofence;
            return py::make_tuple(g[0], g[1], g[2], g[3]);
          },
          "(x_min, x_max, y_min, y_max).")
      .def_readonly("classes", &WorldInfo::classes, "ObjectClass by class index.")
      .def_readonly("primitives", &WorldInfo::primitives,
                    "Primitive by index (the camera's and LiDAR's primitive ids).");

  py::class_<Simulator>(m, "Simulator")
      .def(py::init([](const std::string& world_file, std::uint64_t layout_seed,
                       const SimulatorOptions& options) {
             return std::make_unique<Simulator>(loadWorldSpec(world_file), layout_seed, options);
           }),
           py::arg("world_file"), py::arg("layout_seed") = 0,
           py::arg("options") = SimulatorOptions{},
           "Loads a world file and builds the layout of `layout_seed`.")
      .def("reset", py::overload_cast<std::uint64_t>(&Simulator::reset), py::arg("seed"),
           "Random free start pose drawn from `seed`.")
      .def(
          "reset_at",
          [](Simulator& s, double x, double y, double yaw, std::uint64_t seed) {
            s.reset(Eigen::Vector2d(x, y), yaw, seed);
          },
          py::arg("x"), py::arg("y"), py::arg("yaw"), py::arg("seed") = 0)
      .def("step", &Simulator::step, py::arg("v"), py::arg("w"),
           "One frame under (v m/s, w rad/s): its FrameResult.")
      .def_property_readonly("time", &Simulator::time)
      .def_property_readonly("frame", &Simulator::frame)
      .def_property_readonly("frame_dt", &Simulator::frameDt)
      .def("state", &Simulator::state, "The true RobotState.")
      .def("odometry", &Simulator::odometry, "Wheel Odometry in the odom frame.")
      .def("imu", &Simulator::imu, "The ImuReading of this frame.")
      .def(
          "camera",
          [](const Simulator& s, const std::optional<Eigen::Matrix4d>& base_pose) {
            CameraFrame f;
            {
              py::gil_scoped_release release;
              if (base_pose) {
                s.renderCamera(Eigen::Isometry3d(*base_pose), f);
              } else {
                s.renderCamera(f);
              }
            }
            py::array_t<std::uint8_t> rgb({f.height, f.width, 3});
            std::copy(f.rgb.begin(), f.rgb.end(), rgb.mutable_data());
            py::array_t<float> depth({f.height, f.width});
            std::copy(f.depth.begin(), f.depth.end(), depth.mutable_data());
            py::array_t<int> primitive({f.height, f.width});
            std::copy(f.primitive.begin(), f.primitive.end(), primitive.mutable_data());
            return py::make_tuple(rgb, depth, primitive);
          },
          py::arg("base_pose") = py::none(),
          "(rgb uint8 HxWx3, depth float32 HxW in m, +inf beyond range, primitive int32 HxW) "
          "seen from base_pose (4x4, e.g. an earlier state().pose; default: now).")
      .def(
          "lidar",
          [](const Simulator& s, const std::optional<Eigen::Matrix4d>& base_pose) {
            LidarScan scan;
            {
              py::gil_scoped_release release;
              if (base_pose) {
                s.scanLidar(Eigen::Isometry3d(*base_pose), scan);
              } else {
                s.scanLidar(scan);
              }
            }
            const auto n = static_cast<py::ssize_t>(scan.points.size());
            py::array_t<float> points({n, static_cast<py::ssize_t>(3)});
            float* out = points.mutable_data();
            for (py::ssize_t i = 0; i < n; ++i) {
              for (int k = 0; k < 3; ++k) out[3 * i + k] = scan.points[i][k];
            }
            py::array_t<int> primitive(n);
            std::copy(scan.primitive.begin(), scan.primitive.end(), primitive.mutable_data());
            py::array_t<std::uint16_t> ring(n);
            std::copy(scan.ring.begin(), scan.ring.end(), ring.mutable_data());
            return py::make_tuple(points, primitive, ring);
          },
          py::arg("base_pose") = py::none(),
          "(points float32 Nx3 in the LiDAR frame, primitive int32 N, ring uint16 N) "
          "scanned from base_pose (4x4, e.g. an earlier state().pose; default: now).")
      .def(
          "obstacle_map",
          [](const Simulator& s, double resolution) {
            const ObstacleMap map = s.world().obstacleMap(resolution);
            py::array_t<std::uint8_t> grid({map.height, map.width});
            std::copy(map.data.begin(), map.data.end(), grid.mutable_data());
            return py::make_tuple(grid, Eigen::Vector2d(map.origin), map.resolution);
          },
          py::arg("resolution") = 0.1,
          "Ground truth (grid uint8 HxW, rows along y; origin (x, y) of cell (0, 0); resolution).")
      .def(
          "global_map",
          [](const Simulator& s, double resolution, double max_slope_deg) {
            const ObstacleMap map = s.world().globalMap(resolution, max_slope_deg);
            py::array_t<std::uint8_t> grid({map.height, map.width});
            std::copy(map.data.begin(), map.data.end(), grid.mutable_data());
            return py::make_tuple(grid, Eigen::Vector2d(map.origin), map.resolution);
          },
          py::arg("resolution") = 0.25, py::arg("max_slope_deg") = 0.0,
          "The Oracle's map as husky_sim_node publishes it: obstacle_map with the outside "
          "of the geofence blocked.")
      .def(
          "odom_to_base",
          [](const Simulator& s) { return Eigen::Matrix4d(s.odomToBase().matrix()); },
          "4x4 odom -> base_link as the node's tf gives it (wheel odometry in the plane).")
      .def(
          "map_to_odom", [](const Simulator& s) { return Eigen::Matrix4d(s.mapToOdom().matrix()); },
          "4x4 map -> odom as the node's tf gives it.")
      .def(
          "camera_pose",
          [](const Simulator& s) {
            return Eigen::Matrix4d((s.state().pose * s.camera().opticalInBase()).matrix());
          },
          "4x4 pose of the camera's optical frame (x right, y down, z forward) in the world.")
      .def(
          "lidar_pose",
          [](const Simulator& s) {
            return Eigen::Matrix4d((s.state().pose * s.lidar().sensorInBase()).matrix());
          },
          "4x4 pose of the LiDAR frame in the world.")
      .def("camera_intrinsics",
           [](const Simulator& s) {
             const Camera& c = s.camera();
             return CameraIntrinsics{c.fx(), c.fy(),         c.cx(),
                                     c.cy(), c.spec().width, c.spec().height};
           })
      .def(
          "sensor_config", [](const Simulator& s) { return s.world().spec().sim; },
          "The world's SimSpec (a copy).")
      .def("rigid_clearance",
           [](const Simulator& s, double x, double y) {
             return s.world().rigidClearance(Eigen::Vector2d(x, y));
           })
      .def(
          "inside_geofence",
          [](const Simulator& s, double x, double y, double margin) {
            return s.world().insideGeofence(Eigen::Vector2d(x, y), margin);
          },
          py::arg("x"), py::arg("y"), py::arg("margin") = 0.0)
      .def("terrain_height",
           [](const Simulator& s, double x, double y) { return s.world().terrain().height(x, y); })
      .def(
          "world_info", [](const Simulator& s) { return worldInfo(s.world()); },
          "The WorldInfo of this world and layout (a new one at each call).");
}
