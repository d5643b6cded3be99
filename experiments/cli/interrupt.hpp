#pragma once
// SIGINT and SIGTERM during a long job: the first one only sets a flag (the job stops after the
// batch it is evaluating and writes what it has); a second one ends the process as usual.
#include <atomic>

namespace ismc::cli {

class InterruptGuard {
 public:
  InterruptGuard();   // installs the handlers
  ~InterruptGuard();  // restores the previous ones
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
  const std::atomic<bool>* flag() const;
  // The signal received (0: none), and the conventional exit code for it (128 + signal).
  int signal() const;
  int exit_code() const { return 128 + signal(); }
};

}  // namespace ismc::cli
