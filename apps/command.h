// Subcommands of the edflow-vp command line. Each lives in its own
// cmd_<name>.cpp and registers itself here, so the folders that own a
// command (io/, reference/, platforms/ ...) never edit a shared file.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace edflow::app {

// Called once with the subcommand's CLI11 app: add options there and return
// the function that runs the command (its return value is the exit code).
using CommandSetup = std::function<std::function<int()>(CLI::App&)>;

struct CommandInfo {
  std::string name;
  std::string description;
  CommandSetup setup;
};

std::vector<CommandInfo>& command_registry();

struct RegisterCommand {
  RegisterCommand(std::string name, std::string description, CommandSetup setup) {
    command_registry().push_back({std::move(name), std::move(description), std::move(setup)});
  }
};

}  // namespace edflow::app
