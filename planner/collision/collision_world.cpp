#include "collision/collision_world.h"

#include <btBulletCollisionCommon.h>
#include <BulletCollision/CollisionShapes/btTriangleShape.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpa2.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "core/error.h"

namespace graspsim {

namespace {

btTransform toBt(const Eigen::Isometry3d& X) {
  const Eigen::Matrix3d& R = X.linear();
  const Eigen::Vector3d& t = X.translation();
  return btTransform(btMatrix3x3(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)),
                     btVector3(t.x(), t.y(), t.z()));
}

btVector3 toBt(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Vector3d toEigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

inline bool aabbOverlap(const btVector3& amin, const btVector3& amax, const btVector3& bmin, const btVector3& bmax, double pad) {
  return amin.x() <= bmax.x() + pad && bmin.x() <= amax.x() + pad && amin.y() <= bmax.y() + pad &&
         bmin.y() <= amax.y() + pad && amin.z() <= bmax.z() + pad && bmin.z() <= amax.z() + pad;
}

/// One convex piece of a link or a body, with its pose in the parent frame. Besides the
/// Bullet shape it keeps an oriented bounding box (exact for boxes), so that most pairs are
/// settled by a separating-axis test without running GJK.
struct ConvexPart {
  std::unique_ptr<btConvexShape> shape;
  Eigen::Isometry3d X_PS = Eigen::Isometry3d::Identity();
  double inflate = 0.0;  // sphere radius: GJK runs without margins, so the radius is added back here
  bool is_box = false;
  Eigen::Vector3d obb_half = Eigen::Vector3d::Zero();    // OBB half extents, shape frame
  Eigen::Vector3d obb_centre = Eigen::Vector3d::Zero();  // OBB centre, shape frame
  btTransform X_WS;
  btVector3 aabb_min, aabb_max;
  Eigen::Matrix3d R_WS = Eigen::Matrix3d::Identity();  // world OBB orientation
  Eigen::Vector3d c_W = Eigen::Vector3d::Zero();       // world OBB centre

  void place(const Eigen::Isometry3d& X) {
    X_WS = toBt(X);
    R_WS = X.linear();
    c_W = X * obb_centre;
    // The world box of the OBB: what Bullet's getAabb gives for our margin-free boxes,
    // cylinders, spheres and hulls (their local bounds), without a virtual call.
    const Eigen::Vector3d e = R_WS.cwiseAbs() * obb_half;
    aabb_min = toBt(Eigen::Vector3d(c_W - e));
    aabb_max = toBt(Eigen::Vector3d(c_W + e));
  }
};

/// Separating-axis test of two oriented boxes (15 axes). True if a separating axis exists with
/// a gap larger than `pad`.
bool obbSeparated(const ConvexPart& a, const ConvexPart& b, double pad) {
  const Eigen::Matrix3d R = a.R_WS.transpose() * b.R_WS;
  const Eigen::Vector3d t = a.R_WS.transpose() * (b.c_W - a.c_W);
  Eigen::Matrix3d absR = R.cwiseAbs().array() + 1e-12;
  const Eigen::Vector3d& ha = a.obb_half;
  const Eigen::Vector3d& hb = b.obb_half;
  for (int i = 0; i < 3; ++i)
    if (std::abs(t[i]) > ha[i] + absR.row(i).dot(hb) + pad) return true;
  for (int j = 0; j < 3; ++j)
    if (std::abs(t.dot(R.col(j))) > absR.col(j).dot(ha) + hb[j] + pad) return true;
  for (int i = 0; i < 3; ++i) {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const double ra = ha[i1] * absR(i2, j) + ha[i2] * absR(i1, j);
      const double rb = hb[j1] * absR(i, j2) + hb[j2] * absR(i, j1);
      if (std::abs(t[i2] * R(i1, j) - t[i1] * R(i2, j)) > ra + rb + pad) return true;
    }
  }
  return false;
}

std::unique_ptr<btConvexShape> makeConvex(const Shape& s, ConvexPart& part) {
  double& inflate = part.inflate;
  inflate = 0.0;
  const Eigen::AlignedBox3d box = s.localBounds();
  part.obb_half = 0.5 * box.sizes();
  part.obb_centre = box.center();
  part.is_box = s.type == Shape::Type::Box;
  std::unique_ptr<btConvexShape> out;
  switch (s.type) {
    case Shape::Type::Box: out = std::make_unique<btBoxShape>(btVector3(s.size.x() / 2, s.size.y() / 2, s.size.z() / 2)); break;
    case Shape::Type::Cylinder: out = std::make_unique<btCylinderShapeZ>(btVector3(s.radius, s.radius, s.length / 2)); break;
    case Shape::Type::Sphere:
      inflate = s.radius;
      return std::make_unique<btSphereShape>(s.radius);
    case Shape::Type::Mesh: {
      auto hull = std::make_unique<btConvexHullShape>();
      for (const auto& v : s.mesh->vertices) hull->addPoint(btVector3(v.x(), v.y(), v.z()), false);
      hull->recalcLocalAabb();
      out = std::move(hull);
      break;
    }
  }
  out->setMargin(0.0);  // keeps the outer dimensions of boxes and cylinders (see header)
  return out;
}

/// Separating-axis test of a triangle (given in the box's frame, relative to its centre) and an
/// axis-aligned box of half extents h (Akenine-Moeller's 13 axes). True if separated by more than pad.
bool triangleBoxSeparated(const Eigen::Vector3d v[3], const Eigen::Vector3d& h, double pad) {
  const Eigen::Vector3d e[3] = {v[1] - v[0], v[2] - v[1], v[0] - v[2]};
  auto separatedOn = [&](const Eigen::Vector3d& axis) {
    const double p0 = axis.dot(v[0]), p1 = axis.dot(v[1]), p2 = axis.dot(v[2]);
    const double r = h.x() * std::abs(axis.x()) + h.y() * std::abs(axis.y()) + h.z() * std::abs(axis.z());
    const double len = axis.norm();
    return std::min({p0, p1, p2}) > r + pad * len || std::max({p0, p1, p2}) < -r - pad * len;
  };
  for (int i = 0; i < 3; ++i) {
    if (std::min({v[0][i], v[1][i], v[2][i]}) > h[i] + pad || std::max({v[0][i], v[1][i], v[2][i]}) < -h[i] - pad) return true;
  }
  if (separatedOn(e[0].cross(e[1]))) return true;
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d axis = Eigen::Vector3d::Unit(i).cross(e[k]);
      if (axis.squaredNorm() > 1e-24 && separatedOn(axis)) return true;
    }
  return false;
}

