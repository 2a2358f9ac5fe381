#pragma once
// Helpers shared by the subcommands: argument parsing with clear errors, JSON conversions.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/arguments.h"  // requireSeconds, requireInRange, kMaxPlanningSeconds, kMaxSimulatedSeconds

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

/// Creates an output directory (and its parents); throws Error naming `option` and the path
/// when it cannot (a file in the way, no permission, an empty name), before any long work.
void makeOutputDirectory(const std::string& option, const std::string& dir);

/// A short content id of a file's bytes (64-bit FNV-1a, 16 hex digits): a verdict records
/// which plan it judged.
std::string contentId(const std::string& bytes);

/// A verdict's JSON text (verdictToJson) with a "plan" record added: the plan file, its content
/// id, scene and seed, so that a verdict read later says which plan it judged.
std::string verdictWithPlan(const std::string& verdict_json, const std::string& plan_file, const std::string& plan_text,
                            const std::string& scene, unsigned long long seed);

/// The median of v (NaN when empty).
double median(std::vector<double> v);
/// The q-quantile of v, q in [0, 1], interpolated linearly between order statistics (NaN when
/// empty): quantile(v, 0.5) is the median, quantile(v, 0.9) the 90th percentile.
double quantile(std::vector<double> v, double q);

/// True if the path names a URDF (by extension) rather than a scene.
bool looksLikeUrdf(const std::string& path);

}  // namespace graspsim::cli
