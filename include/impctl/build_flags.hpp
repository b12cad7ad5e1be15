#pragma once
// How the code a program runs was compiled: with optimisation or not.
//
// An inline function or a function template used in two translation units is one weak (COMDAT)
// definition in the linked program, the first the linker meets, whatever flags each unit had.
// impctl's test programs compile their own code at -O0 under the sanitizers and the libraries at
// -O2 (tests/CMakeLists.txt); they link the libraries' objects ahead of their own, so that the
// copies the program calls, the libraries' calls included, are the optimised ones. These two
// functions let a test check that: in such a program they agree.

namespace impctl {

/// Whether the copy of this inline function that the calling program links was compiled with
/// optimisation (__OPTIMIZE__). The core library keeps a copy of its own (src/build_flags.cpp).
[[gnu::noinline]] inline bool linked_inline_copy_is_optimized() noexcept {
#ifdef __OPTIMIZE__
  return true;
#else
  return false;
#endif
}

/// Whether the core library was compiled with optimisation (one definition, src/build_flags.cpp).
bool core_is_optimized() noexcept;

}  // namespace impctl
