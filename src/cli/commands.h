// The rfptbench subcommands. Each returns the process exit status (see
// ExitCode).
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "experiment/run_setup.h"
#include "sim/scenario.h"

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
  // Whether the command's loops poll for a stop signal (sim/stop.h), so that
  // a signal unwinds it and removes its temporary files; a command that does
  // not (it writes nothing) ends at once on the first signal.
  bool polls_for_stop = true;
};

Command AddListCommand(CLI::App& app);
Command AddRunCommand(CLI::App& app);
Command AddCompareCommand(CLI::App& app);
Command AddValidateCommand(CLI::App& app);
Command AddPlantCheckCommand(CLI::App& app);
Command AddRenderCommand(CLI::App& app);
Command AddDescribeCommand(CLI::App& app);
Command AddSweepCommand(CLI::App& app);
Command AddSweepMergeCommand(CLI::App& app);
Command AddSweepReportCommand(CLI::App& app);
Command AddTuneCommand(CLI::App& app);
Command AddLeaderboardCommand(CLI::App& app);

// A duration option's check: a finite number > 0 (CLI11's own prints DBL_MAX).
CLI::Validator PositiveSeconds();
// An integer within int64 (CLI11 would take a larger one as INT64_MAX: two
// seeds, one run).
CLI::Validator FitsInt64();

// ApplyDuration, SeedOptions and ApplySeed are experiment/run_setup.h's.
// Adds --max-cycles (default kDefaultMaxCycles) to `sub`.
void AddMaxCyclesOption(CLI::App* sub, long& max_cycles);

// --seed N (instead of the scenario's `seed`) and --replicate R (default 0):
// the keys of every random stream (method §9).
void AddSeedOptions(CLI::App* sub, SeedOptions& seeds);

// --trace csv|hdf5|none over the scenarios' `trace` key (empty: theirs).
void AddTraceOption(CLI::App* sub, std::string& trace);
// The --trace text as a format (nullopt when not given).
std::optional<TraceFormat> TraceOption(const std::string& trace);

// "all" or "a,b,c" → controller names, each checked against the registry.
std::vector<std::string> ParseControllerList(const std::string& list);
// "a,b" → items (empty items rejected).
std::vector<std::string> SplitList(const std::string& list,
                                   const std::string& what);

}  // namespace rfpt::cli