/// An exact triangle mesh (the object, or a concave environment body).
struct ConcaveMesh {
  std::string name;
  std::shared_ptr<const TriangleMesh> mesh;  // vertices in the mesh frame
  std::vector<int> indices;
  std::vector<btScalar> vertices;
  std::unique_ptr<btTriangleIndexVertexArray> array;
  std::unique_ptr<btBvhTriangleMeshShape> bvh;
  Eigen::Isometry3d X_WM = Eigen::Isometry3d::Identity();
  btTransform X_WM_bt, X_MW_bt;
  btVector3 aabb_min, aabb_max;

  ConcaveMesh(std::string n, std::shared_ptr<const TriangleMesh> m, const Eigen::Isometry3d& X) : name(std::move(n)), mesh(std::move(m)), X_WM(X) {
    for (const auto& v : mesh->vertices) {
      vertices.push_back(v.x());
      vertices.push_back(v.y());
      vertices.push_back(v.z());
    }
    for (const auto& f : mesh->triangles) {
      indices.push_back(f[0]);
      indices.push_back(f[1]);
      indices.push_back(f[2]);
    }
    array = std::make_unique<btTriangleIndexVertexArray>(static_cast<int>(mesh->triangles.size()), indices.data(),
                                                         3 * static_cast<int>(sizeof(int)), static_cast<int>(mesh->vertices.size()),
                                                         vertices.data(), 3 * static_cast<int>(sizeof(btScalar)));
    bvh = std::make_unique<btBvhTriangleMeshShape>(array.get(), true);
    bvh->setMargin(0.0);
    X_WM_bt = toBt(X_WM);
    X_MW_bt = X_WM_bt.inverse();
    bvh->getAabb(X_WM_bt, aabb_min, aabb_max);
  }
};

