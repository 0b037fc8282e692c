/*
** test_io.c: frames (.vtu/.pvd), checkpoints and pictures. VTU round
** trips through our own reader (ASCII and binary) with exact equality;
** checkpoint round trip and exact resume bit for bit; truncated and
** corrupted checkpoints refused; PNG size, coverage and colours. The
** frames for the Python/VTK check (vtk_readback.py) are written by
** io_vtk_frames into TT_TEST_OUT_DIR/io_frames with a text sidecar.
*/
#define _POSIX_C_SOURCE 200809L
#include "test.h"
#include "activity.h"
#include "build.h"
#include "checkpoint.h"
#include "energy.h"
#include "fixtures.h"
#include "moves.h"
#include "render.h"
#include "sim.h"
#include "status.h"
#include "vtu.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#if defined(__has_include)
#if __has_include(<cairo.h>)
#include <cairo.h>
#define IO_CAIRO 1
#endif
#endif

#if defined(__SANITIZE_ADDRESS__)
/* fontconfig (under cairo's text) keeps its configuration for the life of
** the process: not a leak of ours */
const char *__lsan_default_suppressions(void);
const char *__lsan_default_suppressions(void) { return "leak:libfontconfig.so\n"; }
#endif

#ifndef TT_TEST_OUT_DIR
#define TT_TEST_OUT_DIR "."
#endif
#define OUT(name) TT_TEST_OUT_DIR "/" name

/* ---------------------------------------------------------------- */
/* fixtures                                                          */

/* A hydra with directors, anisotropy, alignment and a volume term, the
** head apex and its ring pinned with an aster, and activity on the cap
** (NULL act: no activity). Deterministic in seed. */
static int hydra_sim(unsigned long seed, int n, tt_sim **out, tt_activity **act) {
  tt_hydra_opts o;
  tt_hydra_defaults(&o);
  o.n = n;
  tt_mesh *m;
  ASSERT_OK(tt_build_hydra(&o, &m));
  tt_sim *s;
  ASSERT_OK(tt_sim_new(m, seed, &s));
  ASSERT_OK(tt_sim_set_terms(s, TT_TERM_ANISO | TT_TERM_LL | TT_TERM_VOLUME));
  int nv = s->m->nv;
  for (int v = 0; v < nv; v++) {
    s->kappa[v] = s->label[v] == TT_TAG_CAP ? 10.0 : 40.0 + 0.001 * v;
    s->kpar[v] = 20.0;
    s->kperp[v] = 30.0;
    s->c_par[v] = 0.0;
  }
  s->eps_ll = 3.0;
  s->kv = 0.5;
  s->v0 = 1.02 * s->volume;
  s->sigma = 0.12;
  int nb[TT_DEG_MAX];
  int d = tt_mesh_ring(s->m, o.apex, nb);
  ASSERT_OK(tt_sim_pin(s, o.apex, 1));
  for (int k = 0; k < d; k++) {
    int v = nb[k];
    ASSERT_OK(tt_sim_pin(s, v, 1));
    double t[3];
    for (int c = 0; c < 3; c++) t[c] = s->m->x[3 * o.apex + c] - s->m->x[3 * v + c];
    ASSERT_OK(tt_sim_set_director(s, v, t));
    s->label[v] = 7;
  }
  tt_sim_refresh(s);
  if (act) {
    int *zone = malloc(sizeof(int) * (size_t)nv), nz = 0;
    ASSERT(zone);
    for (int v = 0; v < nv; v++)
      if (s->m->tag[v] == TT_TAG_CAP && !s->pinned[v]) zone[nz++] = v;
    int st = tt_activity_new(s, zone, nz, NULL, act);
    free(zone);
    ASSERT_OK(st);
    ASSERT_OK(tt_sim_set_activity(s, *act));
    (*act)->n0plus = 0.8 * nz;
    ASSERT_OK(tt_activity_randomize(s, nz / 2));
  }
  *out = s;
  return 0;
}

static void run(tt_sim *s, int n) { tt_sim_run(s, n, 0, NULL); }

static int read_bytes(const char *path, unsigned char **d, size_t *n) {
  FILE *f = fopen(path, "rb");
  if (!f) return 1;
  fseek(f, 0, SEEK_END);
  long k = ftell(f);
  fseek(f, 0, SEEK_SET);
  *d = malloc((size_t)k + 1);
  if (!*d || fread(*d, 1, (size_t)k, f) != (size_t)k) {
    fclose(f);
    free(*d);
    return 1;
  }
  fclose(f);
  *n = (size_t)k;
  return 0;
}

static int write_bytes(const char *path, const unsigned char *d, size_t n) {
  FILE *f = fopen(path, "wb");
  if (!f) return 1;
  int bad = fwrite(d, 1, n, f) != n;
  return fclose(f) != 0 || bad;
}

static uint64_t fnv1a(const void *p, size_t n, uint64_t h) {
  const unsigned char *b = p;
  for (size_t i = 0; i < n; i++) {
    h ^= b[i];
    h *= 1099511628211ull;
  }
  return h;
}

/* a small reproducible generator for the corruption offsets */
static uint64_t lcg(uint64_t *x) {
  *x = *x * 6364136223846793005ull + 1442695040888963407ull;
  return *x >> 33;
}

/* ---------------------------------------------------------------- */
/* whole-state comparison                                            */

#define SAME(what, pa, pb, bytes)                                               \
  do {                                                                          \
    const void *pa_ = (pa), *pb_ = (pb);                                        \
    if ((pa_ == NULL) != (pb_ == NULL) || (pa_ && memcmp(pa_, pb_, (bytes)))) { \
      fprintf(stderr, "state differs in %s\n", what);                           \
      return 1;                                                                 \
    }                                                                           \
  } while (0)

