/* The one-point pipeline (sonine_converge.h): its stages against the closed forms (printed
 * algebra, a route independent of the table's quadratures), the spectra at ω = 0 against the
 * orders (an LU solve of K − iωI against the engine's nested solve), a stage that stops the
 * point and a partial one, the options and their messages, the field table, and the
 * workspace reused across a sweep (no state carried from one point to the next). */
#include <check.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check_run.h"
#include "sonine.h"
#include "test_params.h"

static void setup(void) { sonine_set_error_handler_off(); }

/* A workspace and its result for options o (NULL: the defaults). */
static sonine_converge_result *point(const sonine_converge_options *o, sonine_converge **w) {
  *w = sonine_converge_alloc(o);
  ck_assert_msg(*w != NULL, "%s", sonine_last_error());
  sonine_converge_result *r = sonine_converge_result_alloc(*w);
  ck_assert_msg(r != NULL, "%s", sonine_last_error());
  return r;
}

/* At N = 2 on the paper's model (linearised reference at P = 2, Maxwellian grains) the
 * orders are (4.27)–(4.31), and the paper's state and closed forms are those of the paper. */
START_TEST(test_paper_model_point_is_the_closed_form) {
  sonine_converge_options o;
  sonine_converge_options_default(&o);
  o.order = 2;
  o.ref_order = 2;
  o.reference_model = SONINE_REFERENCE_PAPER;
  o.grain_model = SONINE_GRAIN_MODEL_MAXWELLIAN;
  sonine_converge *w;
  sonine_converge_result *r = point(&o, &w);
  const double alphas[] = {0.3, 0.7, 1.0};
  for (int k = 0; k < 3; k++) {
    sonine_params p;
    sonine_params_default(&p);
    p.alpha = p.alpha0 = alphas[k];
    ck_assert_int_eq(sonine_converge_point(w, &p, r), SONINE_SUCCESS);
    ck_assert(!r->stopped && r->stopped_at == SONINE_CONVERGE_NSTAGES && r->n_valid == 2);
    sonine_state s;
    sonine_closed_form cf;
    ck_assert_int_eq(sonine_state_solve(&p, &s), 0);
    ck_assert_int_eq(sonine_closed_form_eval(&p, &s, &cf), 0);
    /* the same call on the same state: bit for bit */
    ck_assert(r->paper_state.T_star == s.T_star && r->closed_form.D2 == cf.D2);
    /* 1e-12: relative roundoff of D*, λ* (O(1) numbers from 2×2 solves); ε0 − 1 ~ 1e-4 is a
     * difference of O(1) numbers, compared on the scale of 1 */
    ck_assert_double_eq_tol(r->D_star[1], cf.D2, 1e-12 * cf.D2);
    ck_assert_double_eq_tol(r->lambda_star[1], cf.lambda2, 1e-12 * cf.lambda2);
    ck_assert_double_eq_tol(r->D_star[0], cf.D1, 1e-12 * cf.D1);
    ck_assert_double_eq_tol(r->eps0[1], cf.eps0_2, 1e-13);
    /* the model's state at P = 2 on the paper's model is the paper's state (c = a_2 = c) */
    ck_assert_double_eq_tol(r->state.T_star, s.T_star, 1e-12 * s.T_star);
    ck_assert_double_eq_tol(r->state.c0, s.c0, 1e-12);
    /* exact estimator: no sampling error */
    ck_assert(r->D_star_err[0] == 0.0 && r->eps0_err[1] == 0.0);
  }
  sonine_converge_result_free(r);
  sonine_converge_free(w);
}
END_TEST

/* D*(ω = 0) and λ*(ω = 0) of the spectra are the static D*, λ* of the orders on the same
 * state: one complex LU of K − iω*I without pivoting against the engine's nested real LU
 * solves (sonine_spectrum.h).  1e-13: the two routes' roundoff on O(1) numbers at N = 6. */
START_TEST(test_spectrum_at_zero_is_the_orders) {
  const double omega[3] = {0.0, 0.7, 5.0};
  sonine_converge_options o;
  sonine_converge_options_default(&o);
  o.order = 6;
  o.nomega = 3;
  o.omega = omega;
  sonine_converge *w;
  sonine_converge_result *r = point(&o, &w);
  sonine_params p;
  sonine_params_default(&p);
  ck_assert_int_eq(sonine_converge_point(w, &p, r), SONINE_SUCCESS);
  ck_assert(r->spectrum && r->spectrum->nomega == 3 && r->spectrum->n_valid == 6);
  for (size_t n = 0; n < 6; n++) {
    ck_assert_double_eq_tol(r->spectrum->D_re[n], r->D_star[n], 1e-13);
    ck_assert_double_eq_tol(r->spectrum->lambda_re[n], r->lambda_star[n], 1e-13);
    ck_assert_double_eq_tol(r->spectrum->D_im[n], 0.0, 1e-13);
  }
  /* the workspace copied the frequencies: the caller's array may change */
  ck_assert(sonine_converge_options_of(w)->omega != omega &&
            sonine_converge_options_of(w)->omega[2] == 5.0);
  sonine_converge_result_free(r);
  sonine_converge_free(w);
}
END_TEST

