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
#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>

static const char *progname = HOST_NAME;

static void usage(FILE *f) {
  fprintf(
      f,
      "usage: %s run PROTOCOL.lua [name=value ...]   run a protocol\n"
      "       %s run [PROTOCOL.lua] resume=DIR           continue a run from DIR/checkpoint.tt\n"
      "       %s run PROTOCOL.lua from=DIR/checkpoint.tt out=NEW [name=value ...]\n"
      "                                             branch: a new run from DIR's state\n"
      "       %s params PROTOCOL.lua                 list its parameters\n"
      "       %s check PROTOCOL.lua [name=value ...] check the values, run nothing\n"
      "       %s sweep PROTOCOL.lua name=v1,v2 name=a:b:step seeds=1-5 out=DIR\n"
      "             [engine=parallel|serial|slurm] [jobs=N] [quiet=1] [wait=1] ...\n"
      "                                             a grid x replicas of runs\n"
      "       %s sweep DIR status | merge | run    a sweep's tasks; its results; again\n"
      "       %s render FRAME.vtu OUT.png [name=value ...]   draw a frame as PNG\n"
      "       %s movie RUN_DIR [out=FILE.mp4|.gif|DIR] [name=value ...]   all frames\n"
      "       %s plot RUN_DIR|SWEEP_DIR [out=FILE.png|svg]   the series against sweeps\n"
      "       %s report RUN_DIR|SWEEP_DIR [out=FILE.html]    one page: pictures, plots, tables\n"
      "       %s test DIR|FILE.lua [busted options]  run busted specs\n"
      "       %s --help | --version\n"
      "Outputs go to out=DIR (default out/<protocol name>); every run writes\n"
      "DIR/params.json with its parameters, seed and version. DIR is locked\n"
      "while the run lasts; a new run into a DIR holding a run needs overwrite=1\n"
      "(which removes that run's outputs first). require finds the package's\n"
      "modules (tentacle.run, tentacle.hydra, ...) in PREFIX/share/lua/5.4;\n"
      "PROTOCOL may also name an installed one (aster, ring, vesicle, ...:\n"
      "PREFIX/share/tentacle/protocols), PREFIX being the directory above\n"
      "the program's (%s).\n"
      "render options: color=activity|H|K|c1|c2|kappa|cperp|charge (activity:\n"
      "  yellow active, blue inactive; H, c1, c2 in 1/a0, K in 1/a0^2, kappa in kT,\n"
      "  cperp (c_perp) in 1/a0, charge per vertex in units of +1)\n"
      "  view=front|side|top|iso (iso) width=800 height=800 fill=0.8 edges=0|1\n"
      "  min= max= (colour range; each end not given is the data's)\n"
      "  defects=0|1 (1 when the frame has charges: +1 red disc, +1/2 magenta\n"
      "  triangle, -1/2 cyan inverted triangle, -1 black square) link=2.5 (a0)\n"
      "  directors=0|1 (0) spacing=16 (pixels between director lines)\n"
      "  caption=TEXT|none (a run's frame: protocol, sweep, N+/N, tubes, charge)\n"
      "  zoom=1 center=x,y,z span= (a0 across the picture: a fixed camera)\n"
      "movie options: out=RUN_DIR/movie.mp4 (.gif, or a directory for PNGs)\n"
      "  color= view=side defects= directors= fps=8 size=720 zoom= center= span=\n"
      "The documentation is in %s/share/doc/tentacle: README.md, then docs/\n"
      "(docs/run-directory.md: what a run writes; docs/pictures.md: pictures,\n"
      "movies, plots and reports; docs/sweep.md: sweeps;\n"
      "docs/testing.md: specs; docs/lua-api.md: the Lua API).\n",
      progname, progname, progname, progname, progname, progname, progname, progname, progname,
      progname, progname, progname, progname,
      host_prefix() ? (*host_prefix() ? host_prefix() : "/") : "unknown",
      host_prefix() ? host_prefix() : "PREFIX");
}

