// Python module hip_planner._core: the Navigator (every decision hip_planner_node
// makes) for in-process, lockstep evaluation. Perception comes as Python callables.
#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <chrono>
#include <limits>
#include <memory>

#include "hip_planner/cost_to_go.hpp"
#include "hip_planner/navigator.hpp"
#include "hip_planner/navigator_params.hpp"
#include "hip_planner/node_params.hpp"

namespace py = pybind11;
using namespace hip_planner;

namespace {

// Parameters by the names of hip_bringup/config/hip_planner.yaml (navigator_params.hpp).
NavigatorParams paramsFrom(const py::dict& d) {
  std::map<std::string, ParamValue> values;
  std::string method = "hip";
  for (const auto& item : d) {
    const std::string k = py::str(item.first);
    const py::handle v = item.second;
    if (k == "method") {
      method = v.cast<std::string>();
    } else if (py::isinstance<py::str>(v)) {
      throw std::invalid_argument("navigator parameter '" + k + "': expected a number, got text");
    } else if (py::isinstance<py::sequence>(v)) {
      values[k] = v.cast<std::vector<double>>();
    } else {
      values[k] = {v.cast<double>()};
    }
  }
  return navigatorParamsFrom(values, method);
}

double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

py::array_t<double> asArray(const std::vector<Eigen::Vector2d>& positions) {
  py::array_t<double> a({static_cast<py::ssize_t>(positions.size()), py::ssize_t{2}});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t k = 0; k < positions.size(); ++k) {
    m(k, 0) = positions[k].x();
    m(k, 1) = positions[k].y();
  }
  return a;
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "hip_planner: the Navigator of hip_planner_node, for in-process evaluation (C++ core)";
  // hip_msgs/EpisodeStatus failure codes by name, from the one C++ definition.
  py::dict failure_codes;
  for (int code = 0; code < kFailureCount; ++code)
    failure_codes[toString(static_cast<Failure>(code))] = code;
  m.attr("FAILURE_CODES") = failure_codes;
  py::dict state_codes;
  for (auto state :
       {EpisodeState::Idle, EpisodeState::Active, EpisodeState::Succeeded, EpisodeState::Failed})
    state_codes[toString(state)] = static_cast<int>(state);
  m.attr("STATE_CODES") = state_codes;  // hip_msgs/EpisodeStatus states by name
  m.attr("NAVIGATOR_KEYS") = navigatorParamNames();
  m.attr("NODE_KEYS") = nodeParamTable().names();     // hip_planner_node's own keys
  m.attr("DEFAULT_PHI") = HybridPlannerParams{}.phi;  // the paper's phi*
  // where adaptive phi rose to in every record that states no phi_unfamiliar
  m.attr("DEFAULT_PHI_UNFAMILIAR") = HybridPlannerParams{}.phi_unfamiliar;
  m.attr("METHODS") = methodNames();  // the `method` parameter's values

  py::class_<NavigatorStatus>(m, "NavigatorStatus",
                              "What hip_msgs/EpisodeStatus carries, for the in-process path.")
      .def_property_readonly("state", [](const NavigatorStatus& s) { return toString(s.state); })
      .def_property_readonly("failure",
                             [](const NavigatorStatus& s) { return toString(s.failure); })
      .def_readonly("message", &NavigatorStatus::message)
      .def_readonly("learner_available", &NavigatorStatus::learner_available)
      .def_readonly("replans", &NavigatorStatus::replans)
      .def_readonly("recoveries", &NavigatorStatus::recoveries)
      .def_readonly("recovering", &NavigatorStatus::recovering)
      .def_readonly("elapsed", &NavigatorStatus::elapsed)
      .def_readonly("path_length", &NavigatorStatus::path_length)
      .def_readonly("distance_to_goal", &NavigatorStatus::distance_to_goal)
      .def_readonly("plan_cycle_ms", &NavigatorStatus::plan_cycle_ms)
      .def_readonly("learner_call_ms", &NavigatorStatus::learner_call_ms)
      .def_readonly("phi", &NavigatorStatus::phi)
      .def_readonly("unfamiliarity", &NavigatorStatus::unfamiliarity)
      .def_readonly("image_age", &NavigatorStatus::image_age)
      .def_readonly("goal_refused", &NavigatorStatus::goal_refused)
      .def("__repr__", [](const NavigatorStatus& s) {
        return "NavigatorStatus(state=" + std::string(toString(s.state)) +
               ", failure=" + toString(s.failure) + ", message='" + s.message +
               "', replans=" + std::to_string(s.replans) + ")";
      });

  py::class_<TrajectoryLibrary>(m, "TrajectoryLibrary")
      .def_static("load", &TrajectoryLibrary::load, py::arg("path"))
      .def("__len__", &TrajectoryLibrary::size)
      .def_property_readonly("horizon", &TrajectoryLibrary::horizon)
      .def(
          "positions",
          [](const TrajectoryLibrary& l) {
            py::array_t<double> a({static_cast<py::ssize_t>(l.size()),
                                   static_cast<py::ssize_t>(l.horizon()), py::ssize_t{2}});
            auto w = a.mutable_unchecked<3>();
            for (std::size_t k = 0; k < l.size(); ++k) {
              for (int h = 0; h < l.horizon(); ++h) {
                w(k, h, 0) = l[k].positions[h].x();
                w(k, h, 1) = l[k].positions[h].y();
              }
            }
            return a;
          },
          "(K, H, 2) positions in the robot frame.");

