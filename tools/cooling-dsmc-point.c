/* cooling-dsmc-point: one DSMC run of the cooling system and the theory at the same point, as
 * one JSON object on stdout (driven by tools/cooling-dsmc-study.py; not installed).
 *
 *   cooling-dsmc-point --alpha 0.7 --mass-ratio 5 --field-protocol constant --time 800
 *                      [--grains 50000 --intruders 30000 --replicas 2 --field 0.01 --seed 1
 *                       --dt 0] [--theory-only]
 *
 * DSMC: sonine_dsmc_run with system = SONINE_SYSTEM_COOLING (d = 3, σ0 = σ, α0 = α, φ = 0.1:
 * at σ0 = σ the reduced results do not depend on φ).  Theory: the paper-level state and the
 * closed forms at N = 1, 2, the full reference series to P = 11 with its verdict and the
 * engine to N = 10 on it (one point of sonine_converge_point, the table kept where the
 * paper-level state fails), and the Santos–Dufty control parameter.  Exit status 0 when the DSMC run was trusted, 1 otherwise (the JSON is
 * printed either way, with "status"). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sonine.h"

/* a number, or null when it is not finite (JSON has no NaN) */
static void val(double v, int digits) {
  if (isfinite(v)) printf("%.*g", digits, v);
  else printf("null");
}

static void est(const char *k, sonine_dsmc_estimate e) {
  printf(", \"%s\": [", k);
  val(e.value, 10); printf(", "); val(e.err, 4); printf(", "); val(e.bias, 4); printf(", ");
  val(e.bias_err, 4); printf("]");
}

static void num(const char *k, double v) {
  printf(", \"%s\": ", k);
  val(v, 12);
}

