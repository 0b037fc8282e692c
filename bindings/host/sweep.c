/*
** sweep.c: the host side of `tentacle sweep` (docs/sweep.md). The logic
** (grid, manifest, engines, status, merge, progress) is bindings/host/sweep.lua,
** compiled into the program as a string at build time; this file gives
** it what stock Lua lacks: checking and running a protocol in a fresh
** state, processes (spawn, wait, signal), sleeping, signal catching and a
** few file-system calls. They are a table `host` handed to the chunk,
** not part of the `tentacle` module.
*/
#define _GNU_SOURCE

#include "host.h"
#include "sweep.h"
#include "ltt.h"

#include <errno.h>
#include <fcntl.h>
#include <ftw.h>
#include <lauxlib.h>
#include <lualib.h>
#include <limits.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

extern const unsigned char tt_sweep_lua[];
extern const size_t tt_sweep_lua_size;

/* the first SIGINT / SIGTERM caught by host.catch's handler, and whether
** the terminal sent it */
static volatile sig_atomic_t caught_sig = 0, caught_tty = 0;

/* the strings of the list at idx, from slot first on, as a NULL-ended
** array in a userdata left on the stack; *n their count */
static char **string_list(lua_State *L, int idx, int first, int *n) {
  luaL_checktype(L, idx, LUA_TTABLE);
  lua_Integer len = (lua_Integer)lua_rawlen(L, idx);
  if (len > 100000) luaL_argerror(L, idx, "too many strings");
  char **v = lua_newuserdatauv(L, sizeof(char *) * (size_t)(len + first + 1), 0);
  for (lua_Integer i = 1; i <= len; i++) {
    lua_rawgeti(L, idx, i);
    if (lua_type(L, -1) != LUA_TSTRING)
      luaL_argerror(L, idx, lua_pushfstring(L, "entry %d is not a string", (int)i));
    v[first + i - 1] = (char *)lua_tostring(L, -1); /* anchored by the table */
    lua_pop(L, 1);
  }
  v[first + len] = NULL;
  *n = (int)len;
  return v;
}

/* host.check(script, args) -> true | false, message: the values checked
** as `tentacle check` does, in a fresh state (nothing is written) */
static int h_check(lua_State *L) {
  lua_settop(L, 2);
  const char *script = luaL_checkstring(L, 1);
  int n;
  char **args = string_list(L, 2, 0, &n);
  lua_State *L2 = luaL_newstate();
  if (!L2) return luaL_error(L, "cannot create a Lua state: not enough memory");
  char err[2048];
  err[0] = 0;
  int status = host_run_script(L2, "check", script, n, args, err, sizeof err);
  lua_close(L2);
  if (status == 0) {
    lua_pushboolean(L, 1);
    return 1;
  }
  lua_pushboolean(L, 0);
  lua_pushstring(L, err);
  return 2;
}

/* host.run(script, args, log) -> exit status: stdout and stderr appended
** to log, then the protocol run in a fresh state of this process (the
** task runner does nothing else afterwards) */
static int h_run(lua_State *L) {
  lua_settop(L, 3);
  const char *script = luaL_checkstring(L, 1);
  int n;
  char **args = string_list(L, 2, 0, &n);
  const char *log = luaL_checkstring(L, 3);
  int fd = open(log, O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) return luaL_error(L, "cannot open %s: %s", log, strerror(errno));
  fflush(stdout);
  fflush(stderr);
  if (dup2(fd, 1) < 0 || dup2(fd, 2) < 0) {
    int e = errno;
    close(fd);
    return luaL_error(L, "cannot redirect the output to %s: %s", log, strerror(e));
  }
  close(fd);
  lua_State *L2 = luaL_newstate();
  if (!L2) return luaL_error(L, "cannot create a Lua state: not enough memory");
  int status = host_run_script(L2, "run", script, n, args, NULL, 0);
  lua_close(L2);
  fflush(stdout);
  fflush(stderr);
  lua_pushinteger(L, status);
  return 1;
}

