/*
** lstage.c: the stage runner, sim:run: sweeps with an activity round after
** each, Lua called back only between sweeps (each time through one
** protected call with a traceback), stopping between sweeps on SIGINT /
** SIGTERM (the flag ltt_interrupt); and tentacle.interrupted.
*/
#define _POSIX_C_SOURCE 200809L

#include "lstage.h"

#include "lopt.h"
#include "lsim.h"

#include <math.h>
#include <signal.h>
#include <string.h>
#include <time.h>

#define check_sim ltt_sim_check

volatile int ltt_interrupt = 0;


#define MAX_HOOKS 16

static void on_signal(int sig) {
  if (ltt_interrupt) { /* second signal: give up at once */
    signal(sig, SIG_DFL);
    raise(sig);
    return;
  }
  ltt_interrupt = 1;
}

/* message handler: append a traceback (once) */
static int traceback(lua_State *L) {
  const char *msg = lua_tostring(L, 1);
  if (!msg) {
    if (luaL_callmeta(L, 1, "__tostring") && lua_type(L, -1) == LUA_TSTRING) return 1;
    msg = lua_pushfstring(L, "(error object is a %s value)", luaL_typename(L, 1));
  }
  luaL_traceback(L, L, msg, 1);
  return 1;
}

typedef struct stage {
  long sweeps;
  long start; /* sweeps of the stage already done (resume) */
  double w[TT_NMOVE];
  int activity;
  int nhooks;
  long every[MAX_HOOKS]; /* 0 for a hook on the clock */
  double seconds[MAX_HOOKS];
  double due[MAX_HOOKS]; /* clock hooks: next call at this time */
  int fn[MAX_HOOKS];     /* stack slots of the callbacks */
} stage;

typedef struct saved {
  double w[TT_NMOVE];
  struct sigaction sint, sterm;
} saved;

