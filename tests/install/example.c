/* example.c: a program built against the installed kernel library with
** `cc example.c $(pkg-config --cflags --libs tentacle)` (tests/install/
** run.sh). A fluid icosphere with bending only: its energy is 8 pi kappa
** for a smooth sphere whatever its radius; the discrete one at nu = 6
** (362 vertices) is within 5%. Checks the status codes too. */
#include <tentacle/tentacle.h>

#include <math.h>
#include <stdio.h>

int main(void) {
  tt_mesh *m = NULL;
  double radius = 0;
  int st = tt_build_icosphere(0, &m, &radius);
  if (st != TT_EINVAL) {
    fprintf(stderr, "nu = 0: expected TT_EINVAL, got %d\n", st);
    return 1;
  }
  if ((st = tt_build_icosphere(6, &m, &radius)) != TT_OK) {
    fprintf(stderr, "icosphere: %s\n", tt_strerror(st));
    return 1;
  }
  tt_sim *s = NULL;
  if ((st = tt_sim_new(m, 7, &s)) != TT_OK) {
    fprintf(stderr, "sim: %s\n", tt_strerror(st));
    return 1;
  }
  double e0 = tt_sim_energy(s),
         smooth = 8 * 3.14159265358979323846 * 10; /* kappa = 10, the default */
  if (tt_sim_run(s, 20, 0, NULL) != 20) {
    fprintf(stderr, "sweeps: fewer than 20\n");
    return 1;
  }
  double e1 = tt_sim_energy(s);
  printf("energy: %.6f kT at the start (8 pi kappa = %.6f), %.6f after 20 sweeps\n", e0, smooth,
         e1);
  tt_sim_free(s);
  return fabs(e0 - smooth) < 0.05 * smooth && isfinite(e1) && e1 > 0 ? 0 : 1;
}
