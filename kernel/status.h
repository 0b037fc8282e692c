/*
** status.h: the kernel's status codes. Every kernel function that can fail
** returns one of these (TT_OK is 0); tt_strerror names them for hosts.
*/
#ifndef TT_STATUS_H
#define TT_STATUS_H

enum {
  TT_OK = 0,
  TT_ENOMEM,    /* allocation failed */
  TT_EINVAL,    /* argument out of its domain */
  TT_ETOPO,     /* topology is not a closed orientable 2-manifold */
  TT_EGEOM,     /* a hard geometric constraint is violated */
  TT_EIO,       /* reading or writing a file failed */
  TT_ECORRUPT,  /* data failed a format or checksum test */
  TT_EGSL,      /* a GSL routine returned an error status */
  TT_NSTATUS
};

const char *tt_strerror(int status);

#endif
