/*
** lio.c: what a run leaves behind, bound for Lua: VTU frames and the PVD
** collection (kernel/vtu.h), checkpoints with the host's blob
** (kernel/checkpoint.h), PNG pictures (kernel/render.h), plus the wall
** clock and the terminal test the progress line needs and the free disk
** space the run's estimate compares with. Files are
** expected runtime failures: these return nil and the kernel's message;
** bad arguments raise. Scratch arrays live in GC-owned userdata, so a
** raise leaks nothing.
*/
#define _POSIX_C_SOURCE 200809L

#include "lio.h"

#include "lopt.h"
#include "lsim.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/statvfs.h>
#include <time.h>
#include <unistd.h>

#define MSG 512

/* n bytes of scratch owned by Lua's collector (pushed) */
static void *scratch(lua_State *L, size_t n) { return lua_newuserdatauv(L, n ? n : 1, 0); }

/* push nil, msg; return 2 */
static int fail(lua_State *L, const char *msg) {
  lua_pushnil(L);
  lua_pushstring(L, msg);
  return 2;
}

/* ====================================================================== */
/* frames                                                                  */

/*
** sim:write_vtu(path, {ascii = false}) -> true, or nil and a message.
** One frame (kernel/vtu.h): positions, triangles, the point arrays
** activity, activity_zone, zone, pinned, kappa, cperp, H, K, c1, c2, director, normal,
** the cell array charge (each face's charge of the director field,
** kernel/analysis.h; 0 without directors). Appended binary
** (zlib-compressed when the kernel has zlib) unless ascii. Written
** atomically.
*/
static int sim_write_vtu(lua_State *L) {
  static const char *const keys[] = {"ascii", NULL};
  ltt_sim *u = ltt_sim_check(L, 1);
  const char *path = luaL_checkstring(L, 2);
  int ascii = 0;
  if (!lua_isnoneornil(L, 3)) {
    ltt_opt_keys(L, 3, keys);
    ascii = ltt_opt_boolean(L, 3, "ascii", 0);
  }
  signed char *q = NULL;
  if (tt_sim_directors(u->s)) {
    q = scratch(L, (size_t)tt_sim_nf(u->s));
    if (tt_face_charges(u->s, q, NULL) != TT_OK) q = NULL; /* degenerate: zeros written */
  }
  char msg[MSG];
  int st = tt_vtu_write(u->s, q, path, ascii, msg, sizeof msg);
  if (st != TT_OK) return fail(L, msg);
  lua_pushboolean(L, 1);
  return 1;
}

/*
** tentacle.write_pvd(path, files, times [, parts]) -> true, or nil and a
** message. The ParaView collection listing files[i] (paths relative to
** the .pvd) at timestep times[i], in part parts[i] (default 0: one
** block); the lists must be of the same length.
*/
static int l_write_pvd(lua_State *L) {
  const char *path = luaL_checkstring(L, 1);
  luaL_checktype(L, 2, LUA_TTABLE);
  luaL_checktype(L, 3, LUA_TTABLE);
  int has_parts = !lua_isnoneornil(L, 4);
  if (has_parts) luaL_checktype(L, 4, LUA_TTABLE);
  lua_Integer n = (lua_Integer)lua_rawlen(L, 2);
  luaL_argcheck(L, (lua_Integer)lua_rawlen(L, 3) == n, 3, "as many times as files expected");
  luaL_argcheck(L, !has_parts || (lua_Integer)lua_rawlen(L, 4) == n, 4,
                "as many parts as files expected");
  luaL_argcheck(L, n <= 10000000, 2, "too many frames");
  const char **files = scratch(L, sizeof *files * (size_t)n);
  double *times = scratch(L, sizeof *times * (size_t)n);
  int *parts = has_parts ? scratch(L, sizeof *parts * (size_t)n) : NULL;
  for (lua_Integer i = 0; i < n; i++) {
    if (lua_rawgeti(L, 2, i + 1) != LUA_TSTRING)
      return luaL_argerror(L, 2, lua_pushfstring(L, "file %I is not a string", i + 1));
    files[i] = lua_tostring(L, -1); /* anchored by the table */
    lua_pop(L, 1);
    if (lua_rawgeti(L, 3, i + 1) != LUA_TNUMBER)
      return luaL_argerror(L, 3, lua_pushfstring(L, "time %I is not a number", i + 1));
    times[i] = lua_tonumber(L, -1);
    lua_pop(L, 1);
    if (parts) {
      int isint;
      lua_rawgeti(L, 4, i + 1);
      lua_Integer k = lua_tointegerx(L, -1, &isint);
      if (!isint || k < 0 || k > 1000)
        return luaL_argerror(L, 4,
                             lua_pushfstring(L, "part %I is not an integer in [0, 1000]", i + 1));
      parts[i] = (int)k;
      lua_pop(L, 1);
    }
  }
  char msg[MSG];
  if (tt_vtu_write_pvd(path, files, times, parts, (int)n, msg, sizeof msg) != TT_OK)
    return fail(L, msg);
  lua_pushboolean(L, 1);
  return 1;
}

