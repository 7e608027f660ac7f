/* Quantities: "<number>" (SI) or "<number> <unit>" converted to SI.
 *
 * Every unit is a power of ten of its SI unit, or (min, h) a power of ten
 * times a whole number, so the conversion is done on the decimal text: "142
 * um" -> strtod("142e-6"), "1.5 min" -> strtod("90e0") after multiplying the
 * digits exactly.  The result is the correctly rounded SI value, exactly what
 * the literal 142e-6 gives in C.  A written -0 is stored as +0.
 *
 * The table below is the one list of accepted units: messages list the units
 * of the dimension a key expects from it, and `hfdea keys` prints it into
 * docs/scenario-reference.md.  Units are case-sensitive (mV and MV differ); a
 * unit that matches only when case is ignored ("kv", "Mpa") is refused with a
 * "did you mean" naming the right spelling, unless the case changes the
 * prefix (mPa is not hinted as MPa: milli and mega are 10^9 apart).  Micro
 * is written u, µ (U+00B5) or μ (U+03BC); ohm also Ω (U+03A9) or Ω (U+2126).  Current and capacitance
 * are for data-file columns (output/csv_read.c reads its units here): no key
 * has them.  In core: the scenario, output and fit floors all read units. */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hfdea/status.h"
#include "core/units.h"

/* Messages are built in bounded buffers and truncated on purpose when a user
 * writes absurdly long keys or values. */
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wformat-truncation"
#endif

enum { MAX_EXPONENT_DIGITS = 6 /* |exponent| < 10^6: beyond is an overflow anyway */ };

typedef struct unit_def {
  const char *name;
  hfdea_dimension dim;
  int exp10;  /* value_SI = value * factor * 10^exp10 */
  int factor; /* a whole number: 1, or 60 (min) and 3600 (h) */
} unit_def;

#define MICRO_SIGN "\xc2\xb5"  /* U+00B5 µ */
#define GREEK_MU "\xce\xbc"    /* U+03BC μ */
#define OMEGA "\xce\xa9"       /* U+03A9 Ω */
#define OHM_SIGN "\xe2\x84\xa6" /* U+2126 Ω */
#define SUPER_2 "\xc2\xb2"     /* U+00B2 ² */
#define SUPER_3 "\xc2\xb3"     /* U+00B3 ³ */

/* The three spellings of one micro unit. */
#define MICRO(u, dim) {"u" u, dim, -6, 1}, {MICRO_SIGN u, dim, -6, 1}, {GREEK_MU u, dim, -6, 1}
/* The three spellings of one ohm unit. */
#define OHMS(prefix, dim, e) \
  {prefix "ohm", dim, e, 1}, {prefix OMEGA, dim, e, 1}, {prefix OHM_SIGN, dim, e, 1}

enum { SECONDS_PER_MINUTE = 60, SECONDS_PER_HOUR = 3600 };

