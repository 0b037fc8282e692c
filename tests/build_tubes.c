/*
** build_tubes.c: the sphere with grafted tubes, a test mesh with known
** protrusions (build_tubes.h). It cuts a pentagonal hole around
** icosahedron corners of an icosphere and stitches in, ring by ring, a
** flare that follows the hole's smoothed rim and turns circular, a
** cylinder and a hemispherical tip, with the ring tools of the body plan
** (build.h); it checks its result and retries with other collar settings.
** Nothing here prints or keeps state between calls.
*/
#include "build_tubes.h"
#include "status.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define BUILD_PI 3.14159265358979323846

#define GR_R_MIN 4.0 /* body radius range */
#define GR_R_MAX 200.0
#define GR_TR_MIN 1.0     /* least tube radius */
#define GR_TR_MAX 0.35    /* most tube radius over body radius */
#define GR_LEN_MAX 1000.0 /* most tube length */
#define GR_FLARE_H 1.05   /* rise per flare ring */
#define GR_FLARE_DR 0.5   /* most inward step per flare ring */
#define GR_NS 720         /* samples along a ring */
#define GR_GAP_MIN 0.2    /* the rim clears the tube radius by this much */
#define GR_NMODE \
  15 /* most Fourier modes kept of the rim's shape
                              (a pentagon: modes 0, 5, 10, 15) */

/* icosahedron corners in the order tubes take them: 0, 9, 2 are pairwise
** 116.6 degrees apart, 3 is antipodal to 0 */
static const int gr_corner[TT_GRAFT_K_MAX] = {0, 9, 2, 3, 7, 5, 10, 8, 11, 6, 1, 4};

void tt_graft_defaults(tt_graft_opts *o) {
  memset(o, 0, sizeof *o);
  o->radius = 10;
  o->k = 1;
  o->tube_radius = 2.5;
  o->tube_length = 12;
  for (int t = 0; t < TT_GRAFT_K_MAX; t++) o->tip[t] = -1;
}

/* the icosphere whose radius is nearest R (the radius grows about
** linearly with the frequency: estimate, then compare the neighbours) */
static int gr_sphere(double R, tt_mesh **out, double *radius) {
  double r8;
  tt_mesh *m;
  int st = tt_build_icosphere(8, &m, &r8);
  if (st) return st;
  tt_mesh_free(m);
  int nu0 = (int)lround(8 * R / r8), best = 1;
  double bd = INFINITY;
  for (int nu = nu0 - 1; nu <= nu0 + 1; nu++) {
    double r;
    if (nu < 1) continue;
    st = tt_build_icosphere(nu, &m, &r);
    if (st) return st;
    tt_mesh_free(m);
    if (fabs(r - R) < bd) {
      bd = fabs(r - R);
      best = nu;
    }
  }
  return tt_build_icosphere(best, out, radius);
}

/* u, w completing the unit vector a to a right-handed frame (u x w = a) */
static void gr_frame(const double a[3], double u[3], double w[3]) {
  double e[3] = {0, 0, 0};
  int i = fabs(a[0]) < fabs(a[1]) ? (fabs(a[0]) < fabs(a[2]) ? 0 : 2)
                                  : (fabs(a[1]) < fabs(a[2]) ? 1 : 2);
  e[i] = 1;
  double d = e[0] * a[0] + e[1] * a[1] + e[2] * a[2];
  for (int k = 0; k < 3; k++) u[k] = e[k] - d * a[k];
  double l = sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  for (int k = 0; k < 3; k++) u[k] /= l;
  w[0] = a[1] * u[2] - a[2] * u[1];
  w[1] = a[2] * u[0] - a[0] * u[2];
  w[2] = a[0] * u[1] - a[1] * u[0];
}

