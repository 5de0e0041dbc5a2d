/* The names of the numbers of a result: one table, in the order of the tool's JSON, that the
 * front-ends print and a results layer reads (sonine_converge_field_info). */
#include <math.h>
#include <string.h>

#include "converge/converge_internal.h"
#include "sonine_errno.h"

enum {
  G_STATE, G_PAPER, G_CLOSED, G_ORDERS, G_BEST, G_REFERENCE, G_TABLE, G_SPECTRUM, G_SBEST
};

#define S_STATE SONINE_CONVERGE_STAGE_STATE
#define S_CLOSED SONINE_CONVERGE_STAGE_CLOSED_FORM
#define S_TABLE SONINE_CONVERGE_STAGE_TABLE
#define S_MODEL SONINE_CONVERGE_STAGE_MODEL_STATE
#define S_ORDERS SONINE_CONVERGE_STAGE_ORDERS
#define S_SPECTRUM SONINE_CONVERGE_STAGE_SPECTRUM
#define SC SONINE_CONVERGE_SCALAR
#define PO SONINE_CONVERGE_PER_ORDER
#define PC SONINE_CONVERGE_PER_CELL
#define PP SONINE_CONVERGE_PER_P
#define PK SONINE_CONVERGE_PER_COEFF
#define PW SONINE_CONVERGE_PER_OMEGA
#define PF SONINE_CONVERGE_PER_FREQUENCY

/* Each entry: the public field, its group and its index in the group (what the getter reads). */
typedef struct {
  sonine_converge_field f;
  int group, arg;
} entry;

