/*
** test_analysis.c: defect charges and tubes (kernel/analysis.h) and the
** sphere-with-tubes builder (tt_build_tubes). Charges are integers, so
** the charge tests are exact: the total is +4 half-units (charge 2),
** every face carries -1, 0 or +1 and equals the definition recomputed
** in real numbers, for random fields, constructed defects, fields and
** shapes after thermal sweeps, thin tubes and frames the protocols grew. Tubes are checked
** against the builder's known lengths and radii, on the built meshes and
** after thermal sweeps.
*/
#include "test.h"
#include "analysis.h"
#include "activity.h"
#include "build_tubes.h"
#include "checkpoint.h"
#include "fixtures.h"
#include "moves.h"
#include "sim.h"
#include "status.h"

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846

static double dot(const double *a, const double *b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static double dist(const double *a, const double *b) {
  double d[3] = {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
  return sqrt(dot(d, d));
}

static void cross(const double *a, const double *b, double *c) {
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

/* a sim on mesh m with directors (random, from the sim's generator) */
static int nematic_sim(tt_mesh *m, unsigned long seed, tt_sim **out) {
  int st = tt_sim_new(m, seed, out);
  if (st) return st;
  return tt_sim_set_terms(*out, TT_TERM_ANISO | TT_TERM_LL);
}

/* the paper's coefficients on every vertex */
static void paper_params(tt_sim *s, double kappa) {
  for (int v = 0; v < s->m->nv; v++) {
    s->kappa[v] = kappa;
    s->kpar[v] = 20;
    s->kperp[v] = 30;
  }
  s->eps_ll = 6;
  tt_sim_refresh(s);
}

/* uniformly random tangent directors */
static void random_field(tt_sim *s, gsl_rng *rng) {
  for (int v = 0; v < s->m->nv; v++) {
    double d[3];
    do gsl_ran_dir_3d(rng, &d[0], &d[1], &d[2]);
    while (tt_sim_set_director(s, v, d) != TT_OK);
  }
  tt_sim_refresh(s);
}

/*
** The charge invariants: status OK, every face in {-1, 0, +1}, total
** exactly +4 half-units, the total equal to the sum; *np and *nm (may be
** NULL) get the numbers of +1/2 and -1/2 faces.
*/
static int check_charges(const tt_sim *s, const char *what, int *np, int *nm) {
  signed char *q = malloc((size_t)s->m->nf);
  ASSERT(q);
  int total = -99, st = tt_face_charges(s, q, &total), sum = 0, p = 0, n = 0;
  int bad = 0;
  for (int f = 0; f < s->m->nf; f++) {
    bad += q[f] < -1 || q[f] > 1;
    sum += q[f];
    p += q[f] == 1;
    n += q[f] == -1;
  }
  free(q);
  if (st || bad || total != 4 || sum != total)
    fprintf(stderr, "%s: status %d, total %d (sum %d), %d faces out of range\n", what, st, total,
            sum, bad);
  ASSERT_OK(st);
  ASSERT(bad == 0);
  ASSERT(total == 4 && sum == 4);
  if (np) *np = p;
  if (nm) *nm = n;
  return 0;
}

/*
** The definition, computed the long way for comparison (kernel/analysis.h):
** per vertex the chart (corner angles by acos, rescaled to 2 pi), the
** chart angle of its ring edges, the director's chart angle by the
** sector map; per face, for each directed edge i -> j (looked up in the
** rings) the transport rho = phi_ji + pi - phi_ij and the nematic
** difference u_j - u_i - rho wrapped into [-pi/2, pi/2) by loops; the
** holonomy Omega_f = sum over the corners of theta (2 pi - Theta_v) /
** Theta_v straight from the angle defects. (sum + Omega_f) / pi must be
** within 1e-6 of an integer; returns that integer (2 x charge), or -99.
*/
static double signed_angle(const double *u, const double *w, const double *n) {
  double c[3];
  cross(u, w, c);
  return atan2(dot(c, n), dot(u, w));
}

static double corner(const double *x, int v, int a, int b) {
  double p[3], r[3];
  for (int k = 0; k < 3; k++) {
    p[k] = x[3 * a + k] - x[3 * v + k];
    r[k] = x[3 * b + k] - x[3 * v + k];
  }
  double c = dot(p, r) / sqrt(dot(p, p) * dot(r, r));
  return acos(c > 1 ? 1 : c < -1 ? -1 : c);
}

/* Theta_v, the chart angle of neighbour w (-1: none) and the director's
** chart angle at v */
static void chart(const tt_sim *s, int v, int w, double *theta, double *phiw, double *u) {
  const tt_mesh *m = s->m;
  int nb[TT_DEG_MAX], d = tt_mesh_ring(m, v, nb);
  double th[TT_DEG_MAX], tot = 0;
  for (int k = 0; k < d; k++) tot += th[k] = corner(m->x, v, nb[k], nb[(k + 1) % d]);
  *theta = tot;
  double acc = 0;
  for (int k = 0; k < d; k++) {
    if (nb[k] == w) *phiw = 2 * PI * acc / tot;
    acc += th[k];
  }
  const double *N = s->g.vn + TT_VN * v;
  double e[TT_DEG_MAX + 1][3], ang[TT_DEG_MAX + 1];
  for (int k = 0; k < d; k++) {
    for (int t = 0; t < 3; t++) e[k][t] = m->x[3 * nb[k] + t] - m->x[3 * v + t];
    double p = dot(e[k], N);
    for (int t = 0; t < 3; t++) e[k][t] -= p * N[t];
  }
  /* angle about N from projected edge 0, in [0, 2 pi) */
  for (int k = 0; k < d; k++) {
    ang[k] = signed_angle(e[0], e[k], N);
    if (ang[k] < 0) ang[k] += 2 * PI;
  }
  ang[0] = 0;
  ang[d] = 2 * PI;
  int folded = 0;
  for (int k = 0; k < d; k++) folded |= !(ang[k + 1] > ang[k]);
  double f[2] = {0, 0};
  for (int w2 = 0; w2 < 2; w2++) {
    double n[3];
    for (int t = 0; t < 3; t++) n[t] = (w2 ? -1 : 1) * s->dir[3 * v + t];
    double p = signed_angle(e[0], n, N);
    if (p < 0) p += 2 * PI;
    if (p >= 2 * PI) p = 0; /* -0 and below: rounds to 2 pi */
    if (folded) {
      f[w2] = p;
      continue;
    }
    double lo = 0;
    for (int k = 0; k < d; k++) {
      if (p >= ang[k] && p < ang[k + 1]) {
        f[w2] = 2 * PI * (lo + th[k] * (p - ang[k]) / (ang[k + 1] - ang[k])) / tot;
        break;
      }
      lo += th[k];
    }
  }
  /* f[1] belongs to the direction pi ahead of f[0]: lift it there */
  while (f[1] < f[0]) f[1] += 2 * PI;
  while (f[1] >= f[0] + 2 * PI) f[1] -= 2 * PI;
  *u = 0.5 * (f[0] + f[1] - PI);
}

static int face_charge_direct(const tt_sim *s, int f) {
  const tt_mesh *m = s->m;
  int v[3], h = m->f_he[f];
  for (int k = 0; k < 3; k++, h = m->he_next[h]) v[k] = tt_he_from(m, h);
  double sum = 0, omega = 0;
  for (int k = 0; k < 3; k++) {
    int i = v[k], j = v[(k + 1) % 3];
    double ti, tj, pij = -1, pji = -1, ui, uj;
    chart(s, i, j, &ti, &pij, &ui);
    chart(s, j, i, &tj, &pji, &uj);
    if (pij < 0 || pji < 0) return -99;
    double dl = uj - ui - (pji + PI - pij);
    while (dl >= PI / 2) dl -= PI;
    while (dl < -PI / 2) dl += PI;
    sum += dl;
    omega += corner(m->x, i, j, v[(k + 2) % 3]) * (2 * PI - ti) / ti;
  }
  double x = (sum + omega) / PI, r = floor(x + 0.5);
  return fabs(x - r) < 1e-6 ? (int)r : -99;
}

/* the kernel's charges against the direct computation, face by face */
static int check_direct(const tt_sim *s) {
  signed char *q = malloc((size_t)s->m->nf);
  ASSERT(q);
  ASSERT_OK(tt_face_charges(s, q, NULL));
  int bad = 0;
  for (int f = 0; f < s->m->nf; f++) {
    int dq = face_charge_direct(s, f);
    if (dq != q[f] && bad < 5) fprintf(stderr, "face %d: kernel %d, direct %d\n", f, q[f], dq);
    bad += dq != q[f];
  }
  free(q);
  ASSERT(bad == 0);
  return 0;
}

/* ---------------------------------------------------------------- */
/* charges of arbitrary fields                                       */

/* a sphere with thin grafted tubes: {body radius, k, tube radius, length} */
static int thin_graft(const double *c, tt_mesh **m) {
  tt_graft_opts o;
  tt_graft_defaults(&o);
  o.radius = c[0];
  o.k = (int)c[1];
  o.tube_radius = c[2];
  o.tube_length = c[3];
  ASSERT_OK(tt_build_tubes(&o, m));
  return 0;
}

/*
** Random director fields (20 per mesh) on icospheres of frequency 1 (the
** icosahedron, the coarsest: 20 faces), 3, 8 and 16, on the body plan at
** n = 300 and 3000, and on spheres with thin grafted tubes (6 of radius
** 1.0 on R = 8, 12 of radius 1.25 on R = 10, 3 of radius 1.5 on R = 6;
** 6 to 9 vertices around): exact total +4, every face -1, 0 or +1, and
** every face's charge equal to the definition computed the long way
** (the wrapped transported angles plus the face's share of the angle
** defects, over pi, an integer to 1e-6). A constant 3D direction
** projected everywhere, and the same with every director flipped
** (head-tail symmetry) give the same charges.
*/
int test_analysis_charge_random(void) {
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, 5);
  static const int nus[] = {1, 3, 8, 16};
  static const int ns[] = {300, 3000};
  static const double thin[][4] = {{8, 6, 1.0, 12}, {10, 12, 1.25, 15}, {6, 3, 1.5, 10}};
  for (int mesh = 0; mesh < 9; mesh++) {
    tt_mesh *m;
    if (mesh < 4) {
      ASSERT_OK(tt_build_icosphere(nus[mesh], &m, NULL));
    } else if (mesh < 6) {
      tt_hydra_opts o;
      tt_hydra_defaults(&o);
      o.n = ns[mesh - 4];
      ASSERT_OK(tt_build_hydra(&o, &m));
    } else {
      if (thin_graft(thin[mesh - 6], &m)) return 1;
    }
    tt_sim *s;
    ASSERT_OK(nematic_sim(m, 3, &s));
    int np = 0, nm = 0, pmax = 0;
    for (int rep = 0; rep < 20; rep++) {
      random_field(s, rng);
      if (check_charges(s, "random field", &np, &nm)) return 1;
      ASSERT(np - nm == 4);
      if (check_direct(s)) return 1;
      pmax = np > pmax ? np : pmax;
    }
    printf("%s N=%d: random fields, up to %d +1/2 faces of %d\n",
           mesh < 4   ? "icosphere"
           : mesh < 6 ? "body plan"
                      : "thin tubes",
           s->m->nv, pmax, s->m->nf);
    /* a constant direction, projected, and its negative */
    signed char *q1 = malloc((size_t)s->m->nf), *q2 = malloc((size_t)s->m->nf);
    ASSERT(q1 && q2);
    const double d[3] = {0.3, -0.5, 0.81};
    for (int sg = 1; sg >= -1; sg -= 2) {
      for (int v = 0; v < s->m->nv; v++) {
        double e[3] = {sg * d[0], sg * d[1], sg * d[2]};
        if (tt_sim_set_director(s, v, e) != TT_OK) {
          double f[3] = {1, 0, 0};
          ASSERT_OK(tt_sim_set_director(s, v, f));
        }
      }
      int total;
      ASSERT_OK(tt_face_charges(s, sg > 0 ? q1 : q2, &total));
      ASSERT(total == 4);
    }
    ASSERT(memcmp(q1, q2, (size_t)s->m->nf) == 0);
    free(q1);
    free(q2);
    tt_sim_free(s);
  }
  gsl_rng_free(rng);
  return 0;
}

/*
** Fluctuating shapes and fields: 10^3 sweeps with every term of the
** paper on (kappa 10, kpar 20, kperp 30, eps_LL 6), from random
** directors, on an icosphere (N = 642) and the body plan (N = 600), and
** 200 on six tubes of radius 1.25 grafted on R = 8 (N = 1074):
** the invariants hold every 100 sweeps and the charges agree with the
** long-way definition face by face. On the sphere the field anneals
** towards the nematic ground state of a sphere, four +1/2 defects:
** after 10^3 sweeps at most 12 charged faces remain (measured: 4).
*/
int test_analysis_charge_sweeps(void) {
  static const double thin[4] = {8, 6, 1.25, 12};
  for (int mesh = 0; mesh < 3; mesh++) {
    tt_mesh *m;
    if (mesh == 0) {
      ASSERT_OK(tt_build_icosphere(8, &m, NULL));
    } else if (mesh == 1) {
      tt_hydra_opts o;
      tt_hydra_defaults(&o);
      o.n = 600;
      ASSERT_OK(tt_build_hydra(&o, &m));
    } else {
      if (thin_graft(thin, &m)) return 1;
    }
    tt_sim *s;
    ASSERT_OK(nematic_sim(m, 11, &s));
    paper_params(s, 10);
    int np = 0, nm = 0;
    for (int block = 0; block < (mesh < 2 ? 10 : 2); block++) {
      tt_sim_run(s, 100, 0, NULL);
      if (check_charges(s, "after sweeps", &np, &nm)) return 1;
      if (check_direct(s)) return 1;
    }
    printf("%s N=%d after %d sweeps: %d +1/2 and %d -1/2 faces\n",
           mesh == 0   ? "icosphere"
           : mesh == 1 ? "body plan"
                       : "thin tubes",
           s->m->nv, mesh < 2 ? 1000 : 200, np, nm);
    if (mesh == 0) ASSERT(np + nm <= 12);
    ASSERT(fx_brute_check(s->m) == 0);
    tt_sim_free(s);
  }
  return 0;
}

/*
** The coarsest closed mesh, a regular tetrahedron (edge 1.2): every
** vertex has Theta = pi, so every face's holonomy is Omega_f = 3 (pi/3)
** (2 pi - pi) / pi = pi, and its index (sum of three wrapped differences
** in [-3 pi/2, 3 pi/2) + pi) / 2 pi lies in [-1/4, 5/4): twice it is 0,
** 1 or 2. Over 500 random fields: the total is +4, every face is 0, 1 or
** 2 and equals the long-way definition, and both 2 (a face carrying +1
** alone) and 0 occur.
*/
int test_analysis_charge_tetra(void) {
  const int f[] = {0, 2, 1, 0, 1, 3, 1, 2, 3, 2, 0, 3};
  const double x[] = {
      0, 0, 0, 1.2, 0, 0, 0.6, 1.0392304845413264, 0, 0.6, 0.34641016151377546, 0.9797958971132712};
  tt_mesh *m;
  ASSERT_OK(tt_mesh_new(4, x, 4, f, &m));
  tt_sim *s;
  ASSERT_OK(nematic_sim(m, 8, &s));
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
  ASSERT(rng);
  gsl_rng_set(rng, 17);
  int seen[3] = {0, 0, 0};
  for (int rep = 0; rep < 500; rep++) {
    random_field(s, rng);
    signed char q[4];
    int total = -99;
    ASSERT_OK(tt_face_charges(s, q, &total));
    ASSERT(total == 4);
    for (int k = 0; k < 4; k++) {
      ASSERT(q[k] >= 0 && q[k] <= 2);
      seen[q[k]]++;
      ASSERT(face_charge_direct(s, k) == q[k]);
    }
  }
  printf("tetrahedron: faces with charge2 0, 1, 2: %d, %d, %d\n", seen[0], seen[1], seen[2]);
  ASSERT(seen[0] > 0 && seen[2] > 0);
  gsl_rng_free(rng);
  tt_sim_free(s);
  return 0;
}

/* a frame grown by a protocol (tests/data/README.md) */
static int load_frame(const char *name, tt_sim **s) {
  char path[1024], msg[256];
  snprintf(path, sizeof path, "%s/%s", TT_TEST_DATA_DIR, name);
  int st = tt_checkpoint_load(path, s, NULL, NULL, msg, sizeof msg);
  if (st) fprintf(stderr, "%s: %s\n", path, msg);
  ASSERT_OK(st);
  return 0;
}

/*
** Frames the overexpression protocol grew (tests/data/README.md): at N =
** 2000 after 31000 sweeps (nine tubes of radius 1.4-1.8 on the body, a
** scene where a count by parallel transport along the chords totals +1
** instead of +2, for its own field and for random fields alike) and at
** N = 1000 after 41000 sweeps (the whole surface a branched tube
** of radius ~1.4). The frame's own field and 10 random fields on each:
** exact total +4, every face -1, 0 or +1, every face equal to the
** definition computed the long way.
*/
int test_analysis_charge_frames(void) {
  static const char *const names[] = {"overexpress_n2000_31k.tt", "overexpress_n1000_41k.tt"};
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
  ASSERT(rng);
  gsl_rng_set(rng, 9);
  for (int i = 0; i < 2; i++) {
    tt_sim *s;
    if (load_frame(names[i], &s)) return 1;
    ASSERT(s->dir);
    int np, nm;
    if (check_charges(s, names[i], &np, &nm)) return 1;
    if (check_direct(s)) return 1;
    printf("%s: its own field has %d +1/2 and %d -1/2 faces\n", names[i], np, nm);
    for (int rep = 0; rep < 10; rep++) {
      random_field(s, rng);
      if (check_charges(s, "random field on a frame", NULL, NULL)) return 1;
      if (check_direct(s)) return 1;
    }
    tt_sim_free(s);
  }
  gsl_rng_free(rng);
  return 0;
}

/* the API's contract: no directors, bad arguments */
int test_analysis_charge_rejects(void) {
  tt_mesh *m;
  ASSERT_OK(tt_build_icosphere(2, &m, NULL));
  tt_sim *s;
  ASSERT_OK(tt_sim_new(m, 1, &s));
  signed char q[80];
  int total = 7;
  ASSERT(tt_face_charges(s, q, &total) == TT_EINVAL && total == 7);
  ASSERT_OK(tt_sim_set_terms(s, TT_TERM_LL));
  ASSERT_OK(tt_face_charges(s, q, NULL)); /* total may be NULL */
  ASSERT(tt_face_charges(s, NULL, &total) == TT_EINVAL);
  tt_defect d[4];
  int n = -1;
  ASSERT(tt_defects(s, q, 0, d, 4, &n) == TT_EINVAL);
  ASSERT(tt_defects(s, q, 2.5, NULL, 4, &n) == TT_EINVAL);
  ASSERT_OK(tt_defects(s, q, 2.5, NULL, 0, &n)); /* count only */
  ASSERT(n >= 1);
  tt_sim_free(s);
  return 0;
}

/* ---------------------------------------------------------------- */
/* constructed defects                                               */

/* the charged clusters (charge2 != 0) within r of p: their count and
** total charge */
static void near(const tt_defect *d, int nd, const double *p, double r, int *count, int *charge2) {
  *count = *charge2 = 0;
  for (int i = 0; i < nd; i++)
    if (d[i].charge2 && dist(d[i].x, p) <= r) {
      (*count)++;
      *charge2 += d[i].charge2;
    }
}

/* the defects of the current field (at most 256) */
static int defects(const tt_sim *s, tt_defect *d, int *nd) {
  signed char *q = malloc((size_t)s->m->nf);
  ASSERT(q);
  int total;
  ASSERT_OK(tt_face_charges(s, q, &total));
  ASSERT(total == 4);
  ASSERT_OK(tt_defects(s, q, TT_DEFECT_LINK, d, 256, nd));
  ASSERT(*nd <= 256);
  int sum = 0;
  for (int i = 0; i < *nd; i++) sum += d[i].charge2;
  ASSERT(sum == 4); /* clusters partition the charged faces */
  free(q);
  return 0;
}

/*
** Set the field: director at v = fn(position of v relative to the
** centre c, in c's tangent frame e1, e2, n). Directors that project to
** nothing (along the normal) fall back to e1.
*/
typedef void (*field_fn)(const double rel[3], const double e1[3], const double e2[3],
                         const double n[3], double d[3]);

static int set_field(tt_sim *s, int c, field_fn fn) {
  const double *xc = s->m->x + 3 * c, *nc = s->g.vn + TT_VN * c;
  double e1[3] = {1, 0, 0}, e2[3];
  double p = dot(e1, nc);
  if (fabs(p) > 0.9) {
    e1[0] = 0;
    e1[1] = 1;
    p = dot(e1, nc);
  }
  for (int k = 0; k < 3; k++) e1[k] -= p * nc[k];
  double l = sqrt(dot(e1, e1));
  for (int k = 0; k < 3; k++) e1[k] /= l;
  cross(nc, e1, e2);
  for (int v = 0; v < s->m->nv; v++) {
    double rel[3], d[3];
    for (int k = 0; k < 3; k++) rel[k] = s->m->x[3 * v + k] - xc[k];
    fn(rel, e1, e2, nc, d);
    if (v == c || tt_sim_set_director(s, v, d) != TT_OK) ASSERT_OK(tt_sim_set_director(s, v, e1));
  }
  tt_sim_refresh(s);
  return 0;
}

/* the polar angle about the centre, in its tangent plane */
static double polar(const double rel[3], const double e1[3], const double e2[3]) {
  return atan2(dot(rel, e2), dot(rel, e1));
}

/* aster: towards the centre (the tangent projection of -rel) */
static void f_aster(const double rel[3], const double e1[3], const double e2[3], const double n[3],
                    double d[3]) {
  (void)e1;
  (void)e2;
  (void)n;
  for (int k = 0; k < 3; k++) d[k] = -rel[k];
}

/* ring: the aster turned by 90 degrees, n_c x rel (azimuthal) */
static void f_ring(const double rel[3], const double e1[3], const double e2[3], const double n[3],
                   double d[3]) {
  (void)e1;
  (void)e2;
  cross(n, rel, d);
}

/* winding w of the director angle about the centre: angle w theta */
static double winding;
static void f_wind(const double rel[3], const double e1[3], const double e2[3], const double n[3],
                   double d[3]) {
  (void)n;
  double a = winding * polar(rel, e1, e2);
  for (int k = 0; k < 3; k++) d[k] = cos(a) * e1[k] + sin(a) * e2[k];
}

/*
** Constructed defects around a degree-6 vertex c of an icosphere of
** frequency 20 (N = 4002, R = 20.1): the aster and the ring give one +1
** cluster (charge2 = +2) within 2 a0 of c and no other charged cluster
** within 0.4 R; the director angle theta (the tangent projection of a
** fixed vector rotated by theta about c) gives +1 too, theta / 2 gives
** +1/2, -theta / 2 gives -1/2 and -theta gives -1, each alone within 0.4
** R. Totals are +4 throughout (the rest of the sphere compensates). Then
** the body plan's head (docs/model.md section 6): an aster and a ring about
** the apex give +1 at the apex.
*/
int test_analysis_defect_constructed(void) {
  tt_mesh *m;
  double R;
  ASSERT_OK(tt_build_icosphere(20, &m, &R));
  tt_sim *s;
  ASSERT_OK(nematic_sim(m, 2, &s));
  int c = 12 + 30 * 19 + 100; /* an interior lattice point of a face */
  ASSERT(s->m->deg[c] == 6);
  const double *xc = s->m->x + 3 * c;
  static tt_defect d[256];
  int nd, cnt, q2, cfar, qfar;
  struct {
    field_fn fn;
    double w;
    int want;
    const char *name;
  } cases[] = {{f_aster, 0, 2, "aster"},       {f_ring, 0, 2, "ring"},
               {f_wind, 1, 2, "theta"},        {f_wind, 0.5, 1, "theta/2"},
               {f_wind, -0.5, -1, "-theta/2"}, {f_wind, -1, -2, "-theta"}};
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    winding = cases[i].w;
    if (set_field(s, c, cases[i].fn)) return 1;
    if (check_charges(s, cases[i].name, NULL, NULL)) return 1;
    if (defects(s, d, &nd)) return 1;
    near(d, nd, xc, 2.0, &cnt, &q2);
    near(d, nd, xc, 0.4 * R, &cfar, &qfar);
    printf(
        "%-8s: %d clusters; within 2 a0 of the centre %d (charge2 %d), "
        "within 0.4 R %d (charge2 %d)\n",
        cases[i].name, nd, cnt, q2, cfar, qfar);
    ASSERT(cnt == 1 && q2 == cases[i].want);
    ASSERT(cfar == 1 && qfar == cases[i].want);
  }
  tt_sim_free(s);
  /* the body plan's head */
  tt_hydra_opts o;
  tt_hydra_defaults(&o);
  o.n = 2000;
  ASSERT_OK(tt_build_hydra(&o, &m));
  ASSERT_OK(nematic_sim(m, 4, &s));
  for (int ring = 0; ring < 2; ring++) {
    if (set_field(s, o.apex, ring ? f_ring : f_aster)) return 1;
    if (check_charges(s, ring ? "head ring" : "head aster", NULL, NULL)) return 1;
    if (defects(s, d, &nd)) return 1;
    near(d, nd, s->m->x + 3 * o.apex, 2.0, &cnt, &q2);
    near(d, nd, s->m->x + 3 * o.apex, 0.5 * o.radius, &cfar, &qfar);
    printf(
        "body plan head %s: %d clusters, within 2 a0 of the apex %d "
        "(charge2 %d), within R/2 %d\n",
        ring ? "ring" : "aster", nd, cnt, q2, cfar);
    ASSERT(cnt == 1 && q2 == 2 && cfar == 1);
  }
  tt_sim_free(s);
  return 0;
}

/*
** Clustering on a hand-made charge pattern: faces chosen on an
** icosphere of frequency 12, charges set directly. A +1/2 pair of
** adjacent faces is one cluster of charge2 +2 and two faces, with its
** position the mean of their centroids (1e-12); a face 10 a0 away is a
** cluster of its own; a +1/2, -1/2 pair is one neutral cluster; the
** link distance decides (pairs 2 a0 apart merge at link 2.5, not at
** 1.5). out may be shorter than the cluster count (*n counts all).
*/
int test_analysis_defect_clusters(void) {
  tt_mesh *m;
  ASSERT_OK(tt_build_icosphere(12, &m, NULL));
  tt_sim *s;
  ASSERT_OK(tt_sim_new(m, 1, &s));
  const tt_mesh *mm = s->m;
  signed char *q = calloc((size_t)mm->nf, 1);
  ASSERT(q);
  /* face 0 and the face across its first edge */
  int f0 = 0, f1 = mm->he_face[mm->f_he[0] ^ 1];
  double c0[3] = {0, 0, 0}, c1[3] = {0, 0, 0};
  for (int w = 0; w < 2; w++) {
    int h = mm->f_he[w ? f1 : f0];
    for (int k = 0; k < 3; k++, h = mm->he_next[h])
      for (int j = 0; j < 3; j++) (w ? c1 : c0)[j] += mm->x[3 * mm->he_to[h] + j] / 3;
  }
  /* a face about 10 a0 from face 0, and the face nearest 2 a0 from it */
  int ffar = -1, fnear = -1;
  double bfar = 1e9, bnear = 1e9;
  for (int f = 0; f < mm->nf; f++) {
    double c[3] = {0, 0, 0};
    int h = mm->f_he[f];
    for (int k = 0; k < 3; k++, h = mm->he_next[h])
      for (int j = 0; j < 3; j++) c[j] += mm->x[3 * mm->he_to[h] + j] / 3;
    double dd = dist(c, c0);
    if (fabs(dd - 10) < bfar) {
      bfar = fabs(dd - 10);
      ffar = f;
    }
  }
  double cf[3] = {0, 0, 0};
  {
    int h = mm->f_he[ffar];
    for (int k = 0; k < 3; k++, h = mm->he_next[h])
      for (int j = 0; j < 3; j++) cf[j] += mm->x[3 * mm->he_to[h] + j] / 3;
  }
  for (int f = 0; f < mm->nf; f++) {
    double c[3] = {0, 0, 0};
    int h = mm->f_he[f];
    for (int k = 0; k < 3; k++, h = mm->he_next[h])
      for (int j = 0; j < 3; j++) c[j] += mm->x[3 * mm->he_to[h] + j] / 3;
    double dd = dist(c, cf);
    if (fabs(dd - 2) < bnear) {
      bnear = fabs(dd - 2);
      fnear = f;
    }
  }
  q[f0] = 1;
  q[f1] = 1;
  q[ffar] = 1;
  q[fnear] = -1;
  tt_defect d[3];
  int n;
  ASSERT_OK(tt_defects(s, q, 2.5, d, 3, &n));
  ASSERT(n == 2);
  int ia = d[0].nfaces == 2 && d[0].charge2 == 2 ? 0 : 1;
  ASSERT(d[ia].charge2 == 2 && d[ia].nfaces == 2);
  for (int j = 0; j < 3; j++) ASSERT_NEAR(d[ia].x[j], 0.5 * (c0[j] + c1[j]), 1e-12);
  ASSERT(d[1 - ia].charge2 == 0 && d[1 - ia].nfaces == 2); /* neutral */
  ASSERT_OK(tt_defects(s, q, 1.5, d, 3, &n));
  ASSERT(n == 3);
  ASSERT_OK(tt_defects(s, q, 1.5, d, 1, &n)); /* out shorter than n */
  ASSERT(n == 3 && d[0].charge2 == 2);        /* lowest face first */
  memset(q, 0, (size_t)mm->nf);
  ASSERT_OK(tt_defects(s, q, 2.5, d, 3, &n));
  ASSERT(n == 0);
  free(q);
  tt_sim_free(s);
  return 0;
}

/* ---------------------------------------------------------------- */
/* the builder                                                       */

/*
** tt_build_tubes over k = 0..12 and a spread of body radii, tube radii
** and lengths: every mesh passes the kernel's checker and the
** brute-force one (all pairs); counts are consistent (N_T = 2(N - 2));
** each tube's tip vertex lies on its axis at the profile's height
** (1e-9), the base centre on the axis; TT_EINVAL for options out of
** range or tubes that do not fit, with *out NULL and outputs untouched.
*/
int test_analysis_build_tubes(void) {
  static const struct {
    double R, r, L;
    int kmax;
  } cases[] = {{10, 2.5, 15, 3},  {10, 2, 8, 3},     {8, 2.5, 10, 3},   {12, 3, 15, 3},
               {15, 2.2, 20, 12}, {20, 4, 25, 6},    {30, 2.5, 12, 12}, {14, 4.5, 20, 2},
               {8, 1.0, 12, 6},   {10, 1.25, 15, 3}, {6, 1.5, 10, 3}};
  char msg[256];
  int built = 0;
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++)
    for (int k = 0; k <= cases[i].kmax; k++) {
      tt_graft_opts o;
      tt_graft_defaults(&o);
      o.radius = cases[i].R;
      o.tube_radius = cases[i].r;
      o.tube_length = cases[i].L;
      o.k = k;
      tt_mesh *m;
      int st = tt_build_tubes(&o, &m);
      if (st)
        fprintf(stderr, "R %g r %g L %g k %d: status %d\n", cases[i].R, cases[i].r, cases[i].L, k,
                st);
      ASSERT_OK(st);
      built++;
      int cst = tt_mesh_check(m, 1, msg, sizeof msg);
      if (cst) fprintf(stderr, "%s\n", msg);
      ASSERT_OK(cst);
      if (k <= 3 || k == 12) ASSERT(fx_brute_check(m) == 0);
      ASSERT(m->nf == 2 * (m->nv - 2));
      ASSERT(fabs(o.body_radius - cases[i].R) < 1.5);
      int apex = 0;
      for (int v = 0; v < m->nv; v++) apex += m->tag[v] == TT_TAG_APEX;
      ASSERT(apex == k);
      for (int t = 0; t < k; t++) {
        const double *a = o.axis[t], *p = m->x + 3 * o.tip[t], *b = o.base[t];
        ASSERT(m->tag[o.tip[t]] == TT_TAG_APEX);
        ASSERT_NEAR(dot(a, a), 1, 1e-12);
        double pa = dot(p, a), ba = dot(b, a);
        double pp[3] = {p[0] - pa * a[0], p[1] - pa * a[1], p[2] - pa * a[2]};
        double bp[3] = {b[0] - ba * a[0], b[1] - ba * a[1], b[2] - ba * a[2]};
        ASSERT_NEAR(sqrt(dot(pp, pp)), 0, 1e-9);
        ASSERT_NEAR(sqrt(dot(bp, bp)), 0, 1e-9);
        /* apex height: cylinder start + cylinder + r, the cylinder being
        ** the length less the flare and the quarter circle */
        double lcyl = cases[i].L - o.flare[t] - 0.5 * PI * cases[i].r;
        ASSERT_NEAR(pa, ba + lcyl + cases[i].r, 1e-9);
        ASSERT(o.flare[t] >= 0 && o.flare[t] < 5);
        ASSERT(o.rim[t] >= cases[i].r + 0.2);
        for (int u = 0; u < t; u++) ASSERT(dot(a, o.axis[u]) < 0.5);
      }
      for (int t = k; t < TT_GRAFT_K_MAX; t++) ASSERT(o.tip[t] == -1);
      tt_mesh_free(m);
    }
  printf("%d graft meshes pass every invariant\n", built);
  /* out of range */
  static const double
      bad[][4] = {{3, 1, 2, 6},     {10, -1, 2.5, 12}, {10, 13, 2.5, 12},  {10, 1, 0.9, 12},
                  {10, 1, 3.6, 12}, {10, 1, 2.5, 3},   {10, 1, 2.5, 1001}, {NAN, 1, 2.5, 12},
                  {6, 12, 2, 12} /* twelve tubes of radius 2 on R = 6 do not fit */};
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    tt_graft_opts o;
    tt_graft_defaults(&o);
    o.radius = bad[i][0];
    o.k = (int)bad[i][1];
    o.tube_radius = bad[i][2];
    o.tube_length = bad[i][3];
    o.body_radius = -7;
    tt_mesh dummy, *m = &dummy;
    ASSERT(tt_build_tubes(&o, &m) == TT_EINVAL);
    ASSERT(m == NULL && o.body_radius == -7 && o.tip[0] == -1);
  }
  tt_mesh dummy, *m = &dummy;
  ASSERT(tt_build_tubes(NULL, &m) == TT_EINVAL && m == NULL);
  tt_graft_opts o;
  tt_graft_defaults(&o);
  ASSERT(tt_build_tubes(&o, NULL) == TT_EINVAL);
  ASSERT(o.radius == 10 && o.k == 1 && o.tube_radius == 2.5 && o.tube_length == 12);
  return 0;
}

