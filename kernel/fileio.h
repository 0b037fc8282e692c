/*
** fileio.h: what the kernel's writers share: error messages into a
** caller's buffer, and the atomic commit of a file (PATH.tmp, fsync,
** rename over PATH, fsync the directory), so a crash at any moment leaves
** either the old file or the new one, never a torn one.
*/
#ifndef TT_FILEIO_H
#define TT_FILEIO_H

#include <stdarg.h>
#include <stddef.h>

/* format into msg (len bytes, may be 0) and return st */
int tt_msg(char *msg, size_t len, int st, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

/* prefix, then fmt formatted from ap, into msg; returns st */
int tt_vmsg(char *msg, size_t len, int st, const char *prefix, const char *fmt, va_list ap);

/* write n bytes of data to path atomically; TT_EIO or TT_ENOMEM with a
** message naming the file on failure */
int tt_file_commit(const char *path, const void *data, size_t n, char *msg, size_t len);

/* read the whole regular file at path into a new buffer of *size + pad
** bytes (the pad bytes zero; free() it); TT_EIO with a message naming
** the file when it cannot be opened, is not a regular file (a directory,
** a device) or cannot be read, TT_ENOMEM when it does not fit */
int tt_file_read(const char *path, size_t pad, unsigned char **data, size_t *size, char *msg,
                 size_t len);

#endif
