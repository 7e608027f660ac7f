/* hfdea -- the whole public API in one include: load a scenario
 * (scenario.h), run its study into an output directory (study.h), read the
 * status and error trace of a call (status.h).  A program needs only
 *
 *   #include <hfdea/hfdea.h>
 *
 * and `pkg-config --cflags --libs hfdea` (or find_package(hfdea) and
 * hfdea::hfdea).  What the library does not declare here is private. */
#ifndef HFDEA_HFDEA_H
#define HFDEA_HFDEA_H

#include "hfdea/export.h"
#include "hfdea/scenario.h"
#include "hfdea/status.h"
#include "hfdea/study.h"

#endif
