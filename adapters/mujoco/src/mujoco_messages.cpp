#include "mujoco_messages.hpp"

#include <mujoco/mujoco.h>

#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <set>
#include <string>

namespace impctl::mujoco::detail {

namespace {

thread_local WarningCollector* t_collector = nullptr;
constexpr std::size_t kMaxCollected = 2000;

void on_warning(const char* message) {
  if (t_collector != nullptr) {
    t_collector->add(message);
    return;
  }
  std::fprintf(stderr, "impctl: warning: MuJoCo: %s\n", message != nullptr ? message : "(no message)");
}

[[noreturn]] void on_error(const char* message) {
  std::fprintf(stderr, "impctl: error: MuJoCo: %s\n", message != nullptr ? message : "(no message)");
  std::fflush(stderr);
  std::exit(EXIT_FAILURE);
}

}  // namespace

void route_mujoco_messages() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_warning = on_warning;
    mju_user_error = on_error;
  });
}

void print_note_once(const std::string& note) {
  static std::mutex mutex;
  static std::set<std::string> printed;
  const std::lock_guard<std::mutex> lock(mutex);
  if (printed.size() < 1000 && !printed.insert(note).second) return;
  std::fprintf(stderr, "impctl: note: %s\n", note.c_str());
}

WarningCollector::WarningCollector() : outer_(t_collector) { t_collector = this; }

WarningCollector::~WarningCollector() { t_collector = outer_; }

void WarningCollector::add(const char* message) {
  if (text_.size() >= kMaxCollected) return;
  if (!text_.empty()) text_ += "; ";
  text_ += message != nullptr ? message : "(no message)";
  if (text_.size() > kMaxCollected) text_.resize(kMaxCollected);
}

}  // namespace impctl::mujoco::detail