/* ====================================================================== */
/* checkpoints                                                             */

/*
** sim:checkpoint(path, blob = "") -> true, or nil and a message. The
** whole state (kernel/checkpoint.h) and the host's blob, atomically.
** Inside a stage the move weights saved are those outside it (the stage
** applies its own again when it is continued).
*/
static int sim_checkpoint(lua_State *L) {
  ltt_sim *u = ltt_sim_check(L, 1);
  const char *path = luaL_checkstring(L, 2);
  size_t n = 0;
  const char *blob = luaL_optlstring(L, 3, "", &n);
  double w[TT_NMOVE];
  if (u->running) {
    tt_sim_get_weights(u->s, w);
    tt_sim_set_weights(u->s, u->wout);
  }
  char msg[MSG];
  int st = tt_checkpoint_save(u->s, blob, n, path, msg, sizeof msg);
  if (u->running) tt_sim_set_weights(u->s, w);
  if (st != TT_OK) return fail(L, msg);
  lua_pushboolean(L, 1);
  return 1;
}

/*
** sim:restore(path) -> blob, or nil and a message. Replaces the whole
** state of the sim (mesh, parameters, directors, generator, counters,
** activity) with the checkpoint's; the build record (sim:info()) stays.
** The checkpoint must hold as many vertices as the sim (selections stay
** valid). A truncated or corrupted file gives the kernel's message and
** changes nothing.
*/
static int sim_restore(lua_State *L) {
  ltt_sim *u = ltt_sim_check(L, 1);
  const char *path = luaL_checkstring(L, 2);
  if (u->running) return luaL_error(L, "restore: cannot restore a sim while it runs a stage");
  ltt_sim_unlocked(L, u, "restore");
  tt_sim *s;
  void *extra;
  size_t nextra;
  char msg[MSG];
  if (tt_checkpoint_load(path, &s, &extra, &nextra, msg, sizeof msg) != TT_OK) return fail(L, msg);
  if (tt_sim_nv(s) != tt_sim_nv(u->s)) {
    lua_pushnil(L);
    lua_pushfstring(L, "%s: the checkpoint holds %d vertices, this sim %d", path, tt_sim_nv(s),
                    tt_sim_nv(u->s));
    tt_sim_free(s);
    free(extra);
    return 2;
  }
  int st = tt_sim_set_threads(s, tt_sim_threads(u->s)); /* a setting of the host's run */
  if (st != TT_OK) {
    tt_sim_free(s);
    free(extra);
    lua_pushnil(L);
    lua_pushfstring(L, "%s: cannot start the second thread: %s", path, tt_strerror(st));
    return 2;
  }
  tt_sim_free(u->s);
  u->s = s;
  lua_pushlstring(L, extra ? extra : "", extra ? nextra : 0); /* (leaks extra on ENOMEM) */
  free(extra);
  return 1;
}

/* ====================================================================== */
/* pictures                                                                */

static const char *const color_names[] = {"activity", "H",     "K",      "c1", "c2",
                                          "kappa",    "cperp", "charge", NULL};
enum { C_ACTIVITY, C_H, C_K, C_C1, C_C2, C_KAPPA, C_CPERP, C_CHARGE };

/* what a picture shows besides the colours */
typedef struct render_req {
  int color;     /* C_* */
  int defects;   /* markers at the charge clusters (-1: not given) */
  int directors; /* director lines */
  double link;   /* the clusters' linking distance, a0 */
} render_req;

