/*
** vtu_write.c: VTK XML UnstructuredGrid frames and ParaView collections
** (see vtu.h). The writer builds the whole file in memory (appended arrays
** first, so the XML can carry their offsets) and commits it atomically.
*/
#define _POSIX_C_SOURCE 200809L
#include "vtu.h"
#include "activity.h"
#include "vtu_format.h"
#include "geometry.h"
#include "fileio.h"
#include "status.h"

#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#ifdef TT_HAVE_ZLIB
#include <zlib.h>
#endif

#define BLOCK 32768u /* uncompressed bytes per zlib block (VTK's default) */

int tt_vtu_compressed(void) {
#ifdef TT_HAVE_ZLIB
  return 1;
#else
  return 0;
#endif
}

/* ---------------------------------------------------------------- */
/* growing byte buffer                                               */

typedef struct buf {
  unsigned char *p;
  size_t n, cap;
  int bad;
} buf;

static int reserve(buf *b, size_t extra) {
  if (b->bad) return 0;
  if (extra > SIZE_MAX - b->n) {
    b->bad = 1;
    return 0;
  }
  if (b->n + extra <= b->cap) return 1;
  size_t cap = b->cap ? b->cap : 4096;
  while (cap < b->n + extra) {
    if (cap > SIZE_MAX / 2) {
      cap = b->n + extra;
      break;
    }
    cap *= 2;
  }
  unsigned char *p = realloc(b->p, cap);
  if (!p) {
    b->bad = 1;
    return 0;
  }
  b->p = p;
  b->cap = cap;
  return 1;
}

static void bput(buf *b, const void *d, size_t n) {
  if (!n || !reserve(b, n)) return;
  memcpy(b->p + b->n, d, n);
  b->n += n;
}

static void bprintf(buf *b, const char *fmt, ...) {
  char tmp[256];
  va_list ap;
  va_start(ap, fmt);
  int k = vsnprintf(tmp, sizeof tmp, fmt, ap);
  va_end(ap);
  if (k < 0) {
    b->bad = 1;
    return;
  }
  if ((size_t)k < sizeof tmp) {
    bput(b, tmp, (size_t)k);
    return;
  }
  if (!reserve(b, (size_t)k + 1)) return;
  va_start(ap, fmt);
  vsnprintf((char *)b->p + b->n, (size_t)k + 1, fmt, ap);
  va_end(ap);
  b->n += (size_t)k;
}

/* XML-escaped copy of s */
static void bescape(buf *b, const char *s) {
  for (; *s; s++) {
    switch (*s) {
      case '&': bput(b, "&amp;", 5); break;
      case '<': bput(b, "&lt;", 4); break;
      case '>': bput(b, "&gt;", 4); break;
      case '"': bput(b, "&quot;", 6); break;
      case '\'': bput(b, "&apos;", 6); break;
      default: bput(b, s, 1);
    }
  }
}

/* ---------------------------------------------------------------- */
/* writer                                                            */

typedef struct warr {
  const char *name;
  int type, ncomp;
  size_t count; /* values (tuples * ncomp) */
  const void *p;
  size_t offset; /* in the appended block */
} warr;

static void encode_raw(buf *app, const warr *a) {
  uint64_t nb = (uint64_t)(a->count * tsize[a->type]);
  bput(app, &nb, 8);
  bput(app, a->p, a->count * tsize[a->type]);
}

#ifdef TT_HAVE_ZLIB
/* VTK's zlib block format: UInt64 header [nblocks, block size, size of
** the last block (0: full), compressed size of each block], then the
** compressed blocks */
static void encode_zlib(buf *app, const warr *a) {
  size_t n = a->count * tsize[a->type];
  size_t nb = n / BLOCK + (n % BLOCK != 0);
  uint64_t head[3] = {nb, BLOCK, n % BLOCK};
  bput(app, head, sizeof head);
  size_t sizes = app->n;
  if (!reserve(app, 8 * nb)) return;
  memset(app->p + app->n, 0, 8 * nb);
  app->n += 8 * nb;
  const unsigned char *src = a->p;
  for (size_t k = 0; k < nb; k++) {
    size_t bl = k + 1 < nb || n % BLOCK == 0 ? BLOCK : n % BLOCK;
    uLong bound = compressBound((uLong)bl);
    if (!reserve(app, bound)) return;
    uLongf dl = bound;
    if (compress2(app->p + app->n, &dl, src + k * BLOCK, (uLong)bl, Z_DEFAULT_COMPRESSION) !=
        Z_OK) {
      app->bad = 1;
      return;
    }
    uint64_t c = dl;
    memcpy(app->p + sizes + 8 * k, &c, 8);
    app->n += dl;
  }
}
#endif

