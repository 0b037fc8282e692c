/*
** lparams.c: protocol parameters and the run record. A protocol declares
** its parameters once with tentacle.params{...}; the values come from
** name=value arguments (the host's, or stock lua's global `arg`), are
** type- and range-checked by name, and are written with the seed, the
** version and the protocol file to <out>/params.json before anything
** runs. `tentacle params FILE` lists the declarations instead of running.
** Also a small JSON writer for the records of a run.
*/
#define _POSIX_C_SOURCE 200809L

#include "ltt.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#define REC "tentacle.record"  /* registry: the run record table */
#define IDENT "tentacle.identity"  /* registry: the run's identity (run_info) */

static int stop_token;  /* its address is the "listing done" error value */
static int absent_token;  /* tentacle.record's undo: the key was absent */

/* ====================================================================== */
/* JSON                                                                    */

static void json_string(FILE *f, const char *s, size_t n) {
  fputc('"', f);
  for (size_t i = 0; i < n; i++) {
    unsigned char c = (unsigned char)s[i];
    if (c == '"' || c == '\\') fprintf(f, "\\%c", c);
    else if (c == '\n') fputs("\\n", f);
    else if (c == '\t') fputs("\\t", f);
    else if (c < 0x20) fprintf(f, "\\u%04x", c);
    else fputc(c, f);
  }
  fputc('"', f);
}

static int key_less(lua_State *L, int a, int b) {
  return lua_compare(L, a, b, LUA_OPLT);
}

static void json_value(lua_State *L, FILE *f, int idx, int depth);
static void json_table_body(lua_State *L, FILE *f, int idx, int depth);

/* tables nest at most this deep (the outermost is level 1); the encoder
** runs protected with the table of those being encoded at this index */
#define JSON_MAX_DEPTH 64
#define JSON_SEEN 3

/* the table at idx: an array if its keys are exactly 1..n (n > 0), else
** an object with its string keys sorted */
static void json_table(lua_State *L, FILE *f, int idx, int depth) {
  if (depth >= JSON_MAX_DEPTH)
    luaL_error(L, "json: tables nested too deeply (at most %d levels)", JSON_MAX_DEPTH);
  if (!lua_checkstack(L, 8)) luaL_error(L, "json: out of stack space");
  lua_pushvalue(L, idx);
  if (lua_rawget(L, JSON_SEEN) != LUA_TNIL)
    luaL_error(L, "json: a table contains itself (a cycle cannot be encoded)");
  lua_pop(L, 1);
  lua_pushvalue(L, idx);
  lua_pushboolean(L, 1);
  lua_rawset(L, JSON_SEEN);
  json_table_body(L, f, idx, depth);
  lua_pushvalue(L, idx);  /* shared (not cyclic) tables may appear again */
  lua_pushnil(L);
  lua_rawset(L, JSON_SEEN);
}

static void json_table_body(lua_State *L, FILE *f, int idx, int depth) {
  lua_Integer n = (lua_Integer)lua_rawlen(L, idx), keys = 0;
  lua_pushnil(L);
  while (lua_next(L, idx)) { keys++; lua_pop(L, 1); }
  if (keys == 0 && luaL_getmetafield(L, idx, "__json") != LUA_TNIL) {  /* a marked list */
    int list = lua_type(L, -1) == LUA_TSTRING && strcmp(lua_tostring(L, -1), "array") == 0;
    lua_pop(L, 1);
    if (list) { fputs("[]", f); return; }
  }
  if (n > 0 && keys == n) {
    fputc('[', f);
    for (lua_Integer i = 1; i <= n; i++) {
      if (i > 1) fputs(", ", f);
      lua_rawgeti(L, idx, i);
      json_value(L, f, lua_gettop(L), depth + 1);
      lua_pop(L, 1);
    }
    fputc(']', f);
    return;
  }
  /* sorted string keys */
  lua_createtable(L, (int)keys, 0);
  int kt = lua_gettop(L);
  lua_Integer nk = 0;
  lua_pushnil(L);
  while (lua_next(L, idx)) {
    lua_pop(L, 1);
    if (lua_type(L, -1) != LUA_TSTRING) luaL_error(L, "json: object keys must be strings");
    lua_pushvalue(L, -1);
    lua_rawseti(L, kt, ++nk);
  }
  for (lua_Integer i = 2; i <= nk; i++)  /* insertion sort */
    for (lua_Integer j = i; j > 1; j--) {
      lua_rawgeti(L, kt, j);
      lua_rawgeti(L, kt, j - 1);
      int less = key_less(L, -2, -1);
      if (!less) { lua_pop(L, 2); break; }
      lua_rawseti(L, kt, j);
      lua_rawseti(L, kt, j - 1);
    }
  fputc('{', f);
  for (lua_Integer i = 1; i <= nk; i++) {
    fprintf(f, "%s\n%*s", i > 1 ? "," : "", 2 * (depth + 1), "");
    lua_rawgeti(L, kt, i);
    size_t len;
    const char *k = lua_tolstring(L, -1, &len);
    json_string(f, k, len);
    fputs(": ", f);
    lua_rawget(L, idx);
    json_value(L, f, lua_gettop(L), depth + 1);
    lua_pop(L, 1);
  }
  if (nk) fprintf(f, "\n%*s}", 2 * depth, "");
  else fputc('}', f);
  lua_pop(L, 1);
}

static void json_value(lua_State *L, FILE *f, int idx, int depth) {
  switch (lua_type(L, idx)) {
    case LUA_TNIL: fputs("null", f); break;
    case LUA_TBOOLEAN: fputs(lua_toboolean(L, idx) ? "true" : "false", f); break;
    case LUA_TNUMBER:
      if (lua_isinteger(L, idx)) fprintf(f, LUA_INTEGER_FMT, lua_tointeger(L, idx));
      else {
        double x = lua_tonumber(L, idx);
        if (isfinite(x)) {  /* a float stays a float: 10.0, not 10 */
          char b[40];
          snprintf(b, sizeof b, "%.17g", x);
          fputs(b, f);
          if (!strpbrk(b, ".en")) fputs(".0", f);
        } else {
          fputs("null", f);
        }
      }
      break;
    case LUA_TSTRING: {
      size_t n;
      const char *s = lua_tolstring(L, idx, &n);
      json_string(f, s, n);
      break;
    }
    case LUA_TTABLE: json_table(L, f, idx, depth); break;
    default: luaL_error(L, "json: cannot encode a %s value", luaL_typename(L, idx));
  }
}

/* json_encode(f, value): value into the FILE f (protected; slot 3 the
** tables being encoded, for the cycle check) */
static int json_encode(lua_State *L) {
  FILE *f = lua_touserdata(L, 1);
  lua_settop(L, 2);
  lua_newtable(L);  /* JSON_SEEN */
  json_value(L, f, 2, 0);
  return 0;
}