/* The states of the spectra's truncation-error tests: the default case, a dense and very
 * inelastic suspension, a heavy intruder, a nearly elastic one, and d = 2. */
static sonine_params error_state(int k) {
  sonine_params p;
  sonine_params_default(&p);
  switch (k) {
  case 1: p.phi = 0.5; p.alpha = p.alpha0 = 0.3; break;
  case 2: p.mass_ratio = 5.0; break;
  case 3: p.phi = 0.3; p.alpha = p.alpha0 = 0.9; break;
  case 4: sonine_test_params_in(&p, 2); break;
  default: break;
  }
  return p;
}
#define N_ERROR_STATES 5

/* A point at orders 1…N, reference order P, with the frequencies om (nw of them). */
static sonine_converge_result *spectrum_point(size_t N, size_t P, size_t nw, const double *om,
                                              const sonine_params *p, sonine_converge **w) {
  sonine_converge_options o;
  sonine_converge_options_default(&o);
  o.order = N;
  o.ref_order = P;
  o.nomega = nw;
  o.omega = om;
  o.shifts = 0;
  sonine_converge_result *r = point(&o, w);
  ck_assert_msg(sonine_converge_point(*w, p, r) == SONINE_SUCCESS, "%s", r->message);
  return r;
}

/* At ω* = 0 the spectra are the static orders, so the spectra's error by the tail rule is
 * the table's eps0_best error, term by term: a second route to the same number (the table
 * reads the engine's nested real solves at every P, the spectra one complex LU at P and
 * their own plans at the lower P).  The same for ε(0) against the rule applied in the test
 * to the table's ε column (its T* at each P from the table's reference series).  1e-14:
 * ε0 ≈ 1 and ε ≈ 0.9 from either route carry a roundoff of a few 1e-16 (measured
 * differences of the errors ≤ 1e-15); the changes are differences of such numbers. */
START_TEST(test_spectrum_error_at_zero_is_the_best_estimates) {
  const double om[2] = {0.0, 3.0};
  const size_t NP[3][2] = {{4, 5}, {6, 7}, {10, 11}};
  for (int k = 0; k < N_ERROR_STATES; k++)
    for (int j = 0; j < 3; j++) {
      const sonine_params p = error_state(k);
      sonine_converge *w;
      sonine_converge_result *r = spectrum_point(NP[j][0], NP[j][1], 2, om, &p, &w);
      const sonine_converge_spectrum_best *b = r->spectrum_best;
      const sonine_table *t = r->table;
      ck_assert(b && b->N == t->n_valid[t->P_max - 2] && b->P[0] == NP[j][1]);
      ck_assert_msg(fabs(b->eps0[0] - (1.0 + t->eps0_minus_1)) <= 1e-14 &&
                        fabs(b->eps0_change_N[0] - t->eps0_change_N) <= 1e-14 &&
                        fabs(b->eps0_change_P[0] - t->eps0_change_P) <= 1e-14 &&
                        fabs(b->eps0_error[0] - t->eps0_error) <= 1e-14,
                    "state %d, N = %zu: spectrum %.17g ± %.6g (ΔN %.6g, ΔP %.6g), table %.17g "
                    "± %.6g (ΔN %.6g, ΔP %.6g)", k, NP[j][0], b->eps0[0], b->eps0_error[0],
                    b->eps0_change_N[0], b->eps0_change_P[0], 1.0 + t->eps0_minus_1,
                    t->eps0_error, t->eps0_change_N, t->eps0_change_P);
      /* the P tail is there (two reference orders below P) and is not the N tail */
      ck_assert(b->P[1] == NP[j][1] - 1 && b->P[2] == NP[j][1] - 2);
      ck_assert(b->eps0_change_P[0] > 0.0 && b->eps0_change_P[1] > 0.0);
      /* ε(0): the table has no ε best estimate, so the rule is applied here, by hand, to the
       * table's ε column (the corner, the last two steps along N at P, along P at N) */
      const size_t N = b->N, P = NP[j][1];
      const double e[3] = {sonine_table_eps(t, N, P), sonine_table_eps(t, N - 1, P),
                           sonine_table_eps(t, N - 2, P)};
      const double f[3] = {e[0], sonine_table_eps(t, N, P - 1), sonine_table_eps(t, N, P - 2)};
      const double dN = fmax(fabs(e[0] - e[1]), fabs(e[1] - e[2]));
      const double dP = fmax(fabs(f[0] - f[1]), fabs(f[1] - f[2]));
      ck_assert_msg(fabs(b->eps[0] - e[0]) <= 1e-14 && fabs(b->eps_change_N[0] - dN) <= 1e-14 &&
                        fabs(b->eps_change_P[0] - dP) <= 1e-14 &&
                        fabs(b->eps_error[0] - (dN + dP)) <= 1e-14,
                    "state %d, N = %zu: spectrum eps %.17g ± %.6g (ΔN %.6g, ΔP %.6g), table "
                    "%.17g ± %.6g (ΔN %.6g, ΔP %.6g)", k, NP[j][0], b->eps[0], b->eps_error[0],
                    b->eps_change_N[0], b->eps_change_P[0], e[0], dN + dP, dN, dP);
      ck_assert(b->eps_change_P[0] > 0.0 && b->eps_change_P[1] > 0.0);
      sonine_converge_result_free(r);
      sonine_converge_free(w);
    }
}
END_TEST

