// `graspsim quality`: grasp wrench space quality of a contact set.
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
#include "grasp/contact_quality.h"
#include "grasp/object_wrench_space.h"

namespace graspsim::cli {
namespace {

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
    if (c.contains("t")) contact.t = jsonVector(c, "t", where);
    // Normals that cannot be normalised: grasp/contact_quality.h's checkContacts.
    contacts.push_back(contact);
  }
  return contacts;
}

/// Runs the command; returns the exit code (0 force closure, 1 not). The computation, its
/// defaults and limits are grasp/contact_quality.h's.
int runQuality(const QualityArgs& args) {
  const std::vector<Contact> contacts = readContacts(args.contacts);
  ContactQualityOptions options;
  options.mu = parseNumber("--mu", args.mu);
  options.sides = parseInteger("--sides", args.sides);
  if (!args.com.empty()) options.com = parseVector("--com", args.com);
  if (!args.length.empty()) options.length = parseNumber("--length", args.length);
  options.object = args.object;
  const nlohmann::ordered_json out = nlohmann::ordered_json::parse(contactQualityJson(contacts, options, args.contacts));
  if (args.json) {
    std::cout << out.dump() << '\n';
  } else {
    for (const auto& [key, value] : out.items()) std::cout << key << ": " << value.dump() << '\n';
  }
  return out.at("force_closure").get<bool>() ? 0 : 1;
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
          std::to_string(kMaxQualityWrenches) + " wrenches (contacts x sides; with --object at most " +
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
