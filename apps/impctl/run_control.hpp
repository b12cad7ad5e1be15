#pragma once
// What a long command shares: Ctrl-C and SIGTERM as a request to stop (a flag the runs check at
// every control instant, so a run stops within one control period of wall time), and a progress
// bar on stderr for work that lasts beyond two seconds, only when stderr is a terminal.

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <thread>

namespace impctl::app {

/// Installs the SIGINT and SIGTERM handlers (once) and returns the flag they set.
std::atomic<bool>& stop_requested();
/// The signal that set it (SIGINT or SIGTERM), 0 if none: the exit status is 128 + it.
int stop_signal();
/// The exit status of a run the signal stopped: 128 + stop_signal() (SIGINT's if none was seen).
int interrupted_status();

class ProgressBar {
 public:
  /// `done()` returns the work done so far, out of `total` (plant steps); `label` prefixes it.
  /// Nothing is drawn unless stderr is a terminal and the work is still going after 2 s.
  ProgressBar(std::string label, double total, std::function<double()> done);
  ~ProgressBar();  ///< stops the display and clears its line
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

 private:
  std::atomic<bool> finished_{false};
  std::thread thread_;
};

}  // namespace impctl::app
