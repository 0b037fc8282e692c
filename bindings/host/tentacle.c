/*
** tentacle.c: the host program. Runs a protocol script with the
** `tentacle` module built in (require "tentacle" finds it preloaded):
**   tentacle run PROTOCOL.lua [name=value ...]
**   tentacle params PROTOCOL.lua
**   tentacle check PROTOCOL.lua [name=value ...]
**   tentacle sweep PROTOCOL.lua SPEC... | tentacle sweep DIR status|merge|task I
**   tentacle render FRAME.vtu OUT.png [color=.. view=.. width=.. height=..]
**   tentacle test DIR|FILE.lua [busted options]
**   tentacle --help | --version
** GSL's abort-on-error handler is switched off; the script runs under
** lua_pcall with a traceback message handler, so an error prints
** file:line, the message and a traceback and exits 1, leaving whatever
** was written intact. After SIGINT / SIGTERM during a stage the script
** finishes its outputs and the program exits 130.
** The program finds the package's Lua modules and protocols relative to
** its own location: PREFIX is the directory above the one holding it
** (P for an installed P/bin/tentacle, the build tree for
** build/bindings/tentacle, where the build stages them the same way).
** What the commands share is host.c; `tentacle sweep` is sweep.c.
*/
#define _POSIX_C_SOURCE 200809L /* readlink, setenv */

#include "host.h"
#include "sweep.h"
#include "ltt.h"

#include <gsl/gsl_errno.h>
#include <lualib.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static const char *progname = HOST_NAME;

static void usage(FILE *f) {
  fprintf(
      f,
      "usage: %s run PROTOCOL.lua [name=value ...]   run a protocol\n"
      "       %s run PROTOCOL.lua resume=DIR             continue a run from DIR/checkpoint.tt\n"
      "       %s run PROTOCOL.lua from=DIR/checkpoint.tt out=NEW [name=value ...]\n"
      "                                             branch: a new run from DIR's state\n"
      "       %s params PROTOCOL.lua                 list its parameters\n"
      "       %s check PROTOCOL.lua [name=value ...] check the values, run nothing\n"
      "       %s sweep PROTOCOL.lua name=v1,v2 name=a:b:step seeds=1-5 out=DIR\n"
      "             [engine=parallel|serial|slurm] [jobs=N] [quiet=1] [wait=1] ...\n"
      "                                             a grid x replicas of runs\n"
      "       %s sweep DIR status | merge | run    a sweep's tasks; its results; again\n"
      "       %s render FRAME.vtu OUT.png [name=value ...]   draw a frame as PNG\n"
      "       %s test DIR|FILE.lua [busted options]  run busted specs (docs/testing.md)\n"
      "       %s --help | --version\n"
      "Outputs go to out=DIR (default out/<protocol name>); every run writes\n"
      "DIR/params.json with its parameters, seed and version. DIR is locked\n"
      "while the run lasts; a new run into a DIR holding a run needs overwrite=1\n"
      "(which removes that run's outputs first). require finds the package's\n"
      "modules (tentacle.run, tentacle.hydra, ...) in PREFIX/share/lua/5.4;\n"
      "PROTOCOL may also name an installed one (aster, ring, vesicle, ...:\n"
      "PREFIX/share/tentacle/protocols), PREFIX being the directory above\n"
      "the program's (%s).\n"
      "render options: color=activity|H|K|c1|c2|kappa|cperp (activity)\n"
      "  view=front|side|top|iso (iso) width=800 height=800 fill=0.8 edges=0|1\n"
      "  min= max= (colour range; each end not given is the data's)\n"
      "sweep: see docs/sweep.md\n",
      progname, progname, progname, progname, progname, progname, progname, progname, progname,
      progname, host_prefix() ? (*host_prefix() ? host_prefix() : "/") : "unknown");
}

