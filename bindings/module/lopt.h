/*
** lopt.h: the checking of Lua arguments and options tables shared by the
** files of the module `tentacle` (lopt.c), lauxlib-grade messages naming
** the option and its range, and small helpers around them.
*/
#ifndef LOPT_H
#define LOPT_H

#include <lua.h>
#include <lauxlib.h>

#include "tentacle/tentacle.h"

#define LTT_PI 3.14159265358979323846

/* raise "bad argument #arg to 'fn' (unknown option 'k')" unless every key
** of the table at arg is a string in names (NULL-terminated) */
void ltt_opt_keys(lua_State *L, int arg, const char *const names[]);
/* field k of the options table at arg: number within [lo, hi] (def if
** absent); error names the option and the range */
double ltt_opt_number(lua_State *L, int arg, const char *k, double def, double lo, double hi);
/* positive option: a number in (0, hi] */
double ltt_opt_pos(lua_State *L, int arg, const char *k, double def, double hi);
lua_Integer ltt_opt_integer(lua_State *L, int arg, const char *k, lua_Integer def, lua_Integer lo,
                            lua_Integer hi);
int ltt_opt_boolean(lua_State *L, int arg, const char *k, int def);
/* 1 if field k is present (not nil) */
int ltt_opt_has(lua_State *L, int arg, const char *k);
/* the key an option was given by: name, or old (its older name, may be
** NULL), or NULL if neither; both at once raises */
const char *ltt_opt_alias(lua_State *L, int arg, const char *name, const char *old);
/* field "moves" of the options table at arg into w (kept where absent):
** each kind a weight in [0, 100] or a boolean (false = off, true = on
** with weight 1 unless it already has one) */
void ltt_opt_moves(lua_State *L, int arg, double w[TT_NMOVE]);
/* the move kinds by TT_MOVE_* (NULL-terminated) */
extern const char *const ltt_move_names[];

/* argument arg: a table of 3 finite numbers */
void ltt_check_vec3(lua_State *L, int arg, double v[3]);
/* argument arg: a vertex index in [1, nv]; returns it 0-based */
int ltt_check_vertex(lua_State *L, int arg, int nv);

/* push x as text: an integer when it is one, inf/-inf, else %.14g */
const char *ltt_push_num(lua_State *L, double x);
/* t[k] = {x[1], x[2], x[3]} for the table t on top of the stack */
void ltt_set_vec(lua_State *L, const char *k, const double *x);
/* n ints of scratch owned by the collector (pushed on the stack) */
int *ltt_scratch_ints(lua_State *L, int n);
/* raise "what: <why the kernel refused>": tt_sim_errmsg of s (NULL: a
** builder without a sim, the status name) */
int ltt_kernel_error(lua_State *L, const char *what, const tt_sim *s, int st);

#endif
