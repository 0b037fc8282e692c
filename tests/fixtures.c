/*
** fixtures.c: the flat slab, the brute-force invariant check and small
** helpers of the tests.
*/
#include "fixtures.h"
#include "build.h"
#include "energy.h"
#include "status.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* axial coordinates (q, r) of a hexagonal patch of radius R, ring by ring */
static int hex_index(int q, int r, int R) {
  /* row-major over r in [-R, R], q in [max(-R, -r-R), min(R, -r+R)] */
  int idx = 0;
  for (int rr = -R; rr < r; rr++) {
    int q0 = -R > -rr - R ? -R : -rr - R, q1 = R < -rr + R ? R : -rr + R;
    idx += q1 - q0 + 1;
  }
  int q0 = -R > -r - R ? -R : -r - R;
  return idx + (q - q0);
}

static int hex_dist(int q, int r) {
  int s = -q - r;
  int a = abs(q), b = abs(r), c = abs(s);
  return a > b ? (a > c ? a : c) : (b > c ? b : c);
}

int fx_slab(int R, tt_mesh **out, int *ninner) {
  const double l = 1.1, hgt = 1.1;
  int np = 3 * R * (R + 1) + 1; /* vertices of one patch */
  int nv = 2 * np, nrim = 6 * R;
  double *x = malloc(sizeof(double) * 3 * (size_t)nv);
  int *f = malloc(sizeof(int) * 3 * (size_t)(4 * nv));
  if (!x || !f) {
    free(x);
    free(f);
    return TT_ENOMEM;
  }
  for (int r = -R; r <= R; r++)
    for (int q = -R; q <= R; q++) {
      if (hex_dist(q, r) > R) continue;
      int i = hex_index(q, r, R);
      double px = l * (q + 0.5 * r), py = l * (sqrt(3.0) / 2 * r);
      x[3 * i] = px;
      x[3 * i + 1] = py;
      x[3 * i + 2] = hgt;
      x[3 * (np + i)] = px;
      x[3 * (np + i) + 1] = py;
      x[3 * (np + i) + 2] = 0;
    }
  int nf = 0;
  for (int r = -R; r <= R; r++)
    for (int q = -R; q <= R; q++) {
      /* the two lattice triangles with corner (q,r): (q,r),(q+1,r),(q,r+1)
      ** and (q,r),(q+1,r-1),(q+1,r) */
      int a = hex_dist(q, r) <= R, b = hex_dist(q + 1, r) <= R, c = hex_dist(q, r + 1) <= R,
          d = hex_dist(q + 1, r - 1) <= R;
      if (a && b && c) {
        int ia = hex_index(q, r, R), ib = hex_index(q + 1, r, R), ic = hex_index(q, r + 1, R);
        f[3 * nf] = ia;
        f[3 * nf + 1] = ib;
        f[3 * nf + 2] = ic;
        nf++; /* top, ccw from +z */
        f[3 * nf] = np + ia;
        f[3 * nf + 1] = np + ic;
        f[3 * nf + 2] = np + ib;
        nf++; /* bottom */
      }
      if (a && d && b) {
        int ia = hex_index(q, r, R), id = hex_index(q + 1, r - 1, R), ib = hex_index(q + 1, r, R);
        f[3 * nf] = ia;
        f[3 * nf + 1] = id;
        f[3 * nf + 2] = ib;
        nf++;
        f[3 * nf] = np + ia;
        f[3 * nf + 1] = np + ib;
        f[3 * nf + 2] = np + id;
        nf++;
      }
    }
  /* rim, walked counter-clockwise seen from +z */
  int *rim = malloc(sizeof(int) * (size_t)nrim);
  if (!rim) {
    free(x);
    free(f);
    return TT_ENOMEM;
  }
  static const int dir[6][2] = {{-1, 1}, {-1, 0}, {0, -1}, {1, -1}, {1, 0}, {0, 1}};
  int q = R, r = 0, k = 0; /* start at a corner, walk corner to corner */
  for (int side = 0; side < 6; side++)
    for (int step = 0; step < R; step++) {
      rim[k++] = hex_index(q, r, R);
      q += dir[side][0];
      r += dir[side][1];
    }
  /* orientation check of the walk: signed area */
  double area = 0;
  for (int i = 0; i < nrim; i++) {
    const double *p = x + 3 * rim[i], *s = x + 3 * rim[(i + 1) % nrim];
    area += p[0] * s[1] - p[1] * s[0];
  }
  int ccw = area > 0;
  for (int i = 0; i < nrim; i++) {
    int u = rim[ccw ? i : nrim - 1 - i], w = rim[ccw ? (i + 1) % nrim : (2 * nrim - 2 - i) % nrim];
    /* outward band: top u->w is ccw from +z, so the side face below it is
    ** (w, u, u') and (w, u', w') seen from outside */
    f[3 * nf] = w;
    f[3 * nf + 1] = u;
    f[3 * nf + 2] = np + u;
    nf++;
    f[3 * nf] = w;
    f[3 * nf + 1] = np + u;
    f[3 * nf + 2] = np + w;
    nf++;
  }
  free(rim);
  int st = tt_mesh_new(nv, x, nf, f, out);
  if (st == TT_OK && ninner) {
    int n = 0;
    for (int rr = -R; rr <= R; rr++)
      for (int qq = -R; qq <= R; qq++)
        if (hex_dist(qq, rr) < R) n++;
    *ninner = n;
  }
  free(x);
  free(f);
  return st;
}

