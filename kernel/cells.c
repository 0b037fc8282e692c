/*
** cells.c: hashed cell list (see cells.h). The 27 neighbouring cubes of a
** query are hashed one by one; two cubes that share a bucket only add
** candidates, never lose one.
*/
#include "cells.h"
#include "status.h"

#include <math.h>
#include <stdlib.h>

/* a linear hash, so the 27 neighbours of a cube are a few additions away */
#define HX 73856093u
#define HY 19349663u
#define HZ 83492791u

static unsigned hash3(long ix, long iy, long iz, unsigned mask) {
  return ((unsigned)ix * HX + (unsigned)iy * HY + (unsigned)iz * HZ) & mask;
}

static long cube(double p) { return (long)floor(p * (1.0 / TT_CELL)); }

unsigned tt_cells_bucket(const tt_cells *c, const double p[3]) {
  return hash3(cube(p[0]), cube(p[1]), cube(p[2]), c->mask);
}

static void link_in(tt_cells *c, int v, unsigned b) {
  c->bucket[v] = b;
  c->prev[v] = -1;
  c->next[v] = c->head[b];
  if (c->head[b] >= 0) c->prev[c->head[b]] = v;
  c->head[b] = v;
}

static void unlink_v(tt_cells *c, int v) {
  unsigned b = c->bucket[v];
  if (c->prev[v] >= 0) c->next[c->prev[v]] = c->next[v];
  else c->head[b] = c->next[v];
  if (c->next[v] >= 0) c->prev[c->next[v]] = c->prev[v];
}

int tt_cells_init(tt_cells *c, int nv, const double *x) {
  unsigned nb = 1;
  while (nb < 2u * (unsigned)nv) nb <<= 1;
  c->nv = nv;
  c->mask = nb - 1;
  c->head = malloc(sizeof(int) * nb);
  c->next = malloc(sizeof(int) * (size_t)nv);
  c->prev = malloc(sizeof(int) * (size_t)nv);
  c->bucket = malloc(sizeof(unsigned) * (size_t)nv);
  if (!c->head || !c->next || !c->prev || !c->bucket) {
    tt_cells_destroy(c);
    return TT_ENOMEM;
  }
  for (unsigned b = 0; b < nb; b++) c->head[b] = -1;
  for (int v = 0; v < nv; v++) link_in(c, v, tt_cells_bucket(c, x + 3 * v));
  return TT_OK;
}

void tt_cells_destroy(tt_cells *c) {
  free(c->head); free(c->next); free(c->prev); free(c->bucket);
  c->head = c->next = c->prev = NULL;
  c->bucket = NULL;
}

void tt_cells_move(tt_cells *c, int v, const double p[3]) {
  unsigned b = tt_cells_bucket(c, p);
  if (b == c->bucket[v]) return;
  unlink_v(c, v);
  link_in(c, v, b);
}

int tt_cells_clash(const tt_cells *c, const double *x, const double p[3],
                   int skip) {
  /* along each axis: the cube of p and the neighbour on p's nearer side */
  long ic[3];
  unsigned step[3];
  static const unsigned hk[3] = {HX, HY, HZ};
  for (int a = 0; a < 3; a++) {
    double u = p[a] * (1.0 / TT_CELL), f = floor(u);
    int up = u - f >= 0.5;
    ic[a] = (long)f - !up;
    step[a] = hk[a];
  }
  unsigned base = hash3(ic[0], ic[1], ic[2], ~0u);
  int head[8], hit = 0;
  for (unsigned n = 0; n < 8; n++) {
    unsigned b = base + ((n & 1) ? step[0] : 0) + ((n & 2) ? step[1] : 0) +
                 ((n & 4) ? step[2] : 0);
    head[n] = c->head[b & c->mask];
  }
  /* clashes are rare: no early exit, no branch on each distance */
  for (unsigned n = 0; n < 8; n++)
    for (int w = head[n]; w >= 0; w = c->next[w]) {
      const double *q = x + 3 * w;
      double dx = q[0] - p[0], dy = q[1] - p[1], dz = q[2] - p[2];
      hit |= (dx * dx + dy * dy + dz * dz < 1.0) & (w != skip);
    }
  return hit;
}

size_t tt_cells_bytes(const tt_cells *c) {
  return sizeof(int) * ((size_t)c->mask + 1) + (size_t)c->nv * 3 * sizeof(int);
}
