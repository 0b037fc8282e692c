/*
** test_api.c: the rules the public header's setters keep
** (tentacle/tentacle.h): an activity-zone vertex's c_perp belongs to the
** activity (TT_EOWNED, nothing changed), the activity's c_perp reaches an
** active vertex at once with the energy kept exact; and the graph rings
** and head patterns on an icosphere, whose corner vertices (degree 5)
** have exactly 5 k vertices at graph distance k < nu.
*/
#include "test.h"
#include "activity.h"
#include "fixtures.h"
#include "sim.h"
#include "status.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

int test_api_c_perp_owned(void) {
  tt_sim *s;
  ASSERT_OK(fx_sphere(4, 7, TT_TERM_ANISO, (fx_coef){10, 20, 30, 0, 0}, &s));
  int nv = tt_sim_nv(s), zone[3] = {0, 1, 2};
  unsigned char *in = calloc((size_t)nv, 1);
  ASSERT(in);
  tt_vertex_values p;
  memset(&p, 0, sizeof p);
  p.has = TT_SET_C_PERP_ON; /* without an activity: refused */
  in[1] = 1;
  ASSERT(tt_sim_set_vertices(s, in, &p) == TT_EINVAL);
  tt_activity *a;
  ASSERT_OK(tt_activity_new(s, zone, 3, &a));
  ASSERT_OK(tt_sim_set_activity(s, a));
  ASSERT_OK(tt_activity_set(s, 1, 1));
  /* c_perp (and kappa) on vertices 1 (in the zone) and 5 (not): refused */
  in[1] = in[5] = 1;
  memset(&p, 0, sizeof p);
  p.has = TT_SET_PARAM(TT_PARAM_KAPPA) | TT_SET_PARAM(TT_PARAM_CPERP);
  p.value[TT_PARAM_KAPPA] = 3;
  p.value[TT_PARAM_CPERP] = 0.5;
  ASSERT(tt_sim_set_vertices(s, in, &p) == TT_EOWNED);
  ASSERT(tt_sim_param(s, TT_PARAM_KAPPA, 5) == 10 && tt_sim_param(s, TT_PARAM_CPERP, 5) == 0);
  ASSERT(tt_sim_param(s, TT_PARAM_CPERP, 1) == 1); /* active: c_perp 1 */
  /* outside the zone it is the sim's */
  in[1] = 0;
  ASSERT_OK(tt_sim_set_vertices(s, in, &p));
  ASSERT(tt_sim_param(s, TT_PARAM_KAPPA, 5) == 3 && tt_sim_param(s, TT_PARAM_CPERP, 5) == 0.5);
  /* the activity's c_perp: the active vertex takes it at once, an
  ** inactive one keeps 0 */
  in[5] = 0;
  in[1] = in[2] = 1;
  memset(&p, 0, sizeof p);
  p.has = TT_SET_C_PERP_ON;
  p.c_perp_on = 2.5;
  ASSERT_OK(tt_sim_set_vertices(s, in, &p));
  ASSERT(tt_sim_param(s, TT_PARAM_CPERP, 1) == 2.5 && tt_sim_param(s, TT_PARAM_CPERP, 2) == 0);
  ASSERT(tt_activity_c_perp(s, 2) == 2.5);
  ASSERT_OK(tt_activity_set(s, 2, 1));
  ASSERT(tt_sim_param(s, TT_PARAM_CPERP, 2) == 2.5);
  /* the running energy equals a full recomputation (rounding only) */
  ASSERT(fx_energy_drift(s) < 1e-12);
  /* negative kappa: refused */
  p.has = TT_SET_PARAM(TT_PARAM_KAPPA);
  p.value[TT_PARAM_KAPPA] = -1;
  ASSERT(tt_sim_set_vertices(s, in, &p) == TT_EINVAL);
  free(in);
  tt_sim_free(s);
  return 0;
}

int test_api_head_rings(void) {
  const int nu = 6;
  tt_sim *s;
  ASSERT_OK(fx_sphere(nu, 3, TT_TERM_ANISO, (fx_coef){10, 20, 30, 0, 0}, &s));
  int nv = tt_sim_nv(s);
  int *dist = malloc(sizeof(int) * (size_t)nv), *q = malloc(sizeof(int) * (size_t)nv);
  ASSERT(dist && q);
  /* vertex 0 is an icosahedron corner: 5 k vertices at distance k < nu */
  int n = tt_mesh_rings(tt_sim_mesh(s), 0, nu - 1, dist, q);
  ASSERT(n == 1 + 5 * nu * (nu - 1) / 2);
  for (int k = 0; k < nu; k++) {
    int c = 0;
    for (int v = 0; v < nv; v++) c += dist[v] == k;
    ASSERT(c == (k ? 5 * k : 1));
  }
  for (int i = 1; i < n; i++) ASSERT(dist[q[i]] >= dist[q[i - 1]]); /* breadth first */
  ASSERT(tt_mesh_rings(tt_sim_mesh(s), 0, nv, dist, q) == nv);
  /* the aster head of two rings: 16 vertices, pinned, each ring director
  ** tangent and along the tangent projection of the link to the apex */
  int nh = 0, bad = 0;
  ASSERT_OK(tt_sim_head(s, 0, 2, TT_HEAD_ASTER, 1, q, &nh, &bad));
  ASSERT(nh == 16 && q[0] == 0 && bad == -1);
  const double *x = tt_sim_positions(s), *d = tt_sim_directors(s);
  for (int i = 0; i < nh; i++) {
    int v = q[i];
    ASSERT(tt_sim_pinned(s, v));
    double nrm[3];
    tt_sim_normal(s, v, nrm);
    const double *dv = d + 3 * v;
    ASSERT_NEAR(dv[0] * nrm[0] + dv[1] * nrm[1] + dv[2] * nrm[2], 0, 1e-12);
    ASSERT_NEAR(dv[0] * dv[0] + dv[1] * dv[1] + dv[2] * dv[2], 1, 1e-12);
    if (i == 0) continue;
    double r[3] = {x[0] - x[3 * v], x[1] - x[3 * v + 1], x[2] - x[3 * v + 2]};
    double rn = r[0] * nrm[0] + r[1] * nrm[1] + r[2] * nrm[2];
    for (int k = 0; k < 3; k++) r[k] -= rn * nrm[k];
    double l = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
    ASSERT_NEAR((r[0] * dv[0] + r[1] * dv[1] + r[2] * dv[2]) / l, 1, 1e-12);
  }
  int npin = 0;
  for (int v = 0; v < nv; v++) npin += tt_sim_pinned(s, v);
  ASSERT(npin == 16); /* the head and nothing else */
  ASSERT(fx_energy_drift(s) < 1e-12);
  /* no pattern without directors, bad apex */
  ASSERT(tt_sim_head(s, -1, 2, TT_HEAD_ASTER, 1, q, &nh, &bad) == TT_EINVAL);
  ASSERT(tt_sim_head(s, 0, -1, TT_HEAD_ASTER, 1, q, &nh, &bad) == TT_EINVAL);
  ASSERT_OK(tt_sim_set_terms(s, 0));
  ASSERT(tt_sim_head(s, 0, 2, TT_HEAD_RING, 1, q, &nh, &bad) == TT_EINVAL);
  ASSERT_OK(tt_sim_head(s, 0, 1, TT_HEAD_NONE, 0, q, &nh, &bad));
  ASSERT(nh == 6);
  free(dist);
  free(q);
  tt_sim_free(s);
  return 0;
}