typedef struct {
  int lo, hi, a, b;
} uedge;
static int uedge_cmp(const void *pa, const void *pb) {
  const uedge *p = pa, *q = pb;
  if (p->lo != q->lo) return p->lo < q->lo ? -1 : 1;
  return (p->hi > q->hi) - (p->hi < q->hi);
}

int fx_brute_check(const tt_mesh *m) {
  int nv = m->nv, nf = m->nf;
  int *f = malloc(sizeof(int) * 3 * (size_t)nf);
  uedge *ue = malloc(sizeof(uedge) * 3 * (size_t)nf);
  int *deg = calloc((size_t)nv, sizeof(int));
  int bad = 0;
  if (!f || !ue || !deg) {
    fprintf(stderr, "brute check: out of memory\n");
    bad = 1;
    goto out;
  }
  tt_mesh_faces(m, f);
  for (int i = 0; i < nf; i++)
    for (int k = 0; k < 3; k++) {
      int a = f[3 * i + k], b = f[3 * i + (k + 1) % 3];
      ue[3 * i + k] = (uedge){a < b ? a : b, a < b ? b : a, a, b};
    }
  qsort(ue, 3 * (size_t)nf, sizeof *ue, uedge_cmp);
  int ne = 0;
  for (int i = 0; i < 3 * nf; i += 2) {
    if (i + 1 >= 3 * nf || uedge_cmp(&ue[i], &ue[i + 1]) ||
        (i + 2 < 3 * nf && !uedge_cmp(&ue[i], &ue[i + 2]))) {
      fprintf(stderr, "brute check: edge %d-%d not in exactly two faces\n", ue[i].lo, ue[i].hi);
      bad = 1;
      goto out;
    }
    if (ue[i].a == ue[i + 1].a) {
      fprintf(stderr, "brute check: edge %d-%d used twice in the same direction\n", ue[i].lo,
              ue[i].hi);
      bad = 1;
      goto out;
    }
    deg[ue[i].lo]++;
    deg[ue[i].hi]++;
    ne++;
    double l2 = 0;
    for (int k = 0; k < 3; k++) {
      double d = m->x[3 * ue[i].lo + k] - m->x[3 * ue[i].hi + k];
      l2 += d * d;
    }
    if (!(l2 >= 1.0 && l2 < 3.0)) {
      fprintf(stderr, "brute check: tether %d-%d length %.9f\n", ue[i].lo, ue[i].hi, sqrt(l2));
      bad = 1;
      goto out;
    }
  }
  if (nv - ne + nf != 2) {
    fprintf(stderr, "brute check: Euler characteristic %d\n", nv - ne + nf);
    bad = 1;
    goto out;
  }
  for (int v = 0; v < nv; v++)
    if (deg[v] < 3 || deg[v] > 9) {
      fprintf(stderr, "brute check: vertex %d degree %d\n", v, deg[v]);
      bad = 1;
      goto out;
    }
  for (int i = 0; i < nv && !bad; i++)
    for (int j = i + 1; j < nv; j++) {
      double l2 = 0;
      for (int k = 0; k < 3; k++) {
        double d = m->x[3 * i + k] - m->x[3 * j + k];
        l2 += d * d;
      }
      if (!(l2 >= 1.0)) {
        fprintf(stderr, "brute check: vertices %d, %d at distance %.9f\n", i, j, sqrt(l2));
        bad = 1;
        break;
      }
    }
out:
  free(f);
  free(ue);
  free(deg);
  return bad;
}

