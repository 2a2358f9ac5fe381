#include "cli_util.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <filesystem>
#include <sstream>

#include "core/error.h"
#include "core/hash.h"
#include "core/math.h"

namespace graspsim::cli {

void requireOutputDirectory(const std::string& file) {
  const auto dir = std::filesystem::absolute(file).parent_path();
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) throw Error(file, "the directory " + dir.string() + " does not exist");
}

void makeOutputDirectory(const std::string& option, const std::string& dir) {
  namespace fs = std::filesystem;
  if (dir.empty()) throw Error(option, "empty directory name");
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) throw Error(option, "'" + dir + "' exists and is not a directory");
  fs::create_directories(dir, ec);
  if (ec) throw Error(option, "cannot create the directory '" + dir + "': " + ec.message());
  // create_directories succeeds on an existing directory we cannot write into.
  const fs::path probe = fs::path(dir) / ".graspsim-write-test";
  {
    std::ofstream f(probe);
    if (!f) throw Error(option, "cannot write into the directory '" + dir + "'");
  }
  fs::remove(probe, ec);
}

std::string contentId(const std::string& bytes) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(fnv1a(bytes.data(), bytes.size())));
  return buf;
}

std::string verdictWithPlan(const std::string& verdict_json, const std::string& plan_file, const std::string& plan_text,
                            const std::string& scene, unsigned long long seed) {
  nlohmann::ordered_json v = nlohmann::ordered_json::parse(verdict_json);
  v["plan"] = {{"file", plan_file}, {"id", contentId(plan_text)}, {"scene", scene}, {"seed", seed}};
  return v.dump(1) + "\n";
}

double median(std::vector<double> v) { return quantile(std::move(v), 0.5); }

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const double at = std::clamp(q, 0.0, 1.0) * static_cast<double>(v.size() - 1);
  const std::size_t i = static_cast<std::size_t>(std::floor(at));
  if (i + 1 >= v.size()) return v.back();
  return v[i] + (at - static_cast<double>(i)) * (v[i + 1] - v[i]);
}

std::vector<double> parseNumberList(const std::string& text, const std::string& option) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  int index = 0;
  while (std::getline(ss, item, ',')) {
    const std::size_t b = item.find_first_not_of(" \t"), e = item.find_last_not_of(" \t");
    const std::string token = b == std::string::npos ? "" : item.substr(b, e - b + 1);
    char* end = nullptr;
    const double v = std::strtod(token.c_str(), &end);
    if (token.empty() || end == token.c_str() || *end != '\0')
      throw Error(option, "value " + std::to_string(index + 1) + " ('" + token + "') is not a number");
    if (!std::isfinite(v)) throw Error(option, "value " + std::to_string(index + 1) + " is not finite");
    out.push_back(v);
    ++index;
  }
  if (!text.empty() && text.back() == ',') throw Error(option, "trailing comma");
  if (out.empty()) throw Error(option, "expected comma-separated numbers");
  return out;
}

nlohmann::json toJson(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json toJson(const Eigen::VectorXd& v) {
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

nlohmann::json toJson(const Eigen::MatrixXd& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    rows.push_back(row);
  }
  return rows;
}

nlohmann::json poseToJson(const Eigen::Isometry3d& X) {
  const Eigen::Vector4d q = quaternionWxyz(X.linear());
  return {{"position", toJson(Eigen::Vector3d(X.translation()))},
          {"quaternion_wxyz", {q[0], q[1], q[2], q[3]}},
          {"matrix", toJson(Eigen::MatrixXd(X.matrix()))}};
}

bool looksLikeUrdf(const std::string& path) {
  const auto dot = path.rfind('.');
  if (dot == std::string::npos) return false;
  std::string ext = path.substr(dot + 1);
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == "urdf" || ext == "xml";
}

}  // namespace graspsim::cli
