#include "impctl/build_flags.hpp"

namespace impctl {

namespace {
// the address taken keeps this unit's (the library's) copy of the inline function in its object
[[gnu::used]] bool (*const kLibraryCopy)() noexcept = &linked_inline_copy_is_optimized;
}  // namespace

bool core_is_optimized() noexcept {
#ifdef __OPTIMIZE__
  return true;
#else
  return false;
#endif
}

}  // namespace impctl
