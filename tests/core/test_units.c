/* Unit conversion: every unit of the contract gives the exact SI value (the
 * correctly rounded decimal, i.e. what the C literal gives, also for min and
 * h, which are not powers of ten); wrong dimensions are errors naming the
 * expected dimension with examples and its units; a unit in the wrong case
 * gets "did you mean" (not across milli/mega); an output column's unit
 * suffix gives its dimension; % is a fraction, accepted only where a fraction is
 * expected; NaN, infinities, overflow, empty strings and trailing junk are
 * rejected; a written -0 is +0. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "hfdea/scenario.h"
#include "hfdea/status.h"
#include "core/units.h"
#include "workdir.h"



typedef struct { const char *text; hfdea_dimension dim; double si; } unit_case;

static const unit_case ok_[] = {
    {"1 m", HFDEA_DIM_LENGTH, 1.0},        {"20 mm", HFDEA_DIM_LENGTH, 20e-3},
    {"142 um", HFDEA_DIM_LENGTH, 142e-6},  {"235 \xc2\xb5m", HFDEA_DIM_LENGTH, 235e-6},
    {"235 \xce\xbcm", HFDEA_DIM_LENGTH, 235e-6}, {"50 nm", HFDEA_DIM_LENGTH, 50e-9},
    {"3 cm", HFDEA_DIM_LENGTH, 3e-2},
    {"2 kg", HFDEA_DIM_MASS, 2.0},         {"0.6 g", HFDEA_DIM_MASS, 0.6e-3},
    {"7 mg", HFDEA_DIM_MASS, 7e-6},
    {"5 s", HFDEA_DIM_TIME, 5.0},          {"1 ms", HFDEA_DIM_TIME, 1e-3},
    {"3 us", HFDEA_DIM_TIME, 3e-6},        {"3 \xc2\xb5s", HFDEA_DIM_TIME, 3e-6},
    {"0.5 Hz", HFDEA_DIM_FREQUENCY, 0.5},  {"2 kHz", HFDEA_DIM_FREQUENCY, 2e3},
    {"1 mHz", HFDEA_DIM_FREQUENCY, 1e-3},  {"1 MHz", HFDEA_DIM_FREQUENCY, 1e6},
    {"5 mHz", HFDEA_DIM_FREQUENCY, 5e-3},  {"20 ns", HFDEA_DIM_TIME, 20e-9},
    {"250 V", HFDEA_DIM_VOLTAGE, 250.0},   {"2 kV", HFDEA_DIM_VOLTAGE, 2e3},
    {"2.5 kV", HFDEA_DIM_VOLTAGE, 2.5e3},
    {"10 Pa", HFDEA_DIM_PRESSURE, 10.0},   {"64.5 kPa", HFDEA_DIM_PRESSURE, 64.5e3},
    {"17.3 kPa", HFDEA_DIM_PRESSURE, 17.3e3}, {"100 MPa", HFDEA_DIM_PRESSURE, 100e6},
    {"1.2 GPa", HFDEA_DIM_PRESSURE, 1.2e9},
    {"3 ohm", HFDEA_DIM_RESISTANCE, 3.0},  {"4 kohm", HFDEA_DIM_RESISTANCE, 4e3},
    {"10 Mohm", HFDEA_DIM_RESISTANCE, 10e6}, {"2 Gohm", HFDEA_DIM_RESISTANCE, 2e9},
    {"1e-12 S/m", HFDEA_DIM_CONDUCTIVITY, 1e-12},
    {"5 V/m", HFDEA_DIM_FIELD, 5.0},       {"80 V/um", HFDEA_DIM_FIELD, 80e6},
    {"80 V/\xc2\xb5m", HFDEA_DIM_FIELD, 80e6}, {"30 kV/mm", HFDEA_DIM_FIELD, 30e6},
    {"2 N", HFDEA_DIM_FORCE, 2.0},         {"5.9 mN", HFDEA_DIM_FORCE, 5.9e-3},
    {"1 C", HFDEA_DIM_CHARGE, 1.0},        {"50 nC", HFDEA_DIM_CHARGE, 50e-9},
    {"3 pC", HFDEA_DIM_CHARGE, 3e-12},
    {"0.01 N s/m", HFDEA_DIM_DAMPING, 0.01},
    {"970 kg/m^3", HFDEA_DIM_DENSITY, 970.0}, {"0.97 g/cm^3", HFDEA_DIM_DENSITY, 970.0},
    {"9.81 m/s^2", HFDEA_DIM_ACCELERATION, 9.81},
    {"100 V/s", HFDEA_DIM_RATE, 100.0},    {"2 kV/s", HFDEA_DIM_RATE, 2e3},
    /* plain numbers are SI; exponents combine with the unit's */
    {"1.5e-4", HFDEA_DIM_LENGTH, 1.5e-4},  {"1.5e2 um", HFDEA_DIM_LENGTH, 1.5e-4},
    {"-20 mm", HFDEA_DIM_LENGTH, -20e-3},  {"+3", HFDEA_DIM_NONE, 3.0},
    {".5", HFDEA_DIM_NONE, 0.5},           {"142um", HFDEA_DIM_LENGTH, 142e-6},
    {"0e-999", HFDEA_DIM_NONE, 0.0},
    /* the second spelling of micro everywhere, micron, Ω, superscripts */
    {"3 \xce\xbcs", HFDEA_DIM_TIME, 3e-6},   {"142 micron", HFDEA_DIM_LENGTH, 142e-6},
    {"2 \xce\xbcN", HFDEA_DIM_FORCE, 2e-6},  {"2 \xc2\xb5" "C", HFDEA_DIM_CHARGE, 2e-6},
    {"2 \xce\xbc" "C", HFDEA_DIM_CHARGE, 2e-6}, {"80 V/\xce\xbcm", HFDEA_DIM_FIELD, 80e6},
    {"10 M\xce\xa9", HFDEA_DIM_RESISTANCE, 10e6}, {"10 M\xe2\x84\xa6", HFDEA_DIM_RESISTANCE, 10e6},
    {"50 \xce\xa9", HFDEA_DIM_RESISTANCE, 50.0}, {"3 k\xce\xa9", HFDEA_DIM_RESISTANCE, 3e3},
    {"970 kg/m\xc2\xb3", HFDEA_DIM_DENSITY, 970.0}, {"0.97 g/cm\xc2\xb3", HFDEA_DIM_DENSITY, 970.0},
    {"970 kg/m3", HFDEA_DIM_DENSITY, 970.0},  {"9.81 m/s\xc2\xb2", HFDEA_DIM_ACCELERATION, 9.81},
    {"1 pS/m", HFDEA_DIM_CONDUCTIVITY, 1e-12}, {"2 nS/m", HFDEA_DIM_CONDUCTIVITY, 2e-9},
    {"3 uS/m", HFDEA_DIM_CONDUCTIVITY, 3e-6}, {"1 GHz", HFDEA_DIM_FREQUENCY, 1e9},
    /* min and h: exact, the decimal digits are multiplied before rounding
     * (0.08312022 * 60 in doubles is 4.987213199999999) */
    {"2 min", HFDEA_DIM_TIME, 120.0},         {"1.5 h", HFDEA_DIM_TIME, 5400.0},
    {"0.08312022 min", HFDEA_DIM_TIME, 4.9872132}, {"0.7922961 h", HFDEA_DIM_TIME, 2852.26596},
    {"35224.58 min", HFDEA_DIM_TIME, 2113474.8}, {"-1.25e-3 min", HFDEA_DIM_TIME, -0.075},
    {"1e2 h", HFDEA_DIM_TIME, 360000.0},
    /* % is a fraction; a plain number is one too */
    {"40 %", HFDEA_DIM_FRACTION, 0.4},        {"40%", HFDEA_DIM_FRACTION, 0.4},
    {"0.4", HFDEA_DIM_FRACTION, 0.4},         {"1e-4 %", HFDEA_DIM_FRACTION, 1e-6},
    {"12.5 %", HFDEA_DIM_FRACTION, 0.125},
};