static const entry FIELDS[] = {
  {{"state", "T_star", "T*", "grains' temperature T* = T/(m σ² γ_St²) of the model's reference state", SC, S_MODEL}, G_STATE, 0},
  {{"state", "c", "c", "grains' fourth cumulant c = a_2 of the model", SC, S_MODEL}, G_STATE, 1},
  {{"state", "T0_over_T", "T0/T", "intruders' temperature over the grains' of the model", SC, S_MODEL}, G_STATE, 2},
  {{"state", "c0", "c0", "intruders' fourth cumulant c0 = b_2 of the model", SC, S_MODEL}, G_STATE, 3},
  {{"state", "gamma_star", "γ*", "grains' drag γ* = γ/ν", SC, S_MODEL}, G_STATE, 4},
  {{"state", "gamma0_star", "γ0*", "intruders' drag γ0* = γ0/ν", SC, S_MODEL}, G_STATE, 5},
  {{"state", "chi", "χ", "grain-grain pair correlation at contact", SC, S_MODEL}, G_STATE, 6},
  {{"state", "chi0", "χ0", "intruder-grain pair correlation at contact", SC, S_MODEL}, G_STATE, 7},
  {{"state", "R", "R", "grains' drag coefficient R of (2.19)", SC, S_MODEL}, G_STATE, 8},
  {{"state", "R0", "R0", "intruders' drag coefficient R0 of (3.17)", SC, S_MODEL}, G_STATE, 9},
  {{"paper_state", "T_star", "T*", "T* of the paper's state (2.15)-(3.15)", SC, S_STATE}, G_PAPER, 0},
  {{"paper_state", "c", "c", "c of the paper's state", SC, S_STATE}, G_PAPER, 1},
  {{"paper_state", "T0_over_T", "T0/T", "T0/T of the paper's state", SC, S_STATE}, G_PAPER, 2},
  {{"paper_state", "c0", "c0", "c0 of the paper's state", SC, S_STATE}, G_PAPER, 3},
  {{"paper_state", "gamma_star", "γ*", "γ* of the paper's state", SC, S_STATE}, G_PAPER, 4},
  {{"paper_state", "gamma0_star", "γ0*", "γ0* of the paper's state", SC, S_STATE}, G_PAPER, 5},
  {{"closed_form", "nu1", "ν_1*", "collision frequency ν_1* of (4.24) on the paper's state", SC, S_CLOSED}, G_CLOSED, 0},
  {{"closed_form", "nu2", "ν_2*", "ν_2* of (4.24)", SC, S_CLOSED}, G_CLOSED, 1},
  {{"closed_form", "nu3", "ν_3*", "ν_3* of (B.5)", SC, S_CLOSED}, G_CLOSED, 2},
  {{"closed_form", "nu4", "ν_4*", "ν_4* of (B.5)", SC, S_CLOSED}, G_CLOSED, 3},
  {{"closed_form", "D1", "D*[1]", "D* at the first Sonine order (4.27)", SC, S_CLOSED}, G_CLOSED, 4},
  {{"closed_form", "D2", "D*[2]", "D* at the second Sonine order (B.9)", SC, S_CLOSED}, G_CLOSED, 5},
  {{"closed_form", "lambda1", "λ*[1]", "λ* at the first Sonine order (4.28)", SC, S_CLOSED}, G_CLOSED, 6},
  {{"closed_form", "lambda2", "λ*[2]", "λ* at the second Sonine order (B.10)", SC, S_CLOSED}, G_CLOSED, 7},
  {{"closed_form", "eps_2", "ε[2]", "ε = D/(T_b λ) at the second order", SC, S_CLOSED}, G_CLOSED, 8},
  {{"closed_form", "eps0_2", "ε0[2]", "ε0 = D/(T0 λ) at the second order", SC, S_CLOSED}, G_CLOSED, 9},
  {{"closed_form", "eps_1", "ε[1]", "ε at the first order", SC, S_CLOSED}, G_CLOSED, 10},
  {{"closed_form", "eps0_1", "ε0[1]", "ε0 at the first order (1: the first order cannot see " "the non-Gaussian reference)", SC, S_CLOSED}, G_CLOSED, 11},
  {{"orders", "D_star", "D*", "D* = m0 ν D/(T n0) (4.26)", PO, S_ORDERS}, G_ORDERS, 0},
  {{"orders", "lambda_star", "λ*", "λ* = m0 ν λ/n0 (4.26)", PO, S_ORDERS}, G_ORDERS, 1},
  {{"orders", "eps", "ε", "ε = D/(T_b λ)", PO, S_ORDERS}, G_ORDERS, 2},
  {{"orders", "eps0", "ε0", "ε0 = D/(T0 λ)", PO, S_ORDERS}, G_ORDERS, 3},
  {{"orders", "D_star_stderr", "±D*", "mc/sobol: standard error of D*", PO, S_ORDERS}, G_ORDERS, 4},
  {{"orders", "lambda_star_stderr", "±λ*", "mc/sobol: standard error of λ*", PO, S_ORDERS}, G_ORDERS, 5},
  {{"orders", "eps_stderr", "±ε", "mc/sobol: standard error of ε", PO, S_ORDERS}, G_ORDERS, 6},
  {{"orders", "eps0_stderr", "±ε0", "mc/sobol: standard error of ε0", PO, S_ORDERS}, G_ORDERS, 7},
  {{"orders", "cond", "cond", "condition number of the engine's matrix K_N", PO, S_ORDERS}, G_ORDERS, 8},
  {{"orders", "check", "check", "the engine's quadrature self-check (relative)", PO, S_ORDERS}, G_ORDERS, 9},
  {{"orders", "n_valid", "n_valid", "orders 1..n_valid passed the engine's checks", SC, S_ORDERS}, G_ORDERS, 10},
  {{"eps0_best", "value", "ε0", "best estimate of ε0: the corner (N, P) of the table", SC, S_TABLE}, G_BEST, 0},
  {{"eps0_best", "error", "±", "its error: truncation in N and P", SC, S_TABLE}, G_BEST, 1},
  {{"eps0_best", "shift_reference", "shift-ref", "change of ε0 with the other reference model", SC, S_TABLE}, G_BEST, 2},
  {{"eps0_best", "shift_grain_model", "shift-grain-model", "change of ε0 with the other grain model", SC, S_TABLE}, G_BEST, 3},
  {{"reference", "a", "a_p", "the grains' Sonine coefficients a_0..a_P of the reference state at P", PK, S_TABLE}, G_REFERENCE, 0},
  {{"reference", "b", "b_p", "the intruders' Sonine coefficients b_0..b_P", PK, S_TABLE}, G_REFERENCE, 1},
  {{"reference", "T_star", "T*", "T* of the reference state at P", SC, S_TABLE}, G_REFERENCE, 2},
  {{"reference", "T0_over_T", "T0/T", "T0/T of the reference state at P", SC, S_TABLE}, G_REFERENCE, 3},
  {{"reference", "converging", "converging", "1 when the reference series converges, 0 (SONINE_ENOCONV) when not", SC, S_TABLE}, G_REFERENCE, 4},
  {{"reference", "dT_rel", "|ΔT*|/T*", "change of T* from P - 1 to P, relative", SC, S_TABLE}, G_REFERENCE, 5},
  {{"reference", "dT0_over_T", "|Δ(T0/T)|", "change of T0/T from P - 1 to P", SC, S_TABLE}, G_REFERENCE, 6},
  {{"reference", "a_last", "|a_P|", "|a_P|", SC, S_TABLE}, G_REFERENCE, 7},
  {{"reference", "b_last", "|b_P|", "|b_P|", SC, S_TABLE}, G_REFERENCE, 8},
  {{"reference", "a_ratio", "a ratio", "envelope ratio of the last grains' coefficients (0 below P = 5)", SC, S_TABLE}, G_REFERENCE, 9},
  {{"reference", "b_ratio", "b ratio", "envelope ratio of the last intruders' coefficients", SC, S_TABLE}, G_REFERENCE, 10},
  {{"reference", "T_over_Tb", "T/T_b", "T/T_b (below 1/2 the series cannot converge in L²(f_M))", SC, S_TABLE}, G_REFERENCE, 11},
  {{"reference", "consistent", "consistent", "1 if P ≥ N + 1 (the reference is complete at N)", SC, S_TABLE}, G_REFERENCE, 12},
  {{"table", "D_star", "D*", "D* on the (N, P) grid", PC, S_TABLE}, G_TABLE, 0},
  {{"table", "lambda_star", "λ*", "λ* on the (N, P) grid", PC, S_TABLE}, G_TABLE, 1},
  {{"table", "eps", "ε", "ε on the (N, P) grid", PC, S_TABLE}, G_TABLE, 2},
  {{"table", "eps0", "ε0", "ε0 on the (N, P) grid", PC, S_TABLE}, G_TABLE, 3},
  {{"table", "n_valid", "n_valid", "per P: orders 1..n_valid passed the engine's checks", PP, S_TABLE}, G_TABLE, 4},
  {{"table", "eps0_minus_1", "ε0-1", "best estimate of ε0 - 1 (the corner)", SC, S_TABLE}, G_TABLE, 5},
  {{"table", "eps0_error", "±", "its error: the tail changes along N and along P, summed", SC, S_TABLE}, G_TABLE, 6},
  {{"table", "eps0_change_N", "ΔN", "the tail change along N", SC, S_TABLE}, G_TABLE, 7},
  {{"table", "eps0_change_P", "ΔP", "the tail change along P", SC, S_TABLE}, G_TABLE, 8},
  {{"spectrum", "omega", "ω*", "reduced frequency ω* = ω/ν", PF, S_SPECTRUM}, G_SPECTRUM, 0},
  {{"spectrum", "D_re", "Re D*(ω)", "real part of D*(ω), the transform of the velocity autocorrelation", PW, S_SPECTRUM}, G_SPECTRUM, 1},
  {{"spectrum", "D_im", "Im D*(ω)", "imaginary part of D*(ω)", PW, S_SPECTRUM}, G_SPECTRUM, 2},
  {{"spectrum", "lambda_re", "Re λ*(ω)", "real part of λ*(ω), the transform of the response to a force impulse", PW, S_SPECTRUM}, G_SPECTRUM, 3},
  {{"spectrum", "lambda_im", "Im λ*(ω)", "imaginary part of λ*(ω)", PW, S_SPECTRUM}, G_SPECTRUM, 4},
  {{"spectrum", "eps0", "ε0(ω)", "ε0(ω) = Re D*/(τ0 Re λ*) = T_eff(ω)/T0", PW, S_SPECTRUM}, G_SPECTRUM, 5},
  {{"spectrum", "eps", "ε(ω)", "ε(ω) = T_eff(ω)/T_b", PW, S_SPECTRUM}, G_SPECTRUM, 6},
  {{"spectrum_best", "omega", "ω*", "reduced frequency ω* = ω/ν", PF, S_SPECTRUM}, G_SBEST, 0},
  {{"spectrum_best", "N", "N", "order of the best estimate: the spectrum's last valid order", SC, S_SPECTRUM}, G_SBEST, 1},
  {{"spectrum_best", "eps0", "ε0(ω)", "best estimate of ε0(ω): the corner (N, P)", PF, S_SPECTRUM}, G_SBEST, 2},
  {{"spectrum_best", "eps0_error", "±", "its error: truncation in N and P, the rule of eps0_best", PF, S_SPECTRUM}, G_SBEST, 3},
  {{"spectrum_best", "eps0_change_N", "ΔN", "the tail change of ε0(ω) along N", PF, S_SPECTRUM}, G_SBEST, 4},
  {{"spectrum_best", "eps0_change_P", "ΔP", "the tail change of ε0(ω) along P", PF, S_SPECTRUM}, G_SBEST, 5},
  {{"spectrum_best", "eps", "ε(ω)", "best estimate of ε(ω) = T_eff(ω)/T_b: the corner (N, P)", PF, S_SPECTRUM}, G_SBEST, 6},
  {{"spectrum_best", "eps_error", "±ε", "its error: truncation in N and P (the P tail with the change of T* in P)", PF, S_SPECTRUM}, G_SBEST, 7},
  {{"spectrum_best", "eps_change_N", "ΔN ε", "the tail change of ε(ω) along N", PF, S_SPECTRUM}, G_SBEST, 8},
  {{"spectrum_best", "eps_change_P", "ΔP ε", "the tail change of ε(ω) along P", PF, S_SPECTRUM}, G_SBEST, 9},
  {{"spectrum_best", "D_re", "Re D*(ω)", "real part of D*(ω) at the corner", PF, S_SPECTRUM}, G_SBEST, 10},
  {{"spectrum_best", "D_im", "Im D*(ω)", "imaginary part of D*(ω) at the corner", PF, S_SPECTRUM}, G_SBEST, 11},
  {{"spectrum_best", "D_error", "±|D*|", "truncation error of the complex D*(ω) (changes as moduli)", PF, S_SPECTRUM}, G_SBEST, 12},
  {{"spectrum_best", "lambda_re", "Re λ*(ω)", "real part of λ*(ω) at the corner", PF, S_SPECTRUM}, G_SBEST, 13},
  {{"spectrum_best", "lambda_im", "Im λ*(ω)", "imaginary part of λ*(ω) at the corner", PF, S_SPECTRUM}, G_SBEST, 14},
  {{"spectrum_best", "lambda_error", "±|λ*|", "truncation error of the complex λ*(ω)", PF, S_SPECTRUM}, G_SBEST, 15},
};
#define NFIELDS (sizeof FIELDS / sizeof FIELDS[0])