/// Visits the triangles of a mesh near a convex part and keeps the closest (or the first hit).
class TriangleQuery : public btTriangleCallback {
 public:
  TriangleQuery(const ConvexPart& part, const btTransform& X_MS, double clearance, bool first_hit_only)
      : part_(part), X_MS_(X_MS), clearance_(clearance), first_hit_only_(first_hit_only) {
    // The part's OBB in the mesh frame, for the cheap triangle test of boolean queries.
    const btTransform X_SM = X_MS.inverse();
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) R_SM_(r, c) = X_SM.getBasis()[r][c];
    t_SM_ = Eigen::Vector3d(X_SM.getOrigin().x(), X_SM.getOrigin().y(), X_SM.getOrigin().z()) - part.obb_centre;
  }

  void processTriangle(btVector3* tri, int, int triangle_index) override {
    if (first_hit_only_ && hit) return;
    if (first_hit_only_) {
      // Triangle in the OBB frame: separated -> no contact; a box that overlaps it -> contact.
      Eigen::Vector3d v[3];
      for (int k = 0; k < 3; ++k) v[k] = R_SM_ * Eigen::Vector3d(tri[k].x(), tri[k].y(), tri[k].z()) + t_SM_;
      if (triangleBoxSeparated(v, part_.obb_half, std::max(clearance_, 0.0))) return;
      if (part_.is_box && clearance_ <= 0.0) {
        hit = true;
        return;
      }
    }
    btTriangleShape shape(tri[0], tri[1], tri[2]);
    shape.setMargin(0.0);
    btGjkEpaSolver2::sResults r;
    double d;
    btVector3 on_tri, on_part;
    if (btGjkEpaSolver2::Distance(part_.shape.get(), X_MS_, &shape, identity_, btVector3(1, 0, 0), r)) {
      d = r.distance - part_.inflate;
      on_part = r.witnesses[0] - r.normal * part_.inflate;
      on_tri = r.witnesses[1];
    } else {
      // Touching or penetrating: the depth is only needed for proximity queries.
      if (first_hit_only_) {
        hit = true;
        return;
      }
      btGjkEpaSolver2::sResults p;
      if (btGjkEpaSolver2::Penetration(part_.shape.get(), X_MS_, &shape, identity_, btVector3(1, 0, 0), p, false)) {
        d = -std::abs(p.distance) - part_.inflate;
        on_part = p.witnesses[0];
        on_tri = p.witnesses[1];
      } else {
        d = -part_.inflate;
        on_part = on_tri = tri[0];
      }
    }
    if (d < clearance_) hit = true;
    if (d < best_distance) {
      best_distance = d;
      best_triangle = triangle_index;
      best_on_part = on_part;
      best_on_tri = on_tri;
    }
  }

  bool hit = false;
  double best_distance = INFINITY;
  int best_triangle = -1;
  btVector3 best_on_part, best_on_tri;  // mesh frame

 private:
  const ConvexPart& part_;
  btTransform X_MS_;
  Eigen::Matrix3d R_SM_;
  Eigen::Vector3d t_SM_;
  btTransform identity_ = btTransform::getIdentity();
  double clearance_;
  bool first_hit_only_;
};

/// Closest point of triangle (a, b, c) to p (Ericson, Real-Time Collision Detection, 5.1.5).
Eigen::Vector3d closestOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                  const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

/// Below this gap (m) the closest-point direction is not trusted: witness points of ~1 m
/// coordinates carry ~1e-15 m of double rounding (Bullet's double GJK: 1e-12 accuracy), so at
/// 1e-7 m the direction is good to ~1e-8 rad; far below any mesh's feature size (> 0.1 mm).
constexpr double kMinNormalGap = 1e-7;

/// The contact normal at a pair of closest points a gap d apart (mesh frame): the direction
/// from the object's point to the other one, which a rigid contact there pushes along. It is
/// the face normal on a face interior and the normal between the faces at an edge or vertex.
/// The face normal when d is too small for a direction, negative, or the direction points
/// into the object (a point inside it). The closest point may lie on the triangle's border with
/// the direction in its plane (a link on the top face, the side triangles' top edges equally
/// close): u.n = 0 there up to rounding (~1e-8 at d > 1e-7 m), so the test allows -1e-6.
Eigen::Vector3d contactNormal(const Eigen::Vector3d& gap, double d, const Eigen::Vector3d& face_normal) {
  if (!(d > kMinNormalGap)) return face_normal;
  const double len = gap.norm();
  if (!(len > kMinNormalGap)) return face_normal;
  const Eigen::Vector3d u = gap / len;
  return u.dot(face_normal) > -1e-6 ? u : face_normal;
}

/// Keeps the triangle closest to a point (mesh frame).
class PointQuery : public btTriangleCallback {
 public:
  explicit PointQuery(const Eigen::Vector3d& p) : p_(p) {}
  void processTriangle(btVector3* tri, int, int triangle_index) override {
    const Eigen::Vector3d q = closestOnTriangle(p_, toEigen(tri[0]), toEigen(tri[1]), toEigen(tri[2]));
    const double d = (q - p_).norm();
    if (d < best_distance) {
      best_distance = d;
      best_point = q;
      best_triangle = triangle_index;
    }
  }
  double best_distance = INFINITY;
  Eigen::Vector3d best_point = Eigen::Vector3d::Zero();
  int best_triangle = -1;

