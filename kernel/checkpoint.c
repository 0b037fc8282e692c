/*
** checkpoint.c: saving and loading the whole state of a run (layout in
** checkpoint.h). Saving sizes the file in a first pass, fills it in a
** second and commits it atomically. Loading reads the file, checks size,
** magic, version, byte order and both checksums, walks the section table
** with every length checked against what is left of the file, checks
** every count and index, rebuilds the mesh and the sim around the stored
** arrays, recomputes the caches and puts back the stored running totals.
*/
#define _POSIX_C_SOURCE 200809L
#include "checkpoint.h"
#include "energy.h"
#include "fileio.h"
#include "status.h"

#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#ifdef TT_HAVE_ZLIB
#include <zlib.h>
#endif

#define BOM 0x01020304u
#define MAXSECT 40
#define WEIGHT_MAX 1e6

/* the SIMS section: 8-byte words (integers as int64, reals as double) */
enum {
  W_NV,
  W_NF,
  W_NE,
  W_TERMS,
  W_HASDIR,
  W_HASACT,
  W_EPS,
  W_KV,
  W_V0,
  W_DP,
  W_BETA,
  W_SIGMA,
  W_SIGPHI,
  W_WEIGHT,
  W_ATT = W_WEIGHT + TT_NMOVE,
  W_ACC = W_ATT + TT_NMOVE,
  W_SWEEPS = W_ACC + TT_NMOVE,
  W_E,
  W_AREA = W_E + TT_NENERGY,
  W_VOLUME,
  W_NWORDS
};
/* the ACTS section */
enum { A_NV, A_N, A_NPLUS, A_N0PLUS, A_MU, A_FSWITCH, A_LOCAL, A_TRIES, A_ON, A_OFF, A_NWORDS };


/* ---------------------------------------------------------------- */
/* CRC-32                                                            */

unsigned long tt_checkpoint_crc32(unsigned long crc, const void *p, size_t n) {
#ifdef TT_HAVE_ZLIB
  const unsigned char *b = p;
  while (n > 0) {
    uInt k = n > (1u << 30) ? (1u << 30) : (uInt)n;
    crc = crc32(crc, b, k);
    b += k;
    n -= k;
  }
  return crc;
#else
  static uint32_t table[256];
  static int ready;
  if (!ready) { /* idempotent: racing threads write the same values */
    for (uint32_t i = 0; i < 256; i++) {
      uint32_t c = i;
      for (int k = 0; k < 8; k++) c = c & 1 ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      table[i] = c;
    }
    ready = 1;
  }
  const unsigned char *b = p;
  uint32_t c = (uint32_t)crc ^ 0xFFFFFFFFu;
  for (size_t i = 0; i < n; i++) c = table[(c ^ b[i]) & 0xFF] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
#endif
}

/* ---------------------------------------------------------------- */
/* save                                                              */

/* the mirror of GSL's mt19937 state (rng/mt.c): its padding is zeroed on
** save, its index checked on load */
typedef struct {
  unsigned long mt[624];
  int mti;
} mt_state;
/* and of taus2's (rng/taus.c): three 32-bit words, each above the bound
** its seeding guarantees (below it the sequence degenerates) */
typedef struct {
  unsigned long s1, s2, s3;
} taus_state;

typedef struct outbuf {
  unsigned char *p;
  size_t n;
  uint32_t nsect;
} outbuf;

/* one section; with o->p NULL only counts */
static void emit(outbuf *o, const char *tag, uint32_t esize, size_t count, const void *data) {
  size_t bytes = (size_t)esize * count, pad = (8 - bytes % 8) % 8;
  if (o->p) {
    unsigned char *q = o->p + o->n;
    uint64_t c = count;
    memcpy(q, tag, 4);
    memcpy(q + 4, &esize, 4);
    memcpy(q + 8, &c, 8);
    if (bytes) memcpy(q + 16, data, bytes);
    memset(q + 16 + bytes, 0, pad);
  }
  o->n += 16 + bytes + pad;
  o->nsect++;
}

static void put_i(uint64_t *w, int k, long long v) {
  int64_t x = v;
  memcpy(&w[k], &x, 8);
}
static void put_d(uint64_t *w, int k, double v) { memcpy(&w[k], &v, 8); }

