/* cooling-compare: the paper's comparison, measured — c0 and the converged ε0 − 1 of the
 * suspension and of the freely cooling gas side by side (docs/cooling.md §8), as CSV on stdout
 * (not installed; tools/cooling-compare-figure.py draws the figure from it).
 *
 *   cooling-compare [--alpha 0.1:1:0.05] > docs/data/cooling/compare.csv
 *
 * Grid: φ = 0.1, 0.3; m0/m = 0.5, 1, 5; α = α0 on the grid; d = 3, σ0 = σ, T_b* = 1.  Per point
 * and system (suspension; cooling with a constant field; cooling with a scaled field): the
 * table of the full model (N = 10, P = 11) — status, c0 = b2 and ε0 − 1 with its error where
 * it converged, through sonine_converge_point with the table kept where the paper-level state
 * fails — and the paper-level c0 and ε0[2] (the suspension's (3.14), (4.31); the
 * cooling system's analogues, docs/cooling.md §3, §5) for reference, which are not
 * converged numbers. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sonine.h"

static void val(double v) {
  if (isfinite(v)) printf(",%.9g", v);
  else printf(",");
}

int main(int argc, char **argv) {
  double a0 = 0.1, a1 = 1.0, da = 0.05;
  for (int i = 1; i + 1 < argc; i += 2)
    if (!strcmp(argv[i], "--alpha") && sscanf(argv[i + 1], "%lf:%lf:%lf", &a0, &a1, &da) != 3) {
      fprintf(stderr, "cooling-compare: --alpha wants FROM:TO:STEP\n");
      return 2;
    }
  sonine_set_error_handler_off();
  const double phis[] = {0.1, 0.3}, masses[] = {0.5, 1.0, 5.0};
  const char *sys[] = {"suspension", "cooling-constant", "cooling-scaled"};
  printf("system,phi,mass_ratio,alpha,status,c0,eps0_minus_1,eps0_error,paper_status,paper_c0,"
         "paper_eps0_minus_1,sd_control\n");
  /* the full model, N = 10, P = 11, with the table kept where the paper-level state fails
   * (sonine_converge_options.keep_table): its status is the table stage's */
  sonine_converge_options o;
  sonine_converge_options_default(&o);
  o.order = 10;
  o.ref_order = 11;
  o.keep_table = 1;
  sonine_converge *w = sonine_converge_alloc(&o);
  sonine_converge_result *r = w ? sonine_converge_result_alloc(w) : NULL;
  if (!r) {
    fprintf(stderr, "cooling-compare: %s\n", sonine_last_error());
    sonine_converge_free(w);
    return 1;
  }
  for (int k = 0; k < 3; k++)
    for (size_t ip = 0; ip < 2; ip++)
      for (size_t im = 0; im < 3; im++)
        for (double al = a0; al <= a1 + 1e-9; al += da) {
          sonine_params p;
          sonine_params_default(&p);
          p.phi = phis[ip];
          p.mass_ratio = masses[im];
          p.alpha = p.alpha0 = fmin(al, 1.0);
          if (k > 0) {
            p.system = SONINE_SYSTEM_COOLING;
            p.field = k == 1 ? SONINE_FIELD_CONSTANT : SONINE_FIELD_SCALED;
          }
          sonine_converge_point(w, &p, r);
          const sonine_table *t = r->table;
          const int st = r->stage[SONINE_CONVERGE_STAGE_TABLE].status;
          printf("%s,%g,%g,%.4g,%d", sys[k], p.phi, p.mass_ratio, p.alpha, st);
          const sonine_reference *L = &t->reference->order[11];
          /* a number only where the series converged and the engine reached N = 10 */
          val(st == 0 && L->P == 11 ? L->b[2] : NAN);
          val(st == 0 ? t->eps0_minus_1 : NAN);
          val(st == 0 ? t->eps0_error : NAN);
          /* the paper-level state and closed forms: the point's first two stages */
          int ps = r->stage[SONINE_CONVERGE_STAGE_STATE].status;
          if (!ps) ps = r->stage[SONINE_CONVERGE_STAGE_CLOSED_FORM].status;
          printf(",%d", ps);
          val(ps ? NAN : r->paper_state.c0);
          val(ps ? NAN : r->closed_form.eps0_2 - 1.0);
          sonine_cooling_critical c;
          sonine_reference_options ro;
          sonine_reference_options_default(&ro);
          ro.P = 4;
          val(k > 0 && !sonine_cooling_critical_eval(&p, &ro, &c) ? c.control : NAN);
          printf("\n");
        }
  sonine_converge_result_free(r);
  sonine_converge_free(w);
  return 0;
}
