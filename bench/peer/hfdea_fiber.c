/* bench_peer_hfdea: hfdea's side of the peer comparison (bench/peer/run.sh).
 * The static staircase of fiber I (scenarios/fiber1-staircase.yaml: loaded
 * 0 V reference, then 0 .. 2 kV in 250 V steps, each level from the previous
 * one) on the axisymmetric model, and the analytic long tube, printed as one
 * `key=value` line per case for bench/peer/compare.py: unknowns, Newton
 * iterations, setup time (model and solver creation), solve time (reference
 * and levels), assembly and KLU shares, and the strains at the top level
 * relative to the loaded 0 V state.
 *
 * Usage: bench_peer_hfdea [--mesh RxA]... [--repeat K] [--scenario FILE]
 * Not a ctest test. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/clock.h"
#include "hfdea/scenario.h"
#include "hfdea/status.h"
#include "equilibrium/equilibrium.h"

#ifndef HFDEA_BENCH_SCENARIO
#define HFDEA_BENCH_SCENARIO "scenarios/fiber1-staircase.yaml"
#endif

enum { MAX_MESHES = 16 };

typedef struct peer_case {
  long n, newton;
  double setup_s, solve_s, assembly_s, klu_s;
  double strain[4]; /* axial, inner, outer, thickness at the top level */
  char per_level[256];
} peer_case;

static int run_case(const hfdea_scenario *base, hfdea_model_type model, int nr, int nz,
                    peer_case *pc) {
  hfdea_scenario s = *base;
  s.model = model;
  s.study = HFDEA_STUDY_STATIC;
  if (model == HFDEA_MODEL_AXISYMMETRIC) {
    s.mesh.radial_elements = nr;
    s.mesh.axial_elements = nz;
  }
  const hfdea_protocol *p = &s.protocol;
  const int n_levels = (int)((p->max - p->start) / p->step + 0.5) + 1;
  memset(pc, 0, sizeof *pc);
  hfdea_equilibrium *eq = NULL;
  hfdea_reference ref;
  hfdea_observables obs;
  hfdea_equilibrium_stats st0, st1;
  double s_good, s_bad;
  char why[512] = "";
  const double t0 = hfdea_wall_clock();
  HFDEA_CALL(hfdea_equilibrium_create(&s, &eq));
  hfdea_equilibrium_set_polish(eq, 0); /* as the static study runs it */
  const double t1 = hfdea_wall_clock();
  int rc = hfdea_loaded_reference(eq, &s, &ref);
  hfdea_equilibrium_get_stats(eq, &st0);
  size_t len = (size_t)snprintf(pc->per_level, sizeof pc->per_level, "%ld",
                                st0.newton_iterations);
  hfdea_control cur = ref.control;
  for (int k = 1; k < n_levels && rc == HFDEA_OK; k++) {
    hfdea_path path = {.from = cur, .to = cur};
    path.to.voltage = p->start + k * p->step > p->max ? p->max : p->start + k * p->step;
    rc = hfdea_follow(eq, &path, &obs, &s_good, &s_bad, why, sizeof why);
    cur = path.to;
    hfdea_equilibrium_get_stats(eq, &st1);
    if (len + 8 < sizeof pc->per_level)
      len += (size_t)snprintf(pc->per_level + len, sizeof pc->per_level - len, ",%ld",
                              st1.newton_iterations - st0.newton_iterations);
    st0 = st1;
  }
  pc->solve_s = hfdea_wall_clock() - t1;
  pc->setup_s = t1 - t0;
  if (rc == HFDEA_OK) {
    hfdea_strains(&ref.obs, &obs, pc->strain);
    hfdea_equilibrium_get_stats(eq, &st1);
    pc->n = st1.n_unknowns;
    pc->newton = st1.newton_iterations;
    pc->assembly_s = st1.residual_seconds + st1.jacobian_seconds;
    pc->klu_s = st1.klu.analyze_seconds + st1.klu.factor_seconds + st1.klu.refactor_seconds +
                st1.klu.solve_seconds;
  }
  hfdea_equilibrium_free(&eq);
  if (rc != HFDEA_OK) fprintf(stderr, "bench_peer_hfdea: %s %s\n", hfdea_error_message(), why);
  return rc;
}

int main(int argc, char **argv) {
  const char *scenario_path = HFDEA_BENCH_SCENARIO;
  int meshes[MAX_MESHES][2], n_meshes = 0, repeat = 1;
  for (int i = 1; i < argc; i++) {
    if (!strcmp(argv[i], "--mesh") && i + 1 < argc && n_meshes < MAX_MESHES &&
        sscanf(argv[i + 1], "%dx%d", &meshes[n_meshes][0], &meshes[n_meshes][1]) == 2) {
      n_meshes++;
      i++;
    } else if (!strcmp(argv[i], "--repeat") && i + 1 < argc) {
      repeat = atoi(argv[++i]);
      if (repeat < 1) repeat = 1;
    } else if (!strcmp(argv[i], "--scenario") && i + 1 < argc) {
      scenario_path = argv[++i];
    } else {
      fprintf(stderr, "usage: bench_peer_hfdea [--mesh RxA]... [--repeat K] [--scenario FILE]\n");
      return 2;
    }
  }
  if (n_meshes == 0) {
    const int def[3][2] = {{2, 20}, {4, 80}, {8, 320}};
    memcpy(meshes, def, sizeof def);
    n_meshes = 3;
  }
  hfdea_scenario *base = NULL;
  hfdea_diagnostics *diag = hfdea_diagnostics_create();
  if (hfdea_scenario_load(scenario_path, NULL, 0, &base, diag) != HFDEA_OK) {
    hfdea_diagnostics_print(diag, stderr);
    hfdea_diagnostics_free(&diag);
    return 2;
  }
  hfdea_diagnostics_free(&diag);
  peer_case pc;
  if (run_case(base, HFDEA_MODEL_ANALYTIC, 0, 0, &pc) != HFDEA_OK) return 1;
  printf("code=analytic mesh=- axial=%.10e inner=%.10e outer=%.10e\n", pc.strain[0],
         pc.strain[1], pc.strain[2]);
  for (int k = 0; k < n_meshes; k++) {
    peer_case best;
    for (int r = 0; r < repeat; r++) {
      if (run_case(base, HFDEA_MODEL_AXISYMMETRIC, meshes[k][0], meshes[k][1], &pc) != HFDEA_OK)
        return 1;
      if (r == 0 || pc.solve_s + pc.setup_s < best.solve_s + best.setup_s) best = pc;
    }
    printf("code=hfdea mesh=%dx%d dofs=%ld newton=%ld per_level=%s setup_s=%.4f solve_s=%.4f "
           "assembly_s=%.4f lu_s=%.4f lu=klu axial=%.10e inner=%.10e outer=%.10e\n",
           meshes[k][0], meshes[k][1], best.n, best.newton, best.per_level, best.setup_s,
           best.solve_s, best.assembly_s, best.klu_s, best.strain[0], best.strain[1],
           best.strain[2]);
    fflush(stdout);
  }
  hfdea_scenario_free(&base);
  return 0;
}
