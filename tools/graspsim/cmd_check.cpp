// graspsim check SCENE --group G --q v1,...,vn [--json]: is the configuration valid (joint
// limits, environment, object, self-collision)? Exit 0 valid, 1 not.

#include <iostream>
#include <memory>

#include "cli_util.h"
#include "collision/collision_world.h"
#include "commands.h"
#include "core/error.h"
#include "scene/scene.h"

namespace graspsim::cli {
namespace {

struct CheckOptions {
  std::string scene, group, q;
  bool json = false;
};

int runCheck(const CheckOptions& o) {
  const auto scene = loadScene(o.scene);
  Eigen::VectorXd q = scene->q_start;
  if (!o.group.empty()) {
    q = startWithGroupValues(*scene, scene->robot->requireGroup(o.group, "--group"), parseNumberList(o.q, "--q"), "--q");
  } else if (!o.q.empty()) {
    throw Error("--q", "needs --group");
  }
  CollisionWorld world(scene);
  const CollisionReport rep = world.check(q);
  if (o.json) {
    nlohmann::json j = {{"valid", rep.valid}, {"kind", toString(rep.kind)}, {"detail", rep.describe()}};
    if (!rep.valid) j["pair"] = {rep.first, rep.second};
    std::cout << j.dump(2) << '\n';
  } else {
    std::cout << (rep.valid ? "valid" : "invalid: " + rep.describe()) << '\n';
  }
  return rep.valid ? 0 : 1;
}

}  // namespace

void addCheckCommand(CLI::App& root, int& exit_code) {
  auto opts = std::make_shared<CheckOptions>();
  CLI::App* sub = root.add_subcommand("check", "Is a configuration valid in a scene? Names the first colliding pair (exit 0 valid, 1 invalid)");
  sub->add_option("scene", opts->scene, "Scene file")->required();
  sub->add_option("--group", opts->group, "Joint group whose values --q gives; other joints keep the scene's start values");
  sub->add_option("--q", opts->q, "Group joint values v1,...,vn (rad / m); without --group the start configuration is checked");
  sub->add_flag("--json", opts->json, "Print JSON");
  sub->callback([opts, &exit_code] { exit_code = runCheck(*opts); });
}

}  // namespace graspsim::cli
