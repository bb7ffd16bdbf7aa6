// Scene YAML -> romeo::Scene. Strict on purpose: unknown keys and wrong shapes are errors that name
// the file and the key, because a silently ignored typo would produce a wrong world.
#include <cerrno>
#include <cstring>
#include <fstream>
#include <set>

#include <yaml-cpp/yaml.h>

#include "map_input.h"
#include "yaml_reader.h"

namespace romeo
{
namespace tools
{
namespace
{
// Expands `repeat: {count, step}` of one list entry into translated copies.
template <class T, class Shift>
void addRepeated(const YamlReader& r, const YAML::Node& node, const std::string& where, const T& item,
                 std::vector<T>& out, Shift shift)
{
  int count = 1;
  Eigen::Vector3d step = Eigen::Vector3d::Zero();
  if (node["repeat"])
  {
    const YAML::Node rep = node["repeat"];
    const std::string w = where + ".repeat";
    r.onlyKeys(rep, w, { "count", "step" });
    count = r.integer(rep, "count", w);
    if (count < 1)
      r.fail(w + ".count", "must be >= 1");
    step = r.vector(rep, "step", w, 2, 3);
  }
  for (int k = 0; k < count; ++k)
  {
    T copy = item;
    shift(copy, static_cast<double>(k) * step);
    out.push_back(copy);
  }
}

std::string at(const char* list, std::size_t i)
{
  return std::string(list) + "[" + std::to_string(i) + "]";
}
}  // namespace

Scene loadSceneYaml(const std::string& path)
{
  const YAML::Node root = loadYamlFile(path);
  YamlReader r(path);
  if (!root.IsMap())
    r.fail("", "expected a YAML mapping at the top level");
  r.onlyKeys(root, "", { "resolution", "bounds", "ground", "boxes", "cylinders", "walls", "ramps", "trees" });

  Scene scene;
  scene.resolution = r.number(root, "resolution", "");
  const YAML::Node bounds = r.child(root, "bounds", "");
  r.onlyKeys(bounds, "bounds", { "min", "max" });
  scene.bounds_min = r.vector(bounds, "min", "bounds", 3, 3);
  scene.bounds_max = r.vector(bounds, "max", "bounds", 3, 3);

  if (const YAML::Node g = root["ground"])
  {
    if (g.IsScalar())
      scene.ground.enabled = r.boolean(root, "ground", "");
    else
    {
      r.onlyKeys(g, "ground", { "top", "thickness" });
      scene.ground.top = r.number(g, "top", "ground", scene.ground.top);
      scene.ground.thickness = r.number(g, "thickness", "ground", scene.ground.thickness);
    }
  }

  const auto shift2 = [](Eigen::Vector2d& v, const Eigen::Vector3d& d) { v += d.head<2>(); };
  r.forEach(root, "boxes", [&](const YAML::Node& n, std::size_t i) {
    const std::string w = at("boxes", i);
    r.onlyKeys(n, w, { "name", "center", "base", "size", "yaw", "repeat" });
    BoxPrimitive b;
    b.label = r.label(n, w);
    b.center = r.vector(n, "center", w, 2, 2).head<2>();
    b.base = r.number(n, "base", w, 0.0);
    b.size = r.vector(n, "size", w, 3, 3);
    b.yaw = r.number(n, "yaw", w, 0.0);
    addRepeated(r, n, w, b, scene.boxes, [&](BoxPrimitive& p, const Eigen::Vector3d& d) {
      shift2(p.center, d);
      p.base += d.z();
    });
  });
  r.forEach(root, "cylinders", [&](const YAML::Node& n, std::size_t i) {
    const std::string w = at("cylinders", i);
    r.onlyKeys(n, w, { "name", "center", "base", "radius", "height", "repeat" });
    CylinderPrimitive c;
    c.label = r.label(n, w);
    c.center = r.vector(n, "center", w, 2, 2).head<2>();
    c.base = r.number(n, "base", w, 0.0);
    c.radius = r.number(n, "radius", w);
    c.height = r.number(n, "height", w);
    addRepeated(r, n, w, c, scene.cylinders, [&](CylinderPrimitive& p, const Eigen::Vector3d& d) {
      shift2(p.center, d);
      p.base += d.z();
    });
  });
  r.forEach(root, "walls", [&](const YAML::Node& n, std::size_t i) {
    const std::string w = at("walls", i);
    r.onlyKeys(n, w, { "name", "start", "end", "thickness", "base", "height", "repeat" });
    WallPrimitive wall;
    wall.label = r.label(n, w);
    wall.start = r.vector(n, "start", w, 2, 2).head<2>();
    wall.end = r.vector(n, "end", w, 2, 2).head<2>();
    wall.thickness = r.number(n, "thickness", w);
    wall.base = r.number(n, "base", w, 0.0);
    wall.height = r.number(n, "height", w);
    addRepeated(r, n, w, wall, scene.walls, [&](WallPrimitive& p, const Eigen::Vector3d& d) {
      shift2(p.start, d);
      shift2(p.end, d);
      p.base += d.z();
    });
  });
  r.forEach(root, "ramps", [&](const YAML::Node& n, std::size_t i) {
    const std::string w = at("ramps", i);
    r.onlyKeys(n, w, { "name", "start", "end", "width", "thickness", "repeat" });
    RampPrimitive ramp;
    ramp.label = r.label(n, w);
    ramp.start = r.vector(n, "start", w, 3, 3);
    ramp.end = r.vector(n, "end", w, 3, 3);
    ramp.width = r.number(n, "width", w);
    ramp.thickness = r.number(n, "thickness", w);
    addRepeated(r, n, w, ramp, scene.ramps, [&](RampPrimitive& p, const Eigen::Vector3d& d) {
      p.start += d;
      p.end += d;
    });
  });
  r.forEach(root, "trees", [&](const YAML::Node& n, std::size_t i) {
    const std::string w = at("trees", i);
    r.onlyKeys(n, w, { "name", "position", "base", "trunk_radius", "trunk_height", "crown_radius", "repeat" });
    TreePrimitive t;
    t.label = r.label(n, w);
    t.position = r.vector(n, "position", w, 2, 2).head<2>();
    t.base = r.number(n, "base", w, 0.0);
    t.trunk_radius = r.number(n, "trunk_radius", w);
    t.trunk_height = r.number(n, "trunk_height", w);
    t.crown_radius = r.number(n, "crown_radius", w);
    addRepeated(r, n, w, t, scene.trees, [&](TreePrimitive& p, const Eigen::Vector3d& d) {
      shift2(p.position, d);
      p.base += d.z();
    });
  });
  return scene;
}

}  // namespace tools
}  // namespace romeo
