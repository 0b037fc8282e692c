/*
** lio.h: frames, checkpoints, pictures (sim:write_vtu, checkpoint,
** restore, render), for the method table (lio.c).
*/
#ifndef LIO_H
#define LIO_H

#include <lauxlib.h>

extern const luaL_Reg ltt_io_methods[];
/* add write_pvd, render_vtu, clock, isatty, vtu_compressed and
** render_available to the module table on top */
void ltt_io_open(lua_State *L);

#endif
