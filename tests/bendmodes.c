/*
** bendmodes.c: the discrete bending energy's stiffness per spherical
** harmonic (bendmodes.h), for the unit test test_bendmodes.c and the
** program tt_bendmodes (tests/bench/bendmodes.c).
*/
#include "bendmodes.h"

#include "build.h"
#include "energy.h"
#include "mesh.h"
#include "sim.h"
#include "status.h"

#include <gsl/gsl_sf_legendre.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* real orthonormal Y_lm: sqrt(2) N P_l^|m| cos(m phi) for m > 0, sin for m < 0 */
static double ylm(int l, int m, double th, double ph) {
  int am = abs(m);
  double p = gsl_sf_legendre_sphPlm(l, am, cos(th));
  if (m == 0) return p;
  return sqrt(2.0) * p * (m > 0 ? cos(am * ph) : sin(am * ph));
}

static double bend_energy(tt_sim *s) {
  double e[TT_NENERGY];
  tt_sim_refresh(s);
  if (tt_energy_full(s, e) != TT_OK) return NAN;
  return e[TT_E_BEND];
}

/* D(l, m) on the icosphere of subdivision nu: the discrete energy's second
** difference in a over the continuum value */
int tt_bend_stiffness(int nu, const int *l, const int *m, int n, double *d) {
  tt_mesh *mesh;
  tt_sim *s;
  double radius;
  int st = tt_build_icosphere(nu, &mesh, &radius);
  if (st != TT_OK) return st;
  if ((st = tt_sim_new(mesh, 1, &s)) != TT_OK) return st;
  int nv = s->m->nv;
  double kappa = s->kappa[0], a = 1e-3;
  double *x0 = malloc(sizeof(double) * 3 * (size_t)nv);
  if (!x0) {
    tt_sim_free(s);
    return TT_ENOMEM;
  }
  memcpy(x0, s->m->x, sizeof(double) * 3 * (size_t)nv);
  double e0 = bend_energy(s);
  for (int k = 0; k < n; k++) {
    double e[2];
    for (int sg = 0; sg < 2; sg++) {
      double amp = sg ? -a : a;
      for (int i = 0; i < nv; i++) {
        const double *p = x0 + 3 * i;
        double r = sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
        double f = 1 + amp * ylm(l[k], m[k], acos(p[2] / r), atan2(p[1], p[0]));
        for (int c = 0; c < 3; c++) s->m->x[3 * i + c] = p[c] * f;
      }
      e[sg] = bend_energy(s);
    }
    double cont = 0.5 * kappa * a * a * (l[k] - 1) * l[k] * (l[k] + 1) * (l[k] + 2);
    d[k] = (0.5 * (e[0] + e[1]) - e0) / cont;
  }
  free(x0);
  tt_sim_free(s);
  return TT_OK;
}
