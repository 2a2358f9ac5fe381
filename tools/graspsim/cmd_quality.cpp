// `graspsim quality`: grasp wrench space quality of a contact set (issue 3).
//
//   graspsim quality --contacts FILE.json [--mu 0.5] [--sides 8] [--com x,y,z] [--length L]
//                    [--object MESH] [--json]
//
// Exit code 0 with force closure, 1 without (a negative answer, as for `check`). Bad files and
// values throw graspsim::Error naming the file or option; main prints it as one line, exit 2.

#include <CLI/CLI.hpp>
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_util.h"
#include "commands.h"
#include "core/error.h"
#include "geometry/mesh.h"
#include "grasp/object_wrench_space.h"
#include "grasp/wrench_space.h"

namespace graspsim::cli {
namespace {

/// Cost limits, measured on the 2-core development machine (contacts spread over a sphere, the
/// hardest case: most wrenches lie on the hull). The hull volume needs qhull's full 6D hull,
/// whose size grows steeply: 400 wrenches took 1.7 s, 512 3.3 s, 640 31 s, 800 9 s (and 8,000
/// 2.6 GB before it was stopped). Above kMaxVolumeWrenches the volume is left out (null); epsilon,
/// which the expanding hull finds without the full hull, is still computed: 8,000 wrenches in
/// 2.8 s and 0.4 GB, 24,000 in 6.4 s and 0.8 GB. A grasp above kMaxWrenches is refused (exit 2)
/// long before memory runs short. The object wrench space's 5,000 virtual contacts give better
/// behaved sets (160,000 wrenches, 32 sides, 2.2 s and 0.1 GB): kMaxOwsWrenches bounds --sides
/// with --object.
constexpr int kMaxVolumeWrenches = 512;
constexpr long kMaxWrenches = 10000;
constexpr long kMaxOwsWrenches = 160000;

struct QualityArgs {
  std::string contacts;
  std::string mu = "0.5";
  std::string sides = "8";
  std::string com;
  std::string length;
  std::string object;
  bool json = false;
};

/// One finite number (cli_util's parser: the message names the option).
double parseNumber(const std::string& option, const std::string& text) {
  const std::vector<double> v = parseNumberList(text, option);
  if (v.size() != 1) throw Error(option, "expected one number, got '" + text + "'");
  return v[0];
}

int parseInteger(const std::string& option, const std::string& text) {
  const double value = parseNumber(option, text);
  if (value != std::floor(value) || std::abs(value) > 1e9) {
    throw Error(option, "expected an integer, got '" + text + "'");
  }
  return static_cast<int>(value);
}

Eigen::Vector3d parseVector(const std::string& option, const std::string& text) {
  const std::vector<double> v = parseNumberList(text, option);
  if (v.size() != 3) throw Error(option, "expected three comma-separated numbers x,y,z, got '" + text + "'");
  return {v[0], v[1], v[2]};
}

Eigen::Vector3d jsonVector(const nlohmann::json& c, const char* key, const std::string& where) {
  const auto it = c.find(key);
  if (it == c.end()) throw Error(where, std::string("missing \"") + key + "\"");
  if (!it->is_array() || it->size() != 3) throw Error(where + ": " + key, "expected an array of three numbers");
  Eigen::Vector3d v;
  for (int k = 0; k < 3; ++k) {
    const nlohmann::json& x = (*it)[k];
    if (!x.is_number()) throw Error(where + ": " + key, "expected an array of three numbers");
    v[k] = x.get<double>();
  }
  if (!v.allFinite()) throw Error(where + ": " + key, "not finite");
  return v;
}

/// Contacts file: [{"p":[x,y,z],"n":[x,y,z]}, ...], optional "t":[x,y,z] per contact.
std::vector<Contact> readContacts(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path, "cannot open contacts file");
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw Error(path, std::string("invalid JSON: ") + e.what());
  }
  if (!doc.is_array()) throw Error(path, "expected a JSON array of contacts [{\"p\":[x,y,z],\"n\":[x,y,z]}, ...]");
  std::vector<Contact> contacts;
  for (std::size_t i = 0; i < doc.size(); ++i) {
    const std::string where = path + ": contact " + std::to_string(i);
    const nlohmann::json& c = doc[i];
    if (!c.is_object()) throw Error(where, "expected an object {\"p\":[x,y,z],\"n\":[x,y,z]}");
    Contact contact;
    contact.p = jsonVector(c, "p", where);
    contact.n = jsonVector(c, "n", where);
    // The squared norm of a 1e200 normal overflows: the wrench code would see inf.
    const double scale = contact.n.cwiseAbs().maxCoeff();
    if (!(scale > 0.0)) throw Error(where + ": n", "zero-length normal");
    if (scale > 1e6 || scale < 1e-6) throw Error(where + ": n", "length must lie in [1e-6, 1e6] (it is normalised)");
    if (c.contains("t")) contact.t = jsonVector(c, "t", where);
    contacts.push_back(contact);
  }
  return contacts;
}

