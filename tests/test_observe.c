/*
** test_observe.c: the tentacle observables (kernel/observe.h) against
** constructions whose answer is known independently: the body plan's
** foot axis before and after a known rotation, base angles of tubes
** grafted on a sphere along the builder's axes, region and near-point
** charges of fields whose defects follow from the Poincare-Hopf count of
** a projected constant field, the director's angle to a tube built along
** a known axis, and clusters of constructed vertex sets.
*/
#include "test.h"
#include "analysis.h"
#include "build_tubes.h"
#include "observe.h"
#include "sim.h"
#include "status.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static double dot(const double *a, const double *b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void cross(const double *a, const double *b, double *c) {
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

/* a sphere (R = 10) with k tubes (r = 2.5, length 15), as a sim */
static int graft(int k, tt_graft_opts *o, tt_sim **s) {
  tt_graft_defaults(o);
  o->radius = 10;
  o->tube_radius = 2.5;
  o->tube_length = 15;
  o->k = k;
  tt_mesh *m;
  int st = tt_build_tubes(o, &m);
  if (st) return st;
  return tt_sim_new(m, 1, s);
}

static int find(const tt_sim *s, double r, const tt_defect *d, int nd, tt_tube *t, int max, int *n,
                int *vt) {
  tt_tube_opts o;
  tt_tube_defaults(&o);
  o.c_ref = 1 / r;
  return tt_tubes(s, &o, d, nd, t, max, n, vt);
}

/* the built tube whose tip vertex is nearest x */
static int built_of(const tt_sim *s, const tt_graft_opts *o, const double *x) {
  int best = -1;
  double bd = INFINITY;
  for (int t = 0; t < o->k; t++) {
    const double *p = s->m->x + 3 * o->tip[t];
    double d[3] = {p[0] - x[0], p[1] - x[1], p[2] - x[2]};
    if (dot(d, d) < bd) {
      bd = dot(d, d);
      best = t;
    }
  }
  return best;
}

/* face charges and defects of s into fresh arrays (caller frees q) */
static int charges(const tt_sim *s, signed char **q, tt_defect *d, int maxd, int *nd) {
  *q = malloc((size_t)s->m->nf);
  if (!*q) return TT_ENOMEM;
  int total;
  int st = tt_face_charges(s, *q, &total);
  if (st) return st;
  return tt_defects(s, *q, TT_DEFECT_LINK, d, maxd, nd);
}

/*
** The foot axis of the body plan (n = 2000) is +z to 1e-9 (the foot is a
** surface of revolution; only round-off breaks its symmetry) with the
** origin on the axis; after rotating the mesh by a known rotation both
** follow it to 1e-9. A set without faces, and the whole closed surface
** (its area vectors cancel), give TT_EINVAL.
*/
int test_observe_axis(void) {
  tt_hydra_opts h;
  tt_hydra_defaults(&h);
  h.n = 2000;
  tt_mesh *m;
  ASSERT_OK(tt_build_hydra(&h, &m));
  tt_sim *s;
  ASSERT_OK(tt_sim_new(m, 1, &s));
  const int nv = s->m->nv;
  unsigned char *in = calloc((size_t)nv, 1);
  ASSERT(in);
  for (int v = 0; v < nv; v++) in[v] = s->m->tag[v] == TT_TAG_FOOT;
  double o0[3], a0[3];
  ASSERT_OK(tt_obs_axis(s, in, o0, a0));
  printf("foot axis (%.3g, %.3g, %.12g), origin (%.3g, %.3g, %.4f)\n", a0[0], a0[1], a0[2], o0[0],
         o0[1], o0[2]);
  ASSERT_NEAR(a0[0], 0, 1e-9);
  ASSERT_NEAR(a0[1], 0, 1e-9);
  ASSERT_NEAR(a0[2], 1, 1e-12);
  ASSERT_NEAR(o0[0], 0, 1e-9);
  ASSERT_NEAR(o0[1], 0, 1e-9);
  ASSERT(o0[2] >= 0 && o0[2] < h.z_foot);
  /* rotate by 0.7 rad about the unit vector u (Rodrigues) and shift */
  double u[3] = {1 / sqrt(3.0), -1 / sqrt(3.0), 1 / sqrt(3.0)}, th = 0.7, sh[3] = {3, -2, 5};
  double R[3][3], c = cos(th), sn = sin(th);
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) R[i][j] = (i == j) * c + (1 - c) * u[i] * u[j];
  R[0][1] -= sn * u[2];
  R[1][0] += sn * u[2];
  R[0][2] += sn * u[1];
  R[2][0] -= sn * u[1];
  R[1][2] -= sn * u[0];
  R[2][1] += sn * u[0];
  for (int v = 0; v < nv; v++) {
    double *x = s->m->x + 3 * v, y[3];
    for (int i = 0; i < 3; i++) y[i] = R[i][0] * x[0] + R[i][1] * x[1] + R[i][2] * x[2] + sh[i];
    memcpy(x, y, sizeof y);
  }
  tt_geom_update(&s->g, s->m);
  double o1[3], a1[3];
  ASSERT_OK(tt_obs_axis(s, in, o1, a1));
  for (int i = 0; i < 3; i++) {
    ASSERT_NEAR(a1[i], R[i][2], 1e-9);
    double oi = R[i][0] * o0[0] + R[i][1] * o0[1] + R[i][2] * o0[2] + sh[i];
    ASSERT_NEAR(o1[i], oi, 1e-9);
  }
  memset(in, 0, (size_t)nv);
  in[0] = in[1] = 1;
  ASSERT(tt_obs_axis(s, in, o1, a1) == TT_EINVAL);
  memset(in, 1, (size_t)nv);
  ASSERT(tt_obs_axis(s, in, o1, a1) == TT_EINVAL);
  free(in);
  tt_obs_frame f;
  double zero[3] = {0, 0, 0};
  ASSERT(tt_obs_frame_set(&f, zero, zero) == TT_EINVAL);
  tt_sim_free(s);
  return 0;
}

