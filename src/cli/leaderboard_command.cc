// rfptbench leaderboard (method §10.1): the leaderboard across the cells of
// sweep stores, written as leaderboard.{json,md}; tools/leaderboard_figures.py
// draws its figures.
#include <cstdio>
#include <memory>

#include "cli/commands.h"
#include "io/atomic_file.h"
#include "sweep/leaderboard.h"

namespace rfpt::cli {
namespace {

struct LeaderboardOptions {
  std::vector<std::string> stores;
  std::string metric = "rms_e";
  std::string out;
};

int Leaderboard(const LeaderboardOptions& opt) {
  const LeaderboardInput input = ReadLeaderboardInput(
      std::vector<std::filesystem::path>(opt.stores.begin(), opt.stores.end()),
      opt.metric);
  // Default: "leaderboard" beside the first store.
  const std::filesystem::path dir =
      !opt.out.empty()
          ? std::filesystem::path(opt.out)
          : std::filesystem::path(opt.stores[0]).parent_path() / "leaderboard";
  EnsureWritableDirectory(dir);
  const LeaderboardResult result = ComputeLeaderboard(input);
  const std::string json = LeaderboardJson(input, result);
  const std::string md = LeaderboardMarkdown(input, result);
  // Both files or neither.
  AtomicFile json_file(dir / "leaderboard.json");
  AtomicFile md_file(dir / "leaderboard.md");
  json_file.Write(json);
  md_file.Write(md);
  json_file.Close();
  md_file.Close();
  json_file.Commit();
  md_file.Commit();
  std::fputs(md.c_str(), stdout);
  std::printf(
      "\nwrote %s/leaderboard.{json,md}; figures: /usr/bin/python3 "
      "tools/leaderboard_figures.py %s\n",
      dir.string().c_str(), dir.string().c_str());
  return kOk;
}

}  // namespace

Command AddLeaderboardCommand(CLI::App& app) {
  auto opt = std::make_shared<LeaderboardOptions>();
  CLI::App* sub = app.add_subcommand(
      "leaderboard",
      "Method §10.1 across the cells of sweep stores (same controllers, R "
      "paired replicates each): normalised scores, performance profiles, the "
      "IQM with stratified bootstrap CIs, P(k beats k'), divergence rates "
      "with Wilson CIs, the share of cells won; writes "
      "leaderboard.{json,md}");
  sub->add_option("stores", opt->stores, "Sweep stores (SQLite)")
      ->required()
      ->expected(1, -1);
  sub->add_option("--metric", opt->metric,
                  "The metric (lower is better; a diverged run is +inf)")
      ->capture_default_str();
  sub->add_option("--out", opt->out,
                  "Output folder (default: leaderboard/ beside the first "
                  "store)");
  return {sub, [opt] { return Leaderboard(*opt); }};
}

}  // namespace rfpt::cli
