/* The pull-in voltage of a scenario located to a stated tolerance: the peak
 * of the voltage along the equilibrium path, traced under charge control.
 *
 * Why charge control: under voltage control the equilibrium ceases to exist
 * at the peak (the fold), so a staircase can only say "between the last
 * level that converged and the first that did not", and the solver starts
 * failing somewhat before the fold.  With the charge prescribed the state is
 * regular through the peak: V(Q) rises, peaks and falls, and the peak is a
 * smooth maximum of a function of one variable.
 *
 * The method: march the charge from the loaded 0 V state in equal steps
 * until V falls (a bracket a < c < b with V(c) >= V(a), V(b)), then shrink
 * the bracket by golden-section steps.  Near a smooth maximum V is concave,
 * and for a concave V the chord through (a, c) continued beyond c lies above
 * V (likewise the chord through (c, b) continued before c), so
 *     V* <= bound = V(c) + max(s_ac (b - c), s_cb (a - c))
 * with s_ac, s_cb the slopes of the two chords.  The search stops when
 * bound - V(c) <= tol V(c): the reported V(c), an equilibrium actually
 * solved, is below the peak by less than tol relative.  The strains are
 * those of that state (within the final charge bracket of the peak). */
#ifndef HFDEA_STUDY_PULLIN_H
#define HFDEA_STUDY_PULLIN_H

#include <stddef.h>

#include "hfdea/scenario.h"

enum { HFDEA_PULLIN_MESSAGE = 512 };

typedef struct hfdea_pullin {
  int found;          /* 1: the peak was bracketed and located to tolerance   */
  double voltage;     /* V   the located peak voltage (a solved equilibrium)  */
  double bound;       /* V   upper bound on the peak (concavity of V(Q))       */
  double charge;      /* C   its charge                                        */
  double strain[4];   /* axial, inner radial, outer radial, thickness there    */
  int solves;         /* charge levels solved                                  */
  char message[HFDEA_PULLIN_MESSAGE]; /* why not found, else ""               */
} hfdea_pullin;

/* Locate the pull-in of scenario s (its model, geometry, material, load).
 *   s        in   a valid scenario (its protocol is not used)
 *   v_hint   in   V, a voltage at or beyond which the pull-in is expected
 *                 (the staircase's first failed level): it sets the march's
 *                 charge step, C(0 V) v_hint / HFDEA_PULLIN_STEPS
 *   rel_tol  in   relative tolerance on the voltage (> 0)
 *   out      out  the result; found = 0 with the reason when no peak was
 *                 bracketed within the march or a solve failed
 * Returns HFDEA_OK (found or not), or an error that is not the physics's
 * (HFDEA_ERR_MEMORY, a failed loaded reference state). */
int hfdea_locate_pullin(const hfdea_scenario *s, double v_hint, double rel_tol,
                        hfdea_pullin *out);

/* Charge steps from 0 to C(0 V) v_hint (the peak charge is larger: the
 * capacitance grows as the wall thins). */
enum { HFDEA_PULLIN_STEPS = 8 };

#endif /* HFDEA_STUDY_PULLIN_H */
