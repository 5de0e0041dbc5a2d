/* sonine_converge.h: one parameter point, the whole way: the computation that sonine-converge
 * and sonine.converge print, in one descent
 *
 *   params → paper's state, closed forms → (N, P) table of the model (reference series,
 *   engine at every P, best estimate, shifts) → the model's state at P → orders 1…N at P
 *   (the table's column, or the Monte Carlo estimator on the same reference) → spectra at
 *   the given frequencies → result.
 *
 * FFTW's pattern: the options (sonine_converge_options_default, then field by field) make a
 * workspace (sonine_converge_alloc) that owns the table's engine plans and collision tensor,
 * the Monte Carlo plans and the spectra's plans, per dimension, built on first use and kept
 * across a sweep; sonine_converge_point executes it on one point into a caller-owned result
 * (sonine_converge_result_alloc), as often as there are points.  A workspace is used by one
 * thread at a time (use one per thread); a result holds copies, not references into the
 * workspace, so it stays valid after the next point.
 *
 * Every stage has its status and message (stage[]); a stage that fails with SONINE_ELOSS
 * (orders refused) or SONINE_ENOCONV (a reference series that does not converge) still gives
 * its values up to the last valid order, any other failure stops the point there (fatal).
 * The names of every number of a result, with its shape and meaning, are in the field table
 * (sonine_converge_field_info), which the front-ends' outputs follow. */
#ifndef SONINE_CONVERGE_H
#define SONINE_CONVERGE_H

#include "sonine_api.h"

#include <stddef.h>

#include "sonine_closed_form.h"
#include "sonine_params.h"
#include "sonine_spectrum.h"
#include "sonine_state.h"
#include "sonine_table.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Estimators of the orders: the exact Gauss rules (the table's own column) or the library's
 * Monte Carlo estimator of the collision integrals (SONINE_ENGINE_MC) with pseudo-random or
 * randomly shifted Sobol samples, each value with a standard error. */
enum {
  SONINE_CONVERGE_EXACT = 0,
  SONINE_CONVERGE_MC = 1,
  SONINE_CONVERGE_SOBOL = 2
};

/* The options of a point (sonine_converge_options_default gives the defaults below). */
typedef struct {
  size_t order;          /* N: orders 1…N, 1 ≤ N ≤ SONINE_ENGINE_N_TESTED (default 10) */
  int reference_model;   /* SONINE_REFERENCE_FULL (default) or SONINE_REFERENCE_PAPER */
  size_t ref_order;      /* P of the reference state, 2 ≤ P ≤ SONINE_REFERENCE_PMAX; 0
                            (default): SONINE_TABLE_P_DEFAULT(N) = N + 1, at most PMAX */
  int grain_model;       /* SONINE_GRAIN_MODEL_SONINE (default) or SONINE_GRAIN_MODEL_MAXWELLIAN */
  int estimator;         /* SONINE_CONVERGE_EXACT (default), _MC or _SOBOL */
  size_t samples;        /* mc/sobol: samples per replica, 2…SONINE_ENGINE_MC_SAMPLES_MAX
                            (default 1024) */
  size_t replicas;       /* mc/sobol: replicas for the standard errors,
                            2…SONINE_ENGINE_MC_REPLICAS_MAX (default 8) */
  unsigned long seed;    /* mc/sobol: base seed, 0…SONINE_ENGINE_MC_SEED_MAX (default 1) */
  int shifts;            /* 1 (default): the best estimate's shifts under the other reference
                            model and the other grain model (two more solves of the corner);
                            0: not computed (NaN) */
  int keep_table;        /* 0 (default): a point whose paper-level state or closed forms fail
                            stops there, before the table; 1: the (N, P) table, which rests on
                            the model's own reference series and not on the paper's state, is
                            computed all the same (its status in stage[SONINE_CONVERGE_STAGE_TABLE],
                            the result's table_kept), the point stopped at the paper's stage as
                            before */
  size_t nomega;         /* frequencies of the spectra (default 0: no spectra; only with the
                            exact estimator: the spectra solve the exact rules' matrix) */
  const double *omega;   /* the reduced frequencies ω* ≥ 0, finite (copied by _alloc) */
} sonine_converge_options;

