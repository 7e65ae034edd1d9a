// The Navigator's parameters by their names in hip_bringup/config/hip_planner.yaml
// and action_space.yaml: the one table hip_planner_node and the Python bindings
// read, so that a key means the same in both and an unknown key is caught.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "hip_planner/navigator.hpp"

namespace hip_planner {

// A value as YAML gives it: one number, or a list of numbers.
using ParamValue = std::vector<double>;

// Every key the table knows (method, phi, ..., hold_frames, frame_rate_hz, seed).
const std::vector<std::string>& navigatorParamNames();

// NavigatorParams from keys and values; keys left out keep their defaults. Rates
// are given as rates (replan_rate, bc_rate in Hz) and hold_frames as [min, max]
// frames of frame_rate_hz (the world file's sim.frame_rate_hz, 30 by default).
// `method` is its name (parseMethod). Throws std::invalid_argument naming the key
// for an unknown key or a value of the wrong shape or sign.
NavigatorParams navigatorParamsFrom(const std::map<std::string, ParamValue>& values,
                                    const std::string& method = "hip");

}  // namespace hip_planner
