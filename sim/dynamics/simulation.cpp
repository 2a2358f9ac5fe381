#include "dynamics/simulation.h"

#include <btBulletDynamicsCommon.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <LinearMath/btConvexHullComputer.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "core/error.h"
#include "dynamics/decomposition_cache.h"
#include "dynamics/hull_shape.h"
#include "dynamics/joint_limit.h"
#include "dynamics/joint_motor.h"
#include "dynamics/mass_properties.h"
#include "dynamics/motor_row_solver.h"
#include "robot/kinematics.h"

namespace graspsim {

namespace {

// Hulls up to this many vertices keep Bullet's scan for support points: the scan of a small
// hull costs about what a walk's neighbour checks do.
constexpr int kScannedHullVertices = 32;

// Broadphase group of every robot collider; robot colliders do not collide with each other (no
// self-collision, file comment of simulation.h). Within one multibody Bullet's own
// setHasSelfCollision(false) would do, but the links of different chains (split_chains) are
// different multibodies, and the upper arm resting against the torso, an allowed pair by
// construction, would become a contact 6 cm deep. A bit of its own, beside Bullet's standard
// groups (1-32): the base is static, but static colliders collide with robot links.
constexpr int kRobotFilter = 64;

btVector3 toBt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
Eigen::Vector3d toEigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

btTransform toBt(const Eigen::Isometry3d& X) {
  const Eigen::Matrix3d& R = X.linear();
  return btTransform(btMatrix3x3(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)),
                     toBt(Eigen::Vector3d(X.translation())));
}

Eigen::Isometry3d toEigen(const btTransform& T) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  const btMatrix3x3& B = T.getBasis();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) X.linear()(r, c) = B[r][c];
  X.translation() = toEigen(T.getOrigin());
  return X;
}

/// A rigid group of model links that becomes one multibody link (or the base).
struct RigidGroup {
  int root_link = -1;  ///< the link whose parent joint is free (or the model root)
  int joint = -1;      ///< that joint (-1 for the base)
  int parent_group = -1;
  std::vector<std::pair<int, Eigen::Isometry3d>> links;  ///< (link, X_RL: link frame in the root link frame)
  double mass = 0.0;
  Eigen::Vector3d inertia_diag = Eigen::Vector3d::Zero();
  Eigen::Isometry3d X_RC = Eigen::Isometry3d::Identity();  ///< principal inertia frame in the root link frame
  int chain = -1;      ///< the multibody (Simulation::Impl::chains) it is a link of; -1 for the base
  int mb_link = -1;    ///< index in that btMultiBody (-1 = base)
};

}  // namespace

const char* toString(SimStatus status) {
  switch (status) {
    case SimStatus::Ok: return "ok";
    case SimStatus::NonFinite: return "non-finite state";
    case SimStatus::Exploded: return "exploded";
  }
  return "?";
}

struct Simulation::Impl {
  SimOptions options;
  RobotModel model;
  Eigen::Isometry3d X_WR = Eigen::Isometry3d::Identity();
  Eigen::VectorXd q_initial;

  // Bullet world. Declaration order = construction order; destruction runs in reverse after
  // the explicit clean-up in ~Impl removes everything from the world.
  std::unique_ptr<btDefaultCollisionConfiguration> config;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<btMultiBodyConstraintSolver> solver;
  std::unique_ptr<btMultiBodyDynamicsWorld> world;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  /// One fixed-base multibody per independent chain: each subtree of free joints hanging from
  /// the robot's locked base (SimOptions::split_chains; one multibody for all otherwise). Each
  /// has its own inverse joint-space inertia, shared by its motors and limits
  /// (joint_space_inertia.h).
  struct Chain {
    std::unique_ptr<btMultiBody> body;
    JointSpaceInertia inertia;
  };
  std::vector<std::unique_ptr<Chain>> chains;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints;
  std::vector<std::unique_ptr<btCollisionObject>> statics;
  std::vector<std::unique_ptr<btRigidBody>> free_bodies;  // [0] = the object

  // Robot mapping.
  std::vector<RigidGroup> groups;            // [0] = base
  std::vector<int> group_of_link;            // model link -> group
  std::vector<int> chain_of_q;               // q index -> chain, -1 if locked
  std::vector<int> mb_link_of_q;             // q index -> link in its chain's multibody, -1 if locked
  std::vector<JointMotor*> motor_of_q;
  struct Target {
    double q = 0, qdot = 0, effort = 0, kp = 0.2;
  };
  std::vector<Target> targets;
  std::map<const btCollisionObject*, std::vector<int>> child_links;  // collider -> link per compound child

  // Free bodies: pose of the body frame (object / scene body frame) in the Bullet COM frame.
  std::vector<Eigen::Isometry3d> X_CB_free;
  std::vector<int> free_body_of_scene;  // scene body index -> free body index, -1 if static
  std::map<const btCollisionObject*, std::string> static_names;

  SimStatus status = SimStatus::Ok;
  double time = 0.0;
  SimStats stats;
  // restObject(): the object is out of the world while resting; it rests at most once.
  bool object_resting = false, object_woke = false;
  btVector3 rest_min, rest_max;  // its bounding box at rest, grown by rest_wake_distance

