#include "yaml_reader.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace romeo
{
namespace tools
{

YAML::Node loadYamlFile(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
    throw InputError(path + ": cannot open (" + std::strerror(errno) + ")");
  try
  {
    return YAML::Load(in);
  }
  catch (const YAML::Exception& e)
  {
    // e.msg is the bare message; e.mark is zero-based.
    throw InputError(path + ": YAML syntax error at line " + std::to_string(e.mark.line + 1) + ", column " +
                     std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
}

void YamlReader::fail(const std::string& key, const std::string& message) const
{
  throw InputError(file_ + ": " + (key.empty() ? message : key + ": " + message));
}

void YamlReader::onlyKeys(const YAML::Node& map, const std::string& where,
                          std::initializer_list<const char*> allowed) const
{
  if (!map.IsMap())
    fail(where, "expected a mapping");
  for (const auto& kv : map)
  {
    const std::string k = kv.first.as<std::string>();
    bool ok = false;
    for (const char* a : allowed)
      ok = ok || k == a;
    if (!ok)
      fail(where, "unknown key '" + k + "'");
  }
}

YAML::Node YamlReader::child(const YAML::Node& map, const std::string& key, const std::string& where) const
{
  const YAML::Node n = map[key];
  if (!n)
    fail(where, "missing key '" + key + "'");
  return n;
}

double YamlReader::number(const YAML::Node& map, const std::string& key, const std::string& where) const
{
  const YAML::Node n = child(map, key, where);
  try
  {
    if (n.IsScalar())
      return n.as<double>();
  }
  catch (const YAML::Exception&)
  {
  }
  fail(path(where, key), "expected a number");
}

double YamlReader::number(const YAML::Node& map, const std::string& key, const std::string& where,
                          double fallback) const
{
  return map[key] ? number(map, key, where) : fallback;
}

int YamlReader::integer(const YAML::Node& map, const std::string& key, const std::string& where) const
{
  const YAML::Node n = child(map, key, where);
  try
  {
    if (n.IsScalar())
      return n.as<int>();
  }
  catch (const YAML::Exception&)
  {
  }
  fail(path(where, key), "expected an integer");
}

bool YamlReader::boolean(const YAML::Node& map, const std::string& key, const std::string& where) const
{
  const YAML::Node n = child(map, key, where);
  if (n.IsScalar())
  {
    const std::string s = n.Scalar();
    if (s == "0")
      return false;
    if (s == "1")
      return true;
    try
    {
      return n.as<bool>();
    }
    catch (const YAML::Exception&)
    {
    }
  }
  fail(path(where, key), "expected true/false or 0/1");
}

std::string YamlReader::text(const YAML::Node& map, const std::string& key, const std::string& where) const
{
  const YAML::Node n = child(map, key, where);
  if (!n.IsScalar())
    fail(path(where, key), "expected a string");
  return n.Scalar();
}

Eigen::Vector3d YamlReader::vector(const YAML::Node& map, const std::string& key, const std::string& where,
                                   int min_len, int max_len) const
{
  const YAML::Node n = child(map, key, where);
  const std::string p = path(where, key);
  const std::string expected = min_len == max_len ? "expected a list of " + std::to_string(min_len) + " numbers" :
                                                    "expected a list of " + std::to_string(min_len) + " to " +
                                                        std::to_string(max_len) + " numbers";
  if (!n.IsSequence() || static_cast<int>(n.size()) < min_len || static_cast<int>(n.size()) > max_len)
    fail(p, expected);
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n.size(); ++i)
  {
    try
    {
      if (!n[i].IsScalar())
        fail(p, expected);
      v[static_cast<int>(i)] = n[i].as<double>();
    }
    catch (const YAML::Exception&)
    {
      fail(p, expected);
    }
  }
  return v;
}

std::string YamlReader::label(const YAML::Node& map, const std::string& where) const
{
  if (map["name"] && !map["name"].IsScalar())
    fail(where + ".name", "expected a string");
  return where;
}

void YamlReader::forEach(const YAML::Node& map, const std::string& key,
                         const std::function<void(const YAML::Node&, std::size_t)>& f) const
{
  const YAML::Node list = map[key];
  if (!list || list.IsNull())
    return;
  if (!list.IsSequence())
    fail(key, "expected a list");
  for (std::size_t i = 0; i < list.size(); ++i)
    f(list[i], i);
}

}  // namespace tools
}  // namespace romeo
