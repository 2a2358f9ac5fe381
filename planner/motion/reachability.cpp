#include "motion/reachability.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>

#include "core/error.h"
#include "grasp/approach_sphere.h"

namespace graspsim {

namespace {

constexpr char kMagic[4] = {'G', 'S', 'R', 'M'};
constexpr std::int32_t kFormat = 1;

template <class T>
void put(std::ofstream& f, const T& v) {
  f.write(reinterpret_cast<const char*>(&v), sizeof(T));
}
template <class T>
T get(std::ifstream& f, const std::string& path, const char* field) {
  T v{};
  if (!f.read(reinterpret_cast<char*>(&v), sizeof(T))) throw Error(path + ": " + field, "file ends early");
  return v;
}
void putString(std::ofstream& f, const std::string& s) {
  put(f, static_cast<std::int32_t>(s.size()));
  f.write(s.data(), static_cast<std::streamsize>(s.size()));
}
std::string getString(std::ifstream& f, const std::string& path, const char* field) {
  const auto n = get<std::int32_t>(f, path, field);
  if (n < 0 || n > 4096) throw Error(path + ": " + field, "bad length");
  std::string s(static_cast<std::size_t>(n), '\0');
  if (!f.read(s.data(), n)) throw Error(path + ": " + field, "file ends early");
  return s;
}

}  // namespace

void ReachabilityMap::makeDirections() {
  const GeodesicSphere sphere = makeGeodesicSphere(direction_subdivisions_);
  directions_ = sphere.centroids;
  roll_basis_.clear();
  for (const auto& c : directions_) {
    // A fixed basis of the plane normal to the face centre measures the roll.
    const Eigen::Vector3d ref = std::abs(c.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
    Eigen::Matrix<double, 3, 2> b;
    b.col(0) = ref.cross(c).normalized();
    b.col(1) = c.cross(b.col(0));
    roll_basis_.push_back(b);
  }
}

int ReachabilityMap::orientationBin(const Eigen::Matrix3d& R) const {
  const Eigen::Vector3d a = R * approach_F_;
  int best = 0;
  double best_dot = -2.0;
  for (std::size_t i = 0; i < directions_.size(); ++i) {
    const double d = directions_[i].dot(a);
    if (d > best_dot) {
      best_dot = d;
      best = static_cast<int>(i);
    }
  }
  // Roll: a frame axis normal to the approach, projected on the face's basis.
  const Eigen::Vector3d ortho = approach_F_.unitOrthogonal();
  const Eigen::Vector3d x = R * ortho;
  const double angle = std::atan2(x.dot(roll_basis_[best].col(1)), x.dot(roll_basis_[best].col(0)));
  int roll = static_cast<int>(std::floor((angle + M_PI) / (2.0 * M_PI) * roll_bins_));
  roll = std::clamp(roll, 0, roll_bins_ - 1);
  return best * roll_bins_ + roll;
}

long ReachabilityMap::binOf(const Eigen::Isometry3d& X_RF) const {
  const Eigen::Vector3d c = (X_RF.translation() - origin_) / voxel_;
  const long ix = static_cast<long>(std::floor(c.x())), iy = static_cast<long>(std::floor(c.y())),
             iz = static_cast<long>(std::floor(c.z()));
  if (ix < 0 || iy < 0 || iz < 0 || ix >= nx_ || iy >= ny_ || iz >= nz_) return -1;
  return ((ix * ny_ + iy) * nz_ + iz) * orientationBins() + orientationBin(X_RF.linear());
}

bool ReachabilityMap::isReachable(const Eigen::Isometry3d& X_RF) const {
  const long b = binOf(X_RF);
  return b >= 0 && bits_[static_cast<std::size_t>(b)] != 0;
}

void ReachabilityOptions::validate() const {
  if (samples < 1) throw Error("samples", "must be at least 1");
  if (!(voxel_size > 0.0)) throw Error("voxel_size", "must be positive");
  if (direction_subdivisions < 0 || direction_subdivisions > 3) throw Error("direction_subdivisions", "must lie in 0..3");
  if (roll_bins < 1 || roll_bins > 64) throw Error("roll_bins", "must lie in 1..64");
}

long ReachabilityMap::filledBins() const {
  long n = 0;
  for (auto b : bits_) n += b != 0;
  return n;
}

ReachabilityMap ReachabilityMap::build(const Robot& robot, const JointGroup& group, int frame,
                                       const Eigen::Vector3d& approach_F, const Eigen::VectorXd& q_full,
                                       const ReachabilityOptions& o, std::uint64_t seed) {
  const auto t0 = std::chrono::steady_clock::now();
  o.validate();
  const RobotModel& m = robot.model;
  ReachabilityMap map;
  map.group_ = group.name;
  map.frame_ = m.frames.at(static_cast<std::size_t>(frame)).name;
  map.approach_F_ = approach_F.normalized();
  map.voxel_ = o.voxel_size;
  map.direction_subdivisions_ = o.direction_subdivisions;
  map.roll_bins_ = o.roll_bins;
  map.samples_ = o.samples;
  map.makeDirections();
  // Pass 1: sample poses (root frame); pass 2: grid over their bounds, mark the bins.
  const Eigen::VectorXd lower = group.gather(m.samplingLower(q_full)), upper = group.gather(m.samplingUpper(q_full));
  std::mt19937_64 rng(seed);
  RobotState s;
  s.q = q_full;
  std::vector<Eigen::Isometry3d> poses;
  poses.reserve(static_cast<std::size_t>(o.samples));
  Eigen::AlignedBox3d box;
  Eigen::VectorXd q(group.size());
  for (long k = 0; k < o.samples; ++k) {
    for (int i = 0; i < group.size(); ++i) q[i] = std::uniform_real_distribution<double>(lower[i], upper[i])(rng);
    group.scatter(q, s.q);
    updateKinematics(m, Eigen::Isometry3d::Identity(), s);
    poses.push_back(framePose(m, s, frame));
    box.extend(poses.back().translation());
  }
  map.origin_ = box.min() - Eigen::Vector3d::Constant(0.5 * o.voxel_size);
  const Eigen::Vector3d span = box.sizes() + Eigen::Vector3d::Constant(o.voxel_size);
  map.nx_ = static_cast<int>(std::ceil(span.x() / o.voxel_size));
  map.ny_ = static_cast<int>(std::ceil(span.y() / o.voxel_size));
  map.nz_ = static_cast<int>(std::ceil(span.z() / o.voxel_size));
  map.bits_.assign(static_cast<std::size_t>(map.nx_) * map.ny_ * map.nz_ * map.orientationBins(), 0);
  for (const auto& X : poses) {
    const long b = map.binOf(X);
    if (b >= 0) map.bits_[static_cast<std::size_t>(b)] = 1;
  }
  map.build_time_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return map;
}

void ReachabilityMap::save(const std::string& path) const {
  std::ofstream f(path, std::ios::binary);
  if (!f) throw Error(path, "cannot open for writing");
  f.write(kMagic, 4);
  put(f, kFormat);
  putString(f, group_);
  putString(f, frame_);
  for (int i = 0; i < 3; ++i) put(f, approach_F_[i]);
  for (int i = 0; i < 3; ++i) put(f, origin_[i]);
  put(f, voxel_);
  put(f, static_cast<std::int32_t>(nx_));
  put(f, static_cast<std::int32_t>(ny_));
  put(f, static_cast<std::int32_t>(nz_));
  put(f, static_cast<std::int32_t>(direction_subdivisions_));
  put(f, static_cast<std::int32_t>(roll_bins_));
  put(f, static_cast<std::int64_t>(samples_));
  put(f, build_time_s_);
  f.write(reinterpret_cast<const char*>(bits_.data()), static_cast<std::streamsize>(bits_.size()));
  if (!f) throw Error(path, "write failed");
}

ReachabilityMap ReachabilityMap::load(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw Error(path, "cannot open");
  char magic[4];
  if (!f.read(magic, 4) || std::memcmp(magic, kMagic, 4) != 0) throw Error(path, "not a graspsim reachability map");
  if (get<std::int32_t>(f, path, "format") != kFormat) throw Error(path + ": format", "expected 1");
  ReachabilityMap map;
  map.group_ = getString(f, path, "group");
  map.frame_ = getString(f, path, "frame");
  for (int i = 0; i < 3; ++i) map.approach_F_[i] = get<double>(f, path, "approach");
  for (int i = 0; i < 3; ++i) map.origin_[i] = get<double>(f, path, "origin");
  map.voxel_ = get<double>(f, path, "voxel");
  map.nx_ = get<std::int32_t>(f, path, "nx");
  map.ny_ = get<std::int32_t>(f, path, "ny");
  map.nz_ = get<std::int32_t>(f, path, "nz");
  map.direction_subdivisions_ = get<std::int32_t>(f, path, "direction_subdivisions");
  map.roll_bins_ = get<std::int32_t>(f, path, "roll_bins");
  map.samples_ = get<std::int64_t>(f, path, "samples");
  map.build_time_s_ = get<double>(f, path, "build_time");
  if (!(map.voxel_ > 0.0) || map.nx_ <= 0 || map.ny_ <= 0 || map.nz_ <= 0 || map.nx_ > 4096 || map.ny_ > 4096 ||
      map.nz_ > 4096 || map.direction_subdivisions_ < 0 || map.direction_subdivisions_ > 3 || map.roll_bins_ < 1 ||
      map.roll_bins_ > 64)
    throw Error(path, "bad grid header");
  map.makeDirections();
  const std::size_t n = static_cast<std::size_t>(map.nx_) * map.ny_ * map.nz_ * map.orientationBins();
  map.bits_.resize(n);
  if (!f.read(reinterpret_cast<char*>(map.bits_.data()), static_cast<std::streamsize>(n)))
    throw Error(path, "file ends early (bins)");
  return map;
}

}  // namespace graspsim