/* write the value at idx to path through path.tmp and a rename; on
** failure returns 0 with errno set; a value JSON cannot hold (a
** function, a cycle, more than JSON_MAX_DEPTH levels) raises, leaving
** neither path.tmp nor a changed path */
static int json_write(lua_State *L, const char *path, int idx) {
  idx = lua_absindex(L, idx);
  const char *tmp = lua_pushfstring(L, "%s.tmp", path);
  FILE *f = fopen(tmp, "w");
  if (!f) { lua_pop(L, 1); return 0; }
  lua_pushcfunction(L, json_encode);
  lua_pushlightuserdata(L, f);
  lua_pushvalue(L, idx);
  if (lua_pcall(L, 2, 0, 0) != LUA_OK) {  /* a value JSON cannot hold */
    fclose(f);
    remove(tmp);
    lua_remove(L, -2);  /* tmp */
    lua_error(L);
  }
  fputc('\n', f);
  int ok = !ferror(f);
  ok &= fclose(f) == 0;
  ok = ok && rename(tmp, path) == 0;
  lua_pop(L, 1);
  return ok;
}

/*
** tentacle.write_json(path, value) -> true, or nil and a message. Tables
** with keys 1..n become arrays, others objects with sorted keys;
** floats are written with 17 digits (an integral one as 10.0, so
** read_json gives back the same Lua type), non-finite numbers null. Written to path.tmp, then renamed.
** An empty table is {} unless its metatable has __json = "array" ([]).
** Raises for a value JSON cannot hold: a function or userdata, a table
** containing itself, or tables nested more than 64 levels deep.
*/
static int l_write_json(lua_State *L) {
  const char *path = luaL_checkstring(L, 1);
  luaL_checkany(L, 2);
  if (!json_write(L, path, 2)) return luaL_fileresult(L, 0, path);
  lua_pushboolean(L, 1);
  return 1;
}

/* reading back what json_write writes (and any plain JSON): a recursive
** descent over the whole text, values pushed as Lua values (objects and
** arrays as tables, null as nil, numbers without fraction or exponent as
** integers when they fit) */
typedef struct jreader {
  const char *p, *end;
  const char *err;  /* first error, or NULL */
} jreader;

static void jr_space(jreader *r) {
  while (r->p < r->end && (*r->p == ' ' || *r->p == '\n' || *r->p == '\r' || *r->p == '\t'))
    r->p++;
}

static int jr_fail(jreader *r, const char *what) {
  if (!r->err) r->err = what;
  return 0;
}

static int jr_value(lua_State *L, jreader *r, int depth);

static int jr_string(lua_State *L, jreader *r) {
  luaL_Buffer b;
  r->p++;  /* the opening quote */
  luaL_buffinit(L, &b);
  while (r->p < r->end && *r->p != '"') {
    char c = *r->p++;
    if ((unsigned char)c < 0x20) return jr_fail(r, "control character in a string");
    if (c != '\\') { luaL_addchar(&b, c); continue; }
    if (r->p >= r->end) break;
    c = *r->p++;
    switch (c) {
      case '"': case '\\': case '/': luaL_addchar(&b, c); break;
      case 'b': luaL_addchar(&b, '\b'); break;
      case 'f': luaL_addchar(&b, '\f'); break;
      case 'n': luaL_addchar(&b, '\n'); break;
      case 'r': luaL_addchar(&b, '\r'); break;
      case 't': luaL_addchar(&b, '\t'); break;
      case 'u': {
        unsigned cp = 0;
        for (int i = 0; i < 4; i++, r->p++) {
          if (r->p >= r->end) return jr_fail(r, "truncated \\u escape");
          char h = *r->p;
          cp = cp * 16 + (unsigned)(h >= '0' && h <= '9' ? h - '0'
                                    : h >= 'a' && h <= 'f' ? h - 'a' + 10
                                    : h >= 'A' && h <= 'F' ? h - 'A' + 10 : 99);
          if (cp > 0xffff) return jr_fail(r, "bad \\u escape");
        }
        char u8[4];
        int n = 0;
        if (cp < 0x80) u8[n++] = (char)cp;
        else if (cp < 0x800) { u8[n++] = (char)(0xc0 | cp >> 6); u8[n++] = (char)(0x80 | (cp & 63)); }
        else {
          u8[n++] = (char)(0xe0 | cp >> 12);
          u8[n++] = (char)(0x80 | ((cp >> 6) & 63));
          u8[n++] = (char)(0x80 | (cp & 63));
        }
        luaL_addlstring(&b, u8, (size_t)n);
        break;
      }
      default: return jr_fail(r, "bad escape in a string");
    }
  }
  if (r->p >= r->end) return jr_fail(r, "unterminated string");
  r->p++;
  luaL_pushresult(&b);
  return 1;
}

static int jr_number(lua_State *L, jreader *r) {
  const char *q = r->p;
  int integral = 1;
  if (q < r->end && *q == '-') q++;
  while (q < r->end && ((*q >= '0' && *q <= '9') || *q == '.' || *q == 'e' || *q == 'E' ||
                        *q == '+' || *q == '-')) {
    if (*q == '.' || *q == 'e' || *q == 'E') integral = 0;
    q++;
  }
  char buf[64];
  size_t n = (size_t)(q - r->p);
  if (n == 0 || n >= sizeof buf) return jr_fail(r, "bad number");
  memcpy(buf, r->p, n);
  buf[n] = '\0';
  if (!integral) {  /* "1.0" must stay a float for lua_stringtonumber */
    if (!lua_stringtonumber(L, buf)) return jr_fail(r, "bad number");
    if (lua_isinteger(L, -1)) { lua_Number x = (lua_Number)lua_tointeger(L, -1); lua_pop(L, 1); lua_pushnumber(L, x); }
  } else if (!lua_stringtonumber(L, buf)) {
    return jr_fail(r, "bad number");
  }
  r->p = q;
  return 1;
}

static int jr_word(jreader *r, const char *w) {
  size_t n = strlen(w);
  if ((size_t)(r->end - r->p) < n || memcmp(r->p, w, n)) return 0;
  r->p += n;
  return 1;
}

