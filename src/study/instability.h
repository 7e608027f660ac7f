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

/* ---- where the wall lost its stability (instability_watch.c) ---------------- */

/* One history row kept: its time, source voltage and strains. */
typedef struct hfdea_tr_watch_row {
  double t, source_V, electrode_V; /* s, V, V */
  double strain[4];   /* axial, inner radial, outer radial, thickness */
} hfdea_tr_watch_row;

/* The DAE states of the last history rows (a ring, bounded in bytes). */
typedef struct hfdea_tr_watch {
  int cap, n, first;       /* rows the ring holds, kept, the oldest's slot */
  hfdea_index size;        /* values of one state                         */
  double *y;               /* cap states                                  */
  hfdea_tr_watch_row *row; /* cap rows                                    */
} hfdea_tr_watch;

/* What hfdea_tr_watch_locate found. */
typedef struct hfdea_tr_past {
  hfdea_tr_watch_row first;         /* the first row past the instability        */
  hfdea_transient_instability test; /* the test there                             */
  int has_stable;                   /* 1: last_stable is the row before first     */
  hfdea_tr_watch_row last_stable;   /* the last row the test finds stable         */
  int before_kept;                  /* 1: even the oldest row kept is past: the
                                       instability is at or before first.t        */
} hfdea_tr_past;

typedef struct hfdea_tr_event {
  int code;                         /* the run's error code (0: no event)           */
  hfdea_transient_event kind;       /* the transient's classification               */
  double time_s;                    /* s                                            */
  double source_V, electrode_V;     /* V, at time_s (NaN: not known)                */
  int has_strain;
  double strain[4];                 /* axial, inner radial, outer radial, thickness  */
  double strain_time_s;             /* s, of the state the strains are of           */
  hfdea_transient_instability test; /* the stability test (instability, stall)       */
  int has_past;                     /* 1: history rows from past.first.t on are past
                                       the instability (hfdea_tr_event_locate)      */
  hfdea_tr_past past;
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

/* A ring for states of `size` values (hfdea_transient_size); free it with
 * hfdea_tr_watch_free (also after a failed init).  HFDEA_ERR_MEMORY. */
int hfdea_tr_watch_init(hfdea_tr_watch *w, hfdea_index size);
void hfdea_tr_watch_free(hfdea_tr_watch *w);

/* Keep the integrator's state as the row just written at t (s) left it
 * (hfdea_transient_row_state), with the row's source and electrode voltage
 * and strains; the oldest row goes when the ring is full. */
void hfdea_tr_watch_push(hfdea_tr_watch *w, const hfdea_transient *tr, double t,
                         double source_V, double electrode_V, const double strain[4]);

/* After a stop: 1 if the newest row kept is past the instability, with the
 * first such row and the last stable one in *out; 0 if it is stable (the
 * stop is not the wall's collapse, as far as the rows tell). */
int hfdea_tr_watch_locate(const hfdea_tr_watch *w, hfdea_transient *tr, hfdea_tr_past *out);

/* After a stop recorded in ev: if the rows kept show the wall past its
 * instability, make ev the rate-dependent pull-in at the first row past it
 * (kind, code HFDEA_ERR_PHYSICS, time, voltage, strains, the test, the
 * message naming the last stable row and the stop) and return 1; else 0,
 * ev unchanged. */
int hfdea_tr_event_locate(hfdea_tr_event *ev, const hfdea_tr_watch *w, hfdea_transient *tr);

#endif /* HFDEA_STUDY_INSTABILITY_H */
