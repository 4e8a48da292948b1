// Stop signals: recorded for the loops that poll, or ending a command that does
// not.
#include "sim/stop.h"

#include <signal.h>
#include <string.h>
#include <unistd.h>

#include <atomic>
#include <iterator>
#include <string>
#include <utility>

namespace rfpt {
namespace {

std::atomic<int> g_stop_signal{0};
std::atomic<int> g_polling_scopes{0};
static_assert(std::atomic<int>::is_always_lock_free);

constexpr int kStopSignals[] = {SIGINT, SIGTERM, SIGHUP};
// A host's handlers while HostedStopScopes are alive (the outermost's).
int g_hosted_scopes = 0;
struct sigaction g_host_actions[std::size(kStopSignals)];

// Only async-signal-safe calls here.
extern "C" void OnStopSignal(int signal) {
  if (g_polling_scopes.load(std::memory_order_relaxed) == 0) {
    const char* name = signal == SIGINT    ? "SIGINT"
                       : signal == SIGTERM ? "SIGTERM"
                                           : "SIGHUP";
    const char head[] = "rfptbench: interrupted by ";
    (void)!::write(STDERR_FILENO, head, sizeof(head) - 1);
    (void)!::write(STDERR_FILENO, name, strlen(name));
    (void)!::write(STDERR_FILENO, "\n", 1);
    _exit(128 + signal);
  }
  g_stop_signal.store(signal, std::memory_order_relaxed);
  ::signal(signal, SIG_DFL);  // the next one ends the process
}

}  // namespace

Interrupted::Interrupted(int signal, std::string kept)
    : std::runtime_error(std::string("interrupted by ") +
                         (sigabbrev_np(signal) != nullptr
                              ? std::string("SIG") + sigabbrev_np(signal)
                              : "signal " + std::to_string(signal))),
      signal_(signal),
      kept_(std::move(kept)) {}

void InstallStopHandlers() {
  struct sigaction action {};
  action.sa_handler = OnStopSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  for (int s : kStopSignals) sigaction(s, &action, nullptr);
}

StopPolling::StopPolling() { g_polling_scopes.fetch_add(1); }
StopPolling::~StopPolling() { g_polling_scopes.fetch_sub(1); }

HostedStopScope::HostedStopScope() {
  if (g_hosted_scopes++ > 0) return;
  for (size_t i = 0; i < std::size(kStopSignals); ++i)
    sigaction(kStopSignals[i], nullptr, &g_host_actions[i]);
  g_stop_signal.store(0);
  InstallStopHandlers();
}

HostedStopScope::~HostedStopScope() {
  if (--g_hosted_scopes > 0) return;
  for (size_t i = 0; i < std::size(kStopSignals); ++i)
    sigaction(kStopSignals[i], &g_host_actions[i], nullptr);
  g_stop_signal.store(0);
}

int StopSignal() { return g_stop_signal.load(std::memory_order_relaxed); }

void RequestStopForTest(int signal) { g_stop_signal.store(signal); }

}  // namespace rfpt
