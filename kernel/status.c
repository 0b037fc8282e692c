/*
** status.c: names of the status codes (tentacle/tentacle.h).
*/
#include "status.h"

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
