/* Small things every tool needs the same way, in one place: pi (which
 * <math.h> hides under -D_POSIX_C_SOURCE) and splitmix64, the seeded
 * generator whose numbers are the same on every machine (no libc rand). */
#ifndef SKOG_TOOL_UTIL_H
#define SKOG_TOOL_UTIL_H

#include <stdint.h>

#define TOOL_PI 3.14159265358979323846

/* The next number of the splitmix64 sequence of *state. */
static inline uint64_t tool_splitmix64(uint64_t *state) {
  uint64_t z = (*state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

#endif