static int jr_value(lua_State *L, jreader *r, int depth) {
  if (depth > 64) return jr_fail(r, "nested too deeply");
  if (!lua_checkstack(L, 4)) return jr_fail(r, "nested too deeply");
  jr_space(r);
  if (r->p >= r->end) return jr_fail(r, "unexpected end of the text");
  char c = *r->p;
  if (c == '"') return jr_string(L, r);
  if (c == '-' || (c >= '0' && c <= '9')) return jr_number(L, r);
  if (jr_word(r, "true")) { lua_pushboolean(L, 1); return 1; }
  if (jr_word(r, "false")) { lua_pushboolean(L, 0); return 1; }
  if (jr_word(r, "null")) { lua_pushnil(L); return 1; }
  if (c == '[') {
    r->p++;
    lua_newtable(L);
    jr_space(r);
    if (r->p < r->end && *r->p == ']') { r->p++; return 1; }
    for (lua_Integer i = 1;; i++) {
      if (!jr_value(L, r, depth + 1)) return 0;
      lua_rawseti(L, -2, i);
      jr_space(r);
      if (r->p < r->end && *r->p == ',') { r->p++; continue; }
      if (r->p < r->end && *r->p == ']') { r->p++; return 1; }
      return jr_fail(r, "expected ',' or ']' in an array");
    }
  }
  if (c == '{') {
    r->p++;
    lua_newtable(L);
    jr_space(r);
    if (r->p < r->end && *r->p == '}') { r->p++; return 1; }
    for (;;) {
      jr_space(r);
      if (r->p >= r->end || *r->p != '"') return jr_fail(r, "expected a string key");
      if (!jr_string(L, r)) return 0;
      jr_space(r);
      if (r->p >= r->end || *r->p != ':') return jr_fail(r, "expected ':' after a key");
      r->p++;
      if (!jr_value(L, r, depth + 1)) return 0;
      lua_rawset(L, -3);
      jr_space(r);
      if (r->p < r->end && *r->p == ',') { r->p++; continue; }
      if (r->p < r->end && *r->p == '}') { r->p++; return 1; }
      return jr_fail(r, "expected ',' or '}' in an object");
    }
  }
  return jr_fail(r, "unexpected character");
}

/* read the JSON file at path onto the stack; 0 with a message pushed
** instead on failure */
static int json_read(lua_State *L, const char *path) {
  FILE *f = fopen(path, "rb");
  if (!f) { lua_pushfstring(L, "%s: %s", path, strerror(errno)); return 0; }
  luaL_Buffer b;
  luaL_buffinit(L, &b);
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, f)) > 0) luaL_addlstring(&b, buf, n);
  int bad = ferror(f);
  fclose(f);
  luaL_pushresult(&b);
  if (bad) { lua_pop(L, 1); lua_pushfstring(L, "%s: read failed", path); return 0; }
  size_t len;
  const char *text = lua_tolstring(L, -1, &len);
  jreader r = {text, text + len, NULL};
  int top = lua_gettop(L);
  int ok = jr_value(L, &r, 0);
  if (ok) { jr_space(&r); if (r.p != r.end) ok = jr_fail(&r, "text after the value"); }
  if (!ok) {
    lua_settop(L, top - 1);
    lua_pushfstring(L, "%s: not valid JSON (%s at byte %d)", path, r.err,
                    (int)(r.p - text));
    return 0;
  }
  lua_remove(L, top);  /* the text */
  return 1;
}

/*
** tentacle.read_json(path) -> value, or nil and a message: objects and
** arrays become tables, null nil, integral numbers integers
*/
static int l_read_json(lua_State *L) {
  const char *path = luaL_checkstring(L, 1);
  if (!json_read(L, path)) { lua_pushnil(L); lua_insert(L, -2); return 2; }
  return 1;
}

/* ====================================================================== */
/* directories                                                             */

