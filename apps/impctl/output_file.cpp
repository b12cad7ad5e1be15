#include "output_file.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>

#include "output.hpp"

namespace impctl::app {

namespace {

constexpr std::size_t kBufferBytes = 1 << 16;

// a path that exists and is not a regular file (a device, a FIFO, a socket, a terminal)
bool is_special_file(const std::string& path) {
  struct stat st{};
  return ::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode);
}

}  // namespace

void refuse_outputs_over_inputs(const NamedPaths& outputs, const NamedPaths& inputs, ParamErrors& errors) {
  for (const auto& [out_field, out_path] : outputs) {
    struct stat out{};
    if (out_path.empty() || ::stat(out_path.c_str(), &out) != 0 || !S_ISREG(out.st_mode)) continue;
    for (const auto& [in_field, in_path] : inputs) {
      struct stat in{};
      if (in_path.empty() || ::stat(in_path.c_str(), &in) != 0) continue;
      if (in.st_dev == out.st_dev && in.st_ino == out.st_ino) {
        errors.push_back({out_field, "'" + out_path + "'",
                          "must not be the run's input " + in_field + " ('" + in_path +
                              "'): writing it would replace that file; name another output"});
        break;
      }
    }
  }
}

OutputFile::OutputFile(std::string path) : path_(std::move(path)) {
  buffer_.reserve(kBufferBytes);
  if (is_special_file(path_)) {
    fd_ = ::open(path_.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd_ < 0) fail("cannot be opened for writing", errno);
    return;
  }
  temp_ = path_ + ".part-XXXXXX";
  fd_ = ::mkostemp(temp_.data(), O_CLOEXEC);
  if (fd_ < 0) {
    const int err = errno;
    temp_.clear();
    fail("cannot be created (a temporary file beside it could not be made)", err);
    return;
  }
  ::fchmod(fd_, 0644);  // mkstemp makes 0600; an output is for everyone to read
}

OutputFile::~OutputFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!temp_.empty() && !committed_) ::unlink(temp_.c_str());
}

void OutputFile::fail(const std::string& what, int err) {
  if (error_.empty()) error_ = what + ": " + std::strerror(err);
}

bool OutputFile::flush_buffer() {
  const char* data = buffer_.data();
  std::size_t left = buffer_.size();
  while (left > 0 && error_.empty()) {
    const ssize_t n = ::write(fd_, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("could not be written", errno);
      break;
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  buffer_.clear();
  return error_.empty();
}

bool OutputFile::write(std::string_view text) {
  if (!error_.empty() || fd_ < 0) return false;
  if (buffer_.size() + text.size() > kBufferBytes && !flush_buffer()) return false;
  if (text.size() >= kBufferBytes) {
    buffer_.assign(text);
    return flush_buffer();
  }
  buffer_.append(text);
  return true;
}

std::string OutputFile::commit() {
  if (error_.empty() && fd_ >= 0) flush_buffer();
  if (error_.empty() && !temp_.empty() && ::fsync(fd_) != 0) fail("could not be written (sync)", errno);
  if (fd_ >= 0) {
    if (::close(fd_) != 0) fail("could not be written (close)", errno);
    fd_ = -1;
  }
  if (error_.empty() && !temp_.empty()) {
    if (std::rename(temp_.c_str(), path_.c_str()) != 0) {
      fail("could not be put in place (renaming " + temp_ + ")", errno);
    } else {
      committed_ = true;
    }
  }
  if (!error_.empty() && !temp_.empty() && !committed_) ::unlink(temp_.c_str());
  return error_;
}

std::string write_whole_file(const std::string& path, std::string_view content) {
  OutputFile out(path);
  out.write(content);
  return out.commit();
}

int finish_stdout(int status) {
  // std::cout writes through stdout's buffer (synced with stdio): its flush is the last write,
  // and the errno it leaves is the reason
  errno = 0;
  std::cout.flush();
  int err = errno;
  if (std::fflush(stdout) != 0 && err == 0) err = errno;
  const bool failed = std::ferror(stdout) != 0 || std::cout.fail();
  if (!failed) return status;
  // an earlier write's errno is gone; a pipe whose reader has gone says so (POLLERR on its
  // write end), which is the case to keep quiet
  struct stat st{};
  if (err == 0 && ::fstat(STDOUT_FILENO, &st) == 0 && S_ISFIFO(st.st_mode)) {
    struct pollfd p{STDOUT_FILENO, POLLOUT, 0};
    if (::poll(&p, 1, 0) == 1 && (p.revents & POLLERR) != 0) err = EPIPE;
  }
  if (err == EPIPE) return 128 + SIGPIPE;  // the reader has gone: quietly, as SIGPIPE would
  // errno names the reason when the failing write was this last flush; an earlier one's is gone
  std::cerr << "impctl: error: stdout could not be written: "
            << (err != 0 ? std::strerror(err) : "a write failed (a full disk, an I/O error)") << "\n";
  return kExitWriteFailed;
}

}  // namespace impctl::app
