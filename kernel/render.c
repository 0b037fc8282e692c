/*
** render.c: the cairo renderer (see render.h). Orthographic camera from a
** fixed basis per view, per-face colour (activity by majority of the
** three corners, scalar by the mean of the three), Lambert shading with a
** floor of ambient light, painter's order by centroid depth. Each
** triangle is filled and stroked with its own colour at half a pixel, so
** antialiasing leaves no background seams between neighbours.
*/
#define _POSIX_C_SOURCE 200809L
#include "render.h"
#include "fileio.h"
#include "status.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#ifdef TT_HAVE_CAIRO
#include <cairo.h>
#endif
#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif


void tt_render_defaults(tt_render_opts *o) {
  o->width = 800;
  o->height = 800;
  o->view = TT_VIEW_ISO;
  o->fill = 0.8;
  o->vmin = NAN;
  o->vmax = NAN;
  o->label = NULL;
  o->edges = 0;
  o->span = NAN;
  o->center[0] = o->center[1] = o->center[2] = NAN;
  o->zoom = 1.0;
  o->caption = NULL;
  o->marks = NULL;
  o->nmarks = 0;
  o->dirs = NULL;
  o->dir_spacing = 16;
  o->legend = 0;
}

static const char *const view_names[TT_NVIEW] = {"front", "side", "top", "iso"};

int tt_render_view(const char *name) {
  for (int v = 0; v < TT_NVIEW; v++)
    if (name && strcmp(name, view_names[v]) == 0) return v;
  return -1;
}

int tt_render_available(void) {
#ifdef TT_HAVE_CAIRO
  return 1;
#else
  return 0;
#endif
}

static void cross(const double a[3], const double b[3], double c[3]) {
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}
static double dot(const double a[3], const double b[3]) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
static void normalize(double a[3]) {
  double l = sqrt(dot(a, a));
  if (l > 0) {
    a[0] /= l;
    a[1] /= l;
    a[2] /= l;
  }
}

/* view direction d (into the scene), screen right r and up u */
static void camera(int view, double d[3], double r[3], double u[3]) {
  double up[3] = {0, 0, 1};
  switch (view) {
    case TT_VIEW_FRONT:
      d[0] = 0;
      d[1] = 1;
      d[2] = 0;
      break;
    case TT_VIEW_SIDE:
      d[0] = -1;
      d[1] = 0;
      d[2] = 0;
      break;
    case TT_VIEW_TOP:
      d[0] = 0;
      d[1] = 0;
      d[2] = -1;
      up[1] = 1;
      up[2] = 0;
      break;
    default: {
      double az = -M_PI / 4, el = M_PI / 6;
      d[0] = -cos(el) * cos(az);
      d[1] = -cos(el) * sin(az);
      d[2] = -sin(el);
    }
  }
  cross(d, up, r);
  normalize(r);
  cross(r, d, u);
  normalize(u);
}

/* where the picture puts the world: pixel = (ox + (p.r - cx) scale,
** oy - (p.u - cy) scale) */
typedef struct place {
  double d[3], r[3], u[3];
  double scale, cx, cy, ox, oy;
} place;

/* the room the surface has: the width less the colour bar's share */
static double room_of(const tt_render_opts *o, int bar) { return bar ? 0.8 * o->width : o->width; }

/* the object's box in the view plane: its centre on screen (a, b) and
** in the world (c), and its size */
typedef struct vbox {
  double a, b, c[3], w, h;
} vbox;

static void box(int nv, const double *x, const place *p, vbox *q) {
  double sxmin = INFINITY, sxmax = -INFINITY, symin = INFINITY, symax = -INFINITY;
  double dmin = INFINITY, dmax = -INFINITY;
  for (int v = 0; v < nv; v++) {
    double sx = dot(x + 3 * v, p->r), sy = dot(x + 3 * v, p->u), sd = dot(x + 3 * v, p->d);
    if (sx < sxmin) sxmin = sx;
    if (sx > sxmax) sxmax = sx;
    if (sy < symin) symin = sy;
    if (sy > symax) symax = sy;
    if (sd < dmin) dmin = sd;
    if (sd > dmax) dmax = sd;
  }
  q->a = 0.5 * (sxmin + sxmax);
  q->b = 0.5 * (symin + symax);
  double e = 0.5 * (dmin + dmax);
  for (int k = 0; k < 3; k++) q->c[k] = q->a * p->r[k] + q->b * p->u[k] + e * p->d[k];
  q->w = sxmax - sxmin > 1e-12 ? sxmax - sxmin : 1e-12;
  q->h = symax - symin > 1e-12 ? symax - symin : 1e-12;
}

