#pragma once
// Integers read from files: a number parsed as a double must be checked before it becomes an
// integer, since converting a double outside the integer type's range (or inf, or NaN) is undefined
// behaviour.
#include <cmath>
#include <cstdint>

namespace sv::vision {

inline constexpr int64_t kMaxExactInteger = int64_t{1} << 53;  // beyond it, not every integer is a double
inline constexpr int64_t kMaxInt = 2147483647;

// Whether `v` is a whole number in [min, max] (false for inf and NaN).
inline bool IsWholeNumberIn(double v, double min, double max) { return v >= min && v <= max && v == std::floor(v); }

}  // namespace sv::vision
