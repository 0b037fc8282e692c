/*
** head.c: the head patterns of docs/model.md section 6 (tt_sim_head in
** tentacle/tentacle.h): the apex and its graph rings (tt_mesh_rings) get
** an aster (each director along the link to the apex) or a ring
** (azimuthal: along the link to the same-ring neighbour most along
** N x r) pattern of tangent directors, then are pinned.
*/
#include "geometry.h"
#include "mesh.h"
#include "sim.h"
#include "status.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* the pattern's director of ring vertex v (dist: graph distances from the
** apex at xc) into o; TT_EINVAL when it lies along the normal */
static int head_director(const tt_sim *s, int v, const double *xc, int pattern, const int *dist,
                         double o[3]) {
  const double *xv = s->m->x + 3 * v, *n = s->g.vn + TT_VN * v;
  double r[3] = {xc[0] - xv[0], xc[1] - xv[1], xc[2] - xv[2]}, w[3];
  memcpy(w, r, sizeof w);
  if (pattern == TT_HEAD_RING) { /* azimuthal: the same-ring neighbour most along N x r */
    double az[3] = {n[1] * r[2] - n[2] * r[1], n[2] * r[0] - n[0] * r[2],
                    n[0] * r[1] - n[1] * r[0]};
    double best = 0;
    w[0] = az[0];
    w[1] = az[1];
    w[2] = az[2];
    int nb[TT_DEG_MAX], dg = tt_mesh_ring(s->m, v, nb);
    for (int k = 0; k < dg; k++) {
      if (dist[nb[k]] != dist[v]) continue;
      const double *xj = s->m->x + 3 * nb[k];
      double e[3] = {xj[0] - xv[0], xj[1] - xv[1], xj[2] - xv[2]};
      double le = sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
      double q = (e[0] * az[0] + e[1] * az[1] + e[2] * az[2]) / le;
      if (q > best) {
        best = q;
        memcpy(w, e, sizeof w);
      }
    }
  }
  return tt_sim_tangent(s, v, w, o);
}

int tt_sim_head(tt_sim *s, int apex, int rings, int pattern, int pin, int *verts, int *n,
                int *bad) {
  int nv = s->m->nv;
  if (bad) *bad = -1;
  if (!verts || !n) return tt_sim_refuse(s, TT_EINVAL, "no room for the head");
  if (apex < 0 || apex >= nv)
    return tt_sim_refuse(s, TT_EINVAL, "apex %d must be in [0, %d]", apex, nv - 1);
  if (rings < 0) return tt_sim_refuse(s, TT_EINVAL, "rings must be >= 0, got %d", rings);
  if (pattern != TT_HEAD_ASTER && pattern != TT_HEAD_RING && pattern != TT_HEAD_NONE)
    return tt_sim_refuse(s, TT_EINVAL, "unknown head pattern %d", pattern);
  if (pattern != TT_HEAD_NONE && !s->dir)
    return tt_sim_refuse(s, TT_EINVAL, "a head pattern needs a nematic term");
  int *dist = malloc(sizeof(int) * (size_t)nv);
  if (!dist) return tt_sim_refuse(s, TT_ENOMEM, "no memory for the head");
  int nh = tt_mesh_rings(s->m, apex, rings, dist, verts);
  int st = TT_OK;
  if (pattern != TT_HEAD_NONE) {
    double *d = malloc(sizeof(double) * 3 * (size_t)nh);
    if (!d) {
      free(dist);
      return tt_sim_refuse(s, TT_ENOMEM, "no memory for the head");
    }
    const double *xc = s->m->x + 3 * apex;
    for (int i = 1; i < nh && st == TT_OK; i++) { /* verts[0] is the apex */
      if (head_director(s, verts[i], xc, pattern, dist, d + 3 * i) != TT_OK) {
        st = tt_sim_refuse(s, TT_EGEOM, "the head director of vertex %d lies along its normal",
                           verts[i]);
        if (bad) *bad = verts[i];
      }
    }
    /* the apex, a singularity, gets a fixed arbitrary direction: x (or y) */
    const double ex[3] = {1, 0, 0}, ey[3] = {0, 1, 0};
    if (st == TT_OK && tt_sim_tangent(s, apex, ex, d) != TT_OK &&
        tt_sim_tangent(s, apex, ey, d) != TT_OK) {
      st = tt_sim_refuse(s, TT_EGEOM, "no tangent direction at the apex %d", apex);
      if (bad) *bad = apex;
    }
    if (st == TT_OK) {
      for (int i = 0; i < nh; i++) tt_sim_set_director(s, verts[i], d + 3 * i);
      tt_sim_refresh(s);
      if (pin)
        for (int i = 0; i < nh; i++) tt_sim_pin(s, verts[i], 1);
    }
    free(d);
  }
  free(dist);
  *n = st == TT_OK ? nh : 0;
  return st;
}
