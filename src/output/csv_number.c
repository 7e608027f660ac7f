/* A double as printf's "%.17g" prints it, byte for byte, without printf
 * (csv_number.h).
 *
 * Why: history.csv is 16 numbers a row, and glibc's printf spent ~2 000
 * instructions on each (__printf_fp works in arbitrary precision), 1.0 G
 * instructions for the main job's 22 505 rows, 2 % of the run.  The same 17
 * digits come out of exact integer arithmetic in 128 bits for every double
 * of the magnitudes a run writes:
 *
 *   |v| = m 2^e (m < 2^53), k = floor(log10 |v|), q = 16 - k;
 *   |v| 10^q = m 5^q 2^(e+q) lies in [10^16, 10^17): its integer part N are
 *   the 17 digits and the part below decides the rounding (to nearest, ties
 *   to even, as glibc does in the default rounding mode).
 *
 * For q >= 0 (|v| < 10^17) that is m 5^q shifted right by -(e+q) bits, the
 * bits shifted out the remainder; m 5^q < 2^53 5^32 < 2^128 while q <= 32
 * (|v| >= 1e-16).  For q < 0 it is m 2^(e+q) divided by 5^-q, the remainder
 * of the division the rest; exact while m 2^(e+q) < 2^128 (taken up to
 * |v| ~ 1e40).
 * Outside that range (tinier values, subnormals, huger ones) and without a
 * 128-bit integer type the number goes to snprintf: rare in a run's tables,
 * and right whatever it is.  k is first taken from the binary exponent
 * (floor(e2 log10 2), never above the true k and at most one below); when
 * N comes out with 18 digits, k is raised by one and the 18th digit folded
 * into the rounding.  Measured with callgrind on 360 000 numbers of a
 * history's magnitudes (1e-10..1e4, both signs): about 410 instructions a
 * number, against 3 200 in snprintf("%.17g").
 *
 * The text then follows C's %g: with X the decimal exponent after rounding,
 * fixed notation when -4 <= X < 17 and exponential otherwise (at least two
 * exponent digits), trailing zeros and a bare decimal point removed.
 * tests/output/test_csv_number.c compares it with snprintf over millions of
 * values (every magnitude, ties, powers of ten and their neighbours) and
 * reads every one back bit for bit. */
#include "output/csv_number.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

enum {
  SIG_DIGITS = 17,      /* %.17g: significant digits                        */
  MANTISSA_BITS = 52,   /* explicit mantissa bits of a double               */
  EXPONENT_BIAS = 1075, /* the exponent field minus this is e, |v| = m 2^e  */
  EXPONENT_MASK = 0x7ff,
  FIXED_MIN_EXPONENT = -4, /* %g: fixed notation from 1e-4 ...            */
  EXACT_MIN_EXPONENT = -16, /* the exact path: 1e-16 <= |v| ...            */
  EXACT_MAX_EXPONENT = 39,  /* ... < 1e40                                   */
  POW5_U64_MAX = 27,        /* 5^27 is the largest power of 5 in 64 bits     */
  /* floor(e2 log10 2) = (e2 * LOG10_2_NUM) >> LOG10_2_SHIFT for |e2| < 1650 */
  LOG10_2_NUM = 78913,
  LOG10_2_SHIFT = 18
};
#define TEN_POW_16 10000000000000000ULL /* the smallest 17-digit N */
#define TEN_POW_17 100000000000000000ULL
enum { LOW_DIGITS = 8 };                   /* the digits written from the low half */
#define LOW_DIGITS_DIVISOR 100000000ULL    /* 10^LOW_DIGITS */

/* The fallback: what the fast path must equal. */
static size_t printf_number(char *out, double v) {
  return (size_t)snprintf(out, HFDEA_CSV_NUMBER_MAX, "%.17g", v);
}

#if defined(__SIZEOF_INT128__)
__extension__ typedef unsigned __int128 u128;

/* 5^n for n <= 55 (5^55 < 2^128): from a table up to 5^27, then times it. */
static u128 pow5(int n) {
  static const uint64_t small[POW5_U64_MAX + 1] = {
      1ULL, 5ULL, 25ULL, 125ULL, 625ULL, 3125ULL, 15625ULL, 78125ULL, 390625ULL, 1953125ULL,
      9765625ULL, 48828125ULL, 244140625ULL, 1220703125ULL, 6103515625ULL, 30517578125ULL,
      152587890625ULL, 762939453125ULL, 3814697265625ULL, 19073486328125ULL,
      95367431640625ULL, 476837158203125ULL, 2384185791015625ULL, 11920928955078125ULL,
      59604644775390625ULL, 298023223876953125ULL, 1490116119384765625ULL,
      7450580596923828125ULL};
  return n <= POW5_U64_MAX ? (u128)small[n] : (u128)small[POW5_U64_MAX] * small[n - POW5_U64_MAX];
}

/* The integer part *whole of m 2^e 10^q and where the part below it, f,
 * lies: *half = -1, 0, 1 for f below, at, above 1/2, *below = f > 0; 0 when
 * it does not fit this path (the caller falls back). */