/* wall-clock seconds (monotonic) */
static double now_seconds(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static void stage_end(ltt_sim *u, saved *sv) {
  tt_sim_set_weights(u->s, sv->w);
  sigaction(SIGINT, &sv->sint, NULL);
  sigaction(SIGTERM, &sv->sterm, NULL);
  u->running = 0;
}

/* hook i of the "hooks" list (table at h) into st */
static void parse_hook(lua_State *L, int h, lua_Integer i, stage *st) {
  static const char *const hook_keys[] = {"every", "seconds", "fn", NULL};
  if (!lua_istable(L, h))
    luaL_argerror(L, 2, lua_pushfstring(L, "hook %I: table {every= | seconds=, fn=} expected", i));
  lua_pushnil(L);
  while (lua_next(L, h)) {
    lua_pop(L, 1);
    const char *k = lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : NULL;
    int ok = 0;
    for (int j = 0; k && hook_keys[j]; j++) ok |= strcmp(k, hook_keys[j]) == 0;
    if (!ok)
      luaL_argerror(
          L, 2,
          lua_pushfstring(L, "hook %I: unknown option '%s'", i, k ? k : luaL_typename(L, -1)));
  }
  int has_every = lua_getfield(L, h, "every") != LUA_TNIL;
  int has_seconds = lua_getfield(L, h, "seconds") != LUA_TNIL;
  if (has_every == has_seconds)
    luaL_argerror(L, 2, lua_pushfstring(L, "hook %I: give 'every' or 'seconds' (one of them)", i));
  long ev = 0;
  double sec = 0;
  if (has_every) {
    int isint;
    lua_Integer x = lua_tointegerx(L, -2, &isint);
    if (!isint || x < 1)
      luaL_argerror(L, 2, lua_pushfstring(L, "hook %I: 'every' must be an integer in [1, inf)", i));
    ev = (long)x;
  } else {
    sec = lua_tonumber(L, -1);
    if (lua_type(L, -1) != LUA_TNUMBER || !(sec > 0) || !isfinite(sec))
      luaL_argerror(L, 2, lua_pushfstring(L, "hook %I: 'seconds' must be a number in (0, inf)", i));
  }
  lua_pop(L, 2);
  if (lua_getfield(L, h, "fn") != LUA_TFUNCTION)
    luaL_argerror(L, 2, lua_pushfstring(L, "hook %I: 'fn' must be a function", i));
  lua_replace(L, h); /* the function takes the hook table's slot */
  st->every[st->nhooks] = ev;
  st->seconds[st->nhooks] = sec;
  st->fn[st->nhooks++] = h;
}

/*
** sim:run{sweeps = K, start = 0, moves = {shift, rotate, flip}, activity
** = bool, every = M, sample = fn, hooks = {{every = M2 | seconds = T, fn
** = fn2}, ...}} -> k, interrupted. Sweeps start+1 .. K of a stage of K
** sweeps (start > 0 continues a stage from a checkpoint) with the move
** mix (weights as in sim:set, for this stage only), an activity round
** after each sweep (default: on when the sim has an activity), fn(sim,
** k) after every sweep k of the stage with k % M == 0, each hook
** likewise, or after the first sweep ending T wall-clock seconds after
** the stage began or the hook was last called. Each call is one
** protected call with a traceback; an error in it ends the stage and is
** raised again. A callback returning false ends the stage early. k is
** the stage's position reached (sweeps of the stage done, start
** included). SIGINT / SIGTERM end the stage between sweeps (interrupted
** = true); the flag stays set, so later stages return at once.
*/
static int sim_run(lua_State *L) {
  static const char *const keys[] = {"sweeps", "start",  "moves", "activity",
                                     "every",  "sample", "hooks", NULL};
  ltt_sim *u = check_sim(L, 1);
  tt_sim *s = u->s;
  if (u->running) return luaL_error(L, "run: this sim is already running a stage");
  ltt_sim_unlocked(L, u, "run");
  ltt_opt_keys(L, 2, keys);
  lua_settop(L, 2);
  stage st;
  if (!ltt_opt_has(L, 2, "sweeps")) return luaL_argerror(L, 2, "option 'sweeps' is required");
  st.sweeps = (long)ltt_opt_integer(L, 2, "sweeps", 0, 0, LUA_MAXINTEGER);
  st.start = (long)ltt_opt_integer(L, 2, "start", 0, 0, st.sweeps);
  tt_sim_get_weights(s, st.w);
  ltt_opt_moves(L, 2, st.w);
  st.activity = ltt_opt_boolean(L, 2, "activity", tt_activity_size(s) > 0);
  if (st.activity && !tt_activity_size(s))
    return luaL_argerror(L, 2, "option 'activity': no activity (set one up with sim:activity)");
  st.nhooks = 0;
  lua_pushcfunction(L, traceback); /* slot 3 */
  int has_every = ltt_opt_has(L, 2, "every");
  if (lua_getfield(L, 2, "sample") != LUA_TNIL) {
    if (!lua_isfunction(L, -1))
      return luaL_argerror(
          L, 2,
          lua_pushfstring(L, "option 'sample': function expected, got %s", luaL_typename(L, -1)));
    if (!has_every) return luaL_argerror(L, 2, "option 'sample' needs 'every'");
    st.every[0] = (long)ltt_opt_integer(L, 2, "every", 1, 1, LUA_MAXINTEGER);
    st.seconds[0] = 0;
    st.fn[0] = lua_gettop(L);
    st.nhooks = 1;
  } else {
    lua_pop(L, 1);
    if (has_every) return luaL_argerror(L, 2, "option 'every' needs 'sample'");
  }
  if (lua_getfield(L, 2, "hooks") != LUA_TNIL) {
    int ht = lua_gettop(L);
    if (!lua_istable(L, ht))
      return luaL_argerror(
          L, 2, lua_pushfstring(L, "option 'hooks': table expected, got %s", luaL_typename(L, ht)));
    lua_Integer nh = (lua_Integer)lua_rawlen(L, ht);
    if (nh > MAX_HOOKS - 1)
      return luaL_argerror(L, 2, lua_pushfstring(L, "at most %d hooks", MAX_HOOKS - 1));
    for (lua_Integer i = 1; i <= nh; i++) {
      lua_rawgeti(L, ht, i);
      parse_hook(L, lua_gettop(L), i, &st);
    }
  } else {
    lua_pop(L, 1);
  }

  saved sv;
  tt_sim_get_weights(s, sv.w);
  memcpy(u->wout, sv.w, sizeof sv.w);
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, &sv.sint);
  sigaction(SIGTERM, &sa, &sv.sterm);
  tt_sim_set_weights(s, st.w);
  u->running = 1;

  double t0 = now_seconds();
  for (int h = 0; h < st.nhooks; h++) st.due[h] = t0 + st.seconds[h];
  long done = st.start;
  int stop = 0;
  while (done < st.sweeps && !stop) {
    if (tt_sim_run(s, 1, st.activity ? 0 : TT_RUN_NO_SWITCH, &ltt_interrupt) == 0) break;
    done++;
    double t = -1;
    for (int h = 0; h < st.nhooks && !stop; h++) {
      if (st.every[h]) {
        if (done % st.every[h]) continue;
      } else {
        if (t < 0) t = now_seconds();
        if (t < st.due[h]) continue;
        st.due[h] = t + st.seconds[h];
      }
      lua_pushvalue(L, st.fn[h]);
      lua_pushvalue(L, 1);
      lua_pushinteger(L, done);
      if (lua_pcall(L, 2, 1, 3) != LUA_OK) {
        stage_end(u, &sv);
        return lua_error(L);
      }
      stop = lua_isboolean(L, -1) && !lua_toboolean(L, -1);
      lua_pop(L, 1);
    }
  }
  stage_end(u, &sv);
  lua_pushinteger(L, done);
  lua_pushboolean(L, ltt_interrupt != 0);
  return 2;
}

/*
** tentacle.interrupted() -> whether SIGINT / SIGTERM arrived during a stage
*/
static int l_interrupted(lua_State *L) {
  lua_pushboolean(L, ltt_interrupt != 0);
  return 1;
}

const luaL_Reg ltt_stage_methods[] = {{"run", sim_run}, {NULL, NULL}};

const luaL_Reg ltt_stage_funcs[] = {{"interrupted", l_interrupted}, {NULL, NULL}};
