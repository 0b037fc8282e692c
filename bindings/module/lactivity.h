/*
** lactivity.h: the activity methods (sim:activity, activity_set,
** activity_info ...), for the method table (lactivity.c).
*/
#ifndef LACTIVITY_H
#define LACTIVITY_H

#include <lauxlib.h>

extern const luaL_Reg ltt_activity_methods[];

#endif