const sonine_converge_field *sonine_converge_field_info(size_t i) {
  return i < NFIELDS ? &FIELDS[i].f : NULL;
}

int sonine_converge_field_find(const char *group, const char *key) {
  if (!group || !key) return -1;
  for (size_t i = 0; i < NFIELDS; i++)
    if (!strcmp(FIELDS[i].f.group, group) && !strcmp(FIELDS[i].f.key, key)) return (int)i;
  return -1;
}

size_t sonine_converge_field_size(const sonine_converge_result *r, size_t i) {
  if (!r || i >= NFIELDS) return 0;
  const size_t N = r->N, P = r->P, nw = r->spectrum ? r->spectrum->nomega : 0;
  switch (FIELDS[i].f.shape) {
  case SONINE_CONVERGE_PER_ORDER: return N;
  case SONINE_CONVERGE_PER_CELL: return (P - 1) * N;
  case SONINE_CONVERGE_PER_P: return P - 1;
  case SONINE_CONVERGE_PER_COEFF: return P + 1;
  case SONINE_CONVERGE_PER_OMEGA: return nw * N;
  case SONINE_CONVERGE_PER_FREQUENCY: return nw;
  default: return 1;
  }
}

/* Whether the stage that computes a field gave it values (partial counts; the table kept
 * after the paper's stage stopped the point, options' keep_table). */
