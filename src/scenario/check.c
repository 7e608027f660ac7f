/* The rules a scenario struct must satisfy: ranges of every meaningful key and
 * the cross-field rules.  Shared by the loader (with file locations) and by
 * hfdea_scenario_set_number (sweeps; no locations). */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "core/words.h"
#include "hfdea/status.h"
#include "scenario/scenario_impl.h"

/* Messages are built in bounded buffers and truncated on purpose when a user
 * writes absurdly long keys or values. */
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wformat-truncation"
#endif

enum { PREFIX_LEN = HFDEA_PATH_LEN + 64, WHAT_LEN = 1536, VALUE_LEN = 64, TEXT_LEN = 256 };

#define WHOLE_STEP_TOL 1e-9 /* (max - start)/step must be this close to a whole number */
#define MAX_CHARGE 1.0      /* C: upper bound of a charge protocol                      */
#define MIN_REVOLVE_SEGMENTS 3 /* output.revolve: fewer cannot enclose the axis         */

/* The location prefix of a value from `o` ("file:line:col: ", "--set KEY: "),
 * or "" when `o` is a default. */
static void source_prefix(const check_ctx *c, const key_src *o, char *buf, size_t size) {
  buf[0] = '\0';
  if (o->origin == SRC_FILE)
    snprintf(buf, size, "%s:%d:%d: ", c->file, o->line, o->column);
  else if (o->origin == SRC_SET)
    snprintf(buf, size, "--set %s: ", o->set);
}

/* The location prefix of key k ("file:line:col: ", "--set KEY: " or ""). */
static void location_prefix(const check_ctx *c, int k, char *buf, size_t size) {
  buf[0] = '\0';
  if (!c->file) return;
  if (k >= 0 && c->src) {
    source_prefix(c, &c->src[k], buf, size);
    if (buf[0]) return;
    /* a default: point at the key's section when the file has it */
    if (c->sec) {
      char parent[HFDEA_KEY_LEN];
      const char *path = hfdea_key_get(k)->path;
      const char *dot = strrchr(path, '.');
      size_t n = dot ? (size_t)(dot - path) : 0;
      if (n >= sizeof parent) n = sizeof parent - 1;
      memcpy(parent, path, n);
      parent[n] = '\0';
      int si = hfdea_section_find(parent);
      if (si > 0) source_prefix(c, &c->sec[si], buf, size);
      if (buf[0]) return;
    }
  }
  snprintf(buf, size, "%s:1:1: ", c->file);
}

void hfdea_check_report(check_ctx *c, int k, const char *fmt, ...) {
  char prefix[PREFIX_LEN], what[WHAT_LEN];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(what, sizeof what, fmt, ap);
  va_end(ap);
  location_prefix(c, k, prefix, sizeof prefix);
  hfdea_diag_addf(c->diag, "%s%s: %s", prefix, k >= 0 ? hfdea_key_get(k)->path : "file",
                  what);
  c->n_errors++;
}

void hfdea_check_report_at(check_ctx *c, const key_src *o, const char *path, const char *fmt,
                           ...) {
  char prefix[PREFIX_LEN] = "", what[WHAT_LEN];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(what, sizeof what, fmt, ap);
  va_end(ap);
  if (c->file) source_prefix(c, o, prefix, sizeof prefix);
  if (c->file && !prefix[0]) snprintf(prefix, sizeof prefix, "%s:1:1: ", c->file);
  hfdea_diag_addf(c->diag, "%s%s: %s", prefix, path, what);
  c->n_errors++;
}

/* Index of a key that must exist. */
static int K(const char *path) { return hfdea_key_find(path); }

static int usable(const check_ctx *c, int k) { return !c->bad || !c->bad[k]; }

static int given(const check_ctx *c, int k) {
  return c->src && c->src[k].origin != SRC_DEFAULT;
}

/* The first of a, b that was given (for messages about a pair), else a. */
static int pick(const check_ctx *c, int a, int b) {
  if (given(c, a)) return a;
  if (given(c, b)) return b;
  return a;
}

