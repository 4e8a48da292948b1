// The rfptbench subcommands. Each returns the process exit status (see
// ExitCode).
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace rfpt::cli {

enum ExitCode : int {
  kOk = 0,
  kFailed = 1,  // validate: a claim does not hold
  kBadInput =
      2,  // unknown name, malformed file, invalid --set, unwritable --out
  kDiverged = 3,  // a run's state or force became non-finite
};

// Registers each subcommand on `app`; the returned callback runs it when it was
// chosen.
struct Command {
  CLI::App* app;
  std::function<int()> run;
};

Command AddListCommand(CLI::App& app);
Command AddRunCommand(CLI::App& app);
Command AddCompareCommand(CLI::App& app);
Command AddValidateCommand(CLI::App& app);
Command AddPlantCheckCommand(CLI::App& app);
Command AddRenderCommand(CLI::App& app);
Command AddDescribeCommand(CLI::App& app);

// A duration option's check: a finite number > 0 (CLI11's own prints DBL_MAX).
CLI::Validator PositiveSeconds();

// "all" or "a,b,c" → controller names, each checked against the registry.
std::vector<std::string> ParseControllerList(const std::string& list);
// "a,b" → items (empty items rejected).
std::vector<std::string> SplitList(const std::string& list,
                                   const std::string& what);

}  // namespace rfpt::cli
