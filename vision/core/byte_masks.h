#pragma once
// Which of sixteen bytes are non-zero, one bit each: whole-image passes over masks and edge images
// skip sixteen empty pixels with one test (SSE2 where it is there, a loop elsewhere).
#include <cstdint>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace sv::vision {

// Bit k (0..15) is set where p[k] != 0. p needs 16 readable bytes.
inline unsigned NonZeroBytes16(const uint8_t* p) {
#if defined(__SSE2__)
  const __m128i zero = _mm_cmpeq_epi8(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p)), _mm_setzero_si128());
  return ~static_cast<unsigned>(_mm_movemask_epi8(zero)) & 0xFFFFu;
#else
  unsigned bits = 0;
  for (int k = 0; k < 16; ++k) bits |= (p[k] != 0 ? 1u : 0u) << k;
  return bits;
#endif
}

}  // namespace sv::vision