/* ---------------------------------------------------------------- */
/* tubes                                                             */

/* the tubes of s with reference curvature 1 / r */
static int find_tubes(const tt_sim *s, double r, const tt_defect *d, int nd, tt_tube *t, int max,
                      int *n, int *vtube) {
  tt_tube_opts o;
  tt_tube_defaults(&o);
  o.c_ref = 1 / r;
  return tt_tubes(s, &o, d, nd, t, max, n, vtube);
}

/* the built tube (index into o) whose tip is nearest p */
static int match(const tt_sim *s, const tt_graft_opts *o, const double *p) {
  int best = -1;
  double bd = 1e9;
  for (int t = 0; t < o->k; t++) {
    double dd = dist(s->m->x + 3 * o->tip[t], p);
    if (dd < bd) {
      bd = dd;
      best = t;
    }
  }
  return best;
}

/*
** Check the detected tubes against the builder's: exactly k, each
** matched to a distinct built tube by its tip (within tip_tol of the
** built apex vertex), length within ltol and radius within rtol of the
** nominal ones (relative), radius_c1 within c1tol. Prints the numbers.
*/
static int check_tubes(const tt_sim *s, const tt_graft_opts *o, double ltol, double rtol,
                       double c1tol, double tip_tol, const char *what) {
  tt_tube t[TT_GRAFT_K_MAX + 2];
  int n, *vt = malloc(sizeof(int) * (size_t)s->m->nv);
  ASSERT(vt);
  ASSERT_OK(find_tubes(s, o->tube_radius, NULL, 0, t, TT_GRAFT_K_MAX + 2, &n, vt));
  printf("%s, k = %d: %d tubes", what, o->k, n);
  for (int i = 0; i < n && i < TT_GRAFT_K_MAX + 2; i++)
    printf(" [L %.2f r %.2f (c1: %.2f) N %d]", t[i].length, t[i].radius, t[i].radius_c1, t[i].nv);
  printf("\n");
  ASSERT(n == o->k);
  unsigned used = 0;
  for (int i = 0; i < n; i++) {
    int b = match(s, o, t[i].tip);
    ASSERT(b >= 0 && !(used & (1u << b)));
    used |= 1u << b;
    ASSERT(dist(t[i].tip, s->m->x + 3 * o->tip[b]) <= tip_tol);
    ASSERT(vt[o->tip[b]] == i);
    ASSERT_REL(t[i].length, o->tube_length, ltol);
    ASSERT_REL(t[i].radius, o->tube_radius, rtol);
    ASSERT_REL(t[i].radius_c1, o->tube_radius, c1tol);
    ASSERT(i == 0 || t[i].length <= t[i - 1].length);
    int cnt = 0;
    for (int v = 0; v < s->m->nv; v++) cnt += vt[v] == i;
    ASSERT(cnt == t[i].nv);
  }
  free(vt);
  return 0;
}

