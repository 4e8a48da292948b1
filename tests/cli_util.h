// Runs the rfptbench binary as a subprocess and captures its output.
#pragma once

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "test_util.h"

namespace rfpt::testing_util {

struct CliResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// `args` is appended to the binary path as shell words (the caller quotes where
// needed).
inline CliResult RunCli(const std::string& args, const std::string& env = "") {
  static int counter = 0;
  const std::filesystem::path dir =
      std::filesystem::path(RFPT_TEST_TMP) / "cli_io";
  std::filesystem::create_directories(dir);
  const std::string tag =
      std::to_string(::getpid()) + "_" + std::to_string(counter++);
  const std::filesystem::path out = dir / ("out_" + tag),
                              err = dir / ("err_" + tag);
  const std::string cmd = env + " " + RFPTBENCH_BIN + " " + args + " > " +
                          out.string() + " 2> " + err.string() + " < /dev/null";
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = ReadFile(out);
  r.err = ReadFile(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

// Starts rfptbench with `args` and kills it with SIGKILL after `delay`.
inline void RunAndKill(const std::vector<std::string>& args,
                       std::chrono::milliseconds delay) {
  std::vector<char*> argv;
  std::string bin = RFPTBENCH_BIN;
  argv.push_back(bin.data());
  std::vector<std::string> copy = args;
  for (std::string& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    if (!freopen("/dev/null", "w", stdout) ||
        !freopen("/dev/null", "w", stderr)) {
      _exit(126);
    }
    execv(argv[0], argv.data());
    _exit(127);
  }
  std::this_thread::sleep_for(delay);
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
}

// Starts `rfptbench args` in the background (stdout to /dev/null, stderr to
// `err`) and returns its pid.
inline pid_t Spawn(const std::string& args, const std::filesystem::path& err) {
  const std::string cmd = "exec " + std::string(RFPTBENCH_BIN) + " " + args +
                          " > /dev/null 2> " + err.string() + " < /dev/null";
  const pid_t pid = fork();
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

// Waits (up to `limit`) until process `pid` catches `signal` (its handler is
// installed: /proc/<pid>/status's SigCgt mask), so that a signal sent after
// this reaches the program's handler, not the default action, however slowly
// the machine started it. False when it did not within `limit`.
inline bool WaitForHandler(
    pid_t pid, int signal,
    std::chrono::milliseconds limit = std::chrono::milliseconds(20000)) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < end) {
    std::ifstream status("/proc/" + std::to_string(pid) + "/status");
    for (std::string line; std::getline(status, line);) {
      if (line.rfind("SigCgt:", 0) != 0) continue;
      const unsigned long long mask = std::stoull(line.substr(7), nullptr, 16);
      if ((mask >> (signal - 1)) & 1ull) return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

// Waits for `pid`: its exit status, or 128 + the signal that ended it.
inline int WaitExit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// Number of '\n' in s.
inline long CountLines(const std::string& s) {
  return static_cast<long>(std::count(s.begin(), s.end(), '\n'));
}

// One non-empty line, as every error the CLI prints must be.
inline bool OneLine(const std::string& s) {
  return CountLines(s) == 1 && !s.empty();
}

// `p` quoted for the shell of RunCli's command lines.
inline std::string Arg(const std::filesystem::path& p) {
  return "'" + p.string() + "'";
}

// Drops `column` from a sweep store's runs table, as a store written before
// that metric existed lacks it (Debian's Python: SQLite's own DROP COLUMN).
inline void DropRunsColumn(const std::filesystem::path& store,
                           const std::string& column) {
  const std::string command =
      "/usr/bin/python3 -c 'import sqlite3, sys; c = "
      "sqlite3.connect(sys.argv[1]); "
      "c.execute(\"ALTER TABLE runs DROP COLUMN " +
      column + "\"); c.commit()' " + Arg(store);
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
}

}  // namespace rfpt::testing_util