/* The spectra's truncation errors are honest bounds: at every frequency, from ω* = 0 to
 * 1e12 (where ε0(ω) is its high-frequency limit and D*, λ* are i τ0/ω*, i/ω*), the best
 * estimate at (N, P) = (4, 5), (6, 7), (10, 11) differs from the much higher order
 * (30, 16) by less than its error, for ε0(ω), D*(ω), λ*(ω) (complex moduli) and ε(ω), at
 * five states.  The reference's own error is added; it is required below 5 % of the error
 * tested (measured at most 2.7 %: 3.5e-14 against 1.3e-11 at ω* = 10, (10, 11)), so that the
 * reference resolves the actual difference.  Measured largest |actual|/error over these 780
 * cases (5 states, 3 corners, 13 frequencies, 4 quantities): 0.391 for ε0 (m0/m = 5, (4, 5),
 * ω* = 10), 0.537 for D* (d = 2, (4, 5), ω* = 1e12), 0.562 for λ* (d = 2, (6, 7), ω* = 1e9),
 * 0.438 for ε (m0/m = 5, (4, 5), ω* = 10): the rule holds with a margin of about 2, no more.
 * ε's P tail must carry T*'s change with P: taken from ε0's column instead it fails at the
 * default state, (10, 11), ω* = 10 (|actual| 2.2e-11 against 1.3e-11). */
START_TEST(test_spectrum_error_bounds_the_truncation) {
  const double om[] = {0.0, 0.1, 0.3, 1.0, 3.0, 10.0, 30.0, 100.0, 1e3, 1e4, 1e6, 1e9, 1e12};
  const size_t nw = sizeof om / sizeof om[0];
  const size_t NP[3][2] = {{4, 5}, {6, 7}, {10, 11}};
  double worst[4] = {0.0, 0.0, 0.0, 0.0};
  char where[4][160] = {"", "", "", ""};
  for (int k = 0; k < N_ERROR_STATES; k++) {
    const sonine_params p = error_state(k);
    sonine_converge *wr;
    sonine_converge_result *rr = spectrum_point(30, 16, nw, om, &p, &wr);
    const sonine_converge_spectrum_best *x = rr->spectrum_best;
    ck_assert_uint_eq(x->N, 30);
    for (int j = 0; j < 3; j++) {
      sonine_converge *w;
      sonine_converge_result *r = spectrum_point(NP[j][0], NP[j][1], nw, om, &p, &w);
      const sonine_converge_spectrum_best *b = r->spectrum_best;
      for (size_t i = 0; i < nw; i++) {
        const double act[4] = {fabs(b->eps0[i] - x->eps0[i]),
                               hypot(b->D_re[i] - x->D_re[i], b->D_im[i] - x->D_im[i]),
                               hypot(b->lambda_re[i] - x->lambda_re[i],
                                     b->lambda_im[i] - x->lambda_im[i]),
                               fabs(b->eps[i] - x->eps[i])};
        const double err[4] = {b->eps0_error[i], b->D_error[i], b->lambda_error[i],
                               b->eps_error[i]};
        const double rerr[4] = {x->eps0_error[i], x->D_error[i], x->lambda_error[i],
                                x->eps_error[i]};
        for (int q = 0; q < 4; q++) {
          ck_assert_msg(isfinite(err[q]) && err[q] > 0.0 && rerr[q] <= 0.05 * err[q] &&
                            act[q] <= err[q] + rerr[q],
                        "state %d, (N, P) = (%zu, %zu), omega* = %g, quantity %d: |actual| = "
                        "%.3g, error %.3g (reference's %.3g)", k, NP[j][0], NP[j][1], om[i], q,
                        act[q], err[q], rerr[q]);
          if (act[q] / err[q] > worst[q]) {
            worst[q] = act[q] / err[q];
            snprintf(where[q], sizeof where[q], "state %d, (N, P) = (%zu, %zu), omega* = %g", k,
                     NP[j][0], NP[j][1], om[i]);
          }
        }
      }
      sonine_converge_result_free(r);
      sonine_converge_free(w);
    }
    sonine_converge_result_free(rr);
    sonine_converge_free(wr);
  }
  for (int q = 0; q < 4; q++)
    printf("spectrum truncation error of %s: largest |actual|/error %.3f (%s)\n",
           q == 0 ? "eps0" : q == 1 ? "D*" : q == 2 ? "lambda*" : "eps", worst[q], where[q]);
}
END_TEST

/* A stage that fails stops the point there: γ* = 0 with α < 1 has no steady state (a bad
 * input, SONINE_ENOSTEADY, of the paper's state); the later stages report success (not run)
 * and their fields are NaN.  A series that does not converge (γ* = 0.001, α = 0.1, T/T_b <
 * 1/2: SONINE_ENOCONV) is partial: every later stage runs and the orders are numbers. */
