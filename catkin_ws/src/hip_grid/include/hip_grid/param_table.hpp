// A node's own parameters (frames, topics, rates) as one table: each key with the member
// of the node's parameter struct P it sets, so that the node reads each key once, its
// default the struct's, and the Python bindings list the keys. Header-only, shared by
// the packages' nodes as the grid is.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace hip_grid {

template <typename P>
struct ParamTable {
  std::vector<std::pair<std::string, std::string P::*>> text;
  std::vector<std::pair<std::string, double P::*>> numbers;
  std::vector<std::string> elsewhere;  // keys the node reads itself (not members of P)

  // Every key: the text ones, the numbers, then `elsewhere`.
  std::vector<std::string> names() const {
    std::vector<std::string> n;
    for (const auto& key : text) n.push_back(key.first);
    for (const auto& key : numbers) n.push_back(key.first);
    n.insert(n.end(), elsewhere.begin(), elsewhere.end());
    return n;
  }
  // fn(key, member) for each member of `p` the table names (a std::string& or double&).
  template <typename Fn>
  void forEach(P& p, Fn&& fn) const {
    for (const auto& [key, member] : text) fn(key, p.*member);
    for (const auto& [key, member] : numbers) fn(key, p.*member);
  }
};

}  // namespace hip_grid
