/*
** bendmodes.c: prints the discrete bending energy's stiffness per mode,
** D(l) = the mean over m = -l..l of D(l, m) (tests/bendmodes.h), on the
** icosphere of subdivision nu, for l = 2..lmax:
**   tt_bendmodes [nu = 16] [lmax = 12]
** One line per l: l, D(l), the smallest and largest D(l, m). The
** validation script (scripts/validate.lua) reads it to show how much of
** the fluctuation spectrum's departure from Helfrich's is the mesh's.
*/
#include "bendmodes.h"
#include "status.h"

#include <stdio.h>
#include <stdlib.h>

int main(int argc, char **argv) {
  int nu = argc > 1 ? atoi(argv[1]) : 16, lmax = argc > 2 ? atoi(argv[2]) : 12;
  if (nu < 1 || nu > 200 || lmax < 2 || lmax > 64) {
    fprintf(stderr, "usage: tt_bendmodes [nu in 1..200] [lmax in 2..64]\n");
    return 2;
  }
  printf("# nu %d: l, D(l) (mean over m), min and max over m\n", nu);
  for (int l = 2; l <= lmax; l++) {
    int n = 2 * l + 1, ls[129], ms[129];
    double d[129];
    for (int k = 0; k < n; k++) {
      ls[k] = l;
      ms[k] = k - l;
    }
    int st = tt_bend_stiffness(nu, ls, ms, n, d);
    if (st != TT_OK) {
      fprintf(stderr, "tt_bendmodes: %s\n", tt_strerror(st));
      return 1;
    }
    double sum = 0, lo = d[0], hi = d[0];
    for (int k = 0; k < n; k++) {
      sum += d[k];
      if (d[k] < lo) lo = d[k];
      if (d[k] > hi) hi = d[k];
    }
    printf("%d %.6f %.6f %.6f\n", l, sum / n, lo, hi);
  }
  return 0;
}
