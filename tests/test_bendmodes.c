/*
** test_bendmodes.c: the discrete bending energy against the second
** variation of the Helfrich energy of a sphere (docs/validation.md,
** section 1). A sphere of radius R deformed to r = R (1 + a Y_lm), Y_lm a
** real orthonormal spherical harmonic, has
**     E - E_sphere = kappa/2 a^2 (l - 1) l (l + 1) (l + 2) + O(a^3)
** whatever R (Helfrich E = kappa/2 int (c1 + c2)^2 dA; the l = 0 and 1
** parts of the second variation vanish by scale and translation
** invariance). The symmetric second difference in a removes the odd
** orders. On a geodesic icosphere the discrete energy falls short of it
** by a fraction D(l) - 1 that shrinks as 1/N (second order in the edge
** length): these tests check that order and that the Richardson limit of
** two refinements is the continuum value, which a wrong factor in the
** energy or the curvature would miss by far more than the tolerance.
*/
#include "test.h"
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
static int stiffness(int nu, const int *l, const int *m, int n, double *d) {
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

int test_bend_modes(void) {
  enum { NM = 6 };
  const int l[NM] = {2, 3, 4, 6, 8, 8}, m[NM] = {0, -3, 2, 5, 0, -8};
  double d16[NM], d32[NM];
  ASSERT_OK(stiffness(16, l, m, NM, d16)); /* N = 2562 */
  ASSERT_OK(stiffness(32, l, m, NM, d32)); /* N = 10242 */
  for (int k = 0; k < NM; k++) {
    double s16 = 1 - d16[k], s32 = 1 - d32[k];
    /* softer than the continuum, by under 2% at N = 10242 for l <= 8 */
    ASSERT(s32 > 0 && s32 < 0.02);
    /* second order: halving the edge divides the shortfall by 4; allowed
    ** 3 to 5 (the next order and the icosphere's uneven edges) */
    ASSERT(s16 / s32 > 3.0 && s16 / s32 < 5.0);
    /* the Richardson limit is the continuum's second variation; 0.3% is
    ** about the square of the N = 10242 shortfall, the size of the next
    ** order */
    ASSERT_NEAR(d32[k] + (d32[k] - d16[k]) / 3, 1.0, 3e-3);
  }
  return 0;
}
