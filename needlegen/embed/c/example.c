/* example.c: a 1 kHz haptic loop around an exported needlegen model (`make` builds it as ./example).
 *
 *   ./example               runs the case the model was exported with (paper-fixed by default):
 *                           its base motion (case_base.c, generated from the case's formulas) at
 *                           every step, its parameters, step and end time; prints the CSV that
 *                           `needlegen simulate CASE --integrator generalised-alpha` writes (the
 *                           same columns, at full precision) to standard output.
 *   ./example motion.csv    reads base motion from a file, one tick a line: t, then the 24 base
 *                           kinematics b (README "Frames and signs"; lines starting with # or a
 *                           letter are skipped), steps each tick with the case's dt as substeps
 *                           (the base interpolated between ticks) and prints t, F, M and tip.
 *
 * Exit status 0, or 1 with one line on standard error.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "case_info.h"
#include "needlegen_model.h"

static void print_header(int with_loads_and_q) {
  int i, n = ng_n_outputs();
  printf("t");
  for (i = 0; i < n; ++i)
    if (i != 9 && (with_loads_and_q || i < 9)) printf(",%s", ng_output_name(i)); /* 9: res, the step's health */
  if (with_loads_and_q)
    for (i = 0; i < ng_n_elastic(); ++i) printf(",q%d", i);
  printf("\n");
}

static void print_row(const ng_model* m, int with_loads_and_q) {
  const double* y = ng_outputs(m);
  const double* x = ng_state(m);
  int i, n = ng_n_outputs();
  printf("%.17g", ng_time(m));
  for (i = 0; i < n; ++i)
    if (i != 9 && (with_loads_and_q || i < 9)) printf(",%.17g", y[i]);
  if (with_loads_and_q)
    for (i = 0; i < ng_n_elastic(); ++i) printf(",%.17g", x[i]);
  printf("\n");
}

static int die(const char* what, const ng_model* m) {
  fprintf(stderr, "example: %s: %s\n", what, m ? ng_error(m) : "out of memory");
  return 1;
}

/* The exported case: b(t) from its formulas at every step, one output row per tick. */
static int run_case(ng_model* m) {
  double b[NG_B];
  long k, n = ng_case_steps(), every = ng_case_every();
  ng_case_base(0.0, b);
  if (ng_set_base(m, b) || ng_reset(m, 0.0, NULL, NULL)) return die("reset", m);
  print_header(1);
  print_row(m, 1);
  for (k = 1; k <= n; ++k) {
    ng_case_base((double)k * ng_dt(m), b); /* step k ends at t = k dt, as in needlegen simulate */
    if (ng_set_base(m, b) || ng_step(m)) return die("step", m);
    if (k % every == 0) print_row(m, 1);
  }
  return 0;
}

/* A file of base motion at the tick rate: each tick's substeps interpolated from the last. */
static int run_file(ng_model* m, const char* path) {
  char line[8192];
  double t, t_prev = 0.0, b[NG_B];
  long row = 0;
  int started = 0;
  FILE* fh = fopen(path, "r");
  if (!fh) {
    fprintf(stderr, "example: cannot open %s: check the path\n", path);
    return 1;
  }
  print_header(0);
  while (fgets(line, sizeof line, fh)) {
    char* s = line;
    char* end;
    int i;
    ++row;
    while (*s == ' ' || *s == '\t') ++s;
    if (*s == '#' || *s == '\n' || *s == '\r' || *s == '\0' || (*s >= 'A' && *s <= 'z')) continue;
    t = strtod(s, &end);
    for (i = 0; i < NG_B && end != s; ++i) {
      s = end + (*end == ',');
      b[i] = strtod(s, &end);
    }
    if (end == s || i < NG_B) {
      fprintf(stderr, "example: %s line %ld: need t and %d base kinematics, comma-separated\n", path, row, NG_B);
      fclose(fh);
      return 1;
    }
    if (ng_set_base(m, b)) return fclose(fh), die("base", m);
    if (!started) {
      if (ng_reset(m, t, NULL, NULL)) return fclose(fh), die("reset", m);
      started = 1;
    } else {
      double k = (t - t_prev) / ng_dt(m);
      long substeps = (long)(k + 0.5);
      if (substeps < 1 || (k - (double)substeps) * (k - (double)substeps) > 1e-12) {
        fprintf(stderr, "example: %s line %ld: the tick %g s is not a whole number of steps of %g s\n", path, row,
                t - t_prev, ng_dt(m));
        fclose(fh);
        return 1;
      }
      if (ng_tick(m, (int)substeps, 1)) return fclose(fh), die("tick", m);
    }
    t_prev = t;
    print_row(m, 0);
  }
  fclose(fh);
  return 0;
}

int main(int argc, char** argv) {
  int rc;
  ng_model* m = ng_new();
  if (!m) return die("ng_new", NULL);
  if (argc > 2) {
    fprintf(stderr, "usage: %s [motion.csv]\n", argv[0]);
    ng_free(m);
    return 1;
  }
  rc = argc == 2 ? run_file(m, argv[1]) : run_case(m);
  ng_free(m);
  return rc;
}