static int reached(const sonine_converge_result *r, int stage) {
  return !r->stopped || stage < r->stopped_at ||
         (stage == SONINE_CONVERGE_STAGE_TABLE && r->table_kept);
}

/* The state's numbers in the order of the state's fields (and of the paper's state). */
static double state_value(const sonine_state *s, int arg) {
  const double v[10] = {s->T_star, s->c, s->tau0, s->c0, s->gamma_star, s->gamma0_star,
                        s->closures.chi, s->closures.chi0, s->closures.R, s->closures.R0};
  return v[arg];
}

size_t sonine_converge_field_get(const sonine_converge_result *r, size_t i, double *out) {
  const size_t n = sonine_converge_field_size(r, i);
  if (!n || !out) return 0;
  for (size_t k = 0; k < n; k++) out[k] = NAN;
  const entry *e = &FIELDS[i];
  if (!reached(r, e->f.stage) || ((e->group == G_SPECTRUM || e->group == G_SBEST) &&
                                   !r->spectrum)) return n;
  const int a = e->arg;
  const sonine_table *t = r->table;
  const sonine_reference_series *rs = t->reference;
  const sonine_reference *ref = &rs->order[r->P];
  switch (e->group) {
  case G_STATE: out[0] = state_value(&r->state, a); break;
  case G_PAPER: out[0] = state_value(&r->paper_state, a); break;
  case G_CLOSED: {
    const sonine_closed_form *c = &r->closed_form;
    const double v[12] = {c->nu1, c->nu2, c->nu3, c->nu4, c->D1, c->D2, c->lambda1,
                          c->lambda2, c->eps_2, c->eps0_2, c->eps_1, c->eps0_1};
    out[0] = v[a];
    break;
  }
  case G_ORDERS: {
    const double *v[10] = {r->D_star,     r->lambda_star,     r->eps,     r->eps0,
                           r->D_star_err, r->lambda_star_err, r->eps_err, r->eps0_err,
                           r->cond,       r->check};
    if (a == 10) out[0] = (double)r->n_valid;
    else memcpy(out, v[a], r->n_valid * sizeof *out);
    break;
  }
  case G_BEST: {
    const double v[4] = {1.0 + t->eps0_minus_1, t->eps0_error, t->shift_reference,
                         t->shift_grain_model};
    out[0] = v[a];
    break;
  }
  case G_REFERENCE:
    if (a < 2) {
      memcpy(out, a == 0 ? ref->a : ref->b, n * sizeof *out);
    } else {
      const double v[11] = {ref->T_star, ref->tau0, t->reference_status == SONINE_SUCCESS,
                            rs->dT_rel, rs->dtau0, rs->a_last, rs->b_last, rs->a_ratio,
                            rs->b_ratio, rs->T_over_Tb, t->consistent};
      out[0] = v[a - 2];
    }
    break;
  case G_TABLE:
    if (a < 4) {
      const double *v[4] = {t->D_star, t->lambda_star, t->eps, t->eps0};
      memcpy(out, v[a], n * sizeof *out);
    } else if (a == 4) {
      for (size_t p = 0; p < n; p++) out[p] = (double)t->n_valid[p];
    } else {
      const double v[4] = {t->eps0_minus_1, t->eps0_error, t->eps0_change_N, t->eps0_change_P};
      out[0] = v[a - 5];
    }
    break;
  case G_SPECTRUM: {
    const sonine_spectrum_result *s = r->spectrum;
    if (a == 0) {
      memcpy(out, s->omega, n * sizeof *out);
    } else {
      const double *v[6] = {s->D_re, s->D_im, s->lambda_re, s->lambda_im, s->eps0, s->eps};
      for (size_t k = 0; k < s->nomega; k++)
        memcpy(&out[k * r->N], &v[a - 1][k * r->N], s->n_valid * sizeof *out);
    }
    break;
  }
  case G_SBEST: {
    const sonine_converge_spectrum_best *b = r->spectrum_best;
    if (a == 0) memcpy(out, r->spectrum->omega, n * sizeof *out);
    else if (a == 1) out[0] = (double)b->N;
    else memcpy(out, b->eps0 + (size_t)(a - 2) * b->nomega, n * sizeof *out);
    break;
  }
  default: break;
  }
  return n;
}
