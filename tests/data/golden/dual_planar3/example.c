/* generated from codegen/templates/c/example.c.j2, do not edit */
/*
 * Example: dual_planar3_E at one state.
 * Build with `make` (or CMake) and run build/example.
 */
#include <stdio.h>

#include "dual_planar3.h"

int main(void)
{
  const double xc[3] = {0.1, 0.2, 0.3};
  const double q[6] = {0.15, 0.25, 0.35, 0.45, 0.55, 0.65};
  double E[18];
  int i;

  if (dual_planar3_E(xc, q, E) != 0) {
    fprintf(stderr, "dual_planar3_E failed\n");
    return 1;
  }
  for (i = 0; i < 18; ++i) {
    printf("E[%d] = %.17g\n", i, E[i]);
  }
  return 0;
}