  py::class_<OccupancyGrid, std::shared_ptr<OccupancyGrid>>(
      m, "OccupancyGrid", "A 2D obstacle grid (what the cost-to-go plans on).")
      .def_readonly("origin", &OccupancyGrid::origin)
      .def_readonly("resolution", &OccupancyGrid::resolution)
      .def_readonly("width", &OccupancyGrid::width)
      .def_readonly("height", &OccupancyGrid::height)
      .def("blocked", [](const OccupancyGrid& g) {
        py::array_t<std::uint8_t> a(
            {static_cast<py::ssize_t>(g.height), static_cast<py::ssize_t>(g.width)});
        std::copy(g.data.begin(), g.data.end(), a.mutable_data());
        return a;
      });
  m.def(
      "lethal_cells",
      [](const py::array_t<std::uint8_t, py::array::c_style>& raw, const Eigen::Vector2d& origin,
         double resolution) {
        if (raw.ndim() != 2) throw std::invalid_argument("lethal_cells: raw must be 2-D");
        return std::make_shared<OccupancyGrid>(lethalCells(
            std::vector<std::uint8_t>(raw.data(), raw.data() + raw.size()),
            static_cast<int>(raw.shape(1)), static_cast<int>(raw.shape(0)), origin, resolution));
      },
      py::arg("raw"), py::arg("origin"), py::arg("resolution"),
      "The cells of a costmap_2d C' grid (rows along y) the robot's centre cannot enter.");
  m.def(
      "cost_to_go",
      [](const OccupancyGrid& grid, const Eigen::Vector2d& goal, const Eigen::Vector2d& from,
         double lookahead, double blocked_cost) {
        const CostToGo c(grid, goal, blocked_cost);
        py::array_t<float> d(
            {static_cast<py::ssize_t>(grid.height), static_cast<py::ssize_t>(grid.width)});
        std::copy(c.distances().begin(), c.distances().end(), d.mutable_data());
        return py::make_tuple(d, c.aim(from, lookahead));
      },
      py::arg("grid"), py::arg("goal"), py::arg("start"), py::arg("lookahead"),
      py::arg("blocked_cost") = std::numeric_limits<double>::infinity(),
      "(metres to the goal per cell (inf: none), the aim `lookahead` m along it from `start`).");

