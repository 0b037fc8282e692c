/*
** ltentacle.c: the Lua module `tentacle`: registers the Sim type with the
** methods of every part (lsim.c: lifecycle, parameters, queries;
** lselect.c: selections; lhead.c: pins, directors, head patterns;
** lactivity.c: activity; lstage.c: sim:run; lio.c: frames, checkpoints,
** pictures; lanalysis.c, lobserve.c, lshape.c: measurements), the
** Selection type (lsel.c) and the module functions.
*/
#include "ltt.h"

#include "lactivity.h"
#include "lanalysis.h"
#include "lhead.h"
#include "lio.h"
#include "lobserve.h"
#include "lsel.h"
#include "lselect.h"
#include "lshape.h"
#include "lsim.h"
#include "lstage.h"

#include <gsl/gsl_errno.h>

LTT_EXPORT int luaopen_tentacle(lua_State *L) {
  /* the kernel checks every GSL status; GSL's default handler would abort
  ** the whole process (the host program switches it off too, and a module
  ** loaded by any Lua must not leave it on) */
  gsl_set_error_handler_off();
  static const luaL_Reg *const methods[] = {ltt_sim_methods,      ltt_select_methods,
                                            ltt_head_methods,     ltt_activity_methods,
                                            ltt_stage_methods,    ltt_io_methods,
                                            ltt_analysis_methods, ltt_observe_methods,
                                            ltt_shape_methods,    NULL};
  ltt_sim_open(L, methods);
  ltt_sel_open(L);
  lua_newtable(L);
  luaL_setfuncs(L, ltt_sim_funcs, 0);
  luaL_setfuncs(L, ltt_stage_funcs, 0);
  lua_pushstring(L, tt_version());
  lua_setfield(L, -2, "version");
  /* the kernel's bounds a script needs before a call: its parameter
  ** declarations (the kernel refuses values out of them itself) */
  static const struct {
    const char *name;
    double value;
  } limits[] = {{"hydra_n_min", TT_HYDRA_N_MIN},         {"hydra_n_max", TT_HYDRA_N_MAX},
                {"hydra_ratio_min", TT_HYDRA_RATIO_MIN}, {"hydra_ratio_max", TT_HYDRA_RATIO_MAX},
                {"ico_nu_max", TT_ICO_NU_MAX},           {"shape_lmax", TT_SHAPE_LMAX},
                {"weight_max", TT_WEIGHT_MAX},           {"sigma_max", TT_SIGMA_MAX}};
  lua_createtable(L, 0, (int)(sizeof limits / sizeof limits[0]));
  for (size_t i = 0; i < sizeof limits / sizeof limits[0]; i++) {
    if (limits[i].value == (lua_Integer)limits[i].value)
      lua_pushinteger(L, (lua_Integer)limits[i].value);
    else lua_pushnumber(L, limits[i].value);
    lua_setfield(L, -2, limits[i].name);
  }
  lua_setfield(L, -2, "limits");
  ltt_params_open(L);
  ltt_io_open(L);
  return 1;
}