 private:
  Eigen::Vector3d p_;
};

}  // namespace

struct CollisionWorld::Impl {
  struct LinkGeometry {
    std::vector<ConvexPart> parts;
    btVector3 aabb_min, aabb_max;
    bool has_geometry() const { return !parts.empty(); }
  };
  struct Obstacle {
    std::string name;
    std::vector<ConvexPart> parts;        // convex body (parts placed in world)
    std::unique_ptr<ConcaveMesh> concave; // or an exact mesh
    btVector3 aabb_min, aabb_max;
  };
  std::vector<LinkGeometry> links;
  std::vector<int> geometric_links;
  std::vector<Obstacle> obstacles;
  std::unique_ptr<ConcaveMesh> object;
  std::vector<std::pair<int, int>> self_pairs;  // link pairs checked for self-collision
  double clearance = 0.0;

  static bool convexVsConvex(const ConvexPart& a, const ConvexPart& b, double clearance) {
    if (!aabbOverlap(a.aabb_min, a.aabb_max, b.aabb_min, b.aabb_max, clearance)) return false;
    if (obbSeparated(a, b, clearance)) return false;
    if (a.is_box && b.is_box && clearance <= 0.0) return true;  // the OBB test is exact for two boxes
    btGjkEpaSolver2::sResults r;
    if (!btGjkEpaSolver2::Distance(a.shape.get(), a.X_WS, b.shape.get(), b.X_WS, btVector3(1, 0, 0), r)) return true;
    return r.distance - a.inflate - b.inflate < clearance;
  }

  static bool convexVsMesh(const ConvexPart& a, const ConcaveMesh& m, double clearance) {
    if (!aabbOverlap(a.aabb_min, a.aabb_max, m.aabb_min, m.aabb_max, clearance)) return false;
    const btTransform X_MS = m.X_MW_bt * a.X_WS;
    btVector3 lo, hi;
    a.shape->getAabb(X_MS, lo, hi);
    const btVector3 pad(clearance, clearance, clearance);
    TriangleQuery q(a, X_MS, clearance, true);
    m.bvh->processAllTriangles(&q, lo - pad, hi + pad);
    return q.hit;
  }

  bool linkVsObstacle(const LinkGeometry& lg, const Obstacle& o) const {
    if (!aabbOverlap(lg.aabb_min, lg.aabb_max, o.aabb_min, o.aabb_max, clearance)) return false;
    for (const auto& p : lg.parts) {
      if (o.concave) {
        if (convexVsMesh(p, *o.concave, clearance)) return true;
      } else {
        for (const auto& q : o.parts)
          if (convexVsConvex(p, q, clearance)) return true;
      }
    }
    return false;
  }

  bool linkVsObject(const LinkGeometry& lg) const {
    if (!object || !aabbOverlap(lg.aabb_min, lg.aabb_max, object->aabb_min, object->aabb_max, clearance)) return false;
    for (const auto& p : lg.parts)
      if (convexVsMesh(p, *object, clearance)) return true;
    return false;
  }

  bool linkVsLink(const LinkGeometry& a, const LinkGeometry& b) const {
    if (!aabbOverlap(a.aabb_min, a.aabb_max, b.aabb_min, b.aabb_max, clearance)) return false;
    for (const auto& p : a.parts)
      for (const auto& q : b.parts)
        if (convexVsConvex(p, q, clearance)) return true;
    return false;
  }

  /// Closest point of one link to the object, searching triangles within `radius`.
  LinkObjectProximity proximity(int link, double radius) const {
    LinkObjectProximity best;
    best.link = link;
    const LinkGeometry& lg = links[link];
    if (!object || !lg.has_geometry()) return best;
    for (const auto& p : lg.parts) {
      const btTransform X_MS = object->X_MW_bt * p.X_WS;
      btVector3 lo, hi;
      p.shape->getAabb(X_MS, lo, hi);
      const btVector3 pad(radius, radius, radius);
      TriangleQuery q(p, X_MS, -INFINITY, false);
      object->bvh->processAllTriangles(&q, lo - pad, hi + pad);
      if (q.best_triangle >= 0 && q.best_distance < best.distance) {
        best.distance = q.best_distance;
        best.p_link_W = object->X_WM * toEigen(q.best_on_part);
        best.p_object_W = object->X_WM * toEigen(q.best_on_tri);
        best.n_object_W = object->X_WM.linear() * contactNormal(toEigen(q.best_on_part - q.best_on_tri), q.best_distance,
                                                                object->mesh->faceNormal(q.best_triangle));
      }
    }
    return best;
  }
};