static int same_sim(const tt_sim *a, const tt_sim *b) {
  ASSERT(a->m->nv == b->m->nv && a->m->nf == b->m->nf && a->m->ne == b->m->ne);
  size_t nv = (size_t)a->m->nv, nf = (size_t)a->m->nf, ne = (size_t)a->m->ne;
  SAME("x", a->m->x, b->m->x, 3 * nv * sizeof(double));
  SAME("he_to", a->m->he_to, b->m->he_to, 2 * ne * sizeof(int));
  SAME("he_next", a->m->he_next, b->m->he_next, 2 * ne * sizeof(int));
  SAME("he_face", a->m->he_face, b->m->he_face, 2 * ne * sizeof(int));
  SAME("v_he", a->m->v_he, b->m->v_he, nv * sizeof(int));
  SAME("f_he", a->m->f_he, b->m->f_he, nf * sizeof(int));
  SAME("deg", a->m->deg, b->m->deg, nv * sizeof(int));
  for (size_t v = 0; v < nv; v++)
    SAME("ring", TT_RING(a->m, v), TT_RING(b->m, v), (size_t)a->m->deg[v] * sizeof(int));
  SAME("tag", a->m->tag, b->m->tag, nv);
  SAME("fn", a->g.fn, b->g.fn, TT_FN * nf * sizeof(double));
  SAME("ed", a->g.ed, b->g.ed, TT_ED * ne * sizeof(double));
  SAME("vn", a->g.vn, b->g.vn, TT_VN * nv * sizeof(double));
  SAME("kappa", a->kappa, b->kappa, nv * sizeof(double));
  SAME("kpar", a->kpar, b->kpar, nv * sizeof(double));
  SAME("kperp", a->kperp, b->kperp, nv * sizeof(double));
  SAME("cpar", a->c_par, b->c_par, nv * sizeof(double));
  SAME("cperp", a->c_perp, b->c_perp, nv * sizeof(double));
  SAME("dir", a->dir, b->dir, 3 * nv * sizeof(double));
  SAME("pin_dir", a->pin_dir, b->pin_dir, 3 * nv * sizeof(double));
  SAME("pinned", a->pinned, b->pinned, nv);
  SAME("label", a->label, b->label, nv * sizeof(int));
  SAME("eb", a->eb, b->eb, nv * sizeof(double));
  SAME("ea", a->ea, b->ea, 2 * nv * sizeof(double));
  SAME("ell", a->ell, b->ell, ne * sizeof(double));
  SAME("e", a->e, b->e, sizeof a->e);
  SAME("area", &a->area, &b->area, sizeof a->area);
  SAME("volume", &a->volume, &b->volume, sizeof a->volume);
  SAME("cells", a->cells.bucket, b->cells.bucket, nv * sizeof(unsigned));
  ASSERT(a->terms == b->terms && a->vertex_energy == b->vertex_energy);
  double pa[] = {a->eps_ll, a->kv,        a->v0,        a->dp,        a->beta,
                 a->sigma,  a->sigma_phi, a->weight[0], a->weight[1], a->weight[2]};
  double pb[] = {b->eps_ll, b->kv,        b->v0,        b->dp,        b->beta,
                 b->sigma,  b->sigma_phi, b->weight[0], b->weight[1], b->weight[2]};
  SAME("parameters", pa, pb, sizeof pa);
  SAME("att", a->att, b->att, sizeof a->att);
  SAME("acc", a->acc, b->acc, sizeof a->acc);
  ASSERT(a->sweeps == b->sweeps);
  ASSERT(strcmp(gsl_rng_name(a->rng), gsl_rng_name(b->rng)) == 0);
  ASSERT(gsl_rng_size(a->rng) == gsl_rng_size(b->rng));
  /* mt19937's state is 624 words and an index, then padding */
  size_t rs = gsl_rng_size(a->rng);
  if (a->rng->type == gsl_rng_mt19937) rs = 624 * sizeof(unsigned long) + sizeof(int);
  SAME("rng", gsl_rng_state(a->rng), gsl_rng_state(b->rng), rs);
  tt_sim *ma = (tt_sim *)a, *mb = (tt_sim *)b;
  tt_sim_update_movable(ma);
  tt_sim_update_movable(mb);
  ASSERT(a->nmovable == b->nmovable);
  SAME("movable", a->movable, b->movable, (size_t)a->nmovable * sizeof(int));
  return 0;
}

static int same_activity(const tt_activity *a, const tt_activity *b) {
  ASSERT((a == NULL) == (b == NULL));
  if (!a) return 0;
  ASSERT(a->nv == b->nv && a->n == b->n && a->nplus == b->nplus && a->local == b->local);
  ASSERT(a->tries == b->tries && a->on == b->on && a->off == b->off);
  double pa[] = {a->n0plus, a->mu, a->f_switch}, pb[] = {b->n0plus, b->mu, b->f_switch};
  SAME("activity parameters", pa, pb, sizeof pa);
  SAME("zone", a->zone, b->zone, (size_t)a->n * sizeof(int));
  SAME("member", a->member, b->member, (size_t)a->nv);
  SAME("state", a->state, b->state, (size_t)a->nv);
  SAME("c_on", a->c_perp, b->c_perp, (size_t)a->nv * sizeof(double));
  return 0;
}

/* ---------------------------------------------------------------- */
/* VTU                                                               */