/* Value of key k as the user wrote it (or formatted from SI). */
static void shown(const check_ctx *c, const hfdea_scenario *s, int k, double v, char *buf,
                  size_t size) {
  if (c->src && c->src[k].origin != SRC_DEFAULT && c->src[k].node &&
      c->src[k].node->type == YN_SCALAR) {
    snprintf(buf, size, "%s", c->src[k].node->text);
    return;
  }
  hfdea_format_quantity(v, hfdea_key_dimension(s, k), buf, size);
}

static double num(const hfdea_scenario *s, int k) {
  const key_info *ki = hfdea_key_get(k);
  const char *p = (const char *)s + ki->offset;
  if (ki->kind == KEY_NUMBER) {
    double v;
    memcpy(&v, p, sizeof v);
    return v;
  }
  int i;
  memcpy(&i, p, sizeof i);
  return (double)i;
}

/* Range rule of one numeric key. */
static void check_range(const hfdea_scenario *s, check_ctx *c, int k, double lo, double hi,
                        unsigned flags) {
  double v = num(s, k);
  int lo_ok = (flags & KEYF_LO_OPEN) ? v > lo : v >= lo;
  int hi_ok = (flags & KEYF_HI_OPEN) ? v < hi : v <= hi;
  if (lo_ok && hi_ok) return;
  hfdea_dimension d = hfdea_key_dimension(s, k);
  char found[VALUE_LEN], a[VALUE_LEN], b[VALUE_LEN];
  shown(c, s, k, v, found, sizeof found);
  hfdea_format_quantity(lo, d, a, sizeof a);
  hfdea_format_quantity(hi, d, b, sizeof b);
  const char *lo_op = (flags & KEYF_LO_OPEN) ? "<" : "<=";
  const char *hi_op = (flags & KEYF_HI_OPEN) ? "<" : "<=";
  if (lo == hi)
    hfdea_check_report(c, k, "must be %s (found %s; expected %s)", a, found, a);
  else if (!lo_ok && lo == 0 && (flags & KEYF_LO_OPEN))
    hfdea_check_report(c, k, "must be positive (found %s; expected %s %s value %s %s)", found,
                       a, lo_op, hi_op, b);
  else if (!lo_ok && lo == 0)
    hfdea_check_report(c, k, "must not be negative (found %s; expected %s %s value %s %s)",
                       found, a, lo_op, hi_op, b);
  else if (!lo_ok)
    hfdea_check_report(c, k, "too small (found %s; expected %s %s value %s %s)", found, a,
                       lo_op, hi_op, b);
  else
    hfdea_check_report(c, k, "too large (found %s; expected %s %s value %s %s)", found, a,
                       lo_op, hi_op, b);
}

static void check_ranges(const hfdea_scenario *s, check_ctx *c) {
  int kmax = K("protocol.max");
  for (int k = 0; k < hfdea_key_count(); k++) {
    const key_info *ki = hfdea_key_get(k);
    if (ki->kind != KEY_NUMBER && ki->kind != KEY_INT) continue;
    if (!hfdea_key_active(s, k) || !hfdea_key_used(s, k) || !usable(c, k)) continue;
    if (hfdea_key_is_list(s, k)) continue; /* ogden's moduli: each checked by the loader */
    if (k == kmax) {
      if (s->protocol.type == HFDEA_PROTOCOL_CHARGE)
        check_range(s, c, k, 0, MAX_CHARGE, KEYF_LO_OPEN);
      else
        check_range(s, c, k, ki->lo, ki->hi, 0);
      continue;
    }
    /* a derived wall thickness is wrong only because the radii are: said there */
    if (k == K("geometry.wall_thickness") && !given(c, k) &&
        !(s->geometry.inner_radius < s->geometry.outer_radius))
      continue;
    check_range(s, c, k, ki->lo, ki->hi, ki->flags);
  }
}