/* a sim on a sphere with k tubes (R = 10, r = 2.5, length 15) */
static int graft_sim(int k, unsigned long seed, tt_graft_opts *o, tt_sim **s) {
  tt_graft_defaults(o);
  o->radius = 10;
  o->tube_radius = 2.5;
  o->tube_length = 15;
  o->k = k;
  tt_mesh *m;
  int st = tt_build_tubes(o, &m);
  if (st) return st;
  return tt_sim_new(m, seed, s);
}

/*
** Built meshes: a plain icosphere (R = 10) and the body plan give no
** tube; spheres with k = 1, 2, 3 tubes (R = 10, r = 2.5, length 15, and
** R = 12, r = 2, length 10) give k tubes, each tip on its builder's apex
** (0.5 a0), length and both radii within 10% (measured: length within
** 2% of the builder's, radius within 2%, c1-radius within 4%). The
** length runs from the detected base, which lies inside the flare
** where its curvature falls below the grow threshold, to the apex.
*/
int test_analysis_tubes_built(void) {
  tt_mesh *m;
  ASSERT_OK(tt_build_icosphere(10, &m, NULL));
  tt_sim *s;
  ASSERT_OK(tt_sim_new(m, 1, &s));
  tt_tube t[4];
  int n;
  ASSERT_OK(find_tubes(s, 2.5, NULL, 0, t, 4, &n, NULL));
  ASSERT(n == 0);
  tt_sim_free(s);
  tt_hydra_opts h;
  tt_hydra_defaults(&h);
  h.n = 2000;
  ASSERT_OK(tt_build_hydra(&h, &m));
  ASSERT_OK(tt_sim_new(m, 1, &s));
  for (int i = 0; i < 2; i++) {
    ASSERT_OK(find_tubes(s, i ? 1.0 : 2.5, NULL, 0, t, 4, &n, NULL));
    ASSERT(n == 0);
  }
  tt_sim_free(s);
  for (int k = 1; k <= 3; k++) {
    tt_graft_opts o;
    ASSERT_OK(graft_sim(k, 1, &o, &s));
    if (check_tubes(s, &o, 0.1, 0.1, 0.1, 0.5, "built")) return 1;
    tt_sim_free(s);
    tt_graft_defaults(&o);
    o.radius = 12;
    o.tube_radius = 2;
    o.tube_length = 10;
    o.k = k;
    ASSERT_OK(tt_build_tubes(&o, &m));
    ASSERT_OK(tt_sim_new(m, 1, &s));
    if (check_tubes(s, &o, 0.1, 0.1, 0.1, 0.5, "built, thin")) return 1;
    tt_sim_free(s);
  }
  return 0;
}

