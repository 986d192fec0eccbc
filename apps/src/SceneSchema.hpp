#pragma once
// The scene file's keys: type, default, allowed values and documentation of each, in one table.
// Every key here is documented in data/scenes/README.md (a test checks that).
#include <optional>
#include <string>
#include <vector>

namespace landslide::app {

enum class ValueType { Number, Integer, Boolean, String, Polyline };

struct KeySpec {
  std::string path;          // dotted path, e.g. "material.cohesion"
  ValueType type;
  std::string default_yaml;  // YAML text of the default value
  std::optional<double> min;
  std::optional<double> max;
  bool min_inclusive = true;
  bool max_inclusive = true;
  std::vector<std::string> choices;  // allowed values of a String or Integer key
  std::string unit;
  std::string doc;
};

// All keys in the order they are printed by `landslide check`.
const std::vector<KeySpec>& sceneKeys();
const KeySpec* findKey(const std::string& path);
// The known key closest to `path` (for "did you mean"), or empty if none is close.
std::string closestKey(const std::string& path);
// "in (-1, 0.5)", "one of: a, b", ... for error messages.
std::string describeAllowed(const KeySpec& k);

}  // namespace landslide::app
