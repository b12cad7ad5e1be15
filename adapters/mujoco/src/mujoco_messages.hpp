#pragma once
// MuJoCo's own messages, routed into impctl's. Left alone, MuJoCo 2.2.2 prints a warning to
// stdout and appends it to MUJOCO_LOG.TXT in the working directory (the user's folder), and on
// an error does the same and exits. Here its callbacks (mju_user_warning, mju_user_error) are
// set once, before the first model is loaded:
// - a warning raised while a WarningCollector is alive on the same thread (a model being loaded)
//   is kept by it, for the load to report beside its own error or as its warning;
// - any other warning goes to stderr as "impctl: warning: MuJoCo: <message>";
// - an error goes to stderr as "impctl: error: MuJoCo: <message>" and ends the process with
//   status 1, as MuJoCo's default does (MuJoCo does not expect its error callback to return).
// Nothing is written to a file.

#include <string>

namespace impctl::mujoco::detail {

/// Sets MuJoCo's callbacks (once; thread-safe). Every entry point that loads a model calls it.
void route_mujoco_messages();

/// "impctl: note: <note>" on stderr, once per process for the same text (a robot file read for
/// the controllers' model and again for the plant says what was left out of it once)
void print_note_once(const std::string& note);

/// Keeps the MuJoCo warnings raised on this thread while it is alive (nested: the innermost keeps them).
class WarningCollector {
 public:
  WarningCollector();
  ~WarningCollector();
  WarningCollector(const WarningCollector&) = delete;
  WarningCollector& operator=(const WarningCollector&) = delete;
  /// the warnings so far, "; "-separated ("" : none); at most about 2000 characters
  const std::string& text() const { return text_; }
  void add(const char* message);

 private:
  WarningCollector* outer_;
  std::string text_;
};

}  // namespace impctl::mujoco::detail