START_TEST(test_stopped_and_partial_points) {
  sonine_converge_options o;
  sonine_converge_options_default(&o);
  o.order = 3;
  o.ref_order = 12;
  sonine_converge *w;
  sonine_converge_result *r = point(&o, &w);
  sonine_params p;
  sonine_params_default(&p);
  p.gamma_star = (sonine_override){1, 0.0};
  ck_assert_int_eq(sonine_converge_point(w, &p, r), SONINE_ENOSTEADY);
  ck_assert(r->stopped && r->stopped_at == SONINE_CONVERGE_STAGE_STATE);
  ck_assert_int_eq(r->stage[SONINE_CONVERGE_STAGE_STATE].status, SONINE_ENOSTEADY);
  ck_assert_int_eq(r->stage[SONINE_CONVERGE_STAGE_ORDERS].status, SONINE_SUCCESS);
  ck_assert(strstr(r->message, "gamma_star") != NULL);
  const int f = sonine_converge_field_find("orders", "D_star");
  double v[3];
  ck_assert_uint_eq(sonine_converge_field_get(r, (size_t)f, v), 3);
  ck_assert(isnan(v[0]) && isnan(v[2]));
  p.gamma_star = (sonine_override){1, 0.001};
  p.alpha = p.alpha0 = 0.1;
  ck_assert_int_eq(sonine_converge_point(w, &p, r), SONINE_ENOCONV);
  ck_assert(!r->stopped && r->stopped_at == SONINE_CONVERGE_NSTAGES);
  ck_assert_int_eq(r->stage[SONINE_CONVERGE_STAGE_TABLE].status, SONINE_ENOCONV);
  ck_assert_int_eq(r->stage[SONINE_CONVERGE_STAGE_ORDERS].status, SONINE_SUCCESS);
  ck_assert(r->n_valid == 3 && isfinite(r->eps0[2]) && r->table->reference_status == SONINE_ENOCONV);
  sonine_converge_field_get(r, (size_t)sonine_converge_field_find("reference", "converging"), v);
  ck_assert(v[0] == 0.0);
  sonine_converge_result_free(r);
  sonine_converge_free(w);
  /* a refused frequency of the spectrum (beyond sonine_spectrum_omega_max, ~1.8e146) is a
   * partial status: the point is not stopped, the valid frequency keeps its numbers (those
   * of a run of it alone), the refused one is NaN at every order */
  const double om[2] = {1.0, 1e200};
  o.nomega = 2;
  o.omega = om;
  r = point(&o, &w);
  sonine_params_default(&p);
  ck_assert_int_eq(sonine_converge_point(w, &p, r), SONINE_EDOM);
  ck_assert(!r->stopped && r->stage[SONINE_CONVERGE_STAGE_SPECTRUM].status == SONINE_EDOM);
  ck_assert(strstr(r->message, "1e+200") != NULL);
  double s2[6];
  ck_assert_uint_eq(sonine_converge_field_get(r, (size_t)sonine_converge_field_find(
                        "spectrum", "D_re"), s2), 6);
  o.nomega = 1;
  sonine_converge *w1;
  sonine_converge_result *r1 = point(&o, &w1);
  ck_assert_int_eq(sonine_converge_point(w1, &p, r1), SONINE_SUCCESS);
  double s1[3];
  sonine_converge_field_get(r1, (size_t)sonine_converge_field_find("spectrum", "D_re"), s1);
  for (int n = 0; n < 3; n++) ck_assert(s2[n] == s1[n] && isfinite(s1[n]) && isnan(s2[3 + n]));
  sonine_converge_result_free(r1);
  sonine_converge_free(w1);
  sonine_converge_result_free(r);
  sonine_converge_free(w);
}
END_TEST

/* keep_table: where the paper-level state fails (the cooling gas in a constant field, m0/m =
 * 5, α = 0.3: a singular paper-level system, SONINE_ESING) the point stops at the paper's
 * state as without the option, and its table is nevertheless there with its own status: the
 * same numbers as sonine_table_compute on a table of its own (a second route: the table's
 * standalone entry point, its own plans), every entry, the best estimate and the reference
 * series; the table's fields hold values, the orders' stay NaN.  Where the paper-level state
 * succeeds the option changes nothing. */