/*
** Tube-stabilizing settings: kappa 20 everywhere; directors along the
** tube axes on the tubes (tagged vertices), random on the body; the
** anisotropic terms with kpar 20, kperp 200 everywhere and c_perp on
** the tubes at the value whose mean-field optimum (kappa (2H)^2 / 2 +
** kperp (H_perp - c_perp)^2 / 2 on a cylinder) is the built radius r:
** c_perp = sqrt((kappa + kperp) / kperp) / r; eps_LL 6. Without them a
** bare tube widens steadily (kappa 20: r 2.5 -> 2.9 in 200 sweeps).
*/
static int stabilize(tt_sim *s, const tt_graft_opts *o) {
  const double kappa = 20, kperp = 200;
  ASSERT_OK(tt_sim_set_terms(s, TT_TERM_ANISO | TT_TERM_LL));
  for (int v = 0; v < s->m->nv; v++) {
    int tube = s->m->tag[v] != TT_TAG_NONE;
    s->kappa[v] = kappa;
    s->kpar[v] = 20;
    s->kperp[v] = kperp;
    s->c_perp[v] = tube ? sqrt((kappa + kperp) / kperp) / o->tube_radius : 0;
    if (!tube) continue;
    const double *x = s->m->x + 3 * v;
    int best = 0;
    for (int t = 1; t < o->k; t++)
      if (dot(x, o->axis[t]) > dot(x, o->axis[best])) best = t;
    if (tt_sim_set_director(s, v, o->axis[best]) != TT_OK) {
      double e[3] = {o->axis[best][1], -o->axis[best][0], 0.3};
      ASSERT_OK(tt_sim_set_director(s, v, e));
    }
  }
  s->eps_ll = 6;
  tt_sim_refresh(s);
  return 0;
}