/* the colour bar's title for each colouring, with its units */
static const char *const color_labels[] = {
    NULL,        "H (1/a0)",   "K (1/a0^2)",    "c1 (1/a0)",
    "c2 (1/a0)", "kappa (kT)", "c_perp (1/a0)", "charge per vertex (units of +1)"};

/* the options table at arg into o and *q; a caption string stays on
** the stack (o->caption points into it) */
static void render_opts(lua_State *L, int arg, tt_render_opts *o, render_req *q) {
  static const char *const keys[] = {
      "color", "view",   "width",   "height",  "fill",      "edges", "min",     "max",    "zoom",
      "span",  "center", "caption", "defects", "directors", "link",  "spacing", "legend", NULL};
  tt_render_defaults(o);
  q->color = C_ACTIVITY;
  q->defects = q->directors = 0;
  q->link = TT_DEFECT_LINK;
  if (lua_isnoneornil(L, arg)) return;
  ltt_opt_keys(L, arg, keys);
  lua_getfield(L, arg, "color");
  if (!lua_isnil(L, -1)) {
    const char *c = lua_tostring(L, -1);
    int k = -1;
    for (int i = 0; c && color_names[i]; i++)
      if (!strcmp(c, color_names[i])) k = i;
    if (k < 0)
      luaL_argerror(L, arg,
                    lua_pushfstring(L,
                                    "invalid color '%s' (activity, H, K, c1, c2, "
                                    "kappa, cperp, charge)",
                                    c ? c : luaL_typename(L, -1)));
    q->color = k;
  }
  lua_pop(L, 1);
  lua_getfield(L, arg, "view");
  if (!lua_isnil(L, -1)) {
    const char *v = lua_tostring(L, -1);
    int k = v ? tt_render_view(v) : -1;
    if (k < 0)
      luaL_argerror(L, arg,
                    lua_pushfstring(L, "invalid view '%s' (front, side, top, iso)",
                                    v ? v : luaL_typename(L, -1)));
    o->view = k;
  }
  lua_pop(L, 1);
  o->width = (int)ltt_opt_integer(L, arg, "width", o->width, 16, 8192);
  o->height = (int)ltt_opt_integer(L, arg, "height", o->height, 16, 8192);
  o->fill = ltt_opt_number(L, arg, "fill", o->fill, 0.1, 1.0);
  o->edges = ltt_opt_boolean(L, arg, "edges", 0);
  o->vmin = ltt_opt_number(L, arg, "min", NAN, -HUGE_VAL, HUGE_VAL);
  o->vmax = ltt_opt_number(L, arg, "max", NAN, -HUGE_VAL, HUGE_VAL);
  if (o->vmin >= o->vmax)
    luaL_argerror(L, arg,
                  lua_pushfstring(L, "option 'min' (%s) must be below 'max' (%s)",
                                  ltt_push_num(L, o->vmin), ltt_push_num(L, o->vmax)));
  o->zoom = ltt_opt_number(L, arg, "zoom", 1.0, 0.05, 100);
  o->span = ltt_opt_pos(L, arg, "span", NAN, HUGE_VAL);
  lua_getfield(L, arg, "center");
  if (!lua_isnil(L, -1)) {
    if (!lua_istable(L, -1) || luaL_len(L, -1) != 3)
      luaL_argerror(L, arg, "option 'center': a table of three numbers {x, y, z} expected");
    for (int k = 0; k < 3; k++) {
      lua_rawgeti(L, -1, k + 1);
      int isnum;
      o->center[k] = lua_tonumberx(L, -1, &isnum);
      if (!isnum || !isfinite(o->center[k]))
        luaL_argerror(L, arg, "option 'center': a table of three finite numbers expected");
      lua_pop(L, 1);
    }
  }
  lua_pop(L, 1);
  lua_getfield(L, arg, "caption");
  if (!lua_isnil(L, -1)) {
    if (lua_type(L, -1) != LUA_TSTRING)
      luaL_argerror(L, arg, "option 'caption': a string expected");
    o->caption = lua_tostring(L, -1); /* left on the stack */
  } else {
    lua_pop(L, 1);
  }
  q->defects = ltt_opt_has(L, arg, "defects") ? ltt_opt_boolean(L, arg, "defects", 0) : -1;
  q->directors = ltt_opt_boolean(L, arg, "directors", 0);
  q->link = ltt_opt_pos(L, arg, "link", TT_DEFECT_LINK, HUGE_VAL);
  o->dir_spacing = ltt_opt_number(L, arg, "spacing", o->dir_spacing, 2, 1000);
  o->legend = ltt_opt_boolean(L, arg, "legend", 0);
}

