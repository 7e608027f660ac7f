#!/bin/sh
# Paired whole-process timing of two commands with public tools only
# (/usr/bin/time and awk): A and B run in turn, A B A B ..., RUNS times each,
# and the ratio A/B is taken pair by pair, so a machine whose speed drifts
# during the call still gives a fair ratio.  Prints, for A and B, the
# minimum, median and maximum of the wall, user, system and CPU (user +
# system) seconds and the peak resident set, then the per-pair ratios'
# minimum, median and maximum.  Quote the medians; the spread says how
# noisy the machine was.
#   sh bench/paired.sh RUNS 'COMMAND A' 'COMMAND B'
# Each command is one string run by sh -c, its output discarded; a failing
# run stops the script.
set -e
if [ $# -ne 3 ]; then
  echo "usage: sh bench/paired.sh RUNS 'COMMAND A' 'COMMAND B'" >&2
  exit 2
fi
runs=$1 a=$2 b=$3
case $runs in '' | *[!0-9]*) echo "RUNS must be a whole number, found '$runs'" >&2; exit 2 ;; esac
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
i=1
while [ "$i" -le "$runs" ]; do
  for side in A B; do
    if [ $side = A ]; then cmd=$a; else cmd=$b; fi
    /usr/bin/time -f "%e %U %S %M" -o "$work/t" sh -c "$cmd" > /dev/null 2>&1 || {
      echo "run $i of $side failed: $cmd" >&2
      exit 1
    }
    echo "$i $side $(cat "$work/t")" >> "$work/all"
  done
  i=$((i + 1))
done
# one line per figure: A's and B's statistics, then the pairs' ratios
awk '
function stats(label, v, n,    i, j, t, med) {
  for (i = 2; i <= n; i++) for (j = i; j > 1 && v[j - 1] > v[j]; j--) { t = v[j]; v[j] = v[j - 1]; v[j - 1] = t }
  med = n % 2 ? v[(n + 1) / 2] : 0.5 * (v[n / 2] + v[n / 2 + 1])
  printf "%-14s %10.4g %10.4g %10.4g\n", label, v[1], med, v[n]
}
{ k = $2; r = $1; wall[k, r] = $3; user[k, r] = $4; sys[k, r] = $5; rss[k, r] = $6 / 1024; n = r }
END {
  printf "%-14s %10s %10s %10s\n", "", "min", "median", "max"
  split("A B", sides, " ")
  for (s = 1; s <= 2; s++) {
    k = sides[s]
    for (r = 1; r <= n; r++) w[r] = wall[k, r]; stats(k " wall s", w, n)
    for (r = 1; r <= n; r++) w[r] = user[k, r]; stats(k " user s", w, n)
    for (r = 1; r <= n; r++) w[r] = sys[k, r]; stats(k " sys s", w, n)
    for (r = 1; r <= n; r++) w[r] = user[k, r] + sys[k, r]; stats(k " cpu s", w, n)
    for (r = 1; r <= n; r++) w[r] = rss[k, r]; stats(k " peak MiB", w, n)
  }
  for (r = 1; r <= n; r++) w[r] = wall["A", r] / wall["B", r]; stats("A/B wall", w, n)
  for (r = 1; r <= n; r++) w[r] = (user["A", r] + sys["A", r]) / (user["B", r] + sys["B", r]); stats("A/B cpu", w, n)
}' "$work/all"