/*
** After 200 sweeps (stabilizing settings above) the k = 1, 2, 3 tubes
** are still found, k of them, tips within 2 a0 of the (moving) apex
** vertices, lengths and both radii within 10% of the built ones
** (measured here: lengths +1..+6%, radii +4..+6%; over 48 other seeds
** always k tubes, lengths -1..+8.5%, radii +2..+8%: the membrane itself
** relaxes, the tubes widen slightly and their junctions round off into
** necks). A plain sphere (R = 10, kappa 20) after 200 sweeps has none.
*/
int test_analysis_tubes_thermal(void) {
  for (int k = 1; k <= 3; k++) {
    tt_graft_opts o;
    tt_sim *s;
    ASSERT_OK(graft_sim(k, 100 + k, &o, &s));
    if (stabilize(s, &o)) return 1;
    tt_sim_run(s, 200, 0, NULL);
    ASSERT(fx_energy_drift(s) < 1e-8);
    if (check_tubes(s, &o, 0.1, 0.1, 0.1, 2.0, "200 sweeps")) return 1;
    tt_sim_free(s);
  }
  tt_mesh *m;
  ASSERT_OK(tt_build_icosphere(10, &m, NULL));
  tt_sim *s;
  ASSERT_OK(tt_sim_new(m, 7, &s));
  for (int v = 0; v < s->m->nv; v++) s->kappa[v] = 20;
  tt_sim_refresh(s);
  tt_sim_run(s, 200, 0, NULL);
  tt_tube t[4];
  int n;
  ASSERT_OK(find_tubes(s, 2.5, NULL, 0, t, 4, &n, NULL));
  printf("sphere after 200 sweeps: %d tubes\n", n);
  ASSERT(n == 0);
  tt_sim_free(s);
  return 0;
}

