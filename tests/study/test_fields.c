/* VTK snapshots through the real command: a static staircase with
 * output.fields [steps] writes one .vtu per level and a fields.pvd listing
 * them stamped with the voltage (with output.revolve, also the revolved
 * 3-D twins and fields-3d.pvd); a transient with explicit times writes one
 * at each requested time and one at the end, stamped with the time. */
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "spawn.h"
#include "workdir.h"

static int count(const char *text, const char *what) {
  int n = 0;
  for (const char *p = strstr(text, what); p; p = strstr(p + 1, what)) n++;
  return n;
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  if (argc < 4) return 2;
  char base[2048], out[2100], path[2200], scratch[2200];
  snprintf(base, sizeof base, "%s/transient-base.yaml", argv[2]);
  spawn_result r;
  snprintf(out, sizeof out, "%s/fields-static", argv[3]);
  snprintf(scratch, sizeof scratch, "%s/spawn-fs", argv[3]);
  char *as[] = {argv[1], "run", base, "-o", out, "--quiet", "--set", "study=static",
                "--set", "model=axisymmetric", "--set", "mesh.axial_elements=2",
                "--set", "protocol.step=500 V", "--set", "output.fields=[steps]",
                "--set", "output.revolve=6", "--unset", "load.mass_damping",
                "--unset", "output.history_interval", NULL};
  CHECK(spawn_run(as, scratch, &r) == 0);
  spawn_free(&r);
  snprintf(path, sizeof path, "%s/fields.pvd", out);
  char *pvd = spawn_slurp(path);
  printf("static pvd: %d datasets\n", count(pvd, "<DataSet"));
  CHECK(count(pvd, "<DataSet") == 5); /* 0, 500, ..., 2000 V */
  CHECK(strstr(pvd, "timestep=\"2000\"") != NULL);
  free(pvd);
  for (int k = 0; k < 5; k++) {
    snprintf(path, sizeof path, "%s/fields/%04d.vtu", out, k);
    char *vtu = spawn_slurp(path);
    CHECK(strstr(vtu, "NumberOfCells=\"8\"") != NULL); /* 4 x 2 elements */
    CHECK(strstr(vtu, "Name=\"surface_charge_density\"") != NULL);
    free(vtu);
    /* the revolved twin: 4 sub-quads x 8 elements x 6 segments, 9 x 5 x 6 points */
    snprintf(path, sizeof path, "%s/fields/%04d-3d.vtu", out, k);
    vtu = spawn_slurp(path);
    CHECK(vtu && strstr(vtu, "NumberOfCells=\"192\"") && strstr(vtu, "NumberOfPoints=\"270\""));
    free(vtu);
  }
  snprintf(path, sizeof path, "%s/fields-3d.pvd", out);
  pvd = spawn_slurp(path);
  CHECK(pvd && count(pvd, "<DataSet") == 5 && strstr(pvd, "file=\"fields/0004-3d.vtu\""));
  free(pvd);
  snprintf(out, sizeof out, "%s/fields-transient", argv[3]);
  snprintf(scratch, sizeof scratch, "%s/spawn-ft", argv[3]);
  char *at[] = {argv[1], "run", base, "-o", out, "--quiet", "--set", "model=axisymmetric",
                "--set", "mesh.axial_elements=2", "--set", "geometry.length=2 mm",
                "--set", "protocol.step=1 kV", "--set", "protocol.dwell=0.05 s",
                "--set", "output.fields=[0.03 s, 0.07 s, end]", NULL};
  CHECK(spawn_run(at, scratch, &r) == 0);
  spawn_free(&r);
  snprintf(path, sizeof path, "%s/fields.pvd", out);
  pvd = spawn_slurp(path);
  printf("transient pvd:\n%s", pvd);
  CHECK(count(pvd, "<DataSet") == 3);
  CHECK(strstr(pvd, "timestep=\"0.029999999999999999\"") != NULL);
  CHECK(strstr(pvd, "timestep=\"0.070000000000000007\"") != NULL);
  free(pvd);
  CHECK_DONE();
}