static int check_vtu(const tt_sim *s, const signed char *q2, const char *path) {
  int act = tt_activity_states(s) != NULL;
  char msg[256];
  tt_vtu *f;
  int st = tt_vtu_read(path, &f, msg, sizeof msg);
  if (st != TT_OK) fprintf(stderr, "%s\n", msg);
  ASSERT_OK(st);
  const tt_mesh *m = s->m;
  int nv = m->nv, nf = m->nf, ok = 1;
  ASSERT(f->nv == nv && f->nf == nf);
  ASSERT(memcmp(f->x, m->x, sizeof(double) * 3 * (size_t)nv) == 0);
  int *faces = malloc(sizeof(int) * 3 * (size_t)nf);
  ASSERT(faces);
  tt_mesh_faces(m, faces);
  ok &= memcmp(f->faces, faces, sizeof(int) * 3 * (size_t)nf) == 0;
  free(faces);
  ASSERT(ok);
  ASSERT(f->narray == 13);
  static const char *const names[] = {
      "activity", "activity_zone", "zone",  "pinned", "kappa", "cperp", "H", "K", "c1",
      "c2",       "director",      "normal"};
  for (int i = 0; i < 12; i++) {
    const tt_vtu_array *a = tt_vtu_find(f, names[i], 0);
    ASSERT(a && a->ncomp == (i >= 10 ? 3 : 1) && !a->cell);
    ASSERT(strcmp(f->array[i].name, names[i]) == 0);
  }
  const double *ac = tt_vtu_find(f, "activity", 0)->v, *zo = tt_vtu_find(f, "zone", 0)->v;
  const double *az = tt_vtu_find(f, "activity_zone", 0)->v;
  int nzone = 0;
  const double *pi = tt_vtu_find(f, "pinned", 0)->v, *ka = tt_vtu_find(f, "kappa", 0)->v;
  const double *cp = tt_vtu_find(f, "cperp", 0)->v, *H = tt_vtu_find(f, "H", 0)->v;
  const double *K = tt_vtu_find(f, "K", 0)->v, *c1 = tt_vtu_find(f, "c1", 0)->v;
  const double *c2 = tt_vtu_find(f, "c2", 0)->v, *di = tt_vtu_find(f, "director", 0)->v;
  const double *no = tt_vtu_find(f, "normal", 0)->v;
  for (int v = 0; v < nv && ok; v++) {
    double h, k, a1, a2;
    tt_geom_principal(&s->g, m, v, &a1, &a2, NULL, NULL, &h, &k);
    ok &= ac[v] == (act && tt_activity_states(s)[v] ? 1 : 0);
    ok &= az[v] == (act && tt_activity_member(s, v) ? 1 : 0);
    nzone += az[v] == 1;
    ok &= zo[v] == s->label[v] && pi[v] == s->pinned[v] && ka[v] == s->kappa[v];
    ok &= cp[v] == (s->c_perp ? s->c_perp[v] : 0.0);
    ok &= H[v] == h && K[v] == k && c1[v] == a1 && c2[v] == a2;
    for (int c = 0; c < 3; c++) {
      ok &= di[3 * v + c] == (s->dir ? s->dir[3 * v + c] : 0.0);
      ok &= no[3 * v + c] == s->g.vn[TT_VN * v + c];
    }
    if (!ok) fprintf(stderr, "%s: vertex %d differs\n", path, v);
  }
  ASSERT(nzone == (act ? tt_activity_size(s) : 0) && nzone < nv);
  const tt_vtu_array *ch = tt_vtu_find(f, "charge", 1);
  ASSERT(ch && ch->ncomp == 1 && ch->cell);
  for (int i = 0; i < nf; i++) ok &= ch->v[i] == (q2 ? 0.5 * q2[i] : 0.0);
  tt_vtu_free(f);
  ASSERT(ok);
  return 0;
}

static int vtu_case(int ascii) {
  tt_sim *s;
  tt_activity *a;
  ASSERT(hydra_sim(11, 400, &s, &a) == 0);
  run(s, 5);
  int nf = s->m->nf;
  signed char *q2 = malloc((size_t)nf);
  ASSERT(q2);
  for (int i = 0; i < nf; i++) q2[i] = (signed char)(i % 7 == 0 ? 1 : i % 11 == 0 ? -1 : 0);
  const char *path = ascii ? OUT("io_ascii.vtu") : OUT("io_binary.vtu");
  char msg[256];
  int st = tt_vtu_write(s, q2, path, ascii, msg, sizeof msg);
  if (st) fprintf(stderr, "%s\n", msg);
  ASSERT_OK(st);
  int bad = check_vtu(s, q2, path);
  /* the header says what it is */
  unsigned char *d;
  size_t n;
  ASSERT(read_bytes(path, &d, &n) == 0);
  d[n] = 0;
  int compressed = strstr((char *)d, "vtkZLibDataCompressor") != NULL;
  int appended = strstr((char *)d, "<AppendedData") != NULL;
  free(d);
  ASSERT(compressed == (!ascii && tt_vtu_compressed()));
  ASSERT(appended == !ascii);
  /* a sim without directors or activity: zeros */
  tt_sim *p;
  tt_mesh *m;
  ASSERT_OK(tt_build_icosphere(3, &m, NULL));
  ASSERT_OK(tt_sim_new(m, 3, &p));
  run(p, 3);
  ASSERT_OK(tt_vtu_write(p, NULL, path, ascii, msg, sizeof msg));
  bad |= check_vtu(p, NULL, path);
  tt_sim_free(p);
  free(q2);
  tt_sim_free(s);
  return bad;
}

int test_io_vtu_ascii(void) { return vtu_case(1); }
int test_io_vtu_binary(void) { return vtu_case(0); }

