#pragma once
// CollisionWorld: Bullet-backed collision queries on a Scene, for one thread.
//
// The robot's links are convex parts (boxes, cylinders, spheres, convex hulls) with margin 0,
// environment bodies are convex parts or exact triangle meshes, and the target object is an
// exact triangle mesh. Queries run Bullet's GJK (btGjkEpaSolver2) on the pairs whose world
// AABBs overlap, and stop at the first collision. Margins: every hull, box and cylinder gets
// margin 0 (Bullet's default hull margin of 0.04 m would inflate a 17 mm finger into a 97 mm one);
// a sphere's "margin" is its radius and is subtracted explicitly. "In collision" means the
// shapes' distance is below `CollisionOptions::clearance` (default 0: touching or penetrating).
//
// Bullet types stay inside the implementation; the interface speaks Eigen. Not thread-safe:
// make one CollisionWorld per thread (they can share the Scene).

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "robot/kinematics.h"
#include "scene/scene.h"

namespace graspsim {

struct CollisionOptions {
  /// Shapes closer than this count as colliding (m). 0 = only contact or penetration.
  double clearance = 0.0;
};

enum class CollisionKind { None, NotFinite, JointLimit, Environment, Object, Self };
/// "none", "not_finite", "joint_limit", "environment", "object", "self" (as `graspsim check --json` writes it).
const char* toString(CollisionKind kind);

/// The outcome of a configuration check; names the first colliding pair.
struct CollisionReport {
  bool valid = true;
  CollisionKind kind = CollisionKind::None;
  std::string first, second;  ///< link / body / object / joint names
  /// "free", "self-collision Elbow_R - Hip_Yaw", "joint Elbow_R outside its limits", ...
  std::string describe() const;
};

/// What a configuration check considers.
struct CheckFilter {
  bool environment = true;
  bool object = true;
  bool self = true;
  /// Links that are not checked against the object (e.g. a closed hand in validation).
  std::vector<int> links_ignoring_object;
};

/// The part of a full check whose answer can change when only a group's joints move: links the
/// group moves (against the environment and the object) and link pairs whose relative pose
/// the group changes. Built by CollisionWorld::subsetForGroup; valid only while the joints
/// outside the group keep the values of a configuration that passed a full check.
struct CheckSubset {
  std::vector<int> moving_links;
  /// The self pairs to check, grouped for cheap box culling. A cluster is a set of links that
  /// the group moves rigidly together (the same group joints above them); every checked pair
  /// joins a link of a cluster with a partner outside it. A partner whose box misses the
  /// cluster's union box touches none of its links: one box test settles those pairs.
  struct ClusterPairs {
    std::vector<int> cluster;  ///< links (with geometry) that move rigidly together
    struct Partner {
      int link = -1;
      std::vector<int> cluster_links;  ///< the links of `cluster` it is paired with
    };
    std::vector<Partner> partners;
  };
  std::vector<ClusterPairs> pair_groups;
};

/// The closest points between a robot link and the target object.
struct LinkObjectProximity {
  int link = -1;
  double distance = INFINITY;             ///< m; negative when penetrating
  Eigen::Vector3d p_link_W = Eigen::Vector3d::Zero();    ///< on the link surface
  Eigen::Vector3d p_object_W = Eigen::Vector3d::Zero();  ///< on the object surface
  /// Unit contact normal, out of the object: (p_link_W - p_object_W) / distance, the direction a
  /// rigid contact at these points pushes the link. On a face interior that is the face normal;
  /// at an edge or vertex (a cup's rim) it lies between the faces' normals. The closest
  /// triangle's face normal when the gap is below 1e-7 m or negative (no reliable direction).
  Eigen::Vector3d n_object_W = Eigen::Vector3d::Zero();
};

class CollisionWorld {
 public:
  explicit CollisionWorld(std::shared_ptr<const Scene> scene, CollisionOptions options = {});
  ~CollisionWorld();
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  const Scene& scene() const { return *scene_; }
  const RobotModel& model() const { return scene_->robot->model; }

  /// Sets the full configuration (joints outside a queried group keep these values) and
  /// updates link poses. Starts as the scene's start configuration.
  void setConfiguration(const Eigen::VectorXd& q_full);
  const Eigen::VectorXd& configuration() const { return state_.q; }
  /// Changes one joint value and updates only the links below that joint (what closing a hand
  /// needs: a finger step moves a few links, not the robot). Same poses as setConfiguration.
  void setJointValue(int q_index, double value);
  /// Link poses at the current configuration.
  const RobotState& state() const { return state_; }

