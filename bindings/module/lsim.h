/*
** lsim.h: the "tentacle.Sim" type (lsim.c). A Sim owns one kernel
** simulation (tt_sim, which owns its activity), reached only through
** the public kernel header.
*/
#ifndef LSIM_H
#define LSIM_H

#include <lua.h>
#include <lauxlib.h>

#include "tentacle/tentacle.h"

#define LTT_SIM "tentacle.Sim"

/* the userdata behind a "tentacle.Sim" */
typedef struct ltt_sim {
  tt_sim *s;             /* NULL once closed */
  int running;           /* a stage is in progress */
  int busy;              /* callbacks of where / set_directors in progress */
  double wout[TT_NMOVE]; /* during a stage: the move weights outside it */
} ltt_sim;

/* argument arg must be an open Sim */
ltt_sim *ltt_sim_check(lua_State *L, int arg);
/* call the function below its nargs arguments (lua_call-like) with the
** sim marked busy: close, restore and run refuse while it is; an error
** in the callback clears the mark and is raised again */
void ltt_sim_callback(lua_State *L, ltt_sim *u, int nargs, int nresults);
/* raise "what: cannot ... inside a callback" when u is running or busy */
void ltt_sim_unlocked(lua_State *L, const ltt_sim *u, const char *what);

/* the names of the build tags, by TT_TAG_* (NULL-terminated) */
extern const char *const ltt_tag_names[];
/* the name of vertex v's tag */
const char *ltt_tag_name(const tt_sim *s, int v);

/* the Sim methods of lsim.c and the module functions (icosphere, hydra,
** logistic, terms) */
extern const luaL_Reg ltt_sim_methods[];
extern const luaL_Reg ltt_sim_funcs[];
/* register the metatable with every method table given (NULL-ended) */
void ltt_sim_open(lua_State *L, const luaL_Reg *const tables[]);

#endif
