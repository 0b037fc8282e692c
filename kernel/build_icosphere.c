/*
** build_icosphere.c: the geodesic class-I icosphere. It cuts every
** icosahedron face into nu^2 triangles on a barycentric lattice; corner and
** edge vertices shared by several faces are numbered once, by index
** arithmetic (never by matching coordinates), then everything is projected
** onto the unit sphere and scaled so the shortest tether is 1.02. Nothing
** here prints or keeps state between calls.
*/
#include "build.h"
#include "status.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define BUILD_PHI 1.61803398874989484820 /* golden ratio */


#define ICO_EDGE 1.02 /* shortest tether after scaling */

static const double ico_x[12][3] = {{-1, BUILD_PHI, 0},  {1, BUILD_PHI, 0},   {-1, -BUILD_PHI, 0},
                                    {1, -BUILD_PHI, 0},  {0, -1, BUILD_PHI},  {0, 1, BUILD_PHI},
                                    {0, -1, -BUILD_PHI}, {0, 1, -BUILD_PHI},  {BUILD_PHI, 0, -1},
                                    {BUILD_PHI, 0, 1},   {-BUILD_PHI, 0, -1}, {-BUILD_PHI, 0, 1}};

/* counter-clockwise seen from outside */
static const int ico_f[20][3] = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                 {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                 {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                 {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};

/* x = normalize(wa A + wb B + wc C) over icosahedron corners a, b, c */
static void ico_point(double *x, int a, double wa, int b, double wb, int c, double wc) {
  double p[3], l2 = 0;
  for (int k = 0; k < 3; k++) {
    p[k] = wa * ico_x[a][k] + wb * ico_x[b][k] + wc * ico_x[c][k];
    l2 += p[k] * p[k];
  }
  double l = sqrt(l2);
  for (int k = 0; k < 3; k++) x[k] = p[k] / l;
}

/*
** Index of lattice point (i, j) of face t: barycentric weights nu-i-j,
** i, j on its corners c[0], c[1], c[2]. Corners are 0..11, then nu-1
** points per icosahedron edge (counted from the lower corner index),
** then (nu-1)(nu-2)/2 interior points per face from base.
*/
static int ico_vid(const int *c, int etab[12][12], int nu, int base, int i, int j) {
  int w[3] = {nu - i - j, i, j}, nz[3], n = 0;
  for (int k = 0; k < 3; k++)
    if (w[k] > 0) nz[n++] = k;
  if (n == 1) return c[nz[0]];
  if (n == 2) {
    int p = c[nz[0]], q = c[nz[1]];
    int t = p > q ? w[nz[0]] : w[nz[1]]; /* weight on the higher corner */
    return 12 + etab[p][q] * (nu - 1) + t - 1;
  }
  return base + (i - 1) * (nu - 1) - (i - 1) * i / 2 + j - 1;
}

int tt_build_icosphere(int nu, tt_mesh **out, double *radius) {
  if (!out) return TT_EINVAL;
  *out = NULL;
  if (nu < 1 || nu > TT_ICO_NU_MAX) return TT_EINVAL;
  int nv = 10 * nu * nu + 2, nf = 20 * nu * nu;
  double *x = malloc(sizeof(double) * 3 * (size_t)nv);
  int *f = malloc(sizeof(int) * 3 * (size_t)nf);
  if (!x || !f) {
    free(x);
    free(f);
    return TT_ENOMEM;
  }
  /* number the 30 edges; ends[e] = {lower, higher} corner */
  int etab[12][12], ends[30][2], ne = 0;
  memset(etab, -1, sizeof etab);
  for (int t = 0; t < 20; t++)
    for (int k = 0; k < 3; k++) {
      int p = ico_f[t][k], q = ico_f[t][(k + 1) % 3];
      if (etab[p][q] >= 0) continue;
      etab[p][q] = etab[q][p] = ne;
      ends[ne][0] = p < q ? p : q;
      ends[ne][1] = p < q ? q : p;
      ne++;
    }
  for (int v = 0; v < 12; v++) ico_point(x + 3 * v, v, 1, v, 0, v, 0);
  for (int e = 0; e < 30; e++)
    for (int t = 1; t < nu; t++)
      ico_point(x + 3 * (12 + e * (nu - 1) + t - 1), ends[e][0], nu - t, ends[e][1], t, ends[e][1],
                0);
  int per_face = (nu - 1) * (nu - 2) / 2, nfo = 0;
  for (int t = 0; t < 20; t++) {
    const int *c = ico_f[t];
    int base = 12 + 30 * (nu - 1) + t * per_face;
    for (int i = 1; i < nu; i++)
      for (int j = 1; i + j < nu; j++)
        ico_point(x + 3 * ico_vid(c, etab, nu, base, i, j), c[0], nu - i - j, c[1], i, c[2], j);
    for (int i = 0; i < nu; i++)
      for (int j = 0; i + j < nu; j++) {
        int p00 = ico_vid(c, etab, nu, base, i, j);
        int p10 = ico_vid(c, etab, nu, base, i + 1, j);
        int p01 = ico_vid(c, etab, nu, base, i, j + 1);
        int *g = f + 3 * nfo++;
        g[0] = p00;
        g[1] = p10;
        g[2] = p01;
        if (i + j + 2 <= nu) {
          g = f + 3 * nfo++;
          g[0] = p10;
          g[1] = ico_vid(c, etab, nu, base, i + 1, j + 1);
          g[2] = p01;
        }
      }
  }
  /* scale so the shortest edge is ICO_EDGE */
  double lmin2 = INFINITY;
  for (int i = 0; i < 3 * nf; i++) {
    const double *p = x + 3 * f[i];
    const double *q = x + 3 * f[i % 3 == 2 ? i - 2 : i + 1];
    double d2 = 0;
    for (int k = 0; k < 3; k++) d2 += (p[k] - q[k]) * (p[k] - q[k]);
    if (d2 < lmin2) lmin2 = d2;
  }
  double s = ICO_EDGE / sqrt(lmin2);
  for (int i = 0; i < 3 * nv; i++) x[i] *= s;
  int st = tt_mesh_new(nv, x, nf, f, out);
  free(x);
  free(f);
  if (st == TT_OK && radius) *radius = s;
  return st;
}
