/* libFuzzer target: the scenario loader on arbitrary YAML text.
 *
 * Any input must end in HFDEA_OK or HFDEA_ERR_INPUT/IO/MEMORY with every
 * error recorded -- no crash, leak, undefined behaviour or hang.  A scenario
 * that loads must also write itself out as YAML that loads back to the same
 * resolved scenario (what `hfdea validate` promises); a difference aborts,
 * so the fuzzer reports it like a crash. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hfdea/scenario.h"
#include "hfdea/status.h"

/* Resolved scenario text of s (JSON), or NULL. */
static char *resolved(const hfdea_scenario *s, size_t *len) {
  char *text = NULL;
  FILE *mem = open_memstream(&text, len);
  if (!mem) return NULL;
  int rc = hfdea_scenario_write_json(s, mem, 1);
  fclose(mem);
  if (rc != HFDEA_OK) {
    free(text);
    return NULL;
  }
  return text;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  hfdea_diagnostics *d = hfdea_diagnostics_create();
  if (!d) return 0;
  hfdea_scenario *s = NULL;
  const int rc = hfdea_scenario_load_string((const char *)data, size, "fuzz.yaml", NULL, 0, &s, d);
  if (rc == HFDEA_OK) {
    /* round trip: the written YAML loads back to the same scenario */
    char *yaml = NULL;
    size_t ylen = 0;
    FILE *mem = open_memstream(&yaml, &ylen);
    if (mem) {
      const int wrc = hfdea_scenario_write_yaml(s, mem);
      fclose(mem);
      hfdea_scenario *back = NULL;
      if (wrc == HFDEA_OK) {
        hfdea_diagnostics *d2 = hfdea_diagnostics_create();
        const int brc = hfdea_scenario_load_string(yaml, ylen, "fuzz.yaml", NULL, 0, &back, d2);
        if (brc != HFDEA_OK) {
          fprintf(stderr, "written scenario does not load back:\n%s\n", yaml);
          hfdea_diagnostics_print(d2, stderr);
          abort();
        }
        size_t la = 0, lb = 0;
        char *a = resolved(s, &la), *b = resolved(back, &lb);
        if (a && b && (la != lb || memcmp(a, b, la) != 0)) {
          fprintf(stderr, "round trip changed the scenario:\n%s\n---\n%s\n", a, b);
          abort();
        }
        free(a);
        free(b);
        hfdea_scenario_free(&back);
        hfdea_diagnostics_free(&d2);
      }
      free(yaml);
    }
  } else if (rc == HFDEA_ERR_INPUT && hfdea_diagnostics_count(d) == 0) {
    fprintf(stderr, "bad input rejected without a message\n");
    abort();
  }
  hfdea_error_clear();
  hfdea_scenario_free(&s);
  hfdea_diagnostics_free(&d);
  return 0;
}
