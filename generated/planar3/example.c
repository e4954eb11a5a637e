/* generated from codegen/templates/c/example.c.j2, do not edit */
/*
 * Example: planar3_inverse_dynamics at one state with the nominal parameters.
 * Build with `make` (or CMake) and run build/example.
 */
#include <stdio.h>

#include "planar3.h"

int main(void)
{
  const double q[3] = {0.1, 0.2, 0.3};
  const double qd[3] = {0.15, 0.25, 0.35};
  const double qdd[3] = {0.2, 0.3, 0.4};
  double tau[3];
  int i;

  if (planar3_inverse_dynamics(q, qd, qdd, planar3_nominal_theta, tau) != 0) {
    fprintf(stderr, "planar3_inverse_dynamics failed\n");
    return 1;
  }
  for (i = 0; i < 3; ++i) {
    printf("tau[%d] = %.17g\n", i, tau[i]);
  }
  return 0;
}