/*
** Charges at tips and bases, on one tube (R = 10, r = 2.5, length 15).
** (a) A fixed direction b perpendicular to the tube projected on the
** body, the axis projected on the tube: the tip's cap gathers +1
** (charge2 +2), the base, where the axial field meets the transverse
** one, -1 (two -1/2, or one -1), and the body's two poles along b carry
** +1 each (total +4). (b) The axis projected everywhere: +1 at the tip
** and none at the base (the body's field is radial about the tube).
*/
int test_analysis_tube_charges(void) {
  tt_graft_opts o;
  tt_sim *s;
  ASSERT_OK(graft_sim(1, 1, &o, &s));
  ASSERT_OK(tt_sim_set_terms(s, TT_TERM_LL));
  const double *a = o.axis[0];
  double b[3] = {1, 0, 0};
  double pb = dot(b, a);
  for (int k = 0; k < 3; k++) b[k] -= pb * a[k];
  double lb = sqrt(dot(b, b));
  for (int k = 0; k < 3; k++) b[k] /= lb;
  static tt_defect d[256];
  for (int pass = 0; pass < 2; pass++) {
    for (int v = 0; v < s->m->nv; v++) {
      int tube = s->m->tag[v] != TT_TAG_NONE;
      const double *dir = pass == 0 && !tube ? b : a;
      if (tt_sim_set_director(s, v, dir) != TT_OK) {
        const double *alt = dir == a ? b : a;
        ASSERT_OK(tt_sim_set_director(s, v, alt));
      }
    }
    tt_sim_refresh(s);
    int nd;
    if (check_charges(s, "tube field", NULL, NULL)) return 1;
    if (defects(s, d, &nd)) return 1;
    tt_tube t[2];
    int n;
    ASSERT_OK(find_tubes(s, o.tube_radius, d, nd, t, 2, &n, NULL));
    ASSERT(n == 1);
    int charged = 0;
    for (int i = 0; i < nd; i++) charged += d[i].charge2 != 0;
    printf("field %s: %d charged defects; tube tip charge2 %d, base charge2 %d\n",
           pass ? "axial" : "transverse", charged, t[0].tip_charge2, t[0].base_charge2);
    ASSERT(t[0].tip_charge2 == 2);
    ASSERT(t[0].base_charge2 == (pass ? 0 : -2));
  }
  tt_sim_free(s);
  return 0;
}