static const unit_def units_[] = {
    {"m", HFDEA_DIM_LENGTH, 0, 1},        {"cm", HFDEA_DIM_LENGTH, -2, 1},
    {"mm", HFDEA_DIM_LENGTH, -3, 1},      MICRO("m", HFDEA_DIM_LENGTH),
    {"micron", HFDEA_DIM_LENGTH, -6, 1},  {"nm", HFDEA_DIM_LENGTH, -9, 1},
    {"kg", HFDEA_DIM_MASS, 0, 1},         {"g", HFDEA_DIM_MASS, -3, 1},
    {"mg", HFDEA_DIM_MASS, -6, 1},
    {"s", HFDEA_DIM_TIME, 0, 1},          {"ms", HFDEA_DIM_TIME, -3, 1},
    MICRO("s", HFDEA_DIM_TIME),           {"ns", HFDEA_DIM_TIME, -9, 1},
    {"min", HFDEA_DIM_TIME, 0, SECONDS_PER_MINUTE},
    {"h", HFDEA_DIM_TIME, 0, SECONDS_PER_HOUR},
    {"mHz", HFDEA_DIM_FREQUENCY, -3, 1},  /* dielectric spectra, loss-peak sweeps */
    {"Hz", HFDEA_DIM_FREQUENCY, 0, 1},    {"kHz", HFDEA_DIM_FREQUENCY, 3, 1},
    {"MHz", HFDEA_DIM_FREQUENCY, 6, 1},   {"GHz", HFDEA_DIM_FREQUENCY, 9, 1},
    {"V", HFDEA_DIM_VOLTAGE, 0, 1},       {"mV", HFDEA_DIM_VOLTAGE, -3, 1},
    {"kV", HFDEA_DIM_VOLTAGE, 3, 1},      {"MV", HFDEA_DIM_VOLTAGE, 6, 1},
    {"Pa", HFDEA_DIM_PRESSURE, 0, 1},     {"kPa", HFDEA_DIM_PRESSURE, 3, 1},
    {"MPa", HFDEA_DIM_PRESSURE, 6, 1},    {"GPa", HFDEA_DIM_PRESSURE, 9, 1},
    OHMS("", HFDEA_DIM_RESISTANCE, 0),    OHMS("k", HFDEA_DIM_RESISTANCE, 3),
    OHMS("M", HFDEA_DIM_RESISTANCE, 6),   OHMS("G", HFDEA_DIM_RESISTANCE, 9),
    {"S/m", HFDEA_DIM_CONDUCTIVITY, 0, 1}, MICRO("S/m", HFDEA_DIM_CONDUCTIVITY),
    {"nS/m", HFDEA_DIM_CONDUCTIVITY, -9, 1}, {"pS/m", HFDEA_DIM_CONDUCTIVITY, -12, 1},
    {"V/m", HFDEA_DIM_FIELD, 0, 1},       {"V/um", HFDEA_DIM_FIELD, 6, 1},
    {"V/" MICRO_SIGN "m", HFDEA_DIM_FIELD, 6, 1}, {"V/" GREEK_MU "m", HFDEA_DIM_FIELD, 6, 1},
    {"kV/mm", HFDEA_DIM_FIELD, 6, 1},     {"MV/m", HFDEA_DIM_FIELD, 6, 1},
    {"N", HFDEA_DIM_FORCE, 0, 1},         {"mN", HFDEA_DIM_FORCE, -3, 1},
    MICRO("N", HFDEA_DIM_FORCE),
    {"C", HFDEA_DIM_CHARGE, 0, 1},        MICRO("C", HFDEA_DIM_CHARGE),
    {"nC", HFDEA_DIM_CHARGE, -9, 1},      {"pC", HFDEA_DIM_CHARGE, -12, 1},
    {"N s/m", HFDEA_DIM_DAMPING, 0, 1},   {"N*s/m", HFDEA_DIM_DAMPING, 0, 1},
    {"Ns/m", HFDEA_DIM_DAMPING, 0, 1},
    {"kg/m^3", HFDEA_DIM_DENSITY, 0, 1},  {"kg/m" SUPER_3, HFDEA_DIM_DENSITY, 0, 1},
    {"kg/m3", HFDEA_DIM_DENSITY, 0, 1},   {"g/cm^3", HFDEA_DIM_DENSITY, 3, 1},
    {"g/cm" SUPER_3, HFDEA_DIM_DENSITY, 3, 1},
    {"m/s^2", HFDEA_DIM_ACCELERATION, 0, 1}, {"m/s" SUPER_2, HFDEA_DIM_ACCELERATION, 0, 1},
    {"m/s2", HFDEA_DIM_ACCELERATION, 0, 1},
    {"V/s", HFDEA_DIM_RATE, 0, 1},        {"kV/s", HFDEA_DIM_RATE, 3, 1},
    {"A", HFDEA_DIM_CURRENT, 0, 1},       {"mA", HFDEA_DIM_CURRENT, -3, 1},
    MICRO("A", HFDEA_DIM_CURRENT),        {"nA", HFDEA_DIM_CURRENT, -9, 1},
    {"F", HFDEA_DIM_CAPACITANCE, 0, 1},   MICRO("F", HFDEA_DIM_CAPACITANCE),
    {"nF", HFDEA_DIM_CAPACITANCE, -9, 1}, {"pF", HFDEA_DIM_CAPACITANCE, -12, 1},
    {"%", HFDEA_DIM_FRACTION, -2, 1},
};
enum { N_UNITS = (int)(sizeof units_ / sizeof units_[0]) };

/* Per dimension: its name, SI unit and two typical values for messages. */
typedef struct dim_def {
  const char *name, *si, *examples;
} dim_def;

