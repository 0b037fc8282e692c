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
  double fs = H * 0.028 < 10 ? 10 : H * 0.028;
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
  for (int i = 0; i < 3 * nv; i++)
    if (!isfinite(x[i]))
      return tt_msg(msg, msglen, TT_EINVAL, "%s: vertex %d is not finite", path, i / 3);
  for (int i = 0; i < 3 * nf; i++)
    if (faces[i] < 0 || faces[i] >= nv)
      return tt_msg(msg, msglen, TT_EINVAL, "%s: face %d refers to vertex %d of %d", path, i / 3,
                    faces[i], nv);

  int W = o->width, H = o->height;
  double d[3], r[3], u[3];
  camera(o->view, d, r, u);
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

  /* screen placement: the object fills o->fill of the room it has */
  double sxmin = INFINITY, sxmax = -INFINITY, symin = INFINITY, symax = -INFINITY;
  for (int v = 0; v < nv; v++) {
    double sx = dot(x + 3 * v, r), sy = dot(x + 3 * v, u);
    if (sx < sxmin) sxmin = sx;
    if (sx > sxmax) sxmax = sx;
    if (sy < symin) symin = sy;
    if (sy > symax) symax = sy;
  }
  double room = scalar ? 0.8 * W : W;
  double bw = sxmax - sxmin, bh = symax - symin;
  if (bw < 1e-12) bw = 1e-12;
  if (bh < 1e-12) bh = 1e-12;
  double scale = o->fill * (room / bw < H / bh ? room / bw : H / bh);
  double cx = 0.5 * (sxmin + sxmax), cy = 0.5 * (symin + symax);
  double ox = 0.5 * room, oy = 0.5 * H;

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
      double sx = dot(p[k], r), sy = dot(p[k], u);
      double px = ox + (sx - cx) * scale, py = oy - (sy - cy) * scale;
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
  if (scalar) colour_bar(cr, W, H, lo, hi, o->label);
  cairo_destroy(cr);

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
  int st = TT_OK;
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