  py::class_<Navigator>(m, "Navigator")
      .def(py::init([](const py::dict& params, const TrajectoryLibrary& library) {
             return std::make_unique<Navigator>(paramsFrom(params), library);
           }),
           py::arg("params"), py::arg("library"),
           "Parameters by hip_planner.yaml's names; unknown names raise ValueError.")
      .def(
          "set_goal",
          [](Navigator& n, double x, double y, double time) {
            n.setGoal({x, y}, time);
          },
          py::arg("x"), py::arg("y"), py::arg("time"), "A goal in the odom frame at `time`.")
      .def(
          "set_global_map",
          [](Navigator& n, const py::array_t<std::uint8_t, py::array::c_style>& grid,
             const Eigen::Vector2d& origin, double resolution) {
            if (grid.ndim() != 2) throw std::invalid_argument("the global map must be 2-D");
            OccupancyGrid g;
            g.origin = origin;
            g.resolution = resolution;
            g.height = static_cast<int>(grid.shape(0));
            g.width = static_cast<int>(grid.shape(1));
            g.data.assign(grid.data(), grid.data() + grid.size());
            n.setGlobalMap(g);
          },
          py::arg("grid"), py::arg("origin"), py::arg("resolution"),
          "The Oracle's obstacle grid (rows along y, nonzero blocked) in the map frame.")
      .def(
          "update",
          [](Navigator& n, double time, const Eigen::Vector3d& pose, double dt,
             const py::object& costmap, const py::object& score, const py::object& control,
             const std::optional<Eigen::Vector3d>& map_from_odom,
             const std::shared_ptr<const OccupancyGrid>& lethal, double lethal_cost) {
            Perception p;
            p.lethal = lethal;
            p.lethal_cost = lethal_cost;
            if (!costmap.is_none()) {
              p.costmap = [costmap](const std::vector<Eigen::Vector2d>& xy,
                                    std::vector<float>& out) {
                const py::array_t<float, py::array::c_style | py::array::forcecast> c =
                    costmap(asArray(xy));
                if (static_cast<std::size_t>(c.size()) != xy.size())
                  throw std::invalid_argument("costmap returned the wrong number of costs");
                out.assign(c.data(), c.data() + c.size());
              };
            }
            if (!score.is_none()) {
              p.score = [score](const TrajectoryLibrary& l) {
                LearnerScores s;
                const auto start = std::chrono::steady_clock::now();
                const py::object r = score(py::cast(l, py::return_value_policy::reference));
                s.call_ms = msSince(start);
                if (py::isinstance<py::str>(r)) {
                  s.why = r.cast<std::string>();
                } else if (py::isinstance<py::tuple>(r)) {  // (log-likelihoods, unfamiliarity)
                  const auto t = r.cast<std::pair<std::vector<double>, double>>();
                  s.log_likelihoods = t.first;
                  s.unfamiliarity = t.second;
                } else {
                  s.log_likelihoods = r.cast<std::vector<double>>();
                }
                return s;
              };
            }
            if (!control.is_none()) {
              p.control = [control](const Eigen::Vector2d& goal) {
                LearnerControl c;
                const auto start = std::chrono::steady_clock::now();
                const py::object r = control(goal.x(), goal.y());
                c.call_ms = msSince(start);
                if (py::isinstance<py::str>(r)) {
                  c.why = r.cast<std::string>();
                } else {
                  const auto vw = r.cast<std::pair<double, double>>();
                  c.command = Command{vw.first, vw.second};
                }
                return c;
              };
            }
            if (map_from_odom) {
              Eigen::Isometry2d t = Eigen::Isometry2d::Identity();
              t.translation() = map_from_odom->head<2>();
              t.linear() = Eigen::Rotation2Dd((*map_from_odom)(2)).toRotationMatrix();
              p.map_from_odom = t;
            }
            const Command c = n.update(time, Pose2D{pose(0), pose(1), pose(2)}, dt, p);
            return std::make_pair(c.v, c.w);
          },
          py::arg("time"), py::arg("pose"), py::arg("dt"), py::arg("costmap") = py::none(),
          py::arg("score") = py::none(), py::arg("control") = py::none(),
          py::arg("map_from_odom") = py::none(), py::arg("lethal") = py::none(),
          py::arg("lethal_cost") = NAN,
          "One control step: (v, w). pose (x, y, yaw) in odom. costmap(xy (N, 2)) -> N costs; "
          "score(library) -> K log-likelihoods (or a tuple of them and the scene's unfamiliarity) "
          "or a str saying why not; control(gx, gy) -> "
          "(v, w) or a str; map_from_odom (x, y, yaw) for the Oracle; lethal: the cost grid's "
          "lethal_cells, for the cost-to-go; lethal_cost: what costmap gives a lethal cell.")
      .def(
          "fail",
          [](Navigator& n, int failure, const std::string& why) {
            n.fail(static_cast<Failure>(failure), why);
          },
          py::arg("failure"), py::arg("why"),
          "1 stuck, 2 trapped, 3 capsized (CollisionEvent codes).")
      .def_property_readonly("active", &Navigator::active)
      .def_property_readonly("replanned", &Navigator::replanned)
      .def("replan_due", &Navigator::replanDue, py::arg("time"),
           "Whether an update at `time` replans (unless it ends the episode first).")
      .def(
          "may_replan_at",
          [](const Navigator& n, double time, const Eigen::Vector3d& pose) {
            return n.mayReplanAt(time, Pose2D{pose(0), pose(1), pose(2)});
          },
          py::arg("time"), py::arg("pose"),
          "Whether update(time, pose) may replan: one is due, or a recovery attempt begins "
          "or may end (never False when it does).")
      .def_property_readonly("status", &Navigator::status,
                             "The episode's NavigatorStatus now (a copy).")
      .def(
          "last_costs",
          [](const Navigator& n) {
            const Plan& p = n.lastPlan();
            py::array_t<double> a({static_cast<py::ssize_t>(p.costs.size()), py::ssize_t{7}});
            auto w = a.mutable_unchecked<2>();
            for (std::size_t k = 0; k < p.costs.size(); ++k) {
              w(k, 0) = p.costs[k].directive;
              w(k, 1) = p.costs[k].learned;
              w(k, 2) = p.costs[k].costmap;
              w(k, 3) = p.costs[k].total;
              w(k, 4) = p.costs[k].cost_to_go;
              w(k, 5) = p.costs[k].lethal;
              w(k, 6) = p.costs[k].admissible;
            }
            return py::make_tuple(a, p.index);
          },
          "(K x [directive, learned, costmap, total, cost_to_go, lethal footprint samples, "
          "admissible], chosen index) of the last "
          "library replan.")
      .def(
          "last_aim", [](const Navigator& n) { return n.lastPlan().aim; },
          "Where the last library replan's directive region pointed (odom; the goal without a "
          "cost-to-go).")
      .def(
          "plan", [](const Navigator& n) { return asArray(n.plan().positions); },
          "The plan the PID follows, (H, 2) in odom.")
      .def(
          "blocked",
          [](const Navigator& n) {
            const auto& discs = n.recovery().blocked();
            py::array_t<double> a({static_cast<py::ssize_t>(discs.size()), py::ssize_t{3}});
            auto w = a.mutable_unchecked<2>();
            for (std::size_t k = 0; k < discs.size(); ++k) {
              w(k, 0) = discs[k].centre.x();
              w(k, 1) = discs[k].centre.y();
              w(k, 2) = discs[k].radius;
            }
            return a;
          },
          "(N, 3) [x, y, radius] of the discs recovery marked blocked for this goal, odom.");
}