/*
** One tube. Its rim is a pentagonal ring of the body; the first nfl rings
** (the flare) follow the rim's shape gap inside it and turn circular
** step by step; then come the cylinder and the tip's quarter circle, in
** K equal arc-length steps, the last one the apex.
*/
typedef struct {
  double a[3], u[3], w[3];                         /* axis and azimuth frame */
  int d;                                           /* graph distance of the rim from the corner */
  int nrim;                                        /* rim vertices ... */
  int *rim;                                        /* ... their icosphere indices, by azimuth ... */
  double *az, *p, *z;                              /* ... their azimuths, distances from the axis
                          and heights */
  double pmean;                                    /* mean rim distance from the axis */
  double fc[2][GR_NMODE + 1], fs[2][GR_NMODE + 1]; /* the rim's distance
                                              from the axis and height,
                                              smoothed */
  int nmode;     /* modes kept (a third of the rim's vertices at most) */
  double dz;     /* height of the first ring above the smoothed rim */
  double r;      /* tube radius */
  double clear;  /* least distance of a rim vertex from the first ring */
  double gap;    /* the first ring runs this far inside the rim */
  double zc;     /* height of the cylinder's start along the axis */
  double r0mean; /* mean radius of the first ring */
  double r0min;  /* least radius of the first ring */
  int nfl;       /* flare rings */
  double lfl;    /* slant length of the flare along its mean profile */
  double lcyl;   /* cylinder length */
  double h;      /* arc-length step of the cylinder and tip rings */
  int K;         /* cylinder and tip rings 0..K, ring K the apex */
} gr_tube;

/* axial height, distance from the axis and azimuth of x */
static void gr_cyl(const gr_tube *t, const double *x, double *z, double *p, double *az) {
  *z = x[0] * t->a[0] + x[1] * t->a[1] + x[2] * t->a[2];
  double xu = x[0] * t->u[0] + x[1] * t->u[1] + x[2] * t->u[2];
  double xw = x[0] * t->w[0] + x[1] * t->w[1] + x[2] * t->w[2];
  *p = sqrt(xu * xu + xw * xw);
  if (az) *az = atan2(xw, xu);
}

/* distance from the axis (what = 0) or height (what = 1) of the rim at
** azimuth ang, linear in azimuth between rim vertices */
static double gr_rim_at(const gr_tube *t, int what, double ang) {
  int n = t->nrim, i = 0;
  while (i < n && t->az[i] <= ang) i++;
  int i0 = (i + n - 1) % n, i1 = i % n;
  double a0 = t->az[i0], a1 = t->az[i1];
  if (a1 <= a0) a1 += 2 * BUILD_PI;
  double b = ang;
  while (b < a0) b += 2 * BUILD_PI;
  double u = (b - a0) / (a1 - a0);
  const double *v = what ? t->z : t->p;
  return (1 - u) * v[i0] + u * v[i1];
}

/* the smoothed rim: Fourier modes 0..nmode of its distance from the axis
** and of its height */
static void gr_rim_smooth(gr_tube *t) {
  enum { NS = 360 };
  t->nmode = t->nrim / 3 < GR_NMODE ? t->nrim / 3 : GR_NMODE;
  for (int w = 0; w < 2; w++)
    for (int q = 0; q <= GR_NMODE; q++) t->fc[w][q] = t->fs[w][q] = 0;
  for (int i = 0; i < NS; i++) {
    double ang = -BUILD_PI + 2 * BUILD_PI * (i + 0.5) / NS;
    for (int w = 0; w < 2; w++) {
      double v = gr_rim_at(t, w, ang);
      for (int q = 0; q <= t->nmode; q++) {
        t->fc[w][q] += v * cos(q * ang) * (q ? 2.0 : 1.0) / NS;
        t->fs[w][q] += v * sin(q * ang) * (q ? 2.0 : 1.0) / NS;
      }
    }
  }
}

static double gr_smooth_at(const gr_tube *t, int what, double ang) {
  double v = 0;
  for (int q = 0; q <= t->nmode; q++)
    v += t->fc[what][q] * cos(q * ang) + t->fs[what][q] * sin(q * ang);
  return v;
}

/*
** The first ring at azimuth ang: gap inside the smoothed rim (but never
** below r), dz above the smoothed rim's height.
*/
static void gr_first(const gr_tube *t, double ang, double *rho, double *z) {
  *rho = fmax(t->r, gr_smooth_at(t, 0, ang) - t->gap);
  *z = gr_smooth_at(t, 1, ang) + t->dz;
}

/* the least dz that keeps every rim vertex at least clear from the first
** ring (checked at GR_NS azimuths) */
static double gr_first_dz(const gr_tube *t) {
  double dz = -INFINITY;
  for (int i = 0; i < GR_NS; i++) {
    double ang = -BUILD_PI + 2 * BUILD_PI * i / GR_NS;
    double rho = fmax(t->r, gr_smooth_at(t, 0, ang) - t->gap);
    double zs = gr_smooth_at(t, 1, ang);
    for (int q = 0; q < t->nrim; q++) {
      double dx = rho * cos(ang) - t->p[q] * cos(t->az[q]);
      double dy = rho * sin(ang) - t->p[q] * sin(t->az[q]);
      double c2 = t->clear * t->clear - dx * dx - dy * dy;
      if (c2 > 0) dz = fmax(dz, t->z[q] + sqrt(c2) - zs);
    }
  }
  return dz;
}