static void sections(outbuf *o, const tt_sim *s, const void *extra, size_t nextra,
                     const uint64_t *w, const uint64_t *aw, const int *ring, const void *rng) {
  const tt_mesh *m = s->m;
  const tt_activity *a = s->act;
  size_t nv = (size_t)m->nv, nf = (size_t)m->nf, ne = (size_t)m->ne;
  emit(o, "SIMS", 8, W_NWORDS, w);
  emit(o, "POS ", 8, 3 * nv, m->x);
  emit(o, "HETO", sizeof(int), 2 * ne, m->he_to);
  emit(o, "HENX", sizeof(int), 2 * ne, m->he_next);
  emit(o, "HEFC", sizeof(int), 2 * ne, m->he_face);
  emit(o, "VHE ", sizeof(int), nv, m->v_he);
  emit(o, "FHE ", sizeof(int), nf, m->f_he);
  emit(o, "DEG ", sizeof(int), nv, m->deg);
  emit(o, "RING", sizeof(int), TT_DEG_MAX * nv, ring);
  emit(o, "TAG ", 1, nv, m->tag);
  emit(o, "KAPP", 8, nv, s->kappa);
  emit(o, "PIN ", 1, nv, s->pinned);
  emit(o, "LABL", sizeof(int), nv, s->label);
  if (s->dir) {
    emit(o, "KPAR", 8, nv, s->kpar);
    emit(o, "KPRP", 8, nv, s->kperp);
    emit(o, "CPAR", 8, nv, s->c_par);
    emit(o, "CPRP", 8, nv, s->c_perp);
    emit(o, "DIR ", 8, 3 * nv, s->dir);
    emit(o, "PDIR", 8, 3 * nv, s->pin_dir);
  }
  const char *name = gsl_rng_name(s->rng);
  emit(o, "RNGN", 1, strlen(name), name);
  emit(o, "RNGS", 1, gsl_rng_size(s->rng), rng);
  if (a) {
    emit(o, "ACTS", 8, A_NWORDS, aw);
    emit(o, "ACTZ", sizeof(int), (size_t)a->n, a->zone);
    emit(o, "ACTM", 1, nv, a->member);
    emit(o, "ACTT", 1, nv, a->state);
    emit(o, "ACTC", 8, nv, a->c_perp);
  }
  emit(o, "XTRA", 1, nextra, extra);
  if (s->dir && memchr(s->held, 1, nv)) emit(o, "HOLD", 1, nv, s->held);
}

int tt_checkpoint_save(const tt_sim *s, const void *extra, size_t nextra, const char *path,
                       char *msg, size_t msglen) {
  if (msg && msglen) msg[0] = 0;
  if (!s || !path || (nextra && !extra))
    return tt_msg(msg, msglen, TT_EINVAL, "checkpoint: bad arguments");
  const tt_activity *a = s->act;
  uint64_t w[W_NWORDS], aw[A_NWORDS];
  memset(w, 0, sizeof w);
  memset(aw, 0, sizeof aw);
  put_i(w, W_NV, s->m->nv);
  put_i(w, W_NF, s->m->nf);
  put_i(w, W_NE, s->m->ne);
  put_i(w, W_TERMS, s->terms);
  put_i(w, W_HASDIR, s->dir != NULL);
  put_i(w, W_HASACT, a != NULL);
  put_d(w, W_EPS, s->eps_ll);
  put_d(w, W_KV, s->kv);
  put_d(w, W_V0, s->v0);
  put_d(w, W_DP, s->dp);
  put_d(w, W_BETA, s->beta);
  put_d(w, W_SIGMA, s->sigma);
  put_d(w, W_SIGPHI, s->sigma_phi);
  for (int k = 0; k < TT_NMOVE; k++) {
    put_d(w, W_WEIGHT + k, s->weight[k]);
    put_i(w, W_ATT + k, s->att[k]);
    put_i(w, W_ACC + k, s->acc[k]);
  }
  put_i(w, W_SWEEPS, s->sweeps);
  for (int k = 0; k < TT_NENERGY; k++) put_d(w, W_E + k, s->e[k]);
  put_d(w, W_AREA, s->area);
  put_d(w, W_VOLUME, s->volume);
  if (a) {
    put_i(aw, A_NV, a->nv);
    put_i(aw, A_N, a->n);
    put_i(aw, A_NPLUS, a->nplus);
    put_d(aw, A_N0PLUS, a->n0plus);
    put_d(aw, A_MU, a->mu);
    put_d(aw, A_FSWITCH, a->f_switch);
    put_i(aw, A_LOCAL, a->local);
    put_i(aw, A_TRIES, a->tries);
    put_i(aw, A_ON, a->on);
    put_i(aw, A_OFF, a->off);
  }
  /* no uninitialized byte reaches the file: ring slots beyond the degree
  ** (never read) are stored as -1, the generator's padding as 0 */
  size_t nv = (size_t)s->m->nv, rs = gsl_rng_size(s->rng);
  int *ring = malloc(sizeof(int) * TT_DEG_MAX * nv);
  unsigned char *rng = malloc(rs ? rs : 1);
  if (!ring || !rng) {
    free(ring);
    free(rng);
    return tt_msg(msg, msglen, TT_ENOMEM, "%s: out of memory", path);
  }
  for (size_t v = 0; v < nv; v++)
    for (int k = 0; k < TT_DEG_MAX; k++)
      ring[TT_DEG_MAX * v + (size_t)k] = k < s->m->deg[v] ? TT_RING(s->m, v)[k] : -1;
  memcpy(rng, gsl_rng_state(s->rng), rs);
  if (s->rng->type == gsl_rng_mt19937 && rs == sizeof(mt_state)) {
    const mt_state *src = gsl_rng_state(s->rng);
    mt_state clean;
    memset(&clean, 0, sizeof clean);
    memcpy(clean.mt, src->mt, sizeof clean.mt);
    clean.mti = src->mti;
    memcpy(rng, &clean, sizeof clean);
  }
  outbuf o = {NULL, 0, 0};
  sections(&o, s, extra, nextra, w, aw, ring, rng);
  size_t payload = o.n;
  unsigned char *file = malloc(TT_CKPT_HEADER + payload);
  if (!file) {
    free(ring);
    free(rng);
    return tt_msg(msg, msglen, TT_ENOMEM, "%s: out of memory (%zu bytes)", path, payload);
  }
  o.p = file + TT_CKPT_HEADER;
  o.n = 0;
  o.nsect = 0;
  sections(&o, s, extra, nextra, w, aw, ring, rng);
  free(ring);
  free(rng);
  uint32_t version = TT_CKPT_VERSION, bom = BOM, zero = 0;
  uint64_t plen = payload;
  uint32_t pcrc = (uint32_t)tt_checkpoint_crc32(0, o.p, payload);
  memcpy(file, TT_CKPT_MAGIC, 8);
  memcpy(file + 8, &version, 4);
  memcpy(file + 12, &bom, 4);
  memcpy(file + 16, &o.nsect, 4);
  memcpy(file + 20, &zero, 4);
  memcpy(file + 24, &plen, 8);
  memcpy(file + 32, &pcrc, 4);
  uint32_t hcrc = (uint32_t)tt_checkpoint_crc32(0, file, 36);
  memcpy(file + 36, &hcrc, 4);
  int st = tt_file_commit(path, file, TT_CKPT_HEADER + payload, msg, msglen);
  free(file);
  return st;
}