/*
** Base angles of three tubes grafted on a sphere: the builder's axes
** (from the sphere's centre) give the true polar angle and azimuth of
** each tube's base in a frame at the centre; the detected base ring's
** centroid lies on the axis up to the lattice's asymmetry, so within
** 0.02 rad (measured below 0.005). Two frames: axis z (ref x), and the
** first tube's own axis (it has polar angle 0, the others the builder's
** 116.6 degrees between corners).
*/
int test_observe_tube_angles(void) {
  tt_graft_opts o;
  tt_sim *s;
  ASSERT_OK(graft(3, &o, &s));
  const int nv = s->m->nv;
  double centre[3] = {0, 0, 0};
  int nb = 0;
  for (int v = 0; v < nv; v++)
    if (s->m->tag[v] == TT_TAG_NONE) {
      for (int k = 0; k < 3; k++) centre[k] += s->m->x[3 * v + k];
      nb++;
    }
  for (int k = 0; k < 3; k++) centre[k] /= nb;
  int *vt = malloc(sizeof(int) * (size_t)nv);
  ASSERT(vt);
  tt_tube t[4];
  int n;
  ASSERT_OK(find(s, o.tube_radius, NULL, 0, t, 4, &n, vt));
  ASSERT(n == 3);
  for (int pass = 0; pass < 2; pass++) {
    double z[3] = {0, 0, 1};
    const double *ax = pass ? o.axis[0] : z;
    tt_obs_frame f;
    ASSERT_OK(tt_obs_frame_set(&f, centre, ax));
    tt_obs_tube ob[3];
    ASSERT_OK(tt_obs_tubes(s, NULL, t, n, vt, &f, 2, ob));
    for (int i = 0; i < n; i++) {
      int b = built_of(s, &o, t[i].tip);
      ASSERT(b >= 0);
      const double *a = o.axis[b];
      double pol = acos(fmax(-1, fmin(1, dot(a, f.axis))));
      double az = atan2(dot(a, f.ref2), dot(a, f.ref));
      if (az < 0) az += 2 * M_PI;
      printf("frame %d tube %d: polar %.4f (built %.4f), azimuth %.4f (built %.4f)\n", pass, i,
             ob[i].polar, pol, ob[i].azimuth, az);
      ASSERT_NEAR(ob[i].polar, pol, 0.02);
      if (pol > 0.1) {
        double daz = fabs(ob[i].azimuth - az);
        ASSERT(fmin(daz, 2 * M_PI - daz) <= 0.02 / sin(pol));
      }
      ASSERT(isnan(ob[i].dir_angle) && ob[i].nband == 0); /* no directors */
    }
  }
  free(vt);
  tt_sim_free(s);
  return 0;
}

