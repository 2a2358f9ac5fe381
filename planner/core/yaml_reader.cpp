#include "core/yaml_reader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "core/error.h"
#include "core/math.h"

namespace graspsim {

namespace {

std::string lineOf(const YAML::Mark& m) { return m.is_null() ? "?" : std::to_string(m.line + 1); }

/// Rejects what yaml-cpp accepts but a reader of the file would not: a key that is not a plain
/// string (yaml-cpp then throws its own conversion error later), and a key given twice in one
/// mapping (yaml-cpp keeps the first, other YAML readers the last, so the file means two things).
/// An alias shares its anchor's node and mark: each collection is visited once, so an alias bomb
/// costs no more than the text it is written in.
void checkKeys(const YAML::Node& node, const std::string& file, std::set<int>& visited) {
  if (!node.IsMap() && !node.IsSequence()) return;
  const YAML::Mark mark = node.Mark();
  if (!mark.is_null() && !visited.insert(mark.pos).second) return;
  if (node.IsSequence()) {
    for (const auto& child : node) checkKeys(child, file, visited);
    return;
  }
  std::map<std::string, YAML::Mark> seen;
  for (const auto& kv : node) {
    if (!kv.first.IsScalar())
      throw Error(file, "line " + lineOf(kv.first.Mark()) + ": a key must be a plain string, not a list or mapping");
    const std::string key = kv.first.Scalar();
    const auto [it, fresh] = seen.emplace(key, kv.first.Mark());
    if (!fresh)
      throw Error(file, "line " + lineOf(kv.first.Mark()) + ": duplicate key '" + key + "' (first given at line " +
                            lineOf(it->second) + ")");
    checkKeys(kv.second, file, visited);
  }
}

}  // namespace

YamlReader YamlReader::load(const std::string& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) throw Error(file, "is a directory, not a YAML file");
  if (!std::filesystem::is_regular_file(file, ec)) throw Error(file, "file not found");
  try {
    YAML::Node root = YAML::LoadFile(file);
    if (!root.IsMap()) throw Error(file, "expected a YAML mapping at the top level");
    std::set<int> visited;
    checkKeys(root, file, visited);
    return YamlReader(root, file, "");
  } catch (const YAML::Exception& e) {
    throw Error(file, "malformed YAML at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

bool YamlReader::has(const std::string& key) const { return node_.IsMap() && node_[key]; }

YamlReader YamlReader::operator[](const std::string& key) const {
  const std::string child = path_.empty() ? key : path_ + "." + key;
  if (!node_.IsMap()) fail("expected a mapping");
  YAML::Node n = node_[key];
  if (!n) throw Error(file_, child + ": missing");
  return YamlReader(n, file_, child);
}

YamlReader YamlReader::at(std::size_t i) const {
  if (!node_.IsSequence()) fail("expected a list");
  return YamlReader(node_[i], file_, path_ + "[" + std::to_string(i) + "]");
}

std::size_t YamlReader::size() const {
  if (!node_.IsSequence() && !node_.IsMap()) fail("expected a list or mapping");
  return node_.size();
}

std::vector<std::string> YamlReader::keys() const {
  if (!node_.IsMap()) fail("expected a mapping");
  std::vector<std::string> out;
  for (const auto& kv : node_) out.push_back(kv.first.as<std::string>());
  return out;
}

double YamlReader::number() const {
  if (!node_.IsScalar()) fail("expected a number");
  double v = 0.0;
  try {
    v = node_.as<double>();
  } catch (const YAML::Exception&) {
    fail("expected a number, got '" + node_.Scalar() + "'");
  }
  if (!std::isfinite(v)) fail("must be finite, got '" + node_.Scalar() + "'");
  return v;
}

double YamlReader::positiveNumber() const {
  const double v = number();
  if (v <= 0.0) fail("must be positive");
  return v;
}

int YamlReader::integer() const {
  const double v = number();
  if (v != std::floor(v) || std::abs(v) > 1e9) fail("expected an integer");
  return static_cast<int>(v);
}

bool YamlReader::boolean() const {
  if (!node_.IsScalar()) fail("expected true or false");
  try {
    return node_.as<bool>();
  } catch (const YAML::Exception&) {
    fail("expected true or false, got '" + node_.Scalar() + "'");
  }
}

std::string YamlReader::string() const {
  if (!node_.IsScalar()) fail("expected a string");
  return node_.Scalar();
}

std::vector<std::string> YamlReader::strings() const {
  if (!node_.IsSequence()) fail("expected a list of names");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < node_.size(); ++i) out.push_back(at(i).string());
  return out;
}

std::vector<double> YamlReader::numbers() const {
  if (!node_.IsSequence()) fail("expected a list of numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < node_.size(); ++i) out.push_back(at(i).number());
  return out;
}

Eigen::Vector3d YamlReader::vector3() const {
  const auto v = numbers();
  if (v.size() != 3) fail("expected 3 numbers");
  return {v[0], v[1], v[2]};
}

Eigen::Isometry3d YamlReader::pose() const {
  if (!node_.IsMap()) fail("expected a pose {xyz: [x, y, z], rpy: [r, p, y]}");
  const Eigen::Vector3d xyz = has("xyz") ? (*this)["xyz"].vector3() : Eigen::Vector3d::Zero();
  if (has("rpy") && has("quaternion_wxyz")) fail("give rpy or quaternion_wxyz, not both");
  Eigen::Isometry3d X = poseFromXyzRpy(xyz, has("rpy") ? (*this)["rpy"].vector3() : Eigen::Vector3d::Zero());
  if (has("quaternion_wxyz")) {
    const auto q = (*this)["quaternion_wxyz"].numbers();
    if (q.size() != 4) (*this)["quaternion_wxyz"].fail("expected 4 numbers (w, x, y, z)");
    Eigen::Quaterniond quat(q[0], q[1], q[2], q[3]);
    if (quat.norm() < 1e-9) (*this)["quaternion_wxyz"].fail("zero quaternion");
    X.linear() = quat.normalized().toRotationMatrix();
  }
  return X;
}

void YamlReader::fail(const std::string& what) const { throw Error(file_, (path_.empty() ? "" : path_ + ": ") + what); }

void YamlReader::allowKeys(const std::vector<std::string>& allowed) const {
  for (const auto& k : keys())
    if (std::find(allowed.begin(), allowed.end(), k) == allowed.end())
      throw Error(file_, (path_.empty() ? "" : path_ + ".") + k + ": unknown field");
}

}  // namespace graspsim