/* cut and damaged frames are refused or read, never a crash; a cut is
** always refused */
int test_io_vtu_rejects(void) {
  static const char *const files[] = {OUT("io_rej_ascii.vtu"), OUT("io_rej_binary.vtu")};
  tt_sim *s;
  tt_mesh *m;
  ASSERT_OK(tt_build_icosphere(2, &m, NULL));
  ASSERT_OK(tt_sim_new(m, 5, &s));
  ASSERT_OK(tt_sim_set_terms(s, TT_TERM_ANISO));
  char msg[256];
  uint64_t seed = 12345;
  int refused_flips = 0, flips = 0;
  for (int k = 0; k < 2; k++) {
    ASSERT_OK(tt_vtu_write(s, NULL, files[k], k == 0, msg, sizeof msg));
    unsigned char *d;
    size_t n;
    ASSERT(read_bytes(files[k], &d, &n) == 0);
    const char *cut = OUT("io_rej_cut.vtu");
    for (int i = 0; i < 150; i++) {
      size_t at = i == 0 ? 0 : i == 1 ? n - 2 : lcg(&seed) % (n - 1);
      ASSERT(write_bytes(cut, d, at) == 0);
      tt_vtu *f = NULL;
      int st = tt_vtu_read(cut, &f, msg, sizeof msg);
      if (st != TT_ECORRUPT) fprintf(stderr, "cut at %zu of %zu: status %d\n", at, n, st);
      ASSERT(st == TT_ECORRUPT && f == NULL && msg[0]);
    }
    for (int i = 0; i < 150; i++) {
      size_t at = lcg(&seed) % n;
      unsigned char old = d[at];
      d[at] ^= (unsigned char)(1 + lcg(&seed) % 255);
      ASSERT(write_bytes(cut, d, n) == 0);
      d[at] = old;
      tt_vtu *f = NULL;
      int st = tt_vtu_read(cut, &f, msg, sizeof msg);
      ASSERT(st == TT_OK || st == TT_ECORRUPT);
      ASSERT((st == TT_OK) == (f != NULL));
      flips++;
      refused_flips += st != TT_OK;
      tt_vtu_free(f);
    }
    free(d);
  }
  printf("  vtu: 300 cuts refused, %d of %d damaged files refused (the rest read)\n", refused_flips,
         flips);
  /* not ours at all */
  ASSERT(write_bytes(OUT("io_rej_cut.vtu"), (const unsigned char *)"hello", 5) == 0);
  tt_vtu *f = NULL;
  ASSERT(tt_vtu_read(OUT("io_rej_cut.vtu"), &f, msg, sizeof msg) == TT_ECORRUPT && !f);
  ASSERT(tt_vtu_read(OUT("io_no_such_file.vtu"), &f, msg, sizeof msg) == TT_EIO && !f);
  tt_sim_free(s);
  return 0;
}

/* ---------------------------------------------------------------- */
/* PVD and the frames the Python check reads                         */

static void sidecar_array(FILE *f, const char *name, int ncomp, size_t n, const double *v) {
  fprintf(f, "%s %d %zu\n", name, ncomp, n);
  for (size_t i = 0; i < n; i++) fprintf(f, "%.17g%c", v[i], i + 1 == n ? '\n' : ' ');
}

int test_io_vtk_frames(void) {
  const char *dir = OUT("io_frames");
  mkdir(dir, 0777);
  tt_sim *s;
  tt_activity *a;
  ASSERT(hydra_sim(21, 500, &s, &a) == 0);
  int nf = s->m->nf;
  signed char *q2 = malloc((size_t)nf);
  ASSERT(q2);
  enum { NFRAMES = 3 };
  char names[NFRAMES][64], paths[NFRAMES][512];
  const char *files[NFRAMES];
  double times[NFRAMES];
  char msg[256];
  for (int k = 0; k < NFRAMES; k++) {
    run(s, 4);
    for (int i = 0; i < nf; i++)
      q2[i] = (signed char)((i + k) % 5 == 0 ? 1 : (i + k) % 9 == 0 ? -1 : 0);
    snprintf(names[k], sizeof names[k], "frame_%06lld.vtu", s->sweeps);
    snprintf(paths[k], sizeof paths[k], "%s/%s", dir, names[k]);
    files[k] = names[k];
    times[k] = (double)s->sweeps;
    /* the last frame in ASCII, so VTK reads both encodings */
    ASSERT_OK(tt_vtu_write(s, q2, paths[k], k == NFRAMES - 1, msg, sizeof msg));
    tt_vtu *f;
    ASSERT_OK(tt_vtu_read(paths[k], &f, msg, sizeof msg));
    char side[600];
    snprintf(side, sizeof side, "%s.txt", paths[k]);
    FILE *out = fopen(side, "w");
    ASSERT(out);
    fprintf(out, "points %d cells %d\n", f->nv, f->nf);
    sidecar_array(out, "Points", 3, 3 * (size_t)f->nv, f->x);
    double *fc = malloc(sizeof(double) * 3 * (size_t)f->nf);
    ASSERT(fc);
    for (int i = 0; i < 3 * f->nf; i++) fc[i] = f->faces[i];
    sidecar_array(out, "connectivity", 3, 3 * (size_t)f->nf, fc);
    free(fc);
    for (int i = 0; i < f->narray; i++) {
      const tt_vtu_array *y = &f->array[i];
      char nm[80];
      snprintf(nm, sizeof nm, "%s:%s", y->cell ? "cell" : "point", y->name);
      sidecar_array(out, nm, y->ncomp, (size_t)y->ncomp * (size_t)(y->cell ? f->nf : f->nv), y->v);
    }
    ASSERT(fclose(out) == 0);
    tt_vtu_free(f);
  }
  char pvd[512];
  snprintf(pvd, sizeof pvd, "%s/frames.pvd", dir);
  ASSERT_OK(tt_vtu_write_pvd(pvd, files, times, NULL, NFRAMES, msg, sizeof msg));
  unsigned char *d;
  size_t n;
  ASSERT(read_bytes(pvd, &d, &n) == 0);
  d[n] = 0;
  for (int k = 0; k < NFRAMES; k++) ASSERT(strstr((char *)d, names[k]));
  free(d);
  free(q2);
  tt_sim_free(s);
  return 0;
}

/* ---------------------------------------------------------------- */
/* checkpoints                                                       */

/* the running caches equal a fresh recomputation bit for bit (what
** loading relies on) */
int test_io_ckpt_caches(void) {
  tt_sim *s;
  tt_activity *a;
  ASSERT(hydra_sim(5, 400, &s, &a) == 0);
  run(s, 30);
  fx_snap snap;
  ASSERT_OK(fx_snapshot(s, &snap));
  double e[TT_NENERGY], area = s->area, vol = s->volume;
  memcpy(e, s->e, sizeof e);
  tt_sim_refresh(s);
  int differ = memcmp(e, s->e, sizeof e) != 0 || vol != s->volume;
  memcpy(s->e, e, sizeof e);
  s->area = area;
  s->volume = vol;
  long at = fx_snap_diff(s, &snap);
  if (at >= 0) fprintf(stderr, "fresh caches differ at byte %ld\n", at);
  ASSERT(at < 0);
  printf("  running totals %s a fresh sum in the last bits (saved and restored as is)\n",
         differ ? "differ from" : "equal");
  fx_snap_free(&snap);
  tt_sim_free(s);
  return 0;
}

