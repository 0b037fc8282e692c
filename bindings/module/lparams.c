/*
** lparams.c: protocol parameters, the run record and JSON. The policy is
** Lua, compiled in: lparams.lua (tentacle.params, tentacle.record,
** tentacle.run_info) and ljson.lua (tentacle.write_json, read_json; the
** text read by dkjson). This file keeps what the Lua standard library
** cannot do: mkdir -p, the fcntl lock on the run directory, finding and
** removing a run's outputs (readdir), the host's table, and raising an
** error the host prints as one line (tentacle.fatal).
*/
#define _POSIX_C_SOURCE 200809L

#include "ltt.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* the Lua parts, lparams.lua and ljson.lua as byte arrays (embed.cmake) */
extern const unsigned char tt_lparams_lua[], tt_ljson_lua[];
extern const size_t tt_lparams_lua_size, tt_ljson_lua_size;

static int stop_token; /* its address is the "listing done" error value */

/* raise the formatted message as it is: no "file:line:" of the Lua
** caller (lparams.lua), as tentacle.params' other messages */
static int raise_plain(lua_State *L, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  lua_pushvfstring(L, fmt, ap);
  va_end(ap);
  return lua_error(L);
}

/* mkdir -p; 0 on failure with errno set */
static int mkdir_p(const char *path) {
  char buf[4096];
  size_t n = strlen(path);
  if (n == 0 || n >= sizeof buf) {
    errno = ENAMETOOLONG;
    return 0;
  }
  memcpy(buf, path, n + 1);
  for (size_t i = 1; i <= n; i++) {
    if (buf[i] != '/' && buf[i] != '\0') continue;
    char c = buf[i];
    buf[i] = '\0';
    if (mkdir(buf, 0777) != 0 && errno != EEXIST) return 0;
    buf[i] = c;
  }
  struct stat st;
  if (stat(path, &st) != 0) return 0;
  if (!S_ISDIR(st.st_mode)) {
    errno = ENOTDIR;
    return 0;
  }
  return 1;
}

/*
** tentacle.mkdir(path) -> true, or nil and a message (like mkdir -p)
*/
static int l_mkdir(lua_State *L) {
  const char *path = luaL_checkstring(L, 1);
  if (!mkdir_p(path)) return luaL_fileresult(L, 0, path);
  lua_pushboolean(L, 1);
  return 1;
}

/* ---- the run directory: lock, and the outputs of a run in it ---- */

static int lock_fd = -1; /* the lock on the run directory, held until exit */

/* an exclusive fcntl lock on out/.lock (released by the system when the
** process ends, however it ends); raises naming the holder's pid */
static void lock_run_dir(lua_State *L, const char *out) {
  const char *path = lua_pushfstring(L, "%s/.lock", out);
  int fd = open(path, O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) raise_plain(L, "cannot create the lock file %s: %s", path, strerror(errno));
  struct flock fl;
  memset(&fl, 0, sizeof fl);
  fl.l_type = F_WRLCK;
  fl.l_whence = SEEK_SET;
  if (fcntl(fd, F_SETLK, &fl) != 0) {
    int e = errno;
    struct flock who = fl;
    long pid = fcntl(fd, F_GETLK, &who) == 0 && who.l_type != F_UNLCK ? (long)who.l_pid : -1;
    close(fd);
    if (e == EACCES || e == EAGAIN) {
      if (pid > 0)
        raise_plain(L,
                    "output directory '%s' is in use by another run (pid %d); wait for it "
                    "to end, or give another out=",
                    out, (int)pid);
      raise_plain(L,
                  "output directory '%s' is in use by another run; wait for it to end, or "
                  "give another out=",
                  out);
    }
    raise_plain(L, "cannot lock %s: %s", path, strerror(e));
  }
  char b[32];
  int n = snprintf(b, sizeof b, "%ld\n", (long)getpid());
  if (ftruncate(fd, 0) != 0 || write(fd, b, (size_t)n) != n) {
    int e = errno;
    close(fd);
    raise_plain(L, "cannot write the lock file %s: %s", path, strerror(e));
  }
  lock_fd = fd;
  lua_pop(L, 1);
}

/* the files a run writes into its directory (and *.tmp of each) */
static const char *const run_files[] = {"params.json",   "series.csv",    "checkpoint.tt",
                                        "summary.json",  "final.png",     "run.pvd",
                                        "calibrate.csv", "calibrate.png", NULL};

/* path = a/b (and suffix); 0 when it does not fit */
static int join(char *path, size_t n, const char *a, const char *b, const char *suffix) {
  int k = snprintf(path, n, "%s/%s%s", a, b, suffix);
  return k >= 0 && (size_t)k < n;
}

static int exists(const char *path) {
  struct stat sb;
  return stat(path, &sb) == 0;
}

/* NULL, or which file shows that dir holds a run */
static const char *holds_run(const char *dir) {
  static const char *const marks[] = {"params.json", "checkpoint.tt", "series.csv", "summary.json",
                                      NULL};
  char path[4096];
  for (int i = 0; marks[i]; i++) {
    if (!join(path, sizeof path, dir, marks[i], "")) continue;
    if (exists(path)) return marks[i];
  }
  return NULL;
}

static void remove_or_raise(lua_State *L, const char *path) {
  if (remove(path) != 0 && errno != ENOENT)
    raise_plain(L, "overwrite: cannot remove %s: %s", path, strerror(errno));
}

