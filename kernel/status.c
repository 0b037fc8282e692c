/*
** status.c: names of the status codes of status.h.
*/
#include "status.h"

const char *tt_strerror(int status) {
  static const char *const names[TT_NSTATUS] = {
    "ok", "out of memory", "invalid argument", "bad topology",
    "geometric constraint violated", "input/output error",
    "corrupt data", "GSL error"
  };
  if (status < 0 || status >= TT_NSTATUS) return "unknown status";
  return names[status];
}
