/*
** fuzz_checkpoint.c: libFuzzer harness of the checkpoint reader
** (tt_checkpoint_load). Any input must be refused with a status and a
** message, or give a sim that passes tt_mesh_check, has a finite energy
** and survives a save and a second load with the same state. Each input
** is tried as it is and with its two checksums made valid (so mutations
** reach the section parser and the content checks, not only the CRC).
*/
#include "fuzz_io.h"

#include "activity.h"
#include "checkpoint.h"
#include "energy.h"
#include "mesh.h"
#include "sim.h"
#include "status.h"

#include <math.h>
#include <stdint.h>

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size);

static void try_load(const unsigned char *data, size_t size);

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size) {
  try_load(data, size);
  if (size >= TT_CKPT_HEADER) {
    unsigned char *d = malloc(size);
    if (!d) return 0;
    memcpy(d, data, size);
    uint32_t c = (uint32_t)tt_checkpoint_crc32(0, d + TT_CKPT_HEADER, size - TT_CKPT_HEADER);
    memcpy(d + 32, &c, 4);
    c = (uint32_t)tt_checkpoint_crc32(0, d, 36);
    memcpy(d + 36, &c, 4);
    try_load(d, size);
    free(d);
  }
  return 0;
}

static void try_load(const unsigned char *data, size_t size) {
  const char *path = fuzz_file(data, size, ".tt");
  if (!path) return;
  tt_sim *s = NULL;
  void *x = NULL;
  size_t nx = 0;
  char msg[512] = "";
  int st = tt_checkpoint_load(path, &s, &x, &nx, msg, sizeof msg);
  if (st != TT_OK) {
    FUZZ_REQUIRE(!s && !x && !nx, "a refused load left outputs set");
    FUZZ_REQUIRE(msg[0] != 0, "a refused load gave no message");
    return;
  }
  char why[256];
  FUZZ_REQUIRE(tt_mesh_check(s->m, 1, why, sizeof why) == TT_OK, "a loaded mesh fails its check");
  FUZZ_REQUIRE(isfinite(tt_sim_energy(s)), "a loaded sim has a non-finite energy");
  char again[300];
  snprintf(again, sizeof again, "%s.again", path);
  FUZZ_REQUIRE(tt_checkpoint_save(s, x, nx, again, msg, sizeof msg) == TT_OK,
               "a loaded sim cannot be saved again");
  tt_sim *t = NULL;
  void *y = NULL;
  size_t ny = 0;
  FUZZ_REQUIRE(tt_checkpoint_load(again, &t, &y, &ny, msg, sizeof msg) == TT_OK,
               "a saved loaded sim does not load again");
  FUZZ_REQUIRE(t->m->nv == s->m->nv && t->sweeps == s->sweeps && ny == nx &&
                   (!nx || memcmp(x, y, nx) == 0) && tt_sim_energy(t) == tt_sim_energy(s) &&
                   (t->act ? t->act->n : 0) == (s->act ? s->act->n : 0),
               "the second load differs from the first");
  remove(again);
  tt_sim_free(t);
  free(y);
  tt_sim_free(s);
  free(x);
}
