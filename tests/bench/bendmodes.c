/*
** bendmodes.c: prints the discrete bending energy's stiffness per mode,
** D(l) = the mean over m = -l..l of D(l, m) (tests/bendmodes.h), for
** l = 2..lmax, on the icosphere of subdivision nu or on the meshes of
** checkpoints (each laid on a sphere, its connectivity and angular
** positions kept; D(l) is then the mean over the files too):
**   tt_bendmodes [nu = 16] [lmax = 12]
**   tt_bendmodes --checkpoint lmax FILE...
** One line per l: l, D(l), the smallest and largest D(l, m). The
** validation script (scripts/validate.lua) reads it to show how much of
** the fluctuation spectrum's departure from Helfrich's is the mesh's.
*/
#include "bendmodes.h"
#include "sim.h"
#include "status.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { LMAX = 64 };

/* accumulates D(l, m) of one mesh (s) or of the icosphere nu (s NULL) */
static int add(tt_sim *s, int nu, int lmax, double *sum, double *lo, double *hi) {
  for (int l = 2; l <= lmax; l++) {
    int n = 2 * l + 1, ls[2 * LMAX + 1], ms[2 * LMAX + 1];
    double d[2 * LMAX + 1];
    for (int k = 0; k < n; k++) {
      ls[k] = l;
      ms[k] = k - l;
    }
    int st = s ? tt_bend_stiffness_sim(s, ls, ms, n, d) : tt_bend_stiffness(nu, ls, ms, n, d);
    if (st != TT_OK) return st;
    for (int k = 0; k < n; k++) {
      sum[l] += d[k] / n;
      if (d[k] < lo[l]) lo[l] = d[k];
      if (d[k] > hi[l]) hi[l] = d[k];
    }
  }
  return TT_OK;
}

int main(int argc, char **argv) {
  double sum[LMAX + 1] = {0}, lo[LMAX + 1], hi[LMAX + 1];
  for (int l = 0; l <= LMAX; l++) {
    lo[l] = 1e300;
    hi[l] = -1e300;
  }
  int lmax, nfiles = 1, st;
  if (argc > 1 && strcmp(argv[1], "--checkpoint") == 0) {
    lmax = argc > 2 ? atoi(argv[2]) : 0;
    nfiles = argc - 3;
    if (lmax < 2 || lmax > LMAX || nfiles < 1) {
      fprintf(stderr, "usage: tt_bendmodes --checkpoint lmax(2..%d) FILE...\n", LMAX);
      return 2;
    }
    printf("# %d checkpoint(s) laid on a sphere: l, D(l) (mean over m and files), min and max\n",
           nfiles);
    for (int f = 0; f < nfiles; f++) {
      char msg[256] = "";
      tt_sim *s;
      void *extra = NULL;
      size_t nextra = 0;
      st = tt_checkpoint_load(argv[3 + f], &s, &extra, &nextra, msg, sizeof msg);
      if (st != TT_OK) {
        fprintf(stderr, "tt_bendmodes: %s: %s\n", argv[3 + f], msg[0] ? msg : tt_strerror(st));
        return 1;
      }
      st = add(s, 0, lmax, sum, lo, hi);
      free(extra);
      tt_sim_free(s);
      if (st != TT_OK) {
        fprintf(stderr, "tt_bendmodes: %s: %s\n", argv[3 + f], tt_strerror(st));
        return 1;
      }
    }
  } else {
    int nu = argc > 1 ? atoi(argv[1]) : 16;
    lmax = argc > 2 ? atoi(argv[2]) : 12;
    if (nu < 1 || nu > 200 || lmax < 2 || lmax > LMAX) {
      fprintf(stderr, "usage: tt_bendmodes [nu in 1..200] [lmax in 2..%d]\n", LMAX);
      return 2;
    }
    printf("# nu %d: l, D(l) (mean over m), min and max over m\n", nu);
    if ((st = add(NULL, nu, lmax, sum, lo, hi)) != TT_OK) {
      fprintf(stderr, "tt_bendmodes: %s\n", tt_strerror(st));
      return 1;
    }
  }
  for (int l = 2; l <= lmax; l++) printf("%d %.6f %.6f %.6f\n", l, sum[l] / nfiles, lo[l], hi[l]);
  return 0;
}
