// Stopping on SIGINT, SIGTERM and SIGHUP (Ctrl-C, `kill`, Slurm's scancel or
// a closed terminal) without leaving temporary files. While a StopPolling
// scope is alive the handler only records the signal; long loops
// (Episode::Run, the batch and sweep loops, the store's readers, the
// renderer's frame loop) call ThrowIfStopRequested(), and the Interrupted
// exception unwinds through the destructors that remove every temporary
// file. Outside such a scope (a command that writes nothing, or one blocked in
// a system call) the first signal ends the process at once with status
// 128 + signal.
#pragma once

#include <stdexcept>
#include <string>

namespace rfpt {

class Interrupted : public std::runtime_error {
 public:
  // `kept`: what the interrupted command leaves behind, for its last line.
  explicit Interrupted(int signal, std::string kept = "");
  int signal() const { return signal_; }
  const std::string& kept() const { return kept_; }

 private:
  int signal_;
  std::string kept_;
};

// Installs the handlers (a second signal of the same kind then ends the
// process at once, as without them).
void InstallStopHandlers();
// While alive, a signal is recorded for ThrowIfStopRequested() instead of
// ending the process (scopes nest).
class StopPolling {
 public:
  StopPolling();
  ~StopPolling();
  StopPolling(const StopPolling&) = delete;
  StopPolling& operator=(const StopPolling&) = delete;
};
// For a host with signal handlers of its own (the Python module): while
// alive, InstallStopHandlers()'s handlers are in place and a signal is only
// recorded (as under StopPolling); at its end the host's handlers are back
// and the recorded signal is cleared. Nested scopes share the outermost's.
class HostedStopScope {
 public:
  HostedStopScope();
  ~HostedStopScope();
  HostedStopScope(const HostedStopScope&) = delete;
  HostedStopScope& operator=(const HostedStopScope&) = delete;

 private:
  StopPolling polling_;
};
// The signal received, or 0.
int StopSignal();
inline void ThrowIfStopRequested() {
  if (const int s = StopSignal(); s != 0) throw Interrupted(s);
}
// For tests: as if `signal` had arrived (0 clears).
void RequestStopForTest(int signal);

}  // namespace rfpt
