#pragma once
// Helpers shared by the subcommands: argument parsing with clear errors, JSON conversions.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace graspsim::cli {

/// Parses "v1,v2,...": finite numbers; throws Error naming `option`.
std::vector<double> parseNumberList(const std::string& text, const std::string& option);

nlohmann::json toJson(const Eigen::Vector3d& v);
nlohmann::json toJson(const Eigen::VectorXd& v);
nlohmann::json toJson(const Eigen::MatrixXd& m);  ///< rows of numbers
nlohmann::json poseToJson(const Eigen::Isometry3d& X);  ///< position, quaternion_wxyz, matrix

/// Throws Error naming `file` when the directory it would be written into does not exist
/// (checked before long work, so that nothing computed is lost).
void requireOutputDirectory(const std::string& file);

/// The median of v (NaN when empty).
double median(std::vector<double> v);

/// True if the path names a URDF (by extension) rather than a scene.
bool looksLikeUrdf(const std::string& path);

}  // namespace graspsim::cli