  ~Impl() {
    if (!world) return;
    for (auto& c : constraints) world->removeMultiBodyConstraint(c.get());
    for (std::size_t i = 0; i < free_bodies.size(); ++i)
      if (i > 0 || !object_resting) world->removeRigidBody(free_bodies[i].get());
    for (auto& s : statics) world->removeCollisionObject(s.get());
    for (auto& c : colliders) world->removeCollisionObject(c.get());
    for (auto& c : chains) world->removeMultiBody(c->body.get());
  }

  btMultiBody& bodyOfQ(int q_index) const { return *chains[static_cast<std::size_t>(chain_of_q[q_index])]->body; }
  double jointPos(int q_index) const { return bodyOfQ(q_index).getJointPos(mb_link_of_q[q_index]); }
  double jointVel(int q_index) const { return bodyOfQ(q_index).getJointVel(mb_link_of_q[q_index]); }

  /// Link world transforms (and collider poses) of every chain from its joint values.
  void updateChainKinematics() {
    btAlignedObjectArray<btQuaternion> w2l;
    btAlignedObjectArray<btVector3> lo;
    for (auto& c : chains) {
      c->body->forwardKinematics(w2l, lo);
      c->body->updateCollisionObjectWorldTransforms(w2l, lo);
    }
  }

  btCollisionShape* keep(btCollisionShape* s) {
    shapes.emplace_back(s);
    return s;
  }

  /// A convex hull of points (shape frame), shrunk by the margin so that the margin puts the
  /// surface back where the points are.
  btCollisionShape* makeHull(const std::vector<Eigen::Vector3d>& points) {
    const double m = options.hull_margin;
    std::vector<double> coords;
    coords.reserve(points.size() * 3);
    for (const auto& p : points) coords.insert(coords.end(), {p.x(), p.y(), p.z()});
    btConvexHullComputer hc;
    const double shrunk = hc.compute(coords.data(), 3 * sizeof(double), static_cast<int>(points.size()), m, 0.25);
    // Past a few dozen vertices an edge walk finds support points faster than a scan (hull_shape.h).
    btConvexHullShape* hull = nullptr;
    if (hc.vertices.size() > kScannedHullVertices) {
      hull = new HullShape(hc);
    } else {
      hull = new btConvexHullShape();
      for (int i = 0; i < hc.vertices.size(); ++i) hull->addPoint(hc.vertices[i], false);
    }
    // The margin first: the cached AABB is the hull grown by the margin at the time of the
    // recalculation (with Bullet's default 0.04 m every piece's box would be 8 cm too wide,
    // and every piece near a wall would run a narrowphase test each step).
    hull->setMargin(shrunk > 0 ? std::min(m, shrunk) : 0.0);
    hull->recalcLocalAabb();
    return keep(hull);
  }

  /// Bullet shape of a scene/link shape in its own frame. Meshes: the hull if `convex`, else the
  /// decomposition (a compound). Static concave meshes could be exact triangle meshes, but
  /// Bullet's triangle-mesh contacts are one-sided and catch edges; the decomposition is used
  /// for every concave mesh instead.
  btCollisionShape* makeShape(const Shape& s) {
    switch (s.type) {
      case Shape::Type::Box: return keep(new btBoxShape(toBt(Eigen::Vector3d(s.size / 2))));
      case Shape::Type::Cylinder: return keep(new btCylinderShapeZ(btVector3(s.radius, s.radius, s.length / 2)));
      case Shape::Type::Sphere: return keep(new btSphereShape(s.radius));
      case Shape::Type::Mesh: {
        if (s.convex) return makeHull(s.mesh->vertices);
        return makeDecomposed(*s.mesh, Eigen::Isometry3d::Identity());
      }
    }
    return nullptr;
  }

  /// Compound of the convex pieces of a mesh, with the mesh frame at X_SM in the shape frame.
  btCollisionShape* makeDecomposed(const TriangleMesh& mesh, const Eigen::Isometry3d& X_SM, int* n_pieces = nullptr) {
    const auto cached = decomposeConvexCached(mesh, options.decomposition);
    const std::vector<ConvexPiece>& pieces = *cached;
    auto* compound = new btCompoundShape(true, static_cast<int>(pieces.size()));
    keep(compound);
    // Each hull keeps the mesh frame and the compound places it: Bullet bounds a child by its
    // local box transformed, so hulls in the mesh frame (upright, like the walls and the table)
    // get tight boxes, where hulls in the principal inertia frame (any rotation) would get
    // boxes up to twice as wide and pair with walls they are nowhere near.
    const btTransform X = toBt(X_SM);
    for (const auto& piece : pieces) compound->addChildShape(X, makeHull(piece.points));
    if (n_pieces) *n_pieces = static_cast<int>(pieces.size());
    return compound;
  }

