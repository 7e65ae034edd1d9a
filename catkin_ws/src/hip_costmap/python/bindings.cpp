// Python module hip_costmap._core: the traversability map for in-process
// evaluation and benchmarks, the same code as hip_costmap_node runs.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "hip_costmap/traversability_map.hpp"

namespace py = pybind11;
using namespace hip_costmap;

namespace {

CostmapParams paramsFrom(const py::dict& values) {
  CostmapParams params;
  for (const auto& item : values) {
    setParam(params, py::str(item.first), item.second.cast<double>());
  }
  params.validate();
  return params;
}

std::vector<Eigen::Vector3f> pointsFrom(
    const py::array_t<float, py::array::c_style | py::array::forcecast>& a) {
  if (a.ndim() != 2 || a.shape(1) != 3)
    throw std::invalid_argument("points must be an N x 3 array");
  std::vector<Eigen::Vector3f> points(a.shape(0));
  auto r = a.unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i)
    points[i] = Eigen::Vector3f(r(i, 0), r(i, 1), r(i, 2));
  return points;
}

template <typename T>
py::array_t<T> square(const std::vector<T>& v, int n, T before_update = T{}) {
  // Before the first update_grid the layers are empty: `before_update` everywhere, not
  // whatever the memory held.
  py::array_t<T> out({n, n});
  std::fill_n(out.mutable_data(), static_cast<std::size_t>(n) * n, before_update);
  std::copy_n(v.begin(), std::min(v.size(), static_cast<std::size_t>(n) * n), out.mutable_data());
  return out;
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "hip_costmap: LiDAR -> OctoMap -> traversability grid -> normalised cost (C++ core)";
  m.def("param_names", &paramNames);
  m.attr("NODE_KEYS") = nodeParamTable().names();  // hip_costmap_node's own keys
  m.attr("LETHAL_COST") = kLethalCost;
  m.attr("CELL_FEATURES") =
      std::vector<std::string>(cellFeatureNames().begin(),
                               cellFeatureNames().end());  // C' of a cell that holds an obstacle
  m.def(
      "node_defaults",
      [] {
        CostmapNodeParams d;
        py::dict out;
        nodeParamTable().forEach(
            d, [&](const std::string& key, auto& value) { out[py::str(key)] = value; });
        return out;
      },
      "hip_costmap_node's own keys with their defaults (CostmapNodeParams).");
  m.def("default_params", [] {
    py::dict d;
    const CostmapParams p;
    for (const auto& name : paramNames()) d[py::str(name)] = getParam(p, name);
    return d;
  });

  py::class_<ScanStats>(m, "ScanStats", "What one insert_scan did with its points.")
      .def_readonly("points", &ScanStats::points)
      .def_readonly("dropped_invalid", &ScanStats::dropped_invalid)
      .def_readonly("dropped_self", &ScanStats::dropped_self)
      .def_readonly("dropped_near", &ScanStats::dropped_near)
      .def_readonly("hits", &ScanStats::hits)
      .def_readonly("cleared", &ScanStats::cleared)
      .def("__repr__", [](const ScanStats& s) {
        return "ScanStats(points=" + std::to_string(s.points) + ", hits=" + std::to_string(s.hits) +
               ", cleared=" + std::to_string(s.cleared) + ")";
      });

  py::class_<TraversabilityMap>(m, "TraversabilityMap")
      .def(py::init([](const py::dict& params) { return TraversabilityMap(paramsFrom(params)); }),
           py::arg("params") = py::dict(), "Parameters by name; unknown names raise ValueError.")
      .def(
          "insert_scan",
          [](TraversabilityMap& map,
             const py::array_t<float, py::array::c_style | py::array::forcecast>& points,
             const Eigen::Vector3d& origin, const Eigen::Matrix4d& robot_pose) {
            Eigen::Isometry3d pose(robot_pose);
            return map.insertScan(pointsFrom(points), origin, pose);
          },
          py::arg("points"), py::arg("sensor_origin"), py::arg("robot_pose"),
          "Points N x 3 in the map frame, the sensor origin, the 4x4 base_link pose.")
      .def("update_grid", &TraversabilityMap::updateGrid)
      .def("clear", &TraversabilityMap::clear)
      .def_property_readonly("voxels", &TraversabilityMap::voxels)
      .def_property_readonly("octree_nodes", &TraversabilityMap::octreeNodes)
      .def_property_readonly("origin", &TraversabilityMap::origin)
      .def_property_readonly("resolution", &TraversabilityMap::resolution)
      .def_property_readonly("cells", &TraversabilityMap::cells)
      .def("obstacles", [](const TraversabilityMap& m) { return square(m.obstacles(), m.cells()); })
      .def("raw",
           [](const TraversabilityMap& m) { return square(m.raw(), m.cells(), kUnknownCost); })
      .def("cost", [](const TraversabilityMap& m) { return square(m.cost().data, m.cells()); })
      .def("cost_at",
           [](const TraversabilityMap& m, double x, double y) { return m.cost().at(x, y); })
      .def(
          "costs",
          [](const TraversabilityMap& m,
             const py::array_t<double, py::array::c_style | py::array::forcecast>& xy) {
            if (xy.shape(xy.ndim() - 1) != 2)
              throw std::invalid_argument("positions must end in 2 (x, y)");
            std::vector<Eigen::Vector2d> positions(xy.size() / 2);
            const double* d = xy.data();
            for (std::size_t k = 0; k < positions.size(); ++k)
              positions[k] = {d[2 * k], d[2 * k + 1]};
            std::vector<float> out;
            m.cost().costs(positions, out);
            std::vector<py::ssize_t> shape(xy.shape(), xy.shape() + xy.ndim() - 1);
            py::array_t<float> result(shape);
            std::copy(out.begin(), out.end(), result.mutable_data());
            return result;
          },
          "C_costmap at positions (..., 2) in the map frame; nearest cell, outside = unknown cost.")
      .def("occupied_voxels",
           [](const TraversabilityMap& m) {
             std::vector<Eigen::Vector3d> out;
             m.forEachOccupied([&](const Eigen::Vector3d& p) { out.push_back(p); });
             return out;
           })
      .def(
          "voxel_log_odds",
          [](const TraversabilityMap& m) {
            std::vector<float> flat;
            m.forEachVoxel([&](const Eigen::Vector3d& p, float log_odds) {
              flat.insert(flat.end(), {float(p.x()), float(p.y()), float(p.z()), log_odds});
            });
            py::array_t<float> out({py::ssize_t(flat.size() / 4), py::ssize_t(4)});
            std::copy(flat.begin(), flat.end(), out.mutable_data());
            return out;
          },
          "(N, 4) x, y, z (odom) and log-odds of every voxel held, occupied or not.")
      .def(
          "set_grass_classifier",
          [](TraversabilityMap& m, std::shared_ptr<const GrassClassifier> c) {
            m.setGrassClassifier(std::move(c));
          },
          py::arg("classifier").none(true),
          "From the next update_grid, take the cells `classifier` calls passable out of the "
          "obstacle layer (None: none).")
      .def("passable", [](const TraversabilityMap& m) { return square(m.passable(), m.cells()); })
      .def(
          "cell_features",
          [](const TraversabilityMap& m, double range) {
            std::vector<int> cells;
            std::vector<float> features;
            m.cellFeatures(range, cells, features);
            py::array_t<int> ij({py::ssize_t(cells.size()), py::ssize_t(2)});
            int* d = ij.mutable_data();
            for (std::size_t k = 0; k < cells.size(); ++k) {
              d[2 * k] = cells[k] % m.cells();
              d[2 * k + 1] = cells[k] / m.cells();
            }
            py::array_t<float> f({py::ssize_t(cells.size()), py::ssize_t(kCellFeatures)});
            std::copy(features.begin(), features.end(), f.mutable_data());
            return py::make_tuple(ij, f);
          },
          py::arg("range"),
          "((M, 2) cells (i = column, j = row), (M, F) features): the band's obstacle cells "
          "within `range` m of the robot at the last update_grid, what the grass classifier "
          "reads (CELL_FEATURES).");

  py::class_<GrassClassifier, std::shared_ptr<GrassClassifier>>(
      m, "GrassClassifier", "Gradient-boosted trees: P(rigid) of an obstacle cell.")
      .def(py::init([](const std::string& path) {
             return std::const_pointer_cast<GrassClassifier>(GrassClassifier::load(path));
           }),
           py::arg("path"))
      .def_property_readonly("threshold", &GrassClassifier::threshold)
      .def_property_readonly("range", &GrassClassifier::range)
      .def(
          "with_threshold",
          [](const GrassClassifier& c, double threshold) {
            return std::const_pointer_cast<GrassClassifier>(c.withThreshold(threshold));
          },
          py::arg("threshold"), "The same trees with another threshold.")
      .def(
          "rigid_probability",
          [](const GrassClassifier& c,
             const py::array_t<float, py::array::c_style | py::array::forcecast>& x) {
            if (x.ndim() != 2 || x.shape(1) != kCellFeatures)
              throw std::invalid_argument("features must be an M x " +
                                          std::to_string(kCellFeatures) + " array");
            py::array_t<double> out(x.shape(0));
            for (py::ssize_t k = 0; k < x.shape(0); ++k)
              out.mutable_data()[k] = c.rigidProbability(x.data() + k * kCellFeatures);
            return out;
          },
          "(M,) P(rigid) of (M, F) features.");

  // OctoMap's plain insertion (as octomap_server does), for the benchmark's baseline.
  py::class_<octomap::OcTree>(m, "PlainOcTree")
      .def(py::init([](const py::dict& params) {
        const CostmapParams p = paramsFrom(params);
        auto tree = std::make_unique<octomap::OcTree>(p.resolution);
        tree->setProbHit(p.prob_hit);
        tree->setProbMiss(p.prob_miss);
        tree->setClampingThresMin(p.clamp_min);
        tree->setClampingThresMax(p.clamp_max);
        tree->setOccupancyThres(p.occupancy_threshold);
        return tree;
      }))
      .def("insert_point_cloud",
           [](octomap::OcTree& tree,
              const py::array_t<float, py::array::c_style | py::array::forcecast>& points,
              const Eigen::Vector3d& origin, double max_range) {
             octomap::Pointcloud cloud;
             for (const Eigen::Vector3f& p : pointsFrom(points))
               cloud.push_back(p.x(), p.y(), p.z());
             tree.insertPointCloud(cloud, octomap::point3d(origin.x(), origin.y(), origin.z()),
                                   max_range);
           });
  m.def(
      "obstacles_of",
      [](const TraversabilityMap& map, const octomap::OcTree& tree) {
        return square(map.obstaclesOf(tree), map.cells());
      },
      "The obstacle layer `map`'s rule gives for another octree, on `map`'s current grid.");
}