int test_io_ckpt_roundtrip(void) {
  tt_sim *s, *t;
  tt_activity *a, *b;
  ASSERT(hydra_sim(7, 400, &s, &a) == 0);
  run(s, 20);
  const char extra[] = "stage 2, sweep 17";
  const char *path = OUT("io_roundtrip.ckpt");
  char msg[256];
  int st = tt_checkpoint_save(s, extra, sizeof extra, path, msg, sizeof msg);
  if (st) fprintf(stderr, "%s\n", msg);
  ASSERT_OK(st);
  void *x;
  size_t nx;
  st = tt_checkpoint_load(path, &t, &x, &nx, msg, sizeof msg);
  if (st) fprintf(stderr, "%s\n", msg);
  ASSERT_OK(st);
  ASSERT(nx == sizeof extra && memcmp(x, extra, nx) == 0);
  free(x);
  ASSERT(same_sim(s, t) == 0);
  b = t->act;
  ASSERT(same_activity(a, b) == 0);
  fx_snap snap;
  ASSERT_OK(fx_snapshot(s, &snap));
  ASSERT(fx_snap_diff(t, &snap) < 0);
  fx_snap_free(&snap);
  ASSERT(tt_mesh_check(t->m, 1, msg, sizeof msg) == TT_OK);
  /* both go on the same way */
  run(s, 50);
  run(t, 50);
  ASSERT(memcmp(s->m->x, t->m->x, sizeof(double) * 3 * (size_t)s->m->nv) == 0);
  ASSERT(same_sim(s, t) == 0);
  ASSERT(same_activity(a, b) == 0);
  ASSERT(s->acc[TT_MOVE_SHIFT] > 0 && s->acc[TT_MOVE_FLIP] > 0 && a->on + a->off > 0);
  /* without activity, directors or blob */
  tt_sim *p, *q;
  tt_mesh *m;
  ASSERT_OK(tt_build_icosphere(3, &m, NULL));
  ASSERT_OK(tt_sim_new(m, 9, &p));
  run(p, 10);
  ASSERT_OK(tt_checkpoint_save(p, NULL, 0, path, msg, sizeof msg));
  ASSERT_OK(tt_checkpoint_load(path, &q, &x, &nx, msg, sizeof msg));
  ASSERT(q->act == NULL && x == NULL && nx == 0 && q->dir == NULL);
  ASSERT(same_sim(p, q) == 0);
  run(p, 20);
  run(q, 20);
  ASSERT(same_sim(p, q) == 0);
  tt_sim_free(p);
  tt_sim_free(q);
  tt_sim_free(s);
  tt_sim_free(t);
  return 0;
}

/* hash of a checkpoint file of s (every stored array) */
static int state_hash(const tt_sim *s, const char *path, uint64_t *h) {
  char msg[256];
  ASSERT_OK(tt_checkpoint_save(s, NULL, 0, path, msg, sizeof msg));
  unsigned char *d;
  size_t n;
  ASSERT(read_bytes(path, &d, &n) == 0);
  *h = fnv1a(d, n, 1469598103934665603ull);
  free(d);
  return 0;
}

/* 2S sweeps in one go equal S sweeps, save, load, S sweeps */
int test_io_ckpt_resume(void) {
  enum { S = 40 };
  tt_sim *s1, *s2, *s3;
  tt_activity *a1, *a2, *a3;
  ASSERT(hydra_sim(99, 400, &s1, &a1) == 0);
  ASSERT(hydra_sim(99, 400, &s2, &a2) == 0);
  run(s1, 2 * S);
  run(s2, S);
  char msg[256];
  const char *path = OUT("io_resume.ckpt");
  long long host = 1234567;
  ASSERT_OK(tt_checkpoint_save(s2, &host, sizeof host, path, msg, sizeof msg));
  tt_sim_free(s2);
  void *x;
  size_t nx;
  ASSERT_OK(tt_checkpoint_load(path, &s3, &x, &nx, msg, sizeof msg));
  ASSERT(nx == sizeof host && memcmp(x, &host, nx) == 0);
  free(x);
  a3 = s3->act;
  run(s3, S);
  ASSERT(s1->sweeps == 2 * S && s3->sweeps == 2 * S);
  ASSERT(same_sim(s1, s3) == 0);
  ASSERT(same_activity(a1, a3) == 0);
  fx_snap snap;
  ASSERT_OK(fx_snapshot(s1, &snap));
  ASSERT(fx_snap_diff(s3, &snap) < 0);
  fx_snap_free(&snap);
  uint64_t h1, h3;
  ASSERT(state_hash(s1, OUT("io_hash1.ckpt"), &h1) == 0);
  ASSERT(state_hash(s3, OUT("io_hash2.ckpt"), &h3) == 0);
  ASSERT(h1 == h3);
  printf("  resumed run identical after %d + %d sweeps: state hash %016llx, E = %.17g\n", S, S,
         (unsigned long long)h1, tt_sim_energy(s3));
  tt_sim_free(s1);
  tt_sim_free(s3);
  return 0;
}

/* locate section tag in a checkpoint image: offset of its data, or 0 */
static size_t section_at(const unsigned char *d, size_t n, const char *tag, size_t *bytes) {
  size_t p = TT_CKPT_HEADER;
  while (p + 16 <= n) {
    uint32_t es;
    uint64_t cnt;
    memcpy(&es, d + p + 4, 4);
    memcpy(&cnt, d + p + 8, 8);
    size_t b = (size_t)(es * cnt), pad = (8 - b % 8) % 8;
    if (!memcmp(d + p, tag, 4)) {
      if (bytes) *bytes = b;
      return p + 16;
    }
    p += 16 + b + pad;
  }
  return 0;
}

