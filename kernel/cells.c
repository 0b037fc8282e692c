/*
** cells.c: hashed cell list (see cells.h). The 27 neighbouring cubes of a
** query are hashed one by one; two cubes that share a bucket only add
** candidates, never lose one.
*/
#include "cells.h"
#include "status.h"

#include <math.h>
#include <stdlib.h>
#if defined(__AVX__)
#include <immintrin.h>
#elif defined(__SSE2__)
#include <emmintrin.h>
#endif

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

#define FAR 1e18f /* a free slot's coordinates: no query comes near */

static void grow_reach(tt_cells *c, const double p[3]) {
  for (int a = 0; a < 3; a++)
    if (fabs(p[a]) > c->reach) c->reach = fabs(p[a]);
}

static void put(tt_cells *c, int v, const double p[3], unsigned b) {
  c->bucket[v] = b;
  tt_bucket *k = c->b + b;
  for (int s = 0; s < TT_SLOTS; s++)
    if (k->id[s] < 0) {
      k->id[s] = v;
      k->x[s] = (float)p[0];
      k->y[s] = (float)p[1];
      k->z[s] = (float)p[2];
      c->slot[v] = (signed char)s;
      return;
    }
  c->slot[v] = -1;
  c->prev[v] = -1;
  c->next[v] = c->head[b];
  if (c->head[b] >= 0) c->prev[c->head[b]] = v;
  c->head[b] = v;
}

static void take(tt_cells *c, int v) {
  unsigned b = c->bucket[v];
  int s = c->slot[v];
  if (s >= 0) {
    tt_bucket *k = c->b + b;
    k->id[s] = -1;
    k->x[s] = k->y[s] = k->z[s] = FAR;
    return;
  }
  if (c->prev[v] >= 0) c->next[c->prev[v]] = c->next[v];
  else c->head[b] = c->next[v];
  if (c->next[v] >= 0) c->prev[c->next[v]] = c->prev[v];
}

int tt_cells_init(tt_cells *c, int nv, const double *x) {
  unsigned nb = 1;
  while (nb < (unsigned)nv) nb <<= 1;
  c->nv = nv;
  c->mask = nb - 1;
  c->reach = 0;
  c->b = aligned_alloc(64, sizeof(tt_bucket) * nb);
  c->head = malloc(sizeof(int) * nb);
  c->next = malloc(sizeof(int) * (size_t)nv);
  c->prev = malloc(sizeof(int) * (size_t)nv);
  c->bucket = malloc(sizeof(unsigned) * (size_t)nv);
  c->slot = malloc((size_t)nv);
  if (!c->b || !c->head || !c->next || !c->prev || !c->bucket || !c->slot) {
    tt_cells_destroy(c);
    return TT_ENOMEM;
  }
  for (unsigned b = 0; b < nb; b++) {
    c->head[b] = -1;
    for (int s = 0; s < TT_SLOTS; s++) {
      c->b[b].id[s] = -1;
      c->b[b].x[s] = c->b[b].y[s] = c->b[b].z[s] = FAR;
    }
  }
  for (int v = 0; v < nv; v++) {
    grow_reach(c, x + 3 * v);
    put(c, v, x + 3 * v, tt_cells_bucket(c, x + 3 * v));
  }
  return TT_OK;
}

void tt_cells_destroy(tt_cells *c) {
  free(c->b);
  free(c->head);
  free(c->next);
  free(c->prev);
  free(c->bucket);
  free(c->slot);
  c->b = NULL;
  c->head = c->next = c->prev = NULL;
  c->bucket = NULL;
  c->slot = NULL;
}

void tt_cells_move(tt_cells *c, int v, const double p[3]) {
  grow_reach(c, p);
  unsigned b = tt_cells_bucket(c, p);
  if (b == c->bucket[v] && c->slot[v] >= 0) {
    tt_bucket *k = c->b + b;
    int s = c->slot[v];
    k->x[s] = (float)p[0];
    k->y[s] = (float)p[1];
    k->z[s] = (float)p[2];
    return;
  }
  if (b == c->bucket[v]) return; /* on the overflow list: nothing stored */
  take(c, v);
  put(c, v, p, b);
}

/* exact test of the vertices of bucket b (slots and overflow), leaving
** out those with side[w] == other (none if side is NULL) before reading
** their positions */
static inline __attribute__((always_inline)) int clash_exact(const tt_cells *c, unsigned b,
                                                             const double *x, const double p[3],
                                                             int skip, const signed char *side,
                                                             int other) {
  int hit = 0;
  for (int s = 0; s < TT_SLOTS; s++) {
    int w = c->b[b].id[s];
    if (w < 0 || w == skip || (side && side[w] == other)) continue;
    const double *q = x + 3 * w;
    double dx = q[0] - p[0], dy = q[1] - p[1], dz = q[2] - p[2];
    hit |= dx * dx + dy * dy + dz * dz < 1.0;
  }
  for (int w = c->head[b]; w >= 0; w = c->next[w]) {
    if (side && side[w] == other) continue;
    const double *q = x + 3 * w;
    double dx = q[0] - p[0], dy = q[1] - p[1], dz = q[2] - p[2];
    hit |= (dx * dx + dy * dy + dz * dz < 1.0) & (w != skip);
  }
  return hit;
}