/* mkdir -p; 0 on failure with errno set */
static int mkdir_p(const char *path) {
  char buf[4096];
  size_t n = strlen(path);
  if (n == 0 || n >= sizeof buf) { errno = ENAMETOOLONG; return 0; }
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
  if (!S_ISDIR(st.st_mode)) { errno = ENOTDIR; return 0; }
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

/* ====================================================================== */
/* declarations                                                            */

/* parameters every protocol gets (sdefault is a format taking the protocol
** name; idefault the default of integers and booleans) */
typedef struct implicit {
  const char *name, *type, *sdefault, *unit, *doc;
  lua_Integer idefault, min, max;
  int runtime;
} implicit;

static const implicit implicits[] = {
  {"seed", "integer", NULL, "1", "seed of the random generator", 1, 0, 4294967295LL, 0},
  {"out", "string", "out/%s", "path", "output directory", 0, 0, 0, 0},
  {"quiet", "boolean", NULL, "", "no progress lines", 0, 0, 0, 1},
  {NULL, NULL, NULL, NULL, NULL, 0, 0, 0, 0},
};

static const char *const type_names[] = {"number", "integer", "string", "boolean", NULL};
enum { P_NUMBER, P_INTEGER, P_STRING, P_BOOLEAN };

/* the host table's field k (a string), or NULL without a host */
static const char *host_field(lua_State *L, const char *k) {
  const char *r = NULL;
  if (lua_getfield(L, LUA_REGISTRYINDEX, LTT_HOST) == LUA_TTABLE) {
    lua_getfield(L, -1, k);
    r = lua_tostring(L, -1);
    lua_pop(L, 1);
  }
  lua_pop(L, 1);
  return r;  /* the host table anchors the string */
}

/* push the command-line arguments (a list of strings): the host's, or
** stock lua's global arg[1..n] */
static void push_args(lua_State *L) {
  if (lua_getfield(L, LUA_REGISTRYINDEX, LTT_HOST) == LUA_TTABLE) {
    lua_getfield(L, -1, "args");
    lua_remove(L, -2);
    if (lua_istable(L, -1)) return;
    lua_pop(L, 1);
  } else {
    lua_pop(L, 1);
  }
  lua_newtable(L);
  if (lua_getglobal(L, "arg") == LUA_TTABLE) {
    for (lua_Integer i = 1;; i++) {
      if (lua_rawgeti(L, -1, i) != LUA_TSTRING) { lua_pop(L, 1); break; }
      lua_rawseti(L, -3, i);
    }
  }
  lua_pop(L, 1);
}

/* the script path: the host's, or arg[0] */
static const char *script_path(lua_State *L) {
  const char *p = host_field(L, "script");
  if (p) return p;
  const char *r = "?";
  if (lua_getglobal(L, "arg") == LUA_TTABLE && lua_rawgeti(L, -1, 0) == LUA_TSTRING) {
    lua_pushvalue(L, -1);
    lua_setfield(L, LUA_REGISTRYINDEX, "tentacle.script");
    r = lua_tostring(L, -1);
  }
  lua_pop(L, 2);
  return r;
}

/* the value at idx as text into a new string on the stack */
static const char *value_text(lua_State *L, int idx) {
  if (lua_isnil(L, idx)) return lua_pushliteral(L, "-");
  return luaL_tolstring(L, idx, NULL);
}

/* check value at vi against declaration table d (at di); raise naming
** the parameter; what is "default" or "value" */
/* 1 if x and y print the same (ltt_push_num: 14 digits) */
static int same_text(lua_State *L, double x, double y) {
  const char *a = ltt_push_num(L, x), *b = ltt_push_num(L, y);
  int same = strcmp(a, b) == 0;
  lua_pop(L, 2);
  return same;
}

/* the value at vi against the declaration at di; the error starts with
** ctx. A number outside an inclusive bound by less than the 14 digits
** the bounds are printed with (pi as 3.1415926535898) is the bound. */
static void check_range(lua_State *L, int di, int vi, const char *name, int type,
                        const char *ctx) {
  if (type == P_NUMBER || type == P_INTEGER) {
    double x = lua_tonumber(L, vi);
    if (!isfinite(x)) luaL_error(L, "%sparameter '%s' must be finite", ctx, name);
    lua_getfield(L, di, "min");
    lua_getfield(L, di, "max");
    lua_getfield(L, di, "above");
    int hmin = !lua_isnil(L, -3), hmax = !lua_isnil(L, -2), habove = !lua_isnil(L, -1);
    double lo = hmin ? lua_tonumber(L, -3) : habove ? lua_tonumber(L, -1) : -HUGE_VAL;
    double hi = hmax ? lua_tonumber(L, -2) : HUGE_VAL;
    lua_pop(L, 3);
    if (type == P_NUMBER && ((hmax && x > hi && same_text(L, x, hi)) ||
                             (hmin && x < lo && same_text(L, x, lo)))) {
      x = x > hi ? hi : lo;
      lua_pushnumber(L, x);
      lua_replace(L, vi);
    }
    int bad = (hmin && x < lo) || (hmax && x > hi) || (habove && !(x > lo));
    if (bad) {
      const char *a = isinf(lo) ? "-inf" : ltt_push_num(L, lo);
      const char *b = isinf(hi) ? "inf" : ltt_push_num(L, hi);
      luaL_error(L, "%sparameter '%s' must be in %s%s, %s], got %s", ctx, name,
                 habove ? "(" : "[", a, b, ltt_push_num(L, x));
    }
  } else if (type == P_STRING) {
    if (lua_getfield(L, di, "choices") == LUA_TTABLE) {
      int ok = 0;
      lua_Integer n = (lua_Integer)lua_rawlen(L, -1);
      for (lua_Integer i = 1; i <= n && !ok; i++) {
        lua_rawgeti(L, -1, i);
        ok = lua_rawequal(L, -1, vi);
        lua_pop(L, 1);
      }
      if (!ok) {
        int ct = lua_gettop(L);
        luaL_Buffer b;
        luaL_buffinit(L, &b);
        for (lua_Integer i = 1; i <= n; i++) {
          if (i > 1) luaL_addstring(&b, ", ");
          lua_rawgeti(L, ct, i);
          luaL_addvalue(&b);
        }
        luaL_pushresult(&b);
        luaL_error(L, "%sparameter '%s' must be one of %s, got '%s'", ctx, name,
                   lua_tostring(L, -1), lua_tostring(L, vi));
      }
    }
    lua_pop(L, 1);
  }
}

/* the type of the value at vi matches type */
static int type_ok(lua_State *L, int vi, int type) {
  switch (type) {
    case P_NUMBER: return lua_type(L, vi) == LUA_TNUMBER;
    case P_INTEGER: return lua_isinteger(L, vi);
    case P_STRING: return lua_type(L, vi) == LUA_TSTRING;
    default: return lua_type(L, vi) == LUA_TBOOLEAN;
  }
}

/* normalize declaration entry i (table at ei) into a new table
** {name, type, default, unit, doc, min, max, above, choices} on top */
static void parse_decl(lua_State *L, int ei, lua_Integer i) {
  static const char *const named[] = {"min", "max", "above", "choices", "runtime", NULL};
  if (!lua_istable(L, ei))
    luaL_error(L, "params: entry %I must be a table {name, type, default, unit, description}", i);
  lua_pushnil(L);
  while (lua_next(L, ei)) {
    lua_pop(L, 1);
    if (lua_type(L, -1) == LUA_TNUMBER) {
      lua_Integer k = lua_tointeger(L, -1);
      if (k >= 1 && k <= 5) continue;
    }
    const char *k = lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : NULL;
    int ok = 0;
    for (int j = 0; k && named[j]; j++) ok |= strcmp(k, named[j]) == 0;
    if (!ok)
      luaL_error(L, "params: entry %I: unknown field '%s' (fields: 1-5, min, max, above, choices, "
                 "runtime)",
                 i, k ? k : luaL_typename(L, -1));
  }
  lua_createtable(L, 0, 9);
  int d = lua_gettop(L);
  if (lua_rawgeti(L, ei, 1) != LUA_TSTRING)
    luaL_error(L, "params: entry %I: name (field 1) must be a string", i);
  const char *name = lua_tostring(L, -1);
  lua_setfield(L, d, "name");
  lua_getfield(L, d, "name");
  name = lua_tostring(L, -1);
  lua_pop(L, 1);
  lua_rawgeti(L, ei, 2);
  const char *tn = lua_tostring(L, -1);
  int type = -1;
  for (int j = 0; tn && type_names[j]; j++)
    if (strcmp(tn, type_names[j]) == 0) type = j;
  if (type < 0)
    luaL_error(L, "params: '%s': invalid type '%s' (number, integer, string, boolean)", name,
               tn ? tn : luaL_typename(L, -1));
  lua_setfield(L, d, "type");
  lua_rawgeti(L, ei, 3);
  if (!type_ok(L, lua_gettop(L), type))
    luaL_error(L, "params: '%s': default must be a %s", name, type_names[type]);
  lua_setfield(L, d, "default");
  for (int j = 4; j <= 5; j++) {
    int t = lua_rawgeti(L, ei, j);
    if (t != LUA_TSTRING && t != LUA_TNIL)
      luaL_error(L, "params: '%s': %s (field %d) must be a string", name,
                 j == 4 ? "unit" : "description", j);
    lua_setfield(L, d, j == 4 ? "unit" : "doc");
  }
  for (int j = 0; j < 3; j++) {
    int t = lua_getfield(L, ei, named[j]);
    if (t != LUA_TNIL && (t != LUA_TNUMBER || (type != P_NUMBER && type != P_INTEGER)))
      luaL_error(L, "params: '%s': '%s' must be a number (number and integer parameters only)",
                 name, named[j]);
    lua_setfield(L, d, named[j]);
  }
  int t = lua_getfield(L, ei, "choices");
  if (t != LUA_TNIL && (t != LUA_TTABLE || type != P_STRING))
    luaL_error(L, "params: '%s': 'choices' must be a list of strings (string parameters only)",
               name);
  lua_setfield(L, d, "choices");
  t = lua_getfield(L, ei, "runtime");
  if (t != LUA_TNIL && t != LUA_TBOOLEAN)
    luaL_error(L, "params: '%s': 'runtime' must be a boolean", name);
  lua_setfield(L, d, "runtime");
  lua_getfield(L, d, "default");
  check_range(L, d, lua_gettop(L), name, type, "params: default of ");
  lua_pop(L, 1);
}

/* parse text s as a value of the given type onto the stack; 0 if it is not */
static int parse_value(lua_State *L, const char *s, int type) {
  switch (type) {
    case P_STRING: lua_pushstring(L, s); return 1;
    case P_BOOLEAN:
      if (!strcmp(s, "true") || !strcmp(s, "1") || !strcmp(s, "yes") || !strcmp(s, "on")) {
        lua_pushboolean(L, 1); return 1;
      }
      if (!strcmp(s, "false") || !strcmp(s, "0") || !strcmp(s, "no") || !strcmp(s, "off")) {
        lua_pushboolean(L, 0); return 1;
      }
      return 0;
    default:
      if (lua_stringtonumber(L, s) == 0) return 0;
      if (type == P_INTEGER && !lua_isinteger(L, -1)) {
        lua_Number x = lua_tonumber(L, -1);
        lua_Integer k;
        lua_pop(L, 1);
        if (!lua_numbertointeger(x, &k) || (lua_Number)k != x) return 0;
        lua_pushinteger(L, k);
      }
      return 1;
  }
}

/* print the declarations (list at di) as a table */
static void list_params(lua_State *L, int di, const char *protocol, const char *about) {
  printf("%s%s%s\n\n", protocol, about ? ": " : "", about ? about : "");
  printf("  %-16s %-8s %-12s %-10s %-22s %s\n", "name", "type", "default", "unit", "range",
         "description");
  lua_Integer n = (lua_Integer)lua_rawlen(L, di);
  for (lua_Integer i = 1; i <= n; i++) {
    lua_rawgeti(L, di, i);
    int d = lua_gettop(L);
    lua_getfield(L, d, "name");
    lua_getfield(L, d, "type");
    lua_getfield(L, d, "default");
    const char *def = value_text(L, -1);
    lua_getfield(L, d, "unit");
    lua_getfield(L, d, "doc");
    /* range */
    luaL_Buffer b;
    luaL_buffinit(L, &b);
    lua_getfield(L, d, "choices");
    int has_choices = lua_istable(L, -1);
    lua_pop(L, 1);
    if (has_choices) {
      lua_getfield(L, d, "choices");
      lua_Integer nc = (lua_Integer)lua_rawlen(L, -1);
      lua_pop(L, 1);
      for (lua_Integer j = 1; j <= nc; j++) {
        lua_getfield(L, d, "choices");
        lua_rawgeti(L, -1, j);
        lua_remove(L, -2);
        if (j > 1) luaL_addchar(&b, '|');
        luaL_addvalue(&b);
      }
    } else {
      const char *ks[3] = {"min", "above", "max"};
      double v[3];
      int h[3];
      for (int j = 0; j < 3; j++) {
        lua_getfield(L, d, ks[j]);
        h[j] = !lua_isnil(L, -1);
        v[j] = lua_tonumber(L, -1);
        lua_pop(L, 1);
      }
      if (h[0] || h[1] || h[2]) {
        lua_pushfstring(L, "%s", h[1] && !h[0] ? "(" : "[");
        luaL_addvalue(&b);
        if (h[0] || h[1]) ltt_push_num(L, h[0] ? v[0] : v[1]);
        else lua_pushliteral(L, "-inf");
        luaL_addvalue(&b);
        luaL_addstring(&b, ", ");
        if (h[2]) ltt_push_num(L, v[2]);
        else lua_pushliteral(L, "inf");
        luaL_addvalue(&b);
        luaL_addchar(&b, ']');
      }
    }
    luaL_pushresult(&b);
    printf("  %-16s %-8s %-12s %-10s %-22s %s\n", lua_tostring(L, d + 1), lua_tostring(L, d + 2),
           def, lua_isnil(L, d + 5) ? "" : lua_tostring(L, d + 5), lua_tostring(L, -1),
           lua_isnil(L, d + 6) ? "" : lua_tostring(L, d + 6));
    lua_settop(L, d - 1);
  }
  fflush(stdout);
}

/* the base name of path without its extension, pushed */
static const char *push_basename(lua_State *L, const char *path) {
  const char *b = strrchr(path, '/');
  b = b ? b + 1 : path;
  const char *dot = strrchr(b, '.');
  size_t n = dot && dot != b ? (size_t)(dot - b) : strlen(b);
  lua_pushlstring(L, b, n);
  return lua_tostring(L, -1);
}

/* write the record in the registry to <out>/params.json */
static void write_record(lua_State *L) {
  lua_getfield(L, LUA_REGISTRYINDEX, REC);
  lua_getfield(L, -1, "out");
  const char *path = lua_pushfstring(L, "%s/params.json", lua_tostring(L, -1));
  if (!json_write(L, path, -3))
    luaL_error(L, "cannot write %s: %s", path, strerror(errno));
  lua_pop(L, 3);
}

/* ---- the run directory: lock, and the outputs of a run in it ---- */

static int lock_fd = -1;  /* the lock on the run directory, held until exit */

/* an exclusive fcntl lock on out/.lock (released by the system when the
** process ends, however it ends); raises naming the holder's pid */
static void lock_run_dir(lua_State *L, const char *out) {
  const char *path = lua_pushfstring(L, "%s/.lock", out);
  int fd = open(path, O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) luaL_error(L, "cannot create the lock file %s: %s", path, strerror(errno));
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
        luaL_error(L, "output directory '%s' is in use by another run (pid %d); wait for it "
                   "to end, or give another out=", out, (int)pid);
      luaL_error(L, "output directory '%s' is in use by another run; wait for it to end, or "
                 "give another out=", out);
    }
    luaL_error(L, "cannot lock %s: %s", path, strerror(e));
  }
  char b[32];
  int n = snprintf(b, sizeof b, "%ld\n", (long)getpid());
  if (ftruncate(fd, 0) != 0 || write(fd, b, (size_t)n) != n) {
    int e = errno;
    close(fd);
    luaL_error(L, "cannot write the lock file %s: %s", path, strerror(e));
  }
  lock_fd = fd;
  lua_pop(L, 1);
}

