/*
** fuzz_vtu.c: libFuzzer harness of the VTU frame reader (tt_vtu_read).
** Any input must be refused with a status and a message, or give a
** frame whose face indices are in range and whose arrays can be read
** to their end (ASan checks every value is inside its allocation).
*/
#include "fuzz_io.h"

#include "status.h"
#include "vtu.h"

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size);

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size) {
  const char *path = fuzz_file(data, size, ".vtu");
  if (!path) return 0;
  tt_vtu *f = NULL;
  char msg[512] = "";
  int st = tt_vtu_read(path, &f, msg, sizeof msg);
  if (st != TT_OK) {
    FUZZ_REQUIRE(!f, "a refused frame left its output set");
    FUZZ_REQUIRE(msg[0] != 0, "a refused frame gave no message");
    return 0;
  }
  FUZZ_REQUIRE(f->nv >= 0 && f->nf >= 0 && f->narray >= 0, "negative counts");
  volatile double sum = 0;
  for (int i = 0; i < 3 * f->nv; i++) sum += f->x[i];
  for (int i = 0; i < 3 * f->nf; i++)
    FUZZ_REQUIRE(f->faces[i] >= 0 && f->faces[i] < f->nv, "a face index out of range");
  for (int k = 0; k < f->narray; k++) {
    const tt_vtu_array *a = &f->array[k];
    FUZZ_REQUIRE(a->ncomp >= 1 && memchr(a->name, 0, sizeof a->name), "a malformed array");
    long n = (long)a->ncomp * (a->cell ? f->nf : f->nv);
    for (long i = 0; i < n; i++) sum += a->v[i];
  }
  (void)sum;
  tt_vtu_free(f);
  return 0;
}