/* ---------------------------------------------------------------- */
/* load                                                              */

typedef struct sect {
  char tag[5];
  uint32_t esize;
  uint64_t count;
  const unsigned char *p;
} sect;

typedef struct loader {
  const char *path;
  char *msg;
  size_t msglen;
  sect s[MAXSECT];
  int n;
} loader;

static int corrupt(loader *l, const char *fmt, ...) {
  char prefix[512];
  snprintf(prefix, sizeof prefix, "%s: corrupt checkpoint: ", l->path);
  va_list ap;
  va_start(ap, fmt);
  tt_vmsg(l->msg, l->msglen, TT_ECORRUPT, prefix, fmt, ap);
  va_end(ap);
  return TT_ECORRUPT;
}

/* the section called tag with exactly count elements of esize bytes */
static int need(loader *l, const char *tag, uint32_t esize, size_t count, const unsigned char **p) {
  for (int i = 0; i < l->n; i++) {
    if (memcmp(l->s[i].tag, tag, 4)) continue;
    if (l->s[i].esize != esize || l->s[i].count != count)
      return corrupt(l, "section '%s' holds %llu elements of %u bytes, expected %zu of %u", tag,
                     (unsigned long long)l->s[i].count, l->s[i].esize, count, esize);
    *p = l->s[i].p;
    return TT_OK;
  }
  return corrupt(l, "section '%s' is missing", tag);
}

static const sect *find(const loader *l, const char *tag) {
  for (int i = 0; i < l->n; i++)
    if (!memcmp(l->s[i].tag, tag, 4)) return &l->s[i];
  return NULL;
}

static int64_t word_i(const unsigned char *p, int k) {
  int64_t v;
  memcpy(&v, p + 8 * k, 8);
  return v;
}
static double word_d(const unsigned char *p, int k) {
  double v;
  memcpy(&v, p + 8 * k, 8);
  return v;
}
static int elem_i(const unsigned char *p, size_t k) {
  int v;
  memcpy(&v, p + sizeof(int) * k, sizeof v);
  return v;
}