START_TEST(test_kept_table_where_the_paper_state_fails_is_the_tables_own) {
  sonine_params p;
  sonine_params_default(&p);
  p.system = SONINE_SYSTEM_COOLING;
  p.field = SONINE_FIELD_CONSTANT;
  p.mass_ratio = 5.0;
  p.alpha = p.alpha0 = 0.3;
  sonine_converge_options o;
  sonine_converge_options_default(&o);
  o.order = 4;
  o.ref_order = 5;
  sonine_converge *w0, *w1;
  sonine_converge_result *r0 = point(&o, &w0);
  o.keep_table = 1;
  sonine_converge_result *r1 = point(&o, &w1);
  ck_assert_int_eq(sonine_converge_options_of(w1)->keep_table, 1);
  const int st0 = sonine_converge_point(w0, &p, r0);
  ck_assert_int_eq(st0, SONINE_ESING);
  ck_assert(r0->stopped && r0->stopped_at == SONINE_CONVERGE_STAGE_STATE && !r0->table_kept);
  ck_assert_int_eq(r0->stage[SONINE_CONVERGE_STAGE_TABLE].status, SONINE_SUCCESS); /* not run */
  ck_assert_int_eq(sonine_converge_point(w1, &p, r1), st0);
  ck_assert(r1->stopped && r1->stopped_at == SONINE_CONVERGE_STAGE_STATE);
  ck_assert_str_eq(r1->message, r0->message);
  sonine_table *t = sonine_table_alloc(4, 5);
  ck_assert_ptr_nonnull(t);
  const int tst = sonine_table_compute(&p, NULL, t);
  ck_assert(tst == SONINE_SUCCESS || tst == SONINE_ENOCONV || tst == SONINE_ELOSS);
  ck_assert_int_eq(r1->stage[SONINE_CONVERGE_STAGE_TABLE].status, tst);
  ck_assert(r1->table_kept);
  const sonine_table *k = r1->table;
  for (size_t P = 2; P <= 5; P++) {
    ck_assert_uint_eq(k->n_valid[P - 2], t->n_valid[P - 2]);
    for (size_t N = 1; N <= 4; N++) {
      const double a = sonine_table_eps0(k, N, P), b = sonine_table_eps0(t, N, P);
      ck_assert_msg(a == b || (isnan(a) && isnan(b)), "eps0(%zu, %zu) %.17g, %.17g", N, P, a, b);
      const double d = sonine_table_D_star(k, N, P), e = sonine_table_D_star(t, N, P);
      ck_assert_msg(d == e || (isnan(d) && isnan(e)), "D*(%zu, %zu) %.17g, %.17g", N, P, d, e);
    }
    ck_assert(k->reference->order[P].P == t->reference->order[P].P);
    if (t->reference->order[P].P == P) ck_assert(k->reference->order[P].b[2] == t->reference->order[P].b[2]);
  }
  ck_assert(k->eps0_minus_1 == t->eps0_minus_1 || (isnan(k->eps0_minus_1) && isnan(t->eps0_minus_1)));
  /* a buffer as large as the largest field read here (field_get writes all of a field:
   * the table's eps0 is (P - 1) N values) */
  double v[64];
  const size_t fb = (size_t)sonine_converge_field_find("reference", "b"),
               ft = (size_t)sonine_converge_field_find("table", "eps0"),
               fo = (size_t)sonine_converge_field_find("orders", "eps0");
  ck_assert(sonine_converge_field_size(r1, fb) <= 64 && sonine_converge_field_size(r1, ft) <= 64 &&
            sonine_converge_field_size(r0, ft) <= 64 && sonine_converge_field_size(r1, fo) <= 64);
  sonine_converge_field_get(r1, fb, v);
  ck_assert(v[2] == t->reference->order[5].b[2] || (isnan(v[2]) && t->reference->order[5].P != 5));
  sonine_converge_field_get(r1, ft, v);
  ck_assert(v[0] == sonine_table_eps0(t, 1, 2));
  sonine_converge_field_get(r0, ft, v);
  ck_assert(isnan(v[0])); /* without the option: not computed */
  sonine_converge_field_get(r1, fo, v);
  ck_assert(isnan(v[0]) && isnan(v[3])); /* the orders rest on the paper's state */
  sonine_table_free(t);
  /* the paper-level state succeeds: the same point with and without the option */
  p.field = SONINE_FIELD_SCALED;
  p.mass_ratio = 1.0;
  p.alpha = p.alpha0 = 0.8;
  ck_assert_int_eq(sonine_converge_point(w1, &p, r1), sonine_converge_point(w0, &p, r0));
  ck_assert(!r1->table_kept && r1->stopped == r0->stopped && r1->n_valid == r0->n_valid);
  for (size_t n = 0; n < 4; n++) ck_assert(r1->eps0[n] == r0->eps0[n]);
  sonine_converge_result_free(r0);
  sonine_converge_result_free(r1);
  sonine_converge_free(w0);
  sonine_converge_free(w1);
}
END_TEST

/* The workspace keeps plans and tensors across a sweep, never results: a point computed
 * after others is bit for bit the point computed in a fresh workspace, in d = 3 and d = 2,
 * with the Monte Carlo estimator too (its plans are per dimension). */
START_TEST(test_sweep_carries_nothing_from_point_to_point) {
  for (int est = SONINE_CONVERGE_EXACT; est <= SONINE_CONVERGE_SOBOL; est++) {
    sonine_converge_options o;
    sonine_converge_options_default(&o);
    o.order = 4;
    o.estimator = est;
    o.samples = 64;
    o.replicas = 4;
    sonine_converge *w, *fresh;
    sonine_converge_result *r = point(&o, &w), *q = point(&o, &fresh);
    sonine_params a, b;
    sonine_test_params_in(&a, 2);
    sonine_params_default(&b);
    b.alpha = b.alpha0 = 0.8;
    b.mass_ratio = 2.0;
    ck_assert_int_eq(sonine_converge_point(w, &a, r), SONINE_SUCCESS);
    ck_assert_int_eq(sonine_converge_point(w, &b, r), SONINE_SUCCESS);
    ck_assert_int_eq(sonine_converge_point(fresh, &b, q), SONINE_SUCCESS);
    for (size_t n = 0; n < 4; n++)
      ck_assert(r->D_star[n] == q->D_star[n] && r->eps0[n] == q->eps0[n] &&
                r->eps0_err[n] == q->eps0_err[n]);
    ck_assert(r->table->eps0_minus_1 == q->table->eps0_minus_1 &&
              r->table->shift_grain_model == q->table->shift_grain_model);
    /* the result is a copy: another point overwrites the workspace, not r */
    const double keep = r->eps0[3];
    ck_assert_int_eq(sonine_converge_point(fresh, &a, q), SONINE_SUCCESS);
    ck_assert(r->eps0[3] == keep && q->eps0[3] != keep);
    sonine_converge_result_free(r);
    sonine_converge_result_free(q);
    sonine_converge_free(w);
    sonine_converge_free(fresh);
  }
}
END_TEST

