#include <gtest/gtest.h>

#include <string>

#include "husky_sim/world_spec.hpp"

using namespace husky_sim;

namespace {

const char* kMinimal = R"(
name: minimal
terrain: {size: [20, 20], resolution: 0.5}
geofence: {x: [-5, 5], y: [-5, 5]}
classes:
  - name: bush
    rigid: true
    placement: {type: uniform, density: 0.01}
    parts:
      - {shape: sphere, radius: [0.3, 0.5], height: [0.5, 0.8], color: [0.1, 0.3, 0.1]}
)";

// Parses `text` and returns the WorldFileError message ("" if it parsed).
std::string errorOf(const std::string& text) {
  try {
    parseWorldSpec(text, "test.yaml");
  } catch (const WorldFileError& e) {
    return e.what();
  }
  return "";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

}  // namespace

TEST(WorldSpec, ParsesAMinimalWorld) {
  const WorldSpec w = parseWorldSpec(kMinimal, "test.yaml");
  EXPECT_EQ(w.name, "minimal");
  EXPECT_DOUBLE_EQ(w.terrain.size.x(), 20.0);
  ASSERT_EQ(w.classes.size(), 1u);
  const ObjectClassSpec& bush = w.classes[0];
  EXPECT_EQ(bush.label, "bush");  // defaults to the name
  EXPECT_TRUE(bush.rigid);
  ASSERT_EQ(bush.parts.size(), 1u);
  EXPECT_EQ(bush.parts[0].shape, Shape::Sphere);
  EXPECT_DOUBLE_EQ(bush.parts[0].radius.min, 0.3);
  EXPECT_DOUBLE_EQ(bush.parts[0].radius.max, 0.5);
  EXPECT_FLOAT_EQ(bush.parts[0].color.y(), 0.3f);
  EXPECT_EQ(w.sim.camera.width, 100);  // defaults
  EXPECT_DOUBLE_EQ(w.sim.frame_rate_hz, 30.0);
}

TEST(WorldSpec, UnknownKeysAreNamedWithTheirPath) {
  const std::string e = errorOf(replaced(kMinimal, "resolution: 0.5", "resolution: 0.5, hils: []"));
  EXPECT_NE(e.find("test.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("terrain.hils"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key"), std::string::npos) << e;
  const std::string p =
      errorOf(replaced(kMinimal, "shape: sphere", "shape: sphere, colour: [1, 1, 1]"));
  EXPECT_NE(p.find("classes[0].parts[0].colour"), std::string::npos) << p;
}

TEST(WorldSpec, MissingFieldsAreNamed) {
  EXPECT_NE(errorOf(replaced(kMinimal, "    rigid: true\n", "")).find("classes[0].rigid: missing"),
            std::string::npos);
  EXPECT_NE(errorOf(replaced(kMinimal, "radius: [0.3, 0.5], ", ""))
                .find("classes[0].parts[0].radius: missing"),
            std::string::npos);
  EXPECT_NE(errorOf(replaced(kMinimal, "name: minimal\n", "")).find("name: missing"),
            std::string::npos);
}

TEST(WorldSpec, ImpossibleValuesAreNamed) {
  struct Case {
    const char* from;
    const char* to;
    const char* key;
  };
  const Case cases[] = {
      {"radius: [0.3, 0.5]", "radius: [0.5, 0.3]", "parts[0].radius: min 0.5 is above max 0.3"},
      {"radius: [0.3, 0.5]", "radius: -1", "parts[0].radius: must lie within"},
      {"color: [0.1, 0.3, 0.1]", "color: [0.1, 3, 0.1]", "parts[0].color"},
      {"density: 0.01", "density: -2", "placement.density: must be positive"},
      {"shape: sphere", "shape: torus", "'torus' is not one of box, cylinder, sphere, cone"},
      {"x: [-5, 5]", "x: [-50, 5]", "geofence: must lie inside the terrain"},
      {"resolution: 0.5", "resolution: abc", "terrain.resolution: cannot read 'abc' as a number"},
      {"rigid: true", "rigid: maybe", "classes[0].rigid: cannot read 'maybe' as true/false"},
  };
  for (const Case& c : cases) {
    const std::string e = errorOf(replaced(kMinimal, c.from, c.to));
    EXPECT_NE(e.find(c.key), std::string::npos) << "expected '" << c.key << "' in: " << e;
  }
}

TEST(WorldSpec, BrokenYamlAndMissingFilesAreReported) {
  EXPECT_NE(errorOf("name: [unclosed").find("not valid YAML"), std::string::npos);
  EXPECT_NE(errorOf("- just\n- a list\n").find("must be a YAML mapping"), std::string::npos);
  try {
    loadWorldSpec("/nonexistent/world.yaml");
    FAIL();
  } catch (const WorldFileError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/world.yaml: cannot be opened"),
              std::string::npos);
  }
}

TEST(WorldSpec, ShippedWorldsLoad) {
  for (const char* name : {"in_distribution", "out_of_distribution", "in_distribution_sparse",
                           "out_of_distribution_sparse", "tiny"}) {
    const WorldSpec w = loadWorldSpec(std::string(HIP_WORLDS_DIR) + "/" + name + ".yaml");
    EXPECT_EQ(w.name, name);
    EXPECT_FALSE(w.classes.empty());
  }
  // Each out-of-distribution world holds its in-distribution world's classes, in the
  // same order and with the same parts (so a layout seed places them alike), and more.
  for (const std::string suffix : {"", "_sparse"}) {
    const auto dir = std::string(HIP_WORLDS_DIR);
    const WorldSpec in = loadWorldSpec(dir + "/in_distribution" + suffix + ".yaml");
    const WorldSpec out = loadWorldSpec(dir + "/out_of_distribution" + suffix + ".yaml");
    ASSERT_GT(out.classes.size(), in.classes.size());
    for (std::size_t k = 0; k < in.classes.size(); ++k) {
      EXPECT_EQ(out.classes[k].name, in.classes[k].name);
      EXPECT_EQ(out.classes[k].parts.size(), in.classes[k].parts.size());
      EXPECT_EQ(out.classes[k].placement.density, in.classes[k].placement.density);
    }
    for (std::size_t k = in.classes.size(); k < out.classes.size(); ++k) {
      EXPECT_TRUE(out.classes[k].rigid)
          << out.classes[k].name << ": the novel classes are obstacles";
      EXPECT_EQ(in.findClass(out.classes[k].name), nullptr) << out.classes[k].name;
    }
  }
}