/* tentacle render | movie | plot | report ARGS...: the command of the package's
** module tentacle.pictures (bindings/lua/tentacle/pictures.lua), which
** returns the exit status: 0 ok, 1 failed, 2 bad arguments */
static int lua_cmd(lua_State *L, const char *cmd, int argc, char **argv) {
  luaL_openlibs(L);
  luaL_requiref(L, "tentacle", luaopen_tentacle, 0);
  lua_pop(L, 1);
  host_set_paths(L);
  lua_pushcfunction(L, host_msghandler);
  int h = lua_gettop(L);
  lua_getglobal(L, "require");
  lua_pushliteral(L, "tentacle.pictures");
  if (lua_pcall(L, 1, 1, h) != LUA_OK) {
    fprintf(stderr, "%s: %s: %s\n", progname, cmd, lua_tostring(L, -1));
    return 1;
  }
  lua_getfield(L, -1, cmd);
  lua_createtable(L, argc, 0);
  for (int i = 0; i < argc; i++) {
    lua_pushstring(L, argv[i]);
    lua_rawseti(L, -2, i + 1);
  }
  if (lua_pcall(L, 1, 1, h) != LUA_OK) {
    fprintf(stderr, "%s: %s: %s\n", progname, cmd, lua_tostring(L, -1));
    return 1;
  }
  return (int)lua_tointeger(L, -1);
}

/* a fresh Lua state, or NULL after saying why */
static lua_State *new_state(void) {
  lua_State *L = luaL_newstate();
  if (!L) fprintf(stderr, "%s: cannot create a Lua state: not enough memory\n", progname);
  return L;
}

/* the edit distance between a and b (insertions, deletions,
** substitutions), at most 64 characters of each compared */
static int edit_distance(const char *a, const char *b) {
  int row[65];
  int na = (int)strlen(a), nb = (int)strlen(b);
  if (na > 64) na = 64;
  if (nb > 64) nb = 64;
  for (int j = 0; j <= nb; j++) row[j] = j;
  for (int i = 1; i <= na; i++) {
    int diag = row[0];
    row[0] = i;
    for (int j = 1; j <= nb; j++) {
      int up = row[j], d = diag + (a[i - 1] != b[j - 1]);
      if (up + 1 < d) d = up + 1;
      if (row[j - 1] + 1 < d) d = row[j - 1] + 1;
      diag = up;
      row[j] = d;
    }
  }
  return row[nb];
}

static int cmp_names(const void *a, const void *b) {
  return strcmp(*(const char *const *)a, *(const char *const *)b);
}

/* "no such file" for a protocol that is neither a file nor an installed
** one. A bare name: the installed protocols listed and the nearest
** named when it is close; a path: the nearest .lua file beside it. */
static void no_protocol(const char *name) {
  const char *p = host_prefix(), *slash = strrchr(name, '/');
  char dir[4096], *names[256];
  int n = 0;
  if (slash) snprintf(dir, sizeof dir, "%.*s", (int)(slash - name), name);
  else snprintf(dir, sizeof dir, "%s/share/tentacle/protocols", p ? p : "");
  DIR *d = slash || p ? opendir(slash == name ? "/" : dir) : NULL;
  for (struct dirent *e; d && n < 256 && (e = readdir(d));) {
    size_t k = strlen(e->d_name);
    if (k > 4 && !strcmp(e->d_name + k - 4, ".lua") && (names[n] = strdup(e->d_name))) {
      names[n][k - 4] = '\0';
      n++;
    }
  }
  if (d) closedir(d);
  qsort(names, (size_t)n, sizeof *names, cmp_names);
  char base[256];
  snprintf(base, sizeof base, "%s", slash ? slash + 1 : name);
  size_t k = strlen(base);
  if (k > 4 && !strcmp(base + k - 4, ".lua")) base[k - 4] = '\0';
  int best = -1, dist = 1 + (int)strlen(base) / 3;
  for (int i = 0; i < n; i++) {
    int e = edit_distance(base, names[i]);
    if (e < dist) best = i, dist = e;
  }
  fprintf(stderr, "%s: cannot open %s: no such file%s", progname, name,
          slash ? "" : ", and no installed protocol of that name");
  if (best >= 0 && slash) fprintf(stderr, " (did you mean '%s/%s.lua'?)", dir, names[best]);
  else if (best >= 0) fprintf(stderr, " (did you mean '%s'?)", names[best]);
  if (n && !slash) {
    fprintf(stderr, "; the installed protocols (%s):", dir);
    for (int i = 0; i < n; i++) fprintf(stderr, "%s %s", i ? "," : "", names[i]);
  }
  fputc('\n', stderr);
  for (int i = 0; i < n; i++) free(names[i]);
}