/* The shifts cost two more solves of the corner and nothing when not asked for: off, they
 * are NaN and everything else is bit for bit the same. */
START_TEST(test_shifts_only_when_asked) {
  sonine_converge_options o;
  sonine_converge_options_default(&o);
  o.order = 5;
  sonine_converge *w1, *w0;
  sonine_converge_result *r1 = point(&o, &w1);
  o.shifts = 0;
  sonine_converge_result *r0 = point(&o, &w0);
  sonine_params p;
  sonine_params_default(&p);
  ck_assert_int_eq(sonine_converge_point(w1, &p, r1), SONINE_SUCCESS);
  ck_assert_int_eq(sonine_converge_point(w0, &p, r0), SONINE_SUCCESS);
  ck_assert(isfinite(r1->table->shift_reference) && isfinite(r1->table->shift_grain_model));
  ck_assert(isnan(r0->table->shift_reference) && isnan(r0->table->shift_grain_model));
  ck_assert(r0->table->eps0_minus_1 == r1->table->eps0_minus_1 &&
            r0->table->eps0_error == r1->table->eps0_error && r0->eps0[4] == r1->eps0[4]);
  sonine_converge_result_free(r1);
  sonine_converge_result_free(r0);
  sonine_converge_free(w1);
  sonine_converge_free(w0);
}
END_TEST

/* The shifts computed later from a point's corner (sonine_converge_corner_of, then
 * sonine_converge_shifts on the workspace without shifts) are the point's own with shifts = 1,
 * bit for bit (the same operations on the same inputs), for both reference models and both
 * grain models, across a sweep whose corners are kept and read back after the sweep; a point
 * without a best estimate gives NaN; a corner of other orders is refused. */
START_TEST(test_shifts_later_are_the_points_shifts) {
  static const struct { int model, grains; } choice[] = {
      {SONINE_REFERENCE_FULL, SONINE_GRAIN_MODEL_SONINE}, {SONINE_REFERENCE_PAPER, SONINE_GRAIN_MODEL_SONINE},
      {SONINE_REFERENCE_FULL, SONINE_GRAIN_MODEL_MAXWELLIAN}};
  static const double alpha[] = {0.3, 0.7, 0.95}, mass[] = {0.5, 2.0, 5.0};
  for (size_t c = 0; c < sizeof choice / sizeof choice[0]; c++) {
    sonine_converge_options o;
    sonine_converge_options_default(&o);
    o.order = 6;
    o.reference_model = choice[c].model;
    o.grain_model = choice[c].grains;
    sonine_converge *w1, *w0;
    sonine_converge_result *r1 = point(&o, &w1);
    o.shifts = 0;
    sonine_converge_result *r0 = point(&o, &w0);
    sonine_converge_corner corner[3];
    double want[3][2];
    sonine_params p[3];
    for (int k = 0; k < 3; k++) {
      sonine_params_default(&p[k]);
      p[k].alpha = p[k].alpha0 = alpha[k];
      p[k].mass_ratio = mass[k];
      ck_assert_int_eq(sonine_converge_point(w1, &p[k], r1), SONINE_SUCCESS);
      want[k][0] = r1->table->shift_reference;
      want[k][1] = r1->table->shift_grain_model;
      ck_assert(isfinite(want[k][0]) && isfinite(want[k][1]));
      ck_assert_int_eq(sonine_converge_point(w0, &p[k], r0), SONINE_SUCCESS);
      ck_assert_int_eq(sonine_converge_corner_of(r0, &corner[k]), SONINE_SUCCESS);
      ck_assert_uint_eq(corner[k].n_valid, r0->table->n_valid[r0->P - 2]);
    }
    for (int k = 0; k < 3; k++) {
      double sr, sg;
      ck_assert_int_eq(sonine_converge_shifts(w0, &p[k], &corner[k], &sr, &sg), SONINE_SUCCESS);
      ck_assert_msg(sr == want[k][0] && sg == want[k][1],
                    "choice %zu point %d: shifts later %.17g %.17g, the point's %.17g %.17g", c,
                    k, sr, sg, want[k][0], want[k][1]);
    }
    sonine_converge_result_free(r1);
    sonine_converge_result_free(r0);
    sonine_converge_free(w1);
    sonine_converge_free(w0);
  }
  /* no best estimate: a point stopped at the state (alpha outside its range) */
  sonine_converge_options o;
  sonine_converge_options_default(&o);
  o.order = 4;
  o.shifts = 0;
  sonine_converge *w;
  sonine_converge_result *r = point(&o, &w);
  sonine_params p;
  sonine_params_default(&p);
  sonine_converge_corner good, none;
  ck_assert_int_eq(sonine_converge_point(w, &p, r), SONINE_SUCCESS);
  ck_assert_int_eq(sonine_converge_corner_of(r, &good), SONINE_SUCCESS);
  sonine_params bad = p;
  bad.alpha = 1.5;
  ck_assert_int_ne(sonine_converge_point(w, &bad, r), SONINE_SUCCESS);
  ck_assert_int_eq(sonine_converge_corner_of(r, &none), SONINE_SUCCESS);
  ck_assert_uint_eq(none.n_valid, 0);
  double sr = 0, sg = 0;
  ck_assert_int_eq(sonine_converge_shifts(w, &p, &none, &sr, &sg), SONINE_SUCCESS);
  ck_assert(isnan(sr) && isnan(sg));
  /* a corner of another reference order */
  good.reference.P = 3;
  ck_assert_int_eq(sonine_converge_shifts(w, &p, &good, &sr, &sg), SONINE_EINVAL);
  ck_assert(strstr(sonine_last_error(), "corner") != NULL);
  ck_assert_int_eq(sonine_converge_shifts(w, &p, NULL, &sr, &sg), SONINE_EINVAL);
  sonine_converge_result_free(r);
  sonine_converge_free(w);
}
END_TEST

