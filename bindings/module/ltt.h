/*
** ltt.h: the module `tentacle` as a whole (ltentacle.c registers it), for
** the host program (tentacle.c, sweep.c) and the parameters and run record
** (lparams.c). Each part of the module has its own header, included by
** the files that use it: lopt.h (options), lsim.h (the Sim type), lsel.h
** (selections), lselect.h, lhead.h, lactivity.h, lstage.h, lio.h,
** lanalysis.h, lobserve.h, lshape.h. No part includes this header, so the
** parts depend on each other without a cycle (tests/check_repo.sh).
** Nothing here is exported from tentacle.so: only luaopen_tentacle is.
*/
#ifndef LTT_H
#define LTT_H

#include <lua.h>
#include <lauxlib.h>

#include "lopt.h"

#define LTT_EXPORT __attribute__((visibility("default")))

/* registry keys */
#define LTT_HOST "tentacle.host"   /* table set by the host: mode, script, args */
#define LTT_STOP "tentacle.stop"   /* light userdata: "listing done" error value */
#define LTT_PLAIN "tentacle.plain" /* an error to print as one line (no traceback) */

LTT_EXPORT int luaopen_tentacle(lua_State *L);

/* ---- parameters and the run record (lparams.c) ---- */

/* add params, record, run_info, mkdir, json to the module table on top */
void ltt_params_open(lua_State *L);

#endif
