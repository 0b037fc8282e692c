/*
** ltt.h: internals shared by the files of the Lua module `tentacle`
** (ltentacle.c: the module and the Sim type; lsel.c: selections;
** lparams.c: declared protocol parameters, the run record, JSON; lio.c:
** frames, checkpoints, pictures; lanalysis.c: defects and tubes;
** lobserve.c: the tentacle observables).
** Nothing here is exported from tentacle.so: only luaopen_tentacle is.
*/
#ifndef LTT_H
#define LTT_H

#include <lua.h>
#include <lauxlib.h>

#include "activity.h"
#include "analysis.h"
#include "sim.h"

#define LTT_EXPORT __attribute__((visibility("default")))

#define LTT_SIM "tentacle.Sim"
#define LTT_SEL "tentacle.Selection"
/* registry keys */
#define LTT_HOST "tentacle.host"  /* table set by the host: mode, script, args */
#define LTT_STOP "tentacle.stop"  /* light userdata: "listing done" error value */
#define LTT_PLAIN "tentacle.plain"  /* an error to print as one line (no traceback) */

LTT_EXPORT int luaopen_tentacle(lua_State *L);

/* ---- the Sim type (ltentacle.c) ---- */

/* the userdata behind a "tentacle.Sim" */
typedef struct ltt_sim {
  tt_sim *s;                /* NULL once closed */
  tt_activity *act;         /* NULL without activity */
  int running;              /* a stage is in progress */
  int busy;                 /* callbacks of where / set_directors in progress */
  double wout[TT_NMOVE];    /* during a stage: the move weights outside it */
} ltt_sim;

/* call the function below its nargs arguments (lua_call-like) with the
** sim marked busy: close, restore and run refuse while it is; an error
** in the callback clears the mark and is raised again */
void ltt_sim_callback(lua_State *L, ltt_sim *u, int nargs, int nresults);
/* raise "what: cannot ... inside a callback" when u is running or busy */
void ltt_sim_unlocked(lua_State *L, const ltt_sim *u, const char *what);

/* argument arg must be an open Sim */
ltt_sim *ltt_sim_check(lua_State *L, int arg);
/* t[k] = {x[1], x[2], x[3]} for the table t on top of the stack */
void ltt_set_vec(lua_State *L, const char *k, const double *x);

/* ---- frames, checkpoints, pictures (lio.c) ---- */

/* add write_pvd, clock, isatty to the module table on top */
void ltt_io_open(lua_State *L);
/* the Sim methods of lio.c, for the method table */
extern const luaL_Reg ltt_io_methods[];

/* ---- defects and tubes (lanalysis.c) ---- */

extern const luaL_Reg ltt_analysis_methods[];
/* the tube detector's options and the defects' linking distance from the
** options table at arg (keys already checked), over *o and *link */
void ltt_tube_opts(lua_State *L, int arg, tt_tube_opts *o, double *link);

/* ---- tentacle observables (lobserve.c) ---- */

extern const luaL_Reg ltt_observe_methods[];

/* ---- shape modes, director curvatures (lshape.c) ---- */

extern const luaL_Reg ltt_shape_methods[];

/* ---- selections (lsel.c) ---- */

/* a set of vertices of an nv-vertex mesh: one byte per vertex */
typedef struct ltt_sel {
  int nv;
  int count;
  unsigned char in[];
} ltt_sel;

/* push a new empty selection of nv vertices */
ltt_sel *ltt_sel_push(lua_State *L, int nv);
/* argument arg must be a selection of nv vertices */
ltt_sel *ltt_sel_check(lua_State *L, int arg, int nv);
/* recount after writing in[] directly */
void ltt_sel_recount(ltt_sel *sel);
/* register the metatable */
void ltt_sel_open(lua_State *L);

/* ---- options tables (ltentacle.c) ---- */

/* raise "bad argument #arg to 'fn' (unknown option 'k')" unless every key
** of the table at arg is a string in names (NULL-terminated) */
void ltt_opt_keys(lua_State *L, int arg, const char *const names[]);
/* field k of the options table at arg: number within [lo, hi] (def if
** absent); error names the option and the range */
double ltt_opt_number(lua_State *L, int arg, const char *k, double def,
                      double lo, double hi);
lua_Integer ltt_opt_integer(lua_State *L, int arg, const char *k,
                            lua_Integer def, lua_Integer lo, lua_Integer hi);
int ltt_opt_boolean(lua_State *L, int arg, const char *k, int def);
/* 1 if field k is present (not nil) */
int ltt_opt_has(lua_State *L, int arg, const char *k);

/* push x as text: an integer when it is one, inf/-inf, else %.14g */
const char *ltt_push_num(lua_State *L, double x);

/* ---- parameters and the run record (lparams.c) ---- */

/* the cancel flag set by SIGINT / SIGTERM during a stage */
extern volatile int ltt_interrupt;
/* add params, record, run_info, mkdir, json to the module table on top */
void ltt_params_open(lua_State *L);

#endif
