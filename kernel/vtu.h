/*
** vtu.h: frames as VTK XML files. Writes one frame of a simulation as an
** UnstructuredGrid of triangles (.vtu) with the per-vertex fields a
** viewer needs (activity, zone, pinned, kappa, cperp, H, K, c1, c2,
** director, normal) and the face charge as cell data, plus the .pvd
** collection that lists frames by sweep; and reads back the files it
** writes (positions, triangles and every array, by name) so frames can be
** rendered or analysed later. Binary output is appended raw data with
** UInt64 headers, zlib-compressed in VTK's block format when the kernel
** was built with zlib; ASCII on request. Every write goes to PATH.tmp,
** is synced, and is renamed over PATH, so a reader never sees half a
** file. Errors carry a message naming the file and what was wrong.
*/
#ifndef TT_VTU_H
#define TT_VTU_H

#include <stddef.h>

#include "sim.h"

/* limits the reader accepts (a larger count is refused as corrupt) */
#define TT_VTU_MAX_POINTS (1 << 26)
#define TT_VTU_MAX_ARRAYS 64
/* TT_VTU_NAME_MAX (64): the public header */

/* 1 when binary output is zlib-compressed (the kernel has zlib), else 0 */
int tt_vtu_compressed(void);

/*
** Write the current state of s to path. active (nv entries, may be NULL:
** all 0) is the activity state; face_charge2 (nf entries, may be NULL:
** all 0) is each face's charge in half units (written as charge / 2, so
** 0, +-0.5). ascii nonzero writes inline ASCII arrays instead of
** appended binary. Point arrays: activity (UInt8), zone (Int32, the
** label), pinned (UInt8), kappa, cperp (the sim's c_perp, 0 without
** directors; the array name is part of the file format), H, K, c1, c2
** (Float64), director and normal (Float64, 3 components; director 0
** without directors). Cell array: charge (Float64). Returns TT_OK,
** TT_ENOMEM or TT_EIO (msg says which file and why).
*/
int tt_vtu_write(const tt_sim *s, const unsigned char *active, const signed char *face_charge2,
                 const char *path, int ascii, char *msg, size_t msglen);

/*
** Write the ParaView collection at path listing n frames: files[i] (as
** given, normally relative to the .pvd's directory) at timestep times[i]
** (the sweep). Atomic like tt_vtu_write.
*/
int tt_vtu_write_pvd(const char *path, const char *const *files, const double *times, int n,
                     char *msg, size_t msglen);

/* One data array of a frame read back, every value converted to double
** (exact for every type the writer uses). */
/* tt_vtu_array and tt_vtu: the public header */

/*
** Read a .vtu of triangles as tt_vtu_write writes it (ASCII, raw or
** zlib-compressed appended data, UInt32 or UInt64 headers, this
** machine's byte order). Anything else, and anything malformed or
** truncated, is refused with TT_ECORRUPT and a message (TT_EIO if the
** file cannot be read, TT_ENOMEM); *out is NULL then. Caller frees *out
** with tt_vtu_free.
*/
int tt_vtu_read(const char *path, tt_vtu **out, char *msg, size_t msglen);
void tt_vtu_free(tt_vtu *f);
/* the array called name (cell 0: point data, 1: cell data), or NULL */
const tt_vtu_array *tt_vtu_find(const tt_vtu *f, const char *name, int cell);

#endif
