/* A program outside hfdea that links the installed libhfdea: loads a scenario. */
#include <stdio.h>
#include <hfdea/hfdea.h> /* the umbrella header: the whole public API */
int main(int argc, char **argv) {
  hfdea_diagnostics *d = hfdea_diagnostics_create();
  hfdea_scenario *s = NULL;
  int rc = hfdea_scenario_load(argv[1], NULL, 0, &s, d);
  printf("hfdea %s: load rc %d, name %s, inner radius %g m\n", hfdea_version(), rc, s ? s->name : "-", s ? s->geometry.inner_radius : 0.0);
  hfdea_scenario_free(&s); hfdea_diagnostics_free(&d);
  return rc != 0;
}