/* the files a run writes into its directory (and *.tmp of each) */
static const char *const run_files[] = {"params.json", "series.csv", "checkpoint.tt",
  "summary.json", "final.png", "run.pvd", "calibrate.csv", "calibrate.png", NULL};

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
  static const char *const marks[] = {"params.json", "checkpoint.tt", "series.csv",
                                      "summary.json", NULL};
  char path[4096];
  for (int i = 0; marks[i]; i++) {
    if (!join(path, sizeof path, dir, marks[i], "")) continue;
    if (exists(path)) return marks[i];
  }
  return NULL;
}

static void remove_or_raise(lua_State *L, const char *path) {
  if (remove(path) != 0 && errno != ENOENT)
    luaL_error(L, "overwrite: cannot remove %s: %s", path, strerror(errno));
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
    if (join(path, sizeof path, dir, "frames", "")) rmdir(path);  /* only when empty */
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
    rmdir(path);  /* only when empty */
  }
  closedir(d);
}

/*
** tentacle.params{protocol = name, about = text,
**   {name, type, default, unit, description, min =, max =, above =,
**    choices = {...}}, ...} -> table of values by name.
** type is number, integer, string or boolean; min/max are inclusive
** bounds, above an exclusive lower bound, choices the allowed strings.
** runtime = true marks a parameter that does not change the results
** (it may be given again with resume=DIR). 'seed' (integer, default 1),
** 'out' (string, default out/<protocol>) and 'quiet' (boolean, false,
** runtime) are added unless declared. Values come from name=value
** arguments; an undeclared name or an out-of-range value raises by
** name. resume=DIR takes every value from DIR/params.json instead (the
** protocol must match; out = DIR; runtime parameters take their defaults
** or the values given with it; any other name=value raises). Creates the
** out directory and writes out/params.json (protocol, file, version,
** seed, start time, arguments, every parameter with value, type, unit,
** default; after a resume also `resumed`, a list of {at, args}). The
** out directory is locked for the rest of the process (out/.lock; a
** second run or resume there is refused naming the holder's pid); a
** fresh run (no resume) into a directory that holds another run
** (params.json, checkpoint.tt, series.csv or summary.json) is refused
** unless overwrite=1 is given, which first removes that run's outputs
** (run_files, frames/frame_*.vtu, the same in sub-directories holding a
** run) and nothing else. A value of a resumed run's params.json is
** range-checked like a given one. With
** `tentacle params FILE` it prints the declarations and ends the script
** instead; under `tentacle check FILE name=value ...` it checks the
** values as for a run and ends the script before creating anything.
*/
static int params_body(lua_State *L) {
  luaL_checktype(L, 1, LUA_TTABLE);
  lua_settop(L, 1);
  if (lua_getfield(L, LUA_REGISTRYINDEX, REC) != LUA_TNIL)
    return luaL_error(L, "params: parameters are already declared");
  lua_pop(L, 1);
  /* top-level keys */
  lua_pushnil(L);
  while (lua_next(L, 1)) {
    lua_pop(L, 1);
    if (lua_isinteger(L, -1)) continue;
    const char *k = lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : NULL;
    if (!k || (strcmp(k, "protocol") && strcmp(k, "about")))
      return luaL_argerror(L, 1, lua_pushfstring(L, "unknown option '%s'",
                                                 k ? k : luaL_typename(L, -1)));
  }
  const char *script = script_path(L);
  lua_getfield(L, 1, "protocol");  /* 2 */
  if (lua_isnil(L, 2)) { lua_pop(L, 1); push_basename(L, script); }
  if (lua_type(L, 2) != LUA_TSTRING) return luaL_argerror(L, 1, "'protocol' must be a string");
  const char *protocol = lua_tostring(L, 2);
  lua_getfield(L, 1, "about");  /* 3 */
  const char *about = lua_tostring(L, 3);

  /* declarations: list at 4, by name at 5 */
  lua_newtable(L);
  lua_newtable(L);
  lua_Integer n = (lua_Integer)lua_rawlen(L, 1), nd = 0;
  for (lua_Integer i = 1; i <= n; i++) {
    lua_rawgeti(L, 1, i);
    parse_decl(L, lua_gettop(L), i);
    lua_getfield(L, -1, "name");
    if (lua_rawget(L, 5) != LUA_TNIL) {
      lua_getfield(L, -2, "name");
      return luaL_error(L, "params: parameter '%s' declared twice", lua_tostring(L, -1));
    }
    lua_pop(L, 1);
    lua_getfield(L, -1, "name");
    lua_pushvalue(L, -2);
    lua_rawset(L, 5);
    lua_rawseti(L, 4, ++nd);
    lua_pop(L, 1);
  }
  /* the parameters every protocol has, unless it declares them itself */
  for (const implicit *d = implicits; d->name; d++) {
    lua_getfield(L, 5, d->name);
    if (lua_isnil(L, -1)) {
      lua_createtable(L, 0, 8);
      lua_pushstring(L, d->name); lua_setfield(L, -2, "name");
      lua_pushstring(L, d->type); lua_setfield(L, -2, "type");
      if (d->type[0] == 'i') lua_pushinteger(L, d->idefault);
      else if (d->type[0] == 'b') lua_pushboolean(L, (int)d->idefault);
      else lua_pushfstring(L, d->sdefault, protocol);
      lua_setfield(L, -2, "default");
      lua_pushstring(L, d->unit); lua_setfield(L, -2, "unit");
      lua_pushstring(L, d->doc); lua_setfield(L, -2, "doc");
      if (d->type[0] == 'i') {
        lua_pushinteger(L, d->min); lua_setfield(L, -2, "min");
        lua_pushinteger(L, d->max); lua_setfield(L, -2, "max");
      }
      if (d->runtime) { lua_pushboolean(L, 1); lua_setfield(L, -2, "runtime"); }
      lua_pushvalue(L, -1); lua_setfield(L, 5, d->name);
      lua_rawseti(L, 4, ++nd);
    }
    lua_pop(L, 1);
  }

  const char *mode = host_field(L, "mode");
  if (mode && strcmp(mode, "params") == 0) {
    list_params(L, 4, protocol, about);
    lua_pushlightuserdata(L, &stop_token);
    return lua_error(L);
  }

  /* values: defaults, then arguments (at 6) */
  lua_newtable(L);  /* 6: values */
  for (lua_Integer i = 1; i <= nd; i++) {
    lua_rawgeti(L, 4, i);
    lua_getfield(L, -1, "name");
    lua_getfield(L, -2, "default");
    lua_rawset(L, 6);
    lua_pop(L, 1);
  }
  push_args(L);  /* 7 */
  lua_newtable(L);  /* 8: names given */
  lua_Integer na = (lua_Integer)lua_rawlen(L, 7);
  /* resume=DIR: the values recorded in DIR/params.json (at 9) */
  const char *resume = NULL;
  int overwrite = -1;
  for (lua_Integer i = 1; i <= na; i++) {
    lua_rawgeti(L, 7, i);
    const char *a = lua_tostring(L, -1);
    if (a && strncmp(a, "resume=", 7) == 0) {
      if (resume) return luaL_error(L, "argument 'resume' given twice");
      resume = a + 7;  /* anchored by the args table */
      if (!*resume) return luaL_error(L, "argument 'resume=DIR': no directory given");
    }
    if (a && strncmp(a, "overwrite=", 10) == 0) {
      if (overwrite >= 0) return luaL_error(L, "argument 'overwrite' given twice");
      if (!parse_value(L, a + 10, P_BOOLEAN))
        return luaL_error(L, "argument 'overwrite': boolean expected (0 or 1), got '%s'", a + 10);
      overwrite = lua_toboolean(L, -1);
      lua_pop(L, 1);
    }
    lua_pop(L, 1);
  }
  if (resume && overwrite == 1)
    return luaL_error(L, "overwrite=1 cannot be combined with resume=DIR (a resume continues "
                         "the run in DIR)");
  if (resume) {
    const char *path = lua_pushfstring(L, "%s/params.json", resume);
    if (!json_read(L, path))
      return luaL_error(L, "cannot resume from '%s': %s", resume, lua_tostring(L, -1));
    lua_replace(L, -2);
  } else {
    lua_pushnil(L);
  }  /* 9 */
  if (resume) {
    if (lua_getfield(L, 9, "protocol") != LUA_TSTRING || !lua_rawequal(L, -1, 2))
      return luaL_error(L, "cannot resume from '%s': its params.json is of protocol '%s', not '%s'",
                        resume, lua_isstring(L, -1) ? lua_tostring(L, -1) : "?", protocol);
    lua_pop(L, 1);
    if (lua_getfield(L, 9, "params") != LUA_TTABLE)
      return luaL_error(L, "cannot resume from '%s': its params.json has no 'params'", resume);
    int pt = lua_gettop(L);
    for (lua_Integer i = 1; i <= nd; i++) {
      lua_rawgeti(L, 4, i);
      int d = lua_gettop(L);
      lua_getfield(L, d, "name");
      const char *name = lua_tostring(L, -1);
      lua_getfield(L, d, "type");
      int type = luaL_checkoption(L, -1, NULL, type_names);
      lua_pop(L, 1);
      lua_getfield(L, d, "runtime");
      int runtime = lua_toboolean(L, -1);
      lua_pop(L, 1);
      if (strcmp(name, "out") != 0 && !runtime) {
        if (lua_getfield(L, pt, name) != LUA_TTABLE)
          return luaL_error(L, "cannot resume from '%s': its params.json has no parameter '%s'",
                            resume, name);
        lua_getfield(L, -1, "value");
        lua_remove(L, -2);
        if (type == P_INTEGER && lua_type(L, -1) == LUA_TNUMBER && !lua_isinteger(L, -1)) {
          lua_Integer k;
          if (lua_numbertointeger(lua_tonumber(L, -1), &k)) { lua_pop(L, 1); lua_pushinteger(L, k); }
        }
        if (!type_ok(L, lua_gettop(L), type))
          return luaL_error(L, "cannot resume from '%s': parameter '%s' recorded as %s, not a %s",
                            resume, name, luaL_typename(L, -1), type_names[type]);
        int vi = lua_gettop(L);
        const char *ctx = lua_pushfstring(L, "cannot resume from '%s': its params.json: ", resume);
        check_range(L, d, vi, name, type, ctx);
        lua_pop(L, 1);  /* the context */
        lua_setfield(L, 6, name);
      }
      lua_settop(L, d - 1);
    }
    lua_pop(L, 1);
    lua_pushstring(L, resume);
    lua_setfield(L, 6, "out");
  }
  for (lua_Integer i = 1; i <= na; i++) {
    lua_rawgeti(L, 7, i);
    const char *a = lua_tostring(L, -1);
    const char *eq = a ? strchr(a, '=') : NULL;
    if (!eq || eq == a)
      return luaL_error(L, "argument '%s': expected name=value", a ? a : "?");
    if (strncmp(a, "resume=", 7) == 0 || strncmp(a, "overwrite=", 10) == 0) {
      lua_pop(L, 1);
      continue;
    }
    lua_pushlstring(L, a, (size_t)(eq - a));
    const char *name = lua_tostring(L, -1);
    int top = lua_gettop(L);
    if (lua_getfield(L, 5, name) == LUA_TNIL) {
      luaL_Buffer b;
      luaL_buffinit(L, &b);
      for (lua_Integer j = 1; j <= nd; j++) {
        lua_rawgeti(L, 4, j);
        lua_getfield(L, -1, "name");
        lua_remove(L, -2);
        if (j > 1) luaL_addstring(&b, ", ");
        luaL_addvalue(&b);
      }
      luaL_pushresult(&b);
      return luaL_error(L, "unknown parameter '%s' (known: %s; and resume=DIR, overwrite=1)",
                        name, lua_tostring(L, -1));
    }
    int d = lua_gettop(L);
    if (resume) {
      lua_getfield(L, d, "runtime");
      int rt = lua_toboolean(L, -1);
      lua_pop(L, 1);
      if (!rt) {
        luaL_Buffer b;
        luaL_buffinit(L, &b);
        int k = 0;
        for (lua_Integer j = 1; j <= nd; j++) {
          lua_rawgeti(L, 4, j);
          lua_getfield(L, -1, "runtime");
          int r = lua_toboolean(L, -1);
          lua_pop(L, 1);
          if (!r) { lua_pop(L, 1); continue; }
          lua_getfield(L, -1, "name");
          lua_remove(L, -2);
          if (k++) luaL_addstring(&b, ", ");
          luaL_addvalue(&b);
        }
        luaL_pushresult(&b);
        return luaL_error(L, "parameter '%s' cannot be given with resume=DIR: the run continues "
                          "with the values in %s/params.json (only %s may be given)", name,
                          resume, lua_tostring(L, -1));
      }
    }
    if (lua_getfield(L, 8, name) != LUA_TNIL)
      return luaL_error(L, "parameter '%s' given twice", name);
    lua_pop(L, 1);
    lua_getfield(L, d, "type");
    int type = luaL_checkoption(L, -1, NULL, type_names);
    lua_pop(L, 1);
    if (!parse_value(L, eq + 1, type))
      return luaL_error(L, "parameter '%s': %s expected, got '%s'", name, type_names[type],
                        eq + 1);
    check_range(L, d, lua_gettop(L), name, type, "");
    lua_setfield(L, 6, name);
    lua_pushboolean(L, 1);
    lua_setfield(L, 8, name);
    lua_settop(L, top - 1);
    lua_pop(L, 1);
  }

  /* `tentacle check`: every value is checked; stop before anything is written */
  if (mode && strcmp(mode, "check") == 0) {
    lua_pushlightuserdata(L, &stop_token);
    return lua_error(L);
  }

  /* the out directory and the record */
  lua_getfield(L, 6, "out");
  const char *out = lua_tostring(L, -1);
  if (!mkdir_p(out))
    return luaL_error(L, "cannot create output directory '%s': %s", out, strerror(errno));
  lock_run_dir(L, out);
  if (!resume && holds_run(out)) {
    if (overwrite != 1)
      return luaL_error(L, "output directory '%s' holds another run (%s); give overwrite=1 to "
                        "remove its outputs and start afresh, resume=%s to continue it, or "
                        "another out=", out, holds_run(out), out);
    clear_run_dir(L, out, 1);
  }
  /* the identity of the run: its protocol and every parameter that
  ** changes the results, as text (run_info().identity; checkpoints carry it) */
  lua_createtable(L, 0, (int)nd);
  for (lua_Integer i = 1; i <= nd; i++) {
    lua_rawgeti(L, 4, i);
    lua_getfield(L, -1, "runtime");
    int rt = lua_toboolean(L, -1);
    lua_getfield(L, -2, "name");
    const char *nm = lua_tostring(L, -1);
    if (!rt && strcmp(nm, "out") != 0) {
      lua_getfield(L, 6, nm);
      if (lua_type(L, -1) == LUA_TNUMBER && !lua_isinteger(L, -1)) {
        char b[40];
        snprintf(b, sizeof b, "%.17g", lua_tonumber(L, -1));
        lua_pop(L, 1);
        lua_pushstring(L, b);
      } else {
        luaL_tolstring(L, -1, NULL);
        lua_remove(L, -2);
      }
      lua_setfield(L, -5, nm);
    }
    lua_pop(L, 3);
  }
  lua_pushvalue(L, 2);
  lua_setfield(L, -2, "protocol");
  lua_setfield(L, LUA_REGISTRYINDEX, IDENT);
  lua_createtable(L, 0, 10);  /* the record */
  int r = lua_gettop(L);
  lua_pushvalue(L, 2); lua_setfield(L, r, "protocol");
  lua_pushstring(L, script); lua_setfield(L, r, "file");
  lua_pushliteral(L, TT_VERSION); lua_setfield(L, r, "version");
  lua_getfield(L, 6, "seed"); lua_setfield(L, r, "seed");
  lua_pushvalue(L, -2); lua_setfield(L, r, "out");
  char when[32];
  time_t now = time(NULL);
  struct tm tmv;
  strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", gmtime_r(&now, &tmv));
  if (resume) {  /* the first invocation's arguments and start; this one listed */
    lua_getfield(L, 9, "args"); lua_setfield(L, r, "args");
    lua_getfield(L, 9, "started"); lua_setfield(L, r, "started");
    if (lua_getfield(L, 9, "resumed") != LUA_TTABLE) { lua_pop(L, 1); lua_newtable(L); }
    lua_createtable(L, 0, 2);
    lua_pushstring(L, when); lua_setfield(L, -2, "at");
    lua_pushvalue(L, 7); lua_setfield(L, -2, "args");
    lua_rawseti(L, -2, (lua_Integer)lua_rawlen(L, -2) + 1);
    lua_setfield(L, r, "resumed");
    lua_pushstring(L, resume); lua_setfield(L, r, "resume");
  } else {
    lua_pushvalue(L, 7); lua_setfield(L, r, "args");
    lua_pushstring(L, when); lua_setfield(L, r, "started");
  }
  lua_newtable(L);  /* params */
  for (lua_Integer i = 1; i <= nd; i++) {
    lua_rawgeti(L, 4, i);
    int d = lua_gettop(L);
    lua_createtable(L, 0, 5);
    lua_getfield(L, d, "name");
    lua_rawget(L, 6);
    lua_setfield(L, -2, "value");
    const char *f[4] = {"type", "unit", "default", "doc"};
    for (int j = 0; j < 4; j++) {
      lua_getfield(L, d, f[j]);
      lua_setfield(L, -2, j == 3 ? "description" : f[j]);
    }
    lua_getfield(L, d, "name");
    lua_insert(L, -2);
    lua_rawset(L, -4);
    lua_pop(L, 1);
  }
  lua_setfield(L, r, "params");
  lua_newtable(L);
  lua_setfield(L, r, "derived");
  lua_pushvalue(L, r);
  lua_setfield(L, LUA_REGISTRYINDEX, REC);
  write_record(L);
  lua_pushvalue(L, 6);
  return 1;
}