/*
** Tubes holding more area than the body: 3 tubes of radius 1.5 and
** length 20 on a body of R = 6 (tube area 1.2 x the body's), 12 of
** radius 1.0 and length 15 on R = 8 (1.6 x), with c_ref = 1 / r: k
** tubes, tips on the apexes, lengths within 10% (the base sits in the
** flare), the circumference radius within 10% (9 vertices around: the
** inscribed polygon is 2% short) and radius_c1 within 15% (the
** discrete shape operator of a 9-sided prism runs 5-13% high). The
** areas are summed in the test from the builder's tags.
*/
int test_analysis_tubes_dominate(void) {
  static const double cases[][4] = {{6, 3, 1.5, 20}, {8, 12, 1.0, 15}};
  for (int i = 0; i < 2; i++) {
    tt_graft_opts o;
    tt_graft_defaults(&o);
    o.radius = cases[i][0];
    o.k = (int)cases[i][1];
    o.tube_radius = cases[i][2];
    o.tube_length = cases[i][3];
    tt_mesh *m;
    ASSERT_OK(tt_build_tubes(&o, &m));
    tt_sim *s;
    ASSERT_OK(tt_sim_new(m, 1, &s));
    double at = 0, ab = 0;
    for (int f = 0; f < s->m->nf; f++) {
      int h = s->m->f_he[f], tube = 0;
      for (int c = 0; c < 3; c++, h = s->m->he_next[h])
        tube |= s->m->tag[s->m->he_to[h]] != TT_TAG_NONE;
      if (tube) at += s->g.fn[TT_FN * f + 3];
      else ab += s->g.fn[TT_FN * f + 3];
    }
    printf("tube area %.0f, body area %.0f\n", at, ab);
    ASSERT(at > ab);
    if (check_tubes(s, &o, 0.1, 0.1, 0.15, 0.5, "tubes dominate")) return 1;
    tt_sim_free(s);
  }
  return 0;
}

