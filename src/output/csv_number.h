/* A double as "%.17g" prints it, fast (csv_number.c): the CSV tables' one
 * number format, which reads back (strtod) to the same double. */
#ifndef HFDEA_OUTPUT_CSV_NUMBER_H
#define HFDEA_OUTPUT_CSV_NUMBER_H

#include <stddef.h>

/* Room for any number it writes, with its terminating NUL
 * ("-2.2250738585072014e-308" is 24 characters). */
enum { HFDEA_CSV_NUMBER_MAX = 32 };

/* Write v into out (HFDEA_CSV_NUMBER_MAX bytes) exactly as
 * snprintf(out, n, "%.17g", v) would, NUL-terminated; returns its length.
 *   out  out  the text
 *   v    in   any double (zero, NaN and infinities as printf writes them) */
size_t hfdea_csv_number(char *out, double v);

#endif /* HFDEA_OUTPUT_CSV_NUMBER_H */
