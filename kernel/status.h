/*
** status.h: the kernel's status codes. Every kernel function that can fail
** returns one of these (TT_OK is 0); tt_strerror names them for hosts.
*/
#ifndef TT_STATUS_H
#define TT_STATUS_H

#include "tentacle/tentacle.h"

#endif