static const dim_def dims_[] = {
    [HFDEA_DIM_NONE] = {"dimensionless number", "", "3.2"},
    [HFDEA_DIM_LENGTH] = {"length", "m", "142 um or 20 mm"},
    [HFDEA_DIM_MASS] = {"mass", "kg", "0.6 g or 1 kg"},
    [HFDEA_DIM_TIME] = {"time", "s", "5 s or 1 ms"},
    [HFDEA_DIM_FREQUENCY] = {"frequency", "Hz", "0.5 Hz or 2 kHz"},
    [HFDEA_DIM_VOLTAGE] = {"voltage", "V", "250 V or 2 kV"},
    [HFDEA_DIM_PRESSURE] = {"pressure", "Pa", "64.5 kPa or 100 MPa"},
    [HFDEA_DIM_RESISTANCE] = {"resistance", "ohm", "50 ohm or 10 Mohm"},
    [HFDEA_DIM_CONDUCTIVITY] = {"conductivity", "S/m", "1e-12 S/m or 1 pS/m"},
    [HFDEA_DIM_FIELD] = {"electric field", "V/m", "80 V/um or 30 kV/mm"},
    [HFDEA_DIM_FORCE] = {"force", "N", "5.9 mN or 1 N"},
    [HFDEA_DIM_CHARGE] = {"charge", "C", "50 nC or 1 uC"},
    [HFDEA_DIM_DAMPING] = {"damping", "N s/m", "0.015 N s/m"},
    [HFDEA_DIM_DENSITY] = {"density", "kg/m^3", "1000 kg/m^3 or 1.2 g/cm^3"},
    [HFDEA_DIM_ACCELERATION] = {"acceleration", "m/s^2", "9.81 m/s^2"},
    [HFDEA_DIM_RATE] = {"voltage rate", "V/s", "100 V/s or 2 kV/s"},
    [HFDEA_DIM_CURRENT] = {"current", "A", "2 nA or 1 uA"},
    [HFDEA_DIM_CAPACITANCE] = {"capacitance", "F", "7 pF or 1 nF"},
    [HFDEA_DIM_FRACTION] = {"fraction", "", "0.4 or 40 %"},
};
enum { N_DIMS = (int)(sizeof dims_ / sizeof dims_[0]) };

static int dim_ok(hfdea_dimension d) { return (int)d >= 0 && (int)d < N_DIMS; }

const char *hfdea_dimension_name(hfdea_dimension d) { return dim_ok(d) ? dims_[d].name : "?"; }

const char *hfdea_dimension_si_unit(hfdea_dimension d) { return dim_ok(d) ? dims_[d].si : "?"; }

const char *hfdea_dimension_examples(hfdea_dimension d) {
  return dim_ok(d) ? dims_[d].examples : "?";
}

void hfdea_dimension_units(hfdea_dimension d, char *buf, size_t size) {
  size_t used = 0;
  buf[0] = '\0';
  for (int i = 0; i < N_UNITS && used < size; i++) {
    if (units_[i].dim != d) continue;
    int w = snprintf(buf + used, size - used, "%s%s", used ? ", " : "", units_[i].name);
    if (w < 0) return;
    used += (size_t)w;
  }
}

/* Units that output names carry but the table has no dimension for: a value
 * of such a quantity is a bare number in this SI unit. */
typedef struct column_unit {
  const char *suffix, *unit;
} column_unit;
static const column_unit dimensionless_columns_[] = {
    {"J", "J"},     {"J_m3", "J/m^3"}, {"C_m2", "C/m^2"},          {"m_s", "m/s"},
    {"S", "S"},     {"deg", "deg"},    {"strain_V", "strain x V"},
};
enum { COLUMN_SUFFIX_LEN = 32 };

/* The SI unit `si` as a name suffix: '/' and ' ' become '_', '^' is dropped. */
static void column_suffix(const char *si, char *buf, size_t size) {
  size_t k = 0;
  for (const char *p = si; *p && k + 1 < size; p++)
    if (*p != '^') buf[k++] = (*p == '/' || *p == ' ') ? '_' : *p;
  buf[k] = '\0';
}

/* 1 when `name` ends with "_" + suffix. */
static int has_suffix(const char *name, const char *suffix) {
  const size_t n = strlen(name), m = strlen(suffix);
  return n > m && name[n - m - 1] == '_' && !strcmp(name + n - m, suffix);
}