/* recompute both checksums after an edit */
static void reseal(unsigned char *d, size_t n) {
  uint32_t c = (uint32_t)tt_checkpoint_crc32(0, d + TT_CKPT_HEADER, n - TT_CKPT_HEADER);
  memcpy(d + 32, &c, 4);
  c = (uint32_t)tt_checkpoint_crc32(0, d, 36);
  memcpy(d + 36, &c, 4);
}

static int expect_corrupt(const unsigned char *d, size_t n, const char *what) {
  const char *path = OUT("io_bad.ckpt");
  ASSERT(write_bytes(path, d, n) == 0);
  tt_sim *s = (tt_sim *)1;
  void *x = (void *)1;
  size_t nx = 1;
  char msg[256] = "";
  int st = tt_checkpoint_load(path, &s, &x, &nx, msg, sizeof msg);
  if (st != TT_ECORRUPT) fprintf(stderr, "%s: status %d (%s)\n", what, st, msg);
  ASSERT(st == TT_ECORRUPT);
  ASSERT(!s && !x && !nx && msg[0]);
  return 0;
}

int test_io_ckpt_corrupt(void) {
  tt_sim *s;
  tt_activity *a;
  ASSERT(hydra_sim(3, 300, &s, &a) == 0);
  run(s, 5);
  const char *path = OUT("io_corrupt.ckpt");
  char msg[256];
  ASSERT_OK(tt_checkpoint_save(s, "xyz", 3, path, msg, sizeof msg));
  unsigned char *d;
  size_t n;
  ASSERT(read_bytes(path, &d, &n) == 0);
  /* the known answer of CRC-32 */
  ASSERT(tt_checkpoint_crc32(0, "123456789", 9) == 0xCBF43926ul);
  uint64_t seed = 777;
  for (int i = 0; i < 300; i++) {
    size_t at = i < 3 ? (size_t[]){0, TT_CKPT_HEADER - 1, n - 1}[i] : lcg(&seed) % n;
    ASSERT(expect_corrupt(d, at, "truncated") == 0);
  }
  unsigned char *e = malloc(n);
  ASSERT(e);
  for (int i = 0; i < 300; i++) {
    memcpy(e, d, n);
    size_t at = lcg(&seed) % n;
    e[at] ^= (unsigned char)(1 + lcg(&seed) % 255);
    ASSERT(expect_corrupt(e, n, "flipped byte") == 0);
  }
  /* damage behind a valid checksum: the content checks */
  size_t b, o;
  int nv = s->m->nv;
  memcpy(e, d, n); /* impossible counts */
  o = section_at(e, n, "SIMS", &b);
  ASSERT(o);
  int64_t big = 1000000000;
  memcpy(e + o, &big, 8);
  reseal(e, n);
  ASSERT(expect_corrupt(e, n, "counts") == 0);
  memcpy(e, d, n); /* a half-edge pointing outside the mesh */
  o = section_at(e, n, "HETO", &b);
  int bad = nv + 3;
  memcpy(e + o + 4 * 17, &bad, 4);
  reseal(e, n);
  ASSERT(expect_corrupt(e, n, "index") == 0);
  memcpy(e, d, n); /* a consistent-looking but wrong topology */
  o = section_at(e, n, "HENX", &b);
  int h0, h1;
  memcpy(&h0, e + o, 4);
  memcpy(&h1, e + o + 4, 4);
  memcpy(e + o, &h1, 4);
  memcpy(e + o + 4, &h0, 4);
  reseal(e, n);
  ASSERT(expect_corrupt(e, n, "topology") == 0);
  memcpy(e, d, n); /* two vertices on top of each other: geometry fails */
  o = section_at(e, n, "POS ", &b);
  memcpy(e + o, e + o + 8 * 3 * 50, 24);
  reseal(e, n);
  ASSERT(expect_corrupt(e, n, "geometry") == 0);
  memcpy(e, d, n); /* a degree out of range */
  o = section_at(e, n, "DEG ", &b);
  bad = 12;
  memcpy(e + o + 4 * 5, &bad, 4);
  reseal(e, n);
  ASSERT(expect_corrupt(e, n, "degree") == 0);
  memcpy(e, d, n); /* a section claiming more than the file holds */
  o = section_at(e, n, "KAPP", &b);
  uint64_t huge = (uint64_t)1 << 60;
  memcpy(e + o - 8, &huge, 8);
  reseal(e, n);
  ASSERT(expect_corrupt(e, n, "length") == 0);
  memcpy(e, d, n); /* payload length in the header */
  uint64_t plen = (uint64_t)1 << 40;
  memcpy(e + 24, &plen, 8);
  reseal(e, n);
  ASSERT(expect_corrupt(e, n, "payload length") == 0);
  memcpy(e, d, n); /* another version */
  uint32_t ver = 2;
  memcpy(e + 8, &ver, 4);
  reseal(e, n);
  ASSERT(expect_corrupt(e, n, "version") == 0);
  memcpy(e, d, n); /* generator state: taus2's third word below its bound */
  o = section_at(e, n, "RNGS", &b);
  ASSERT(s->rng->type == gsl_rng_taus2 && b == gsl_rng_size(s->rng));
  unsigned long s3 = 3;
  memcpy(e + o + 2 * sizeof(unsigned long), &s3, sizeof s3);
  reseal(e, n);
  ASSERT(expect_corrupt(e, n, "rng") == 0);
  memcpy(e, d, n); /* activity: a state outside the zone */
  o = section_at(e, n, "ACTT", &b);
  int outside = -1;
  for (int v = 0; v < nv; v++)
    if (!a->member[v]) {
      outside = v;
      break;
    }
  ASSERT(outside >= 0);
  e[o + (size_t)outside] = 1;
  reseal(e, n);
  ASSERT(expect_corrupt(e, n, "activity") == 0);
  memcpy(e, d, n); /* ring out of order */
  o = section_at(e, n, "RING", &b);
  memcpy(&h0, e + o, 4);
  memcpy(&h1, e + o + 4, 4);
  memcpy(e + o, &h1, 4);
  memcpy(e + o + 4, &h0, 4);
  reseal(e, n);
  ASSERT(expect_corrupt(e, n, "ring") == 0);
  /* the untouched file still loads */
  tt_sim *t;
  void *x;
  size_t nx;
  ASSERT(write_bytes(path, d, n) == 0);
  ASSERT_OK(tt_checkpoint_load(path, &t, &x, &nx, msg, sizeof msg));
  ASSERT(nx == 3 && memcmp(x, "xyz", 3) == 0);
  free(x);
  tt_sim_free(t);
  ASSERT(tt_checkpoint_load(OUT("io_no_such.ckpt"), &t, &x, &nx, msg, sizeof msg) == TT_EIO);
  /* a file with an mt19937 generator (the format names the generator:
  ** any of GSL's loads, mt19937 and taus2 states are checked) loads with
  ** its state, and a state index out of range is refused */
  gsl_rng *mt = gsl_rng_alloc(gsl_rng_mt19937);
  ASSERT(mt);
  gsl_rng_set(mt, 5);
  gsl_rng_free(s->rng);
  s->rng = mt;
  ASSERT_OK(tt_checkpoint_save(s, "xyz", 3, path, msg, sizeof msg));
  ASSERT_OK(tt_checkpoint_load(path, &t, &x, &nx, msg, sizeof msg));
  ASSERT(t->rng->type == gsl_rng_mt19937 && gsl_rng_get(t->rng) == gsl_rng_get(s->rng));
  free(x);
  tt_sim_free(t);
  free(d);
  ASSERT(read_bytes(path, &d, &n) == 0);
  o = section_at(d, n, "RNGS", &b);
  int mti = -5;
  memcpy(d + o + 624 * sizeof(unsigned long), &mti, sizeof mti);
  reseal(d, n);
  ASSERT(expect_corrupt(d, n, "mt19937 index") == 0);
  free(e);
  free(d);
  tt_sim_free(s);
  return 0;
}

