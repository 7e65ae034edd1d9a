#include <gtest/gtest.h>

#include <map>

#include "hip_grid/param_table.hpp"

namespace {

struct Params {
  std::string frame = "odom";
  double rate = 2.0;
};

const hip_grid::ParamTable<Params> kTable{
    {{"frame", &Params::frame}}, {{"rate", &Params::rate}}, {"goal_x"}};

}  // namespace

TEST(ParamTable, NamesEveryKeyOnce) {
  EXPECT_EQ(kTable.names(), (std::vector<std::string>{"frame", "rate", "goal_x"}));
}

TEST(ParamTable, ReadsEachMemberByItsKeyAndKeepsTheDefaultsOfKeysNotGiven) {
  const std::map<std::string, double> numbers{{"rate", 10.0}};
  const std::map<std::string, std::string> text{};
  Params p;
  struct Read {
    const std::map<std::string, double>& numbers;
    const std::map<std::string, std::string>& text;
    void operator()(const std::string& key, double& v) const {
      if (numbers.count(key)) v = numbers.at(key);
    }
    void operator()(const std::string& key, std::string& v) const {
      if (text.count(key)) v = text.at(key);
    }
  };
  kTable.forEach(p, Read{numbers, text});
  EXPECT_DOUBLE_EQ(p.rate, 10.0);
  EXPECT_EQ(p.frame, "odom");
}
