#pragma once
// The graspsim subcommands. Each add*Command registers its subcommand on the root app; its
// callback stores the process exit code in `exit_code` (0 success, 1 a negative answer such as
// "in collision" or "no solution", 2 bad input: thrown as graspsim::Error and printed by main).

#include <CLI/CLI.hpp>

namespace graspsim::cli {

void addInfoCommand(CLI::App& root, int& exit_code);
void addKinematicsCommand(CLI::App& root, int& exit_code);
void addCheckCommand(CLI::App& root, int& exit_code);
void addRenderCommand(CLI::App& root, int& exit_code);
void addPlanCommand(CLI::App& root, int& exit_code);
void addValidateCommand(CLI::App& root, int& exit_code);
void addBenchCommand(CLI::App& root, int& exit_code);
void addQualityCommand(CLI::App& root, int& exit_code);
void addSimulateCommand(CLI::App& root, int& exit_code);
void addRunCommand(CLI::App& root, int& exit_code);
void addGraspsCommand(CLI::App& root, int& exit_code);
void addReachabilityCommand(CLI::App& root, int& exit_code);

}  // namespace graspsim::cli
