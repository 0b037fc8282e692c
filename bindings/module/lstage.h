/*
** lstage.h: the stage runner (sim:run) and the interrupt flag (lstage.c).
*/
#ifndef LSTAGE_H
#define LSTAGE_H

#include <lauxlib.h>

/* the cancel flag set by SIGINT / SIGTERM during a stage */
extern volatile int ltt_interrupt;
/* sim:run, and the module function interrupted */
extern const luaL_Reg ltt_stage_methods[];
extern const luaL_Reg ltt_stage_funcs[];

#endif