/* host.spawn(argv [, out]) -> pid | nil, message: argv[1] (searched in
** PATH) with the arguments, in this process group, stdout and stderr
** appended to out when given */
static int h_spawn(lua_State *L) {
  lua_settop(L, 2);
  int n;
  char **argv = string_list(L, 1, 0, &n);
  const char *out = luaL_optstring(L, 2, NULL);
  if (n < 1) return luaL_argerror(L, 1, "empty command");
  int fd = -1;
  if (out) {
    fd = open(out, O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (fd < 0) {
      lua_pushnil(L);
      lua_pushfstring(L, "cannot open %s: %s", out, strerror(errno));
      return 2;
    }
  }
  fflush(stdout);
  fflush(stderr);
  pid_t pid = fork();
  if (pid < 0) {
    int e = errno;
    if (fd >= 0) close(fd);
    lua_pushnil(L);
    lua_pushfstring(L, "cannot fork: %s", strerror(e));
    return 2;
  }
  if (pid == 0) {
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    if (fd >= 0) {
      dup2(fd, 1);
      dup2(fd, 2);
    }
    execvp(argv[0], argv);
    fprintf(stderr, "tentacle: sweep: cannot run %s: %s\n", argv[0], strerror(errno));
    _exit(127);
  }
  if (fd >= 0) close(fd);
  lua_pushinteger(L, pid);
  return 1;
}

/* host.wait(pid [, block]) -> exit status (128 + signal when killed), or
** nil while it runs (block false) */
static int h_wait(lua_State *L) {
  pid_t pid = (pid_t)luaL_checkinteger(L, 1);
  int block = lua_toboolean(L, 2);
  int st;
  pid_t r;
  do r = waitpid(pid, &st, block ? 0 : WNOHANG);
  while (r < 0 && errno == EINTR);
  if (r == 0) return 0;
  if (r < 0) return luaL_error(L, "waitpid %d: %s", (int)pid, strerror(errno));
  lua_pushinteger(L, WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st));
  return 1;
}

/* the start time of process pid (clock ticks since boot, from
** /proc/PID/stat) into buf, or 0 when there is no such live process (a
** zombie counts as gone) */
static int proc_start(pid_t pid, char *buf, size_t n) {
  char path[64], line[1024];
  snprintf(path, sizeof path, "/proc/%d/stat", (int)pid);
  FILE *f = fopen(path, "r");
  if (!f) return 0;
  size_t len = fread(line, 1, sizeof line - 1, f);
  fclose(f);
  line[len] = 0;
  char *p = strrchr(line, ')'); /* after the command name */
  if (!p || p[1] != ' ') return 0;
  p += 2;
  if (*p == 'Z' || *p == 'X') return 0;
  /* fields 3.. : state is 3, starttime is 22 */
  for (int field = 3; field < 22; field++) {
    p = strchr(p, ' ');
    if (!p) return 0;
    p++;
  }
  size_t k = strcspn(p, " ");
  if (k == 0 || k >= n) return 0;
  memcpy(buf, p, k);
  buf[k] = 0;
  return 1;
}

/* host.alive(pid [, start]) -> whether process pid lives (and, with
** start, started at that time: not another process with a reused pid) */
static int h_alive(lua_State *L) {
  pid_t pid = (pid_t)luaL_checkinteger(L, 1);
  const char *start = luaL_optstring(L, 2, NULL);
  char buf[64];
  int alive = pid > 0 && proc_start(pid, buf, sizeof buf);
  if (alive && start) alive = strcmp(buf, start) == 0;
  lua_pushboolean(L, alive);
  return 1;
}

/* host.pid() -> this process's id and its start time (see host.alive) */
static int h_pid(lua_State *L) {
  char buf[64];
  lua_pushinteger(L, (lua_Integer)getpid());
  if (proc_start(getpid(), buf, sizeof buf)) lua_pushstring(L, buf);
  else lua_pushnil(L);
  return 2;
}