const char* toString(CollisionKind k) {
  switch (k) {
    case CollisionKind::None: return "none";
    case CollisionKind::NotFinite: return "not_finite";
    case CollisionKind::JointLimit: return "joint_limit";
    case CollisionKind::Environment: return "environment";
    case CollisionKind::Object: return "object";
    case CollisionKind::Self: return "self";
  }
  return "?";
}

std::string CollisionReport::describe() const {
  switch (kind) {
    case CollisionKind::None: return "free";
    case CollisionKind::NotFinite: return "joint " + first + " is not a finite number";
    case CollisionKind::JointLimit: return "joint " + first + " outside its limits";
    case CollisionKind::Environment: return "link " + first + " collides with environment body " + second;
    case CollisionKind::Object: return "link " + first + " collides with the object " + second;
    case CollisionKind::Self: return "self-collision " + first + " - " + second;
  }
  return "?";
}

CollisionWorld::CollisionWorld(std::shared_ptr<const Scene> scene, CollisionOptions options)
    : scene_(std::move(scene)), options_(options), impl_(std::make_unique<Impl>()) {
  const Robot& robot = *scene_->robot;
  const RobotModel& m = robot.model;
  impl_->clearance = options_.clearance;

  // Robot links: convex parts in the link frame.
  impl_->links.resize(m.links.size());
  for (std::size_t l = 0; l < m.links.size(); ++l) {
    for (const auto& ps : m.links[l].collision) {
      ConvexPart part;
      part.shape = makeConvex(ps.shape, part);
      part.X_PS = ps.pose;
      impl_->links[l].parts.push_back(std::move(part));
    }
    if (!m.links[l].collision.empty()) impl_->geometric_links.push_back(static_cast<int>(l));
  }

  // Environment: primitives and convex meshes as convex parts, other meshes exact.
  for (const auto& b : scene_->environment) {
    Impl::Obstacle o;
    o.name = b.name;
    if (b.shape.type == Shape::Type::Mesh && !b.shape.convex) {
      o.concave = std::make_unique<ConcaveMesh>(b.name, b.shape.mesh, b.X_WB);
      o.aabb_min = o.concave->aabb_min;
      o.aabb_max = o.concave->aabb_max;
    } else {
      ConvexPart part;
      part.shape = makeConvex(b.shape, part);
      part.X_PS = b.X_WB;
      part.place(b.X_WB);
      o.aabb_min = part.aabb_min;
      o.aabb_max = part.aabb_max;
      o.parts.push_back(std::move(part));
    }
    impl_->obstacles.push_back(std::move(o));
  }
  impl_->object = std::make_unique<ConcaveMesh>(scene_->object.name, scene_->object.mesh, scene_->object.X_WO);

  // Self-collision candidates: every pair of links with geometry that is not allowed.
  const auto& gl = impl_->geometric_links;
  for (std::size_t i = 0; i < gl.size(); ++i)
    for (std::size_t k = i + 1; k < gl.size(); ++k)
      if (!robot.isAllowedPair(gl[i], gl[k])) impl_->self_pairs.emplace_back(gl[i], gl[k]);

  state_.q = scene_->q_start;
  updatePoses();
}

CollisionWorld::~CollisionWorld() = default;

void CollisionWorld::placeLink(int l) { placeLink(l, state_.X_WL[l]); }

void CollisionWorld::placeLink(int l, const Eigen::Isometry3d& X_WL) {
  auto& lg = impl_->links[l];
  bool first = true;
  for (auto& p : lg.parts) {
    p.place(X_WL * p.X_PS);
    if (first) {
      lg.aabb_min = p.aabb_min;
      lg.aabb_max = p.aabb_max;
      first = false;
    } else {
      lg.aabb_min.setMin(p.aabb_min);
      lg.aabb_max.setMax(p.aabb_max);
    }
  }
}

void CollisionWorld::updatePoses() {
  updateKinematics(model(), scene_->X_WR, state_);
  for (int l : floating_links_) state_.X_WL[l] = floating_X_ * state_.X_WL[l];
  for (int l : impl_->geometric_links) placeLink(l);
}

