/*
** host.c: what the host's commands share: the Lua state a protocol runs
** in (the module preloaded, the package paths, the host table), the
** installation prefix, installed protocols by name, and the message
** handler that adds a traceback.
*/
#define _POSIX_C_SOURCE 200809L /* readlink */

#include "host.h"
#include "ltt.h"

#include <lauxlib.h>
#include <lualib.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static const char *progname = HOST_NAME;

/* message handler: the error with a traceback (once), objects with
** __tostring converted, the "listing done" value passed through */
int host_msghandler(lua_State *L) {
  lua_getfield(L, LUA_REGISTRYINDEX, LTT_STOP);
  int stop = lua_rawequal(L, 1, -1);
  lua_pop(L, 1);
  if (stop) return 1;
  lua_getfield(L, LUA_REGISTRYINDEX, LTT_PLAIN); /* tentacle.params: the user's mistake */
  int plain = lua_rawequal(L, 1, -1);
  lua_pop(L, 1);
  if (plain) return 1;
  const char *msg = lua_tostring(L, 1);
  if (!msg) {
    if (luaL_callmeta(L, 1, "__tostring") && lua_type(L, -1) == LUA_TSTRING) return 1;
    msg = lua_pushfstring(L, "(error object is a %s value)", luaL_typename(L, 1));
  }
  if (strstr(msg, "\nstack traceback:")) return 1; /* a stage callback's, already */
  luaL_traceback(L, L, msg, 1);
  return 1;
}

/* registry[LTT_HOST] = {mode, script, args = {...}}; global arg as lua.c */
static void set_host(lua_State *L, const char *mode, const char *script, int argc, char **argv) {
  lua_createtable(L, 0, 3);
  lua_pushstring(L, mode);
  lua_setfield(L, -2, "mode");
  lua_pushstring(L, script);
  lua_setfield(L, -2, "script");
  lua_createtable(L, argc, 0);
  for (int i = 0; i < argc; i++) {
    lua_pushstring(L, argv[i]);
    lua_rawseti(L, -2, i + 1);
  }
  lua_setfield(L, -2, "args");
  lua_setfield(L, LUA_REGISTRYINDEX, LTT_HOST);
  lua_createtable(L, argc, 1);
  lua_pushstring(L, script);
  lua_rawseti(L, -2, 0);
  for (int i = 0; i < argc; i++) {
    lua_pushstring(L, argv[i]);
    lua_rawseti(L, -2, i + 1);
  }
  lua_setglobal(L, "arg");
}

const char *host_prefix(void) {
  static char prefix[4096];
  static const char *found;
  static int done;
  if (!done) {
    done = 1;
    ssize_t n = readlink("/proc/self/exe", prefix, sizeof prefix - 1);
    if (n > 0 && (size_t)n < sizeof prefix - 1) {
      prefix[n] = '\0';
      for (int up = 0; up < 2; up++) { /* PREFIX/bin/tentacle -> PREFIX ("" for /) */
        char *slash = strrchr(prefix, '/');
        if (slash) *slash = '\0';
      }
      found = prefix;
    }
  }
  return found;
}

void host_set_paths(lua_State *L) {
  const char *p = host_prefix();
  if (!p) return;
  lua_getglobal(L, "package");
  lua_getfield(L, -1, "path");
  lua_pushfstring(L, "%s/share/lua/5.4/?.lua;%s/share/lua/5.4/?/init.lua;%s", p, p,
                  lua_tostring(L, -1));
  lua_setfield(L, -3, "path");
  lua_getfield(L, -2, "cpath");
  lua_pushfstring(L, "%s/lib/lua/5.4/?.so;%s", p, lua_tostring(L, -1));
  lua_setfield(L, -4, "cpath");
  lua_pop(L, 3);
}

/* an installed protocol named by NAME or NAME.lua (no '/') when no file
** NAME exists: PREFIX/share/tentacle/protocols/NAME[.lua] into buf (n
** bytes); else name itself */
const char *host_protocol(const char *name, char *buf, size_t n) {
  struct stat st;
  const char *p = host_prefix();
  if (!p || strchr(name, '/') || stat(name, &st) == 0) return name;
  for (int ext = 0; ext < 2; ext++) {
    int k = snprintf(buf, n, "%s/share/tentacle/protocols/%s%s", p, name, ext ? ".lua" : "");
    if (k > 0 && (size_t)k < n && stat(buf, &st) == 0 && S_ISREG(st.st_mode)) return buf;
  }
  return name;
}

/* 0 ok, 1 script error, 130 interrupted. The error message goes to
** stderr, or into err (n bytes, truncated) when err is not NULL. */
int host_run_script(lua_State *L, const char *mode, const char *script, int argc, char **argv,
                    char *err, size_t n) {
  luaL_openlibs(L);
  luaL_requiref(L, "tentacle", luaopen_tentacle, 0);
  lua_pop(L, 1);
  host_set_paths(L);
  set_host(L, mode, script, argc, argv);
  lua_pushcfunction(L, host_msghandler);
  int h = lua_gettop(L);
  if (luaL_loadfile(L, script) != LUA_OK) {
    if (err) snprintf(err, n, "%s", lua_tostring(L, -1));
    else fprintf(stderr, "%s: %s\n", progname, lua_tostring(L, -1));
    return 1;
  }
  if (lua_pcall(L, 0, 0, h) != LUA_OK) {
    lua_getfield(L, LUA_REGISTRYINDEX, LTT_STOP);
    int stop = lua_rawequal(L, -1, -2);
    lua_pop(L, 1);
    if (stop) return 0;
    if (err) snprintf(err, n, "%s", lua_tostring(L, -1));
    else fprintf(stderr, "%s: %s\n", progname, lua_tostring(L, -1));
    return 1;
  }
  lua_getglobal(L, "package");
  lua_getfield(L, -1, "loaded");
  lua_getfield(L, -1, "tentacle");
  lua_getfield(L, -1, "interrupted");
  lua_call(L, 0, 1);
  int interrupted = lua_toboolean(L, -1);
  lua_pop(L, 4);
  if (interrupted) {
    fprintf(stderr, "%s: interrupted; outputs finished\n", progname);
    return 130;
  }
  return 0;
}
