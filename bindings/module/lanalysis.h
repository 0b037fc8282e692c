/*
** lanalysis.h: defects and tubes (sim:charges, defects, tubes,
** curvatures), for the method table, and the tube options shared with
** lobserve.c (lanalysis.c).
*/
#ifndef LANALYSIS_H
#define LANALYSIS_H

#include <lauxlib.h>

#include "tentacle/tentacle.h"

extern const luaL_Reg ltt_analysis_methods[];
/* the tube detector's options and the defects' linking distance from the
** options table at arg (keys already checked), over *o and *link */
void ltt_tube_opts(lua_State *L, int arg, tt_tube_opts *o, double *link);

#endif