/* tentacle render FRAME.vtu OUT.png [name=value ...]: 0 ok, 1 failed,
** 2 bad arguments. The options go to tentacle.render_vtu as a table. */
static int render_cmd(lua_State *L, int argc, char **argv) {
  static const char *const names[] = {"color", "view", "width", "height", "fill",
                                      "edges", "min",  "max",   NULL};
  luaL_openlibs(L);
  luaL_requiref(L, "tentacle", luaopen_tentacle, 0);
  lua_getfield(L, -1, "render_vtu");
  lua_pushstring(L, argv[0]);
  lua_pushstring(L, argv[1]);
  lua_newtable(L);
  for (int i = 2; i < argc; i++) {
    const char *a = argv[i], *eq = strchr(a, '=');
    if (!eq || eq == a) {
      fprintf(stderr, "%s: render: argument '%s': expected name=value\n", progname, a);
      return 2;
    }
    size_t n = (size_t)(eq - a);
    int k = -1;
    for (int j = 0; names[j]; j++)
      if (strlen(names[j]) == n && !strncmp(a, names[j], n)) k = j;
    if (k < 0) {
      fprintf(stderr,
              "%s: render: unknown option '%.*s' (options: color, view, width, height, "
              "fill, edges, min, max)\n",
              progname, (int)n, a);
      return 2;
    }
    const char *v = eq + 1;
    if (k <= 1) {
      lua_pushstring(L, v);
    } else if (k == 5) {
      if (strcmp(v, "0") && strcmp(v, "1") && strcmp(v, "true") && strcmp(v, "false")) {
        fprintf(stderr, "%s: render: option 'edges': 0 or 1 expected, got '%s'\n", progname, v);
        return 2;
      }
      lua_pushboolean(L, !strcmp(v, "1") || !strcmp(v, "true"));
    } else if (!lua_stringtonumber(L, v)) {
      fprintf(stderr, "%s: render: option '%s': number expected, got '%s'\n", progname, names[k],
              v);
      return 2;
    }
    lua_setfield(L, -2, names[k]);
  }
  lua_pushcfunction(L, host_msghandler);
  lua_insert(L, -5);
  if (lua_pcall(L, 3, 2, -5) != LUA_OK) {
    /* a bad option value: "bad argument #3 to '?' (option 'width' must be ...)" */
    const char *m = lua_tostring(L, -1), *p = m ? strchr(m, '(') : NULL;
    const char *e = p ? strchr(p, '\n') : NULL;
    fprintf(stderr, "%s: render: %.*s\n", progname, p ? (int)((e ? e : p + strlen(p)) - p - 2) : 0,
            p ? p + 1 : "");
    return 2;
  }
  if (!lua_toboolean(L, -2)) {
    fprintf(stderr, "%s: render: %s\n", progname, lua_tostring(L, -1));
    return 1;
  }
  return 0;
}

/* a fresh Lua state, or NULL after saying why */
static lua_State *new_state(void) {
  lua_State *L = luaL_newstate();
  if (!L) fprintf(stderr, "%s: cannot create a Lua state: not enough memory\n", progname);
  return L;
}

