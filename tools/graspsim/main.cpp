// graspsim: the command-line front end. Subcommands live in cmd_*.cpp; this file only wires
// them up and turns a graspsim::Error into one line on stderr with exit code 2, in the command
// line's words (option_names.h).

#include <CLI/CLI.hpp>
#include <exception>
#include <filesystem>
#include <iostream>

#include "commands.h"
#include "core/error.h"
#include "dynamics/decomposition_cache.h"
#include "option_names.h"

int main(int argc, char** argv) {
  CLI::App app{"graspsim: simultaneous grasp and motion planning (Grasp-RRT) with Bullet checking and rendering"};
  app.require_subcommand(1);
  // Replays decompose their objects once per mesh content across runs (decomposition_cache.h).
  graspsim::setDecompositionCacheDirectory(graspsim::defaultDecompositionCacheDirectory());
  app.set_version_flag("--version", "graspsim " GRASPSIM_VERSION);
  int exit_code = 0;
  graspsim::cli::addInfoCommand(app, exit_code);
  graspsim::cli::addKinematicsCommand(app, exit_code);
  graspsim::cli::addCheckCommand(app, exit_code);
  graspsim::cli::addRenderCommand(app, exit_code);
  graspsim::cli::addPlanCommand(app, exit_code);
  graspsim::cli::addValidateCommand(app, exit_code);
  graspsim::cli::addBenchCommand(app, exit_code);
  graspsim::cli::addQualityCommand(app, exit_code);
  graspsim::cli::addSimulateCommand(app, exit_code);
  graspsim::cli::addRunCommand(app, exit_code);
  graspsim::cli::addGraspsCommand(app, exit_code);
  graspsim::cli::addReachabilityCommand(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // Usage errors: one line, exit 2.
    std::cerr << "graspsim: " << e.what() << " (see --help)\n";
    return 2;
  } catch (const graspsim::Error& e) {
    std::cerr << "graspsim: " << graspsim::cli::commandLineMessage(e) << '\n';
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {
    // A path the user gave that cannot be read or written is bad input, not a bug; commands
    // check their outputs up front, this names the path for any that slips through.
    std::cerr << "graspsim: " << e.path1().string() << ": " << e.code().message() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "graspsim: internal error: " << e.what() << '\n';
    return 3;
  }
  return exit_code;
}
