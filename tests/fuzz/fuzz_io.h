/*
** fuzz_io.h: what the two libFuzzer harnesses share (built by
** scripts/fuzz-files with clang -fsanitize=fuzzer,address,undefined; not
** part of the gcc build). The readers take a path, so each input goes to
** a file of this process in /dev/shm (or /tmp) first.
*/
#ifndef FUZZ_IO_H
#define FUZZ_IO_H

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* the input as a file; returns its path (static) or NULL */
static const char *fuzz_file(const unsigned char *data, size_t size, const char *ext) {
  static char path[256];
  if (!path[0]) {
    const char *dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
    snprintf(path, sizeof path, "%s/tentacle-fuzz-%ld%s", dir, (long)getpid(), ext);
  }
  FILE *f = fopen(path, "wb");
  if (!f) return NULL;
  int ok = fwrite(data, 1, size, f) == size;
  ok &= fclose(f) == 0;
  return ok ? path : NULL;
}

/* a finding: print and abort (libFuzzer saves the input) */
#define FUZZ_REQUIRE(c, what)                                          \
  do {                                                                 \
    if (!(c)) {                                                        \
      fprintf(stderr, "fuzz: %s (%s:%d)\n", what, __FILE__, __LINE__); \
      abort();                                                         \
    }                                                                  \
  } while (0)

#endif