void CollisionWorld::setJointValue(int q_index, double value) {
  const RobotModel& m = model();
  if (q_index < 0 || q_index >= m.nq()) throw Error("configuration", "no joint value " + std::to_string(q_index));
  state_.q[q_index] = value;
  const int j = m.q_joints[q_index];
  const auto floating = [this](int l) {
    return std::find(floating_links_.begin(), floating_links_.end(), l) != floating_links_.end();
  };
  // Links come in topological order: the joint's subtree follows its child link.
  for (int l = m.joints[j].child_link; l < static_cast<int>(m.links.size()); ++l) {
    if (!m.isAncestorJoint(j, l)) continue;
    const Joint& pj = m.joints[m.links[l].parent_joint];
    state_.X_WL[l] = state_.X_WL[pj.parent_link] * jointTransform(pj, state_.q);
    // Floating links carry the offset on top of their kinematic pose (as in updatePoses).
    const bool moved = floating(l), parent_moved = floating(pj.parent_link);
    if (moved && !parent_moved) state_.X_WL[l] = floating_X_ * state_.X_WL[l];
    if (!moved && parent_moved) state_.X_WL[l] = floating_X_.inverse() * state_.X_WL[l];
    if (impl_->links[l].has_geometry()) placeLink(l);
  }
}

void CollisionWorld::setConfiguration(const Eigen::VectorXd& q_full) {
  const RobotModel& m = model();
  if (q_full.size() != m.nq()) throw Error("configuration", "expected " + std::to_string(m.nq()) + " values");
  if (!floating_links_.empty()) {
    state_.q = q_full;
    updatePoses();
    return;
  }
  // Only the links below a changed joint move (a planning group's checks change one arm): the
  // others keep poses computed from the same inputs, so the result is the full update's.
  // Links come in topological order, so a parent is settled before its children.
  moved_.assign(m.links.size(), 0);
  for (std::size_t l = 1; l < m.links.size(); ++l) {
    const Joint& j = m.joints[m.links[l].parent_joint];
    const bool changed = j.q_index >= 0 && q_full[j.q_index] != state_.q[j.q_index];
    if (!changed && !moved_[j.parent_link]) continue;
    moved_[l] = 1;
    state_.X_WL[l] = state_.X_WL[j.parent_link] * jointTransform(j, q_full);
    if (impl_->links[l].has_geometry()) placeLink(static_cast<int>(l));
  }
  state_.q = q_full;
}

void CollisionWorld::setFloatingLinks(const std::vector<int>& links, const Eigen::Isometry3d& X_delta) {
  for (int l : links)
    if (l < 0 || l >= static_cast<int>(model().links.size())) throw Error("floating links", "no link " + std::to_string(l));
  floating_links_ = links;
  floating_X_ = X_delta;
  updatePoses();
}

void CollisionWorld::clearFloatingLinks() {
  floating_links_.clear();
  updatePoses();
}

CollisionReport CollisionWorld::checkParts(const Eigen::VectorXd& q_full, const std::vector<int>* env_links,
                                           const std::vector<int>* object_links, const std::vector<int>* ignore_object,
                                           const std::vector<std::pair<int, int>>* self_pairs) {
  const RobotModel& m = model();
  ++check_count_;
  for (int i = 0; i < m.nq(); ++i) {
    const Joint& j = m.joints[m.q_joints[i]];
    if (!std::isfinite(q_full[i])) return {false, CollisionKind::NotFinite, j.name, ""};
    if (q_full[i] < j.lower || q_full[i] > j.upper) return {false, CollisionKind::JointLimit, j.name, ""};
  }
  setConfiguration(q_full);
  Impl& im = *impl_;
  if (env_links)
    for (int l : *env_links)
      for (const auto& o : im.obstacles)
        if (im.linkVsObstacle(im.links[l], o)) return {false, CollisionKind::Environment, m.links[l].name, o.name};
  if (object_links)
    for (int l : *object_links) {
      if (ignore_object && std::find(ignore_object->begin(), ignore_object->end(), l) != ignore_object->end()) continue;
      if (im.linkVsObject(im.links[l])) return {false, CollisionKind::Object, m.links[l].name, scene_->object.name};
    }
  if (self_pairs)
    for (const auto& [a, b] : *self_pairs)
      if (im.linkVsLink(im.links[a], im.links[b])) return {false, CollisionKind::Self, m.links[a].name, m.links[b].name};
  return {};
}

CollisionReport CollisionWorld::check(const Eigen::VectorXd& q_full, const CheckFilter& filter) {
  const Impl& im = *impl_;
  return checkParts(q_full, filter.environment ? &im.geometric_links : nullptr, filter.object ? &im.geometric_links : nullptr,
                    &filter.links_ignoring_object, filter.self ? &im.self_pairs : nullptr);
}