hfdea_dimension hfdea_column_dimension(const char *name, const char **unit) {
  const char *dot = strrchr(name, '.');
  const char *last = dot ? dot + 1 : name;
  hfdea_dimension best = HFDEA_DIM_FRACTION;
  size_t best_len = 0;
  *unit = "";
  for (int d = 0; d < N_DIMS; d++) {
    char suffix[COLUMN_SUFFIX_LEN];
    column_suffix(dims_[d].si, suffix, sizeof suffix);
    if (suffix[0] && strlen(suffix) > best_len && has_suffix(last, suffix)) {
      best = (hfdea_dimension)d;
      best_len = strlen(suffix);
      *unit = dims_[d].si;
    }
  }
  for (size_t i = 0; i < sizeof dimensionless_columns_ / sizeof dimensionless_columns_[0]; i++) {
    const column_unit *c = &dimensionless_columns_[i];
    if (strlen(c->suffix) > best_len && has_suffix(last, c->suffix)) {
      best = HFDEA_DIM_NONE;
      best_len = strlen(c->suffix);
      *unit = c->unit;
    }
  }
  return best;
}

/* Split `text` into a decimal number and a unit.
 *   mant, mant_size  out  the mantissa digits (with sign and point)
 *   exp              out  the written exponent (0 if none)
 *   unit             out  pointer to the unit text (trimmed) or to "" */
static int split_number(const char *text, char *mant, size_t mant_size, long *exp,
                        const char **unit, char *why, size_t why_size) {
  const char *p = text;
  while (*p == ' ' || *p == '\t') p++;
  if (*p == '\0') {
    snprintf(why, why_size, "empty value (found ''; expected a number)");
    return HFDEA_ERR_INPUT;
  }
  const char *start = p;
  if (*p == '+' || *p == '-') p++;
  /* YAML 1.1 spellings of non-finite numbers, and C's. */
  {
    const char *q = p;
    if (*q == '.') q++;
    if (!strncmp(q, "nan", 3) || !strncmp(q, "NaN", 3) || !strncmp(q, "NAN", 3) ||
        !strncmp(q, "inf", 3) || !strncmp(q, "Inf", 3) || !strncmp(q, "INF", 3)) {
      snprintf(why, why_size, "not a finite number (found '%s'; expected a finite number)",
               text);
      return HFDEA_ERR_INPUT;
    }
  }
  int digits = 0;
  while (isdigit((unsigned char)*p)) p++, digits++;
  if (*p == '.') {
    p++;
    while (isdigit((unsigned char)*p)) p++, digits++;
  }
  if (digits == 0) {
    snprintf(why, why_size, "not a number (found '%s'; expected a number such as 1.5 or "
             "\"150 um\")", text);
    return HFDEA_ERR_INPUT;
  }
  size_t mlen = (size_t)(p - start);
  if (mlen + 1 > mant_size) {
    snprintf(why, why_size, "number too long (found %zu characters; expected at most %d)",
             mlen, HFDEA_MAX_NUMBER_TEXT);
    return HFDEA_ERR_INPUT;
  }
  memcpy(mant, start, mlen);
  mant[mlen] = '\0';
  *exp = 0;
  if ((*p == 'e' || *p == 'E') &&
      (isdigit((unsigned char)p[1]) ||
       ((p[1] == '+' || p[1] == '-') && isdigit((unsigned char)p[2])))) {
    p++;
    int neg = 0;
    if (*p == '+' || *p == '-') neg = (*p++ == '-');
    long e = 0;
    int nd = 0;
    while (isdigit((unsigned char)*p)) {
      if (nd < MAX_EXPONENT_DIGITS) e = e * 10 + (*p - '0');
      nd++;
      p++;
    }
    if (nd > MAX_EXPONENT_DIGITS) e = 10 * 1000 * 1000; /* certainly out of range */
    *exp = neg ? -e : e;
  }
  const char *u = p;
  while (*u == ' ' || *u == '\t') u++;
  *unit = u; /* trailing blanks are trimmed by the caller */
  return HFDEA_OK;
}