/// Runs the command; returns the exit code (0 force closure, 1 not).
int runQuality(const QualityArgs& args) {
  // 1. Inputs.
  const std::vector<Contact> contacts = readContacts(args.contacts);
  FrictionPyramid pyramid;
  pyramid.mu = parseNumber("--mu", args.mu);
  if (pyramid.mu < 0.0) throw Error("--mu", "must be >= 0, got '" + args.mu + "'");
  // Beyond 100 (a half-angle of 89.4 deg) the pyramid's rim dwarfs its normal and the hull
  // loses its precision; no surface pair has such friction.
  if (pyramid.mu > 100.0) throw Error("--mu", "must be at most 100, got '" + args.mu + "'");
  pyramid.sides = parseInteger("--sides", args.sides);
  if (pyramid.sides < 3 || pyramid.sides > 1024) throw Error("--sides", "must be in [3, 1024], got '" + args.sides + "'");
  const long sides = pyramid.mu == 0.0 ? 1 : pyramid.sides;
  if (static_cast<long>(contacts.size()) * sides > kMaxWrenches)
    throw Error(args.contacts, std::to_string(contacts.size()) + " contacts x " + std::to_string(sides) + " pyramid sides = " +
                                   std::to_string(contacts.size() * sides) + " wrenches; at most " + std::to_string(kMaxWrenches));
  if (!args.object.empty() && static_cast<long>(kDefaultOwsSamples) * sides > kMaxOwsWrenches)
    throw Error("--sides", "with --object at most " + std::to_string(kMaxOwsWrenches / kDefaultOwsSamples) + " (the object wrench space has " +
                               std::to_string(kDefaultOwsSamples) + " contacts x sides wrenches; at most " + std::to_string(kMaxOwsWrenches) + ")");
  TriangleMesh mesh;
  if (!args.object.empty()) {
    mesh = loadMesh(args.object);  // throws an Error naming the file
  }

  // 2. Object frame: CoM and lambda (see --help).
  ObjectFrame frame;
  if (!args.com.empty()) {
    frame.com = parseVector("--com", args.com);
  } else if (!mesh.empty()) {
    frame.com = mesh.solidCentroid();
  } else if (!contacts.empty()) {
    frame.com = Eigen::Vector3d::Zero();
    for (const Contact& c : contacts) frame.com += c.p;
    frame.com /= static_cast<double>(contacts.size());
  }
  if (!args.length.empty()) {
    frame.length = parseNumber("--length", args.length);
    // Torques are divided by it: a micrometre turns millimetre lever arms into 1e3 and beyond.
    if (frame.length < 1e-6 || frame.length > 1e6) throw Error("--length", "must lie in [1e-6, 1e6] m, got '" + args.length + "'");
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
    throw Error(args.contacts, "the contacts give non-finite wrenches (check p, n, --com and --length)");
  if (gws.status == GwsStatus::kPrecisionFailure)
    throw Error(args.contacts, "the wrench hull could not be computed to precision (degenerate or extreme values)");

  // 4. Object wrench space and rho.
  OwsOptions ows;
  ows.pyramid = pyramid;
  OwsResult ows_result;
  if (!mesh.empty()) {
    ows_result = computeObjectWrenchSpace(mesh, frame, ows);
    if (!std::isfinite(ows_result.epsilon) || !(ows_result.epsilon > 0.0))
      throw Error(args.object, "the object wrench space has no interior (a flat or degenerate mesh?)");
  }

  // 5. Output.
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
  if (args.json) {
    std::cout << out.dump() << '\n';
  } else {
    for (const auto& [key, value] : out.items()) std::cout << key << ": " << value.dump() << '\n';
  }
  return gws.force_closure ? 0 : 1;
}

}  // namespace

void addQualityCommand(CLI::App& root, int& exit_code) {
  auto args = std::make_shared<QualityArgs>();
  CLI::App* cmd = root.add_subcommand(
      "quality",
      "Grasp wrench space quality of a contact set: force closure, epsilon (distance from the origin to the "
      "nearest facet of the 6D wrench hull; 0 without force closure) and the hull volume. With --object also "
      "epsilon_ows (the object wrench space's epsilon) and quality = epsilon / epsilon_ows. Wrenches are "
      "(f, (p - com) x f / length), f on an m-sided friction pyramid with unit normal force. At most " +
          std::to_string(kMaxWrenches) + " wrenches (contacts x sides; with --object at most " +
          std::to_string(kMaxOwsWrenches / kDefaultOwsSamples) + " sides); the volume is null above " +
          std::to_string(kMaxVolumeWrenches) + " (the full 6D hull's cost grows steeply). Exit code 0 with "
      "force closure, 1 without, 2 for bad input or a computation that failed.");
  cmd->add_option("--contacts", args->contacts,
                  "JSON array [{\"p\":[x,y,z],\"n\":[x,y,z]}, ...] of contact points on the object surface "
                  "(metres) with normals pointing OUT of the object; optional \"t\":[x,y,z] per contact fixes the "
                  "friction pyramid's azimuth")
      ->type_name("FILE.json")
      ->required();
  cmd->add_option("--mu", args->mu, "friction coefficient >= 0 (pyramid half-angle atan(mu))")
      ->type_name("MU")
      ->capture_default_str();
  cmd->add_option("--sides", args->sides, "friction pyramid sides m in [3, 1024] (ignored for mu = 0)")
      ->type_name("M")
      ->capture_default_str();
  cmd->add_option("--com", args->com,
                  "centre of mass (torque reference) in the contacts' frame, metres. Default: the solid centroid "
                  "of --object; without --object the mean of the contact points")
      ->type_name("x,y,z");
  cmd->add_option("--length", args->length,
                  "object length lambda in metres (torques are divided by it). Default: the largest distance of a "
                  "vertex of --object from the centre of mass; without --object the largest distance of a contact "
                  "point from it (1 if that is 0: then no contact makes torque)")
      ->type_name("L");
  cmd->add_option("--object", args->object,
                  "object mesh (any format assimp reads; metres; same frame as the contacts). Adds epsilon_ows from " +
                      std::to_string(kDefaultOwsSamples) + " area-uniform virtual contacts (seed " +
                      std::to_string(kDefaultOwsSeed) + ", same mu and m) and quality = epsilon / epsilon_ows")
      ->type_name("MESH");
  cmd->add_flag("--json", args->json, "print one JSON object (otherwise one 'key: value' line per field)");
  cmd->callback([args, &exit_code] { exit_code = runQuality(*args); });
}

}  // namespace graspsim::cli