static void check_geometry(const hfdea_scenario *s, check_ctx *c) {
  int ka = K("geometry.inner_radius"), kb = K("geometry.outer_radius");
  if (!usable(c, ka) || !usable(c, kb)) return;
  if (s->geometry.inner_radius >= s->geometry.outer_radius) {
    char a[VALUE_LEN], b[VALUE_LEN];
    shown(c, s, ka, s->geometry.inner_radius, a, sizeof a);
    shown(c, s, kb, s->geometry.outer_radius, b, sizeof b);
    int k = pick(c, ka, kb);
    if (k == ka)
      hfdea_check_report(c, k, "must be smaller than outer_radius (%s >= %s)", a, b);
    else
      hfdea_check_report(c, k, "must be larger than inner_radius (%s <= %s)", b, a);
  }
}

static void check_coverage(const hfdea_scenario *s, check_ctx *c) {
  int k = K("electrodes.outer_coverage");
  if (!usable(c, k)) return;
  const double *cv = s->electrodes.outer_coverage;
  if (!(cv[0] >= 0 && cv[0] <= 1 && cv[1] >= 0 && cv[1] <= 1))
    hfdea_check_report(c, k, "fractions of the length must lie in [0, 1] (found [%g, %g]; "
                       "expected 0 <= c0 < c1 <= 1)", cv[0], cv[1]);
  else if (!(cv[0] < cv[1]))
    hfdea_check_report(c, k, "start must be below end (found [%g, %g]; expected c0 < c1)",
                       cv[0], cv[1]);
}

/* The numbers of the list keys the loader checks item by item (with their
 * locations), again for a scenario changed by hfdea_scenario_set_number: a
 * sweep point's branch modulus or Ogden term. */
static void check_list_items(const hfdea_scenario *s, check_ctx *c) {
  const int kb = K("material.viscoelastic");
  for (int i = 0; usable(c, kb) && hfdea_key_used(s, kb) && i < s->material.n_branches; i++) {
    const hfdea_maxwell_branch *b = &s->material.branch[i];
    if (!(b->shear_modulus > 0 && b->shear_modulus <= HFDEA_MAX_BRANCH_MODULUS))
      hfdea_check_report(c, kb, "branch %d: shear_modulus out of range (found %g Pa; expected "
                         "0 < value <= %g Pa)", i, b->shear_modulus, HFDEA_MAX_BRANCH_MODULUS);
    if (!(b->relaxation_time > 0 && b->relaxation_time <= HFDEA_MAX_BRANCH_TIME))
      hfdea_check_report(c, kb, "branch %d: relaxation_time out of range (found %g s; expected "
                         "0 < value <= %g s)", i, b->relaxation_time, HFDEA_MAX_BRANCH_TIME);
  }
  const hfdea_hyperelastic *h = &s->material.hyperelastic;
  if (h->model != HFDEA_HYPER_OGDEN) return;
  const int km = K("material.hyperelastic.mu"), ka = K("material.hyperelastic.alpha");
  const key_info *im = hfdea_key_get(km), *ia = hfdea_key_get(ka);
  for (int p = 0; p < h->n_terms; p++) {
    if (usable(c, km) && !(h->mu_p[p] > im->lo && h->mu_p[p] <= im->hi))
      hfdea_check_report(c, km, "term %d: out of range (found %g Pa; expected 0 < mu_p <= %g "
                         "Pa)", p, h->mu_p[p], im->hi);
    if (usable(c, ka) && !(h->alpha_p[p] != 0.0 && fabs(h->alpha_p[p]) <= ia->hi))
      hfdea_check_report(c, ka, "term %d: out of range (found %g; expected 0 < |alpha_p| <= "
                         "%g)", p, h->alpha_p[p], ia->hi);
  }
}