CheckSubset CollisionWorld::subsetForGroup(const JointGroup& group) const {
  const RobotModel& m = model();
  // The group joints above each link: links with the same set keep their relative pose.
  std::vector<std::vector<bool>> above(m.links.size(), std::vector<bool>(group.joints.size(), false));
  for (std::size_t l = 0; l < m.links.size(); ++l)
    for (std::size_t k = 0; k < group.joints.size(); ++k) above[l][k] = m.isAncestorJoint(group.joints[k], static_cast<int>(l));
  CheckSubset subset;
  std::vector<int> cluster_of(m.links.size(), -1);  // -1: still (no group joint above)
  std::map<std::vector<bool>, int> cluster_ids;      // ordered: the same subset for the same model
  std::vector<std::vector<int>> clusters;
  for (int l : impl_->geometric_links) {
    bool moves = false;
    for (bool b : above[l]) moves = moves || b;
    if (!moves) continue;
    subset.moving_links.push_back(l);
    const auto [it, added] = cluster_ids.emplace(above[l], static_cast<int>(clusters.size()));
    if (added) clusters.emplace_back();
    cluster_of[l] = it->second;
    clusters[it->second].push_back(l);
  }
  // Each pair goes to the smaller cluster of its two links (a still link has none): the
  // smaller union box culls more.
  std::vector<std::map<int, std::vector<int>>> partners(clusters.size());
  for (const auto& [a, b] : impl_->self_pairs) {
    if (above[a] == above[b]) continue;  // the group does not change their relative pose
    const int ca = cluster_of[a], cb = cluster_of[b];
    const bool a_probes = cb < 0 || (ca >= 0 && (clusters[ca].size() < clusters[cb].size() ||
                                                 (clusters[ca].size() == clusters[cb].size() && ca < cb)));
    if (a_probes)
      partners[ca][b].push_back(a);
    else
      partners[cb][a].push_back(b);
  }
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    if (partners[c].empty()) continue;
    CheckSubset::ClusterPairs g;
    g.cluster = clusters[c];
    for (auto& [link, links] : partners[c]) g.partners.push_back({link, std::move(links)});
    subset.pair_groups.push_back(std::move(g));
  }
  return subset;
}

CollisionReport CollisionWorld::check(const Eigen::VectorXd& q_full, const CheckSubset& subset) {
  CollisionReport r = checkParts(q_full, &subset.moving_links, &subset.moving_links, nullptr, nullptr);
  if (!r.valid) return r;
  Impl& im = *impl_;
  const RobotModel& m = model();
  for (const auto& g : subset.pair_groups) {
    btVector3 lo = im.links[g.cluster.front()].aabb_min, hi = im.links[g.cluster.front()].aabb_max;
    for (int l : g.cluster) {
      lo.setMin(im.links[l].aabb_min);
      hi.setMax(im.links[l].aabb_max);
    }
    for (const auto& p : g.partners) {
      const auto& other = im.links[p.link];
      if (!aabbOverlap(other.aabb_min, other.aabb_max, lo, hi, im.clearance)) continue;
      for (int l : p.cluster_links)
        if (im.linkVsLink(im.links[l], other)) return {false, CollisionKind::Self, m.links[l].name, m.links[p.link].name};
    }
  }
  return {};
}

namespace {

/// The closest of the mesh's triangles whose bounding boxes meet the box of half size `half`
/// around p_M (mesh frame); best_triangle < 0 if none does.
PointQuery closestInBox(const ConcaveMesh& m, const Eigen::Vector3d& p_M, double half) {
  PointQuery q(p_M);
  const btVector3 c(p_M.x(), p_M.y(), p_M.z()), pad(half, half, half);
  m.bvh->processAllTriangles(&q, c - pad, c + pad);
  return q;
}

/// A found triangle's point as the query's answer, in the world frame.
CollisionWorld::SurfaceQuery surfaceAnswer(const ConcaveMesh& m, const Eigen::Vector3d& p_M, const PointQuery& q) {
  CollisionWorld::SurfaceQuery out;
  out.p_W = m.X_WM * q.best_point;
  out.n_W = m.X_WM.linear() * contactNormal(p_M - q.best_point, q.best_distance, m.mesh->faceNormal(q.best_triangle));
  out.distance = q.best_distance;
  return out;
}

}  // namespace