/* pixels per a0 that fit the box in the room with o->fill */
static double fit_scale(const tt_render_opts *o, int bar, const vbox *q) {
  double room = room_of(o, bar), H = o->height;
  return o->fill * (room / q->w < H / q->h ? room / q->w : H / q->h);
}

static void place_of(int nv, const double *x, const tt_render_opts *o, int bar, place *p) {
  camera(o->view, p->d, p->r, p->u);
  vbox q;
  box(nv, x, p, &q);
  double room = room_of(o, bar);
  p->scale = o->zoom * (o->span > 0 ? (room < o->height ? room : o->height) / o->span
                                    : fit_scale(o, bar, &q));
  if (isfinite(o->center[0]) && isfinite(o->center[1]) && isfinite(o->center[2])) {
    p->cx = dot(o->center, p->r);
    p->cy = dot(o->center, p->u);
  } else {
    p->cx = q.a;
    p->cy = q.b;
  }
  p->ox = 0.5 * room;
  p->oy = 0.5 * o->height;
}

static void project(const place *p, const double *q, double *px, double *py) {
  *px = p->ox + (dot(q, p->r) - p->cx) * p->scale;
  *py = p->oy - (dot(q, p->u) - p->cy) * p->scale;
}

int tt_render_fit(int nv, const double *x, const tt_render_opts *o, double center[3],
                  double *span) {
  if (nv < 1 || !x || !o || !center || !span || o->view < 0 || o->view >= TT_NVIEW ||
      !(o->fill >= 0.1 && o->fill <= 1.0) || o->width < 16 || o->height < 16)
    return TT_EINVAL;
  place p;
  camera(o->view, p.d, p.r, p.u);
  vbox q;
  box(nv, x, &p, &q);
  memcpy(center, q.c, sizeof q.c);
  double room = room_of(o, 0);
  *span = (room < o->height ? room : o->height) / fit_scale(o, 0, &q);
  return TT_OK;
}

#ifdef TT_HAVE_CAIRO

/* viridis (matplotlib), 9 samples at equal steps, interpolated linearly */
static void viridis(double t, double c[3]) {
  static const unsigned char v[9][3] = {{68, 1, 84},    {71, 44, 122},  {59, 81, 139},
                                        {44, 113, 142}, {33, 144, 141}, {39, 173, 129},
                                        {92, 200, 99},  {170, 220, 50}, {253, 231, 37}};
  if (!(t >= 0)) t = 0;
  if (t > 1) t = 1;
  double u = t * 8;
  int i = (int)u;
  if (i > 7) i = 7;
  double f = u - i;
  for (int k = 0; k < 3; k++) c[k] = ((1 - f) * v[i][k] + f * v[i + 1][k]) / 255.0;
}

static const double ACTIVE[3] = {0.98, 0.82, 0.10};   /* yellow */
static const double INACTIVE[3] = {0.16, 0.36, 0.82}; /* blue */
static const double PLAIN[3] = {0.62, 0.68, 0.78};

typedef struct fkey {
  double depth;
  int f;
} fkey;

static int far_first(const void *pa, const void *pb) {
  const fkey *a = pa, *b = pb;
  if (a->depth != b->depth) return a->depth > b->depth ? -1 : 1;
  return (a->f > b->f) - (a->f < b->f);
}

static void text_at(cairo_t *cr, double x, double y, const char *s, int align_right) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, s, &e);
  cairo_move_to(cr, align_right ? x - e.width - e.x_bearing : x, y);
  cairo_show_text(cr, s);
}

/* the font size for H pixels of height */
static double font_size(int H) { return H * 0.028 < 10 ? 10 : H * 0.028; }