/* header, checksums and the section table */
static int parse_file(loader *l, const unsigned char *d, size_t size) {
  if (size < TT_CKPT_HEADER) return corrupt(l, "%zu bytes, shorter than the header", size);
  if (memcmp(d, TT_CKPT_MAGIC, 8)) return corrupt(l, "bad magic (not a tentacle checkpoint)");
  uint32_t version, bom, nsect, reserved, pcrc, hcrc;
  uint64_t plen;
  memcpy(&version, d + 8, 4);
  memcpy(&bom, d + 12, 4);
  memcpy(&nsect, d + 16, 4);
  memcpy(&reserved, d + 20, 4);
  memcpy(&plen, d + 24, 8);
  memcpy(&pcrc, d + 32, 4);
  memcpy(&hcrc, d + 36, 4);
  if (hcrc != (uint32_t)tt_checkpoint_crc32(0, d, 36)) {
    if (bom == 0x04030201u) return corrupt(l, "written on a machine of the other byte order");
    return corrupt(l, "bad header checksum");
  }
  if (bom != BOM) return corrupt(l, "written on a machine of the other byte order");
  if (version != TT_CKPT_VERSION)
    return corrupt(l, "format version %u, this kernel reads %d", version, TT_CKPT_VERSION);
  if (reserved != 0) return corrupt(l, "reserved header field is not 0");
  if (plen != size - TT_CKPT_HEADER)
    return corrupt(l,
                   "payload length %llu but the file holds %zu bytes after the header (truncated?)",
                   (unsigned long long)plen, size - TT_CKPT_HEADER);
  if (pcrc != (uint32_t)tt_checkpoint_crc32(0, d + TT_CKPT_HEADER, (size_t)plen))
    return corrupt(l, "bad payload checksum");
  if (nsect > MAXSECT) return corrupt(l, "%u sections, at most %d", nsect, MAXSECT);
  const unsigned char *p = d + TT_CKPT_HEADER, *end = d + size;
  for (uint32_t i = 0; i < nsect; i++) {
    if (end - p < 16) return corrupt(l, "section %u header runs past the end", i);
    sect *s = &l->s[l->n];
    memcpy(s->tag, p, 4);
    s->tag[4] = 0;
    memcpy(&s->esize, p + 4, 4);
    memcpy(&s->count, p + 8, 8);
    for (int k = 0; k < 4; k++)
      if (s->tag[k] < ' ' || s->tag[k] > '~') return corrupt(l, "section %u has a bad tag", i);
    if (s->esize != 1 && s->esize != 4 && s->esize != 8)
      return corrupt(l, "section '%s' has element size %u", s->tag, s->esize);
    size_t left = (size_t)(end - p) - 16;
    if (s->count > left / s->esize)
      return corrupt(l, "section '%s' claims %llu elements, more than the file holds", s->tag,
                     (unsigned long long)s->count);
    size_t bytes = (size_t)s->count * s->esize, pad = (8 - bytes % 8) % 8;
    if (bytes + pad > left) return corrupt(l, "section '%s' runs past the end", s->tag);
    if (find(l, s->tag)) return corrupt(l, "section '%s' appears twice", s->tag);
    s->p = p + 16;
    p += 16 + bytes + pad;
    l->n++;
  }
  if (p != end) return corrupt(l, "%zu bytes after the last section", (size_t)(end - p));
  return TT_OK;
}

static int load_rng(loader *l, tt_sim *s) {
  const sect *n = find(l, "RNGN"), *st = find(l, "RNGS");
  if (!n || !st || n->esize != 1 || st->esize != 1)
    return corrupt(l, "generator sections missing or malformed");
  const gsl_rng_type *type = NULL;
  for (const gsl_rng_type **t = gsl_rng_types_setup(); *t; t++)
    if (strlen((*t)->name) == n->count && !memcmp((*t)->name, n->p, n->count)) type = *t;
  if (!type)
    return corrupt(l, "unknown random generator '%.*s'", (int)(n->count < 40 ? n->count : 40),
                   n->p);
  if (type->size != st->count)
    return corrupt(l, "generator state of %llu bytes, '%s' has %zu", (unsigned long long)st->count,
                   type->name, type->size);
  if (type == gsl_rng_mt19937 && type->size == sizeof(mt_state)) {
    mt_state m;
    memcpy(&m, st->p, sizeof m);
    if (m.mti < 0 || m.mti > 624) return corrupt(l, "mt19937 state index %d out of range", m.mti);
  }
  if (type == gsl_rng_taus2 && type->size == sizeof(taus_state)) {
    taus_state t;
    memcpy(&t, st->p, sizeof t);
    if (t.s1 < 2 || t.s2 < 8 || t.s3 < 16 || t.s1 > 0xffffffffUL || t.s2 > 0xffffffffUL ||
        t.s3 > 0xffffffffUL)
      return corrupt(l, "taus2 state (%lu, %lu, %lu) outside the generator's range", t.s1, t.s2,
                     t.s3);
  }
  if (s->rng->type != type) {
    gsl_rng *r = gsl_rng_alloc(type);
    if (!r) return tt_msg(l->msg, l->msglen, TT_ENOMEM, "%s: out of memory", l->path);
    gsl_rng_free(s->rng);
    s->rng = r;
  }
  memcpy(gsl_rng_state(s->rng), st->p, type->size);
  return TT_OK;
}

/* every topology index in range, before anything follows one */
static int check_indices(loader *l, int nv, int nf, int ne, const unsigned char *to,
                         const unsigned char *nx, const unsigned char *fc, const unsigned char *vhe,
                         const unsigned char *fhe, const unsigned char *deg,
                         const unsigned char *ring, const unsigned char *tag) {
  int nh = 2 * ne;
  for (int h = 0; h < nh; h++) {
    int a = elem_i(to, (size_t)h), b = elem_i(nx, (size_t)h), c = elem_i(fc, (size_t)h);
    if (a < 0 || a >= nv || b < 0 || b >= nh || c < 0 || c >= nf)
      return corrupt(l, "half-edge %d has an index out of range", h);
  }
  for (int v = 0; v < nv; v++) {
    int h = elem_i(vhe, (size_t)v), d = elem_i(deg, (size_t)v);
    if (h < 0 || h >= nh) return corrupt(l, "vertex %d: half-edge index %d out of range", v, h);
    if (d < TT_DEG_MIN || d > TT_DEG_MAX)
      return corrupt(l, "vertex %d: degree %d out of range", v, d);
    for (int k = 0; k < d; k++) {
      int r = elem_i(ring, (size_t)TT_DEG_MAX * (size_t)v + (size_t)k);
      if (r < 0 || r >= nh) return corrupt(l, "vertex %d: ring entry %d out of range", v, k);
    }
    if (tag[v] >= TT_NTAG) return corrupt(l, "vertex %d: tag %d out of range", v, tag[v]);
  }
  for (int f = 0; f < nf; f++) {
    int h = elem_i(fhe, (size_t)f);
    if (h < 0 || h >= nh) return corrupt(l, "face %d: half-edge index %d out of range", f, h);
  }
  return TT_OK;
}