/*
** The tube detector on the frames the overexpression protocol grew
** (tests/data/README.md; c_perp = 1, kappa 10, kperp 30: the mean-field
** optimum radius sqrt((kappa + kperp) / kperp) / c_perp is 1.15, thermal
** tubes run wider). At N = 1000 the whole surface is a branched network
** of tubes with a few vertices of rest: the detector must split it into
** its arms (at least 5 counted by eye on a picture; a single component
** taken as one tube, as before the branch decomposition, covers 992 of
** 1000 vertices with a circumference radius of 4.9). At N = 2000 there
** are nine or more protrusions. On both: every tube holds its tip, no
** tube holds half the surface, both radii lie in [1, 2.6] (a tube that
** is two merged arms gives a circumference radius of 3 to 5), length at
** least a radius, parents from the list, and the tip is a closed cap:
** the angle defects (the discrete Gaussian curvature, computed here
** from the corner angles) of the tube's vertices within 2 radius_c1 of
** the tip sum to at least pi, half a hemisphere's 2 pi (measured:
** 0.72-0.92 of 2 pi; a tip on the flank of a tube would give about 0).
*/
int test_analysis_tubes_frames(void) {
  static const char *const names[] = {"overexpress_n1000_41k.tt", "overexpress_n2000_31k.tt"};
  static const int least[] = {5, 9};
  for (int i = 0; i < 2; i++) {
    tt_sim *s;
    if (load_frame(names[i], &s)) return 1;
    static tt_defect d[256];
    int nd;
    if (defects(s, d, &nd)) return 1;
    tt_tube t[64];
    int n, *vt = malloc(sizeof(int) * (size_t)s->m->nv);
    ASSERT(vt);
    ASSERT_OK(find_tubes(s, 1.0, d, nd, t, 64, &n, vt));
    printf("%s: %d tubes\n", names[i], n);
    ASSERT(n >= least[i] && n <= 64);
    for (int k = 0; k < n; k++) {
      int cnt = 0;
      for (int v = 0; v < s->m->nv; v++) cnt += vt[v] == k;
      printf("  L %5.2f r %.2f (c1: %.2f) N %3d parent %2d tip %+d base %+d\n", t[k].length,
             t[k].radius, t[k].radius_c1, t[k].nv, t[k].parent, t[k].tip_charge2,
             t[k].base_charge2);
      ASSERT(cnt == t[k].nv && vt[t[k].tip_vertex] == k);
      ASSERT(2 * t[k].nv < s->m->nv);
      ASSERT(t[k].radius >= 1 && t[k].radius <= 2.6);
      ASSERT(t[k].radius_c1 >= 1 && t[k].radius_c1 <= 2.6);
      ASSERT(t[k].parent >= -1 && t[k].parent < n && t[k].parent != k);
      ASSERT(t[k].length >= t[k].radius);
      double kcap = 0, rcap = 2 * t[k].radius_c1;
      for (int v = 0; v < s->m->nv; v++) {
        if (vt[v] != k || dist(s->m->x + 3 * v, t[k].tip) > rcap) continue;
        int nb[TT_DEG_MAX], dg = tt_mesh_ring(s->m, v, nb);
        double th = 0;
        for (int j = 0; j < dg; j++) th += corner(s->m->x, v, nb[j], nb[(j + 1) % dg]);
        kcap += 2 * PI - th;
      }
      printf("    cap: angle defect %.2f x 2 pi\n", kcap / (2 * PI));
      ASSERT(kcap >= PI);
    }
    free(vt);
    tt_sim_free(s);
  }
  return 0;
}

/*
** Nematic on a rigid sphere (Lubensky & Prost 1992; Nelson 2002): an
** icosphere of frequency 8 (N = 642, R = 8), Lebwohl-Lasher only, no
** shifts and no flips, annealed from random directors with beta eps_LL
** rising geometrically from 0.5 to 20 over 5000 sweeps in 20 steps. The
** ground state of a nematic on a sphere has four +1/2 defects at the
** corners of a regular tetrahedron, 109.47 degrees apart seen from the
** centre. Checked: positions and topology unchanged bit for bit, four
** charged clusters each of +1/2 (total +2 exactly), the mean of their six
** pairwise angles within 10 degrees of 109.47 (measured over seeds 1-16:
** 108.7-117.7, 15 of them within 1.3 degrees; a near-planar metastable
** arrangement gives the rest, random positions would average 90). Under
** 0.3 s in Release.
*/
int test_analysis_nematic_shell(void) {
  tt_mesh *m;
  double R;
  ASSERT_OK(tt_build_icosphere(8, &m, &R));
  tt_sim *s;
  ASSERT_OK(tt_sim_new(m, 1, &s));
  ASSERT_OK(tt_sim_set_terms(s, TT_TERM_LL));
  const tt_mesh *mm = s->m;
  double *x0 = malloc(sizeof(double) * 3 * (size_t)mm->nv);
  int *he0 = malloc(sizeof(int) * 2 * (size_t)mm->ne);
  ASSERT(x0 && he0);
  memcpy(x0, mm->x, sizeof(double) * 3 * (size_t)mm->nv);
  memcpy(he0, mm->he_to, sizeof(int) * 2 * (size_t)mm->ne);
  s->eps_ll = 1;
  s->weight[TT_MOVE_SHIFT] = 0;
  s->weight[TT_MOVE_FLIP] = 0;
  s->sigma_phi = 1.0;
  const int steps = 20;
  for (int k = 0; k < steps; k++) {
    s->beta = 0.5 * pow(20 / 0.5, (double)k / (steps - 1));
    tt_sim_refresh(s);
    tt_sim_run(s, 5000 / steps, 0, NULL);
  }
  ASSERT(memcmp(x0, mm->x, sizeof(double) * 3 * (size_t)mm->nv) == 0);
  ASSERT(memcmp(he0, mm->he_to, sizeof(int) * 2 * (size_t)mm->ne) == 0);
  free(x0);
  free(he0);
  static tt_defect d[256];
  int nd;
  if (defects(s, d, &nd)) return 1;
  double p[4][3];
  int nc = 0;
  for (int i = 0; i < nd; i++) {
    if (!d[i].charge2) continue;
    ASSERT(d[i].charge2 == 1);
    ASSERT(nc < 4);
    memcpy(p[nc++], d[i].x, sizeof p[0]);
  }
  ASSERT(nc == 4);
  double mean = 0;
  for (int i = 0; i < 4; i++)
    for (int j = i + 1; j < 4; j++) {
      double c = dot(p[i], p[j]) / sqrt(dot(p[i], p[i]) * dot(p[j], p[j]));
      mean += acos(c > 1 ? 1 : c) * 180 / PI / 6;
    }
  printf(
      "nematic shell N=%d: 4 +1/2 defects, mean angle %.1f degrees "
      "(tetrahedron 109.47), LL energy per bond %.3f\n",
      mm->nv, mean, s->e[TT_E_LL] / mm->ne);
  ASSERT(fabs(mean - 109.47) <= 10);
  tt_sim_free(s);
  return 0;
}

/* bad tube options */
int test_analysis_tubes_rejects(void) {
  tt_mesh *m;
  ASSERT_OK(tt_build_icosphere(4, &m, NULL));
  tt_sim *s;
  ASSERT_OK(tt_sim_new(m, 1, &s));
  tt_tube_opts o;
  tt_tube t[2];
  int n = -1;
  tt_tube_defaults(&o);
  ASSERT(o.c_ref == 1 && o.seed == 0.6 && o.grow == 0.4 && o.aniso == 0.5 && o.smooth == 1 &&
         o.min_nv == 20 && o.min_aspect == 1 && o.reach == 2 && o.branch == 2);
  ASSERT_OK(tt_tubes(s, &o, NULL, 0, NULL, 0, &n, NULL));
  ASSERT(n == 0);
  tt_tube_opts b = o;
  b.c_ref = 0;
  ASSERT(tt_tubes(s, &b, NULL, 0, t, 2, &n, NULL) == TT_EINVAL);
  b = o;
  b.seed = 0.3; /* below grow */
  ASSERT(tt_tubes(s, &b, NULL, 0, t, 2, &n, NULL) == TT_EINVAL);
  b = o;
  b.smooth = -1;
  ASSERT(tt_tubes(s, &b, NULL, 0, t, 2, &n, NULL) == TT_EINVAL);
  b = o;
  b.branch = -0.5;
  ASSERT(tt_tubes(s, &b, NULL, 0, t, 2, &n, NULL) == TT_EINVAL);
  ASSERT(tt_tubes(s, &o, NULL, 1, t, 2, &n, NULL) == TT_EINVAL);
  ASSERT(tt_tubes(s, &o, NULL, 0, NULL, 2, &n, NULL) == TT_EINVAL);
  tt_sim_free(s);
  return 0;
}