  /// Free-floating links: after forward kinematics, `links` are moved rigidly by X_delta (world
  /// frame), e.g. a hand detached from its arm for grasp planning. Every later query (and
  /// state()) sees them there until clearFloatingLinks(). Only the listed links move.
  void setFloatingLinks(const std::vector<int>& links, const Eigen::Isometry3d& X_delta);
  void clearFloatingLinks();

  /// Checks a full configuration (it becomes the current one): finite values, joint limits,
  /// robot vs environment, robot vs object, self-collision except the allowed pairs.
  CollisionReport check(const Eigen::VectorXd& q_full, const CheckFilter& filter = {});
  /// check() restricted to what a group's motion can change (see CheckSubset).
  CollisionReport check(const Eigen::VectorXd& q_full, const CheckSubset& subset);
  CheckSubset subsetForGroup(const JointGroup& group) const;

  /// Collision tests of one link at the current configuration.
  bool linkHitsEnvironment(int link);
  bool linkHitsObject(int link);
  bool linksCollide(int link_a, int link_b);

  /// True if a box (half extents `half`, pose X_WB) touches an environment body: a free-space
  /// query that needs no robot, e.g. whether the straight way from a hand to the object is open.
  bool boxHitsEnvironment(const Eigen::Isometry3d& X_WB, const Eigen::Vector3d& half) const;

  /// What `links`, moved rigidly by X_delta (world frame) from their poses at the current
  /// configuration, touch: CollisionKind::Environment if any touches an environment body, else
  /// Object if any touches the object, else None. E.g. a hand carried ahead of its arm along its
  /// approach. A free-space query: the links go back to their poses afterwards.
  CollisionKind linksTouchMoved(const std::vector<int>& links, const Eigen::Isometry3d& X_delta);

  /// Closest points between each of `links` and the object at the current configuration;
  /// returns the closest one (link -1 if none of them has geometry).
  LinkObjectProximity closestToObject(const std::vector<int>& links);
  /// The same for every link within `threshold` of the object: one record per link, its closest point.
  std::vector<LinkObjectProximity> objectProximities(const std::vector<int>& links, double threshold);

  /// The point of the object surface closest to p_W, the outward normal toward p_W (as
  /// LinkObjectProximity::n_object_W: (p_W - point) / distance, the closest triangle's face
  /// normal when p_W is on the surface or inside) and the distance.
  struct SurfaceQuery {
    Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
    Eigen::Vector3d n_W = Eigen::Vector3d::Zero();
    double distance = INFINITY;
  };
  SurfaceQuery closestObjectPoint(const Eigen::Vector3d& p_W) const;
  /// The same if the object surface comes within `max_distance` of p_W, else a query with
  /// distance = INFINITY. It searches only the box of that half size around p_W, where the
  /// unbounded query starts at 1 cm and doubles its box until it finds a triangle: sampling a
  /// finger link's surface for contacts (contact_patch.h), most samples are centimetres away.
  SurfaceQuery closestObjectPointWithin(const Eigen::Vector3d& p_W, double max_distance) const;

  /// Number of configuration checks since construction (edge points included).
  long checkCount() const { return check_count_; }

  struct Impl;

 private:
  std::shared_ptr<const Scene> scene_;
  CollisionOptions options_;
  RobotState state_;
  long check_count_ = 0;
  std::vector<int> floating_links_;
  std::vector<char> moved_;  // setConfiguration's scratch: links whose pose changes
  Eigen::Isometry3d floating_X_ = Eigen::Isometry3d::Identity();
  std::unique_ptr<Impl> impl_;
  void updatePoses();
  void placeLink(int link);  ///< the link's parts and bounding box at state_.X_WL[link]
  void placeLink(int link, const Eigen::Isometry3d& X_WL);  ///< the same at another pose
  /// Limits, then the listed link tests (nullptr: skip that kind), first collision wins.
  CollisionReport checkParts(const Eigen::VectorXd& q_full, const std::vector<int>* env_links,
                             const std::vector<int>* object_links, const std::vector<int>* ignore_object,
                             const std::vector<std::pair<int, int>>* self_pairs);
};

}  // namespace graspsim
