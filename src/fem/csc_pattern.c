#include "fem/csc_pattern.h"

#include <stdlib.h>

#include "hfdea/status.h"

enum { PAIR_LIST_INITIAL = 1024 };
/* Keys pack (col, row) as col << KEY_SHIFT | row: unpacked by a shift and a
 * mask instead of the divisions by n of col * n + row, which dominated the
 * sort; indices below 2^32 (checked). */
enum { KEY_SHIFT = 32 };
#define KEY_ROW_MASK ((hfdea_index)0xffffffff)
#define KEY_COL(k) ((k) >> KEY_SHIFT)
#define KEY_ROW(k) ((k) & KEY_ROW_MASK)

void hfdea_pair_list_init(hfdea_pair_list *l, hfdea_index n) {
  *l = (hfdea_pair_list){0, 0, NULL, n};
}

int hfdea_pair_list_reserve(hfdea_pair_list *l, size_t count) {
  if (count <= l->capacity) return HFDEA_OK;
  hfdea_index *k = realloc(l->key, count * sizeof *k);
  if (!k) HFDEA_ERROR(HFDEA_ERR_MEMORY, "pattern pairs (%zu)", count);
  l->key = k;
  l->capacity = count;
  return HFDEA_OK;
}

int hfdea_pair_list_add(hfdea_pair_list *l, hfdea_index row, hfdea_index col) {
  if (row < 0 || col < 0) return HFDEA_OK;
  if (l->n > KEY_ROW_MASK) HFDEA_ERROR(HFDEA_ERR_UNSUPPORTED, "%lld unknowns", (long long)l->n);
  if (l->count == l->capacity)
    HFDEA_CALL(hfdea_pair_list_reserve(l, l->capacity ? 2 * l->capacity : PAIR_LIST_INITIAL));
  l->key[l->count++] = col << KEY_SHIFT | row;
  return HFDEA_OK;
}

void hfdea_pair_list_release(hfdea_pair_list *l) {
  free(l->key);
  *l = (hfdea_pair_list){0};
}

/* Sort the keys col * n + row by (col, row): a stable counting sort by row,
 * then by column, O(count + n) — the element pairs of a large mesh number in
 * the millions, where a comparison sort dominated the model setup. */
static int sort_keys(hfdea_pair_list *l) {
  const hfdea_index n = l->n;
  const size_t count = l->count;
  hfdea_index *tmp = malloc((count ? count : 1) * sizeof *tmp);
  size_t *start = malloc(((size_t)n + 1) * sizeof *start);
  if (!tmp || !start) {
    free(tmp);
    free(start);
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "sorting %zu pattern pairs", count);
  }
  for (int pass = 0; pass < 2; pass++) {
    const hfdea_index *src = pass == 0 ? l->key : tmp;
    hfdea_index *dst = pass == 0 ? tmp : l->key;
    for (hfdea_index j = 0; j <= n; j++) start[j] = 0;
    for (size_t i = 0; i < count; i++) {
      const hfdea_index d = pass == 0 ? KEY_ROW(src[i]) : KEY_COL(src[i]);
      start[d + 1]++;
    }
    for (hfdea_index j = 0; j < n; j++) start[j + 1] += start[j];
    for (size_t i = 0; i < count; i++) {
      const hfdea_index d = pass == 0 ? KEY_ROW(src[i]) : KEY_COL(src[i]);
      dst[start[d]++] = src[i];
    }
  }
  free(tmp);
  free(start);
  return HFDEA_OK;
}

int hfdea_csc_pattern_build(hfdea_pair_list *l, hfdea_csc_pattern *out) {
  const hfdea_index n = l->n;
  *out = (hfdea_csc_pattern){0};
  if (n > 0) HFDEA_CALL(sort_keys(l));
  size_t unique = 0;
  for (size_t i = 0; i < l->count; i++)
    if (i == 0 || l->key[i] != l->key[unique - 1]) l->key[unique++] = l->key[i];
  out->n = n;
  out->nnz = (hfdea_index)unique;
  out->colptr = calloc((size_t)n + 1, sizeof *out->colptr);
  out->rowval = malloc((unique ? unique : 1) * sizeof *out->rowval);
  if (!out->colptr || !out->rowval) {
    hfdea_csc_pattern_release(out);
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "pattern with %zu entries", unique);
  }
  for (size_t i = 0; i < unique; i++) {
    const hfdea_index col = KEY_COL(l->key[i]);
    out->rowval[i] = KEY_ROW(l->key[i]);
    out->colptr[col + 1]++;
  }
  for (hfdea_index j = 0; j < n; j++) out->colptr[j + 1] += out->colptr[j];
  return HFDEA_OK;
}

hfdea_index hfdea_csc_slot(const hfdea_csc_pattern *p, hfdea_index row, hfdea_index col) {
  if (row < 0 || col < 0) return -1;
  hfdea_index lo = p->colptr[col], hi = p->colptr[col + 1] - 1;
  while (lo <= hi) {
    const hfdea_index mid = lo + (hi - lo) / 2;
    if (p->rowval[mid] == row) return mid;
    if (p->rowval[mid] < row) lo = mid + 1;
    else hi = mid - 1;
  }
  return -1;
}

void hfdea_csc_pattern_release(hfdea_csc_pattern *p) {
  free(p->colptr);
  free(p->rowval);
  *p = (hfdea_csc_pattern){0};
}
