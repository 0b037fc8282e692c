/*
** checkpoint.h: the complete state of a run in one file, so a run can
** stop and resume bit for bit. A checkpoint holds the mesh (positions and
** every topology array, half-edge numbering included), every per-vertex
** parameter, pins, labels, the scalar parameters, move settings and
** counters, the running energy totals, the raw state of the random
** generator, the activity object if there is one, and an opaque blob the
** host fills (its stage, its counters). Caches (geometry, energies, cell
** list) are not stored: loading recomputes them with the same code the
** running sim used, which gives the same bits, then puts back the stored
** running totals (they are sums accumulated over moves, not a fresh sum).
**
** File layout (every field in the saving machine's byte order; a file
** from a machine of the other byte order is refused):
**   offset  size
**   0       8    magic "TTCKPT01"
**   8       4    format version (TT_CKPT_VERSION)
**   12      4    byte-order mark 0x01020304
**   16      4    number of sections
**   20      4    0 (reserved)
**   24      8    payload length in bytes (file size - TT_CKPT_HEADER)
**   32      4    CRC-32 (zlib's polynomial) of the payload
**   36      4    CRC-32 of bytes 0..35
**   40           payload: sections, each
**                  4  tag, four ASCII characters
**                  4  element size in bytes (1, 4 or 8)
**                  8  element count
**                  n  element size * count bytes, zero-padded to a
**                     multiple of 8
** Sections (v1), in this order: SIMS (scalars, 8-byte words, see
** checkpoint.c), POS_ HETO HENX HEFC VHE_ FHE_ DEG_ RING TAG_ (mesh), KAPP
** PIN_ LABL, with directors KPAR KPRP CPAR CPRP DIR_ PDIR, RNGN (generator
** name) RNGS (its state bytes), with activity ACTS (scalars) ACTZ ACTM
** ACTT ACTC, and XTRA (the host's blob, possibly empty), then HOLD (the
** held-director flags, one byte per vertex) when some director is held: a
** file without it (every older one) holds none. ('_' stands for a space
** in the tag.)
**
** Writes are atomic: PATH.tmp is written, flushed, synced and renamed over
** PATH, then the directory is synced.
*/
#ifndef TT_CHECKPOINT_H
#define TT_CHECKPOINT_H

#include <stddef.h>

#include "activity.h"
#include "sim.h"

#define TT_CKPT_MAGIC "TTCKPT01"
#define TT_CKPT_VERSION 1
#define TT_CKPT_HEADER 40
#define TT_CKPT_MAX_VERTICES (1 << 26)

/* CRC-32 (the polynomial of zlib, PNG and gzip) of n bytes, continuing
** from crc (start with 0) */
unsigned long tt_checkpoint_crc32(unsigned long crc, const void *p, size_t n);

/* declared in the public header: tt_checkpoint_save, tt_checkpoint_load */

#endif