static void xml_array(buf *x, const warr *a, int ascii) {
  bprintf(x, "        <DataArray type=\"%s\" Name=\"%s\"", tname[a->type], a->name);
  if (a->ncomp > 1) bprintf(x, " NumberOfComponents=\"%d\"", a->ncomp);
  if (!ascii) {
    bprintf(x, " format=\"appended\" offset=\"%zu\"/>\n", a->offset);
    return;
  }
  bprintf(x, " format=\"ascii\">\n");
  int per = a->ncomp > 1 ? a->ncomp : 6;
  for (size_t i = 0; i < a->count; i++) {
    if (i % (size_t)per == 0) bput(x, "          ", 10);
    if (a->type == T_F64) bprintf(x, "%.17g", get_value(a->p, a->type, i));
    else if (a->type == T_I64) {
      int64_t v;
      memcpy(&v, (const char *)a->p + 8 * i, 8);
      bprintf(x, "%lld", (long long)v);
    } else bprintf(x, "%.0f", get_value(a->p, a->type, i));
    bput(x, (i + 1) % (size_t)per == 0 || i + 1 == a->count ? "\n" : " ", 1);
  }
  bprintf(x, "        </DataArray>\n");
}

enum {
  A_ACTIVITY,
  A_ACTIVITY_ZONE,
  A_ZONE,
  A_PINNED,
  A_KAPPA,
  A_C_PERP,
  A_H,
  A_K,
  A_C1,
  A_C2,
  A_DIRECTOR,
  A_NORMAL,
  NPOINT_ARRAYS
};