static void check_protocol(const hfdea_scenario *s, check_ctx *c) {
  const hfdea_protocol *p = &s->protocol;
  int kstart = K("protocol.start"), kstep = K("protocol.step"), kmax = K("protocol.max");
  int kdwell = K("protocol.dwell"), krise = K("protocol.rise_time");
  char a[VALUE_LEN], b[VALUE_LEN];
  if (p->type == HFDEA_PROTOCOL_STAIRCASE || p->type == HFDEA_PROTOCOL_RAMP) {
    if (usable(c, kstart) && usable(c, kmax) && !(p->max > p->start)) {
      shown(c, s, kmax, p->max, a, sizeof a);
      shown(c, s, kstart, p->start, b, sizeof b);
      int k = pick(c, kmax, kstart);
      hfdea_check_report(c, k, "max must be larger than start (%s <= %s)", a, b);
    } else if (p->type == HFDEA_PROTOCOL_STAIRCASE && usable(c, kstart) && usable(c, kmax) &&
               usable(c, kstep) && p->step > 0) {
      double n = (p->max - p->start) / p->step;
      double whole = floor(n + 0.5);
      if (fabs(n - whole) > WHOLE_STEP_TOL * (whole > 1 ? whole : 1)) {
        int k = pick(c, kmax, kstep);
        shown(c, s, kmax, p->max, a, sizeof a);
        shown(c, s, kstep, p->step, b, sizeof b);
        hfdea_check_report(c, k, "max is not reached in whole steps from start (found "
                           "(max - start)/step = %.10g with max %s, step %s; expected a whole "
                           "number)", n, a, b);
      } else if (whole > HFDEA_MAX_LEVELS) {
        hfdea_check_report(c, pick(c, kstep, kmax), "too many levels (found %.0f; expected at "
                           "most %d)", whole, HFDEA_MAX_LEVELS);
      }
    }
  }
  if (p->type == HFDEA_PROTOCOL_STAIRCASE && usable(c, kdwell) && usable(c, krise) &&
      p->dwell > 0 && !(p->rise_time < p->dwell)) {
    shown(c, s, krise, p->rise_time, a, sizeof a);
    shown(c, s, kdwell, p->dwell, b, sizeof b);
    hfdea_check_report(c, pick(c, krise, kdwell), "rise_time must be shorter than dwell (%s "
                       ">= %s)", a, b);
  }
}

static void check_frequency_response(const hfdea_scenario *s, check_ctx *c) {
  int kf = K("frequency_response.frequencies.from"), kt = K("frequency_response.frequencies.to");
  if (!usable(c, kf) || !usable(c, kt)) return;
  if (!(s->frequency_response.f_from < s->frequency_response.f_to)) {
    char a[VALUE_LEN], b[VALUE_LEN];
    shown(c, s, kf, s->frequency_response.f_from, a, sizeof a);
    shown(c, s, kt, s->frequency_response.f_to, b, sizeof b);
    hfdea_check_report(c, pick(c, kf, kt), "from must be below to (%s >= %s)", a, b);
  }
}

/* Every numeric key path, for "did you mean" on sweep keys. */
static const char *closest_numeric(const char *word) {
  const char *cand[128];
  int n = 0;
  for (int k = 0; k < hfdea_key_count() && n < (int)(sizeof cand / sizeof cand[0]); k++)
    if (hfdea_scenario_key_is_numeric(hfdea_key_get(k)->path)) cand[n++] = hfdea_key_get(k)->path;
  return hfdea_closest_word(word, cand, n);
}

static void check_keyname(const hfdea_scenario *s, check_ctx *c, int k) {
  (void)s;
  const char *name = (const char *)s + hfdea_key_get(k)->offset;
  if (!name[0] || hfdea_scenario_key_is_numeric(name)) return;
  const char *hint = closest_numeric(name);
  char h[HFDEA_KEY_LEN + 32] = "";
  if (hint) snprintf(h, sizeof h, "; did you mean '%s'?", hint);
  hfdea_check_report(c, k, "not a numeric scenario key (found '%s'; expected a key such as "
                     "geometry.inner_radius)%s", name, h);
}

