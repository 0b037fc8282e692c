/*
** fileio.c: messages and atomic file commits (see fileio.h).
*/
#define _POSIX_C_SOURCE 200809L
#include "fileio.h"
#include "status.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

int tt_vmsg(char *msg, size_t len, int st, const char *prefix, const char *fmt, va_list ap) {
  if (!msg || !len) return st;
  int k = snprintf(msg, len, "%s", prefix);
  if (k >= 0 && (size_t)k < len) vsnprintf(msg + k, len - (size_t)k, fmt, ap);
  return st;
}

int tt_msg(char *msg, size_t len, int st, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  tt_vmsg(msg, len, st, "", fmt, ap);
  va_end(ap);
  return st;
}

/* fsync the directory holding path, so the rename itself is durable */
static void sync_dir(const char *path) {
  const char *slash = strrchr(path, '/');
  char *dir;
  if (!slash) dir = strdup(".");
  else if (slash == path) dir = strdup("/");
  else {
    dir = malloc((size_t)(slash - path) + 1);
    if (dir) {
      memcpy(dir, path, (size_t)(slash - path));
      dir[slash - path] = 0;
    }
  }
  if (!dir) return;
  int fd = open(dir, O_RDONLY);
  if (fd >= 0) {
    (void)fsync(fd);
    close(fd);
  }
  free(dir);
}

int tt_file_commit(const char *path, const void *data, size_t n, char *msg, size_t len) {
  size_t pl = strlen(path);
  char *tmp = malloc(pl + 5);
  if (!tmp) return tt_msg(msg, len, TT_ENOMEM, "%s: out of memory", path);
  memcpy(tmp, path, pl);
  memcpy(tmp + pl, ".tmp", 5);
  int st = TT_OK;
  FILE *f = fopen(tmp, "wb");
  if (!f) {
    st = tt_msg(msg, len, TT_EIO, "%s: cannot open for writing: %s", tmp, strerror(errno));
  } else if (fwrite(data, 1, n, f) != n || fflush(f) != 0 || fsync(fileno(f)) != 0) {
    st = tt_msg(msg, len, TT_EIO, "%s: write failed: %s", tmp, strerror(errno));
    fclose(f);
    remove(tmp);
  } else if (fclose(f) != 0) {
    st = tt_msg(msg, len, TT_EIO, "%s: close failed: %s", tmp, strerror(errno));
    remove(tmp);
  } else if (rename(tmp, path) != 0) {
    st =
        tt_msg(msg, len, TT_EIO, "%s: cannot rename %s into place: %s", path, tmp, strerror(errno));
    remove(tmp);
  } else {
    sync_dir(path);
  }
  free(tmp);
  return st;
}

int tt_file_read(const char *path, size_t pad, unsigned char **data, size_t *size, char *msg,
                 size_t len) {
  *data = NULL;
  *size = 0;
  FILE *f = fopen(path, "rb");
  if (!f) return tt_msg(msg, len, TT_EIO, "%s: cannot open: %s", path, strerror(errno));
  struct stat sb;
  if (fstat(fileno(f), &sb) != 0) {
    int e = errno;
    fclose(f);
    return tt_msg(msg, len, TT_EIO, "%s: cannot stat: %s", path, strerror(e));
  }
  if (!S_ISREG(sb.st_mode)) {
    fclose(f);
    return tt_msg(msg, len, TT_EIO, "%s: not a regular file%s", path,
                  S_ISDIR(sb.st_mode) ? " (a directory)" : "");
  }
  if (sb.st_size < 0 || (unsigned long long)sb.st_size > (size_t)-1 - pad - 1) {
    fclose(f);
    return tt_msg(msg, len, TT_ENOMEM, "%s: too large", path);
  }
  size_t n = (size_t)sb.st_size;
  unsigned char *d = malloc(n + pad + 1);
  if (!d) {
    fclose(f);
    return tt_msg(msg, len, TT_ENOMEM, "%s: out of memory (%zu bytes)", path, n);
  }
  size_t got = fread(d, 1, n, f);
  int bad = ferror(f) || fgetc(f) != EOF; /* changed size while read */
  fclose(f);
  if (got != n || bad) {
    free(d);
    return tt_msg(msg, len, TT_EIO, "%s: read failed (the file changed or an I/O error)", path);
  }
  memset(d + n, 0, pad + 1);
  *data = d;
  *size = n;
  return TT_OK;
}
