/*
** vtu_read.c: reads back the frames vtu_write.c writes (see vtu.h). The
** reader takes the file into memory, walks the XML part with a small tag
** scanner that never leaves the buffer, and checks every count, offset and
** length against the file before it allocates or copies.
*/
#define _POSIX_C_SOURCE 200809L
#include "vtu.h"
#include "vtu_format.h"
#include "fileio.h"
#include "status.h"

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#ifdef TT_HAVE_ZLIB
#include <zlib.h>
#endif

#define ZRATIO 1032u /* deflate never compresses better than this */

/* ---------------------------------------------------------------- */
/* reader: the XML scanner                                           */

typedef struct tag {
  char name[32];
  const char *attr, *attr_end; /* the attribute text */
  const char *after;           /* first byte after '>' */
  int close, empty;            /* </name>, <name/> */
} tag;

static int is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

static const char *find(const char *p, const char *end, const char *s) {
  size_t n = strlen(s);
  for (; (size_t)(end - p) >= n; p++)
    if (*p == *s && memcmp(p, s, n) == 0) return p;
  return NULL;
}

/* next element tag at or after *pos: 1 found, 0 none, -1 malformed */
static int next_tag(const char **pos, const char *end, tag *t) {
  const char *p = *pos;
  for (;;) {
    while (p < end && *p != '<') p++;
    if (p >= end) return 0;
    if (end - p >= 4 && memcmp(p, "<!--", 4) == 0) {
      const char *q = find(p + 4, end, "-->");
      if (!q) return -1;
      p = q + 3;
      continue;
    }
    if (end - p >= 2 && (p[1] == '?' || p[1] == '!')) {
      const char *q = p + 2;
      while (q < end && *q != '>') q++;
      if (q >= end) return -1;
      p = q + 1;
      continue;
    }
    break;
  }
  p++;
  t->close = p < end && *p == '/';
  if (t->close) p++;
  size_t k = 0;
  while (p < end && !is_space(*p) && *p != '>' && *p != '/') {
    if (k + 1 >= sizeof t->name) return -1;
    t->name[k++] = *p++;
  }
  t->name[k] = 0;
  if (!k) return -1;
  t->attr = p;
  char quote = 0;
  while (p < end && (quote || *p != '>')) {
    if (quote) {
      if (*p == quote) quote = 0;
    } else if (*p == '"' || *p == '\'') quote = *p;
    p++;
  }
  if (p >= end) return -1;
  t->empty = p > t->attr && p[-1] == '/';
  t->attr_end = t->empty ? p - 1 : p;
  t->after = p + 1;
  *pos = p + 1;
  return 1;
}

