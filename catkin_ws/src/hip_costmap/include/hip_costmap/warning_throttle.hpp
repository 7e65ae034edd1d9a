// Log lines throttled per kind of warning, not per call site. ROS_WARN_THROTTLE keeps
// one timer per macro, so after one malformed cloud a second, different malformation
// within the period went unlogged. Header-only and ROS-free: the node passes the time.
#pragma once

#include <cctype>
#include <cstddef>
#include <map>
#include <string>

namespace hip_costmap {

// A warning's kind: its text with every run of digits as '#', so that "data holds 12
// bytes" and "data holds 40 bytes" are one kind, and a missing field another.
inline std::string warningKind(const std::string& text) {
  std::string kind;
  for (const char c : text) {
    if (std::isdigit(static_cast<unsigned char>(c))) {
      if (kind.empty() || kind.back() != '#') kind += '#';
    } else {
      kind += c;
    }
  }
  return kind;
}

class WarningThrottle {
 public:
  explicit WarningThrottle(double period) : period_(period) {}

  // Whether a warning of `kind` at `now` (s) is to be logged: the first of its kind, or
  // the first `period` after its kind was last logged. `held_back` is set to how many
  // of its kind were not logged since then.
  bool allow(const std::string& kind, double now, std::size_t& held_back) {
    auto [it, first] = last_.try_emplace(kind, Entry{now, 0});
    if (!first && now - it->second.logged < period_) {
      ++it->second.held_back;
      return false;
    }
    held_back = first ? 0 : it->second.held_back;
    it->second = Entry{now, 0};
    return true;
  }

 private:
  struct Entry {
    double logged;
    std::size_t held_back;
  };
  double period_;
  std::map<std::string, Entry> last_;
};

}  // namespace hip_costmap