  void buildRobot(const RobotModel& m, const std::map<int, double>& soft_links) {
    const int nl = static_cast<int>(m.links.size());
    std::vector<bool> active(m.nq(), options.active_joints.empty());
    for (int qi : options.active_joints) {
      if (qi < 0 || qi >= m.nq()) throw Error(m.source, "active joint index " + std::to_string(qi) + " out of range");
      active[qi] = true;
    }

    // 1. Rigid groups: a free joint starts a group, fixed and locked joints extend the parent's.
    group_of_link.assign(nl, -1);
    groups.push_back({});
    groups[0].root_link = 0;
    groups[0].links.push_back({0, Eigen::Isometry3d::Identity()});
    group_of_link[0] = 0;
    std::vector<Eigen::Isometry3d> X_RL(nl, Eigen::Isometry3d::Identity());
    for (int l = 1; l < nl; ++l) {
      const int j = m.links[l].parent_joint;
      const Joint& joint = m.joints[j];
      const int p = joint.parent_link;
      const bool free = joint.movable() && active[joint.q_index];
      if (free) {
        RigidGroup g;
        g.root_link = l;
        g.joint = j;
        g.parent_group = group_of_link[p];
        g.links.push_back({l, Eigen::Isometry3d::Identity()});
        group_of_link[l] = static_cast<int>(groups.size());
        groups.push_back(std::move(g));
      } else {
        X_RL[l] = X_RL[p] * jointTransform(joint, q_initial);
        group_of_link[l] = group_of_link[p];
        groups[group_of_link[l]].links.push_back({l, X_RL[l]});
      }
    }

    // 2. Combined mass, centre of mass and principal inertia of each group.
    for (std::size_t gi = 0; gi < groups.size(); ++gi) {
      RigidGroup& g = groups[gi];
      double mass = 0.0;
      Eigen::Vector3d c = Eigen::Vector3d::Zero();
      for (const auto& [l, X] : g.links) {
        const Inertial& in = m.links[l].inertial;
        mass += in.mass;
        c += in.mass * (X * in.X_LI.translation());
      }
      if (mass > 0) c /= mass;
      Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
      for (const auto& [l, X] : g.links) {
        const Inertial& in = m.links[l].inertial;
        const Eigen::Isometry3d X_RI = X * in.X_LI;
        const Eigen::Vector3d d = X_RI.translation() - c;
        I += X_RI.linear() * in.inertia * X_RI.linear().transpose() +
             in.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
      }
      if (gi > 0 && !(mass > 0.0))
        throw Error(m.source, "link " + m.links[g.root_link].name + ": a movable link needs a mass > 0 for the simulator");
      Eigen::Matrix3d R;
      Eigen::Vector3d diag;
      principalAxes(I, R, diag);
      if (gi > 0 && !(diag.minCoeff() > 0.0))
        throw Error(m.source, "link " + m.links[g.root_link].name + ": inertia must be positive definite for the simulator");
      g.mass = mass;
      g.inertia_diag = diag;
      g.X_RC.linear() = R;
      g.X_RC.translation() = c;
    }

    // 3. The multibodies. A group hanging from the base starts a chain (all of them one chain
    //    without split_chains); the others join their parent's. Each chain is a fixed-base
    //    btMultiBody whose base is group 0, with its links in group order (parents first).
    //    With the base fixed, the joint-space inertia of chains that share only the base is
    //    block-diagonal: apart they move exactly as together, and every solver row touches the
    //    velocities of its own chain only, not of both arms and hands.
    std::vector<int> links_in_chain;
    for (std::size_t gi = 1; gi < groups.size(); ++gi) {
      RigidGroup& g = groups[gi];
      if (g.parent_group != 0) {
        g.chain = groups[g.parent_group].chain;
      } else if (options.split_chains || links_in_chain.empty()) {
        g.chain = static_cast<int>(links_in_chain.size());
        links_in_chain.push_back(0);
      } else {
        g.chain = 0;
      }
      g.mb_link = links_in_chain[g.chain]++;
    }
    if (links_in_chain.empty()) links_in_chain.push_back(0);  // every joint locked: one multibody without links
    for (const int n : links_in_chain) {
      auto c = std::make_unique<Chain>();
      c->body = std::make_unique<btMultiBody>(n, groups[0].mass, toBt(Eigen::Vector3d(groups[0].inertia_diag)), true, false);
      c->body->setBaseWorldTransform(toBt(X_WR * groups[0].X_RC));
      chains.push_back(std::move(c));
    }
    chain_of_q.assign(m.nq(), -1);
    mb_link_of_q.assign(m.nq(), -1);
    for (std::size_t gi = 1; gi < groups.size(); ++gi) {
      const RigidGroup& g = groups[gi];
      btMultiBody& body = *chains[static_cast<std::size_t>(g.chain)]->body;
      const Joint& joint = m.joints[g.joint];
      const RigidGroup& pg = groups[g.parent_group];
      const Eigen::Isometry3d X_PRJ = X_RL[joint.parent_link] * joint.X_PJ;  // joint frame in the parent root frame
      const Eigen::Isometry3d offset_a = pg.X_RC.inverse() * X_PRJ;            // joint frame in the parent COM frame
      const Eigen::Isometry3d offset_b = g.X_RC.inverse();                     // joint frame in this COM frame
      const Eigen::Quaterniond rot_parent_to_this(offset_b.linear() * offset_a.linear().transpose());
      const btQuaternion rq(rot_parent_to_this.x(), rot_parent_to_this.y(), rot_parent_to_this.z(), rot_parent_to_this.w());
      const btVector3 axis = toBt(Eigen::Vector3d(offset_b.linear() * joint.axis));
      const btVector3 parent_com_to_pivot = toBt(Eigen::Vector3d(offset_a.translation()));
      const btVector3 pivot_to_com = toBt(Eigen::Vector3d(-offset_b.translation()));
      const int parent_mb = pg.mb_link;
      if (joint.type == JointType::Prismatic)
        body.setupPrismatic(g.mb_link, g.mass, toBt(Eigen::Vector3d(g.inertia_diag)), parent_mb, rq, axis,
                            parent_com_to_pivot, pivot_to_com, true);
      else
        body.setupRevolute(g.mb_link, g.mass, toBt(Eigen::Vector3d(g.inertia_diag)), parent_mb, rq, axis,
                           parent_com_to_pivot, pivot_to_com, true);
      chain_of_q[joint.q_index] = g.chain;
      mb_link_of_q[joint.q_index] = g.mb_link;
    }
    for (auto& c : chains) {
      btMultiBody& body = *c->body;
      body.finalizeMultiDof();
      // A fixed base and no kinematic links: what the joints' rows need (joint_space_inertia.h).
      if (!JointSpaceInertia::supports(body)) throw Error("Simulation", "the robot's multibody must have a fixed base");
      body.setLinearDamping(0.0);
      body.setAngularDamping(0.0);
      body.setHasSelfCollision(false);
      body.setCanSleep(false);
      body.setUseGyroTerm(true);
    }
    for (int qi = 0; qi < m.nq(); ++qi)
      if (mb_link_of_q[qi] >= 0) {
        bodyOfQ(qi).setJointPos(mb_link_of_q[qi], q_initial[qi]);
        bodyOfQ(qi).setJointVel(mb_link_of_q[qi], 0.0);
      }
    for (auto& c : chains) world->addMultiBody(c->body.get());

    // 4. Colliders: one compound per group with every collision shape of its links.
    for (std::size_t gi = 0; gi < groups.size(); ++gi) {
      const RigidGroup& g = groups[gi];
      auto* compound = new btCompoundShape(true);
      keep(compound);
      std::vector<int> child_link;
      const Eigen::Isometry3d X_CR = g.X_RC.inverse();
      for (const auto& [l, X] : g.links)
        for (const PlacedShape& ps : m.links[l].collision) {
          compound->addChildShape(toBt(X_CR * X * ps.pose), makeShape(ps.shape));
          child_link.push_back(l);
        }
      if (compound->getNumChildShapes() == 0) continue;
      // The base's collider belongs to the first chain: the base is fixed in every chain alike.
      btMultiBody& body = *chains[static_cast<std::size_t>(std::max(g.chain, 0))]->body;
      auto col = std::make_unique<btMultiBodyLinkCollider>(&body, g.mb_link);
      col->setCollisionShape(compound);
      col->setFriction(options.robot_friction);
      col->setRestitution(0.0);
      col->setRollingFriction(0.0);
      // Soft-finger links: torsional friction (2/3) a per unit μ of the other body (file comment).
      double patch_radius = 0.0;
      for (const auto& lx : g.links)
        if (const auto it = soft_links.find(lx.first); it != soft_links.end()) patch_radius = std::max(patch_radius, it->second);
      col->setSpinningFriction(2.0 / 3.0 * patch_radius);
      col->setActivationState(DISABLE_DEACTIVATION);
      if (gi == 0) {
        col->setCollisionFlags(col->getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
        world->addCollisionObject(col.get(), kRobotFilter,
                                  btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter ^ kRobotFilter);
        body.setBaseCollider(col.get());
      } else {
        world->addCollisionObject(col.get(), kRobotFilter, btBroadphaseProxy::AllFilter ^ kRobotFilter);
        body.getLink(g.mb_link).m_collider = col.get();
      }
      child_links[col.get()] = child_link;
      colliders.push_back(std::move(col));
    }
    updateChainKinematics();

    // 5. Limits and motors. Motors start by holding the initial configuration with full effort.
    targets.assign(m.nq(), {});
    motor_of_q.assign(m.nq(), nullptr);
    for (int qi = 0; qi < m.nq(); ++qi) {
      const int link = mb_link_of_q[qi];
      if (link < 0) continue;
      const Joint& joint = m.joints[m.q_joints[qi]];
      Chain& chain = *chains[static_cast<std::size_t>(chain_of_q[qi])];
      if (joint.type != JointType::Continuous) {
        constraints.emplace_back(new JointLimit(chain.body.get(), link, joint.lower, joint.upper, &chain.inertia));
        world->addMultiBodyConstraint(constraints.back().get());
      }
      auto* motor = new JointMotor(chain.body.get(), link, &chain.inertia);
      constraints.emplace_back(motor);
      world->addMultiBodyConstraint(motor);
      motor_of_q[qi] = motor;
      targets[qi] = {q_initial[qi], 0.0, joint.max_effort, 0.2};
    }
    stats.multibody_links = static_cast<int>(groups.size()) - 1;
    stats.multibodies = static_cast<int>(chains.size());
  }

  void buildEnvironment(const Scene& scene) {
    // The floor (z = 0 in the world frame, where the robot stands): scenes list the furniture,
    // not the ground, and an object knocked off its support must land somewhere. A slab of
    // 40 m x 40 m x 1 m below z = 0, not a plane: a plane's bounding box is infinite, so every
    // link and every convex piece of the object would pair with it in every step.
    {
      shapes.push_back(std::make_unique<btBoxShape>(btVector3(20.0, 20.0, 0.5)));
      auto floor = std::make_unique<btCollisionObject>();
      floor->setCollisionShape(shapes.back().get());
      floor->setWorldTransform(btTransform(btQuaternion::getIdentity(), btVector3(0, 0, -0.5)));
      floor->setFriction(0.5);
      floor->setRestitution(0.0);
      floor->setCollisionFlags(floor->getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
      world->addCollisionObject(floor.get(), btBroadphaseProxy::StaticFilter,
                                btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
      static_names[floor.get()] = "floor";
      statics.push_back(std::move(floor));
    }
    free_body_of_scene.assign(scene.environment.size(), -1);
    for (std::size_t i = 0; i < scene.environment.size(); ++i) {
      const Body& b = scene.environment[i];
      const std::string where = scene.source + ": environment[" + std::to_string(i) + "] (" + b.name + ")";
      if (b.dynamic) {
        if (!(b.mass > 0)) throw Error(where, "a dynamic body needs a mass > 0");
        const MassProperties mp = shapeMassProperties(b.shape, b.mass, where);
        free_body_of_scene[i] = static_cast<int>(free_bodies.size());
        addFreeBody(b.shape, mp, b.X_WB, b.friction);
      } else {
        auto obj = std::make_unique<btCollisionObject>();
        obj->setCollisionShape(makeShape(b.shape));
        obj->setWorldTransform(toBt(b.X_WB));
        obj->setFriction(b.friction);
        obj->setRestitution(0.0);
        obj->setCollisionFlags(obj->getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
        world->addCollisionObject(obj.get(), btBroadphaseProxy::StaticFilter,
                                  btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
        static_names[obj.get()] = b.name;
        statics.push_back(std::move(obj));
      }
    }
  }

  /// A free rigid body whose Bullet frame is its principal inertia frame C.
  void addFreeBody(const Shape& shape, const MassProperties& mp, const Eigen::Isometry3d& X_WB, double friction,
                   int* n_pieces = nullptr) {
    Eigen::Matrix3d R;
    Eigen::Vector3d diag;
    principalAxes(mp.inertia, R, diag);
    Eigen::Isometry3d X_BC = Eigen::Isometry3d::Identity();
    X_BC.linear() = R;
    X_BC.translation() = mp.com;
    const Eigen::Isometry3d X_CB = X_BC.inverse();
    btCollisionShape* s;
    if (shape.type == Shape::Type::Mesh) {
      s = makeDecomposed(*shape.mesh, X_CB, n_pieces);  // convex parts come out as single exact hulls
    } else {
      auto* compound = new btCompoundShape(true, 1);
      keep(compound);
      compound->addChildShape(toBt(X_CB), makeShape(shape));
      s = compound;
    }
    btRigidBody::btRigidBodyConstructionInfo info(mp.mass, nullptr, s, toBt(Eigen::Vector3d(diag)));
    info.m_friction = friction;
    info.m_restitution = 0.0;
    info.m_linearDamping = 0.0;
    info.m_angularDamping = 0.0;
    info.m_startWorldTransform = toBt(X_WB * X_BC);
    auto body = std::make_unique<btRigidBody>(info);
    body->setActivationState(DISABLE_DEACTIVATION);
    world->addRigidBody(body.get());
    X_CB_free.push_back(X_CB);
    free_bodies.push_back(std::move(body));
  }

  /// True if a moving robot shape or a dynamic body has its bounding box within the grown
  /// box of the resting object. Per collision shape of a link: a link's compound box (the hip's
  /// carries the head and the other arm) would be near everything.
  bool somethingNearRestingObject() const {
    btVector3 lo, hi;
    for (const auto& col : colliders) {
      if (col->isStaticObject()) continue;  // the robot base does not move
      const auto* compound = static_cast<const btCompoundShape*>(col->getCollisionShape());
      for (int i = 0; i < compound->getNumChildShapes(); ++i) {
        compound->getChildShape(i)->getAabb(col->getWorldTransform() * compound->getChildTransform(i), lo, hi);
        if (TestAabbAgainstAabb2(lo, hi, rest_min, rest_max)) return true;
      }
    }
    for (std::size_t i = 1; i < free_bodies.size(); ++i) {
      free_bodies[i]->getAabb(lo, hi);
      if (TestAabbAgainstAabb2(lo, hi, rest_min, rest_max)) return true;
    }
    return false;
  }

  void wakeObject() {
    world->addRigidBody(free_bodies[0].get());
    object_resting = false;
  }

  double maxPenetration() const {
    double deepest = 0.0;
    const int n = dispatcher->getNumManifolds();
    for (int i = 0; i < n; ++i) {
      const btPersistentManifold* mf = dispatcher->getManifoldByIndexInternal(i);
      for (int k = 0; k < mf->getNumContacts(); ++k) deepest = std::max(deepest, -mf->getContactPoint(k).getDistance());
    }
    return deepest;
  }

  bool checkState() {
    for (int qi = 0; qi < model.nq(); ++qi) {
      const int l = mb_link_of_q[qi];
      if (l < 0) continue;
      const double q = jointPos(qi), v = jointVel(qi);
      if (!std::isfinite(q) || !std::isfinite(v)) return fail(SimStatus::NonFinite);
      if (std::abs(v) > options.max_angular_speed) return fail(SimStatus::Exploded);
    }
    for (const auto& b : free_bodies) {
      const btTransform& T = b->getWorldTransform();
      const btVector3 v = b->getLinearVelocity(), w = b->getAngularVelocity();
      for (int k = 0; k < 3; ++k)
        if (!std::isfinite(T.getOrigin()[k]) || !std::isfinite(v[k]) || !std::isfinite(w[k])) return fail(SimStatus::NonFinite);
      if (v.length() > options.max_speed || w.length() > options.max_angular_speed) return fail(SimStatus::Exploded);
    }
    return true;
  }
  bool fail(SimStatus s) {
    status = s;
    return false;
  }
};

Simulation::Simulation(const Scene& scene, const RobotModel& model, const SimOptions& options) : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.options = options;
  s.model = model;
  s.X_WR = scene.X_WR;
  s.q_initial = options.q_initial.size() > 0 ? options.q_initial : scene.q_start;
  if (s.q_initial.size() != model.nq())
    throw Error(scene.source, "initial configuration has " + std::to_string(s.q_initial.size()) + " values, the robot " +
                                  std::to_string(model.nq()));
  if (!(options.time_step > 0.0) || options.solver_iterations < 1) throw Error("SimOptions", "time step and iterations must be positive");

  // World: Featherstone multibody world with the multibody sequential-impulse solver.
  s.config = std::make_unique<btDefaultCollisionConfiguration>();
  s.dispatcher = std::make_unique<btCollisionDispatcher>(s.config.get());
  s.broadphase = std::make_unique<btDbvtBroadphase>();
  s.solver = std::make_unique<MotorRowSolver>();
  s.world = std::make_unique<btMultiBodyDynamicsWorld>(s.dispatcher.get(), s.broadphase.get(), s.solver.get(), s.config.get());
  s.world->setGravity(btVector3(0, 0, -options.gravity));
  btContactSolverInfo& info = s.world->getSolverInfo();
  info.m_numIterations = options.solver_iterations;
  info.m_timeStep = options.time_step;
  info.m_solverMode &= ~SOLVER_RANDMIZE_ORDER;  // deterministic constraint order (also Bullet's default)

  // Links of hands whose contacts are patches (flat pads): soft-finger contacts.
  std::map<int, double> soft_links;  // link -> its hand's patch radius
  if (scene.robot && scene.robot->model.links.size() == model.links.size())
    for (const HandSpec& h : scene.robot->hands)
      if (h.contact_model == ContactModel::Patch)
        for (int l : h.contact_links) soft_links[l] = h.patch_radius;
  s.buildRobot(model, soft_links);

  // The target object (free_bodies[0]): a compound of convex pieces of the simulator mesh.
  const TargetObject& o = scene.object;
  const auto mesh = o.sim_mesh ? o.sim_mesh : o.mesh;
  if (!mesh || mesh->empty()) throw Error(scene.source, "object: no mesh for the simulator");
  if (!(o.mass > 0.0)) throw Error(scene.source, "object.mass: must be > 0 for the simulator");
  const std::string where = o.sim_mesh_path.empty() ? o.mesh_path : o.sim_mesh_path;
  const MassProperties mp = meshMassProperties(*mesh, o.mass, o.com_O, where.empty() ? scene.source : where);
  Shape shape;
  shape.type = Shape::Type::Mesh;
  shape.mesh = mesh;
  shape.convex = false;
  s.addFreeBody(shape, mp, o.X_WO, o.friction, &s.stats.object_pieces);

  s.buildEnvironment(scene);
}

Simulation::~Simulation() = default;

void Simulation::setJointTarget(int q_index, double q, double qdot, double max_effort, double kp) {
  Impl& s = *impl_;
  if (q_index < 0 || q_index >= s.model.nq()) return;
  s.targets[q_index] = {q, qdot, std::max(0.0, max_effort), kp};
}

void Simulation::setJointLimp(int q_index) { setJointTarget(q_index, 0.0, 0.0, 0.0, 0.0); }

SimStatus Simulation::step() {
  Impl& s = *impl_;
  if (s.status != SimStatus::Ok) return s.status;
  const double dt = s.options.time_step;
  // 1. Actuators: each motor is a velocity constraint toward qdot + kp (q* - q) / dt whose
  //    impulse is bounded by effort * dt.
  for (int qi = 0; qi < s.model.nq(); ++qi) {
    JointMotor* motor = s.motor_of_q[qi];
    if (!motor) continue;
    const Impl::Target& t = s.targets[qi];
    motor->setPositionTarget(t.q, t.kp);
    motor->setVelocityTarget(t.qdot, 1.0);
    motor->setMaxAppliedImpulse(t.effort * dt);
  }
  // 2. Physics: one fixed step, no substeps.
  s.world->stepSimulation(dt, 0, dt);
  s.time += dt;
  ++s.stats.steps;
  // 2b. A resting object returns when something comes near (before the next step).
  if (s.object_resting) {
    ++s.stats.object_resting_steps;
    if (s.somethingNearRestingObject()) {
      s.wakeObject();
      s.object_woke = true;
    }
  }
  // 3. Bad values become a status.
  if (!s.checkState()) return s.status;
  // 4. Record.
  s.stats.max_penetration = std::max(s.stats.max_penetration, s.maxPenetration());
  return s.status;
}

SimStatus Simulation::status() const { return impl_->status; }
double Simulation::time() const { return impl_->time; }
double Simulation::timeStep() const { return impl_->options.time_step; }
const SimStats& Simulation::stats() const { return impl_->stats; }

Eigen::VectorXd Simulation::jointPositions() const {
  const Impl& s = *impl_;
  Eigen::VectorXd q = s.q_initial;
  for (int qi = 0; qi < s.model.nq(); ++qi)
    if (s.mb_link_of_q[qi] >= 0) q[qi] = s.jointPos(qi);
  return q;
}

Eigen::VectorXd Simulation::jointVelocities() const {
  const Impl& s = *impl_;
  Eigen::VectorXd v = Eigen::VectorXd::Zero(s.model.nq());
  for (int qi = 0; qi < s.model.nq(); ++qi)
    if (s.mb_link_of_q[qi] >= 0) v[qi] = s.jointVel(qi);
  return v;
}

bool Simulation::isActive(int q_index) const {
  return q_index >= 0 && q_index < impl_->model.nq() && impl_->mb_link_of_q[q_index] >= 0;
}

RobotState Simulation::robotState() const {
  RobotState st;
  st.q = jointPositions();
  updateKinematics(impl_->model, impl_->X_WR, st);
  return st;
}

Eigen::Isometry3d Simulation::framePose(int frame) const { return graspsim::framePose(impl_->model, robotState(), frame); }

Eigen::Isometry3d Simulation::objectPose() const {
  const Impl& s = *impl_;
  return toEigen(s.free_bodies[0]->getWorldTransform()) * s.X_CB_free[0];
}

Eigen::Matrix<double, 6, 1> Simulation::objectVelocity() const {
  const btRigidBody& b = *impl_->free_bodies[0];
  Eigen::Matrix<double, 6, 1> V;
  V << toEigen(b.getLinearVelocity()), toEigen(b.getAngularVelocity());
  return V;
}

Eigen::Isometry3d Simulation::bodyPose(int body_index) const {
  const Impl& s = *impl_;
  if (body_index < 0 || body_index >= static_cast<int>(s.free_body_of_scene.size()) || s.free_body_of_scene[body_index] < 0)
    throw Error("Simulation::bodyPose", "body " + std::to_string(body_index) + " is not a dynamic body");
  const int fb = s.free_body_of_scene[body_index];
  return toEigen(s.free_bodies[fb]->getWorldTransform()) * s.X_CB_free[fb];
}

std::vector<ObjectContact> Simulation::objectContacts() const {
  const Impl& s = *impl_;
  std::vector<ObjectContact> out;
  const btCollisionObject* obj = s.free_bodies[0].get();
  const int n = s.dispatcher->getNumManifolds();
  for (int i = 0; i < n; ++i) {
    const btPersistentManifold* mf = s.dispatcher->getManifoldByIndexInternal(i);
    const bool obj_is_a = mf->getBody0() == obj;
    if (!obj_is_a && mf->getBody1() != obj) continue;
    const btCollisionObject* other = obj_is_a ? mf->getBody1() : mf->getBody0();
    for (int k = 0; k < mf->getNumContacts(); ++k) {
      const btManifoldPoint& pt = mf->getContactPoint(k);
      ObjectContact c;
      // Bullet's normal points from B to A, i.e. out of B.
      c.n_W = obj_is_a ? -toEigen(pt.m_normalWorldOnB) : toEigen(pt.m_normalWorldOnB);
      c.p_W = toEigen(obj_is_a ? pt.getPositionWorldOnA() : pt.getPositionWorldOnB());
      c.depth = -pt.getDistance();
      c.normal_force = pt.getAppliedImpulse() / s.options.time_step;
      auto it = s.child_links.find(other);
      if (it != s.child_links.end()) {
        const int child = obj_is_a ? pt.m_index1 : pt.m_index0;
        c.link = child >= 0 && child < static_cast<int>(it->second.size()) ? it->second[child] : it->second.front();
      } else if (auto st = s.static_names.find(other); st != s.static_names.end()) {
        c.body = st->second;
      } else {
        c.body = "(free body)";
      }
      out.push_back(c);
    }
  }
  return out;
}

bool Simulation::restObject() {
  Impl& s = *impl_;
  if (s.object_resting) return true;
  if (s.object_woke) return false;
  btRigidBody& obj = *s.free_bodies[0];
  obj.getCollisionShape()->getAabb(obj.getWorldTransform(), s.rest_min, s.rest_max);
  const btVector3 grow(s.options.rest_wake_distance, s.options.rest_wake_distance, s.options.rest_wake_distance);
  s.rest_min -= grow;
  s.rest_max += grow;
  if (s.somethingNearRestingObject()) return false;
  obj.setLinearVelocity(btVector3(0, 0, 0));
  obj.setAngularVelocity(btVector3(0, 0, 0));
  s.world->removeRigidBody(&obj);
  s.object_resting = true;
  return true;
}

bool Simulation::objectResting() const { return impl_->object_resting; }

bool Simulation::anyContact(double within) const {
  const Impl& s = *impl_;
  const int n = s.dispatcher->getNumManifolds();
  for (int i = 0; i < n; ++i) {
    const btPersistentManifold* mf = s.dispatcher->getManifoldByIndexInternal(i);
    for (int k = 0; k < mf->getNumContacts(); ++k)
      if (mf->getContactPoint(k).getDistance() < within) return true;
  }
  return false;
}

void Simulation::setSolverIterations(int iterations) {
  if (iterations < 1) throw Error("Simulation::setSolverIterations", "iterations must be positive");
  impl_->world->getSolverInfo().m_numIterations = iterations;
}

void Simulation::setConfiguration(const Eigen::VectorXd& q_full) {
  Impl& s = *impl_;
  if (q_full.size() != s.model.nq()) throw Error("Simulation::setConfiguration", "expected " + std::to_string(s.model.nq()) + " values");
  for (int qi = 0; qi < s.model.nq(); ++qi)
    if (s.mb_link_of_q[qi] >= 0) {
      s.bodyOfQ(qi).setJointPos(s.mb_link_of_q[qi], q_full[qi]);
      s.bodyOfQ(qi).setJointVel(s.mb_link_of_q[qi], 0.0);
    }
  s.updateChainKinematics();
}

double Simulation::kinematicsMismatch() const {
  const Impl& s = *impl_;
  const RobotState st = robotState();
  double worst = 0.0;
  for (std::size_t gi = 1; gi < s.groups.size(); ++gi) {
    const RigidGroup& g = s.groups[gi];
    const Eigen::Vector3d p_model = st.X_WL[g.root_link] * g.X_RC.translation();
    const btMultibodyLink& link = s.chains[static_cast<std::size_t>(g.chain)]->body->getLink(g.mb_link);
    const btTransform& T = link.m_collider ? link.m_collider->getWorldTransform() : link.m_cachedWorldTransform;
    const Eigen::Vector3d p_bullet = toEigen(T.getOrigin());
    worst = std::max(worst, (p_model - p_bullet).norm());
  }
  return worst;
}

SimState Simulation::saveState() const {
  const Impl& s = *impl_;
  SimState st;
  st.time = s.time;
  st.q = jointPositions();
  st.qdot = jointVelocities();
  for (std::size_t i = 0; i < s.free_bodies.size(); ++i) {
    const btRigidBody& b = *s.free_bodies[i];
    st.X_W_free.push_back(toEigen(b.getWorldTransform()) * s.X_CB_free[i]);
    Eigen::Matrix<double, 6, 1> V;
    V << toEigen(b.getLinearVelocity()), toEigen(b.getAngularVelocity());
    st.V_W_free.push_back(V);
  }
  return st;
}

void Simulation::restoreState(const SimState& st) {
  Impl& s = *impl_;
  if (st.q.size() != s.model.nq() || st.X_W_free.size() != s.free_bodies.size())
    throw Error("Simulation::restoreState", "state does not belong to this simulation");
  setConfiguration(st.q);
  for (int qi = 0; qi < s.model.nq(); ++qi)
    if (s.mb_link_of_q[qi] >= 0) s.bodyOfQ(qi).setJointVel(s.mb_link_of_q[qi], st.qdot[qi]);
  for (std::size_t i = 0; i < s.free_bodies.size(); ++i) {
    btRigidBody& b = *s.free_bodies[i];
    b.setWorldTransform(toBt(st.X_W_free[i] * s.X_CB_free[i].inverse()));
    b.setLinearVelocity(toBt(Eigen::Vector3d(st.V_W_free[i].head<3>())));
    b.setAngularVelocity(toBt(Eigen::Vector3d(st.V_W_free[i].tail<3>())));
  }
  for (int i = 0; i < s.dispatcher->getNumManifolds(); ++i) s.dispatcher->getManifoldByIndexInternal(i)->clearManifold();
  if (s.object_resting) s.wakeObject();  // a restored state is not known to be at rest
  s.time = st.time;
  s.status = SimStatus::Ok;
}

}  // namespace graspsim