/* the protocol of the run in dir, from dir/params.json: its file as
** recorded when it exists, else the installed protocol of its name; into
** buf (n bytes), or NULL after saying why */
static const char *resume_protocol(const char *dir, char *buf, size_t n) {
  lua_State *L = new_state();
  if (!L) return NULL;
  luaL_openlibs(L);
  luaL_requiref(L, "tentacle", luaopen_tentacle, 0);
  lua_getfield(L, -1, "read_json");
  lua_pushfstring(L, "%s/params.json", dir);
  const char *found = NULL;
  if (lua_pcall(L, 1, 2, 0) != LUA_OK || !lua_istable(L, -2)) {
    const char *why = lua_tostring(L, -1);
    fprintf(stderr, "%s: cannot resume from '%s': %s\n", progname, dir,
            why ? why : "its params.json does not hold a JSON object");
  } else {
    struct stat st;
    lua_getfield(L, -2, "file");
    lua_getfield(L, -3, "protocol");
    const char *file = lua_tostring(L, -2), *proto = lua_tostring(L, -1);
    char inst[4096];
    if (file && stat(file, &st) == 0 && S_ISREG(st.st_mode)) {
      snprintf(buf, n, "%s", file);
      found = buf;
    } else if (proto && host_protocol(proto, inst, sizeof inst) != proto) {
      snprintf(buf, n, "%s", inst);
      found = buf;
    } else {
      fprintf(stderr,
              "%s: cannot resume from '%s': its protocol %s (%s) is neither a file here nor "
              "installed: give it, tentacle run PROTOCOL.lua resume=%s\n",
              progname, dir, proto ? proto : "?", file ? file : "no file recorded", dir);
    }
  }
  lua_close(L);
  return found;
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
    printf("tentacle %s (%s)\n", tt_version(), LUA_RELEASE);
    return 0;
  }
  if (!strcmp(cmd, "render") || !strcmp(cmd, "movie") || !strcmp(cmd, "plot") ||
      !strcmp(cmd, "report")) {
    lua_State *L = new_state();
    if (!L) return 1;
    int status = lua_cmd(L, cmd, argc - 2, argv + 2);
    lua_close(L);
    if (status == 2) usage(stderr);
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
  char path[4096];
  struct stat st;
  const char *script = host_protocol(argv[2], path, sizeof path);
  int first = 3; /* the arguments after the protocol */
  if (run && !strncmp(argv[2], "resume=", 7) && stat(argv[2], &st) != 0) {
    script = resume_protocol(argv[2] + 7, path, sizeof path); /* tentacle run resume=DIR */
    if (!script) return 1;
    first = 2;
  } else if (stat(script, &st) != 0) {
    no_protocol(argv[2]);
    return 1;
  }
  lua_State *L = new_state();
  if (!L) return 1;
  int status = host_run_script(L,
                               run      ? "run"
                               : params ? "params"
                                        : "check",
                               script, argc - first, argv + first, NULL, 0);
  lua_close(L);
  return status;
}
