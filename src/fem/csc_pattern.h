/* Compressed-sparse-column pattern built once from the (row, col) pairs that
 * the elements touch, and the lookup that turns an element entry into a slot
 * of the values array. */
#ifndef HFDEA_FEM_CSC_PATTERN_H
#define HFDEA_FEM_CSC_PATTERN_H

#include <stddef.h>

#include "core/index.h"

typedef struct hfdea_csc_pattern {
  hfdea_index n;       /* square: n x n                    */
  hfdea_index nnz;
  hfdea_index *colptr; /* n + 1                            */
  hfdea_index *rowval; /* nnz, sorted within each column    */
} hfdea_csc_pattern;

/* A growable list of (row, col) pairs, duplicates allowed. */
typedef struct hfdea_pair_list {
  size_t count, capacity;
  hfdea_index *key; /* col << 32 | row: ordered by (col, row), unpacked by shifts */
  hfdea_index n;
} hfdea_pair_list;

void hfdea_pair_list_init(hfdea_pair_list *l, hfdea_index n);
/* Make room for `count` pairs in all (the list still grows beyond).
 * HFDEA_ERR_MEMORY on failure. */
int hfdea_pair_list_reserve(hfdea_pair_list *l, size_t count);
/* Add pair (row, col); negative indices are ignored.  HFDEA_ERR_MEMORY on failure. */
int hfdea_pair_list_add(hfdea_pair_list *l, hfdea_index row, hfdea_index col);
void hfdea_pair_list_release(hfdea_pair_list *l);

/* Sort and deduplicate the pairs into a pattern (consumes the list's order).
 *   l    in/out  pairs (sorted in place)
 *   out  out     pattern (hfdea_csc_pattern_release) */
int hfdea_csc_pattern_build(hfdea_pair_list *l, hfdea_csc_pattern *out);

/* Slot of entry (row, col) or -1 when outside the pattern (or indices < 0). */
hfdea_index hfdea_csc_slot(const hfdea_csc_pattern *p, hfdea_index row, hfdea_index col);

void hfdea_csc_pattern_release(hfdea_csc_pattern *p);

#endif
