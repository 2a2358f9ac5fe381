#pragma once
// The quality of a given contact set, as `graspsim quality` and the Python bindings' quality()
// report it: the grasp wrench space (force closure, ε, hull volume) and, with an object mesh,
// the object wrench space's ε′ and ϱ = ε / ε′. The defaults (centre of mass, λ) and the cost
// limits live here, in one place for both front ends. Errors name the options' fields ("mu";
// the front ends say "--mu", tools/graspsim/option_names.h) and `where` (the contacts file) for
// the contacts.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "grasp/wrench_space.h"

namespace graspsim {

/// Cost limits, measured on the 2-core development machine (contacts spread over a sphere, the
/// hardest case: most wrenches lie on the hull). The hull volume needs qhull's full 6D hull,
/// whose size grows steeply: 400 wrenches took 1.7 s, 512 3.3 s, 640 31 s, 800 9 s (and 8,000
/// 2.6 GB before it was stopped). Above kMaxVolumeWrenches the volume is left out (null); epsilon,
/// which the expanding hull finds without the full hull, is still computed: 8,000 wrenches in
/// 2.8 s and 0.4 GB, 24,000 in 6.4 s and 0.8 GB. A grasp above kMaxQualityWrenches is refused
/// long before memory runs short. The object wrench space's 5,000 virtual contacts give better
/// behaved sets (160,000 wrenches, 32 sides, 2.2 s and 0.1 GB): kMaxOwsWrenches bounds the
/// sides with an object.
inline constexpr int kMaxVolumeWrenches = 512;
inline constexpr long kMaxQualityWrenches = 10000;
inline constexpr long kMaxOwsWrenches = 160000;

struct ContactQualityOptions {
  double mu = 0.5;
  int sides = 8;
  std::optional<Eigen::Vector3d> com;  ///< default: the mesh's solid centroid, else the contacts' mean
  std::optional<double> length;        ///< λ; default: the largest vertex (else contact) distance from com
  std::string object;                  ///< object mesh file ("" none)
};

/// Throws Error naming `where` + ": contact i: n" for a contact whose normal cannot be
/// normalised (zero, or its length outside [1e-6, 1e6]) or whose vectors are not finite.
void checkContacts(const std::vector<Contact>& contacts, const std::string& where);

/// The quality of `contacts` (checked as above); the JSON object `graspsim quality --json`
/// prints (one line): force_closure, epsilon, volume (null above kMaxVolumeWrenches), with an
/// object epsilon_ows and quality; status, contacts, mu, sides, com, length, with an object
/// object, ows_samples, ows_seed. Throws Error for bad options, too many wrenches, a mesh that
/// cannot be read, or a computation that fails (non-finite wrenches, no precision).
std::string contactQualityJson(const std::vector<Contact>& contacts, const ContactQualityOptions& options,
                               const std::string& where);

}  // namespace graspsim