int main(int argc, char **argv) {
  sonine_params p;
  sonine_params_default(&p);
  p.system = SONINE_SYSTEM_COOLING;
  sonine_dsmc_options o;
  sonine_dsmc_options_default(&o);
  o.grains = 50000;
  o.intruders = 30000;
  int theory_only = 0;
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
    if (!strcmp(a, "--theory-only")) { theory_only = 1; continue; }
    if (!v) { fprintf(stderr, "cooling-dsmc-point: %s needs a value\n", a); return 2; }
    i++;
    if (!strcmp(a, "--alpha")) p.alpha = p.alpha0 = atof(v);
    else if (!strcmp(a, "--mass-ratio")) p.mass_ratio = atof(v);
    else if (!strcmp(a, "--field-protocol"))
      p.field = !strcmp(v, "scaled") ? SONINE_FIELD_SCALED : SONINE_FIELD_CONSTANT;
    else if (!strcmp(a, "--time")) o.time = atof(v);
    else if (!strcmp(a, "--grains")) o.grains = (size_t)atol(v);
    else if (!strcmp(a, "--intruders")) o.intruders = (size_t)atol(v);
    else if (!strcmp(a, "--replicas")) o.replicas = atoi(v);
    else if (!strcmp(a, "--field")) o.field = atof(v);
    else if (!strcmp(a, "--seed")) o.seed = strtoull(v, NULL, 10);
    else if (!strcmp(a, "--dt")) o.dt = atof(v);
    else { fprintf(stderr, "cooling-dsmc-point: unknown option %s\n", a); return 2; }
  }
  sonine_set_error_handler_off();
  printf("{\"alpha\": %g, \"mass_ratio\": %g, \"field_protocol\": \"%s\"", p.alpha, p.mass_ratio,
         p.field == SONINE_FIELD_SCALED ? "scaled" : "constant");
  /* theory: one point of the pipeline, N = 10, P = 11, the table kept where the paper-level
   * state fails (sonine_converge_options.keep_table) */
  sonine_converge_options co;
  sonine_converge_options_default(&co);
  co.order = 10;
  co.ref_order = 11;
  co.keep_table = 1;
  sonine_converge *cw = sonine_converge_alloc(&co);
  sonine_converge_result *cr = cw ? sonine_converge_result_alloc(cw) : NULL;
  if (!cr) {
    fprintf(stderr, "cooling-dsmc-point: %s\n", sonine_last_error());
    sonine_converge_free(cw);
    return 2;
  }
  sonine_converge_point(cw, &p, cr);
  const sonine_state s = cr->paper_state;
  const sonine_closed_form cf = cr->closed_form;
  int st = cr->stage[SONINE_CONVERGE_STAGE_STATE].status;
  if (!st) st = cr->stage[SONINE_CONVERGE_STAGE_CLOSED_FORM].status;
  printf(", \"paper_status\": %d", st);
  if (!st) {
    num("paper_zeta", s.zeta_star); num("paper_a2", s.c); num("paper_tau0", s.tau0);
    num("paper_c0", s.c0); num("D1", cf.D1); num("lambda1", cf.lambda1); num("D2", cf.D2);
    num("lambda2", cf.lambda2); num("eps0_2", cf.eps0_2);
  }
  sonine_cooling_critical cc;
  if (!sonine_cooling_critical_eval(&p, NULL, &cc) || !sonine_cooling_critical_eval(&p, &(sonine_reference_options){SONINE_REFERENCE_FULL, 4, SONINE_REFERENCE_SETTLED, SONINE_REFERENCE_ROUNDOFF, 1}, &cc)) {
    num("sd_control", cc.control);
    num("sd_mass_ratio", cc.mass_ratio_critical);
  }
  const sonine_table *t = cr->table;
  printf(", \"table_status\": %d", cr->stage[SONINE_CONVERGE_STAGE_TABLE].status);
  const sonine_reference *L = &t->reference->order[11];
  if (L->P == 11) {
    num("zeta", L->zeta_star); num("a2", L->a[2]); num("a3", L->a[3]); num("tau0", L->tau0);
    num("b2", L->b[2]); num("b3", L->b[3]);
    num("D", sonine_table_D_star(t, 10, 11)); num("lambda", sonine_table_lambda_star(t, 10, 11));
    num("eps0", sonine_table_eps0(t, 10, 11)); num("eps0_error", t->eps0_error);
  }
  /* orders 4..8 of the reference: the spread of an asymptotic series */
  for (size_t P = 4; P <= 8; P++) {
    const sonine_reference *R = &t->reference->order[P];
    if (R->P != P || !(R->tau0 > 0.0)) continue;
    char k[32];
    snprintf(k, sizeof k, "P%zu_a2", P); num(k, R->a[2]);
    snprintf(k, sizeof k, "P%zu_a3", P); num(k, R->a[3]);
    snprintf(k, sizeof k, "P%zu_zeta", P); num(k, R->zeta_star);
  }
  sonine_converge_result_free(cr);
  sonine_converge_free(cw);
  if (theory_only) {
    printf("}\n");
    return 0;
  }
  sonine_dsmc_choices pl;
  st = sonine_dsmc_resolve(&p, &o, NULL, &pl);
  sonine_dsmc *w = st ? NULL : sonine_dsmc_alloc(&p, &o);
  sonine_dsmc_result r;
  memset(&r, 0, sizeof r);
  st = w ? sonine_dsmc_run(w, &r) : st;
  printf(", \"status\": %d, \"message\": \"%s\"", st, st ? sonine_last_error() : "");
  num("time", o.time); num("grains", (double)o.grains); num("intruders", (double)o.intruders);
  num("replicas", o.replicas); num("field", o.field); num("seed", (double)o.seed);
  num("dt", pl.dt); num("warmup", pl.warmup); num("episode", pl.episode);
  num("msd_window", pl.msd_window); num("vacf_time", pl.vacf_time); num("bias_ratio", pl.bias_ratio);
  num("wall_s", r.wall_s);
  est("dsmc_zeta", r.zeta_star); est("dsmc_a2", r.c); est("dsmc_a3", r.a3);
  est("dsmc_tau0", r.T0_over_T); est("dsmc_b2", r.c0); est("dsmc_b3", r.b3);
  est("dsmc_D", r.D_star); est("dsmc_D_gk", r.D_star_gk); est("dsmc_lambda", r.lambda_star);
  est("dsmc_linearity", r.linearity); est("dsmc_eps0", r.eps0);
  printf("}\n");
  sonine_dsmc_free(w);
  return st ? 1 : 0;
}