/* the cylinder and tip profile at arc length s from the cylinder's start
** (height zc): radius and height; returns the tag */
static int gr_point(const gr_tube *t, double zc, double s, double *rho, double *z) {
  if (s <= t->lcyl) {
    *rho = t->r;
    *z = zc + s;
    return TT_TAG_CYLINDER;
  }
  double th = fmin((s - t->lcyl) / t->r, 0.5 * BUILD_PI);
  *rho = t->r * cos(th);
  *z = zc + t->lcyl + t->r * sin(th);
  return TT_TAG_CAP;
}

typedef struct {
  double key;
  int v;
} gr_key;

static int gr_key_cmp(const void *pa, const void *pb) {
  double a = ((const gr_key *)pa)->key, b = ((const gr_key *)pb)->key;
  return a < b ? -1 : a > b;
}

/*
** Graph distance from the corner into dist (queue: scratch of nv), then
** the rim: the first ring of graph distance whose vertices all lie at
** least r from the axis, sorted by azimuth. The first ring's height z1
** keeps every rim vertex t->clear from the first ring. TT_EINVAL when no
** ring clears r, TT_ENOMEM.
*/
static int gr_rim(const tt_mesh *m, int corner, double r, int *dist, int *queue, gr_key *key,
                  gr_tube *t) {
  const double *xc = m->x + 3 * corner;
  double l = sqrt(xc[0] * xc[0] + xc[1] * xc[1] + xc[2] * xc[2]);
  for (int k = 0; k < 3; k++) t->a[k] = xc[k] / l;
  gr_frame(t->a, t->u, t->w);
  t->r = r;
  int tail = tt_mesh_rings(m, corner, m->nv, dist, queue);
  /* the queue holds the vertices by distance */
  for (int i = 0; i < tail;) {
    int d = dist[queue[i]], j = i;
    double pmin = INFINITY, z, p;
    for (; j < tail && dist[queue[j]] == d; j++) {
      gr_cyl(t, m->x + 3 * queue[j], &z, &p, NULL);
      pmin = fmin(pmin, p);
    }
    if (d == 0 || pmin < r + GR_GAP_MIN) {
      i = j;
      continue;
    }
    int n = j - i;
    t->d = d;
    t->nrim = n;
    t->rim = malloc(sizeof(int) * (size_t)n);
    t->az = malloc(sizeof(double) * (size_t)n);
    t->p = malloc(sizeof(double) * (size_t)n);
    t->z = malloc(sizeof(double) * (size_t)n);
    if (!t->rim || !t->az || !t->p || !t->z) return TT_ENOMEM;
    for (int q = 0; q < n; q++) {
      gr_cyl(t, m->x + 3 * queue[i + q], &z, &p, &key[q].key);
      key[q].v = queue[i + q];
    }
    qsort(key, (size_t)n, sizeof *key, gr_key_cmp);
    t->pmean = 0;
    for (int q = 0; q < n; q++) {
      t->rim[q] = key[q].v;
      gr_cyl(t, m->x + 3 * key[q].v, &t->z[q], &t->p[q], &t->az[q]);
      t->pmean += t->p[q] / n;
    }
    gr_rim_smooth(t);
    t->dz = gr_first_dz(t);
    /* the first ring at the rim's azimuths and half-way between them */
    double zmin = INFINITY, zmax = -INFINITY, dmax = 0;
    t->r0mean = 0;
    t->r0min = INFINITY;
    for (int q = 0; q < 2 * n; q++) {
      double a1 = t->az[(q / 2 + 1) % n];
      if (q / 2 + 1 == n) a1 += 2 * BUILD_PI;
      double ang = q % 2 ? 0.5 * (t->az[q / 2] + a1) : t->az[q / 2], r0, z0;
      if (ang > BUILD_PI) ang -= 2 * BUILD_PI;
      gr_first(t, ang, &r0, &z0);
      zmin = fmin(zmin, z0);
      zmax = fmax(zmax, z0);
      dmax = fmax(dmax, r0 - r);
      t->r0mean += r0 / (2 * n);
      t->r0min = fmin(t->r0min, r0);
    }
    t->nfl = dmax > 0.05 ? (int)ceil(dmax / GR_FLARE_DR) : zmax - zmin > 0.05;
    t->zc = zmax + t->nfl * GR_FLARE_H;
    double dr = t->nfl ? (t->r0mean - r) / t->nfl : 0;
    t->lfl = t->nfl * sqrt(GR_FLARE_H * GR_FLARE_H + dr * dr);
    return TT_OK;
  }
  return TT_EINVAL;
}