/* NULL options are the defaults; bad options are refused by name with their valid range; a
 * result of another workspace is refused, not overrun. */
START_TEST(test_options_defaults_and_messages) {
  sonine_converge *w = sonine_converge_alloc(NULL);
  ck_assert_ptr_nonnull(w);
  const sonine_converge_options *o = sonine_converge_options_of(w);
  ck_assert(o->order == 10 && o->ref_order == SONINE_TABLE_P_DEFAULT(10) &&
            o->reference_model == SONINE_REFERENCE_FULL && o->grain_model == SONINE_GRAIN_MODEL_SONINE &&
            o->estimator == SONINE_CONVERGE_EXACT && o->shifts == 1 && o->nomega == 0);
  sonine_converge_options b;
  sonine_converge_options_default(&b);
  b.order = 0;
  sonine_clear_error();
  ck_assert_ptr_null(sonine_converge_alloc(&b));
  ck_assert(strstr(sonine_last_error(), "order = 0 is outside its valid range [1, 40]"));
  sonine_converge_options_default(&b);
  b.ref_order = SONINE_REFERENCE_PMAX + 1;
  ck_assert_ptr_null(sonine_converge_alloc(&b));
  ck_assert(strstr(sonine_last_error(), "ref_order"));
  sonine_converge_options_default(&b);
  b.estimator = SONINE_CONVERGE_MC;
  b.replicas = 1;
  ck_assert_ptr_null(sonine_converge_alloc(&b));
  ck_assert(strstr(sonine_last_error(), "replicas = 1"));
  const double bad[2] = {1.0, NAN};
  sonine_converge_options_default(&b);
  b.nomega = 2;
  b.omega = bad;
  ck_assert_ptr_null(sonine_converge_alloc(&b));
  ck_assert_int_eq(sonine_last_status(), SONINE_ENONFINITE);
  ck_assert(strstr(sonine_last_error(), "omega[1]"));
  /* the spectra with a sampled estimator: refused (they solve the exact rules' matrix) */
  const double w0 = 0.0;
  sonine_converge_options_default(&b);
  b.estimator = SONINE_CONVERGE_MC;
  b.nomega = 1;
  b.omega = &w0;
  ck_assert_ptr_null(sonine_converge_alloc(&b));
  ck_assert_int_eq(sonine_last_status(), SONINE_EINVAL);
  ck_assert(strstr(sonine_last_error(), "the spectra use the exact rules only"));
  b.estimator = SONINE_CONVERGE_EXACT;
  sonine_converge *we = sonine_converge_alloc(&b);
  ck_assert_ptr_nonnull(we);
  sonine_converge_free(we);
  sonine_converge_options_default(&b);
  b.order = 3;
  sonine_converge *w3 = sonine_converge_alloc(&b);
  sonine_converge_result *r3 = sonine_converge_result_alloc(w3);
  sonine_params p;
  sonine_params_default(&p);
  EXPECT_FAIL(sonine_converge_point(w, &p, r3), SONINE_EINVAL, "another workspace");
  EXPECT_FAIL(sonine_converge_point(w, NULL, r3), SONINE_EINVAL, "NULL");
  sonine_converge_result_free(r3);
  sonine_converge_free(w3);
  sonine_converge_free(w);
}
END_TEST

/* The words of the choices round-trip, and a bad word is refused naming the valid ones. */
START_TEST(test_choice_words) {
  const struct { const char *option; int n; const char *(*name)(int); } C[] = {
    {"estimator", 3, sonine_converge_estimator_name},
    {"reference", 2, sonine_converge_reference_name},
    {"grain_model", 2, sonine_converge_grain_model_name}};
  for (int c = 0; c < 3; c++) {
    for (int v = 0; v < C[c].n; v++) {
      int got = -1;
      ck_assert_int_eq(sonine_converge_choice(C[c].option, C[c].name(v), &got), SONINE_SUCCESS);
      ck_assert_int_eq(got, v);
    }
    ck_assert_ptr_null(C[c].name(C[c].n));
  }
  ck_assert_str_eq(sonine_converge_estimator_name(SONINE_CONVERGE_SOBOL), "sobol");
  ck_assert_str_eq(sonine_converge_reference_name(SONINE_REFERENCE_FULL), "full");
  ck_assert_str_eq(sonine_converge_grain_model_name(SONINE_GRAIN_MODEL_MAXWELLIAN), "maxwellian");
  int v;
  EXPECT_FAIL(sonine_converge_choice("grain_model", "spherical", &v), SONINE_EINVAL,
              "(valid: 'maxwellian', 'sonine')");
  /* the former name of the option (grains are a count elsewhere): refused naming grain_model */
  EXPECT_FAIL(sonine_converge_choice("grains", "sonine", &v), SONINE_EINVAL,
              "is now \"grain_model\"");
}
END_TEST