/* markers from the charged ones of nd clusters d (scratch) into o: a
** neutral cluster (a +1/2, -1/2 pair) has none */
static void marks_of(lua_State *L, const tt_defect *d, int nd, tt_render_opts *o) {
  tt_render_mark *m = scratch(L, sizeof *m * (size_t)(nd ? nd : 1));
  int k = 0;
  for (int i = 0; i < nd; i++)
    if (d[i].charge2) {
      memcpy(m[k].x, d[i].x, sizeof m[k].x);
      m[k++].charge2 = d[i].charge2;
    }
  o->marks = m;
  o->nmarks = k;
}

/* the clusters of face charges q2 (half-units) on the arrays, as
** markers; 0 or a status */
static int frame_marks(lua_State *L, int nv, const double *x, int nf, const int *faces,
                       const signed char *q2, double link, tt_render_opts *o) {
  int nd;
  int st = tt_defects_faces(nv, x, nf, faces, q2, link, NULL, 0, &nd);
  if (st != TT_OK) return st;
  tt_defect *d = scratch(L, sizeof *d * (size_t)(nd ? nd : 1));
  st = tt_defects_faces(nv, x, nf, faces, q2, link, d, nd, &nd);
  if (st == TT_OK) marks_of(L, d, nd, o);
  return st;
}

/*
** sim:render(path, {color = 'activity', view = 'iso', width = 800,
** height = 800, fill = 0.8, edges = false, min =, max =, zoom = 1,
** span =, center = {x, y, z}, caption =, defects = false, directors =
** false, link = 2.5, spacing = 16, legend = false}) -> true, or nil and a
** message. A PNG of the surface (kernel/render.h): coloured by activity
** (yellow active, blue inactive; uniform without an activity) or by a
** per-vertex scalar (H, K, c1, c2, kappa, cperp; charge: a third of the
** charge of each face around the vertex, kernel/analysis.h, in units of
** +1, which shows the defects; needs directors) through viridis with a
** colour bar over [min, max] (default: the data's range), titled with
** its units. defects: a marker at each cluster of charged faces (link
** apart, tt_defects); directors: director lines; both need directors.
*/
static int sim_render(lua_State *L) {
  ltt_sim *u = ltt_sim_check(L, 1);
  const char *path = luaL_checkstring(L, 2);
  tt_render_opts o;
  render_req q;
  render_opts(L, 3, &o, &q);
  if (q.defects < 0) q.defects = 0; /* a sim: only when asked for */
  tt_sim *s = u->s;
  int nv = tt_sim_nv(s), nf = tt_sim_nf(s);
  int *faces = scratch(L, sizeof(int) * 3 * (size_t)nf);
  tt_sim_faces(s, faces);
  if ((q.color == C_CHARGE || q.defects || q.directors) && !tt_sim_directors(s))
    return luaL_argerror(L, 3,
                         q.color == C_CHARGE ? "option 'color': 'charge' needs directors"
                         : q.defects         ? "option 'defects' needs directors"
                                             : "option 'directors' needs directors");
  signed char *q2 = NULL;
  if (q.color == C_CHARGE || q.defects) {
    q2 = scratch(L, (size_t)nf);
    int st = tt_face_charges(s, q2, NULL);
    if (st != TT_OK) return luaL_error(L, "render: charges: %s", tt_strerror(st));
  }
  if (q.defects) {
    int nd, st = tt_defects(s, q2, q.link, NULL, 0, &nd);
    tt_defect *d = scratch(L, sizeof *d * (size_t)(nd ? nd : 1));
    if (st == TT_OK) st = tt_defects(s, q2, q.link, d, nd, &nd);
    if (st != TT_OK) return luaL_error(L, "render: defects: %s", tt_strerror(st));
    marks_of(L, d, nd, &o);
  }
  if (q.directors) o.dirs = tt_sim_directors(s);
  double *scalar = NULL;
  if (q.color == C_CHARGE) {
    scalar = scratch(L, sizeof(double) * (size_t)nv);
    for (int v = 0; v < nv; v++) scalar[v] = 0;
    for (int f = 0; f < nf; f++)
      for (int c = 0; c < 3; c++) scalar[faces[3 * f + c]] += q2[f] / 6.0;
  } else if (q.color != C_ACTIVITY) {
    scalar = scratch(L, sizeof(double) * (size_t)nv);
    for (int v = 0; v < nv; v++) {
      double c1, c2, h, k;
      if (q.color == C_KAPPA) {
        scalar[v] = tt_sim_param(s, TT_PARAM_KAPPA, v);
        continue;
      }
      if (q.color == C_CPERP) {
        scalar[v] = tt_sim_has_param(s, TT_PARAM_CPERP) ? tt_sim_param(s, TT_PARAM_CPERP, v) : 0.0;
        continue;
      }
      tt_sim_curvatures(s, v, &c1, &c2, &h, &k);
      scalar[v] = q.color == C_H ? h : q.color == C_K ? k : q.color == C_C1 ? c1 : c2;
    }
  }
  o.label = color_labels[q.color];
  char msg[MSG];
  int st = tt_render_png(nv, tt_sim_positions(s), nf, faces, scalar,
                         q.color == C_ACTIVITY ? tt_activity_states(s) : NULL, &o, path, msg,
                         sizeof msg);
  if (st != TT_OK) return fail(L, msg);
  lua_pushboolean(L, 1);
  return 1;
}

