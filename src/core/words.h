/* "Did you mean": edit distance and the closest candidate (words.c). */
#ifndef HFDEA_CORE_WORDS_H
#define HFDEA_CORE_WORDS_H

/* Levenshtein distance between two strings (each truncated to 63 characters).
 *   a, b  in  NUL-terminated words */
int hfdea_edit_distance(const char *a, const char *b);

/* The closest of `n` candidates to `word` within a sensible distance (a
 * third of its length, at least 2 edits), else a candidate it abbreviates
 * (at least 3 characters), else NULL.
 *   word        in  what was written
 *   candidates  in  n known words (the result points at one of them) */
const char *hfdea_closest_word(const char *word, const char *const *candidates, int n);

#endif
