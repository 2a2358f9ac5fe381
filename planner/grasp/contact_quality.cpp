#include "grasp/contact_quality.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "geometry/mesh.h"
#include "grasp/object_wrench_space.h"

namespace graspsim {

void checkContacts(const std::vector<Contact>& contacts, const std::string& where) {
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const std::string at = where + ": contact " + std::to_string(i);
    const Contact& c = contacts[i];
    if (!c.p.allFinite()) throw Error(at + ": p", "not finite");
    if (!c.n.allFinite()) throw Error(at + ": n", "not finite");
    if (!c.t.allFinite()) throw Error(at + ": t", "not finite");
    // The squared norm of a 1e200 normal overflows: the wrench code would see inf.
    const double scale = c.n.cwiseAbs().maxCoeff();
    if (!(scale > 0.0)) throw Error(at + ": n", "zero-length normal");
    if (scale > 1e6 || scale < 1e-6) throw Error(at + ": n", "length must lie in [1e-6, 1e6] (it is normalised)");
  }
}

std::string contactQualityJson(const std::vector<Contact>& contacts, const ContactQualityOptions& args,
                               const std::string& where) {
  checkContacts(contacts, where);
  // 1. Options.
  FrictionPyramid pyramid;
  pyramid.mu = args.mu;
  if (!std::isfinite(pyramid.mu)) throw Error("mu", "not finite");
  if (pyramid.mu < 0.0) throw Error("mu", "must be >= 0, got '" + messageNumber(args.mu) + "'");
  // Beyond 100 (a half-angle of 89.4 deg) the pyramid's rim dwarfs its normal and the hull
  // loses its precision; no surface pair has such friction.
  if (pyramid.mu > 100.0) throw Error("mu", "must be at most 100, got '" + messageNumber(args.mu) + "'");
  pyramid.sides = args.sides;
  if (pyramid.sides < 3 || pyramid.sides > 1024) throw Error("sides", "must be in [3, 1024], got '" + std::to_string(args.sides) + "'");
  const long sides = pyramid.mu == 0.0 ? 1 : pyramid.sides;
  if (static_cast<long>(contacts.size()) * sides > kMaxQualityWrenches)
    throw Error(where, std::to_string(contacts.size()) + " contacts x " + std::to_string(sides) + " pyramid sides = " +
                           std::to_string(contacts.size() * sides) + " wrenches; at most " + std::to_string(kMaxQualityWrenches));
  if (!args.object.empty() && static_cast<long>(kDefaultOwsSamples) * sides > kMaxOwsWrenches)
    throw Error("sides", "with `object` at most " + std::to_string(kMaxOwsWrenches / kDefaultOwsSamples) + " (the object wrench space has " +
                               std::to_string(kDefaultOwsSamples) + " contacts x sides wrenches; at most " + std::to_string(kMaxOwsWrenches) + ")");
  if (args.com && !args.com->allFinite()) throw Error("com", "not finite");
  TriangleMesh mesh;
  if (!args.object.empty()) mesh = loadMesh(args.object);  // throws an Error naming the file

  // 2. Object frame: CoM and lambda.
  ObjectFrame frame;
  if (args.com) {
    frame.com = *args.com;
  } else if (!mesh.empty()) {
    frame.com = mesh.solidCentroid();
  } else if (!contacts.empty()) {
    frame.com = Eigen::Vector3d::Zero();
    for (const Contact& c : contacts) frame.com += c.p;
    frame.com /= static_cast<double>(contacts.size());
  }
  if (args.length) {
    frame.length = *args.length;
    // Torques are divided by it: a micrometre turns millimetre lever arms into 1e3 and beyond.
    if (!(frame.length >= 1e-6 && frame.length <= 1e6))
      throw Error("length", "must lie in [1e-6, 1e6] m, got '" + messageNumber(*args.length) + "'");
  } else {
    double r = 0.0;
    if (!mesh.empty()) {
      r = objectLength(mesh, frame.com);
      if (!(r > 0.0)) throw Error(args.object, "degenerate mesh: every vertex is at the centre of mass");
    } else {
      for (const Contact& c : contacts) r = std::max(r, (c.p - frame.com).norm());
    }
    // r = 0 without a mesh: no contact, or all at the CoM, so no torque at any lambda.
    frame.length = r > 0.0 ? r : 1.0;
  }

  // 3. Grasp wrench space (fast epsilon, qhull volume).
  GwsOptions options;
  options.compute_volume = static_cast<long>(contacts.size()) * sides <= kMaxVolumeWrenches;
  const GwsResult gws = evaluateGrasp(contacts, frame, pyramid, options);
  // Its own computation failing is not "no force closure": the answer would be a guess.
  if (gws.status == GwsStatus::kInvalidInput)
    throw Error(where, "the contacts give non-finite wrenches (check p, n, --com and --length)");
  if (gws.status == GwsStatus::kPrecisionFailure)
    throw Error(where, "the wrench hull could not be computed to precision (degenerate or extreme values)");

  // 4. Object wrench space and rho.
  OwsOptions ows;
  ows.pyramid = pyramid;
  OwsResult ows_result;
  if (!mesh.empty()) {
    ows_result = computeObjectWrenchSpace(mesh, frame, ows);
    if (!std::isfinite(ows_result.epsilon) || !(ows_result.epsilon > 0.0))
      throw Error(args.object, "the object wrench space has no interior (a flat or degenerate mesh?)");
  }

  // 5. The report.
  nlohmann::ordered_json out;
  out["force_closure"] = gws.force_closure;
  out["epsilon"] = gws.epsilon;
  // null above kMaxVolumeWrenches: the full 6D hull would cost minutes.
  out["volume"] = gws.volume ? nlohmann::ordered_json(*gws.volume) : nlohmann::ordered_json(nullptr);
  if (!mesh.empty()) {
    out["epsilon_ows"] = ows_result.epsilon;
    out["quality"] = graspQuality(gws.epsilon, ows_result.epsilon);
  }
  out["status"] = toString(gws.status);
  out["contacts"] = contacts.size();
  out["mu"] = pyramid.mu;
  out["sides"] = pyramid.sides;
  out["com"] = {frame.com.x(), frame.com.y(), frame.com.z()};
  out["length"] = frame.length;
  if (!mesh.empty()) {
    out["object"] = args.object;
    out["ows_samples"] = ows.samples;
    out["ows_seed"] = ows.seed;
  }
  return out.dump();
}

}  // namespace graspsim