/* ---------------------------------------------------------------- */
/* pictures                                                          */

#ifdef IO_CAIRO
typedef struct pic {
  int w, h;
  double ink, yellow, blue;
} pic;

/* fractions of non-white, yellow and blue pixels of a PNG */
static int look(const char *path, pic *p) {
  cairo_surface_t *sf = cairo_image_surface_create_from_png(path);
  ASSERT(cairo_surface_status(sf) == CAIRO_STATUS_SUCCESS);
  cairo_surface_flush(sf);
  p->w = cairo_image_surface_get_width(sf);
  p->h = cairo_image_surface_get_height(sf);
  int stride = cairo_image_surface_get_stride(sf);
  const unsigned char *px = cairo_image_surface_get_data(sf);
  long ink = 0, yel = 0, blu = 0;
  for (int y = 0; y < p->h; y++)
    for (int x = 0; x < p->w; x++) {
      uint32_t v;
      memcpy(&v, px + (size_t)y * (size_t)stride + 4 * (size_t)x, 4);
      int r = (v >> 16) & 255, g = (v >> 8) & 255, b = v & 255;
      if (r < 250 || g < 250 || b < 250) ink++;
      if (r > 60 && g > 45 && r > 2 * b && g > 2 * b) yel++;
      if (b > 40 && b > r + 25 && b > g) blu++;
    }
  double np = (double)p->w * p->h;
  p->ink = ink / np;
  p->yellow = yel / np;
  p->blue = blu / np;
  cairo_surface_destroy(sf);
  return 0;
}
#endif

