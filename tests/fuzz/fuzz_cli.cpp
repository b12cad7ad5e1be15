// libFuzzer target: the command line itself, through run_cli (cli.hpp), the function main()
// calls. An input is a first line of arguments (split at spaces) and, after it, a config text
// written to a file that the argument "@config" names. Checked: the exit status is 0, 2 or 3;
// 1 (an internal error, an exception that escaped) aborts, and the fuzzer reports it.
//
// Kept to what a fuzzer can run many times a second and safely: the commands analyze, paper,
// parameters, robot and simulate (not sweep: a thread pool and a file per input), simulations
// cut to 20 ms of 1e-4 s plant steps (the last --set wins), no --csv (it would write where the
// input says), and every argument with a '/' replaced by the config file's path unless it names
// a file of the source tree's models/ or configs/ (the replay runs there); stdout goes to
// /dev/null, stderr stays (the commands' own messages, and this target's report).
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli.hpp"

namespace {

bool allowed_command(const std::string& c) {
  return c == "analyze" || c == "paper" || c == "parameters" || c == "robot" || c == "simulate";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0 || size > 8192) return 0;
  static const bool quiet = std::freopen("/dev/null", "w", stdout) != nullptr;
  (void)quiet;
  static const std::string config =
      (std::filesystem::temp_directory_path() / ("impctl_fuzz_cli_" + std::to_string(::getpid()) + ".yaml")).string();
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::size_t nl = input.find('\n');
  std::ofstream(config, std::ios::binary | std::ios::trunc) << (nl == std::string::npos ? "" : input.substr(nl + 1));

  std::vector<std::string> args{"impctl"};
  std::istringstream line(input.substr(0, nl));
  for (std::string a; line >> a;) {
    if (a == "--csv") {
      std::string skipped;
      line >> skipped;
      continue;
    }
    const bool shipped = (a.rfind("models/", 0) == 0 || a.rfind("configs/", 0) == 0) && a.find("..") == std::string::npos;
    if (a == "@config" || (a.find('/') != std::string::npos && !shipped)) a = config;
    if (a.size() > 256 || args.size() > 32) return 0;
    args.push_back(a);
  }
  if (args.size() < 2 || !allowed_command(args[1])) return 0;
  if (args[1] == "simulate") {
    for (const char* cap : {"--set", "simulation.duration=0.02", "--set", "simulation.plant_step=1e-4"}) args.emplace_back(cap);
  }
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int status = impctl::app::run_cli(static_cast<int>(args.size()), argv.data());
  std::filesystem::remove(config);
  if (status != 0 && status != 2 && status != 3) {
    std::string command;
    for (const auto& a : args) command += a + " ";
    std::fprintf(stderr, "impctl fuzz: exit status %d (1: an internal error) for: %s\n", status, command.c_str());
    std::abort();
  }
  return 0;
}
