/* Monotonic wall clock for statistics (s). */
#ifndef HFDEA_CLOCK_H
#define HFDEA_CLOCK_H

double hfdea_wall_clock(void);

#endif
