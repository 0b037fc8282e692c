/*
** lsel.h: the "tentacle.Selection" type (lsel.c): a set of vertices of
** one mesh, one byte per vertex inside the userdata.
*/
#ifndef LSEL_H
#define LSEL_H

#include <lua.h>
#include <lauxlib.h>

#define LTT_SEL "tentacle.Selection"

/* a set of vertices of an nv-vertex mesh: one byte per vertex */
typedef struct ltt_sel {
  int nv;
  int count;
  unsigned char in[];
} ltt_sel;

/* push a new empty selection of nv vertices */
ltt_sel *ltt_sel_push(lua_State *L, int nv);
/* argument arg must be a selection of nv vertices (any when nv < 0) */
ltt_sel *ltt_sel_check(lua_State *L, int arg, int nv);
/* field k of the options table at arg must be a selection of nv
** vertices; NULL when absent and not required */
ltt_sel *ltt_opt_sel(lua_State *L, int arg, const char *k, int nv, int required);
/* recount after writing in[] directly */
void ltt_sel_recount(ltt_sel *sel);
/* register the metatable */
void ltt_sel_open(lua_State *L);

#endif
