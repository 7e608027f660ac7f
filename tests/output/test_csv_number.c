/* The CSV tables' number format (src/output/csv_number.c) against the C
 * library's: hfdea_csv_number(v) must be the bytes snprintf("%.17g", v)
 * gives, and strtod must read every one back to v bit for bit, over
 *  - random bit patterns (every exponent, subnormals, NaN and infinities:
 *    the fallback),
 *  - random doubles of every magnitude the exact path takes (1e-17..1e41)
 *    and the magnitudes of a history (1e-12..1e4), both signs,
 *  - every power of two, the powers of ten 1e-30..1e45 and their
 *    neighbours (3 ulps either side), where the decimal exponent changes,
 *  - the fixed/exponential switch of %g (1e-4, 1e-5, 1e16, 1e17 and their
 *    neighbours),
 *  - exact ties: o 2^-p whose decimal expansion has 18 significant digits
 *    ending in 5 (o odd), which must round to even as glibc does,
 *  - 9.99..9e(k) values whose digits round up into the next power of ten,
 *  - zeros, the smallest and largest normals and subnormals. */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "output/csv_number.h"
#include "workdir.h"

enum { RANDOM_BITS = 300000, RANDOM_RANGE = 600000, RANDOM_HISTORY = 300000, ULPS = 3 };
enum { TIE_POWERS = 25, TIES_PER_POWER = 2000, MAX_SHOWN = 10 };

static long compared, mismatched, not_read_back;

static uint64_t next_bits(uint64_t *state) { /* xorshift64* */
  *state ^= *state >> 12;
  *state ^= *state << 25;
  *state ^= *state >> 27;
  return *state * 2685821657736338717ULL;
}

static void check_value(double v) {
  char want[64], got[HFDEA_CSV_NUMBER_MAX];
  snprintf(want, sizeof want, "%.17g", v);
  const size_t n = hfdea_csv_number(got, v);
  compared++;
  if (strcmp(want, got) != 0 || n != strlen(want)) {
    if (mismatched++ < MAX_SHOWN) fprintf(stderr, "%a: printf %s, csv_number %s\n", v, want, got);
    return;
  }
  if (isfinite(v)) {
    const double back = strtod(got, NULL);
    if (memcmp(&back, &v, sizeof v) != 0 && !(v == 0.0 && back == 0.0 && signbit(back) == signbit(v)))
      if (not_read_back++ < MAX_SHOWN) fprintf(stderr, "%a: %s reads back as %a\n", v, got, back);
  }
}

static void check_both_signs(double v) {
  check_value(v);
  check_value(-v);
}

static void check_neighbours(double v) {
  double up = v, down = v;
  check_both_signs(v);
  for (int i = 0; i < ULPS; i++) {
    up = nextafter(up, INFINITY);
    down = nextafter(down, 0.0);
    check_both_signs(up);
    check_both_signs(down);
  }
}

static void random_values(void) {
  uint64_t state = 0x2545f4914f6cdd1dULL;
  for (int i = 0; i < RANDOM_BITS; i++) {
    const uint64_t b = next_bits(&state);
    double v;
    memcpy(&v, &b, sizeof v);
    check_value(v);
  }
  /* mantissa random, magnitude uniform in decades */
  for (int i = 0; i < RANDOM_RANGE; i++) {
    const uint64_t b = next_bits(&state);
    const double mant = 1.0 + (double)(b >> 12) / 4503599627370496.0; /* 2^52 */
    check_value(ldexp(mant, (int)(next_bits(&state) % 200) - 60) * ((b & 1) ? -1.0 : 1.0));
  }
  for (int i = 0; i < RANDOM_HISTORY; i++) {
    const uint64_t b = next_bits(&state);
    check_value(pow(10.0, -12.0 + 16.0 * (double)(b >> 11) / 9007199254740992.0) *
                ((b & 1) ? -1.0 : 1.0));
  }
}

static void structured_values(void) {
  for (int p = -1074; p <= 1023; p++) check_both_signs(ldexp(1.0, p));
  for (int k = -30; k <= 45; k++) {
    char text[32];
    snprintf(text, sizeof text, "1e%d", k);
    check_neighbours(strtod(text, NULL));
    snprintf(text, sizeof text, "9.99999999999999999e%d", k); /* rounds up at 17 digits */
    check_neighbours(strtod(text, NULL));
  }
  const double edges[] = {0.0,     DBL_MIN, DBL_MAX, DBL_TRUE_MIN, 1e-4, 1e-5,  1e16,
                          1e17,    0.1,     0.5,     1.0 / 3.0,    45.0, 0.002, 9007199254740993.0,
                          NAN,     INFINITY};
  for (size_t i = 0; i < sizeof edges / sizeof edges[0]; i++) check_neighbours(edges[i]);
}

/* o 2^-p = o 5^p 10^-p: a tie at 17 digits when o 5^p has 18 digits. */
static void ties(void) {
  uint64_t pow5 = 1, state = 0x9e3779b97f4a7c15ULL;
  const uint64_t lo = 100000000000000000ULL, hi = 1000000000000000000ULL;
  long made = 0;
  for (int p = 1; p <= TIE_POWERS; p++) {
    pow5 *= 5;
    const uint64_t o_lo = lo / pow5 + 1, o_hi = (hi - 1) / pow5;
    for (int i = 0; i < TIES_PER_POWER && o_hi > o_lo; i++) {
      const uint64_t o = (o_lo + next_bits(&state) % (o_hi - o_lo)) | 1;
      if (o >= (1ULL << 53) || o * pow5 >= hi || o * pow5 < lo) continue;
      check_both_signs(ldexp((double)o, -p));
      made++;
    }
  }
  CHECKF(made > TIE_POWERS * TIES_PER_POWER / 2, "%ld ties made", made);
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  random_values();
  structured_values();
  ties();
  CHECKF(mismatched == 0, "%ld of %ld numbers differ from printf's %%.17g", mismatched, compared);
  CHECKF(not_read_back == 0, "%ld numbers do not read back", not_read_back);
  CHECK(compared > RANDOM_BITS + RANDOM_RANGE + RANDOM_HISTORY);
  CHECK_DONE();
}
