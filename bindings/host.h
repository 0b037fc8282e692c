/*
** host.h: the host program's parts shared between tentacle.c (run,
** params, check, render) and sweep.c (tentacle sweep).
*/
#ifndef HOST_H
#define HOST_H

#include <lua.h>
#include <stddef.h>

/* run a protocol script in the fresh state L under mode "run", "params"
** or "check" with name=value arguments: 0 ok, 1 script error, 130
** interrupted. The error message goes to stderr, or into err (n bytes,
** truncated) when err is not NULL. */
int host_run_script(lua_State *L, const char *mode, const char *script, int argc, char **argv,
                    char *err, size_t n);

/* tentacle sweep ARGS...: the exit status */
int host_sweep(int argc, char **argv);

#endif