static int scaled(uint64_t m, int e, int q, uint64_t *whole, int *half, int *below) {
  u128 w, rem = 0, h = 1; /* f = rem / (2 h) */
  const int s = e + q;
  if (q >= 0) {
    const u128 a = (u128)m * pow5(q);
    if (s >= 0) {
      if (s >= 64 || (a >> (64 - s)) != 0) return 0;
      w = a << s;
    } else {
      const int t = -s;
      if (t >= 128) return 0;
      w = a >> t;
      rem = a & (((u128)1 << t) - 1);
      h = (u128)1 << (t - 1);
    }
  } else {
    if (s < 0 || s > 127 - MANTISSA_BITS - 1) return 0;
    const u128 a = (u128)m << s, d = pow5(-q);
    w = a / d;
    rem = 2 * (a % d); /* f = rem / (2 d): h = d */
    h = d;
  }
  if (w >> 64) return 0;
  *whole = (uint64_t)w;
  *half = rem > h ? 1 : rem == h ? 0 : -1;
  *below = rem != 0;
  return 1;
}

/* The 17 digits *n and decimal exponent *x of |v| (normal, in the exact
 * range), or 0 to fall back. */
static int digits_of(double v, uint64_t *n, int *x) {
  uint64_t bits;
  memcpy(&bits, &v, sizeof bits);
  const int field = (int)((bits >> MANTISSA_BITS) & EXPONENT_MASK);
  if (field == 0 || field == EXPONENT_MASK) return 0; /* subnormal, inf, nan */
  const uint64_t m = (bits & ((1ULL << MANTISSA_BITS) - 1)) | (1ULL << MANTISSA_BITS);
  const int e = field - EXPONENT_BIAS, e2 = e + MANTISSA_BITS; /* 2^e2 <= |v| < 2^(e2+1) */
  int k = (e2 * LOG10_2_NUM) >> LOG10_2_SHIFT; /* arithmetic shift: floor */
  if (k < EXACT_MIN_EXPONENT || k > EXACT_MAX_EXPONENT) return 0;
  uint64_t w;
  int half, below;
  if (!scaled(m, e, SIG_DIGITS - 1 - k, &w, &half, &below)) return 0;
  if (w >= TEN_POW_17) {
    /* 18 digits: k was one low.  Drop the last digit d: the new part below
     * is (d + f) / 10, above 1/2 when d > 5 or d = 5 and f > 0 */
    const int d = (int)(w % 10);
    w /= 10;
    k++;
    half = d > 5 || (d == 5 && below) ? 1 : d == 5 ? 0 : -1;
  }
  if (w < TEN_POW_16 || w >= TEN_POW_17) return 0; /* cannot happen; be safe */
  *n = w + (half > 0 || (half == 0 && (w & 1))); /* to nearest, ties to even */
  if (*n == TEN_POW_17) { /* 9.99...95 rounds up to the next power of ten */
    *n = TEN_POW_16;
    k++;
  }
  *x = k;
  return 1;
}
#else
static int digits_of(double v, uint64_t *n, int *x) {
  (void)v;
  (void)n;
  (void)x;
  return 0; /* no 128-bit integers: always snprintf */
}
#endif

/* %g's text of the 17 digits of n with decimal exponent x. */
static size_t compose(char *out, int negative, uint64_t n, int x) {
  char d[SIG_DIGITS];
  /* in 32-bit halves (the low 8 digits, the high 9): cheaper divisions */
  uint32_t lo = (uint32_t)(n % LOW_DIGITS_DIVISOR), hi = (uint32_t)(n / LOW_DIGITS_DIVISOR);
  for (int i = SIG_DIGITS - 1; i >= SIG_DIGITS - LOW_DIGITS; i--) {
    d[i] = (char)('0' + lo % 10);
    lo /= 10;
  }
  for (int i = SIG_DIGITS - LOW_DIGITS - 1; i >= 0; i--) {
    d[i] = (char)('0' + hi % 10);
    hi /= 10;
  }
  int last = SIG_DIGITS - 1; /* the last digit kept: trailing zeros go */
  while (last > 0 && d[last] == '0') last--;
  size_t len = 0;
  if (negative) out[len++] = '-';
  if (x >= FIXED_MIN_EXPONENT && x < SIG_DIGITS) {
    if (x < 0) {
      out[len++] = '0';
      out[len++] = '.';
      for (int i = 0; i < -x - 1; i++) out[len++] = '0';
      memcpy(out + len, d, (size_t)last + 1);
      return len + (size_t)last + 1;
    }
    memcpy(out + len, d, (size_t)x + 1); /* the integer part */
    len += (size_t)x + 1;
    if (last > x) {
      out[len++] = '.';
      memcpy(out + len, d + x + 1, (size_t)(last - x));
      len += (size_t)(last - x);
    }
    return len;
  }
  out[len++] = d[0];
  if (last > 0) {
    out[len++] = '.';
    memcpy(out + len, d + 1, (size_t)last);
    len += (size_t)last;
  }
  out[len++] = 'e';
  out[len++] = x < 0 ? '-' : '+';
  const int ax = x < 0 ? -x : x;
  if (ax >= 100) out[len++] = (char)('0' + ax / 100);
  out[len++] = (char)('0' + ax / 10 % 10);
  out[len++] = (char)('0' + ax % 10);
  return len;
}

size_t hfdea_csv_number(char *out, double v) {
  uint64_t n;
  int x;
  if (v != 0.0 && digits_of(v, &n, &x)) {
    const size_t len = compose(out, signbit(v) != 0, n, x);
    out[len] = '\0';
    return len;
  }
  return printf_number(out, v);
}
