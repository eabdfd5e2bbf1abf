/* Prints dc_lever_arm (include/demcontact.h, inline) for a grid of radii
   and overlaps: each line the bits of radius, overlap and the lever arm, in
   hex, for tests/c_abi.rs to compare with the core's formula (src/pair.rs)
   bit for bit. */
#include <demcontact.h>
#include <inttypes.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

static uint64_t bits(double x) {
  uint64_t b;
  memcpy(&b, &x, sizeof b);
  return b;
}

int main(void) {
  const double v[] = {0.0, 5e-324, 1e-12, 8.1e-6, 3.7e-4, 0.001, 0.0025, 0.0125, 0.1, 0.3333333333333333, 0.5, 1.0,
                      2.5, 7.0, 1e3, 1e9, INFINITY, -0.02, 1.7976931348623157e308};
  const size_t n = sizeof v / sizeof v[0];
  for (size_t a = 0; a < n; ++a)
    for (size_t b = 0; b < n; ++b) {
      /* a volatile result, so that the compiler evaluates the call here as
         a host's loop would, not at compile time */
      volatile double radius = v[a], overlap = v[b];
      const double lever = dc_lever_arm(radius, overlap);
      printf("%016" PRIx64 " %016" PRIx64 " %016" PRIx64 "\n", bits(radius), bits(overlap), bits(lever));
    }
  return 0;
}
