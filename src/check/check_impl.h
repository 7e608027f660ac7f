/* Private to src/check: what check.c and check_json.c share. */
#ifndef HFDEA_CHECK_IMPL_H
#define HFDEA_CHECK_IMPL_H

#include <stddef.h>

enum { HFDEA_CHECK_WHY_LEN = 1024 }; /* one reason, before "file:line: quantity: " */

/* Append printf-style text to the NUL-terminated buf (capacity size),
 * truncating at its end. */
void hfdea_check_append(char *buf, size_t size, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

#endif