/* the frame's array name, or a message pushed; NULL if absent */
static const tt_vtu_array *frame_array(const tt_vtu *f, const char *name, int cell, int ncomp) {
  const tt_vtu_array *a = tt_vtu_find(f, name, cell);
  return a && a->ncomp == ncomp ? a : NULL;
}

/*
** tentacle.render_vtu(frame, path, opts) -> true, or nil and a message.
** The same picture from a .vtu frame (read with the kernel's reader; the
** colour arrays are the frame's: activity, H, K, c1, c2, kappa, cperp,
** and for charge its cell array, a third of each face's to its vertices;
** defects cluster the cell charges, by default when the frame has them;
** directors draw the director array).
*/
static int l_render_vtu(lua_State *L) {
  const char *frame = luaL_checkstring(L, 1);
  const char *path = luaL_checkstring(L, 2);
  tt_render_opts o;
  render_req q;
  render_opts(L, 3, &o, &q);
  char msg[MSG];
  tt_vtu *f;
  if (tt_vtu_read(frame, &f, msg, sizeof msg) != TT_OK) return fail(L, msg);
  const tt_vtu_array *a = frame_array(f, color_names[q.color], q.color == C_CHARGE, 1);
  /* a frame: markers when asked for, or by default when it has charges */
  const tt_vtu_array *qa = q.defects ? frame_array(f, "charge", 1, 1) : NULL;
  if (q.defects < 0) q.defects = qa != NULL;
  const tt_vtu_array *da = q.directors ? frame_array(f, "director", 0, 3) : NULL;
  unsigned char *act = NULL;
  double *spread = NULL;
  int st = TT_OK;
  if (!a) {
    snprintf(msg, sizeof msg, "%s: no %s array '%s'", frame, q.color == C_CHARGE ? "cell" : "point",
             color_names[q.color]);
    st = TT_ECORRUPT;
  } else if (q.defects && !qa) {
    snprintf(msg, sizeof msg, "%s: defects: no cell array 'charge' (a run without directors)",
             frame);
    st = TT_ECORRUPT;
  } else if (q.directors && !da) {
    snprintf(msg, sizeof msg, "%s: directors: no point array 'director' (a run without them)",
             frame);
    st = TT_ECORRUPT;
  } else if (q.color == C_CHARGE) {
    /* a third of each face's charge to each of its vertices */
    spread = calloc((size_t)f->nv, sizeof *spread);
    if (!spread) {
      st = TT_ENOMEM;
      snprintf(msg, sizeof msg, "%s: out of memory", frame);
    }
    for (int t = 0; spread && t < f->nf; t++)
      for (int c = 0; c < 3; c++) spread[f->faces[3 * t + c]] += a->v[t] / 3;
  } else if (q.color == C_ACTIVITY) {
    act = malloc((size_t)f->nv);
    if (!act) {
      st = TT_ENOMEM;
      snprintf(msg, sizeof msg, "%s: out of memory", frame);
    }
    for (int v = 0; act && v < f->nv; v++) act[v] = a->v[v] != 0;
  }
  if (st == TT_OK && qa) {
    signed char *q2 = scratch(L, (size_t)(f->nf ? f->nf : 1));
    for (int t = 0; t < f->nf; t++) q2[t] = (signed char)lround(2 * qa->v[t]);
    st = frame_marks(L, f->nv, f->x, f->nf, f->faces, q2, q.link, &o);
    if (st != TT_OK) snprintf(msg, sizeof msg, "%s: defects: %s", frame, tt_strerror(st));
  }
  if (da) o.dirs = da->v;
  o.label = color_labels[q.color];
  if (st == TT_OK)
    st = tt_render_png(f->nv, f->x, f->nf, f->faces,
                       q.color == C_ACTIVITY ? NULL
                       : spread              ? spread
                                             : a->v,
                       act, &o, path, msg, sizeof msg);
  free(act);
  free(spread);
  tt_vtu_free(f);
  if (st != TT_OK) return fail(L, msg);
  lua_pushboolean(L, 1);
  return 1;
}