static void check_sweep(const hfdea_scenario *s, check_ctx *c) {
  int kstudy = K("study");
  if (s->study == HFDEA_STUDY_SWEEP && !s->has_sweep) {
    hfdea_check_report(c, kstudy, "a sweep study needs a sweep: section (found no sweep:; "
                       "expected sweep: {parameter: ..., values: [...]})");
    return;
  }
  if (!s->has_sweep || s->study != HFDEA_STUDY_SWEEP) return;
  int kp = K("sweep.parameter"), kh = K("sweep.hold"), ki = K("sweep.inner_study");
  /* the swept keys against the scenario, the hold rule and the points:
   * sweep_finish.c, with the locations of the keys and points */
  if (usable(c, kp)) check_keyname(s, c, kp);
  if (usable(c, kh)) check_keyname(s, c, kh);
  if (usable(c, ki) && s->sweep.inner_study != HFDEA_STUDY_STATIC &&
      s->sweep.inner_study != HFDEA_STUDY_TRANSIENT)
    hfdea_check_report(c, ki, "not a study a sweep can repeat (found %s; expected static or "
                       "transient)", hfdea_study_name(s->sweep.inner_study));
}

static void check_misc(const hfdea_scenario *s, check_ctx *c) {
  int kd = K("load.mass_damping"), kn = K("name"), ko = K("output.directory");
  if (s->load.fixed_length && s->load.mass_damping > 0 && usable(c, kd))
    hfdea_check_report(c, kd, "has no effect when load.fixed_length is true (found %g N s/m; "
                       "expected 0)", s->load.mass_damping);
  if (usable(c, kn)) {
    const char *p = s->name;
    int ok = p[0] != '\0';
    for (; *p; p++)
      if (!((*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z') || (*p >= '0' && *p <= '9') ||
            *p == '-' || *p == '_' || *p == '.'))
        ok = 0;
    if (!ok || s->name[0] == '.')
      hfdea_check_report(c, kn, "not usable in file names (found '%s'; expected letters, "
                         "digits, '-', '_' and '.', not starting with '.')", s->name);
  }
  /* a feed end means something only for a resistive electrode */
  const int kf = K("electrodes.feed");
  if (usable(c, kf) && s->electrodes.feed != HFDEA_FEED_TOP && hfdea_key_used(s, kf) &&
      !(s->electrodes.core_conductivity > 0.0) && !(s->electrodes.outer_sheet_resistance > 0.0))
    hfdea_check_report(c, kf, "has no effect on ideal electrodes (found %s; expected top, or "
                       "electrodes.core_conductivity or outer_sheet_resistance given)",
                       s->electrodes.feed == HFDEA_FEED_BOTH ? "both" : "bottom");
  /* a relaxing dielectric's ohmic current is not modelled (docs/dielectric-relaxation.md) */
  const int kl = K("electrodes.leakage_conductivity"), kdr = K("material.dielectric_relaxation");
  if (usable(c, kl) && usable(c, kdr) && s->material.n_debye > 0 &&
      s->electrodes.leakage_conductivity > 0.0 && hfdea_key_used(s, kl))
    hfdea_check_report(c, kl, "not modelled with material.dielectric_relaxation (found %g S/m "
                       "and %d Debye term%s; expected 0 S/m, or no Debye terms)",
                       s->electrodes.leakage_conductivity, s->material.n_debye,
                       s->material.n_debye == 1 ? "" : "s");
  if (usable(c, ko) && !s->output.directory[0])
    hfdea_check_report(c, ko, "empty directory (found ''; expected a path such as out/run)");
  /* a revolved body needs at least 3 segments to enclose the axis */
  const int kr = K("output.revolve");
  if (usable(c, kr) && s->output.revolve > 0 && s->output.revolve < MIN_REVOLVE_SEGMENTS)
    hfdea_check_report(c, kr, "too few segments (found %d; expected 0 (off) or %d..360)",
                       s->output.revolve, MIN_REVOLVE_SEGMENTS);
  if (usable(c, kr) && s->output.revolve > 0 && s->output.fields == HFDEA_FIELDS_NONE)
    hfdea_check_report(c, kr, "has nothing to revolve (found %d with output.fields none; "
                       "expected output.fields end, steps or a list of times)",
                       s->output.revolve);
}

int hfdea_check_scenario(const hfdea_scenario *s, check_ctx *c) {
  int before = c->n_errors;
  check_ranges(s, c);
  check_geometry(s, c);
  check_coverage(s, c);
  check_list_items(s, c);
  check_protocol(s, c);
  check_frequency_response(s, c);
  check_sweep(s, c);
  check_misc(s, c);
  return c->n_errors - before;
}