/* The stages of a point, in the order they run. */
enum {
  SONINE_CONVERGE_STAGE_STATE = 0,       /* the paper's state (2.15)–(3.15) */
  SONINE_CONVERGE_STAGE_CLOSED_FORM = 1, /* the closed forms on it (4.27)–(4.31) */
  SONINE_CONVERGE_STAGE_TABLE = 2,       /* the (N, P) table (ENOCONV, ELOSS: partial) */
  SONINE_CONVERGE_STAGE_MODEL_STATE = 3, /* the model's state at P */
  SONINE_CONVERGE_STAGE_ORDERS = 4,      /* the orders 1…N at P (ELOSS: partial) */
  SONINE_CONVERGE_STAGE_SPECTRUM = 5,    /* the spectra, with nomega > 0 (ELOSS, and EDOM
                                            for refused frequencies: partial) */
  SONINE_CONVERGE_NSTAGES = 6
};

/* A stage's outcome: SONINE_SUCCESS (also for a stage not run because not asked for), the
 * partial SONINE_ELOSS / SONINE_ENOCONV (and the spectrum's SONINE_EDOM: some frequency
 * beyond sonine_spectrum_omega_max, NaN there, the others computed), or a failure that
 * stopped the point; with the
 * library's message (empty on success). */
typedef struct {
  int status;          /* SONINE_SUCCESS, a partial status or the failure */
  char message[512];   /* the library's message ("" on success) */
} sonine_converge_stage;

/* The spectra's best estimate at each frequency, with its truncation error by the rule of
 * the table's best estimate (sonine_table.h: eps0_error): the corner (N, P), N the
 * spectrum's last valid order and P the point's reference order; the error is the tail
 * change along N (the larger change over the last two orders, at P) plus the tail change
 * along P (the same over the last two reference orders P' < P whose table column reached N,
 * at N; the spectra at those P' are evaluated for this).  At ω* = 0 it is the table's
 * eps0_error (the same numbers: D*(0), λ*(0) are the static ones).  D_error, lambda_error:
 * the same rule on the complex D*(ω), λ*(ω), the changes measured as moduli.  eps: the
 * same rule on ε(ω) = T_eff(ω)/T_b, whose P tail also carries the change of T* with P (the
 * spectra at P' rest on the reference state at P'); at ω* = 0 it is the rule applied to the
 * table's ε column (the table has no ε best estimate of its own).  Entry k is frequency k;
 * NaN at a refused frequency. */
typedef struct {
  size_t nomega;       /* number of frequencies */
  size_t N;            /* the order of the corner: the spectrum's n_valid (0: none) */
  size_t P[3];         /* the reference orders of the P tail, P[0] the point's (0: unused) */
  double *eps0;        /* ε0(ω) at the corner */
  double *eps0_error;  /* its truncation error: eps0_change_N + eps0_change_P */
  double *eps0_change_N, *eps0_change_P; /* the two tail changes */
  double *eps;         /* ε(ω) = T_eff(ω)/T_b at the corner */
  double *eps_error;   /* its truncation error: eps_change_N + eps_change_P */
  double *eps_change_N, *eps_change_P;   /* the two tail changes of ε(ω) */
  double *D_re, *D_im, *D_error;             /* D*(ω) at the corner and its error */
  double *lambda_re, *lambda_im, *lambda_error; /* λ*(ω) at the corner and its error */
} sonine_converge_spectrum_best;

/* Everything either front-end prints for a point (sonine_converge_result_alloc). */
typedef struct {
  sonine_params params;      /* the point */
  size_t N, P;               /* orders 1…N, reference order P */
  int estimator;             /* the options' estimator (has standard errors unless EXACT) */
  int status;                /* SONINE_SUCCESS when every stage succeeded; else the status of
                                the stage that stopped the point or, if none did, of the
                                first partial one */
  char message[512];         /* its message */
  int stopped;               /* nonzero when a stage stopped the point (stage[stopped_at]) */
  int stopped_at;            /* that stage; SONINE_CONVERGE_NSTAGES when none did */
  int table_kept;            /* 1 when a point stopped at the paper's state or closed forms
                                has its table nevertheless (options' keep_table, the table's
                                status a success or partial): the table, its best estimate
                                and reference fields hold values; 0 otherwise */
  sonine_converge_stage stage[SONINE_CONVERGE_NSTAGES]; /* each stage's outcome */
  sonine_state paper_state;  /* (2.15)–(3.15): what the closed forms rest on */
  sonine_closed_form closed_form; /* the paper's closed forms on paper_state */
  sonine_state state;        /* the model's: the reference state at P (c = a_2, c0 = b_2) with
                                the closures of the point: what the orders rest on */
  /* The (N, P) table with its best estimate, shifts and reference series (the data only; its
   * plans are the workspace's). */
  sonine_table *table;
  /* The orders 1…N at P, order n at [n − 1]: valid up to n_valid, NaN beyond. */
  size_t n_valid;            /* orders 1…n_valid passed the engine's checks */
  double *D_star;            /* D* = m0 ν D/(T n0) (4.26) */
  double *lambda_star;       /* λ* = m0 ν λ/n0 (4.26) */
  double *eps;               /* ε = D/(T_b λ) */
  double *eps0;              /* ε0 = D/(T0 λ) */
  double *D_star_err;        /* standard error of D* (0 for the exact estimator) */
  double *lambda_star_err;   /* standard error of λ* */
  double *eps_err;           /* standard error of ε */
  double *eps0_err;          /* standard error of ε0 */
  double *cond;              /* the exact engine's condition number of K_n at P (the table's) */
  double *check;             /* the exact engine's quadrature self-check at P */
  /* The spectra at the options' frequencies on the model's state (NULL without). */
  sonine_spectrum_result *spectrum;
  /* Their best estimate with its truncation error per frequency (NULL without spectra). */
  sonine_converge_spectrum_best *spectrum_best;
} sonine_converge_result;