/* attribute key of t into out (unescaped): 1 found, 0 absent, -1 malformed
** or too long */
static int get_attr(const tag *t, const char *key, char *out, size_t outlen) {
  const char *p = t->attr, *end = t->attr_end;
  size_t kl = strlen(key);
  for (;;) {
    while (p < end && is_space(*p)) p++;
    if (p >= end) return 0;
    const char *n0 = p;
    while (p < end && *p != '=' && !is_space(*p)) p++;
    const char *n1 = p;
    while (p < end && is_space(*p)) p++;
    if (p >= end || *p != '=' || n1 == n0) return -1;
    p++;
    while (p < end && is_space(*p)) p++;
    if (p >= end || (*p != '"' && *p != '\'')) return -1;
    char q = *p++;
    const char *v0 = p;
    while (p < end && *p != q) p++;
    if (p >= end) return -1;
    const char *v1 = p++;
    if ((size_t)(n1 - n0) != kl || memcmp(n0, key, kl) != 0) continue;
    size_t k = 0;
    for (const char *c = v0; c < v1; c++) {
      char ch = *c;
      if (ch == '&') {
        static const struct {
          const char *e;
          char c;
        } ents[] = {
            {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
        size_t i = 0;
        for (; i < 5; i++) {
          size_t el = strlen(ents[i].e);
          if ((size_t)(v1 - c) >= el && memcmp(c, ents[i].e, el) == 0) {
            ch = ents[i].c;
            c += el - 1;
            break;
          }
        }
        if (i == 5) return -1;
      }
      if (k + 1 >= outlen) return -1;
      out[k++] = ch;
    }
    out[k] = 0;
    return 1;
  }
}

/* a non-negative integer attribute (absent: def); -1 if malformed */
static long long int_attr(const tag *t, const char *key, long long def, long long max) {
  char v[32];
  int r = get_attr(t, key, v, sizeof v);
  if (r == 0) return def;
  if (r < 0 || !v[0]) return -1;
  long long x = 0;
  for (const char *c = v; *c; c++) {
    if (*c < '0' || *c > '9') return -1;
    x = 10 * x + (*c - '0');
    if (x > max) return -1;
  }
  return x;
}

/* ---------------------------------------------------------------- */
/* reader: arrays                                                    */

enum { S_NONE, S_POINTDATA, S_CELLDATA, S_POINTS, S_CELLS };

typedef struct rarr {
  char name[TT_VTU_NAME_MAX];
  int sect, type, ncomp;
  size_t count; /* values expected */
  int appended;
  size_t offset;
  double *v;
} rarr;

typedef struct reader {
  const char *path;
  const unsigned char *data; /* file contents */
  size_t size;
  size_t app; /* start of appended data, or 0 */
  int hsize;  /* 4 or 8 */
  int zlib;
  char *msg;
  size_t msglen;
} reader;

static int corrupt(reader *r, const char *fmt, ...) {
  char prefix[512];
  snprintf(prefix, sizeof prefix, "%s: ", r->path);
  va_list ap;
  va_start(ap, fmt);
  tt_vmsg(r->msg, r->msglen, TT_ECORRUPT, prefix, fmt, ap);
  va_end(ap);
  return TT_ECORRUPT;
}

/* parse count ASCII values between p and end into a->v */
static int parse_ascii(reader *r, rarr *a, const char *p, const char *end) {
  /* every value takes at least two bytes (a digit and a separator) */
  if (a->count > (size_t)(end - p) / 2 + 1)
    return corrupt(r, "array '%s' is shorter than its %zu values", a->name, a->count);
  a->v = malloc(sizeof(double) * (a->count ? a->count : 1));
  if (!a->v) return tt_msg(r->msg, r->msglen, TT_ENOMEM, "%s: out of memory", r->path);
  for (size_t i = 0; i < a->count; i++) {
    while (p < end && is_space(*p)) p++;
    if (p >= end || *p == '<')
      return corrupt(r, "array '%s' has %zu values, %zu expected", a->name, i, a->count);
    char *e;
    errno = 0;
    double x = strtod(p, &e);
    if (e == p || e > end || (e < end && !is_space(*e) && *e != '<'))
      return corrupt(r, "array '%s': bad number at value %zu", a->name, i);
    if (a->type != T_F32 && a->type != T_F64 && x != floor(x))
      return corrupt(r, "array '%s': non-integer value %g for type %s", a->name, x, tname[a->type]);
    a->v[i] = x;
    p = e;
  }
  while (p < end && is_space(*p)) p++;
  if (p < end) return corrupt(r, "array '%s' has more than %zu values", a->name, a->count);
  return TT_OK;
}

static uint64_t hword(const reader *r, const unsigned char *p) {
  if (r->hsize == 4) {
    uint32_t v;
    memcpy(&v, p, 4);
    return v;
  }
  uint64_t v;
  memcpy(&v, p, 8);
  return v;
}

/* decode an appended array: raw [size][bytes] or zlib blocks */
static int parse_appended(reader *r, rarr *a) {
  if (!r->app)
    return corrupt(r, "array '%s' is appended but the file has no appended data", a->name);
  size_t avail = r->size - r->app;
  if (a->offset >= avail)
    return corrupt(r, "array '%s': offset %zu beyond the end of the file", a->name, a->offset);
  const unsigned char *p = r->data + r->app + a->offset;
  avail -= a->offset;
  if (a->count > SIZE_MAX / 8) return corrupt(r, "array '%s' is too large", a->name);
  size_t want = a->count * tsize[a->type];
  unsigned char *raw = NULL;
  const unsigned char *src;
  size_t hs = (size_t)r->hsize;
  if (!r->zlib) {
    if (avail < hs) return corrupt(r, "array '%s': header truncated", a->name);
    uint64_t n = hword(r, p);
    if (n != want)
      return corrupt(r, "array '%s' holds %llu bytes, %zu expected", a->name, (unsigned long long)n,
                     want);
    if (n > avail - hs) return corrupt(r, "array '%s' is truncated", a->name);
    src = p + hs;
  } else {
#ifdef TT_HAVE_ZLIB
    if (avail < 3 * hs) return corrupt(r, "array '%s': compression header truncated", a->name);
    uint64_t nb = hword(r, p), bs = hword(r, p + hs), last = hword(r, p + 2 * hs);
    if (nb > (avail - 3 * hs) / hs)
      return corrupt(r, "array '%s': block count %llu does not fit the file", a->name,
                     (unsigned long long)nb);
    if (bs == 0 || last > bs || bs > UINT32_MAX || (nb == 0 && want != 0))
      return corrupt(r, "array '%s': bad compression header", a->name);
    uint64_t total = nb ? (nb - 1) * bs + (last ? last : bs) : 0;
    if (total != want)
      return corrupt(r, "array '%s' holds %llu bytes, %zu expected", a->name,
                     (unsigned long long)total, want);
    const unsigned char *cs = p + 3 * hs, *blk = cs + nb * hs;
    size_t left = avail - 3 * hs - nb * hs;
    uint64_t csum = 0;
    for (uint64_t k = 0; k < nb; k++) {
      uint64_t c = hword(r, cs + k * hs);
      uint64_t ul = k + 1 < nb || !last ? bs : last;
      if (c == 0 || c > left - csum || ul > (uint64_t)ZRATIO * c + 64)
        return corrupt(r, "array '%s': compressed block %llu has a bad size", a->name,
                       (unsigned long long)k);
      csum += c;
    }
    raw = malloc(want ? want : 1);
    if (!raw) return tt_msg(r->msg, r->msglen, TT_ENOMEM, "%s: out of memory", r->path);
    size_t out = 0;
    for (uint64_t k = 0; k < nb; k++) {
      uint64_t c = hword(r, cs + k * hs);
      uLongf ul = (uLongf)(k + 1 < nb || !last ? bs : last), got = ul;
      if (uncompress(raw + out, &got, blk, (uLong)c) != Z_OK || got != ul) {
        free(raw);
        return corrupt(r, "array '%s': compressed block %llu does not inflate", a->name,
                       (unsigned long long)k);
      }
      out += ul;
      blk += c;
    }
    src = raw;
#else
    return corrupt(r, "compressed data, but the kernel was built without zlib");
#endif
  }
  a->v = malloc(sizeof(double) * (a->count ? a->count : 1));
  if (!a->v) {
    free(raw);
    return tt_msg(r->msg, r->msglen, TT_ENOMEM, "%s: out of memory", r->path);
  }
  for (size_t i = 0; i < a->count; i++) a->v[i] = get_value(src, a->type, i);
  free(raw);
  return TT_OK;
}

void tt_vtu_free(tt_vtu *f) {
  if (!f) return;
  free(f->x);
  free(f->faces);
  for (int i = 0; i < f->narray; i++) free(f->array[i].v);
  free(f->array);
  free(f);
}

const tt_vtu_array *tt_vtu_find(const tt_vtu *f, const char *name, int cell) {
  for (int i = 0; i < f->narray; i++)
    if (f->array[i].cell == (cell != 0) && strcmp(f->array[i].name, name) == 0) return &f->array[i];
  return NULL;
}

static int parse(reader *r, tt_vtu *out, rarr **arrs, int *narr) {
  const char *text = (const char *)r->data;
  const char *hend = find(text, text + r->size, "<AppendedData");
  if (!hend) hend = text + r->size;
  if (memchr(text, 0, (size_t)(hend - text))) return corrupt(r, "binary bytes in the XML part");
  const char *p = text;
  tag t;
  int sect = S_NONE, seen_file = 0, seen_piece = 0, st;
  long long nv = -1, nf = -1;
  rarr *a = *arrs;
  while ((st = next_tag(&p, hend, &t)) == 1) {
    char v[TT_VTU_NAME_MAX];
    if (t.close) {
      if ((sect == S_POINTDATA && !strcmp(t.name, "PointData")) ||
          (sect == S_CELLDATA && !strcmp(t.name, "CellData")) ||
          (sect == S_POINTS && !strcmp(t.name, "Points")) ||
          (sect == S_CELLS && !strcmp(t.name, "Cells")))
        sect = S_NONE;
      continue;
    }
    if (!strcmp(t.name, "VTKFile")) {
      if (seen_file++) return corrupt(r, "two VTKFile elements");
      if (get_attr(&t, "type", v, sizeof v) != 1 || strcmp(v, "UnstructuredGrid"))
        return corrupt(r, "not a VTK UnstructuredGrid file");
      int bo = get_attr(&t, "byte_order", v, sizeof v);
      if (bo < 0 || (bo == 1 && strcmp(v, little_endian() ? "LittleEndian" : "BigEndian")))
        return corrupt(r, "byte order '%s' is not this machine's", bo == 1 ? v : "?");
      int ht = get_attr(&t, "header_type", v, sizeof v);
      if (ht < 0 || (ht == 1 && strcmp(v, "UInt64") && strcmp(v, "UInt32")))
        return corrupt(r, "unsupported header_type");
      r->hsize = ht == 1 && !strcmp(v, "UInt64") ? 8 : 4;
      int cp = get_attr(&t, "compressor", v, sizeof v);
      if (cp < 0 || (cp == 1 && v[0] && strcmp(v, "vtkZLibDataCompressor")))
        return corrupt(r, "unsupported compressor '%s'", cp == 1 ? v : "?");
      r->zlib = cp == 1 && v[0];
    } else if (!strcmp(t.name, "Piece")) {
      if (!seen_file) return corrupt(r, "Piece outside VTKFile");
      if (seen_piece++) return corrupt(r, "more than one Piece");
      nv = int_attr(&t, "NumberOfPoints", -1, TT_VTU_MAX_POINTS);
      nf = int_attr(&t, "NumberOfCells", -1, 2LL * TT_VTU_MAX_POINTS);
      if (nv < 1 || nf < 1) return corrupt(r, "bad or missing NumberOfPoints / NumberOfCells");
    } else if (!strcmp(t.name, "PointData") || !strcmp(t.name, "CellData") ||
               !strcmp(t.name, "Points") || !strcmp(t.name, "Cells")) {
      if (!seen_piece) return corrupt(r, "%s outside a Piece", t.name);
      if (sect != S_NONE) return corrupt(r, "%s nested in another section", t.name);
      if (!t.empty)
        sect = t.name[0] == 'P' ? (t.name[5] == 'D' ? S_POINTDATA : S_POINTS)
                                : (t.name[4] == 'D' ? S_CELLDATA : S_CELLS);
    } else if (!strcmp(t.name, "DataArray")) {
      if (sect == S_NONE) { /* e.g. FieldData: not ours, skip its content */
        if (!t.empty) {
          const char *q = find(t.after, hend, "</DataArray");
          if (!q) return corrupt(r, "unterminated DataArray");
          p = q;
        }
        continue;
      }
      if (*narr >= TT_VTU_MAX_ARRAYS + 4) return corrupt(r, "too many arrays");
      rarr *x = &a[(*narr)++];
      memset(x, 0, sizeof *x);
      x->sect = sect;
      if (get_attr(&t, "Name", x->name, sizeof x->name) != 1) {
        if (sect == S_POINTS) strcpy(x->name, "Points");
        else return corrupt(r, "DataArray without a (short) Name");
      }
      if (get_attr(&t, "type", v, sizeof v) != 1 || (x->type = type_of(v)) < 0)
        return corrupt(r, "array '%s' has an unknown type", x->name);
      long long nc = int_attr(&t, "NumberOfComponents", 1, 64);
      if (nc < 1 || nc > 9) return corrupt(r, "array '%s': bad NumberOfComponents", x->name);
      x->ncomp = (int)nc;
      for (int i = 0; i < *narr - 1; i++)
        if (a[i].sect == sect && !strcmp(a[i].name, x->name))
          return corrupt(r, "array '%s' appears twice", x->name);
      size_t tuples;
      if (sect == S_POINTS) {
        if (x->ncomp != 3) return corrupt(r, "Points must have 3 components");
        tuples = (size_t)nv;
      } else if (sect == S_POINTDATA) tuples = (size_t)nv;
      else if (sect == S_CELLDATA) tuples = (size_t)nf;
      else {
        if (x->ncomp != 1) return corrupt(r, "cell array '%s' must have 1 component", x->name);
        if (!strcmp(x->name, "connectivity")) tuples = 3 * (size_t)nf;
        else if (!strcmp(x->name, "offsets") || !strcmp(x->name, "types")) tuples = (size_t)nf;
        else return corrupt(r, "unknown Cells array '%s'", x->name);
      }
      x->count = tuples * (size_t)x->ncomp;
      if (get_attr(&t, "format", v, sizeof v) != 1)
        return corrupt(r, "array '%s' has no format", x->name);
      if (!strcmp(v, "appended")) {
        long long off =
            int_attr(&t, "offset", -1, (long long)(r->size < LLONG_MAX ? r->size : LLONG_MAX));
        if (off < 0) return corrupt(r, "array '%s': bad offset", x->name);
        x->appended = 1;
        x->offset = (size_t)off;
        if (!t.empty) {
          const char *q = find(t.after, hend, "</DataArray");
          if (!q) return corrupt(r, "unterminated DataArray '%s'", x->name);
          p = q;
        }
      } else if (!strcmp(v, "ascii")) {
        if (t.empty) return corrupt(r, "ASCII array '%s' has no values", x->name);
        const char *q = find(t.after, hend, "</DataArray");
        if (!q) return corrupt(r, "unterminated DataArray '%s'", x->name);
        if ((st = parse_ascii(r, x, t.after, q)) != TT_OK) return st;
        p = q;
      } else {
        return corrupt(r, "array '%s': format '%s' is not supported (ascii or appended only)",
                       x->name, v);
      }
    }
  }
  if (st < 0) return corrupt(r, "malformed XML");
  if (!seen_piece) return corrupt(r, "no Piece");
  size_t e = r->size; /* a cut file has lost its closing tag */
  while (e > 0 && is_space(text[e - 1])) e--;
  if (e < 10 || memcmp(text + e - 10, "</VTKFile>", 10))
    return corrupt(r, "the file does not end with </VTKFile> (truncated?)");
  if (hend < text + r->size) { /* the appended block: <AppendedData encoding="raw"> _ data */
    const char *q = hend;
    char enc[8];
    if (next_tag(&q, text + r->size, &t) != 1 || get_attr(&t, "encoding", enc, sizeof enc) != 1)
      return corrupt(r, "malformed AppendedData");
    if (strcmp(enc, "raw")) return corrupt(r, "appended data is not raw (base64 is not supported)");
    while (q < text + r->size && is_space(*q)) q++;
    if (q >= text + r->size || *q != '_')
      return corrupt(r, "appended data does not start with '_'");
    r->app = (size_t)(q + 1 - text);
  }
  for (int i = 0; i < *narr; i++)
    if (a[i].appended && (st = parse_appended(r, &a[i])) != TT_OK) return st;
  out->nv = (int)nv;
  out->nf = (int)nf;
  return TT_OK;
}

int tt_vtu_read(const char *path, tt_vtu **out, char *msg, size_t msglen) {
  if (msg && msglen) msg[0] = 0;
  *out = NULL;
  if (!path) return tt_msg(msg, msglen, TT_EINVAL, "vtu: no path");
  unsigned char *data = NULL;
  size_t size = 0;
  int st = tt_file_read(path, 1, &data, &size, msg, msglen);
  if (st != TT_OK) return st;
  reader r = {path, data, size, 0, 4, 0, msg, msglen};
  rarr *arrs = calloc(TT_VTU_MAX_ARRAYS + 4, sizeof *arrs);
  tt_vtu *f = calloc(1, sizeof *f);
  int narr = 0;
  if (!arrs || !f) {
    st = tt_msg(msg, msglen, TT_ENOMEM, "%s: out of memory", path);
    goto out;
  }
  if ((st = parse(&r, f, &arrs, &narr)) != TT_OK) goto out;
  const rarr *pts = NULL, *conn = NULL, *offs = NULL, *types = NULL;
  int ndata = 0;
  for (int i = 0; i < narr; i++) {
    const rarr *x = &arrs[i];
    if (x->sect == S_POINTS) {
      if (pts) {
        st = corrupt(&r, "two Points arrays");
        goto out;
      }
      pts = x;
    } else if (x->sect == S_CELLS) {
      if (!strcmp(x->name, "connectivity")) conn = x;
      else if (!strcmp(x->name, "offsets")) offs = x;
      else types = x;
    } else ndata++;
  }
  if (!pts || !conn || !offs || !types) {
    st = corrupt(&r, "missing Points or Cells arrays");
    goto out;
  }
  if (ndata > TT_VTU_MAX_ARRAYS) {
    st = corrupt(&r, "too many arrays");
    goto out;
  }
  size_t nv = (size_t)f->nv, nf = (size_t)f->nf;
  for (size_t c = 0; c < nf; c++) {
    if (types->v[c] != 5) {
      st = corrupt(&r, "cell %zu is not a triangle (type %g)", c, types->v[c]);
      goto out;
    }
    if (offs->v[c] != 3.0 * (double)(c + 1)) {
      st = corrupt(&r, "cell %zu: bad offset", c);
      goto out;
    }
  }
  for (size_t i = 0; i < 3 * nf; i++)
    if (!(conn->v[i] >= 0 && conn->v[i] < (double)nv)) {
      st = corrupt(&r, "cell %zu refers to point %g of %zu", i / 3, conn->v[i], nv);
      goto out;
    }
  f->x = malloc(sizeof(double) * 3 * nv);
  f->faces = malloc(sizeof(int) * 3 * nf);
  f->array = calloc((size_t)(ndata ? ndata : 1), sizeof *f->array);
  if (!f->x || !f->faces || !f->array) {
    st = tt_msg(msg, msglen, TT_ENOMEM, "%s: out of memory", path);
    goto out;
  }
  memcpy(f->x, pts->v, sizeof(double) * 3 * nv);
  for (size_t i = 0; i < 3 * nf; i++) f->faces[i] = (int)conn->v[i];
  for (int pass = 0; pass < 2; pass++)
    for (int i = 0; i < narr; i++) {
      rarr *x = &arrs[i];
      if (x->sect != (pass ? S_CELLDATA : S_POINTDATA)) continue;
      tt_vtu_array *y = &f->array[f->narray++];
      memcpy(y->name, x->name, sizeof y->name);
      y->ncomp = x->ncomp;
      y->cell = pass;
      y->v = x->v;
      x->v = NULL;
    }
out:
  for (int i = 0; i < narr; i++) free(arrs[i].v);
  free(arrs);
  free(data);
  if (st != TT_OK) {
    tt_vtu_free(f);
    return st;
  }
  *out = f;
  return TT_OK;
}
