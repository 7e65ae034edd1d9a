// Python module husky_sim._core over the C++ simulator (pybind11). Arrays come
// back as numpy arrays; the Python package husky_sim re-exports these names.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "husky_sim/simulator.hpp"

namespace py = pybind11;
using namespace husky_sim;

namespace {

py::dict stateDict(const RobotState& s) {
  py::dict d;
  const Eigen::Vector3d p = s.pose.translation();
  d["x"] = p.x();
  d["y"] = p.y();
  d["z"] = p.z();
  d["roll"] = s.roll;
  d["pitch"] = s.pitch;
  d["yaw"] = s.yaw;
  d["forward_speed"] = s.forward_speed;
  d["yaw_rate"] = s.yaw_rate;
  d["on_ground"] = s.on_ground;
  d["pose"] = Eigen::Matrix4d(s.pose.matrix());
  return d;
}

py::list eventList(const FrameResult& r) {
  py::list events;
  std::size_t contact = 0;
  for (const Event& e : r.events) {
    py::dict d;
    d["type"] = toString(e.type);
    d["time"] = e.time;
    d["x"] = e.position.x();
    d["y"] = e.position.y();
    d["value"] = e.value;
    d["label"] = e.type == EventType::Contact ? r.contact_labels.at(contact++) : std::string();
    events.append(d);
  }
  return events;
}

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
      .def(
          "step",
          [](Simulator& s, double v, double w) {
            const FrameResult r = s.step(v, w);
            py::dict d;
            d["events"] = eventList(r);
            d["rigid_contacts"] = r.rigid_contacts;
            d["camera_due"] = r.camera_due;
            d["lidar_due"] = r.lidar_due;
            return d;
          },
          py::arg("v"), py::arg("w"),
          "One frame under (v m/s, w rad/s): {'events': [...], 'rigid_contacts' (parts touched "
          "this frame, ground truth), 'camera_due', 'lidar_due'}.")
      .def_property_readonly("time", &Simulator::time)
      .def_property_readonly("frame", &Simulator::frame)
      .def_property_readonly("frame_dt", &Simulator::frameDt)
      .def("state", [](const Simulator& s) { return stateDict(s.state()); })
      .def("odometry",
           [](const Simulator& s) {
             const Odometry o = s.odometry();
             py::dict d;
             d["x"] = o.x;
             d["y"] = o.y;
             d["yaw"] = o.yaw;
             d["v"] = o.v;
             d["w"] = o.w;
             return d;
           })
      .def("imu",
           [](const Simulator& s) {
             const ImuReading i = s.imu();
             py::dict d;
             d["orientation_xyzw"] = Eigen::Vector4d(i.orientation.x(), i.orientation.y(),
                                                     i.orientation.z(), i.orientation.w());
             d["angular_velocity"] = i.angular_velocity;
             d["linear_acceleration"] = i.linear_acceleration;
             return d;
           })
      .def(
          "camera",
          [](const Simulator& s) {
            CameraFrame f;
            {
              py::gil_scoped_release release;
              s.renderCamera(f);
            }
            py::array_t<std::uint8_t> rgb({f.height, f.width, 3});
            std::copy(f.rgb.begin(), f.rgb.end(), rgb.mutable_data());
            py::array_t<float> depth({f.height, f.width});
            std::copy(f.depth.begin(), f.depth.end(), depth.mutable_data());
            py::array_t<int> primitive({f.height, f.width});
            std::copy(f.primitive.begin(), f.primitive.end(), primitive.mutable_data());
            return py::make_tuple(rgb, depth, primitive);
          },
          "(rgb uint8 HxWx3, depth float32 HxW in m, +inf beyond range, primitive int32 HxW).")
      .def(
          "lidar",
          [](const Simulator& s) {
            LidarScan scan;
            {
              py::gil_scoped_release release;
              s.scanLidar(scan);
            }
            const auto n = static_cast<py::ssize_t>(scan.points.size());
            py::array_t<float> points({n, static_cast<py::ssize_t>(3)});
            for (py::ssize_t i = 0; i < n; ++i) {
              for (int k = 0; k < 3; ++k) points.mutable_at(i, k) = scan.points[i][k];
            }
            py::array_t<int> primitive(n);
            std::copy(scan.primitive.begin(), scan.primitive.end(), primitive.mutable_data());
            py::array_t<std::uint16_t> ring(n);
            std::copy(scan.ring.begin(), scan.ring.end(), ring.mutable_data());
            return py::make_tuple(points, primitive, ring);
          },
          "(points float32 Nx3 in the LiDAR frame, primitive int32 N, ring uint16 N).")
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
          [](const Simulator& s, double resolution) {
            const ObstacleMap map = s.world().globalMap(resolution);
            py::array_t<std::uint8_t> grid({map.height, map.width});
            std::copy(map.data.begin(), map.data.end(), grid.mutable_data());
            return py::make_tuple(grid, Eigen::Vector2d(map.origin), map.resolution);
          },
          py::arg("resolution") = 0.25,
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
             py::dict d;
             d["fx"] = c.fx();
             d["fy"] = c.fy();
             d["cx"] = c.cx();
             d["cy"] = c.cy();
             d["width"] = c.spec().width;
             d["height"] = c.spec().height;
             return d;
           })
      .def("sensor_config",
           [](const Simulator& s) {
             // The world's sensor configuration, as benchmarks report it.
             const SimSpec& sim = s.world().spec().sim;
             py::dict camera, lidar, d;
             camera["width"] = sim.camera.width;
             camera["height"] = sim.camera.height;
             camera["hfov_deg"] = sim.camera.hfov_deg;
             camera["rate_hz"] = sim.camera.rate_hz;
             camera["max_range"] = sim.camera.max_range;
             camera["pitch_deg"] = sim.camera.pitch_deg;
             camera["mount"] = sim.camera.mount;
             lidar["beams"] = sim.lidar.beams;
             lidar["vfov_deg"] = py::make_tuple(sim.lidar.vfov_min_deg, sim.lidar.vfov_max_deg);
             lidar["horizontal_samples"] = sim.lidar.horizontal_samples;
             lidar["rate_hz"] = sim.lidar.rate_hz;
             lidar["max_range"] = sim.lidar.max_range;
             lidar["mount"] = sim.lidar.mount;
             d["frame_rate_hz"] = sim.frame_rate_hz;
             d["physics_rate_hz"] = sim.physics_rate_hz;
             d["camera"] = camera;
             d["lidar"] = lidar;
             return d;
           })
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
      .def("world_info", [](const Simulator& s) {
        // What a picture or a marker array needs: terrain, geofence, classes, primitives.
        const World& w = s.world();
        const Terrain& t = w.terrain();
        py::dict d;
        d["name"] = w.spec().name;
        d["source"] = w.spec().source;
        d["layout_seed"] = w.layoutSeed();
        py::array_t<float> heights({t.samplesY(), t.samplesX()});
        std::copy(t.heights().begin(), t.heights().end(), heights.mutable_data());
        d["heights"] = heights;
        d["terrain_origin"] = Eigen::Vector2d(t.origin());
        d["terrain_resolution"] = t.resolution();
        d["terrain_color"] = Eigen::Vector3f(w.spec().terrain.color);
        const auto& g = w.spec().geofence;
        d["geofence"] = py::make_tuple(g[0], g[1], g[2], g[3]);
        py::list classes;
        for (const ObjectClassSpec& c : w.spec().classes) {
          py::dict cd;
          cd["name"] = c.name;
          cd["label"] = c.label;
          cd["rigid"] = c.rigid;
          py::list colors;
          for (const PartSpec& p : c.parts) colors.append(Eigen::Vector3f(p.color));
          cd["part_colors"] = colors;
          classes.append(cd);
        }
        d["classes"] = classes;
        py::list prims;
        for (const Primitive& p : w.primitives()) {
          py::dict pd;
          pd["shape"] = toString(p.shape);
          pd["base"] = Eigen::Vector3d(p.base);
          pd["yaw"] = p.yaw;
          pd["radius"] = p.radius;
          pd["length"] = p.length;
          pd["width"] = p.width;
          pd["height"] = p.height;
          pd["class_index"] = p.class_index;
          pd["part_index"] = p.part_index;
          pd["object_index"] = p.object_index;
          pd["rigid"] = p.rigid;
          prims.append(pd);
        }
        d["primitives"] = prims;
        return d;
      });
}