static void colour_bar(cairo_t *cr, int W, int H, double lo, double hi, const char *label) {
  double x0 = 0.83 * W, bw = 0.035 * W, y0 = 0.2 * H, y1 = 0.8 * H;
  int rows = (int)(y1 - y0);
  for (int i = 0; i < rows; i++) {
    double c[3];
    viridis(1.0 - (i + 0.5) / rows, c);
    cairo_set_source_rgb(cr, c[0], c[1], c[2]);
    cairo_rectangle(cr, x0, y0 + i, bw, 1.0);
    cairo_fill(cr);
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, x0, y0, bw, y1 - y0);
  cairo_stroke(cr);
  double fs = font_size(H);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, fs);
  char s[64];
  snprintf(s, sizeof s, "%.3g", hi);
  text_at(cr, x0 + bw + 0.25 * fs, y0 + 0.35 * fs, s, 0);
  snprintf(s, sizeof s, "%.3g", lo);
  text_at(cr, x0 + bw + 0.25 * fs, y1 + 0.35 * fs, s, 0);
  if (label && *label) {
    cairo_text_extents_t e;
    cairo_text_extents(cr, label, &e);
    double tx = x0 + 0.5 * bw - 0.5 * e.width - e.x_bearing;
    if (tx + e.width > W - 2) tx = W - 2 - e.width;
    cairo_move_to(cr, tx, y0 - 0.8 * fs);
    cairo_show_text(cr, label);
  }
}

/* lines of text at the top left */
static void caption(cairo_t *cr, int H, const char *text) {
  double fs = font_size(H), y = 1.4 * fs;
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, fs);
  char line[256];
  for (const char *p = text; *p;) {
    const char *e = strchr(p, '\n');
    size_t n = e ? (size_t)(e - p) : strlen(p);
    if (n >= sizeof line) n = sizeof line - 1;
    memcpy(line, p, n);
    line[n] = 0;
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, 0.6 * fs, y);
    cairo_show_text(cr, line);
    y += 1.3 * fs;
    p += n;
    if (*p == '\n') p++;
  }
}

/* the key of the activity colours, at the bottom left */
static void legend(cairo_t *cr, int W, int H) {
  (void)W;
  double fs = font_size(H), y = H - 2.6 * fs;
  const char *name[2] = {"active", "inactive"};
  const double *col[2] = {ACTIVE, INACTIVE};
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, fs);
  for (int i = 0; i < 2; i++, y += 1.3 * fs) {
    cairo_set_source_rgb(cr, col[i][0], col[i][1], col[i][2]);
    cairo_rectangle(cr, 0.6 * fs, y - 0.8 * fs, 0.9 * fs, 0.9 * fs);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 1.0);
    cairo_stroke(cr);
    cairo_move_to(cr, 1.9 * fs, y);
    cairo_show_text(cr, name[i]);
  }
}

/* the glyph of one defect: +1 red disc, +1/2 magenta triangle, -1/2 cyan
** inverted triangle, -1 black square, other charges a grey ring; each
** with a white rim so that it shows on any colour */
static void marker(cairo_t *cr, const tt_render_mark *m, int nv, const double *x, const double *vn,
                   const place *p, int H) {
  int near = 0;
  double best = INFINITY;
  for (int v = 0; v < nv; v++) {
    const double *q = x + 3 * v;
    double e[3] = {q[0] - m->x[0], q[1] - m->x[1], q[2] - m->x[2]};
    if (dot(e, e) < best) best = dot(e, e), near = v;
  }
  if (dot(vn + 3 * near, p->d) > 0) return; /* on the far side */
  double px, py, R = H * 0.016 < 6 ? 6 : H * 0.016;
  project(p, m->x, &px, &py);
  double rgb[3] = {0.55, 0.55, 0.55};
  switch (m->charge2) {
    case 2:
      rgb[0] = 0.86, rgb[1] = 0.08, rgb[2] = 0.08;
      cairo_arc(cr, px, py, R, 0, 2 * M_PI);
      break;
    case 1:
      rgb[0] = 0.85, rgb[1] = 0.10, rgb[2] = 0.85;
      cairo_move_to(cr, px, py - 1.2 * R);
      cairo_line_to(cr, px + 1.1 * R, py + 0.75 * R);
      cairo_line_to(cr, px - 1.1 * R, py + 0.75 * R);
      cairo_close_path(cr);
      break;
    case -1:
      rgb[0] = 0.05, rgb[1] = 0.85, rgb[2] = 0.90;
      cairo_move_to(cr, px, py + 1.2 * R);
      cairo_line_to(cr, px + 1.1 * R, py - 0.75 * R);
      cairo_line_to(cr, px - 1.1 * R, py - 0.75 * R);
      cairo_close_path(cr);
      break;
    case -2:
      rgb[0] = rgb[1] = rgb[2] = 0.0;
      cairo_rectangle(cr, px - 0.85 * R, py - 0.85 * R, 1.7 * R, 1.7 * R);
      break;
    default: cairo_arc(cr, px, py, 0.8 * R, 0, 2 * M_PI);
  }
  cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_set_line_width(cr, R > 8 ? 2.0 : 1.5);
  cairo_stroke(cr);
}

