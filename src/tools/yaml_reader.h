// Small strict YAML accessors shared by the map tools; every error names the file and the key.
#ifndef ROMEO_TOOLS_YAML_READER_H
#define ROMEO_TOOLS_YAML_READER_H

#include <functional>
#include <initializer_list>
#include <string>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include "map_input.h"

namespace romeo
{
namespace tools
{

/// Loads a YAML file; InputError "<path>: cannot open (...)" or "<path>: YAML syntax error at line L ...".
YAML::Node loadYamlFile(const std::string& path);

/// Typed, checked access to the keys of a YAML mapping. `where` is the dotted path of the mapping
/// ("" for the top level, "boxes[3]", ...), used in messages.
class YamlReader
{
public:
  explicit YamlReader(std::string file) : file_(std::move(file)) {}

  /// Throws InputError "<file>: <key>: <message>" (or "<file>: <message>" for an empty key).
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

  /// Rejects keys of `map` not in `allowed`.
  void onlyKeys(const YAML::Node& map, const std::string& where, std::initializer_list<const char*> allowed) const;
  /// A required child node.
  YAML::Node child(const YAML::Node& map, const std::string& key, const std::string& where) const;
  /// A required number.
  double number(const YAML::Node& map, const std::string& key, const std::string& where) const;
  /// An optional number.
  double number(const YAML::Node& map, const std::string& key, const std::string& where, double fallback) const;
  /// A required integer.
  int integer(const YAML::Node& map, const std::string& key, const std::string& where) const;
  /// A required boolean (true/false, or 0/1 as map_server writes `negate`).
  bool boolean(const YAML::Node& map, const std::string& key, const std::string& where) const;
  /// A required string.
  std::string text(const YAML::Node& map, const std::string& key, const std::string& where) const;
  /// A required list of min_len..max_len numbers; missing trailing entries are 0.
  Eigen::Vector3d vector(const YAML::Node& map, const std::string& key, const std::string& where, int min_len,
                         int max_len) const;
  /// The label of a list entry (its path; an optional `name` key must be a string).
  std::string label(const YAML::Node& map, const std::string& where) const;
  /// Calls f(entry, index) for each entry of the optional list `key`.
  void forEach(const YAML::Node& map, const std::string& key,
               const std::function<void(const YAML::Node&, std::size_t)>& f) const;

private:
  std::string path(const std::string& where, const std::string& key) const
  {
    return where.empty() ? key : where + "." + key;
  }
  std::string file_;
};

}  // namespace tools
}  // namespace romeo

#endif  // ROMEO_TOOLS_YAML_READER_H
