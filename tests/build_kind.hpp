#pragma once
// Which build a test runs in, for the few property tests whose random cases are counted in
// millions. Under the sanitizers (IMPCTL_SANITIZED_BUILD, the sanitizer build's tests) they draw
// a tenth as many: AddressSanitizer and UBSan look for memory and undefined-behaviour faults
// along the code paths, which a tenth of the cases still covers many times over (every
// injected kind hundreds of times), while the release build draws them all. Every test still
// runs in both builds.

namespace impctl::test {

#ifdef IMPCTL_SANITIZED_BUILD
inline constexpr bool kSanitizedBuild = true;
#else
inline constexpr bool kSanitizedBuild = false;
#endif

/// n random cases in the release build, n / 10 under the sanitizers
constexpr long cases_for_this_build(long n) { return kSanitizedBuild ? n / 10 : n; }

}  // namespace impctl::test