CollisionWorld::SurfaceQuery CollisionWorld::closestObjectPoint(const Eigen::Vector3d& p_W) const {
  const ConcaveMesh& m = *impl_->object;
  const Eigen::Vector3d p_M = m.X_WM.inverse() * p_W;
  const Eigen::Vector3d extent = toEigen(m.aabb_max - m.aabb_min);
  // Grow the search box until it holds a triangle no farther than its half size.
  for (double r = 0.01;; r *= 2.0) {
    const PointQuery q = closestInBox(m, p_M, r);
    if (q.best_triangle >= 0 && (q.best_distance <= r || r > 4.0 * extent.norm() + 10.0)) return surfaceAnswer(m, p_M, q);
    if (r > 1e4) return {};
  }
}

CollisionWorld::SurfaceQuery CollisionWorld::closestObjectPointWithin(const Eigen::Vector3d& p_W, double max_distance) const {
  const ConcaveMesh& m = *impl_->object;
  const Eigen::Vector3d p_M = m.X_WM.inverse() * p_W;
  // Every triangle within max_distance of p has its bounding box within the search box.
  const PointQuery q = closestInBox(m, p_M, max_distance);
  if (q.best_triangle < 0 || q.best_distance > max_distance) return {};
  return surfaceAnswer(m, p_M, q);
}

bool CollisionWorld::linkHitsEnvironment(int link) {
  const auto& lg = impl_->links[link];
  if (!lg.has_geometry()) return false;
  for (const auto& o : impl_->obstacles)
    if (impl_->linkVsObstacle(lg, o)) return true;
  return false;
}

bool CollisionWorld::boxHitsEnvironment(const Eigen::Isometry3d& X_WB, const Eigen::Vector3d& half) const {
  // A one-part link of its own, so that the box meets the obstacles by the links' own test.
  Impl::LinkGeometry box;
  ConvexPart& part = box.parts.emplace_back();
  auto shape = std::make_unique<btBoxShape>(toBt(half));
  shape->setMargin(0.0);
  part.shape = std::move(shape);
  part.is_box = true;
  part.obb_half = half;
  part.place(X_WB);
  box.aabb_min = part.aabb_min;
  box.aabb_max = part.aabb_max;
  for (const auto& o : impl_->obstacles)
    if (impl_->linkVsObstacle(box, o)) return true;
  return false;
}

CollisionKind CollisionWorld::linksTouchMoved(const std::vector<int>& links, const Eigen::Isometry3d& X_delta) {
  CollisionKind kind = CollisionKind::None;
  for (int l : links) {
    auto& lg = impl_->links[l];
    if (!lg.has_geometry()) continue;
    placeLink(l, X_delta * state_.X_WL[l]);
    for (const auto& o : impl_->obstacles)
      if (impl_->linkVsObstacle(lg, o)) {
        kind = CollisionKind::Environment;
        break;
      }
    if (kind == CollisionKind::None && impl_->linkVsObject(lg)) kind = CollisionKind::Object;
    placeLink(l);  // back where the configuration puts it
    if (kind == CollisionKind::Environment) break;
  }
  return kind;
}

bool CollisionWorld::linkHitsObject(int link) {
  const auto& lg = impl_->links[link];
  return lg.has_geometry() && impl_->linkVsObject(lg);
}

bool CollisionWorld::linksCollide(int a, int b) {
  const auto &la = impl_->links[a], &lb = impl_->links[b];
  return la.has_geometry() && lb.has_geometry() && impl_->linkVsLink(la, lb);
}

LinkObjectProximity CollisionWorld::closestToObject(const std::vector<int>& links) {
  LinkObjectProximity best;
  const Eigen::Vector3d extent = toEigen(impl_->object->aabb_max - impl_->object->aabb_min);
  for (int l : links) {
    if (!impl_->links[l].has_geometry()) continue;
    // Grow the search radius until a triangle is in range (most queries stop at the first).
    for (double radius = 0.02;; radius *= 4.0) {
      LinkObjectProximity p = impl_->proximity(l, radius);
      if (p.distance <= radius) {
        if (p.distance < best.distance) best = p;
        break;
      }
      if (radius > 4.0 * extent.norm() + 1e3) break;  // nothing within any sensible range
    }
  }
  return best;
}

std::vector<LinkObjectProximity> CollisionWorld::objectProximities(const std::vector<int>& links, double threshold) {
  std::vector<LinkObjectProximity> out;
  for (int l : links) {
    if (!impl_->links[l].has_geometry()) continue;
    LinkObjectProximity p = impl_->proximity(l, threshold);
    if (p.link >= 0 && p.distance <= threshold) out.push_back(p);
  }
  return out;
}

}  // namespace graspsim
