/*
** lobserve.h: the tentacle observables (sim:observe, clusters, axis), for
** the method table (lobserve.c).
*/
#ifndef LOBSERVE_H
#define LOBSERVE_H

#include <lauxlib.h>

extern const luaL_Reg ltt_observe_methods[];

#endif
