/* The event a transient run ends on (instability.h): recorded once where
 * the run stops and written from the record to summary.json and the plots.
 * The rate-dependent pull-in gets what a static pull-in gets (its voltage,
 * the strains there) and the stability test that identified it, so a
 * reader can tell it from a stall of a stable wall without the message. */
#include "study/instability.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "hfdea/status.h"
#include "output/schema.h"

void hfdea_tr_event_record(hfdea_tr_event *ev, hfdea_transient *tr, const hfdea_reference *ref,
                           int code, double t, const char *message) {
  memset(ev, 0, sizeof *ev);
  ev->code = code;
  ev->time_s = t;
  ev->source_V = ev->electrode_V = NAN;
  snprintf(ev->message, sizeof ev->message, "%s", message);
  if (!tr) return;
  ev->kind = hfdea_transient_last_event(tr, &ev->test);
  if (ev->kind == HFDEA_TR_EVENT_INSTABILITY || ev->kind == HFDEA_TR_EVENT_STALL)
    ev->source_V = ev->test.source_voltage;
  hfdea_transient_observables o;
  if (hfdea_transient_observe(tr, &o) != HFDEA_OK) {
    hfdea_error_clear(); /* a collapsing wall may have a node inverted: no state */
    return;
  }
  ev->time_s = o.time;
  ev->source_V = o.source_voltage;
  ev->electrode_V = o.o.voltage;
  hfdea_strains(&ref->obs, &o.o, ev->strain);
  ev->strain_time_s = o.time;
  ev->has_strain = 1;
}

void hfdea_tr_event_strains(hfdea_tr_event *ev, double t, const double strain[4]) {
  if (ev->has_strain || !ev->code) return;
  memcpy(ev->strain, strain, sizeof ev->strain);
  ev->strain_time_s = t;
  ev->has_strain = 1;
}

const char *hfdea_tr_event_type(const hfdea_tr_event *ev) {
  switch (ev->kind) {
    case HFDEA_TR_EVENT_INSTABILITY: return HFDEA_EVENT_INSTABILITY;
    case HFDEA_TR_EVENT_BREAKDOWN: return HFDEA_EVENT_BREAKDOWN;
    default:
      return ev->code == HFDEA_ERR_PHYSICS     ? HFDEA_EVENT_PHYSICAL
             : ev->code == HFDEA_ERR_CANCELLED ? HFDEA_EVENT_CANCELLED
                                               : HFDEA_EVENT_SOLVER;
  }
}

const char *hfdea_tr_event_label(const hfdea_tr_event *ev) {
  if (!ev->code) return NULL;
  switch (ev->kind) {
    case HFDEA_TR_EVENT_INSTABILITY: return "rate-dependent pull-in at";
    case HFDEA_TR_EVENT_BREAKDOWN: return "dielectric breakdown at";
    default:
      return ev->code == HFDEA_ERR_PHYSICS     ? "integration stalled (wall collapse?) at"
             : ev->code == HFDEA_ERR_CANCELLED ? "cancelled at"
                                               : "solver failure at";
  }
}

void hfdea_tr_event_json(hfdea_json *j, const hfdea_tr_event *ev) {
  static const char *const strain_keys[4] = {HFDEA_STRAIN_COLUMN_NAMES};
  hfdea_json_object(j);
  hfdea_json_key(j, "type");
  hfdea_json_string(j, hfdea_tr_event_type(ev));
  if (ev->kind == HFDEA_TR_EVENT_INSTABILITY) {
    hfdea_json_key(j, "kind");
    hfdea_json_string(j, "rate-dependent pull-in");
  }
  hfdea_json_key(j, "time_s");
  hfdea_json_number(j, ev->time_s);
  hfdea_json_key(j, "voltage_V");
  hfdea_json_number(j, ev->source_V);
  hfdea_json_key(j, "electrode_voltage_V");
  hfdea_json_number(j, ev->electrode_V);
  for (int k = 0; k < 4; k++) {
    hfdea_json_key(j, strain_keys[k]);
    hfdea_json_number(j, ev->has_strain ? ev->strain[k] : NAN);
  }
  hfdea_json_key(j, "strains_at_s"); /* time_s, or the last state that could be observed */
  hfdea_json_number(j, ev->has_strain ? ev->strain_time_s : NAN);
  if (ev->has_past) { /* located on the history rows (instability_watch.c) */
    hfdea_json_key(j, "last_stable_time_s");
    hfdea_json_number(j, ev->past.has_stable ? ev->past.last_stable.t : NAN);
    hfdea_json_key(j, "last_stable_voltage_V");
    hfdea_json_number(j, ev->past.has_stable ? ev->past.last_stable.source_V : NAN);
  }
  if (ev->kind == HFDEA_TR_EVENT_INSTABILITY || ev->kind == HFDEA_TR_EVENT_STALL) {
    /* the stability test (solver/dae_stability.c) */
    hfdea_json_key(j, "stability_test");
    hfdea_json_object(j);
    hfdea_json_key(j, "sigma_min_ratio");
    hfdea_json_number(j, ev->test.sigma_ratio);
    hfdea_json_key(j, "determinant_flipped");
    hfdea_json_bool(j, ev->test.det_flipped);
    hfdea_json_close_object(j);
  }
  hfdea_json_key(j, "message");
  hfdea_json_string(j, ev->message);
  hfdea_json_close_object(j);
}