/* A workspace (sonine_converge_alloc). */
typedef struct sonine_converge sonine_converge;

/* The default options (see the field comments).
 * \param opt receives the defaults */
SONINE_API void sonine_converge_options_default(sonine_converge_options *opt);

/* Validate the options (NULL: the defaults) and make a workspace: NULL with the error
 * reported (SONINE_EINVAL naming the option and its valid range, SONINE_ENONFINITE or
 * SONINE_EDOM for a frequency, SONINE_ENOMEM).  The plans are built on first use.
 * \param opt the options (NULL: the defaults)
 * \return the workspace, or NULL */
SONINE_API sonine_converge *sonine_converge_alloc(const sonine_converge_options *opt);

/* Release a workspace (NULL allowed).
 * \param w the workspace (may be NULL) */
SONINE_API void sonine_converge_free(sonine_converge *w);

/* The options of a workspace (ref_order resolved, omega the workspace's copy).
 * \param w a workspace
 * \return its options (owned by w), NULL for NULL */
SONINE_API const sonine_converge_options *sonine_converge_options_of(const sonine_converge *w);

/* A result for the points of w (its N, P, frequencies); NULL with the error reported.
 * \param w the workspace
 * \return the result, or NULL */
SONINE_API sonine_converge_result *sonine_converge_result_alloc(const sonine_converge *w);

/* Release a result (NULL allowed).
 * \param r the result (may be NULL) */
SONINE_API void sonine_converge_result_free(sonine_converge_result *r);

/* Run every stage for the point p into r (a result of w).  Returns r->status: SONINE_SUCCESS,
 * a partial status (SONINE_ELOSS, SONINE_ENOCONV: the values are there up to the last valid
 * order; the spectrum's SONINE_EDOM: NaN at the refused frequencies; r->stopped = 0) or the status of the stage that stopped the point (r->stopped = 1;
 * the statuses of sonine_params_check, sonine_state_solve, sonine_table_compute, the engine
 * and the spectrum).  SONINE_EINVAL for a NULL argument or a result of another workspace.
 * Every number of a success is finite.
 * \param w the workspace
 * \param p the parameters of the point
 * \param r receives the point (sonine_converge_result_alloc of w)
 * \return r->status */
SONINE_API int sonine_converge_point(sonine_converge *w, const sonine_params *p,
                                     sonine_converge_result *r);

/* The best estimate's shifts later, without the rest of the point: what a point of a
 * workspace made with shifts = 0 leaves for them (sonine_converge_corner_of), and the shifts
 * from it (sonine_converge_shifts, on a workspace of the same options with shifts 0 or 1):
 * the same numbers as the point would have given with shifts = 1, at the cost of the two
 * solves of the corner only (the other reference model's state at P and two engine runs). */
typedef struct {
  sonine_reference reference; /* the model's reference state at P */
  size_t n_valid;             /* the corner's N: the table's valid orders at P (0: no best
                                 estimate, the shifts are NaN) */
  double eps0;                /* ε0 at the corner (N, P) */
} sonine_converge_corner;

/* The corner of r (a result of sonine_converge_point) into c; n_valid = 0 when r has no best
 * estimate (a point stopped before or in the table, or no valid order).  SONINE_EINVAL for a
 * NULL argument.
 * \param r a result of sonine_converge_point
 * \param c receives its corner
 * \return SONINE_SUCCESS, or SONINE_EINVAL */
SONINE_API int sonine_converge_corner_of(const sonine_converge_result *r,
                                         sonine_converge_corner *c);