static void gr_free_tubes(gr_tube *tb, int k) {
  for (int t = 0; t < k; t++) {
    free(tb[t].rim);
    free(tb[t].az);
    free(tb[t].p);
    free(tb[t].z);
  }
}

/* point of flare ring j at azimuth ang (radius and height blend the first
** ring into the cylinder's start linearly) */
static void gr_flare_at(const gr_tube *t, int j, double ang, double *x) {
  double r0, z0, u = (double)j / t->nfl;
  gr_first(t, fmod(fmod(ang + BUILD_PI, 2 * BUILD_PI) + 2 * BUILD_PI, 2 * BUILD_PI) - BUILD_PI, &r0,
           &z0);
  double rho = r0 + (t->r - r0) * u, z = z0 + (t->zc - z0) * u;
  double cu = rho * cos(ang), cw = rho * sin(ang);
  for (int c = 0; c < 3; c++) x[c] = z * t->a[c] + cu * t->u[c] + cw * t->w[c];
}

/* perimeter of flare ring j sampled from azimuth phase; the cumulative
** length at each sample into cum (GR_NS + 1) when not NULL */
static double gr_flare_perimeter(const gr_tube *t, int j, double phase, double *cum) {
  double prev[3], cur[3], l = 0;
  gr_flare_at(t, j, phase, prev);
  if (cum) cum[0] = 0;
  for (int i = 1; i <= GR_NS; i++) {
    gr_flare_at(t, j, phase + 2 * BUILD_PI * i / GR_NS, cur);
    l += sqrt((cur[0] - prev[0]) * (cur[0] - prev[0]) + (cur[1] - prev[1]) * (cur[1] - prev[1]) +
              (cur[2] - prev[2]) * (cur[2] - prev[2]));
    if (cum) cum[i] = l;
    memcpy(prev, cur, sizeof cur);
  }
  return l;
}

/* vertex count of ring j of tube t: the flare's from its perimeter (equal
** arc-length spacing near TT_RING_CHORD), the rest from the ring's radius */
static int gr_ring_size(const gr_tube *t, int j) {
  if (j < t->nfl) {
    double l = gr_flare_perimeter(t, j, -BUILD_PI, NULL);
    int m = (int)lround(l / TT_RING_CHORD);
    while (m > 3 && l / m < TT_RING_CHORD_MIN + 0.02) m--;
    while (l / m > TT_RING_CHORD_MAX && l / (m + 1) >= TT_RING_CHORD_MIN + 0.02) m++;
    return m;
  }
  if (j == t->nfl + t->K) return 1;
  double rho, z;
  gr_point(t, 0, (j - t->nfl) * t->h, &rho, &z);
  return tt_ring_size(rho);
}

/* positions and tags of ring j (size vertices from x, the first at
** azimuth phase; flare rings at equal arc-length steps) */
static void gr_ring(const gr_tube *t, int j, int size, double phase, double *x,
                    unsigned char *tag) {
  if (j < t->nfl) {
    double cum[GR_NS + 1];
    double l = gr_flare_perimeter(t, j, phase, cum);
    int s = 0;
    for (int i = 0; i < size; i++) {
      double target = l * i / size;
      while (s < GR_NS - 1 && cum[s + 1] < target) s++;
      double ds = cum[s + 1] - cum[s];
      double u = ds > 0 ? (target - cum[s]) / ds : 0;
      gr_flare_at(t, j, phase + 2 * BUILD_PI * (s + u) / GR_NS, x + 3 * i);
      tag[i] = TT_TAG_CYLINDER;
    }
    return;
  }
  for (int i = 0; i < size; i++) {
    double ang = phase + 2 * BUILD_PI * i / size, rho, z;
    int tg;
    if (j == t->nfl + t->K) {
      gr_point(t, t->zc, t->lcyl + 0.5 * BUILD_PI * t->r, &rho, &z);
      rho = 0;
      tg = TT_TAG_APEX;
    } else {
      tg = gr_point(t, t->zc, (j - t->nfl) * t->h, &rho, &z);
    }
    double cu = rho * cos(ang), cw = rho * sin(ang);
    for (int c = 0; c < 3; c++) x[3 * i + c] = z * t->a[c] + cu * t->u[c] + cw * t->w[c];
    tag[i] = (unsigned char)tg;
  }
}