/* set every director: on the tube (tagged vertices) along a, on the body
** along b (the other one where the tangent projection fails) */
static int tube_field(tt_sim *s, const double *a, const double *b) {
  for (int v = 0; v < s->m->nv; v++) {
    int tube = s->m->tag[v] != TT_TAG_NONE;
    const double *d = tube ? a : b;
    double e[3] = {1, 0, 0}, e2[3] = {0, 1, 0};
    if (tt_sim_set_director(s, v, d) != TT_OK && tt_sim_set_director(s, v, e) != TT_OK)
      ASSERT_OK(tt_sim_set_director(s, v, e2));
  }
  tt_sim_refresh(s);
  return 0;
}

/*
** Region charges on one grafted tube of axis a. The field is the tangent
** projection of a constant vector; its defects sit where the normal is
** parallel to it, each of index +1 on convex and -1 on saddle parts
** (Poincare-Hopf). Axial field (a everywhere): +1 at the tip, +1 at the
** far pole of the body, nothing at the neck: region +1 (2 half-units).
** Axial on the tube, transverse (b normal to a) on the body: +1 at the
** tip, and the body's field winds -1 around the tube's foot: region 0,
** the neutral tube; the same with the axial field reaching 4 a0 from the
** axis onto the body, which puts the -1 on the body, outside the tube's
** vertices but within reach (2 r = 5 a0) of its base. Both are integers, so the test is exact; the
** region's complement carries the rest of the total +2.
*/
int test_observe_region_charge(void) {
  tt_graft_opts o;
  tt_sim *s;
  ASSERT_OK(graft(1, &o, &s));
  ASSERT_OK(tt_sim_set_terms(s, TT_TERM_LL));
  const double *a = o.axis[0];
  double b[3] = {1, 0, 0}, pb = dot(b, a);
  for (int k = 0; k < 3; k++) b[k] -= pb * a[k];
  double lb = sqrt(dot(b, b));
  for (int k = 0; k < 3; k++) b[k] /= lb;
  int *vt = malloc(sizeof(int) * (size_t)s->m->nv);
  ASSERT(vt);
  static tt_defect d[256];
  double zero[3] = {0, 0, 0};
  tt_obs_frame f;
  ASSERT_OK(tt_obs_frame_set(&f, zero, a));
  for (int pass = 0; pass < 3; pass++) {
    if (tube_field(s, a, pass ? b : a)) return 1;
    if (pass == 2) {
      /* axial also on the body within 4 a0 of the tube's axis line: the
      ** -1 moves out of the tube onto the body, 4 to 5 a0 from the base */
      for (int v = 0; v < s->m->nv; v++) {
        const double *x = s->m->x + 3 * v;
        double h = dot(x, a), rho2 = dot(x, x) - h * h;
        if (h > 0 && rho2 < 16 && tt_sim_set_director(s, v, a) != TT_OK)
          ASSERT_OK(tt_sim_set_director(s, v, b));
      }
      tt_sim_refresh(s);
    }
    signed char *q;
    int nd;
    ASSERT_OK(charges(s, &q, d, 256, &nd));
    tt_tube t[2];
    int n;
    ASSERT_OK(find(s, o.tube_radius, d, nd, t, 2, &n, vt));
    ASSERT(n == 1);
    tt_obs_tube ob;
    ASSERT_OK(tt_obs_tubes(s, q, t, n, vt, &f, 2, &ob));
    printf("%s field: region charge2 %d over %d faces, tip charge2 %d\n",
           pass == 0   ? "axial"
           : pass == 1 ? "transverse-body"
                       : "transverse-far",
           ob.region_charge2, ob.region_faces, t[0].tip_charge2);
    ASSERT(ob.region_charge2 == (pass ? 0 : 2));
    ASSERT(ob.region_faces > t[0].nv);
    /* the tube is along the frame axis: its base has polar angle 0 */
    ASSERT_NEAR(ob.polar, 0, 0.02);
    free(q);
  }
  free(vt);
  tt_sim_free(s);
  return 0;
}