/* strtod of "<mant>e<exp>", rejecting overflow and underflow; -0 -> +0. */
static int to_double(const char *text, const char *mant, long exp, double *value, char *why,
                     size_t why_size) {
  char buf[2 * HFDEA_MAX_NUMBER_TEXT + 32];
  snprintf(buf, sizeof buf, "%se%ld", mant, exp);
  errno = 0;
  char *end = NULL;
  double v = strtod(buf, &end);
  if (end == buf || *end != '\0') {
    snprintf(why, why_size, "not a number (found '%s'; expected a number)", text);
    return HFDEA_ERR_INPUT;
  }
  if (errno == ERANGE || !isfinite(v)) {
    /* an exact zero (0e-999) is fine; a non-zero that underflows is not */
    int all_zero = 1;
    for (const char *q = mant; *q; q++)
      if (*q >= '1' && *q <= '9') all_zero = 0;
    if (all_zero) {
      *value = 0.0;
      return HFDEA_OK;
    }
    snprintf(why, why_size, "number out of range (found '%s'; expected a magnitude between "
             "%g and %g in SI units)", text, 1e-300, 1e300);
    return HFDEA_ERR_INPUT;
  }
  *value = v == 0.0 ? 0.0 : v;
  return HFDEA_OK;
}

/* Multiply the decimal mantissa `mant` ("-1.25") by the whole number `factor`
 * exactly: `out` gets the digits of the product without a point and *shift
 * the power of ten that places it (1.25 x 60 -> out "-7500", shift -2:
 * -7500e-2 = -75).  Returns HFDEA_OK, or HFDEA_ERR_INPUT when `out` is too
 * small (not for a mantissa that split_number accepted). */
static int scale_decimal(const char *mant, int factor, char *out, size_t size, long *shift) {
  enum { MAX_DIGITS = 2 * HFDEA_MAX_NUMBER_TEXT };
  int digit[MAX_DIGITS], n = 0, fraction = 0, seen_point = 0;
  const char *p = mant;
  char sign = 0;
  if (*p == '+' || *p == '-') sign = *p++;
  for (; *p && n < MAX_DIGITS; p++) {
    if (*p == '.') {
      seen_point = 1;
      continue;
    }
    digit[n++] = *p - '0';
    fraction += seen_point;
  }
  /* schoolbook multiplication from the last digit; the carry grows the front */
  int product[MAX_DIGITS + 8], m = 0;
  long carry = 0;
  for (int i = n - 1; i >= 0; i--) {
    long t = (long)digit[i] * factor + carry;
    product[m++] = (int)(t % 10);
    carry = t / 10;
  }
  while (carry && m < MAX_DIGITS + 8) {
    product[m++] = (int)(carry % 10);
    carry /= 10;
  }
  if ((size_t)m + 2 > size) return HFDEA_ERR_INPUT;
  size_t k = 0;
  if (sign == '-') out[k++] = '-';
  for (int i = m - 1; i >= 0; i--) out[k++] = (char)('0' + product[i]);
  out[k] = '\0';
  *shift = -fraction;
  return HFDEA_OK;
}

/* Length of `u` without trailing blanks. */
static size_t trimmed_length(const char *u) {
  size_t n = strlen(u);
  while (n && (u[n - 1] == ' ' || u[n - 1] == '\t')) n--;
  return n;
}

static const unit_def *find_unit(const char *u, size_t ulen) {
  for (int i = 0; i < N_UNITS; i++)
    if (strlen(units_[i].name) == ulen && !memcmp(units_[i].name, u, ulen)) return &units_[i];
  return NULL;
}

/* ASCII case-insensitive equality of u (length ulen) and name. */
static int same_ignoring_case(const char *u, size_t ulen, const char *name) {
  if (strlen(name) != ulen) return 0;
  for (size_t i = 0; i < ulen; i++)
    if (tolower((unsigned char)u[i]) != tolower((unsigned char)name[i])) return 0;
  return 1;
}

/* 1 when u and name differ in the case of a leading m/M: milli and mega, a
 * factor 10^9 apart (mPa is not MPa), so not a slip of case to hint at. */
static int other_prefix(const char *u, const char *name) {
  return u[0] != name[0] && (u[0] == 'm' || u[0] == 'M');
}

/* "; did you mean 'kV'?" (or "'mV' or 'MV'") for a unit written in the wrong
 * case, preferring units of dimension `want` (HFDEA_DIM_NONE: any); "" if
 * none matches. */
