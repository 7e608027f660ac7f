/* The CSC pattern of src/fem against a dense boolean matrix built from the
 * same (row, col) pairs: duplicates merged, negative indices ignored, nnz
 * the number of distinct entries, columns in order with strictly increasing
 * rows, and every entry's slot found (and every absent one refused) by
 * hfdea_csc_slot. */
#include <stdio.h>
#include <stdlib.h>

#include "check.h"
#include "fem/csc_pattern.h"
#include "hfdea/status.h"
#include "workdir.h"

enum { N = 37, PAIRS = 900 };

/* A fixed pseudo-random sequence (the test is deterministic). */
static unsigned next_(unsigned *state) {
  *state = *state * 1664525u + 1013904223u;
  return *state >> 8;
}

static void test_against_dense(unsigned seed) {
  static unsigned char dense[N][N];
  for (int r = 0; r < N; r++)
    for (int c = 0; c < N; c++) dense[r][c] = 0;
  hfdea_pair_list l;
  hfdea_pair_list_init(&l, N);
  CHECK(hfdea_pair_list_reserve(&l, 16) == HFDEA_OK); /* grows past the reservation */
  unsigned s = seed;
  for (int k = 0; k < PAIRS; k++) {
    /* one in eight indices negative: such pairs are skipped entries */
    const int r = (int)(next_(&s) % (N + N / 7)) - N / 7, c = (int)(next_(&s) % N);
    CHECK(hfdea_pair_list_add(&l, r, c) == HFDEA_OK);
    if (r >= 0) dense[r][c] = 1;
  }
  CHECK(hfdea_pair_list_add(&l, 3, 3) == HFDEA_OK); /* a duplicate at least once */
  CHECK(hfdea_pair_list_add(&l, 3, 3) == HFDEA_OK);
  dense[3][3] = 1;
  hfdea_csc_pattern p;
  CHECK(hfdea_csc_pattern_build(&l, &p) == HFDEA_OK);
  hfdea_pair_list_release(&l);
  long distinct = 0;
  for (int r = 0; r < N; r++)
    for (int c = 0; c < N; c++) distinct += dense[r][c];
  CHECK(p.n == N);
  CHECK(p.nnz == distinct);
  CHECK(p.colptr[0] == 0 && p.colptr[N] == p.nnz);
  for (int c = 0; c < N; c++) {
    CHECK(p.colptr[c] <= p.colptr[c + 1]);
    for (hfdea_index k = p.colptr[c]; k < p.colptr[c + 1]; k++) {
      CHECK(dense[p.rowval[k]][c]);
      if (k > p.colptr[c]) CHECK(p.rowval[k] > p.rowval[k - 1]);
    }
  }
  for (int r = 0; r < N; r++)
    for (int c = 0; c < N; c++) {
      const hfdea_index slot = hfdea_csc_slot(&p, r, c);
      if (dense[r][c])
        CHECK(slot >= p.colptr[c] && slot < p.colptr[c + 1] && p.rowval[slot] == r);
      else
        CHECK(slot == -1);
    }
  CHECK(hfdea_csc_slot(&p, -1, 0) == -1 && hfdea_csc_slot(&p, 0, -1) == -1);
  hfdea_csc_pattern_release(&p);
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  test_against_dense(1u);
  test_against_dense(20260101u);
  CHECK_DONE();
}
