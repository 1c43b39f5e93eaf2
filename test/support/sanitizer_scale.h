// Sanitizer builds run the model and the plants 10-20x slower. Long behavioural tests do less work
// there: memory and undefined-behaviour errors show up in the first steps, and the plain build
// (tools/test) checks the full behaviour with the full counts.
#pragma once

namespace biped::test {

#ifdef BIPED_SANITIZER_BUILD
inline constexpr bool kSanitizerBuild = true;
#else
inline constexpr bool kSanitizerBuild = false;
#endif

// n in the plain build; n / divisor, but at least `minimum`, in a sanitizer build.
constexpr int scaledCount(int n, int minimum, int divisor = 5) {
  return !kSanitizerBuild ? n : (n / divisor > minimum ? n / divisor : minimum);
}

}  // namespace biped::test
