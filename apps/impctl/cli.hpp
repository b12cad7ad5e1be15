#pragma once
// The whole command line as one function: main() calls it, and so does the command-line fuzz
// target (tests/fuzz/fuzz_cli.cpp), so that both take exactly the same path.

namespace impctl::app {

/// Parses argv, runs the command and returns the exit status: 0 success, 2 bad input, 3 an
/// output could not be written, 1 an internal error (a bug: the fuzz target reports it).
int run_cli(int argc, char** argv);

}  // namespace impctl::app
