#pragma once
// CloseHand (Vahrenkamp et al., Sec. III-D): from the current finger values (the preshape),
// every finger joint steps in its closing direction until the links it moves touch the
// object or an obstacle, another finger, or (if the joint stops on the palm) a static hand
// link, or until it reaches its limit. Fingers advance in lockstep rounds, so no finger gets a
// head start. A joint that would collide is refined by bisection to within step / 2^refine of
// the contact, so contacts are penetration-free by construction. Contacts are the touching
// points on the target object, with the contact normal out of the object toward the link
// (LinkObjectProximity::n_object_W; at an edge it lies between the faces' normals), one per
// touching link, or the link's contact patch: the hand's contact model; touching anything else
// does not count.

#include <Eigen/Core>
#include <vector>

#include "collision/collision_world.h"
#include "robot/robot.h"

namespace graspsim {

struct HandClosingOptions {
  double step = 0.02;         ///< rad per revolute joint step (the authors' value)
  double prismatic_step = 0.002;  ///< m per prismatic joint step (as far as 0.02 rad moves a 0.1 m finger)
  int refine_iterations = 5;  ///< bisection steps after a collision: 0.02 / 32 = 0.6 mrad (0.06 mm prismatic)
  double contact_distance = 0.002;  ///< m: a contact link this close to the object touches it
};

struct GraspContactPoint {
  int link = -1;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< on the object surface
  Eigen::Vector3d n_W = Eigen::Vector3d::Zero();  ///< contact normal, out of the object (n_object_W)
  double distance = 0.0;                          ///< link-object gap (m)
};

struct HandClosingResult {
  Eigen::VectorXd q;  ///< the full configuration with the fingers closed
  std::vector<GraspContactPoint> contacts;
  int steps = 0;  ///< joint steps taken (collision-checked)
};

/// Closes `hand` starting from q_full (the arm where it is, the fingers at their current
/// values). Leaves the world's configuration as it found it (the closed one is in the result),
/// so that callers that test the open hand afterwards need not know what closing did.
HandClosingResult closeHand(CollisionWorld& world, const HandSpec& hand, const Eigen::VectorXd& q_full,
                            const HandClosingOptions& options = {});

/// The index of the preshape `name` ("" = the hand's default, the first); throws Error naming
/// `where` for an unknown name.
int requirePreshape(const HandSpec& hand, const std::string& name, const std::string& where);

/// Writes the hand's preshape (by index into hand.preshapes) into a full configuration.
void applyPreshape(const HandSpec& hand, int preshape, Eigen::VectorXd& q_full);

}  // namespace graspsim