/*
** One attempt at the graft on the icosphere m0 (radius R) with the given
** collar settings: TT_EGEOM when the result fails the invariants.
*/
static int gr_build(tt_graft_opts *o, const tt_mesh *m0, double R, double clear, double gap,
                    tt_mesh **out) {
  const int k = o->k;
  const double r = o->tube_radius, L = o->tube_length;
  gr_tube tb[TT_GRAFT_K_MAX];
  memset(tb, 0, sizeof tb);
  for (int t = 0; t < k; t++) {
    tb[t].clear = clear;
    tb[t].gap = gap;
  }
  int nv0 = m0->nv, tip[TT_GRAFT_K_MAX];
  int *dist = malloc(sizeof(int) * (size_t)nv0);
  int *queue = malloc(sizeof(int) * (size_t)nv0);
  int *owner = malloc(sizeof(int) * (size_t)nv0);
  int *map = malloc(sizeof(int) * (size_t)nv0);
  gr_key *key = malloc(sizeof(gr_key) * (size_t)nv0);
  double *x = NULL;
  int *f = NULL;
  unsigned char *tag = NULL;
  int st = TT_ENOMEM;
  if (!dist || !queue || !owner || !map || !key) goto done;
  /* owner: t on tube t's cut-out and rim, k + t on the ring just outside
  ** its rim (kept body), -1 elsewhere; no vertex may be claimed twice, so
  ** at least one ring of body separates two rims */
  for (int v = 0; v < nv0; v++) {
    owner[v] = -1;
    map[v] = -1;
  }
  st = TT_OK;
  for (int t = 0; t < k && st == TT_OK; t++) {
    st = gr_rim(m0, gr_corner[t], r, dist, queue, key, &tb[t]);
    for (int v = 0; v < nv0 && st == TT_OK; v++) {
      if (dist[v] < 0 || dist[v] > tb[t].d + 1) continue;
      if (owner[v] >= 0) st = TT_EINVAL;
      owner[v] = dist[v] <= tb[t].d ? t : k + t;
    }
  }
  if (st) goto done;
  /* numbering: the rims first (each contiguous, by azimuth), then the
  ** rest of the kept body, then the tube rings from first ring to apex */
  int nv = 0;
  for (int t = 0; t < k; t++)
    for (int i = 0; i < tb[t].nrim; i++) map[tb[t].rim[i]] = nv++;
  for (int v = 0; v < nv0; v++)
    if (owner[v] < 0 || owner[v] >= k) map[v] = nv++;
  const int nbody = nv;
  /* cylinder and tip rings at equal arc-length steps, far enough apart on
  ** the tip's quarter circle */
  double hmin = TT_RING_STEP_MIN;
  if (2 * r > TT_RING_GAP_MIN) hmin = fmax(hmin, 2 * r * asin(TT_RING_GAP_MIN / (2 * r)));
  for (int t = 0; t < k; t++) {
    gr_tube *tu = &tb[t];
    tu->lcyl = L - tu->lfl - 0.5 * BUILD_PI * r;
    if (tu->lcyl < 1) {
      st = TT_EINVAL;
      goto done;
    }
    double sc = tu->lcyl + 0.5 * BUILD_PI * r;
    tu->K = (int)floor(sc / hmin);
    if (tu->K < 2) tu->K = 2;
    tu->h = sc / tu->K;
    for (int j = 0; j <= tu->nfl + tu->K; j++) nv += gr_ring_size(tu, j);
  }
  const int nf = 2 * (nv - 2);
  x = malloc(sizeof(double) * 3 * (size_t)nv);
  tag = calloc((size_t)nv, 1);
  f = malloc(sizeof(int) * 3 * (size_t)nf);
  if (!x || !tag || !f) {
    st = TT_ENOMEM;
    goto done;
  }
  for (int v = 0; v < nv0; v++)
    if (map[v] >= 0) memcpy(x + 3 * map[v], m0->x + 3 * v, sizeof(double) * 3);
  /* the body's faces outside the cut-outs (none spans a hole: a rim is a
  ** single ring of graph distance, so no face has all corners on it) */
  int nfo = 0;
  for (int g = 0; g < m0->nf; g++) {
    int h = m0->f_he[g];
    int a = tt_he_from(m0, h), b = m0->he_to[h], c = m0->he_to[m0->he_next[h]];
    if (map[a] < 0 || map[b] < 0 || map[c] < 0) continue;
    int *q = f + 3 * nfo++;
    q[0] = map[a];
    q[1] = map[b];
    q[2] = map[c];
  }
  /* the tubes: rim to first ring, ring to ring, last ring to apex; each
  ** ring half a step of the ring below on */
  int next = nbody, rim0 = 0;
  for (int t = 0; t < k; t++) {
    gr_tube *tu = &tb[t];
    int prev0 = rim0, prevn = tu->nrim;
    double phase = tu->az[0];
    for (int j = 0; j <= tu->nfl + tu->K; j++) {
      int size = gr_ring_size(tu, j);
      phase = fmod(phase + BUILD_PI / prevn, 2 * BUILD_PI);
      gr_ring(tu, j, size, phase, x + 3 * next, tag + next);
      if (size == 1) tip[t] = next;
      if (nfo + (prevn > 1) * prevn + (size > 1) * size > nf) {
        st = TT_ETOPO;
        goto done;
      }
      nfo += tt_ring_zip(f + 3 * nfo, x, prev0, prevn, next, size);
      prev0 = next;
      prevn = size;
      next += size;
    }
    rim0 += tu->nrim;
  }
  st = nfo == nf && next == nv ? tt_mesh_new(nv, x, nf, f, out) : TT_ETOPO;
  if (st == TT_OK) {
    memcpy((*out)->tag, tag, (size_t)nv);
    if (tt_mesh_check(*out, 1, NULL, 0) != TT_OK) {
      tt_mesh_free(*out);
      *out = NULL;
      st = TT_EGEOM;
    }
  }
  if (st == TT_OK) {
    o->body_radius = R;
    for (int t = 0; t < TT_GRAFT_K_MAX; t++) {
      int on = t < k;
      o->tip[t] = on ? tip[t] : -1;
      o->rim[t] = on ? tb[t].pmean : 0;
      o->flare[t] = on ? tb[t].lfl : 0;
      for (int c = 0; c < 3; c++) {
        o->axis[t][c] = on ? tb[t].a[c] : 0;
        o->base[t][c] = on ? tb[t].zc * tb[t].a[c] : 0;
      }
    }
  }
done:
  gr_free_tubes(tb, k);
  free(dist);
  free(queue);
  free(owner);
  free(map);
  free(key);
  free(x);
  free(tag);
  free(f);
  return st;
}

