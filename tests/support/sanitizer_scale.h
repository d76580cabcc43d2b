#pragma once
// Bounds on elapsed time in tests (a UI-thread stall, how soon a cancel lands): sanitizer builds
// (SV_SANITIZE, cmake/warnings.cmake) run the project's code several times slower, so there such a
// bound is multiplied by kSanitizerTimeScale. The normal build keeps every bound as written (1).
// Nothing but elapsed-time bounds may be scaled.
namespace sv::test {

#if defined(SV_SANITIZER_BUILD) && defined(__SANITIZE_THREAD__)
inline constexpr double kSanitizerTimeScale = 10.0;
#elif defined(SV_SANITIZER_BUILD)
inline constexpr double kSanitizerTimeScale = 4.0;
#else
inline constexpr double kSanitizerTimeScale = 1.0;
#endif

}  // namespace sv::test
