/* Prints dc_pair_set_bodies (include/demcontact.h, inline) for a grid of
   radii and masses: each line the bits of radius_i mass_i radius_j mass_j
   and of the R* and m* it set, in hex, for tests/c_abi.rs to compare with
   the core's formula (src/pair.rs) bit for bit; where no argument is
   infinite, then the R* and m* of dc_pair_set_spheres. */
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
  const double v[] = {1e-6, 3.7e-4, 0.001, 0.0125, 0.1, 0.3333333333333333, 0.5, 1.0, 2.5, 7.0, 1e3,
                      1e9, INFINITY, -0.02, -1.5, 5e-324, 1.7976931348623157e308};
  const size_t n = sizeof v / sizeof v[0];
  for (size_t a = 0; a < n; ++a)
    for (size_t b = 0; b < n; ++b) {
      if (isinf(v[a]) && isinf(v[b])) continue;
      dc_pair p;
      memset(&p, 0, sizeof p);
      /* radius and mass from the same grid, crossed: (a, b) and (b, a) */
      dc_pair_set_bodies(&p, v[a], v[b], v[b], v[a]);
      printf("%016" PRIx64 " %016" PRIx64 " %016" PRIx64 " %016" PRIx64 " %016" PRIx64 " %016" PRIx64,
             bits(v[a]), bits(v[b]), bits(v[b]), bits(v[a]), bits(p.effective_radius), bits(p.effective_mass));
      /* two finite bodies: also dc_pair_set_spheres (the setter without
         the tests for infinite values) */
      if (!isinf(v[a]) && !isinf(v[b])) {
        dc_pair s;
        memset(&s, 0, sizeof s);
        dc_pair_set_spheres(&s, v[a], v[b], v[b], v[a]);
        printf(" %016" PRIx64 " %016" PRIx64, bits(s.effective_radius), bits(s.effective_mass));
      }
      printf("\n");
    }
  return 0;
}