/* the stored activity, given to s (which the caller frees on error) */
static int load_activity(loader *l, tt_sim *s) {
  const unsigned char *w = NULL, *zone = NULL, *member = NULL, *state = NULL, *con = NULL;
  int st;
  size_t nv = (size_t)s->m->nv;
  if ((st = need(l, "ACTS", 8, A_NWORDS, &w)) != TT_OK) return st;
  int64_t n = word_i(w, A_N), nplus = word_i(w, A_NPLUS), local = word_i(w, A_LOCAL);
  if (word_i(w, A_NV) != (int64_t)nv)
    return corrupt(l, "activity is for %lld vertices, the mesh has %zu", (long long)word_i(w, A_NV),
                   nv);
  if (n < 1 || n > (int64_t)nv) return corrupt(l, "activity zone of %lld vertices", (long long)n);
  if (local != 0 && local != 1)
    return corrupt(l, "activity 'local' flag is %lld", (long long)local);
  if (word_i(w, A_TRIES) < 0 || word_i(w, A_ON) < 0 || word_i(w, A_OFF) < 0)
    return corrupt(l, "negative activity counters");
  if (!(s->terms & TT_TERM_ANISO)) return corrupt(l, "activity without the anisotropic term");
  if ((st = need(l, "ACTZ", sizeof(int), (size_t)n, &zone)) != TT_OK ||
      (st = need(l, "ACTM", 1, nv, &member)) != TT_OK ||
      (st = need(l, "ACTT", 1, nv, &state)) != TT_OK ||
      (st = need(l, "ACTC", 8, nv, &con)) != TT_OK)
    return st;
  int *z = malloc(sizeof(int) * (size_t)n);
  if (!z) return tt_msg(l->msg, l->msglen, TT_ENOMEM, "%s: out of memory", l->path);
  memcpy(z, zone, sizeof(int) * (size_t)n);
  for (int64_t i = 0; i < n; i++)
    if (z[i] < 0 || (size_t)z[i] >= nv) {
      free(z);
      return corrupt(l, "activity zone entry %lld out of range", (long long)i);
    }
  tt_activity *a;
  st = tt_activity_new(s, z, (int)n, NULL, &a);
  free(z);
  if (st == TT_EINVAL) return corrupt(l, "activity zone has duplicate vertices");
  if (st != TT_OK)
    return tt_msg(l->msg, l->msglen, st, "%s: cannot rebuild activity: %s", l->path,
                  tt_strerror(st));
  int count = 0;
  for (size_t v = 0; v < nv; v++) {
    if (member[v] != a->member[v] || state[v] > 1 || (state[v] && !member[v])) {
      tt_activity_free(a);
      return corrupt(l, "activity state of vertex %zu is inconsistent with its zone", v);
    }
    count += state[v];
  }
  if (count != nplus) {
    tt_activity_free(a);
    return corrupt(l, "activity counts %lld active vertices, the states say %d", (long long)nplus,
                   count);
  }
  double n0 = word_d(w, A_N0PLUS), mu = word_d(w, A_MU), fsw = word_d(w, A_FSWITCH);
  int bad = !(n0 >= 0 && n0 <= (double)n) || !(mu >= 0 && isfinite(mu)) || !(fsw >= 0 && fsw <= 1);
  for (size_t v = 0; v < nv && !bad; v++) bad = !isfinite(word_d(con, (int)v));
  if (bad) {
    tt_activity_free(a);
    return corrupt(l,
                   "activity values out of range (N0+ %g of %lld, mu %g, f_switch %g, or a "
                   "non-finite c_on)",
                   n0, (long long)n, mu, fsw);
  }
  memcpy(a->state, state, nv);
  memcpy(a->c_perp, con, sizeof(double) * nv);
  a->nplus = (int)nplus;
  a->n0plus = word_d(w, A_N0PLUS);
  a->mu = word_d(w, A_MU);
  a->f_switch = word_d(w, A_FSWITCH);
  a->local = (int)local;
  a->tries = word_i(w, A_TRIES);
  a->on = word_i(w, A_ON);
  a->off = word_i(w, A_OFF);
  return tt_sim_set_activity(s, a);
}