int fx_sphere(int nu, unsigned long seed, unsigned terms, fx_coef c, tt_sim **out) {
  tt_mesh *m;
  int st = tt_build_icosphere(nu, &m, NULL);
  if (st || (st = tt_sim_new(m, seed, out))) return st;
  tt_sim *s = *out;
  if (terms && (st = tt_sim_set_terms(s, terms))) return st;
  for (int v = 0; v < s->m->nv; v++) {
    s->kappa[v] = c.kappa;
    if (s->kpar) {
      s->kpar[v] = c.kpar;
      s->kperp[v] = c.kperp;
      s->c_perp[v] = c.c_perp;
    }
  }
  s->eps_ll = c.eps_ll;
  tt_sim_refresh(s);
  return TT_OK;
}

double fx_energy_drift(const tt_sim *s) {
  double e[TT_NENERGY];
  if (tt_energy_full(s, e) != TT_OK) return INFINITY;
  double run = 0, full = 0, scale = 0;
  for (int k = 0; k < TT_NENERGY; k++) {
    run += s->e[k];
    full += e[k];
    scale += fabs(e[k]);
  }
  return fabs(run - full) / (scale > 0 ? scale : 1.0);
}

static int face_cmp(const void *pa, const void *pb) {
  const int *a = pa, *b = pb;
  for (int k = 0; k < 3; k++)
    if (a[k] != b[k]) return a[k] < b[k] ? -1 : 1;
  return 0;
}

void fx_canonical_faces(const tt_mesh *m, int *f) {
  tt_mesh_faces(m, f);
  for (int i = 0; i < m->nf; i++) {
    int *t = f + 3 * i;
    while (t[0] > t[1] || t[0] > t[2]) {
      int a = t[0];
      t[0] = t[1];
      t[1] = t[2];
      t[2] = a;
    }
  }
  qsort(f, (size_t)m->nf, 3 * sizeof(int), face_cmp);
}

typedef struct {
  const void *p;
  size_t n;
} span;

static int spans(const tt_sim *s, span *sp) {
  const tt_mesh *m = s->m;
  size_t nv = (size_t)m->nv, ne = (size_t)m->ne, nf = (size_t)m->nf;
  int k = 0;
  sp[k++] = (span){m->x, 3 * nv * sizeof(double)};
  sp[k++] = (span){m->he_to, 2 * ne * sizeof(int)};
  sp[k++] = (span){m->he_next, 2 * ne * sizeof(int)};
  sp[k++] = (span){m->he_face, 2 * ne * sizeof(int)};
  sp[k++] = (span){m->v_he, nv * sizeof(int)};
  sp[k++] = (span){m->f_he, nf * sizeof(int)};
  sp[k++] = (span){m->deg, nv * sizeof(int)};
  sp[k++] = (span){s->g.fn, TT_FN * nf * sizeof(double)};
  sp[k++] = (span){s->g.ed, TT_ED * ne * sizeof(double)};
  sp[k++] = (span){s->g.vn, TT_VN * nv * sizeof(double)};
  sp[k++] = (span){s->eb, nv * sizeof(double)};
  sp[k++] = (span){s->e, sizeof s->e};
  sp[k++] = (span){&s->volume, sizeof s->volume};
  sp[k++] = (span){s->cells.bucket, nv * sizeof(unsigned)};
  if (s->dir) {
    sp[k++] = (span){s->dir, 3 * nv * sizeof(double)};
    sp[k++] = (span){s->mdir, 3 * nv * sizeof(double)};
    sp[k++] = (span){s->ea, 2 * nv * sizeof(double)};
    sp[k++] = (span){s->ell, ne * sizeof(double)};
  }
  return k;
}

int fx_snapshot(const tt_sim *s, fx_snap *out) {
  span sp[20];
  int k = spans(s, sp);
  size_t n = 0;
  for (int i = 0; i < k; i++) n += sp[i].n;
  out->bytes = malloc(n);
  out->n = n;
  if (!out->bytes) return TT_ENOMEM;
  size_t o = 0;
  for (int i = 0; i < k; i++) {
    memcpy(out->bytes + o, sp[i].p, sp[i].n);
    o += sp[i].n;
  }
  return TT_OK;
}

long fx_snap_diff(const tt_sim *s, const fx_snap *snap) {
  span sp[20];
  int k = spans(s, sp);
  size_t o = 0;
  for (int i = 0; i < k; i++) {
    if (o + sp[i].n > snap->n) return (long)o;
    const unsigned char *p = sp[i].p;
    for (size_t j = 0; j < sp[i].n; j++)
      if (p[j] != snap->bytes[o + j]) return (long)(o + j);
    o += sp[i].n;
  }
  return o == snap->n ? -1 : (long)o;
}

void fx_snap_free(fx_snap *snap) {
  free(snap->bytes);
  snap->bytes = NULL;
}
