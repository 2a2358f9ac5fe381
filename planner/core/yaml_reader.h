#pragma once
// A thin reader over yaml-cpp that remembers where it is, so that every error names the file
// and the field (e.g. "scenes/x.yaml: object.pose.xyz: expected 3 numbers") and no yaml-cpp
// exception leaks out.

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace graspsim {

class YamlReader {
 public:
  /// Parses a file; throws Error naming the file (and line) if it is missing or malformed.
  static YamlReader load(const std::string& file);

  YamlReader(YAML::Node node, std::string file, std::string path)
      : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

  bool has(const std::string& key) const;
  /// The child under key (throws if missing).
  YamlReader operator[](const std::string& key) const;
  /// Element i of a sequence.
  YamlReader at(std::size_t i) const;
  std::size_t size() const;
  bool isMap() const { return node_.IsMap(); }
  bool isSequence() const { return node_.IsSequence(); }
  bool isScalar() const { return node_.IsScalar(); }
  /// Keys of a map, in file order.
  std::vector<std::string> keys() const;

  double number() const;  ///< finite number
  double positiveNumber() const;
  int integer() const;
  bool boolean() const;
  std::string string() const;
  std::vector<std::string> strings() const;
  std::vector<double> numbers() const;  ///< finite numbers
  Eigen::Vector3d vector3() const;
  /// {xyz: [..], rpy: [..]} or {xyz, quaternion_wxyz}; both keys optional (other keys are the caller's).
  Eigen::Isometry3d pose() const;

  /// Throws Error for this field.
  [[noreturn]] void fail(const std::string& what) const;
  /// Rejects keys not in the allowed list (catches typos such as "frition").
  void allowKeys(const std::vector<std::string>& allowed) const;

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  std::string where() const { return path_.empty() ? file_ : file_ + ": " + path_; }

 private:
  YAML::Node node_;
  std::string file_, path_;
};

}  // namespace graspsim