int tt_build_tubes(tt_graft_opts *o, tt_mesh **out) {
  /* collar settings tried in turn: (least rim clearance, first ring's
  ** inset); the first passes over the tested range but for a few corner
  ** cases that the others catch */
  static const double try[][2] = {{1.08, 0.3},  {1.1, 0.35}, {1.05, 0.25},
                                  {1.05, 0.35}, {1.1, 0.25}, {1.12, 0.4}};
  if (!out) return TT_EINVAL;
  *out = NULL;
  if (!o || !(o->radius >= GR_R_MIN && o->radius <= GR_R_MAX) || o->k < 0 ||
      o->k > TT_GRAFT_K_MAX ||
      !(o->tube_radius >= GR_TR_MIN && o->tube_radius <= GR_TR_MAX * o->radius) ||
      !(o->tube_length >= 0.5 * BUILD_PI * o->tube_radius && o->tube_length <= GR_LEN_MAX))
    return TT_EINVAL;
  tt_mesh *m0;
  double R;
  int st = gr_sphere(o->radius, &m0, &R);
  if (st) return st;
  st = TT_EGEOM;
  for (size_t i = 0; i < sizeof try / sizeof try[0] && st == TT_EGEOM; i++)
    st = gr_build(o, m0, R, try[i][0], try[i][1], out);
  tt_mesh_free(m0);
  return st;
}