/* the stored values a fresh sim could not have: non-finite or out of the
** ranges the setters allow (kappa, kpar, kperp >= 0; beta > 0; sigma in
** (0, 1]; sigma_phi in (0, pi]; kv >= 0; directors of unit length) */
static int check_values(loader *l, const unsigned char *w, size_t n, const unsigned char *x,
                        const unsigned char *kap, const unsigned char *kpar,
                        const unsigned char *kperp, const unsigned char *c_par,
                        const unsigned char *c_perp, const unsigned char *dir,
                        const unsigned char *pdir) {
  double sig = word_d(w, W_SIGMA), sigphi = word_d(w, W_SIGPHI), beta = word_d(w, W_BETA);
  double eps = word_d(w, W_EPS), kv = word_d(w, W_KV), v0 = word_d(w, W_V0), dp = word_d(w, W_DP);
  if (!(sig > 0 && sig <= 1)) return corrupt(l, "sigma %g outside (0, 1]", sig);
  if (!(sigphi > 0 && sigphi <= 3.14159265358979323846 * (1 + 1e-15)))
    return corrupt(l, "sigma_phi %g outside (0, pi]", sigphi);
  if (!(beta > 0 && isfinite(beta)))
    return corrupt(l, "beta %g is not a finite positive number", beta);
  if (!isfinite(eps)) return corrupt(l, "eps_ll %g is not finite", eps);
  if (!(kv >= 0 && isfinite(kv))) return corrupt(l, "kv %g is not a finite number >= 0", kv);
  if (!isfinite(v0) || v0 < 0) return corrupt(l, "v0 %g is not a finite number >= 0", v0);
  if (!isfinite(dp)) return corrupt(l, "dp %g is not finite", dp);
  for (int k = 0; k < TT_NENERGY; k++)
    if (!isfinite(word_d(w, W_E + k))) return corrupt(l, "energy term %d is not finite", k);
  if (!isfinite(word_d(w, W_AREA)) || !isfinite(word_d(w, W_VOLUME)))
    return corrupt(l, "area or volume is not finite");
  for (size_t v = 0; v < n; v++) {
    for (int k = 0; k < 3; k++)
      if (!isfinite(word_d(x, (int)(3 * v + (size_t)k))))
        return corrupt(l, "vertex %zu: position is not finite", v);
    double k0 = word_d(kap, (int)v);
    if (!(k0 >= 0 && isfinite(k0)))
      return corrupt(l, "vertex %zu: kappa %g is not a finite number >= 0", v, k0);
    if (!kpar) continue;
    double a = word_d(kpar, (int)v), b = word_d(kperp, (int)v);
    if (!(a >= 0 && isfinite(a) && b >= 0 && isfinite(b)))
      return corrupt(l, "vertex %zu: kpar %g, kperp %g (finite numbers >= 0 expected)", v, a, b);
    if (!isfinite(word_d(c_par, (int)v)) || !isfinite(word_d(c_perp, (int)v)))
      return corrupt(l, "vertex %zu: cpar or cperp is not finite", v);
    for (int j = 0; j < 2; j++) {
      const unsigned char *d = j ? pdir : dir;
      double q = 0;
      for (int k = 0; k < 3; k++) {
        double c = word_d(d, (int)(3 * v + (size_t)k));
        q += c * c;
      }
      if (!(fabs(q - 1) < 1e-6))
        return corrupt(l, "vertex %zu: %s director is not a unit vector", v,
                       j ? "frozen" : "current");
    }
  }
  return TT_OK;
}

