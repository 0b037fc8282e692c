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
  ASSERT_OK(tt_activity_new(s, zone, 3, NULL, &a));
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

/* the refusal of call: its status st and tt_sim_errmsg(s) exactly want */
#define REFUSES(s, call, st, want)                                                           \
  do {                                                                                       \
    int got_ = (call);                                                                       \
    if (got_ != (st) || strcmp(tt_sim_errmsg(s), (want)) != 0) {                             \
      fprintf(stderr, "%s:%d: %s: status %d, \"%s\"; want %d, \"%s\"\n", __FILE__, __LINE__, \
              #call, got_, tt_sim_errmsg(s), (st), (want));                                  \
      return 1;                                                                              \
    }                                                                                        \
  } while (0)

/* every refusal of the kernel's setters, each with its message (the
** allocation failures aside), and a refused call changes nothing */
int test_api_errmsg(void) {
  tt_sim *s, *p;
  ASSERT_OK(fx_sphere(4, 7, TT_TERM_ANISO, (fx_coef){10, 20, 30, 0, 0}, &s));
  tt_mesh *m;
  ASSERT_OK(tt_build_icosphere(2, &m, NULL));
  ASSERT_OK(tt_sim_new(m, 1, &p)); /* 42 vertices, no directors */
  int nv = tt_sim_nv(s);
  ASSERT(nv == 162 && strcmp(tt_sim_errmsg(s), "") == 0);
  /* terms, threads */
  REFUSES(s, tt_sim_set_terms(s, 1u << 7), TT_EINVAL, "unknown term bits 0x80");
  REFUSES(s, tt_sim_set_threads(s, 3), TT_EINVAL, "threads must be 1 or 2, got 3");
  /* globals: each refused alone, nothing changed */
  tt_sim_globals g0, g;
  tt_sim_get_globals(s, &g0);
  g = g0, g.eps_ll = INFINITY;
  REFUSES(s, tt_sim_set_globals(s, &g), TT_EINVAL, "eps_ll must be finite, got inf");
  g = g0, g.beta = 0;
  REFUSES(s, tt_sim_set_globals(s, &g), TT_EINVAL, "beta must be in (0, inf), got 0");
  g = g0, g.kv = -1;
  REFUSES(s, tt_sim_set_globals(s, &g), TT_EINVAL, "kv must be in [0, inf), got -1");
  g = g0, g.v0 = -1;
  REFUSES(s, tt_sim_set_globals(s, &g), TT_EINVAL,
          "v0 must be in (0, inf) (or 0: unset, without the volume term), got -1");
  g = g0, g.dp = -INFINITY;
  REFUSES(s, tt_sim_set_globals(s, &g), TT_EINVAL, "dp must be finite, got -inf");
  g = g0, g.sigma = 2;
  REFUSES(s, tt_sim_set_globals(s, &g), TT_EINVAL, "sigma must be in (0, 1], got 2");
  g = g0, g.sigma_phi = 4;
  REFUSES(s, tt_sim_set_globals(s, &g), TT_EINVAL, "sigma_phi must be in (0, pi], got 4");
  tt_sim_get_globals(s, &g);
  ASSERT(memcmp(&g, &g0, sizeof g) == 0);
  double w[TT_NMOVE] = {1, 1, 101};
  REFUSES(s, tt_sim_set_weights(s, w), TT_EINVAL, "the flip weight must be in [0, 100], got 101");
  /* the volume term on with v0 unset takes the volume; then v0 = 0 is refused */
  ASSERT_OK(tt_sim_set_terms(p, TT_TERM_VOLUME));
  tt_sim_get_globals(p, &g);
  ASSERT(g.v0 == tt_sim_volume(p) && g.v0 > 0);
  g.v0 = 0;
  REFUSES(p, tt_sim_set_globals(p, &g), TT_EINVAL,
          "v0 must be in (0, inf) (or 0: unset, without the volume term), got 0");
  ASSERT_OK(tt_sim_set_terms(p, 0));
  /* vertices, directors */
  REFUSES(s, tt_sim_pin(s, nv, 1), TT_EINVAL, "vertex 162 must be in [0, 161]");
  double n[3], d[3] = {1, 0, 0};
  tt_sim_normal(s, 5, n);
  REFUSES(s, tt_sim_set_director(s, 5, n), TT_EINVAL,
          "the director of vertex 5 lies along its normal");
  REFUSES(s, tt_sim_hold(s, 5, n), TT_EINVAL,
          "the held direction of vertex 5 lies along its normal");
  REFUSES(p, tt_sim_set_director(p, 0, d), TT_EINVAL, "directors need a nematic term");
  unsigned char *in = calloc((size_t)nv, 1);
  ASSERT(in);
  in[17] = 1;
  tt_vertex_values vv;
  memset(&vv, 0, sizeof vv);
  REFUSES(s, tt_sim_set_vertices(s, NULL, &vv), TT_EINVAL, "no selection or no values");
  vv.has = 1u << 12;
  REFUSES(s, tt_sim_set_vertices(s, in, &vv), TT_EINVAL, "unknown value bits 0x1000");
  vv.has = TT_SET_PARAM(TT_PARAM_KPAR);
  REFUSES(p, tt_sim_set_vertices(p, in, &vv), TT_EINVAL, "kpar needs the anisotropic term");
  vv.has = TT_SET_PARAM(TT_PARAM_KAPPA), vv.value[TT_PARAM_KAPPA] = -1;
  REFUSES(s, tt_sim_set_vertices(s, in, &vv), TT_EINVAL, "kappa must be in [0, inf), got -1");
  vv.has = TT_SET_PARAM(TT_PARAM_CPAR), vv.value[TT_PARAM_CPAR] = NAN;
  REFUSES(s, tt_sim_set_vertices(s, in, &vv), TT_EINVAL, "c_par must be finite, got nan");
  vv.has = TT_SET_C_PERP_ON, vv.c_perp_on = 1;
  REFUSES(s, tt_sim_set_vertices(s, in, &vv), TT_EINVAL, "c_perp_on needs an activity");
  /* the head */
  int *verts = malloc(sizeof(int) * (size_t)nv), nh, bad;
  ASSERT(verts);
  REFUSES(s, tt_sim_head(s, 0, 1, TT_HEAD_ASTER, 0, NULL, &nh, &bad), TT_EINVAL,
          "no room for the head");
  REFUSES(s, tt_sim_head(s, -1, 1, TT_HEAD_ASTER, 0, verts, &nh, &bad), TT_EINVAL,
          "apex -1 must be in [0, 161]");
  REFUSES(s, tt_sim_head(s, 0, -1, TT_HEAD_ASTER, 0, verts, &nh, &bad), TT_EINVAL,
          "rings must be >= 0, got -1");
  REFUSES(s, tt_sim_head(s, 0, 1, 7, 0, verts, &nh, &bad), TT_EINVAL, "unknown head pattern 7");
  REFUSES(p, tt_sim_head(p, 0, 1, TT_HEAD_RING, 0, verts, &nh, &bad), TT_EINVAL,
          "a head pattern needs a nematic term");
  /* the activity: making one, giving it, its setters */
  tt_activity *a;
  int zone[4] = {17, 18, 19, 20}, dup[2] = {3, 3}, far[1] = {nv};
  REFUSES(s, tt_activity_set(s, 17, 1), TT_EINVAL, "the sim has no activity");
  REFUSES(p, tt_activity_new(p, zone, 4, NULL, &a), TT_EINVAL,
          "the activity needs the anisotropic term");
  REFUSES(s, tt_activity_new(s, zone, 0, NULL, &a), TT_EINVAL,
          "the zone must hold [1, 162] vertices, got 0");
  REFUSES(s, tt_activity_new(s, far, 1, NULL, &a), TT_EINVAL,
          "zone vertex 162 must be in [0, 161]");
  REFUSES(s, tt_activity_new(s, dup, 2, NULL, &a), TT_EINVAL, "zone vertex 3 is given twice");
  tt_activity_params ap = {5, 1, 0.5, 1};
  REFUSES(s, tt_activity_new(s, zone, 4, &ap, &a), TT_EINVAL, "n0plus must be in [0, 4], got 5");
  ap.n0plus = 2, ap.mu = -1;
  REFUSES(s, tt_activity_new(s, zone, 4, &ap, &a), TT_EINVAL, "mu must be in [0, inf), got -1");
  ap.mu = 1, ap.f_switch = 2;
  REFUSES(s, tt_activity_new(s, zone, 4, &ap, &a), TT_EINVAL, "f_switch must be in [0, 1], got 2");
  ap.f_switch = 0.5, ap.local = 2;
  REFUSES(s, tt_activity_new(s, zone, 4, &ap, &a), TT_EINVAL, "local must be 0 or 1, got 2");
  ASSERT(a == NULL);
  ap.local = 1;
  ASSERT_OK(tt_activity_new(s, zone, 4, &ap, &a));
  ASSERT(tt_activity_size(s) == 0); /* not given yet */
  REFUSES(p, tt_sim_set_activity(p, a), TT_EINVAL,
          "the activity is for 162 vertices, the sim has 42");
  ASSERT_OK(tt_activity_new(s, zone, 4, &ap, &a));
  ASSERT_OK(tt_sim_set_activity(s, a));
  tt_activity_params q;
  tt_activity_get_params(s, &q);
  ASSERT(q.n0plus == 2 && q.mu == 1 && q.f_switch == 0.5 && q.local == 1);
  REFUSES(s, tt_sim_set_terms(s, 0), TT_EINVAL, "the activity needs the anisotropic term");
  vv.has = TT_SET_PARAM(TT_PARAM_CPERP), vv.value[TT_PARAM_CPERP] = 1;
  REFUSES(s, tt_sim_set_vertices(s, in, &vv), TT_EOWNED,
          "c_perp of vertex 17 belongs to the activity");
  vv.has = TT_SET_C_PERP_ON, vv.c_perp_on = INFINITY;
  REFUSES(s, tt_sim_set_vertices(s, in, &vv), TT_EINVAL, "c_perp_on must be finite, got inf");
  REFUSES(s, tt_activity_set_c_perp(s, -1, 1), TT_EINVAL, "vertex -1 must be in [0, 161]");
  REFUSES(s, tt_activity_set_c_perp(s, 17, NAN), TT_EINVAL, "c_perp_on must be finite, got nan");
  REFUSES(s, tt_activity_set(s, 3, 1), TT_EINVAL, "vertex 3 is not in the activity zone");
  int pool[3] = {17, 18, 3};
  REFUSES(s, tt_activity_activate(s, pool, -1, 0), TT_EINVAL, "a pool of -1 vertices");
  REFUSES(s, tt_activity_activate(s, pool, 2, 3), TT_EINVAL,
          "the vertices to activate must be in [0, 2] (the pool), got 3");
  REFUSES(s, tt_activity_activate(s, pool, 3, 1), TT_EINVAL,
          "vertex 3 of the pool is not in the zone");
  REFUSES(s, tt_activity_randomize(s, 5), TT_EINVAL, "the active count must be in [0, 4], got 5");
  REFUSES(s, tt_activity_set_zone(s, dup, 2), TT_EINVAL, "zone vertex 3 is given twice");
  ap.f_switch = -1;
  REFUSES(s, tt_activity_set_params(s, &ap), TT_EINVAL, "f_switch must be in [0, 1], got -1");
  ASSERT(tt_activity_nplus(s) == 0 && tt_activity_size(s) == 4);
  ASSERT_OK(tt_activity_set(s, 17, 1)); /* a success leaves the last message */
  ASSERT(strcmp(tt_sim_errmsg(s), "f_switch must be in [0, 1], got -1") == 0);
  free(verts);
  free(in);
  tt_sim_free(s);
  tt_sim_free(p);
  return 0;
}

/* tt_version is the header's macros, as the CMake project's version */
int test_api_version(void) {
  char want[64];
  snprintf(want, sizeof want, "%d.%d.%d", TT_VERSION_MAJOR, TT_VERSION_MINOR, TT_VERSION_PATCH);
  ASSERT(strcmp(tt_version(), want) == 0);
  ASSERT(strcmp(tt_version(), TT_PROJECT_VERSION) == 0);
  return 0;
}
