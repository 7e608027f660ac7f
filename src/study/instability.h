/* The event a transient run ends on, as the study reports it: what it was
 * (the transient's own classification, solver/transient.h), where (time,
 * source and electrode voltage, the four strains) and, for the
 * rate-dependent pull-in, the stability test's evidence.  summary.json's
 * "events" entry and the plots' red mark are written from this record, so
 * the two always agree. */
#ifndef HFDEA_STUDY_INSTABILITY_H
#define HFDEA_STUDY_INSTABILITY_H

#include "equilibrium/equilibrium.h"
#include "output/output.h"
#include "solver/transient.h"

typedef struct hfdea_tr_event {
  int code;                         /* the run's error code (0: no event)           */
  hfdea_transient_event kind;       /* the transient's classification               */
  double time_s;                    /* s                                            */
  double source_V, electrode_V;     /* V, at time_s (NaN: not known)                */
  int has_strain;
  double strain[4];                 /* axial, inner radial, outer radial, thickness  */
  double strain_time_s;             /* s, of the state the strains are of           */
  hfdea_transient_instability test; /* the stability test (instability, stall)       */
  char message[1024];
} hfdea_tr_event;

/* Record the event of a run that stopped with `code` and `message`.
 *   tr   in  the integrator where it stopped (NULL: before the integration)
 *   ref  in  the loaded 0 V state, the strains' reference
 *   t    in  s, the time the run reached */
void hfdea_tr_event_record(hfdea_tr_event *ev, hfdea_transient *tr, const hfdea_reference *ref,
                           int code, double t, const char *message);

/* The strains of the last observed state at t (s), for an event whose own
 * state could not be observed (a node of the collapsing wall inverted). */
void hfdea_tr_event_strains(hfdea_tr_event *ev, double t, const double strain[4]);

/* The summary.json "type" of the event (output/schema.h). */
const char *hfdea_tr_event_type(const hfdea_tr_event *ev);

/* The plots' label ("rate-dependent pull-in at", ...); NULL without an event. */
const char *hfdea_tr_event_label(const hfdea_tr_event *ev);

/* One "events" entry (an object) into the open array of j. */
void hfdea_tr_event_json(struct hfdea_json *j, const hfdea_tr_event *ev);

#endif
