/* The one unit table and the quantity parser (units.c): "<number> <unit>"
 * to SI for scenario keys, CSV column headers ("voltage_kV") and messages.
 * In core because every reader of a person's numbers uses it (the scenario
 * loader, the table reader of output/, the fit command); the dimensions
 * themselves are public (hfdea/scenario.h: hfdea_dimension,
 * hfdea_parse_quantity). */
#ifndef HFDEA_CORE_UNITS_H
#define HFDEA_CORE_UNITS_H

#include <stddef.h>

#include "hfdea/scenario.h"

enum { HFDEA_MAX_NUMBER_TEXT = 128 }; /* characters of one number as written */

/* As hfdea_parse_quantity, but any dimension is accepted: `*found` receives the
 * dimension of the unit written (HFDEA_DIM_NONE for a bare number). */
int hfdea_parse_quantity_any(const char *text, double *value, hfdea_dimension *found,
                             char *why, size_t why_size);

/* The i-th unit of the one unit table (0-based), for readers that take units
 * from elsewhere (CSV column headers such as voltage_kV): so the table stays
 * the single list of units.
 *   name  out  the unit as written ("kV"; static storage)
 *   dim   out  its dimension
 *   si    out  the SI value of one unit (1e3 for kV, 60 for min)
 * Returns 1, or 0 when i is past the last unit. */
int hfdea_unit_entry(int i, const char **name, hfdea_dimension *dim, double *si);

/* As hfdea_parse_quantity; `example` (may be NULL) is the key's own example
 * value, quoted in the message when a plain number or a fraction is expected. */
int hfdea_parse_quantity_for(const char *text, hfdea_dimension expected, const char *example,
                             double *value, char *why, size_t why_size);

/* The dimension of an output column or summary key from its unit suffix
 * (src/output/schema.h: "each name carries its unit"): blocked_force_N is a
 * force, max_field_V_m a field (a '/' is written '_', "^3" as "3"); the
 * longest suffix wins, so mass_velocity_m_s is not a time.  A name without a
 * unit suffix (axial_strain, prestretch) is dimensionless: HFDEA_DIM_FRACTION
 * (a bare number or a percentage).
 *   name  in   the column or key name (no "steady." prefix needed: the last
 *              '.'-component is read)
 *   unit  out  the SI unit the name carries ("N", "J/m^3"), or "" without one
 * Returns the dimension; HFDEA_DIM_NONE for a unit the table has no
 * dimension for (J, J/m^3, C/m^2, m/s, S, deg): then only a bare number in
 * `*unit` can be given. */
hfdea_dimension hfdea_column_dimension(const char *name, const char **unit);

/* Two typical values of dimension d ("250 V or 2 kV"; static storage). */
const char *hfdea_dimension_examples(hfdea_dimension d);

/* Every accepted unit of dimension d, ", "-separated, into buf (the one unit
 * table, units.c). */
void hfdea_dimension_units(hfdea_dimension d, char *buf, size_t size);

/* Parse a decimal integer (no fraction, no exponent) within [lo, hi]. */
int hfdea_parse_int(const char *text, long lo, long hi, long *value, char *why,
                    size_t why_size);

/* Format an SI value of dimension d as "142 um"-style text for messages. */
void hfdea_format_quantity(double v, hfdea_dimension d, char *buf, size_t size);

#endif
