#pragma once
// Outputs that are written whole or not at all, and stdout checked at exit.
//
// A regular file (or a new one) is written to a temporary file beside it, flushed, synced and
// renamed over the requested name only by commit(): a full disk, an I/O error or an interrupted
// run leaves no partial file under the requested name, and the destructor removes the
// temporary one. A device, a FIFO or a terminal (/dev/full, /dev/stdout, a named pipe) is
// written in place: renaming over it would replace it. Every failure is kept with its reason
// (strerror) and reported by error(); the app then exits with kExitWriteFailed.

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "impctl/param_error.hpp"

namespace impctl::app {

class OutputFile {
 public:
  /// Opens `path` (the temporary file beside it, for a regular file); error() says why not.
  explicit OutputFile(std::string path);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  /// Appends `text` (buffered); false once any write has failed.
  bool write(std::string_view text);
  /// Flushes, syncs, closes and renames into place; "" or why not (then nothing is left under
  /// the requested name that was not there before, and no temporary file).
  std::string commit();
  /// "" while every step has succeeded, else the first failure's reason
  const std::string& error() const { return error_; }
  const std::string& path() const { return path_; }

 private:
  bool flush_buffer();
  void fail(const std::string& what, int err);

  std::string path_;
  std::string temp_;  ///< empty when writing in place
  int fd_ = -1;
  std::string buffer_;
  std::string error_;
  bool committed_ = false;
};

/// An output (field, path) that is the same file as one of the run's inputs (field, path), by
/// device and inode (a second name or a link is the same file), is an error naming both: writing
/// it would replace the user's config, model or points with the output. Empty paths are skipped.
using NamedPaths = std::vector<std::pair<std::string, std::string>>;
void refuse_outputs_over_inputs(const NamedPaths& outputs, const NamedPaths& inputs, ParamErrors& errors);

/// Writes `content` to `path` through an OutputFile; "" or why not.
std::string write_whole_file(const std::string& path, std::string_view content);

/// At exit: flushes stdout and checks that everything printed reached it. Returns `status`
/// when it did; kExitWriteFailed with a message on stderr when it did not (a full disk, an I/O
/// error); and 128 + SIGPIPE, quietly, when the reader has gone (`impctl ... | head`), as a
/// process killed by SIGPIPE would.
int finish_stdout(int status);

}  // namespace impctl::app
