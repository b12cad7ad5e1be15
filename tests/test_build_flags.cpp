// The test programs run the libraries' optimised code, not their own unoptimised copies of it
// (tests/CMakeLists.txt: impctl_test_program). Under the sanitizers this program's own code is
// compiled at -O0: had it been linked ahead of the libraries, its copies of every inline function
// and template the two share would be the program's, also for the libraries' own calls (the
// Panda's runs took seven times longer).
#include <gtest/gtest.h>

#include "impctl/build_flags.hpp"

namespace impctl {
namespace {

TEST(BuildFlags, TheProgramCallsTheLibrarysCopiesOfSharedInlineFunctions) {
  // the copy the program calls is compiled as the core is (both optimised, or in a Debug build
  // neither), whatever this file's own level
  EXPECT_EQ(linked_inline_copy_is_optimized(), core_is_optimized())
      << "the program links its own copy of an inline function the core also has, compiled at "
         "another level: the libraries' objects are not linked ahead of the program's (impctl_test_program)";
}

}  // namespace
}  // namespace impctl