/* area-weighted vertex normals (3 nv, caller frees), or NULL */
static double *vertex_normals(int nv, const double *x, int nf, const int *faces) {
  double *vn = calloc(3 * (size_t)nv, sizeof *vn);
  if (!vn) return NULL;
  for (int f = 0; f < nf; f++) {
    const int *t = faces + 3 * f;
    const double *a = x + 3 * t[0], *b = x + 3 * t[1], *c = x + 3 * t[2];
    double e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]},
           e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]}, n[3];
    cross(e1, e2, n);
    for (int k = 0; k < 3; k++)
      for (int j = 0; j < 3; j++) vn[3 * t[k] + j] += n[j];
  }
  return vn;
}

/* director lines at the vertices that face the viewer, at most one per
** cell of dir_spacing pixels (the one nearest the viewer), each
** 0.8 dir_spacing long in the tangent plane, seen in projection */
static int directors(cairo_t *cr, int nv, const double *x, const double *vn,
                     const tt_render_opts *o, const place *p) {
  double g = o->dir_spacing;
  int gw = (int)(o->width / g) + 1, gh = (int)(o->height / g) + 1;
  int *cell = malloc(sizeof(int) * (size_t)gw * (size_t)gh);
  if (!cell) return TT_ENOMEM;
  for (int i = 0; i < gw * gh; i++) cell[i] = -1;
  for (int v = 0; v < nv; v++) {
    if (dot(vn + 3 * v, p->d) >= 0) continue;
    double px, py;
    project(p, x + 3 * v, &px, &py);
    if (!(px >= 0 && px < o->width && py >= 0 && py < o->height)) continue;
    int k = (int)(py / g) * gw + (int)(px / g);
    if (cell[k] < 0 || dot(x + 3 * v, p->d) < dot(x + 3 * cell[k], p->d)) cell[k] = v;
  }
  double half = 0.4 * g / p->scale;
  cairo_set_source_rgb(cr, 0.05, 0.05, 0.05);
  cairo_set_line_width(cr, g > 12 ? 1.6 : 1.2);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  for (int k = 0; k < gw * gh; k++) {
    int v = cell[k];
    if (v < 0) continue;
    const double *q = x + 3 * v, *n = o->dirs + 3 * v;
    double a[3] = {q[0] - half * n[0], q[1] - half * n[1], q[2] - half * n[2]};
    double b[3] = {q[0] + half * n[0], q[1] + half * n[1], q[2] + half * n[2]};
    double ax, ay, bx, by;
    project(p, a, &ax, &ay);
    project(p, b, &bx, &by);
    cairo_move_to(cr, ax, ay);
    cairo_line_to(cr, bx, by);
  }
  cairo_stroke(cr);
  free(cell);
  return TT_OK;
}

