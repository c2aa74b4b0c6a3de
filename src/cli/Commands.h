#pragma once
// Each subcommand of the `blastfdem` program registers itself on the app. Its callback
// returns the exit status: 0 success, 1 a failed run, 2 bad input or usage.
#include "blast/io/RunCheckpoint.h"

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace blast::cli {

using CommandAction = std::function<int()>;

// Each adds its subcommand to `app`; when it is chosen on the command line, its callback
// stores the action to run in `chosen`.
// Runs one model file as `blastfdem run` does; returns the exit status.
int runModelFile(const std::string &model, const std::string &outputDirectory,
                 const std::vector<std::string> &overrides, bool quiet,
                 const io::CheckpointOptions &checkpoint = {});

void addRunCommand(CLI::App &app, CommandAction &chosen);
void addFlowCommand(CLI::App &app, CommandAction &chosen);
void addValidateCommand(CLI::App &app, CommandAction &chosen);
void addCalibrateCommand(CLI::App &app, CommandAction &chosen);

} // namespace blast::cli