/* host.signal(pid, "INT" | "TERM" | "KILL") -> true | nil, message */
static int h_signal(lua_State *L) {
  static const char *const names[] = {"INT", "TERM", "KILL", NULL};
  static const int sigs[] = {SIGINT, SIGTERM, SIGKILL};
  pid_t pid = (pid_t)luaL_checkinteger(L, 1);
  int k = luaL_checkoption(L, 2, NULL, names);
  if (pid <= 0) return luaL_argerror(L, 1, "pid must be positive");
  if (kill(pid, sigs[k]) != 0) {
    lua_pushnil(L);
    lua_pushstring(L, strerror(errno));
    return 2;
  }
  lua_pushboolean(L, 1);
  return 1;
}

/* host.sleep(seconds) */
static int h_sleep(lua_State *L) {
  double s = luaL_checknumber(L, 1);
  if (!(s >= 0 && s < 1e6)) return luaL_argerror(L, 1, "seconds must be in [0, 1e6)");
  struct timespec t = {(time_t)s, (long)((s - (double)(time_t)s) * 1e9)};
  while (nanosleep(&t, &t) != 0 && errno == EINTR) {
    if (caught_sig) break;
  }
  return 0;
}

/* host.now() -> seconds since the epoch (wall clock, fractional) */
static int h_now(lua_State *L) {
  struct timespec t;
  clock_gettime(CLOCK_REALTIME, &t);
  lua_pushnumber(L, (double)t.tv_sec + 1e-9 * (double)t.tv_nsec);
  return 1;
}

/* host.exe() -> the path of this program */
static int h_exe(lua_State *L) {
  char buf[PATH_MAX];
  ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return luaL_error(L, "cannot find this program's path: %s", strerror(errno));
  lua_pushlstring(L, buf, (size_t)n);
  return 1;
}

/* host.realpath(path) -> absolute path | nil, message */
static int h_realpath(lua_State *L) {
  const char *p = luaL_checkstring(L, 1);
  char *r = realpath(p, NULL);
  if (!r) {
    lua_pushnil(L);
    lua_pushfstring(L, "%s: %s", p, strerror(errno));
    return 2;
  }
  lua_pushstring(L, r);
  free(r);
  return 1;
}

/* host.hostname() */
static int h_hostname(lua_State *L) {
  char buf[256];
  if (gethostname(buf, sizeof buf) != 0) return luaL_error(L, "gethostname: %s", strerror(errno));
  buf[sizeof buf - 1] = 0;
  lua_pushstring(L, buf);
  return 1;
}

/* host.isdir(path) -> whether path is a directory */
static int h_isdir(lua_State *L) {
  struct stat st;
  lua_pushboolean(L, stat(luaL_checkstring(L, 1), &st) == 0 && S_ISDIR(st.st_mode));
  return 1;
}

/* host.clear(dir) -> true | nil, message: removes everything inside dir
** (not following symbolic links), keeps dir */
static int clear_errno;
static const char *clear_top;
static int clear_one(const char *path, const struct stat *st, int flag, struct FTW *f) {
  (void)st;
  (void)flag;
  if (f->level == 0) return 0;
  if (remove(path) != 0) {
    clear_errno = errno;
    clear_top = path;
    return 1;
  }
  return 0;
}
static int h_clear(lua_State *L) {
  const char *dir = luaL_checkstring(L, 1);
  clear_errno = 0;
  clear_top = NULL;
  int r = nftw(dir, clear_one, 16, FTW_DEPTH | FTW_PHYS);
  if (r != 0) {
    lua_pushnil(L);
    lua_pushfstring(L, "cannot empty %s: %s%s%s", dir, strerror(clear_errno ? clear_errno : errno),
                    clear_top ? " at " : "", clear_top ? clear_top : "");
    return 2;
  }
  lua_pushboolean(L, 1);
  return 1;
}

/* host.ncpu() -> processors online */
static int h_ncpu(lua_State *L) {
  long n = sysconf(_SC_NPROCESSORS_ONLN);
  lua_pushinteger(L, n > 0 ? n : 1);
  return 1;
}