int tt_render_png(int nv, const double *x, int nf, const int *faces, const double *scalar,
                  const unsigned char *active, const tt_render_opts *o, const char *path, char *msg,
                  size_t msglen) {
  if (msg && msglen) msg[0] = 0;
  tt_render_opts def;
  if (!o) {
    tt_render_defaults(&def);
    o = &def;
  }
  if (!path) return tt_msg(msg, msglen, TT_EINVAL, "render: no path");
  if (nv < 1 || nf < 1 || !x || !faces)
    return tt_msg(msg, msglen, TT_EINVAL, "%s: nothing to draw (%d vertices, %d faces)", path, nv,
                  nf);
  if (o->width < 16 || o->width > 8192 || o->height < 16 || o->height > 8192)
    return tt_msg(msg, msglen, TT_EINVAL, "%s: image size %d x %d outside [16, 8192]", path,
                  o->width, o->height);
  if (o->view < 0 || o->view >= TT_NVIEW)
    return tt_msg(msg, msglen, TT_EINVAL, "%s: bad view %d", path, o->view);
  if (!(o->fill >= 0.1 && o->fill <= 1.0))
    return tt_msg(msg, msglen, TT_EINVAL, "%s: fill %g outside [0.1, 1]", path, o->fill);
  if (!(o->zoom >= 0.05 && o->zoom <= 100))
    return tt_msg(msg, msglen, TT_EINVAL, "%s: zoom %g outside [0.05, 100]", path, o->zoom);
  if (!(o->span > 0) && !isnan(o->span))
    return tt_msg(msg, msglen, TT_EINVAL, "%s: span %g must be > 0 (or NaN: fit)", path, o->span);
  if (o->nmarks < 0 || (o->nmarks > 0 && !o->marks))
    return tt_msg(msg, msglen, TT_EINVAL, "%s: %d markers without an array", path, o->nmarks);
  if (o->dirs && !(o->dir_spacing >= 2))
    return tt_msg(msg, msglen, TT_EINVAL, "%s: dir_spacing %g below 2 pixels", path,
                  o->dir_spacing);
  for (int i = 0; i < 3 * nv; i++)
    if (!isfinite(x[i]))
      return tt_msg(msg, msglen, TT_EINVAL, "%s: vertex %d is not finite", path, i / 3);
  for (int i = 0; i < 3 * nf; i++)
    if (faces[i] < 0 || faces[i] >= nv)
      return tt_msg(msg, msglen, TT_EINVAL, "%s: face %d refers to vertex %d of %d", path, i / 3,
                    faces[i], nv);

  int W = o->width, H = o->height;
  place cam;
  place_of(nv, x, o, scalar != NULL, &cam);
  const double *d = cam.d, *r = cam.r, *u = cam.u;
  double light[3];
  for (int k = 0; k < 3; k++) light[k] = -d[k] + 0.55 * u[k] - 0.45 * r[k];
  normalize(light);

  /* scalar range */
  double lo = o->vmin, hi = o->vmax;
  if (scalar && !(lo < hi)) { /* the data's range for the end(s) not given */
    double dlo = INFINITY, dhi = -INFINITY;
    for (int v = 0; v < nv; v++)
      if (isfinite(scalar[v])) {
        if (scalar[v] < dlo) dlo = scalar[v];
        if (scalar[v] > dhi) dhi = scalar[v];
      }
    if (!(dlo <= dhi)) {
      dlo = 0;
      dhi = 1;
    }
    int has_lo = isfinite(lo), has_hi = isfinite(hi);
    if (!has_lo) lo = dlo;
    if (!has_hi) hi = dhi;
    if (!(lo < hi)) { /* one end given beyond the data's other end, or no spread */
      double w = dhi > dlo ? dhi - dlo : 1;
      if (has_lo && !has_hi) hi = lo + w;
      else if (has_hi && !has_lo) lo = hi - w;
      else if (!has_lo && !has_hi) {
        lo = dlo - 0.5;
        hi = dlo + 0.5;
      } else {
        lo = dlo;
        hi = dhi > dlo ? dhi : dlo + 1;
      }
    }
  }

  fkey *key = malloc(sizeof *key * (size_t)nf);
  if (!key) return tt_msg(msg, msglen, TT_ENOMEM, "%s: out of memory", path);
  int nk = 0;
  for (int f = 0; f < nf; f++) {
    const double *a = x + 3 * faces[3 * f], *b = x + 3 * faces[3 * f + 1],
                 *c = x + 3 * faces[3 * f + 2];
    double e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]},
           e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    double n[3];
    cross(e1, e2, n);
    if (dot(n, d) >= 0) continue; /* turned away: hidden on a closed surface */
    double g[3] = {(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3};
    key[nk].depth = dot(g, d);
    key[nk].f = f;
    nk++;
  }
  qsort(key, (size_t)nk, sizeof *key, far_first);

  cairo_surface_t *sf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, W, H);
  if (cairo_surface_status(sf) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(sf);
    free(key);
    return tt_msg(msg, msglen, TT_ENOMEM, "%s: cannot create a %d x %d image", path, W, H);
  }
  cairo_t *cr = cairo_create(sf);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (int i = 0; i < nk; i++) {
    int f = key[i].f;
    const int *t = faces + 3 * f;
    const double *p[3] = {x + 3 * t[0], x + 3 * t[1], x + 3 * t[2]};
    double e1[3] = {p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]};
    double e2[3] = {p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]};
    double n[3];
    cross(e1, e2, n);
    normalize(n);
    double lam = dot(n, light);
    /* a scalar map keeps more ambient light, so its colours still match
    ** the bar */
    double amb = scalar ? 0.5 : 0.28;
    double shade = amb + (1 - amb) * (lam > 0 ? lam : 0);
    double base[3];
    if (scalar) {
      double m = (scalar[t[0]] + scalar[t[1]] + scalar[t[2]]) / 3;
      if (isfinite(m)) viridis(hi > lo ? (m - lo) / (hi - lo) : 0.5, base);
      else base[0] = base[1] = base[2] = 0.6;
    } else if (active) {
      int k = (active[t[0]] != 0) + (active[t[1]] != 0) + (active[t[2]] != 0);
      memcpy(base, k >= 2 ? ACTIVE : INACTIVE, sizeof base);
    } else {
      memcpy(base, PLAIN, sizeof base);
    }
    for (int k = 0; k < 3; k++) {
      double px, py;
      project(&cam, p[k], &px, &py);
      if (k == 0) cairo_move_to(cr, px, py);
      else cairo_line_to(cr, px, py);
    }
    cairo_close_path(cr);
    cairo_set_source_rgb(cr, base[0] * shade, base[1] * shade, base[2] * shade);
    cairo_fill_preserve(cr);
    if (o->edges) {
      cairo_set_source_rgb(cr, base[0] * shade * 0.55, base[1] * shade * 0.55,
                           base[2] * shade * 0.55);
      cairo_set_line_width(cr, 0.6);
    } else {
      cairo_set_line_width(cr, 0.5);
    }
    cairo_stroke(cr);
  }
  free(key);
  int st = TT_OK;
  double *vn = NULL;
  if (o->dirs || o->nmarks) {
    vn = vertex_normals(nv, x, nf, faces);
    if (!vn) st = TT_ENOMEM;
  }
  if (vn && o->dirs) st = directors(cr, nv, x, vn, o, &cam);
  for (int i = 0; vn && i < o->nmarks; i++) marker(cr, o->marks + i, nv, x, vn, &cam, H);
  free(vn);
  if (scalar) colour_bar(cr, W, H, lo, hi, o->label);
  else if (active && o->legend) legend(cr, W, H);
  if (o->caption) caption(cr, H, o->caption);
  cairo_destroy(cr);
  if (st != TT_OK) {
    cairo_surface_destroy(sf);
    return tt_msg(msg, msglen, st, "%s: out of memory", path);
  }

  size_t pl = strlen(path);
  char *tmp = malloc(pl + 5);
  if (!tmp) {
    cairo_surface_destroy(sf);
    return tt_msg(msg, msglen, TT_ENOMEM, "%s: out of memory", path);
  }
  memcpy(tmp, path, pl);
  memcpy(tmp + pl, ".tmp", 5);
  cairo_status_t cs = cairo_surface_write_to_png(sf, tmp);
  cairo_surface_destroy(sf);
  if (cs != CAIRO_STATUS_SUCCESS) {
    remove(tmp);
    st = tt_msg(msg, msglen, TT_EIO, "%s: cannot write the PNG: %s", path,
                cairo_status_to_string(cs));
  } else if (rename(tmp, path) != 0) {
    st = tt_msg(msg, msglen, TT_EIO, "%s: cannot rename the temporary file into place: %s", path,
                strerror(errno));
    remove(tmp);
  }
  free(tmp);
  return st;
}

#else

int tt_render_png(int nv, const double *x, int nf, const int *faces, const double *scalar,
                  const unsigned char *active, const tt_render_opts *o, const char *path, char *msg,
                  size_t msglen) {
  (void)nv;
  (void)x;
  (void)nf;
  (void)faces;
  (void)scalar;
  (void)active;
  (void)o;
  return tt_msg(msg, msglen, TT_EINVAL, "%s: the kernel was built without cairo",
                path ? path : "render");
}

#endif
