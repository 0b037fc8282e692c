/*
** shape.c: spherical-harmonic modes of the radius of a closed surface
** (shape.h). One pass over the faces for the volume, the centroid of the
** solid and the solid-angle weights, one pass over the vertices for the
** harmonics (GSL's normalized associated Legendre functions, the
** azimuthal factors by the angle-addition recurrence).
*/
#include "shape.h"

#include "status.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_sf_legendre.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define TT_SQRT2 1.41421356237309504880
#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* the three vertices of face f, counter-clockwise from outside */
static void face_vertices(const tt_mesh *m, int f, int v[3]) {
  int h = m->f_he[f];
  v[0] = tt_he_from(m, h);
  v[1] = m->he_to[h];
  v[2] = m->he_to[m->he_next[h]];
}

static double dot(const double *a, const double *b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void cross(const double *a, const double *b, double *c) {
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

/* volume and centroid of the solid: the signed tetrahedra (0, a, b, c) */
static void solid_centroid(const tt_mesh *m, double *vol, double c[3]) {
  double v = 0, s[3] = {0, 0, 0};
  for (int f = 0; f < m->nf; f++) {
    int i[3];
    face_vertices(m, f, i);
    const double *a = m->x + 3 * TT_IX(i[0]), *b = m->x + 3 * TT_IX(i[1]),
                 *d = m->x + 3 * TT_IX(i[2]);
    double bxd[3];
    cross(b, d, bxd);
    double t = dot(a, bxd) / 6;
    v += t;
    for (int k = 0; k < 3; k++) s[k] += t * (a[k] + b[k] + d[k]) / 4;
  }
  *vol = v;
  for (int k = 0; k < 3; k++) c[k] = v != 0 ? s[k] / v : 0;
}

int tt_shape_modes(const tt_mesh *m, int lmax, double *a, tt_shape_info *info) {
  if (!m || !a || lmax < 0 || lmax > TT_SHAPE_LMAX) return TT_EINVAL;
  tt_shape_info in;
  memset(&in, 0, sizeof in);
  solid_centroid(m, &in.volume, in.centre);
  if (!(in.volume > 0) || !isfinite(in.volume)) {
    if (info) *info = in;
    return TT_EINVAL;
  }
  in.radius = cbrt(3 * in.volume / (4 * M_PI));

  int nv = m->nv;
  size_t nleg = gsl_sf_legendre_array_n((size_t)lmax);
  double *w = calloc(TT_IX(nv), sizeof *w);
  double *d = malloc(sizeof *d * 3 * TT_IX(nv));
  double *leg = malloc(sizeof *leg * nleg);
  double *cm = malloc(sizeof *cm * (TT_IX(lmax) + 1) * 2);
  if (!w || !d || !leg || !cm) {
    free(w);
    free(d);
    free(leg);
    free(cm);
    return TT_ENOMEM;
  }
  for (int v = 0; v < nv; v++)
    for (int k = 0; k < 3; k++) d[3 * v + k] = m->x[3 * v + k] - in.centre[k];

  /* solid angles (Van Oosterom & Strackee 1983), a third to each vertex */
  int st = TT_OK;
  for (int f = 0; f < m->nf; f++) {
    int i[3];
    face_vertices(m, f, i);
    const double *p = d + 3 * TT_IX(i[0]), *q = d + 3 * TT_IX(i[1]), *r = d + 3 * TT_IX(i[2]);
    double qxr[3];
    cross(q, r, qxr);
    double num = dot(p, qxr);
    double lp = sqrt(dot(p, p)), lq = sqrt(dot(q, q)), lr = sqrt(dot(r, r));
    double den = lp * lq * lr + dot(p, q) * lr + dot(p, r) * lq + dot(q, r) * lp;
    double om = 2 * atan2(num, den);
    if (!(num > 0)) in.nback++;
    in.solid += om;
    for (int k = 0; k < 3; k++) w[i[k]] += om / 3;
  }
  /* the signed solid angles sum to 4 pi times the number of times the
  ** surface winds around the centre: once, or the shape has no radius */
  if (!(fabs(in.solid - 4 * M_PI) <= 1e-6 * 4 * M_PI)) st = TT_EGEOM;
  if (info) *info = in;
  if (st != TT_OK) {
    free(w);
    free(d);
    free(leg);
    free(cm);
    return st;
  }

  int nc = (lmax + 1) * (lmax + 1);
  for (int k = 0; k < nc; k++) a[k] = 0;
  for (int v = 0; v < nv; v++) {
    const double *p = d + 3 * TT_IX(v);
    double r = sqrt(dot(p, p));
    double u = r / in.radius - 1;
    double x = p[2] / r;
    if (x > 1) x = 1;
    if (x < -1) x = -1;
    int gs = gsl_sf_legendre_array_e(GSL_SF_LEGENDRE_SPHARM, (size_t)lmax, x, 1.0, leg);
    if (gs != GSL_SUCCESS) {
      st = TT_EGSL;
      break;
    }
    /* cos(m phi), sin(m phi) from cos phi, sin phi */
    double rho = hypot(p[0], p[1]);
    double c1 = rho > 0 ? p[0] / rho : 1, s1 = rho > 0 ? p[1] / rho : 0;
    cm[0] = 1;
    cm[1] = 0;
    for (int mm = 1; mm <= lmax; mm++) {
      double c = cm[2 * (mm - 1)], s = cm[2 * (mm - 1) + 1];
      cm[2 * mm] = c * c1 - s * s1;
      cm[2 * mm + 1] = s * c1 + c * s1;
    }
    double wu = w[v] * u;
    for (int l = 0; l <= lmax; l++) {
      double *al = a + l * l + l; /* a_l0 */
      al[0] += wu * leg[gsl_sf_legendre_array_index((size_t)l, 0)];
      for (int mm = 1; mm <= l; mm++) {
        double y = TT_SQRT2 * wu * leg[gsl_sf_legendre_array_index((size_t)l, (size_t)mm)];
        al[mm] += y * cm[2 * mm];
        al[-mm] += y * cm[2 * mm + 1];
      }
    }
  }
  free(w);
  free(d);
  free(leg);
  free(cm);
  return st;
}

void tt_shape_power(const double *a, int lmax, double *p) {
  for (int l = 0; l <= lmax; l++) {
    double s = 0;
    for (int k = l * l; k < (l + 1) * (l + 1); k++) s += a[k] * a[k];
    p[l] = s / (2 * l + 1);
  }
}