/* whether a slot of bucket k other than skip passes the float filter
** (distance^2 to q below lim): the slots four or eight at a time where
** the processor has vector lanes, the same float operations */
#if defined(__AVX__) && TT_SLOTS == 8
static inline int bucket_near(const tt_bucket *k, float qx, float qy, float qz, float lim,
                              int skip) {
  __m256 dx = _mm256_sub_ps(_mm256_loadu_ps(k->x), _mm256_set1_ps(qx));
  __m256 dy = _mm256_sub_ps(_mm256_loadu_ps(k->y), _mm256_set1_ps(qy));
  __m256 dz = _mm256_sub_ps(_mm256_loadu_ps(k->z), _mm256_set1_ps(qz));
  __m256 d2 = _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(dx, dx), _mm256_mul_ps(dy, dy)),
                            _mm256_mul_ps(dz, dz));
  int close = _mm256_movemask_ps(_mm256_cmp_ps(d2, _mm256_set1_ps(lim), _CMP_LT_OQ));
  if (!close) return 0;
  for (int s = 0; s < TT_SLOTS; s++)
    if ((close >> s & 1) && k->id[s] != skip) return 1;
  return 0;
}
#elif defined(__SSE2__) && TT_SLOTS == 8
static inline int bucket_near(const tt_bucket *k, float qx, float qy, float qz, float lim,
                              int skip) {
  __m128 x = _mm_set1_ps(qx), y = _mm_set1_ps(qy), z = _mm_set1_ps(qz), l = _mm_set1_ps(lim);
  int close = 0;
  for (int h = 0; h < TT_SLOTS; h += 4) {
    __m128 dx = _mm_sub_ps(_mm_loadu_ps(k->x + h), x);
    __m128 dy = _mm_sub_ps(_mm_loadu_ps(k->y + h), y);
    __m128 dz = _mm_sub_ps(_mm_loadu_ps(k->z + h), z);
    __m128 d2 = _mm_add_ps(_mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy)), _mm_mul_ps(dz, dz));
    close |= _mm_movemask_ps(_mm_cmplt_ps(d2, l)) << h;
  }
  if (!close) return 0;
  for (int s = 0; s < TT_SLOTS; s++)
    if ((close >> s & 1) && k->id[s] != skip) return 1;
  return 0;
}
#else
static inline int bucket_near(const tt_bucket *k, float qx, float qy, float qz, float lim,
                              int skip) {
  int any = 0;
  for (int s = 0; s < TT_SLOTS; s++) {
    float dx = k->x[s] - qx, dy = k->y[s] - qy, dz = k->z[s] - qz;
    any |= (dx * dx + dy * dy + dz * dz < lim) & (k->id[s] != skip);
  }
  return any;
}
#endif

/* (in line in both entry points, so the serial one has no side tests) */
static inline __attribute__((always_inline)) int clash(const tt_cells *c, const double *x,
                                                       const double p[3], int skip,
                                                       const signed char *side, int other) {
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
  unsigned bs[8];
  for (unsigned n = 0; n < 8; n++)
    bs[n] = (base + ((n & 1) ? step[0] : 0) + ((n & 2) ? step[1] : 0) + ((n & 4) ? step[2] : 0)) &
            c->mask;
  /*
  ** The float filter: a stored coordinate and the query each carry a
  ** rounding error of at most 2^-24 of their size (<= reach + 2, the query
  ** lying within 2 of some stored point or far from all), so a pair closer
  ** than 1 shows a float distance^2 below 1 + 4 * 2^-22 (reach + 2) + the
  ** rounding of the sum; the bound below is twice that.
  */
  float lim = (float)(1.0 + 2e-6 * (c->reach + 2.0) + 1e-5);
  float qx = (float)p[0], qy = (float)p[1], qz = (float)p[2];
  unsigned near = 0;
  for (unsigned n = 0; n < 8; n++) {
    const tt_bucket *k = c->b + bs[n];
    near |= (unsigned)(c->head[bs[n]] >= 0 || bucket_near(k, qx, qy, qz, lim, skip)) << n;
  }
  /* near: the buckets with a candidate; clashes are rare, so mostly none */
  int hit = 0;
  for (unsigned n = 0; n < 8; n++)
    if (near >> n & 1) hit |= clash_exact(c, bs[n], x, p, skip, side, other);
  return hit;
}

int tt_cells_clash(const tt_cells *c, const double *x, const double p[3], int skip) {
  return clash(c, x, p, skip, NULL, 0);
}

int tt_cells_clash_except(const tt_cells *c, const double *x, const double p[3], int skip,
                          const signed char *side, int other) {
  return clash(c, x, p, skip, side, other);
}

size_t tt_cells_bytes(const tt_cells *c) {
  return (sizeof(tt_bucket) + sizeof(int)) * ((size_t)c->mask + 1) +
         (size_t)c->nv * (3 * sizeof(int) + 1);
}
