/*
** host.h: what the host program's commands share (host.c): tentacle.c
** (run, params, check, render, test) and sweep.c (tentacle sweep) both
** run protocols through it; host.c calls neither.
*/
#ifndef HOST_H
#define HOST_H

#include <lua.h>
#include <stddef.h>

/* the program's name in messages */
#define HOST_NAME "tentacle"

/* run a protocol script in the fresh state L under mode "run", "params"
** or "check" with name=value arguments: 0 ok, 1 script error, 130
** interrupted. The error message goes to stderr, or into err (n bytes,
** truncated) when err is not NULL. */
int host_run_script(lua_State *L, const char *mode, const char *script, int argc, char **argv,
                    char *err, size_t n);

/* the installation prefix (the directory above the program's; "" for
** the root), or NULL when the program cannot find itself */
const char *host_prefix(void);
/* package.path and cpath = PREFIX's share/lua/5.4 and lib/lua/5.4
** first, then what they were (LUA_PATH, LUA_CPATH or Lua's defaults) */
void host_set_paths(lua_State *L);
/* name, or PREFIX/share/tentacle/protocols/name[.lua] (into buf, n
** bytes) when no file name exists and name has no '/' */
const char *host_protocol(const char *name, char *buf, size_t n);

/* Lua message handler: the error with a traceback (once), objects with
** __tostring converted, the "listing done" value passed through */
int host_msghandler(lua_State *L);

#endif