int test_io_render(void) {
  if (!tt_render_available()) {
    printf("  built without cairo: skipped\n");
    return 0;
  }
#ifdef IO_CAIRO
  char msg[256];
  /* a sphere, half active */
  tt_mesh *m;
  ASSERT_OK(tt_build_icosphere(6, &m, NULL));
  int nv = m->nv, nf = m->nf;
  int *faces = malloc(sizeof(int) * 3 * (size_t)nf);
  unsigned char *act = malloc((size_t)nv);
  ASSERT(faces && act);
  tt_mesh_faces(m, faces);
  for (int v = 0; v < nv; v++) act[v] = m->x[3 * v] + 0.3 * m->x[3 * v + 2] > 0;
  tt_render_opts o;
  tt_render_defaults(&o);
  o.width = 640;
  o.height = 480;
  const char *p1 = OUT("io_sphere_activity.png");
  int st = tt_render_png(nv, m->x, nf, faces, NULL, act, &o, p1, msg, sizeof msg);
  if (st) fprintf(stderr, "%s\n", msg);
  ASSERT_OK(st);
  pic p;
  ASSERT(look(p1, &p) == 0);
  printf("  sphere: %dx%d, %.1f%% covered, %.1f%% yellow, %.1f%% blue\n", p.w, p.h, 100 * p.ink,
         100 * p.yellow, 100 * p.blue);
  ASSERT(p.w == 640 && p.h == 480);
  ASSERT(p.ink > 0.2 && p.ink < 0.9);
  ASSERT(p.yellow > 0.03 && p.blue > 0.03);
  /* every view; bad options refused */
  for (int v = 0; v < TT_NVIEW; v++) {
    o.view = v;
    ASSERT_OK(tt_render_png(nv, m->x, nf, faces, NULL, act, &o, p1, msg, sizeof msg));
  }
  ASSERT(tt_render_view("side") == TT_VIEW_SIDE && tt_render_view("back") == -1);
  o.width = 3;
  ASSERT(tt_render_png(nv, m->x, nf, faces, NULL, act, &o, p1, msg, sizeof msg) == TT_EINVAL);
  o.width = 640;
  faces[4] = nv;
  ASSERT(tt_render_png(nv, m->x, nf, faces, NULL, act, &o, p1, msg, sizeof msg) == TT_EINVAL);
  free(faces);
  free(act);
  tt_mesh_free(m);

  /* a hydra, live and read back from a frame: activity and H */
  tt_sim *s;
  tt_activity *a;
  ASSERT(hydra_sim(13, 2000, &s, &a) == 0);
  run(s, 10);
  nv = s->m->nv;
  nf = s->m->nf;
  faces = malloc(sizeof(int) * 3 * (size_t)nf);
  ASSERT(faces);
  tt_mesh_faces(s->m, faces);
  tt_render_defaults(&o);
  o.width = 600;
  o.height = 800;
  o.view = TT_VIEW_FRONT;
  const char *p2 = OUT("io_hydra_activity.png");
  ASSERT_OK(tt_render_png(nv, s->m->x, nf, faces, NULL, a->state, &o, p2, msg, sizeof msg));
  ASSERT(look(p2, &p) == 0);
  printf("  hydra: %dx%d, %.1f%% covered, %.1f%% yellow, %.1f%% blue\n", p.w, p.h, 100 * p.ink,
         100 * p.yellow, 100 * p.blue);
  ASSERT(p.w == 600 && p.h == 800 && p.ink > 0.1 && p.ink < 0.9);
  ASSERT(p.yellow > 0.005 && p.blue > 0.05);
  free(faces);
  const char *fv = OUT("io_render_frame.vtu");
  ASSERT_OK(tt_vtu_write(s, NULL, fv, 0, msg, sizeof msg));
  tt_vtu *f;
  ASSERT_OK(tt_vtu_read(fv, &f, msg, sizeof msg));
  o.label = "H";
  o.view = TT_VIEW_ISO;
  const char *p3 = OUT("io_hydra_H.png");
  ASSERT_OK(tt_render_png(f->nv, f->x, f->nf, f->faces, tt_vtu_find(f, "H", 0)->v, NULL, &o, p3,
                          msg, sizeof msg));
  ASSERT(look(p3, &p) == 0);
  ASSERT(p.ink > 0.1 && p.ink < 0.9);
  o.label = "kappa";
  o.view = TT_VIEW_SIDE;
  ASSERT_OK(tt_render_png(f->nv, f->x, f->nf, f->faces, tt_vtu_find(f, "kappa", 0)->v, NULL, &o,
                          OUT("io_hydra_kappa.png"), msg, sizeof msg));
  tt_vtu_free(f);
  tt_sim_free(s);
  cairo_debug_reset_static_data(); /* cairo's font caches, for the leak checker */
#endif
  return 0;
}

/* values behind a valid checksum that no setter accepts (issue 16): each
** is refused with a message naming it. Words of SIMS: 6 eps_ll, 7 kv,
** 10 beta, 11 sigma, 12 sigma_phi (kernel/checkpoint.c) */
static int expect_value(const unsigned char *d, size_t n, const char *tag, size_t at, double x,
                        const char *name) {
  unsigned char *e = malloc(n);
  ASSERT(e);
  memcpy(e, d, n);
  size_t b, o = section_at(e, n, tag, &b);
  ASSERT(o && at + 8 <= b);
  memcpy(e + o + at, &x, 8);
  reseal(e, n);
  const char *path = OUT("io_value.ckpt");
  ASSERT(write_bytes(path, e, n) == 0);
  free(e);
  tt_sim *s;
  void *xb;
  size_t nx;
  char msg[256] = "";
  int st = tt_checkpoint_load(path, &s, &xb, &nx, msg, sizeof msg);
  if (st != TT_ECORRUPT || !strstr(msg, name))
    fprintf(stderr, "%s = %g: status %d (%s)\n", name, x, st, msg);
  ASSERT(st == TT_ECORRUPT && strstr(msg, name));
  return 0;
}

int test_io_ckpt_values(void) {
  tt_sim *s;
  tt_activity *a;
  ASSERT(hydra_sim(3, 300, &s, &a) == 0);
  run(s, 5);
  const char *path = OUT("io_values.ckpt");
  char msg[256];
  ASSERT_OK(tt_checkpoint_save(s, "", 0, path, msg, sizeof msg));
  unsigned char *d;
  size_t n;
  ASSERT(read_bytes(path, &d, &n) == 0);
  double nan = NAN, inf = INFINITY;
  ASSERT(expect_value(d, n, "KAPP", 8 * 7, nan, "kappa") == 0);
  ASSERT(expect_value(d, n, "KAPP", 8 * 7, -1.0, "kappa") == 0);
  ASSERT(expect_value(d, n, "KAPP", 0, inf, "kappa") == 0);
  ASSERT(expect_value(d, n, "KPAR", 8 * 3, -2.0, "kpar") == 0);
  ASSERT(expect_value(d, n, "CPRP", 8 * 3, nan, "cperp") == 0);
  ASSERT(expect_value(d, n, "POS ", 8 * 10, nan, "position") == 0);
  ASSERT(expect_value(d, n, "DIR ", 8 * 4, 2.0, "director") == 0);
  ASSERT(expect_value(d, n, "SIMS", 8 * 6, nan, "eps_ll") == 0);
  ASSERT(expect_value(d, n, "SIMS", 8 * 7, -1.0, "kv") == 0);
  ASSERT(expect_value(d, n, "SIMS", 8 * 10, 0.0, "beta") == 0);
  ASSERT(expect_value(d, n, "SIMS", 8 * 11, 1.5, "sigma") == 0);
  ASSERT(expect_value(d, n, "SIMS", 8 * 12, 4.0, "sigma_phi") == 0);
  ASSERT(expect_value(d, n, "ACTS", 8 * 4, -1.0, "activity values") == 0);
  ASSERT(expect_value(d, n, "ACTC", 8 * 2, nan, "activity values") == 0);
  /* and the file itself loads */
  tt_sim *t;
  void *x;
  size_t nx;
  ASSERT_OK(tt_checkpoint_load(path, &t, &x, &nx, msg, sizeof msg));
  tt_sim_free(t);
  free(x);
  free(d);
  tt_sim_free(s);
  return 0;
}