static void case_hint(const char *u, size_t ulen, hfdea_dimension want, char *buf,
                      size_t size) {
  buf[0] = '\0';
  for (int pass = 0; pass < 2 && !buf[0]; pass++) {
    size_t used = 0;
    int count = 0;
    for (int i = 0; i < N_UNITS; i++) {
      if (pass == 0 && want != HFDEA_DIM_NONE && units_[i].dim != want) continue;
      if (!same_ignoring_case(u, ulen, units_[i].name)) continue;
      if (other_prefix(u, units_[i].name)) continue;
      int w = snprintf(buf + used, size - used, "%s'%s'", count ? " or " : "; did you mean ",
                       units_[i].name);
      if (w < 0 || (size_t)w >= size - used) break;
      used += (size_t)w;
      count++;
    }
    if (count) snprintf(buf + used, size - used, "?");
  }
}

/* What a key of dimension d expects, for messages: "a voltage such as 250 V
 * or 2 kV, in V, mV, kV, MV"; `example` (may be NULL) replaces the generic
 * example of a plain number. */
static void expected_units(hfdea_dimension d, const char *example, char *buf, size_t size) {
  char list[512];
  if (d == HFDEA_DIM_NONE) {
    snprintf(buf, size, "a plain number without a unit, such as %s",
             example ? example : hfdea_dimension_examples(d));
    return;
  }
  hfdea_dimension_units(d, list, sizeof list);
  if (d == HFDEA_DIM_FRACTION)
    snprintf(buf, size, "a fraction such as %s", example ? example : hfdea_dimension_examples(d));
  else
    snprintf(buf, size, "a %s such as %s, in %s", hfdea_dimension_name(d),
             hfdea_dimension_examples(d), list);
}

/* Parse into SI; `want` only steers the hint of an unknown unit. */
static int parse_any(const char *text, hfdea_dimension want, const char *example,
                     double *value, hfdea_dimension *found, char *why, size_t why_size) {
  char mant[HFDEA_MAX_NUMBER_TEXT];
  long exp = 0;
  const char *unit = "";
  if (!text) text = "";
  int rc = split_number(text, mant, sizeof mant, &exp, &unit, why, why_size);
  if (rc) return rc;
  size_t ulen = trimmed_length(unit);
  if (ulen == 0) {
    *found = HFDEA_DIM_NONE;
    return to_double(text, mant, exp, value, why, why_size);
  }
  const unit_def *ud = find_unit(unit, ulen);
  if (!ud) {
    char hint[128], exp_text[640];
    case_hint(unit, ulen, want, hint, sizeof hint);
    if (want == HFDEA_DIM_NONE && !example)
      snprintf(exp_text, sizeof exp_text, "a unit such as m, mm, um, kPa, kV, ms");
    else
      expected_units(want, example, exp_text, sizeof exp_text);
    snprintf(why, why_size, "unknown unit or trailing text (found '%.*s' after the number%s; "
             "expected %s)", (int)ulen, unit, hint, exp_text);
    return HFDEA_ERR_INPUT;
  }
  *found = ud->dim;
  if (ud->factor == 1) return to_double(text, mant, exp + ud->exp10, value, why, why_size);
  char scaled[2 * HFDEA_MAX_NUMBER_TEXT];
  long shift = 0;
  if (scale_decimal(mant, ud->factor, scaled, sizeof scaled, &shift)) {
    snprintf(why, why_size, "number too long (found '%s'; expected at most %d characters)",
             text, HFDEA_MAX_NUMBER_TEXT);
    return HFDEA_ERR_INPUT;
  }
  return to_double(text, scaled, exp + ud->exp10 + shift, value, why, why_size);
}

int hfdea_parse_quantity_any(const char *text, double *value, hfdea_dimension *found,
                             char *why, size_t why_size) {
  return parse_any(text, HFDEA_DIM_NONE, NULL, value, found, why, why_size);
}

int hfdea_unit_entry(int i, const char **name, hfdea_dimension *dim, double *si) {
  if (i < 0 || i >= N_UNITS) return 0;
  char one[32];
  snprintf(one, sizeof one, "%de%d", units_[i].factor, units_[i].exp10);
  *name = units_[i].name;
  *dim = units_[i].dim;
  *si = strtod(one, NULL); /* factor x 10^exp10 correctly rounded */
  return 1;
}

/* A unit of dimension `found` is accepted for a key of dimension `expected`. */
static int dimension_fits(hfdea_dimension found, hfdea_dimension expected) {
  if (found == HFDEA_DIM_NONE) return 1; /* a plain number is SI */
  return found == expected;
}

