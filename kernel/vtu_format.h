/*
** vtu_format.h: what the frame writer (vtu_write.c) and reader
** (vtu_read.c) share, private to them: the byte order test and the VTK
** value types (names, sizes, conversion of a packed value to double).
*/
#ifndef TT_VTU_FORMAT_H
#define TT_VTU_FORMAT_H

#include <stddef.h>
#include <stdint.h>
#include <string.h>

static inline int little_endian(void) {
  const uint16_t one = 1;
  unsigned char c;
  memcpy(&c, &one, 1);
  return c == 1;
}

/* value types */

enum { T_I8, T_U8, T_I16, T_U16, T_I32, T_U32, T_I64, T_U64, T_F32, T_F64, T_NTYPE };
static const char *const tname[T_NTYPE] = {"Int8",   "UInt8", "Int16",  "UInt16",  "Int32",
                                           "UInt32", "Int64", "UInt64", "Float32", "Float64"};
static const size_t tsize[T_NTYPE] = {1, 1, 2, 2, 4, 4, 8, 8, 4, 8};

static inline int type_of(const char *s) {
  for (int t = 0; t < T_NTYPE; t++)
    if (strcmp(s, tname[t]) == 0) return t;
  return -1;
}

/* value i of a packed array of type t as a double */
static inline double get_value(const unsigned char *p, int t, size_t i) {
  p += i * tsize[t];
  switch (t) {
    case T_I8: {
      int8_t v;
      memcpy(&v, p, 1);
      return v;
    }
    case T_U8: return *p;
    case T_I16: {
      int16_t v;
      memcpy(&v, p, 2);
      return v;
    }
    case T_U16: {
      uint16_t v;
      memcpy(&v, p, 2);
      return v;
    }
    case T_I32: {
      int32_t v;
      memcpy(&v, p, 4);
      return v;
    }
    case T_U32: {
      uint32_t v;
      memcpy(&v, p, 4);
      return v;
    }
    case T_I64: {
      int64_t v;
      memcpy(&v, p, 8);
      return (double)v;
    }
    case T_U64: {
      uint64_t v;
      memcpy(&v, p, 8);
      return (double)v;
    }
    case T_F32: {
      float v;
      memcpy(&v, p, 4);
      return v;
    }
    default: {
      double v;
      memcpy(&v, p, 8);
      return v;
    }
  }
}

#endif
