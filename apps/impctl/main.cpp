// impctl: the command-line front end of the impctl library.

#include <unistd.h>

#include <cstdio>

#include "cli.hpp"

int main(int argc, char** argv) {
  // stdout to a file or a device: one large buffer, so that a failing write (a full disk) is
  // usually met at the final flush, where finish_stdout() can name its reason (glibc ignores
  // setvbuf's size unless it is given the buffer itself)
  static char stdout_buffer[1 << 20];
  if (::isatty(STDOUT_FILENO) == 0) std::setvbuf(stdout, stdout_buffer, _IOFBF, sizeof stdout_buffer);
  return impctl::app::run_cli(argc, argv);
}
