#pragma once
// Checked access to YAML fields, shared by every dhsim input file (avatars, scenarios, strength).

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <ios>
#include <sstream>
#include <string>
#include <vector>

#include "models/field_range.h"

namespace dhsim::models {

/// The YAML of the file at `path`, as YAML::LoadFile reads it; but a path that is no regular file
/// (a folder, a device) or that cannot be read to its end throws YAML::BadFile as a missing file
/// does, not the stream's own exception.
inline YAML::Node loadYamlFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw YAML::BadFile(path);
  try {
    return YAML::LoadFile(path);
  } catch (const std::ios_base::failure&) {
    throw YAML::BadFile(path);
  }
}

/// Reads fields of one YAML file and throws `Error` with messages naming the file, the field path
/// ("branches[2].rows[0] (knee_flexion_r).lower") and the value. With `ranges`, every number and
/// integer read is checked against the format's documented range of its field.
template <class Error>
class YamlReader {
 public:
  explicit YamlReader(std::string source, const FieldRanges* ranges = nullptr)
      : source_(std::move(source)), ranges_(ranges) {}

  const std::string& source() const { return source_; }

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw Error(source_ + ": " + field + ": " + what);
  }

  YAML::Node child(const YAML::Node& node, const std::string& field, const std::string& key,
                   bool required) const {
    if (!node.IsMap()) fail(field, "expected a mapping");
    YAML::Node value = node[key];
    if (!value && required) fail(join(field, key), "missing field");
    return value;
  }

  std::string text(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar()) fail(field, "expected a string");
    return node.as<std::string>();
  }

  /// A number; with ranges, within its field's range (looked up under `range_field` when given,
  /// else under `field`). Without ranges it must be finite unless `allow_infinite`.
  double number(const YAML::Node& node, const std::string& field, bool allow_infinite = false,
                const std::string& range_field = "") const {
    const double value = unrangedNumber(node, field);
    if (ranges_) {
      checkRange(range_field.empty() ? field : range_field, field, value);
    } else if (!allow_infinite && std::isinf(value)) {
      fail(field, "= " + format(value) + ": must be finite");
    }
    return value;
  }

  /// A number not checked against any range (NaN refused, infinities accepted): for a field whose
  /// range the caller checks after converting it.
  double unrangedNumber(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar()) fail(field, "expected a number");
    double value = 0.0;
    try {
      value = node.as<double>();
    } catch (const YAML::Exception&) {
      fail(field, "'" + node.as<std::string>() + "' is not a number");
    }
    if (std::isnan(value)) fail(field, "= nan: must be a number");
    return value;
  }

  /// Checks `value` (already converted to the table's unit) against the range of `range_field`.
  void checkRange(const std::string& range_field, const std::string& field, double value) const {
    if (!ranges_) return;
    const std::string violation = ranges_->violation(range_field, value);
    if (!violation.empty()) failValue(field, violation);
  }

  /// Throws "source: field = value: must lie in ..." for a range violation ("= value: ...").
  [[noreturn]] void failValue(const std::string& field, const std::string& violation) const {
    throw Error(source_ + ": " + field + " " + violation);
  }

  /// A finite number > 0.
  double positive(const YAML::Node& node, const std::string& field) const {
    const double value = number(node, field);
    if (!(value > 0.0)) fail(field, "= " + format(value) + ": must be positive");
    return value;
  }

  /// A number in (0, 1].
  double fraction(const YAML::Node& node, const std::string& field) const {
    const double value = number(node, field);
    if (!(value > 0.0 && value <= 1.0)) fail(field, "= " + format(value) + ": must be in (0, 1]");
    return value;
  }

  bool boolean(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar()) fail(field, "expected true or false");
    try {
      return node.as<bool>();
    } catch (const YAML::Exception&) {
      fail(field, "'" + node.as<std::string>() + "' is not true or false");
    }
  }

  int integer(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar()) fail(field, "expected an integer");
    int value = 0;
    try {
      value = node.as<int>();
    } catch (const YAML::Exception&) {
      fail(field, "'" + node.as<std::string>() + "' is not an integer");
    }
    checkRange(field, field, value);
    return value;
  }

  /// [x, y, z]; each within the range of `range_field` (default: the field's).
  Eigen::Vector3d vector3(const YAML::Node& node, const std::string& field,
                          const std::string& range_field = "") const {
    if (!node.IsSequence() || node.size() != 3) fail(field, "expected [x, y, z]");
    const std::string& range = range_field.empty() ? field : range_field;
    return {number(node[0], field + "[0]", false, range),
            number(node[1], field + "[1]", false, range),
            number(node[2], field + "[2]", false, range)};
  }

  /// A mapping key of `field`: a plain name (a list or mapping used as a key is refused).
  std::string key(const YAML::Node& key_node, const std::string& field) const {
    if (!key_node.IsScalar())
      fail(field.empty() ? "(top level)" : field, "expected plain names as keys");
    return key_node.Scalar();
  }

  /// Rejects keys outside `allowed`, so that a misspelt optional field is not silently ignored.
  void checkKeys(const YAML::Node& node, const std::string& field,
                 std::initializer_list<const char*> allowed) const {
    if (!node.IsMap()) fail(field.empty() ? "(top level)" : field, "expected a mapping");
    std::vector<std::string> seen;
    for (const auto& item : node) {
      const std::string key = this->key(item.first, field);
      bool known = false;
      for (const char* a : allowed) known = known || key == a;
      if (!known) fail(join(field, key), "unknown field");
      // yaml-cpp keeps both entries of a repeated key and answers node[key] with the first.
      for (const std::string& s : seen) {
        if (s == key) fail(join(field, key), "given twice");
      }
      seen.push_back(key);
    }
  }

  static std::string format(double value) {
    std::ostringstream os;
    os << value;
    return os.str();
  }

  static std::string join(const std::string& field, const std::string& key) {
    return field.empty() ? key : field + "." + key;
  }
  static std::string index(const std::string& field, size_t i) {
    return field + "[" + std::to_string(i) + "]";
  }

 private:
  std::string source_;
  const FieldRanges* ranges_ = nullptr;
};

}  // namespace dhsim::models