static int build(loader *l, tt_sim **out, void **extra, size_t *nextra) {
  const unsigned char *w = NULL;
  int st;
  if ((st = need(l, "SIMS", 8, W_NWORDS, &w)) != TT_OK) return st;
  int64_t nv = word_i(w, W_NV), nf = word_i(w, W_NF), ne = word_i(w, W_NE);
  int64_t terms = word_i(w, W_TERMS), hasdir = word_i(w, W_HASDIR), hasact = word_i(w, W_HASACT);
  if (nv < 4 || nv > TT_CKPT_MAX_VERTICES || nf != 2 * (nv - 2) || ne != 3 * (nv - 2))
    return corrupt(l, "impossible counts: %lld vertices, %lld faces, %lld edges", (long long)nv,
                   (long long)nf, (long long)ne);
  if (terms < 0 || (terms & ~(int64_t)TT_TERM_ALL))
    return corrupt(l, "unknown energy terms 0x%llx", (unsigned long long)terms);
  if (hasdir != ((terms & TT_TERM_NEMATIC) != 0))
    return corrupt(l, "director flag %lld does not match the terms", (long long)hasdir);
  if (hasact != 0 && hasact != 1) return corrupt(l, "bad activity flag");
  double sig = word_d(w, W_SIGMA), sigphi = word_d(w, W_SIGPHI);
  if (!isfinite(sig) || sig < 0 || !isfinite(sigphi) || sigphi < 0)
    return corrupt(l, "bad move steps (%g, %g)", sig, sigphi);
  for (int k = 0; k < TT_NMOVE; k++) {
    double wt = word_d(w, W_WEIGHT + k);
    if (!(wt >= 0 && wt <= WEIGHT_MAX)) return corrupt(l, "move weight %d is %g", k, wt);
    if (word_i(w, W_ATT + k) < 0 || word_i(w, W_ACC + k) < 0 ||
        word_i(w, W_ACC + k) > word_i(w, W_ATT + k))
      return corrupt(l, "bad move counters");
  }
  if (word_i(w, W_SWEEPS) < 0) return corrupt(l, "negative sweep count");
  /* every known section, and nothing else */
  static const char *const known[] = {"SIMS", "POS ", "HETO", "HENX", "HEFC", "VHE ", "FHE ",
                                      "DEG ", "RING", "TAG ", "KAPP", "PIN ", "LABL", "KPAR",
                                      "KPRP", "CPAR", "CPRP", "DIR ", "PDIR", "RNGN", "RNGS",
                                      "ACTS", "ACTZ", "ACTM", "ACTT", "ACTC", "XTRA", "HOLD"};
  for (int i = 0; i < l->n; i++) {
    size_t k = 0;
    for (; k < sizeof known / sizeof known[0]; k++)
      if (!memcmp(l->s[i].tag, known[k], 4)) break;
    if (k == sizeof known / sizeof known[0]) return corrupt(l, "unknown section '%s'", l->s[i].tag);
    if (!hasdir && ((k >= 13 && k <= 18) || k == 27))
      return corrupt(l, "director section '%s' without directors", l->s[i].tag);
    if (!hasact && k >= 21 && k <= 25)
      return corrupt(l, "activity section '%s' without activity", l->s[i].tag);
  }
  size_t n = (size_t)nv, f = (size_t)nf, e = (size_t)ne, is = sizeof(int);
  const unsigned char *x = NULL, *to = NULL, *nx = NULL, *fc = NULL, *vhe = NULL, *fhe = NULL,
                      *deg = NULL, *ring = NULL, *tag = NULL, *kap = NULL, *pin = NULL, *lab = NULL;
  if ((st = need(l, "POS ", 8, 3 * n, &x)) || (st = need(l, "HETO", (uint32_t)is, 2 * e, &to)) ||
      (st = need(l, "HENX", (uint32_t)is, 2 * e, &nx)) ||
      (st = need(l, "HEFC", (uint32_t)is, 2 * e, &fc)) ||
      (st = need(l, "VHE ", (uint32_t)is, n, &vhe)) ||
      (st = need(l, "FHE ", (uint32_t)is, f, &fhe)) ||
      (st = need(l, "DEG ", (uint32_t)is, n, &deg)) ||
      (st = need(l, "RING", (uint32_t)is, TT_DEG_MAX * n, &ring)) ||
      (st = need(l, "TAG ", 1, n, &tag)) || (st = need(l, "KAPP", 8, n, &kap)) ||
      (st = need(l, "PIN ", 1, n, &pin)) || (st = need(l, "LABL", (uint32_t)is, n, &lab)))
    return st;
  for (size_t v = 0; v < n; v++)
    if (pin[v] > 1) return corrupt(l, "vertex %zu: pinned flag %d", v, pin[v]);
  const unsigned char *hold = NULL; /* optional: absent, nothing is held */
  if (find(l, "HOLD") && (st = need(l, "HOLD", 1, n, &hold))) return st;
  for (size_t v = 0; hold && v < n; v++)
    if (hold[v] > 1) return corrupt(l, "vertex %zu: held flag %d", v, hold[v]);
  const unsigned char *kpar = NULL, *kperp = NULL, *c_par = NULL, *c_perp = NULL, *dir = NULL,
                      *pdir = NULL;
  if (hasdir && ((st = need(l, "KPAR", 8, n, &kpar)) || (st = need(l, "KPRP", 8, n, &kperp)) ||
                 (st = need(l, "CPAR", 8, n, &c_par)) || (st = need(l, "CPRP", 8, n, &c_perp)) ||
                 (st = need(l, "DIR ", 8, 3 * n, &dir)) || (st = need(l, "PDIR", 8, 3 * n, &pdir))))
    return st;
  const sect *xs = find(l, "XTRA");
  if (!xs || xs->esize != 1) return corrupt(l, "section 'XTRA' is missing or malformed");
  if ((st = check_indices(l, (int)nv, (int)nf, (int)ne, to, nx, fc, vhe, fhe, deg, ring, tag)) !=
      TT_OK)
    return st;
  if ((st = check_values(l, w, n, x, kap, kpar, kperp, c_par, c_perp, dir, pdir)) != TT_OK)
    return st;

  /* a mesh of the right sizes, then the stored arrays over it */
  int *faces = malloc(sizeof(int) * 3 * f);
  double *pos = malloc(sizeof(double) * 3 * n);
  if (!faces || !pos) {
    free(faces);
    free(pos);
    return tt_msg(l->msg, l->msglen, TT_ENOMEM, "%s: out of memory", l->path);
  }
  memcpy(pos, x, sizeof(double) * 3 * n);
  for (size_t i = 0; i < f; i++) {
    int h = elem_i(fhe, i);
    faces[3 * i] = elem_i(to, (size_t)(h ^ 1));
    faces[3 * i + 1] = elem_i(to, (size_t)h);
    faces[3 * i + 2] = elem_i(to, (size_t)elem_i(nx, (size_t)h));
  }
  tt_mesh *m;
  st = tt_mesh_new((int)nv, pos, (int)nf, faces, &m);
  free(faces);
  free(pos);
  if (st == TT_ENOMEM) return tt_msg(l->msg, l->msglen, st, "%s: out of memory", l->path);
  if (st != TT_OK)
    return corrupt(l, "the faces do not form a closed surface (%s)", tt_strerror(st));
  memcpy(m->he_to, to, is * 2 * e);
  memcpy(m->he_next, nx, is * 2 * e);
  memcpy(m->he_face, fc, is * 2 * e);
  memcpy(m->v_he, vhe, is * n);
  memcpy(m->f_he, fhe, is * f);
  memcpy(m->deg, deg, is * n);
  memcpy(m->ring, ring, is * TT_DEG_MAX * n);
  memcpy(m->tag, tag, n);
  char why[160];
  st = tt_mesh_check(m, 1, why, sizeof why);
  if (st != TT_OK) {
    tt_mesh_free(m);
    if (st == TT_ENOMEM) return tt_msg(l->msg, l->msglen, st, "%s: out of memory", l->path);
    return corrupt(l, "the mesh fails its check: %s", why);
  }
  tt_sim *s;
  if ((st = tt_sim_new(m, 0, &s)) != TT_OK)
    return tt_msg(l->msg, l->msglen, st, "%s: cannot rebuild the sim: %s", l->path,
                  tt_strerror(st));
  if ((st = tt_sim_set_terms(s, (unsigned)terms)) != TT_OK) {
    tt_sim_free(s);
    return tt_msg(l->msg, l->msglen, st, "%s: cannot switch the terms on: %s", l->path,
                  tt_strerror(st));
  }
  if (hasact && (st = load_activity(l, s)) != TT_OK) {
    tt_sim_free(s);
    return st;
  }
  if ((st = load_rng(l, s)) != TT_OK) {
    tt_sim_free(s);
    return st;
  }
  void *blob = NULL;
  if (xs->count && extra) {
    blob = malloc((size_t)xs->count);
    if (!blob) {
      tt_sim_free(s);
      return tt_msg(l->msg, l->msglen, TT_ENOMEM, "%s: out of memory", l->path);
    }
    memcpy(blob, xs->p, (size_t)xs->count);
  }
  /* every stored array and scalar */
  memcpy(s->kappa, kap, 8 * n);
  memcpy(s->pinned, pin, n);
  memcpy(s->label, lab, is * n);
  if (hasdir) {
    memcpy(s->kpar, kpar, 8 * n);
    memcpy(s->kperp, kperp, 8 * n);
    memcpy(s->c_par, c_par, 8 * n);
    memcpy(s->c_perp, c_perp, 8 * n);
    memcpy(s->dir, dir, 8 * 3 * n);
    memcpy(s->pin_dir, pdir, 8 * 3 * n);
    if (hold) memcpy(s->held, hold, n);
  }
  s->eps_ll = word_d(w, W_EPS);
  s->kv = word_d(w, W_KV);
  s->v0 = word_d(w, W_V0);
  s->dp = word_d(w, W_DP);
  s->beta = word_d(w, W_BETA);
  s->sigma = sig;
  s->sigma_phi = sigphi;
  for (int k = 0; k < TT_NMOVE; k++) {
    s->weight[k] = word_d(w, W_WEIGHT + k);
    s->att[k] = word_i(w, W_ATT + k);
    s->acc[k] = word_i(w, W_ACC + k);
  }
  s->sweeps = word_i(w, W_SWEEPS);
  s->movable_stale = 1;
  tt_sim_update_movable(s);
  /* caches from scratch (the same bits the running sim held), then the
  ** running totals as they were */
  tt_sim_refresh(s);
  for (int k = 0; k < TT_NENERGY; k++) s->e[k] = word_d(w, W_E + k);
  s->area = word_d(w, W_AREA);
  s->volume = word_d(w, W_VOLUME);
  *out = s;
  if (extra) {
    *extra = blob;
    *nextra = blob ? (size_t)xs->count : 0;
  }
  return TT_OK;
}

int tt_checkpoint_load(const char *path, tt_sim **s, void **extra, size_t *nextra, char *msg,
                       size_t msglen) {
  if (msg && msglen) msg[0] = 0;
  if (s) *s = NULL;
  if (extra) *extra = NULL;
  if (nextra) *nextra = 0;
  if (!path || !s || (!extra) != (!nextra))
    return tt_msg(msg, msglen, TT_EINVAL, "checkpoint: bad arguments");
  unsigned char *d = NULL;
  size_t size = 0;
  int st = tt_file_read(path, 0, &d, &size, msg, msglen);
  if (st != TT_OK) return st;
  loader *l = calloc(1, sizeof *l);
  if (!l) {
    free(d);
    return tt_msg(msg, msglen, TT_ENOMEM, "%s: out of memory", path);
  }
  l->path = path;
  l->msg = msg;
  l->msglen = msglen;
  st = parse_file(l, d, size);
  if (st == TT_OK) st = build(l, s, extra, nextra);
  free(l);
  free(d);
  return st;
}