/* tentacle.params itself: params_body protected, so that the host prints
** its errors (a user's parameter mistakes) as one line, no traceback */
static int l_params(lua_State *L) {
  lua_pushcfunction(L, params_body);
  lua_insert(L, 1);
  if (lua_pcall(L, lua_gettop(L) - 1, 1, 0) != LUA_OK) {
    if (lua_type(L, -1) == LUA_TSTRING) {
      lua_pushvalue(L, -1);
      lua_setfield(L, LUA_REGISTRYINDEX, LTT_PLAIN);
    }
    return lua_error(L);
  }
  return 1;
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

static int write_record_protected(lua_State *L) {
  write_record(L);
  return 0;
}

/* put back the derived values saved in the table at 4 into the one at 3
** (absent_token: the key was absent); leaves the top value on top */
static void undo_record(lua_State *L) {
  lua_pushnil(L);
  while (lua_next(L, 4)) {
    lua_pushvalue(L, -2);
    if (lua_touserdata(L, -2) == &absent_token) lua_pushnil(L);
    else lua_pushvalue(L, -2);
    lua_rawset(L, 3);
    lua_pop(L, 1);
  }
}

/*
** tentacle.record{name = value, ...}: add derived values (numbers,
** strings, booleans or plain tables) to the "derived" section of
** params.json and rewrite it. A value JSON cannot hold (see write_json)
** raises and leaves the record as it was.
*/
static int l_record(lua_State *L) {
  luaL_checktype(L, 1, LUA_TTABLE);
  if (lua_getfield(L, LUA_REGISTRYINDEX, REC) != LUA_TTABLE)
    return luaL_error(L, "record: call tentacle.params first");
  lua_getfield(L, -1, "derived");  /* 3 */
  lua_newtable(L);                   /* 4: the values replaced, to undo */
  lua_pushnil(L);
  while (lua_next(L, 1)) {
    if (lua_type(L, -2) != LUA_TSTRING) {
      undo_record(L);
      return luaL_argerror(L, 1, "keys must be strings");
    }
    lua_pushvalue(L, -2);
    lua_pushvalue(L, -1);
    lua_gettable(L, 3);
    if (lua_isnil(L, -1)) { lua_pop(L, 1); lua_pushlightuserdata(L, &absent_token); }
    lua_rawset(L, 4);
    lua_pushvalue(L, -2);
    lua_insert(L, -2);
    lua_settable(L, 3);
  }
  lua_pushcfunction(L, write_record_protected);
  if (lua_pcall(L, 0, 0, 0) != LUA_OK) {  /* a value JSON cannot hold: undo, raise */
    undo_record(L);
    return lua_error(L);
  }
  return 0;
}

/*
** tentacle.run_info() -> {protocol, file, version, seed, out, started,
** resume, identity} of the run declared by tentacle.params (resume: the
** directory of resume=DIR, else nil; identity: {name = text} of the
** protocol and every parameter that is not runtime, out excepted, floats
** in %.17g; host: whether the host program runs the script), or nil
** before it
*/
static int l_run_info(lua_State *L) {
  if (lua_getfield(L, LUA_REGISTRYINDEX, REC) != LUA_TTABLE) {
    lua_pushnil(L);
    return 1;
  }
  lua_createtable(L, 0, 8);
  const char *f[7] = {"protocol", "file", "version", "seed", "out", "started", "resume"};
  for (int i = 0; i < 7; i++) {
    lua_getfield(L, -2, f[i]);
    lua_setfield(L, -2, f[i]);
  }
  lua_newtable(L);  /* a copy of the identity */
  if (lua_getfield(L, LUA_REGISTRYINDEX, IDENT) == LUA_TTABLE) {
    lua_pushnil(L);
    while (lua_next(L, -2)) {
      lua_pushvalue(L, -2);
      lua_insert(L, -2);
      lua_rawset(L, -5);
    }
  }
  lua_pop(L, 1);
  lua_setfield(L, -2, "identity");
  lua_pushboolean(L, host_field(L, "mode") != NULL);
  lua_setfield(L, -2, "host");
  return 1;
}

static const luaL_Reg funcs[] = {
  {"params", l_params},
  {"record", l_record},
  {"fatal", l_fatal},
  {"run_info", l_run_info},
  {"mkdir", l_mkdir},
  {"write_json", l_write_json},
  {"read_json", l_read_json},
  {NULL, NULL}
};

void ltt_params_open(lua_State *L) {
  luaL_setfuncs(L, funcs, 0);
  lua_pushlightuserdata(L, &stop_token);
  lua_setfield(L, LUA_REGISTRYINDEX, LTT_STOP);
}