/* host.orphan_signal(): SIGTERM to this process when its parent dies (a
** task whose engine was killed stops with a checkpoint) */
static int h_orphan_signal(lua_State *L) {
  pid_t parent = getppid();
  if (prctl(PR_SET_PDEATHSIG, SIGTERM) != 0) return luaL_error(L, "prctl: %s", strerror(errno));
  /* the parent died between the two calls (then no signal would come) */
  if (getppid() != parent) raise(SIGTERM);
  return 0;
}

/* host.catch(): SIGINT and SIGTERM set a flag instead of ending the
** sweep; host.caught() -> 0 or the first signal's name ("INT", "TERM")
** and whether it came from the terminal (the whole foreground group got
** it) */
static void on_caught(int sig, siginfo_t *si, void *ctx) {
  (void)ctx;
  if (!caught_sig) {
    caught_sig = sig;
    caught_tty = si && si->si_code == SI_KERNEL;
  }
}
static int h_catch(lua_State *L) {
  (void)L;
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_sigaction = on_caught;
  sa.sa_flags = SA_SIGINFO;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, NULL);
  sigaction(SIGTERM, &sa, NULL);
  return 0;
}
static int h_caught(lua_State *L) {
  if (!caught_sig) {
    lua_pushboolean(L, 0);
    return 1;
  }
  lua_pushstring(L, caught_sig == SIGINT ? "INT" : "TERM");
  lua_pushboolean(L, caught_tty);
  return 2;
}

/* host.isatty() -> whether stdout is a terminal */
static int h_isatty(lua_State *L) {
  lua_pushboolean(L, isatty(1));
  return 1;
}

static const luaL_Reg host_fns[] = {{"check", h_check},
                                    {"run", h_run},
                                    {"spawn", h_spawn},
                                    {"wait", h_wait},
                                    {"alive", h_alive},
                                    {"signal", h_signal},
                                    {"sleep", h_sleep},
                                    {"now", h_now},
                                    {"exe", h_exe},
                                    {"realpath", h_realpath},
                                    {"hostname", h_hostname},
                                    {"isdir", h_isdir},
                                    {"clear", h_clear},
                                    {"ncpu", h_ncpu},
                                    {"orphan_signal", h_orphan_signal},
                                    {"catch", h_catch},
                                    {"caught", h_caught},
                                    {"isatty", h_isatty},
                                    {"pid", h_pid},
                                    {NULL, NULL}};

static int traceback(lua_State *L) {
  const char *msg = lua_tostring(L, 1);
  if (!msg) msg = lua_pushfstring(L, "(error object is a %s value)", luaL_typename(L, 1));
  luaL_traceback(L, L, msg, 1);
  return 1;
}

int host_sweep(int argc, char **argv) {
  lua_State *L = luaL_newstate();
  if (!L) {
    fprintf(stderr, "tentacle: cannot create a Lua state: not enough memory\n");
    return 1;
  }
  luaL_openlibs(L);
  host_set_paths(L);
  luaL_requiref(L, "tentacle", luaopen_tentacle, 1);
  lua_pop(L, 1);
  lua_pushcfunction(L, traceback);
  int h = lua_gettop(L);
  if (luaL_loadbufferx(L, (const char *)tt_sweep_lua, tt_sweep_lua_size, "@sweep.lua", "t") !=
      LUA_OK) {
    fprintf(stderr, "tentacle: %s\n", lua_tostring(L, -1));
    lua_close(L);
    return 1;
  }
  luaL_newlib(L, host_fns);
  for (int i = 0; i < argc; i++) lua_pushstring(L, argv[i]);
  int status = 1;
  if (lua_pcall(L, argc + 1, 1, h) != LUA_OK) {
    fprintf(stderr, "tentacle: sweep: %s\n", lua_tostring(L, -1));
  } else {
    status = lua_isinteger(L, -1) ? (int)lua_tointeger(L, -1) : 0;
  }
  lua_close(L);
  return status;
}
