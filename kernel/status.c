/*
** status.c: names of the status codes and the library's version
** (tentacle/tentacle.h).
*/
#include "status.h"

#define TT_STR_(x) #x
#define TT_STR(x) TT_STR_(x)

const char *tt_version(void) {
  return TT_STR(TT_VERSION_MAJOR) "." TT_STR(TT_VERSION_MINOR) "." TT_STR(TT_VERSION_PATCH);
}

const char *tt_strerror(int status) {
  static const char *const names[TT_NSTATUS] = {"ok",
                                                "out of memory",
                                                "invalid argument",
                                                "bad topology",
                                                "geometric constraint violated",
                                                "input/output error",
                                                "corrupt data",
                                                "GSL error",
                                                "value owned by another object"};
  if (status < 0 || status >= TT_NSTATUS) return "unknown status";
  return names[status];
}