int hfdea_parse_quantity_for(const char *text, hfdea_dimension expected, const char *example,
                             double *value, char *why, size_t why_size) {
  double v = 0.0;
  hfdea_dimension found = HFDEA_DIM_NONE;
  char scratch[256];
  if (!why || why_size == 0) {
    why = scratch;
    why_size = sizeof scratch;
  }
  int rc = parse_any(text, expected, example, &v, &found, why, why_size);
  if (rc) return rc;
  if (!dimension_fits(found, expected)) {
    const char *u = text;
    char mant[HFDEA_MAX_NUMBER_TEXT], exp_text[640];
    long exp;
    split_number(text, mant, sizeof mant, &exp, &u, scratch, sizeof scratch);
    expected_units(expected, example, exp_text, sizeof exp_text);
    if (found == HFDEA_DIM_FRACTION)
      snprintf(why, why_size, "a percentage is not accepted here (found '%s'; expected %s)",
               text, exp_text);
    else if (expected == HFDEA_DIM_NONE)
      snprintf(why, why_size, "wrong unit (found '%.*s', a %s; expected a dimensionless "
               "number: %s)", (int)trimmed_length(u), u, hfdea_dimension_name(found),
               exp_text);
    else
      snprintf(why, why_size, "wrong unit (found '%.*s', a %s; expected %s)",
               (int)trimmed_length(u), u, hfdea_dimension_name(found), exp_text);
    return HFDEA_ERR_INPUT;
  }
  *value = v;
  return HFDEA_OK;
}

int hfdea_parse_quantity(const char *text, hfdea_dimension expected, double *value,
                         char *why, size_t why_size) {
  return hfdea_parse_quantity_for(text, expected, NULL, value, why, why_size);
}

int hfdea_parse_int(const char *text, long lo, long hi, long *value, char *why,
                    size_t why_size) {
  enum { MAX_INT_DIGITS = 9 };
  const char *p = text ? text : "";
  while (*p == ' ') p++;
  int neg = 0;
  if (*p == '+' || *p == '-') neg = (*p++ == '-');
  long v = 0;
  int nd = 0;
  while (isdigit((unsigned char)*p)) {
    if (nd < MAX_INT_DIGITS + 1) v = v * 10 + (*p - '0');
    nd++;
    p++;
  }
  while (*p == ' ') p++;
  if (nd == 0 || *p != '\0') {
    snprintf(why, why_size, "not an integer (found '%s'; expected a whole number)",
             text ? text : "");
    return HFDEA_ERR_INPUT;
  }
  if (neg) v = -v;
  if (nd > MAX_INT_DIGITS || v < lo || v > hi) {
    snprintf(why, why_size, "out of range (found %s; expected an integer from %ld to %ld)",
             text, lo, hi);
    return HFDEA_ERR_INPUT;
  }
  *value = v;
  return HFDEA_OK;
}

/* Pick a display unit for messages: the SI unit with a prefix for lengths etc. */
void hfdea_format_quantity(double v, hfdea_dimension d, char *buf, size_t size) {
  typedef struct { hfdea_dimension d; double scale; const char *name; } pretty;
  static const pretty table[] = {
      {HFDEA_DIM_LENGTH, 1e-6, "um"},   {HFDEA_DIM_LENGTH, 1e-3, "mm"},
      {HFDEA_DIM_MASS, 1e-3, "g"},      {HFDEA_DIM_TIME, 1e-3, "ms"},
      {HFDEA_DIM_VOLTAGE, 1e3, "kV"},   {HFDEA_DIM_PRESSURE, 1e3, "kPa"},
      {HFDEA_DIM_PRESSURE, 1e6, "MPa"}, {HFDEA_DIM_CHARGE, 1e-9, "nC"},
  };
  const double lo_mult = 1.0, hi_mult = 1000.0;
  double a = fabs(v);
  for (size_t i = 0; i < sizeof table / sizeof table[0]; i++) {
    if (table[i].d != d) continue;
    if (a >= lo_mult * table[i].scale && a < hi_mult * table[i].scale) {
      snprintf(buf, size, "%.6g %s", v / table[i].scale, table[i].name);
      return;
    }
  }
  if (d == HFDEA_DIM_NONE || d == HFDEA_DIM_FRACTION)
    snprintf(buf, size, "%.6g", v);
  else
    snprintf(buf, size, "%.6g %s", v, hfdea_dimension_si_unit(d));
}