int tt_vtu_write(const tt_sim *s, const signed char *face_charge2, const char *path, int ascii,
                 char *msg, size_t msglen) {
  if (msg && msglen) msg[0] = 0;
  if (!s || !path) return tt_msg(msg, msglen, TT_EINVAL, "vtu: no sim or no path");
  const tt_mesh *m = s->m;
  size_t nv = (size_t)m->nv, nf = (size_t)m->nf;
  unsigned char *act = calloc(2 * nv, 1), *member = act ? act + nv : NULL;
  double *f64 = malloc(sizeof(double) * nv * 12); /* kappa cperp H K c1 c2 dir[3] normal[3] */
  double *charge = malloc(sizeof(double) * nf);
  int *faces = malloc(sizeof(int) * 3 * nf);
  int64_t *conn = malloc(sizeof(int64_t) * 3 * nf), *offs = malloc(sizeof(int64_t) * nf);
  unsigned char *types = malloc(nf);
  buf app = {0}, x = {0};
  int st = TT_OK;
  if (!act || !f64 || !charge || !faces || !conn || !offs || !types) {
    st = tt_msg(msg, msglen, TT_ENOMEM, "%s: out of memory", path);
    goto out;
  }
  if (s->act)
    for (size_t v = 0; v < nv; v++) {
      act[v] = s->act->state[v] != 0;
      member[v] = s->act->member[v] != 0;
    }
  double *kap = f64, *c_perp = f64 + nv, *hh = f64 + 2 * nv, *kk = f64 + 3 * nv;
  double *c1 = f64 + 4 * nv, *c2 = f64 + 5 * nv, *dir = f64 + 6 * nv, *nor = f64 + 9 * nv;
  for (size_t v = 0; v < nv; v++) {
    kap[v] = s->kappa[v];
    c_perp[v] = s->c_perp ? s->c_perp[v] : 0.0;
    tt_geom_principal(&s->g, m, (int)v, c1 + v, c2 + v, NULL, NULL, hh + v, kk + v);
    for (int k = 0; k < 3; k++) {
      dir[3 * v + k] = s->dir ? s->dir[3 * v + k] : 0.0;
      nor[3 * v + k] = s->g.vn[TT_VN * v + k];
    }
  }
  for (size_t f = 0; f < nf; f++) charge[f] = face_charge2 ? 0.5 * face_charge2[f] : 0.0;
  tt_mesh_faces(m, faces);
  for (size_t i = 0; i < 3 * nf; i++) conn[i] = faces[i];
  for (size_t f = 0; f < nf; f++) {
    offs[f] = 3 * (int64_t)(f + 1);
    types[f] = 5;
  }

  warr pa[NPOINT_ARRAYS] = {
      {"activity", T_U8, 1, nv, act, 0},
      {"activity_zone", T_U8, 1, nv, member, 0},
      {"zone", T_I32, 1, nv, s->label, 0},
      {"pinned", T_U8, 1, nv, s->pinned, 0},
      {"kappa", T_F64, 1, nv, kap, 0},
      {"cperp", T_F64, 1, nv, c_perp, 0},
      {"H", T_F64, 1, nv, hh, 0},
      {"K", T_F64, 1, nv, kk, 0},
      {"c1", T_F64, 1, nv, c1, 0},
      {"c2", T_F64, 1, nv, c2, 0},
      {"director", T_F64, 3, 3 * nv, dir, 0},
      {"normal", T_F64, 3, 3 * nv, nor, 0},
  };
  warr ca = {"charge", T_F64, 1, nf, charge, 0};
  warr pts = {"Points", T_F64, 3, 3 * nv, m->x, 0};
  warr cells[3] = {{"connectivity", T_I64, 1, 3 * nf, conn, 0},
                   {"offsets", T_I64, 1, nf, offs, 0},
                   {"types", T_U8, 1, nf, types, 0}};
  warr *all[NPOINT_ARRAYS + 5];
  int na = 0;
  for (int i = 0; i < NPOINT_ARRAYS; i++) all[na++] = &pa[i];
  all[na++] = &ca;
  all[na++] = &pts;
  for (int i = 0; i < 3; i++) all[na++] = &cells[i];
  int zlib = !ascii && tt_vtu_compressed();
  if (!ascii)
    for (int i = 0; i < na; i++) {
      all[i]->offset = app.n;
#ifdef TT_HAVE_ZLIB
      if (zlib) encode_zlib(&app, all[i]);
      else
#endif
        encode_raw(&app, all[i]);
    }

  bprintf(&x, "<?xml version=\"1.0\"?>\n");
  bprintf(
      &x,
      "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"%s\" header_type=\"UInt64\"",
      little_endian() ? "LittleEndian" : "BigEndian");
  if (zlib) bprintf(&x, " compressor=\"vtkZLibDataCompressor\"");
  bprintf(&x, ">\n  <UnstructuredGrid>\n    <Piece NumberOfPoints=\"%zu\" NumberOfCells=\"%zu\">\n",
          nv, nf);
  bprintf(&x, "      <PointData Scalars=\"activity\" Vectors=\"director\" Normals=\"normal\">\n");
  for (int i = 0; i < NPOINT_ARRAYS; i++) xml_array(&x, &pa[i], ascii);
  bprintf(&x, "      </PointData>\n      <CellData Scalars=\"charge\">\n");
  xml_array(&x, &ca, ascii);
  bprintf(&x, "      </CellData>\n      <Points>\n");
  xml_array(&x, &pts, ascii);
  bprintf(&x, "      </Points>\n      <Cells>\n");
  for (int i = 0; i < 3; i++) xml_array(&x, &cells[i], ascii);
  bprintf(&x, "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n");
  if (!ascii) {
    bprintf(&x, "  <AppendedData encoding=\"raw\">\n   _");
    bput(&x, app.p, app.n);
    bprintf(&x, "\n  </AppendedData>\n");
  }
  bprintf(&x, "</VTKFile>\n");
  if (x.bad || app.bad)
    st = tt_msg(msg, msglen, TT_ENOMEM, "%s: out of memory (or compression failed)", path);
  else st = tt_file_commit(path, x.p, x.n, msg, msglen);
out:
  free(act);
  free(f64);
  free(charge);
  free(faces);
  free(conn);
  free(offs);
  free(types);
  free(app.p);
  free(x.p);
  return st;
}

int tt_vtu_write_pvd(const char *path, const char *const *files, const double *times,
                     const int *parts, int n, char *msg, size_t msglen) {
  if (msg && msglen) msg[0] = 0;
  if (!path || n < 0 || (n > 0 && (!files || !times)))
    return tt_msg(msg, msglen, TT_EINVAL, "pvd: bad arguments");
  for (int i = 0; i < n; i++)
    if (!files[i] || !isfinite(times[i]) || (parts && parts[i] < 0))
      return tt_msg(msg, msglen, TT_EINVAL,
                    "%s: frame %d has no file name, a non-finite time or a negative part", path, i);
  buf b = {0};
  bprintf(
      &b,
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"%s\">\n"
      "  <Collection>\n",
      little_endian() ? "LittleEndian" : "BigEndian");
  for (int i = 0; i < n; i++) {
    bprintf(&b, "    <DataSet timestep=\"%.17g\" group=\"\" part=\"%d\" file=\"", times[i],
            parts ? parts[i] : 0);
    bescape(&b, files[i]);
    bprintf(&b, "\"/>\n");
  }
  bprintf(&b, "  </Collection>\n</VTKFile>\n");
  int st = b.bad ? tt_msg(msg, msglen, TT_ENOMEM, "%s: out of memory", path)
                 : tt_file_commit(path, b.p, b.n, msg, msglen);
  free(b.p);
  return st;
}
