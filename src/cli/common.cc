// The options and checks several subcommands share (--duration, --seed, lists).
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <stdexcept>

#include "cli/commands.h"
#include "control/registry.h"
#include "io/trace.h"

namespace rfpt::cli {

CLI::Validator PositiveSeconds() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double v = 0;
        if (!CLI::detail::lexical_cast(text, v) || !std::isfinite(v) ||
            v <= 0) {
          return "expected a positive number of seconds, got " + text;
        }
        return {};
      },
      "SECONDS>0");
}

CLI::Validator FitsInt64() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        errno = 0;
        char* end = nullptr;
        (void)std::strtoll(text.c_str(), &end, 10);
        if (errno == ERANGE) {
          return "expected an integer of at most 9223372036854775807, got " +
                 text;
        }
        return {};
      },
      "");
}

void AddMaxCyclesOption(CLI::App* sub, long& max_cycles) {
  max_cycles = kDefaultMaxCycles;
  sub->add_option("--max-cycles", max_cycles,
                  "Refuse a run of more control cycles than this (the trace "
                  "takes about 75 bytes a cycle on coupled_vdp)")
      ->check(CLI::PositiveNumber)
      ->check(FitsInt64())
      ->capture_default_str();
}

void AddSeedOptions(CLI::App* sub, SeedOptions& seeds) {
  sub->add_option("--seed", seeds.seed,
                  "Seed of the random streams (default: the scenario's "
                  "`seed`, else 0)")
      ->check(CLI::NonNegativeNumber)
      ->check(FitsInt64());
  sub->add_option("--replicate", seeds.replicate,
                  "Replicate number: another independent draw of every "
                  "random stream for the same seed")
      ->check(CLI::NonNegativeNumber)
      ->check(FitsInt64())
      ->capture_default_str();
}

void AddTraceOption(CLI::App* sub, std::string& trace) {
  sub->add_option("--trace", trace,
                  "Trace format of each run folder: csv (trace.csv), hdf5 "
                  "(trace.h5) or none [default: the scenario's `trace`, "
                  "else csv]")
      ->check(CLI::IsMember({"csv", "hdf5", "none"}));
}

std::optional<TraceFormat> TraceOption(const std::string& trace) {
  if (trace.empty()) return std::nullopt;
  const std::optional<TraceFormat> f = TraceFormatNamed(trace);
  if (!f) {
    throw std::invalid_argument("--trace: expected csv, hdf5 or none, got " +
                                trace);
  }
  return f;
}

std::vector<std::string> SplitList(const std::string& list,
                                   const std::string& what) {
  std::vector<std::string> items;
  size_t start = 0;
  while (true) {
    const size_t comma = list.find(',', start);
    std::string item = list.substr(start, comma - start);
    if (item.empty())
      throw std::invalid_argument("empty " + what + " name in \"" + list +
                                  "\"");
    items.push_back(std::move(item));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return items;
}

std::vector<std::string> ParseControllerList(const std::string& list) {
  std::vector<std::string> names;
  if (list == "all") {
    for (const ControllerDefinition* c : AllControllers())
      names.push_back(c->name);
    return names;
  }
  for (std::string& name : SplitList(list, "controller")) {
    ControllerNamed(name);  // throws for an unknown name
    if (std::find(names.begin(), names.end(), name) != names.end()) {
      throw std::invalid_argument("controller \"" + name +
                                  "\" is listed twice in \"" + list + "\"");
    }
    names.push_back(std::move(name));
  }
  return names;
}

}  // namespace rfpt::cli