/* remove the outputs of a run in dir: run_files, frames/frame_*.vtu (and
** frames/ when that empties it), and with sub the same in each
** sub-directory that holds a run (calibrate's run-*); nothing else */
static void clear_run_dir(lua_State *L, const char *dir, int sub) {
  char path[4096];
  for (int i = 0; run_files[i]; i++) {
    if (!join(path, sizeof path, dir, run_files[i], "")) continue;
    remove_or_raise(L, path);
    if (!join(path, sizeof path, dir, run_files[i], ".tmp")) continue;
    remove_or_raise(L, path);
  }
  DIR *d = join(path, sizeof path, dir, "frames", "") ? opendir(path) : NULL;
  if (d) {
    struct dirent *e;
    while ((e = readdir(d))) {
      size_t n = strlen(e->d_name);
      if (strncmp(e->d_name, "frame_", 6) == 0 &&
          ((n > 4 && strcmp(e->d_name + n - 4, ".vtu") == 0) ||
           (n > 8 && strcmp(e->d_name + n - 8, ".vtu.tmp") == 0))) {
        if (!join(path, sizeof path, dir, "frames/", e->d_name)) continue;
        remove_or_raise(L, path);
      }
    }
    closedir(d);
    if (join(path, sizeof path, dir, "frames", "")) rmdir(path); /* only when empty */
  }
  if (!sub) return;
  d = opendir(dir);
  if (!d) return;
  struct dirent *e;
  while ((e = readdir(d))) {
    if (e->d_name[0] == '.' || strcmp(e->d_name, "frames") == 0) continue;
    if (!join(path, sizeof path, dir, e->d_name, "")) continue;
    struct stat sb;
    if (stat(path, &sb) != 0 || !S_ISDIR(sb.st_mode) || !holds_run(path)) continue;
    clear_run_dir(L, path, 0);
    rmdir(path); /* only when empty */
  }
  closedir(d);
}

/*
** tentacle.fatal(msg): raise msg (a string) as an error the host prints as
** one line, without a traceback: a condition of the run the user has to
** act on (a full disk, a refused resume), not a bug of the script
*/
static int l_fatal(lua_State *L) {
  luaL_checkstring(L, 1);
  lua_settop(L, 1);
  lua_pushvalue(L, 1);
  lua_setfield(L, LUA_REGISTRYINDEX, LTT_PLAIN);
  return lua_error(L);
}


/* ---- what lparams.lua calls (the table C) ---- */

/* C.host() -> the host's table {mode, script, args}, or nil without a host */
static int p_host(lua_State *L) {
  if (lua_getfield(L, LUA_REGISTRYINDEX, LTT_HOST) != LUA_TTABLE) lua_pushnil(L);
  return 1;
}

/* C.mkdir(path) -> true, or nil and the reason */
static int p_mkdir(lua_State *L) {
  if (!mkdir_p(luaL_checkstring(L, 1))) {
    lua_pushnil(L);
    lua_pushstring(L, strerror(errno));
    return 2;
  }
  lua_pushboolean(L, 1);
  return 1;
}

/* C.lock(out): lock out/.lock for the rest of the process (raises) */
static int p_lock(lua_State *L) {
  lock_run_dir(L, luaL_checkstring(L, 1));
  return 0;
}

/* C.holds_run(dir) -> the file showing that dir holds a run, or nil */
static int p_holds_run(lua_State *L) {
  const char *m = holds_run(luaL_checkstring(L, 1));
  if (m) lua_pushstring(L, m);
  else lua_pushnil(L);
  return 1;
}

/* C.clear_run_dir(dir): remove the outputs of the run in dir and in its
** sub-directories holding one (raises) */
static int p_clear_run_dir(lua_State *L) {
  clear_run_dir(L, luaL_checkstring(L, 1), 1);
  return 0;
}

/* load the embedded chunk (name for messages) and call it with nargs
** arguments from the stack, leaving its one result */
static void load_chunk(lua_State *L, const unsigned char *text, size_t n, const char *name,
                       int nargs) {
  if (luaL_loadbufferx(L, (const char *)text, n, name, "t") != LUA_OK) lua_error(L);
  lua_insert(L, -nargs - 1);
  lua_call(L, nargs, 1);
}

static const luaL_Reg funcs[] = {{"fatal", l_fatal}, {"mkdir", l_mkdir}, {NULL, NULL}};

void ltt_params_open(lua_State *L) {
  int mod = lua_gettop(L);
  luaL_setfuncs(L, funcs, 0);
  lua_pushlightuserdata(L, &stop_token);
  lua_setfield(L, LUA_REGISTRYINDEX, LTT_STOP);
  /* J = ljson.lua(): write_json, read_json */
  load_chunk(L, tt_ljson_lua, tt_ljson_lua_size, "=ljson.lua", 0);
  int j = lua_gettop(L);
  lua_getfield(L, j, "write_json");
  lua_setfield(L, mod, "write_json");
  lua_getfield(L, j, "read_json");
  lua_setfield(L, mod, "read_json");
  /* lparams.lua(C, J): params, record, run_info, record_parent */
  lua_createtable(L, 0, 8);
  static const luaL_Reg prim[] = {{"host", p_host},
                                  {"mkdir", p_mkdir},
                                  {"lock", p_lock},
                                  {"holds_run", p_holds_run},
                                  {"clear_run_dir", p_clear_run_dir},
                                  {"fatal", l_fatal},
                                  {NULL, NULL}};
  luaL_setfuncs(L, prim, 0);
  lua_pushlightuserdata(L, &stop_token);
  lua_setfield(L, -2, "stop");
  lua_pushstring(L, tt_version());
  lua_setfield(L, -2, "version");
  lua_pushvalue(L, j);
  load_chunk(L, tt_lparams_lua, tt_lparams_lua_size, "=lparams.lua", 2);
  static const char *const names[] = {"params", "record", "run_info", "record_parent", NULL};
  for (int i = 0; names[i]; i++) {
    lua_getfield(L, -1, names[i]);
    lua_setfield(L, mod, names[i]);
  }
  lua_settop(L, mod);
}
