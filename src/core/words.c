/* "Did you mean": the edit distance between two words and the closest of a
 * list of candidates.  In core because every floor that reads a name from a
 * person uses it: scenario keys, table columns, command-line options. */
#include "core/words.h"

#include <string.h>

enum { EDIT_WORD = 64 }; /* characters compared of each word, with the terminator */

int hfdea_edit_distance(const char *a, const char *b) {
  int la = (int)strlen(a), lb = (int)strlen(b);
  if (la > EDIT_WORD - 1) la = EDIT_WORD - 1;
  if (lb > EDIT_WORD - 1) lb = EDIT_WORD - 1;
  int prev[EDIT_WORD], cur[EDIT_WORD];
  for (int j = 0; j <= lb; j++) prev[j] = j;
  for (int i = 1; i <= la; i++) {
    cur[0] = i;
    for (int j = 1; j <= lb; j++) {
      int sub = prev[j - 1] + (a[i - 1] != b[j - 1]);
      int del = prev[j] + 1, ins = cur[j - 1] + 1;
      cur[j] = sub < del ? (sub < ins ? sub : ins) : (del < ins ? del : ins);
    }
    memcpy(prev, cur, sizeof(int) * (size_t)(lb + 1));
  }
  return prev[lb];
}

const char *hfdea_closest_word(const char *word, const char *const *candidates, int n) {
  enum { MIN_ALLOWED = 2, LENGTH_PER_EDIT = 3 };
  int allowed = (int)strlen(word) / LENGTH_PER_EDIT;
  if (allowed < MIN_ALLOWED) allowed = MIN_ALLOWED;
  const char *best = NULL;
  int best_d = allowed + 1;
  const size_t lw0 = strlen(word);
  for (int i = 0; i < n; i++) {
    /* the length difference bounds the distance from below: a long word
     * (a 60 kB key from a fuzzer) is not compared cell by cell */
    const size_t lc = strlen(candidates[i]);
    if ((lw0 > lc ? lw0 - lc : lc - lw0) >= (size_t)best_d) continue;
    int d = hfdea_edit_distance(word, candidates[i]);
    if (d < best_d) {
      best_d = d;
      best = candidates[i];
    }
  }
  if (best) return best;
  /* an abbreviation: "mooney" for "mooney-rivlin", "geometry.inner" for "geometry.inner_radius" */
  enum { MIN_PREFIX = 3 };
  size_t lw = strlen(word);
  if (lw < MIN_PREFIX) return NULL;
  for (int i = 0; i < n; i++)
    if (!strncmp(candidates[i], word, lw)) return candidates[i];
  return NULL;
}
