#include "run_control.hpp"

#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>

namespace impctl::app {

namespace {
std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};
extern "C" void on_signal(int signal) {
  g_signal.store(signal);
  g_stop.store(true);
}
}  // namespace

std::atomic<bool>& stop_requested() {
  static const bool installed = [] {
    struct sigaction action {};
    action.sa_handler = on_signal;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
    return true;
  }();
  (void)installed;
  return g_stop;
}

int stop_signal() { return g_signal.load(); }

int interrupted_status() { return 128 + (stop_signal() != 0 ? stop_signal() : 2); }

ProgressBar::ProgressBar(std::string label, double total, std::function<double()> done) {
  if (isatty(STDERR_FILENO) == 0 || !(total > 0.0)) return;
  thread_ = std::thread([this, label = std::move(label), total, done = std::move(done)] {
    using clock = std::chrono::steady_clock;
    const auto start = clock::now();
    bool drawn = false;
    while (!finished_.load()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      const double elapsed = std::chrono::duration<double>(clock::now() - start).count();
      if (elapsed < 2.0 || finished_.load()) continue;
      const double fraction = std::min(1.0, done() / total);
      const double left = fraction > 0.0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
      const int width = 30, filled = static_cast<int>(fraction * width);
      std::fprintf(stderr, "\r%s [%.*s%*s] %5.1f %%  %.0f s, ~%.0f s left ", label.c_str(), filled,
                   "##############################", width - filled, "", 100.0 * fraction, elapsed, left);
      std::fflush(stderr);
      drawn = true;
    }
    if (drawn) std::fprintf(stderr, "\r\033[K");
  });
}

ProgressBar::~ProgressBar() {
  finished_.store(true);
  if (thread_.joinable()) thread_.join();
}

}  // namespace impctl::app