/* The shifts of the best estimate of the point p whose corner is c (from a workspace of w's
 * order, reference order, reference model and grain model): *shift_reference, *shift_grain_model as
 * sonine_table's shift_reference, shift_grain_model (NaN where not available, as with n_valid = 0).
 * SONINE_EINVAL for a NULL argument or a corner of other orders; the statuses of
 * sonine_params_check and of the grains' collision tensor.
 * \param w the workspace (its options' shifts 0 or 1)
 * \param p the parameters of the point
 * \param c the point's corner (sonine_converge_corner_of)
 * \param shift_reference receives the shift under the other reference model
 * \param shift_grain_model receives the shift under the other grain model
 * \return SONINE_SUCCESS or the failure */
SONINE_API int sonine_converge_shifts(sonine_converge *w, const sonine_params *p,
                                      const sonine_converge_corner *c, double *shift_reference,
                                      double *shift_grain_model);

/* ---- names ---------------------------------------------------------------------------- */

/* The word of an estimator, as both front-ends spell it: "exact", "mc", "sobol".
 * \param estimator SONINE_CONVERGE_EXACT, _MC or _SOBOL
 * \return its word, or NULL for a bad value */
SONINE_API const char *sonine_converge_estimator_name(int estimator);
/* The word of a reference model.
 * \param reference_model SONINE_REFERENCE_FULL or _PAPER
 * \return its word ("full", "paper"), or NULL for a bad value */
SONINE_API const char *sonine_converge_reference_name(int reference_model);
/* The word of a grain model.
 * \param grain_model SONINE_GRAIN_MODEL_SONINE or _MAXWELLIAN
 * \return its word ("sonine", "maxwellian"), or NULL for a bad value */
SONINE_API const char *sonine_converge_grain_model_name(int grain_model);

/* The value of a word of option `option` ("estimator", "reference" or "grain_model") in *value:
 * SONINE_SUCCESS, or SONINE_EINVAL with a message listing the valid words ("grains", the
 * former name of "grain_model", is refused naming it).
 * \param option "estimator", "reference" or "grain_model"
 * \param word the word
 * \param value receives its value
 * \return SONINE_SUCCESS or SONINE_EINVAL */
SONINE_API int sonine_converge_choice(const char *option, const char *word, int *value);

/* The shapes of the numbers of a result. */
enum {
  SONINE_CONVERGE_SCALAR = 0,    /* one number */
  SONINE_CONVERGE_PER_ORDER = 1, /* N numbers: order n at [n − 1] */
  SONINE_CONVERGE_PER_CELL = 2,  /* (P − 1) N numbers: (N, P) at [(P − 2) N + N − 1] */
  SONINE_CONVERGE_PER_P = 3,     /* P − 1 numbers: P at [P − 2] */
  SONINE_CONVERGE_PER_COEFF = 4, /* P + 1 numbers: coefficient p at [p] */
  SONINE_CONVERGE_PER_OMEGA = 5, /* nomega N numbers: (ω*_k, order n) at [k N + n − 1] */
  SONINE_CONVERGE_PER_FREQUENCY = 6 /* nomega numbers: ω*_k at [k] */
};

/* One number (or array) of a result, by name: every quantity either front-end prints. */
typedef struct {
  const char *group;   /* "state", "paper_state", "closed_form", "orders", "table",
                          "eps0_best", "reference", "spectrum", "spectrum_best" */
  const char *key;     /* its key in the group ("T_star"); group.key is the JSON path */
  const char *symbol;  /* the paper's symbol ("T*") */
  const char *doc;     /* what it is */
  int shape;           /* SONINE_CONVERGE_SCALAR, _PER_ORDER, ... */
  int stage;           /* the stage that computes it */
} sonine_converge_field;

/* Entry i of the field table (NULL past the last).
 * \param i index of the field
 * \return its entry, or NULL past the last */
SONINE_API const sonine_converge_field *sonine_converge_field_info(size_t i);

/* The index of the field group.key, or -1.
 * \param group the field's group
 * \param key its key in the group
 * \return its index, or -1 */
SONINE_API int sonine_converge_field_find(const char *group, const char *key);

/* The number of values of field i in r (its shape's length for r's N, P, frequencies).
 * \param r a result
 * \param i index of the field
 * \return the number of values (0 for a bad index or r NULL) */
SONINE_API size_t sonine_converge_field_size(const sonine_converge_result *r, size_t i);

/* Copy field i of r into out[0 .. sonine_converge_field_size): NaN where a value is not
 * available (a stage that stopped, an order refused, a shift not asked for).  Returns the
 * number of values, 0 for a bad index.
 * \param r a result
 * \param i index of the field
 * \param out receives the values
 * \return the number of values, 0 for a bad index */
SONINE_API size_t sonine_converge_field_get(const sonine_converge_result *r, size_t i,
                                            double *out);

#ifdef __cplusplus
}
#endif
#endif