/*
** The director's median angle to the local tube axis: on a tube grafted
** along a, directors at a known angle alpha to a (cos alpha a + sin alpha
** N x a, tangent on the cylinder; every other one reversed, the same
** nematic state) give alpha back within 0.03 rad for
** alpha = 0, 30, 60, 90 degrees (the smoothed distance-field gradient
** follows the axis up to the lattice's scatter; measured: 0.0003 off at
** 30 and 60 degrees, 0.017 at 0 and 90, where the scatter folds into a
** one-sided bias of acos |n . axis|).
*/
int test_observe_dir_angle(void) {
  tt_graft_opts o;
  tt_sim *s;
  ASSERT_OK(graft(1, &o, &s));
  ASSERT_OK(tt_sim_set_terms(s, TT_TERM_LL));
  const int nv = s->m->nv;
  const double *a = o.axis[0];
  int *vt = malloc(sizeof(int) * (size_t)nv);
  ASSERT(vt);
  tt_obs_frame f;
  double zero[3] = {0, 0, 0};
  ASSERT_OK(tt_obs_frame_set(&f, zero, a));
  for (int deg = 0; deg <= 90; deg += 30) {
    double al = deg * M_PI / 180;
    for (int v = 0; v < nv; v++) {
      const double *nrm = s->g.vn + TT_VN * v;
      double w[3], d[3];
      cross(nrm, a, w);
      double lw = sqrt(dot(w, w));
      for (int k = 0; k < 3; k++) d[k] = cos(al) * a[k] + (lw > 1e-6 ? sin(al) * w[k] / lw : 0);
      if (v % 2)
        for (int k = 0; k < 3; k++) d[k] = -d[k]; /* the same nematic */
      if (tt_sim_set_director(s, v, d) != TT_OK) {
        double e[3] = {1, 0, 0};
        ASSERT_OK(tt_sim_set_director(s, v, e));
      }
    }
    tt_sim_refresh(s);
    tt_tube t[2];
    int n;
    ASSERT_OK(find(s, o.tube_radius, NULL, 0, t, 2, &n, vt));
    ASSERT(n == 1);
    tt_obs_tube ob;
    ASSERT_OK(tt_obs_tubes(s, NULL, t, n, vt, &f, 2, &ob));
    printf("alpha %d deg: median angle %.4f rad (%.4f) over %d vertices\n", deg, ob.dir_angle, al,
           ob.nband);
    ASSERT(ob.nband >= 20);
    ASSERT_NEAR(ob.dir_angle, al, 0.03);
  }
  free(vt);
  tt_sim_free(s);
  return 0;
}

/*
** Net charge near a point: on an icosphere (nu = 10, R about 8) the
** tangent projection of the direction p of the top vertex has a +1 at
** each pole p and -p and nothing else (Poincare-Hopf on a convex
** surface): 2 half-units within 3 a0 of either pole, 0 within 3 a0 of a
** point on the equator, 4 over the whole surface, all exact.
*/
int test_observe_charge_near(void) {
  tt_mesh *m;
  ASSERT_OK(tt_build_icosphere(10, &m, NULL));
  tt_sim *s;
  ASSERT_OK(tt_sim_new(m, 1, &s));
  ASSERT_OK(tt_sim_set_terms(s, TT_TERM_LL));
  const int nv = s->m->nv;
  int top = 0;
  for (int v = 1; v < nv; v++)
    if (s->m->x[3 * v + 2] > s->m->x[3 * top + 2]) top = v;
  const double *p = s->m->x + 3 * top;
  for (int v = 0; v < nv; v++)
    if (tt_sim_set_director(s, v, p) != TT_OK) {
      double e[3] = {1, 0, 0};
      ASSERT_OK(tt_sim_set_director(s, v, e));
    }
  tt_sim_refresh(s);
  signed char *q = malloc((size_t)s->m->nf);
  ASSERT(q);
  int total;
  ASSERT_OK(tt_face_charges(s, q, &total));
  double mp[3] = {-p[0], -p[1], -p[2]}, r = sqrt(dot(p, p));
  double eq[3] = {p[2], 0, -p[0]}; /* normal to p, length r */
  double le = sqrt(dot(eq, eq));
  if (le < 1e-9) {
    eq[0] = r;
    eq[2] = 0;
    le = r;
  }
  for (int k = 0; k < 3; k++) eq[k] *= r / le;
  int c, nf;
  ASSERT_OK(tt_obs_charge_near(s->m, q, p, 3, &c, &nf));
  ASSERT(c == 2 && nf > 0);
  ASSERT_OK(tt_obs_charge_near(s->m, q, mp, 3, &c, NULL));
  ASSERT(c == 2);
  ASSERT_OK(tt_obs_charge_near(s->m, q, eq, 3, &c, NULL));
  ASSERT(c == 0);
  ASSERT_OK(tt_obs_charge_near(s->m, q, p, 4 * r, &c, &nf));
  ASSERT(c == 4 && nf == s->m->nf);
  ASSERT(tt_obs_charge_near(s->m, q, p, -1, &c, NULL) == TT_EINVAL);
  free(q);
  tt_sim_free(s);
  return 0;
}