/* tentacle test DIR|FILE.lua [busted options]: busted (Debian lua-busted)
** in a state of this program, so specs require "tentacle" built in, with
** <dir of this program>/../share/lua/5.4 first on package.path (where
** tentacle.spec is installed, and mirrored in the build tree) and
** TENTACLE_HOST set to this program (unless set) for tentacle.spec.run.
** busted exits with its status: 0 when every spec passed. */
static int test_cmd(int argc, char **argv) {
  char exe[4096];
  ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n <= 0) {
    fprintf(stderr, "%s: test: cannot find this program (/proc/self/exe)\n", progname);
    return 1;
  }
  exe[n] = '\0';
  if (setenv("TENTACLE_HOST", exe, 0) != 0) {
    fprintf(stderr, "%s: test: cannot set TENTACLE_HOST\n", progname);
    return 1;
  }
  lua_State *L = new_state();
  if (!L) return 1;
  luaL_openlibs(L);
  luaL_requiref(L, "tentacle", luaopen_tentacle, 0);
  lua_pop(L, 1);
  const char *slash = strrchr(exe, '/');
  lua_getglobal(L, "package");
  lua_pushlstring(L, exe, (size_t)(slash - exe));
  lua_getfield(L, -2, "path");
  lua_pushfstring(L, "%s/../share/lua/5.4/?.lua;%s/../share/lua/5.4/?/init.lua;%s",
                  lua_tostring(L, -2), lua_tostring(L, -2), lua_tostring(L, -1));
  lua_setfield(L, -4, "path");
  lua_pop(L, 3);
  lua_createtable(L, argc, 1);
  lua_pushfstring(L, "%s test", progname);
  lua_rawseti(L, -2, 0);
  for (int i = 0; i < argc; i++) {
    lua_pushstring(L, argv[i]);
    lua_rawseti(L, -2, i + 1);
  }
  lua_setglobal(L, "arg");
  lua_pushcfunction(L, host_msghandler);
  int status = luaL_loadstring(L,
                               "local ok, runner = pcall(require, 'busted.runner')\n"
                               "if not ok then return runner:match('^[^\\n]*') end\n"
                               "runner({standalone = false})\n");
  if (status == LUA_OK) status = lua_pcall(L, 0, 1, 1);
  if (status != LUA_OK) {
    fprintf(stderr, "%s: test: %s\n", progname, lua_tostring(L, -1));
  } else if (lua_isstring(L, -1)) {
    fprintf(stderr, "%s: test: busted not found (Debian package lua-busted): %s\n", progname,
            lua_tostring(L, -1));
    status = LUA_ERRRUN;
  }
  lua_close(L);
  return status == LUA_OK ? 0 : 1;
}

int main(int argc, char **argv) {
  gsl_set_error_handler_off();
  if (argc < 2) {
    usage(stderr);
    return 2;
  }
  const char *cmd = argv[1];
  if (!strcmp(cmd, "--help") || !strcmp(cmd, "-h") || !strcmp(cmd, "help")) {
    usage(stdout);
    return 0;
  }
  if (!strcmp(cmd, "--version") || !strcmp(cmd, "-v")) {
    printf("tentacle %s (%s)\n", TT_VERSION, LUA_RELEASE);
    return 0;
  }
  if (!strcmp(cmd, "render")) {
    if (argc < 4) {
      fprintf(stderr, "%s: render: wrong number of arguments\n", progname);
      usage(stderr);
      return 2;
    }
    lua_State *L = new_state();
    if (!L) return 1;
    int status = render_cmd(L, argc - 2, argv + 2);
    lua_close(L);
    return status;
  }
  if (!strcmp(cmd, "sweep")) {
    if (argc < 3) {
      fprintf(stderr, "%s: sweep: wrong number of arguments\n", progname);
      usage(stderr);
      return 2;
    }
    char path[4096];
    argv[2] = (char *)host_protocol(argv[2], path, sizeof path);
    return host_sweep(argc - 2, argv + 2);
  }
  if (!strcmp(cmd, "test")) {
    if (argc < 3) {
      fprintf(stderr, "%s: test: wrong number of arguments\n", progname);
      usage(stderr);
      return 2;
    }
    return test_cmd(argc - 2, argv + 2);
  }
  int run = !strcmp(cmd, "run"), params = !strcmp(cmd, "params"), check = !strcmp(cmd, "check");
  if ((!run && !params && !check) || argc < 3 || (params && argc > 3)) {
    fprintf(stderr, "%s: %s\n", progname,
            !run && !params && !check ? "unknown command" : "wrong number of arguments");
    usage(stderr);
    return 2;
  }
  lua_State *L = new_state();
  if (!L) return 1;
  char path[4096];
  const char *script = host_protocol(argv[2], path, sizeof path);
  int status = host_run_script(L,
                               run      ? "run"
                               : params ? "params"
                                        : "check",
                               script, argc - 3, argv + 3, NULL, 0);
  lua_close(L);
  return status;
}