/* The field table names every number once, and field_get reads the result's own numbers
 * (against its struct fields directly). */
START_TEST(test_fields_name_the_result) {
  size_t n = 0;
  for (; sonine_converge_field_info(n); n++) {
    const sonine_converge_field *f = sonine_converge_field_info(n);
    ck_assert_int_eq(sonine_converge_field_find(f->group, f->key), (int)n);
    ck_assert(f->doc && f->doc[0] && f->symbol && f->symbol[0]);
  }
  ck_assert_uint_gt(n, 60);
  ck_assert_int_eq(sonine_converge_field_find("state", "no-such"), -1);
  const double omega[2] = {0.0, 2.0};
  sonine_converge_options o;
  sonine_converge_options_default(&o);
  o.order = 4;
  o.nomega = 2;
  o.omega = omega;
  sonine_converge *w;
  sonine_converge_result *r = point(&o, &w);
  sonine_params p;
  sonine_params_default(&p);
  ck_assert_int_eq(sonine_converge_point(w, &p, r), SONINE_SUCCESS);
  double v[64];
  const struct { const char *g, *k; size_t size; double first; } E[] = {
    {"state", "T0_over_T", 1, r->state.tau0},
    {"paper_state", "c0", 1, r->paper_state.c0},
    {"closed_form", "eps0_2", 1, r->closed_form.eps0_2},
    {"orders", "eps0", 4, r->eps0[0]},
    {"orders", "n_valid", 1, 4.0},
    {"eps0_best", "value", 1, 1.0 + r->table->eps0_minus_1},
    {"eps0_best", "shift_grain_model", 1, r->table->shift_grain_model},
    {"reference", "b", 6, r->table->reference->order[5].b[0]},
    {"table", "eps0", 16, r->table->eps0[0]},
    {"table", "n_valid", 4, (double)r->table->n_valid[0]},
    {"spectrum", "omega", 2, 0.0},
    {"spectrum", "eps0", 8, r->spectrum->eps0[0]},
    {"spectrum_best", "N", 1, 4.0},
    {"spectrum_best", "eps0_error", 2, r->spectrum_best->eps0_error[0]},
    {"spectrum_best", "lambda_error", 2, r->spectrum_best->lambda_error[0]},
    {"spectrum_best", "eps", 2, r->spectrum_best->eps[0]},
    {"spectrum_best", "eps_error", 2, r->spectrum_best->eps_error[0]},
    {"spectrum_best", "eps_change_P", 2, r->spectrum_best->eps_change_P[0]},
    {"spectrum_best", "D_re", 2, r->spectrum_best->D_re[0]},
  };
  for (size_t i = 0; i < sizeof E / sizeof E[0]; i++) {
    const int f = sonine_converge_field_find(E[i].g, E[i].k);
    ck_assert_msg(f >= 0, "%s.%s", E[i].g, E[i].k);
    ck_assert_uint_eq(sonine_converge_field_size(r, (size_t)f), E[i].size);
    ck_assert_uint_eq(sonine_converge_field_get(r, (size_t)f, v), E[i].size);
    ck_assert_msg(v[0] == E[i].first, "%s.%s: %g vs %g", E[i].g, E[i].k, v[0], E[i].first);
  }
  ck_assert_uint_eq(sonine_converge_field_get(r, n, v), 0);
  sonine_converge_result_free(r);
  sonine_converge_free(w);
}
END_TEST

int main(void) {
  Suite *s = suite_create("converge");
  TCase *tc = tcase_create("core");
  tcase_add_checked_fixture(tc, setup, NULL);
  tcase_set_timeout(tc, 60);
  tcase_add_test(tc, test_paper_model_point_is_the_closed_form);
  tcase_add_test(tc, test_spectrum_at_zero_is_the_orders);
  tcase_add_test(tc, test_spectrum_error_at_zero_is_the_best_estimates);
  tcase_add_test(tc, test_spectrum_error_bounds_the_truncation);
  tcase_add_test(tc, test_stopped_and_partial_points);
  tcase_add_test(tc, test_kept_table_where_the_paper_state_fails_is_the_tables_own);
  tcase_add_test(tc, test_sweep_carries_nothing_from_point_to_point);
  tcase_add_test(tc, test_shifts_only_when_asked);
  tcase_add_test(tc, test_shifts_later_are_the_points_shifts);
  tcase_add_test(tc, test_options_defaults_and_messages);
  tcase_add_test(tc, test_choice_words);
  tcase_add_test(tc, test_fields_name_the_result);
  suite_add_tcase(s, tc);
  return sonine_check_run(s);
}