/*
** tentacle.render_fit(frame, {view =, width =, height =, fill =}) ->
** {x, y, z}, span: the camera that fits the frame (tt_render_fit), to
** give several pictures one camera (center = and span = of render_vtu).
*/
static int l_render_fit(lua_State *L) {
  const char *frame = luaL_checkstring(L, 1);
  tt_render_opts o;
  render_req q;
  render_opts(L, 2, &o, &q);
  char msg[MSG];
  tt_vtu *f;
  if (tt_vtu_read(frame, &f, msg, sizeof msg) != TT_OK) return fail(L, msg);
  double c[3], span;
  int st = tt_render_fit(f->nv, f->x, &o, c, &span);
  tt_vtu_free(f);
  if (st != TT_OK) return fail(L, lua_pushfstring(L, "%s: %s", frame, tt_strerror(st)));
  lua_createtable(L, 3, 0);
  for (int k = 0; k < 3; k++) {
    lua_pushnumber(L, c[k]);
    lua_rawseti(L, -2, k + 1);
  }
  lua_pushnumber(L, span);
  return 2;
}

/* ====================================================================== */
/* clock and terminal                                                      */

/*
** tentacle.clock() -> wall-clock seconds from a monotonic clock (for
** rates and ETAs; os.clock is CPU time)
*/
static int l_clock(lua_State *L) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  lua_pushnumber(L, (double)t.tv_sec + 1e-9 * (double)t.tv_nsec);
  return 1;
}

/*
** tentacle.isatty() -> whether stderr is a terminal (progress lines)
*/
static int l_isatty(lua_State *L) {
  lua_pushboolean(L, isatty(2));
  return 1;
}

/*
** tentacle.disk_free(path) -> the bytes an unprivileged user may still
** write in the file system holding path (statvfs), or nil and a message
*/
static int l_disk_free(lua_State *L) {
  const char *path = luaL_checkstring(L, 1);
  struct statvfs v;
  if (statvfs(path, &v) != 0) {
    char msg[MSG];
    snprintf(msg, sizeof msg, "%s: %s", path, strerror(errno));
    return fail(L, msg);
  }
  lua_pushnumber(L, (double)v.f_bavail * (double)v.f_frsize);
  return 1;
}

const luaL_Reg ltt_io_methods[] = {{"write_vtu", sim_write_vtu},
                                   {"checkpoint", sim_checkpoint},
                                   {"restore", sim_restore},
                                   {"render", sim_render},
                                   {NULL, NULL}};

static const luaL_Reg funcs[] = {{"write_pvd", l_write_pvd},
                                 {"render_vtu", l_render_vtu},
                                 {"render_fit", l_render_fit},
                                 {"clock", l_clock},
                                 {"isatty", l_isatty},
                                 {"disk_free", l_disk_free},
                                 {NULL, NULL}};

void ltt_io_open(lua_State *L) {
  luaL_setfuncs(L, funcs, 0);
  lua_pushboolean(L, tt_vtu_compressed());
  lua_setfield(L, -2, "vtu_compressed");
  lua_pushboolean(L, tt_render_available());
  lua_setfield(L, -2, "render_available");
}