typedef struct { const char *text; hfdea_dimension dim; const char *why_has; } bad_case;

static const bad_case bad_[] = {
    {"142 kg", HFDEA_DIM_LENGTH, "expected a length"},
    {"2 kV", HFDEA_DIM_PRESSURE, "expected a pressure"},
    {"5 ms", HFDEA_DIM_VOLTAGE, "expected a voltage"},
    {"1 Hz", HFDEA_DIM_TIME, "expected a time"},
    {"3 mm", HFDEA_DIM_NONE, "dimensionless"},
    {"50 nC", HFDEA_DIM_VOLTAGE, "a charge"},
    {"nan", HFDEA_DIM_NONE, "finite"},        {".nan", HFDEA_DIM_NONE, "finite"},
    {"NaN um", HFDEA_DIM_LENGTH, "finite"},   {"inf", HFDEA_DIM_NONE, "finite"},
    {"-.inf", HFDEA_DIM_NONE, "finite"},      {"Infinity", HFDEA_DIM_NONE, "finite"},
    {"1e999", HFDEA_DIM_NONE, "out of range"}, {"1e-999", HFDEA_DIM_NONE, "out of range"},
    {"1e400 um", HFDEA_DIM_LENGTH, "out of range"},
    {"", HFDEA_DIM_NONE, "empty"},            {"   ", HFDEA_DIM_LENGTH, "empty"},
    {"abc", HFDEA_DIM_NONE, "not a number"},  {"1.2.3", HFDEA_DIM_NONE, "trailing"},
    {"20 mm abc", HFDEA_DIM_LENGTH, "trailing"}, {"20 furlong", HFDEA_DIM_LENGTH, "unknown unit"},
    {"0x10", HFDEA_DIM_NONE, "trailing"},     {"1_000", HFDEA_DIM_NONE, "trailing"},
    {"12e", HFDEA_DIM_NONE, "trailing"},
    /* the expected dimension with examples and every accepted unit */
    {"5 ms", HFDEA_DIM_VOLTAGE, "expected a voltage such as 250 V or 2 kV, in V, mV, kV, MV)"},
    {"2 kV", HFDEA_DIM_LENGTH, "expected a length such as 142 um or 20 mm, in m, cm, mm, um"},
    {"20 furlong", HFDEA_DIM_LENGTH, "expected a length such as 142 um or 20 mm"},
    /* case hints */
    {"4 kv", HFDEA_DIM_VOLTAGE, "(found 'kv' after the number; did you mean 'kV'?; expected a "
                                "voltage such as 250 V or 2 kV"},
    {"3 Mpa", HFDEA_DIM_PRESSURE, "did you mean 'MPa'?"},
    {"3 mv", HFDEA_DIM_VOLTAGE, "did you mean 'mV'?"}, /* not 'MV': m is milli */
    {"3 KG/M^3", HFDEA_DIM_DENSITY, "did you mean 'kg/m^3'?"},
    {"3 hz", HFDEA_DIM_FREQUENCY, "did you mean 'Hz'?"},
    {"3 mhz", HFDEA_DIM_FREQUENCY, "did you mean 'mHz'?"},
    {"3 Khz", HFDEA_DIM_FREQUENCY, "did you mean 'kHz'?"},
    {"3 kpa", HFDEA_DIM_LENGTH, "did you mean 'kPa'?"}, /* another dimension: still a hint */
    /* % only for fractions */
    {"20 %", HFDEA_DIM_NONE, "a percentage is not accepted here (found '20 %'; expected a plain "
                             "number"},
    {"20 %", HFDEA_DIM_LENGTH,
     "a percentage is not accepted here (found '20 %'; expected a length"},
    {"0.4 mm", HFDEA_DIM_FRACTION, "wrong unit (found 'mm', a length; expected a fraction"},
};

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  char why[512];
  for (size_t i = 0; i < sizeof ok_ / sizeof ok_[0]; i++) {
    double v = -1;
    int rc = hfdea_parse_quantity(ok_[i].text, ok_[i].dim, &v, why, sizeof why);
    CHECKF(rc == HFDEA_OK, "'%s': %s", ok_[i].text, why);
    CHECKF(rc != HFDEA_OK || v == ok_[i].si, "'%s' -> %.17g, expected exactly %.17g",
          ok_[i].text, v, ok_[i].si);
  }
  for (size_t i = 0; i < sizeof bad_ / sizeof bad_[0]; i++) {
    double v = 12345;
    why[0] = '\0';
    int rc = hfdea_parse_quantity(bad_[i].text, bad_[i].dim, &v, why, sizeof why);
    CHECKF(rc == HFDEA_ERR_INPUT, "'%s' was accepted (%g)", bad_[i].text, v);
    CHECKF(v == 12345, "'%s' wrote the output on error", bad_[i].text);
    CHECKF(strstr(why, bad_[i].why_has) != NULL, "'%s': message '%s' lacks '%s'",
          bad_[i].text, why, bad_[i].why_has);
    CHECKF(strstr(why, "found") && strstr(why, "expected"), "'%s': '%s' lacks found/expected",
          bad_[i].text, why);
  }
  /* every dimension has a name and an SI unit, and every unit's SI unit parses */
  for (int d = HFDEA_DIM_LENGTH; d <= HFDEA_DIM_RATE; d++) {
    char text[64];
    double v = 0;
    snprintf(text, sizeof text, "7 %s", hfdea_dimension_si_unit((hfdea_dimension)d));
    CHECKF(hfdea_parse_quantity(text, (hfdea_dimension)d, &v, why, sizeof why) == HFDEA_OK &&
              v == 7.0, "'%s' as %s: %s", text, hfdea_dimension_name((hfdea_dimension)d), why);
  }
  /* parse_quantity_any reports the dimension written */
  {
    double v;
    hfdea_dimension d;
    CHECKF(hfdea_parse_quantity_any("2 kV", &v, &d, why, sizeof why) == HFDEA_OK &&
              d == HFDEA_DIM_VOLTAGE && v == 2000.0, "any: 2 kV");
    CHECKF(hfdea_parse_quantity_any("5", &v, &d, why, sizeof why) == HFDEA_OK &&
              d == HFDEA_DIM_NONE, "any: 5");
  }
  /* milli and mega differ in case only: 3 mPa (a real unit the table lacks)
   * must not be hinted as 3 MPa, 10^9 larger */
  {
    double v;
    CHECKF(hfdea_parse_quantity("3 mPa", HFDEA_DIM_PRESSURE, &v, why, sizeof why) ==
              HFDEA_ERR_INPUT && strstr(why, "unknown unit") && !strstr(why, "did you mean"),
          "3 mPa: %s", why);
  }
  /* an output name's unit suffix gives its dimension; the longest suffix wins */
  {
    typedef struct { const char *name; hfdea_dimension dim; const char *unit; } column_case;
    static const column_case cols[] = {
        {"steady.blocked_force_N", HFDEA_DIM_FORCE, "N"},
        {"max_field_V_m", HFDEA_DIM_FIELD, "V/m"},
        {"history.time_s", HFDEA_DIM_TIME, "s"},
        {"summary.reference.length_m", HFDEA_DIM_LENGTH, "m"},
        {"hanging_mass_kg", HFDEA_DIM_MASS, "kg"},
        {"lumen_pressure_Pa", HFDEA_DIM_PRESSURE, "Pa"},
        {"capacitance_F", HFDEA_DIM_CAPACITANCE, "F"},
        {"charge_C", HFDEA_DIM_CHARGE, "C"},
        {"resonance_frequency_Hz", HFDEA_DIM_FREQUENCY, "Hz"},
        {"mass_velocity_m_s", HFDEA_DIM_NONE, "m/s"},  /* not a time */
        {"inner_charge_density_C_m2", HFDEA_DIM_NONE, "C/m^2"},
        {"energy_density_J_m3", HFDEA_DIM_NONE, "J/m^3"},
        {"loop_area_strain_V", HFDEA_DIM_NONE, "strain x V"}, /* not a voltage */
        {"steady.axial_strain", HFDEA_DIM_FRACTION, ""},
        {"summary.prestretch", HFDEA_DIM_FRACTION, ""},
        {"N", HFDEA_DIM_FRACTION, ""}, /* a suffix needs its '_' */
    };
    for (size_t i = 0; i < sizeof cols / sizeof cols[0]; i++) {
      const char *unit = NULL;
      const hfdea_dimension d = hfdea_column_dimension(cols[i].name, &unit);
      CHECKF(d == cols[i].dim && unit && !strcmp(unit, cols[i].unit), "%s: %s '%s'",
             cols[i].name, hfdea_dimension_name(d), unit ? unit : "(null)");
    }
  }
  /* the key's own example in the message of a plain number */
  {
    double v;
    CHECKF(hfdea_parse_quantity_for("20 %", HFDEA_DIM_NONE, "1.2", &v, why, sizeof why) ==
              HFDEA_ERR_INPUT && strstr(why, "expected a plain number without a unit, such as 1.2"),
          "percent for a stretch: %s", why);
    /* -0 is stored as +0 (so a printed 0 reads back bit for bit) */
    CHECKF(hfdea_parse_quantity("-0", HFDEA_DIM_NONE, &v, why, sizeof why) == HFDEA_OK && v == 0 &&
              !signbit(v), "-0 -> +0");
    CHECKF(hfdea_parse_quantity("-0.0 V", HFDEA_DIM_VOLTAGE, &v, why, sizeof why) == HFDEA_OK &&
              !signbit(v), "-0.0 V -> +0");
  }
  /* the unit table lists every unit it accepts: each parses, to its dimension */
  for (int d = HFDEA_DIM_LENGTH; d <= HFDEA_DIM_FRACTION; d++) {
    char list[512], text[64];
    hfdea_dimension_units((hfdea_dimension)d, list, sizeof list);
    CHECKF(list[0] != '\0', "no units for %s", hfdea_dimension_name((hfdea_dimension)d));
    for (char *u = strtok(list, ","); u; u = strtok(NULL, ",")) {
      while (*u == ' ') u++;
      snprintf(text, sizeof text, "1 %s", u);
      double v = 0;
      hfdea_dimension found = HFDEA_DIM_NONE;
      CHECKF(hfdea_parse_quantity_any(text, &v, &found, why, sizeof why) == HFDEA_OK &&
                found == (hfdea_dimension)d && v > 0, "'%s': %s", text, why);
    }
  }
  /* integers */
  {
    long v;
    CHECKF(hfdea_parse_int("40", 1, 100, &v, why, sizeof why) == HFDEA_OK && v == 40, "int 40");
    CHECKF(hfdea_parse_int("4.5", 1, 100, &v, why, sizeof why) != HFDEA_OK, "int 4.5");
    CHECKF(hfdea_parse_int("1e3", 1, 10000, &v, why, sizeof why) != HFDEA_OK, "int 1e3");
    CHECKF(hfdea_parse_int("99999999999", 1, 100, &v, why, sizeof why) != HFDEA_OK, "int big");
  }
  CHECK_DONE();
}