/*
** Clusters of constructed vertex sets on an icosphere (nu = 8): none;
** every vertex (one cluster of nv); two polar caps |z| > R/2 (two
** clusters, sizes the caps' vertex counts); two disjoint closed
** one-rings (two clusters of deg + 1); an independent set built greedily
** (no two members adjacent: as many clusters as members, each of size
** 1). vcl agrees with the sizes.
*/
int test_observe_clusters(void) {
  tt_mesh *m;
  double R;
  ASSERT_OK(tt_build_icosphere(8, &m, &R));
  const int nv = m->nv;
  unsigned char *on = calloc((size_t)nv, 1);
  int *size = malloc(sizeof(int) * (size_t)nv), *vcl = malloc(sizeof(int) * (size_t)nv);
  ASSERT(on && size && vcl);
  int n;
  ASSERT_OK(tt_obs_clusters(m, on, size, nv, &n, vcl));
  ASSERT(n == 0 && vcl[0] == -1);
  memset(on, 1, (size_t)nv);
  ASSERT_OK(tt_obs_clusters(m, on, size, nv, &n, vcl));
  ASSERT(n == 1 && size[0] == nv);
  /* polar caps */
  int up = 0, down = 0;
  for (int v = 0; v < nv; v++) {
    double z = m->x[3 * v + 2];
    on[v] = fabs(z) > R / 2;
    up += z > R / 2;
    down += z < -R / 2;
  }
  ASSERT_OK(tt_obs_clusters(m, on, size, nv, &n, vcl));
  ASSERT(n == 2);
  ASSERT(size[0] == (up > down ? up : down) && size[1] == (up > down ? down : up));
  int cup = -2, cdown = -2;
  for (int v = 0; v < nv; v++) {
    double z = m->x[3 * v + 2];
    if (!on[v]) {
      ASSERT(vcl[v] == -1);
      continue;
    }
    int *cz = z > 0 ? &cup : &cdown;
    if (*cz == -2) *cz = vcl[v];
    ASSERT(vcl[v] == *cz && size[*cz] == (z > 0 ? up : down));
  }
  ASSERT(cup != cdown);
  /* two closed one-rings: the top and bottom vertices */
  int top = 0, bot = 0;
  for (int v = 1; v < nv; v++) {
    if (m->x[3 * v + 2] > m->x[3 * top + 2]) top = v;
    if (m->x[3 * v + 2] < m->x[3 * bot + 2]) bot = v;
  }
  memset(on, 0, (size_t)nv);
  int nb[TT_DEG_MAX];
  int dt = tt_mesh_ring(m, top, nb);
  on[top] = 1;
  for (int k = 0; k < dt; k++) on[nb[k]] = 1;
  int db = tt_mesh_ring(m, bot, nb);
  on[bot] = 1;
  for (int k = 0; k < db; k++) on[nb[k]] = 1;
  ASSERT_OK(tt_obs_clusters(m, on, size, 2, &n, NULL));
  ASSERT(n == 2 && size[0] == 1 + (dt > db ? dt : db) && size[1] == 1 + (dt > db ? db : dt));
  /* an independent set */
  memset(on, 0, (size_t)nv);
  int members = 0;
  for (int v = 0; v < nv; v++) {
    int d = tt_mesh_ring(m, v, nb), free_ = 1;
    for (int k = 0; k < d; k++) free_ &= !on[nb[k]];
    if (free_) {
      on[v] = 1;
      members++;
    }
  }
  ASSERT_OK(tt_obs_clusters(m, on, size, nv, &n, vcl));
  ASSERT(n == members && members > nv / 5);
  for (int i = 0; i < n; i++) ASSERT(size[i] == 1);
  ASSERT_OK(tt_obs_clusters(m, on, NULL, 0, &n, NULL));
  ASSERT(n == members);
  ASSERT(tt_obs_clusters(m, on, NULL, 1, &n, NULL) == TT_EINVAL);
  free(on);
  free(size);
  free(vcl);
  tt_mesh_free(m);
  return 0;
}
