/* sonine_py.h: vectorised entry points of the Python extension.  One call evaluates a whole
 * batch of parameter points in C, so that the Python overhead is paid once per batch and the
 * loop runs without the GIL.  This header is also the cffi cdef: keep it plain C declarations
 * (no preprocessor lines other than the guard, which the build script strips). */
#ifndef SONINE_PY_H
#define SONINE_PY_H

#include <stddef.h>

#include "sonine_converge.h"
#include "sonine_dsmc.h"

/* One input field: values[i * stride] for point i (stride 0 broadcasts one value); a NULL
 * values pointer means "library default" (closures) or "not overridden" (overrides). */
typedef struct {
  const double *values;
  size_t stride;
} sonine_py_field;

/* The parameters of a batch: field k of f is parameter k of the library's table
 * (sonine_params_info: d, phi, Tb_star, alpha, alpha0, ..., c, system, field_protocol), d
 * and the choices as doubles holding integers; a NULL values pointer leaves that parameter at its default (alpha0 then follows
 * alpha, a closure its rule, an override unset). */
typedef struct {
  size_t n;               /* number of points */
  sonine_py_field f[18];  /* SONINE_PARAMS_COUNT fields, in the order of the table */
  void *closure_ctx[4];   /* chi, chi0, R, R0 as Python callables (cffi handles), or NULL */
} sonine_py_points;

/* Outputs of sonine_py_eval: each pointer may be NULL to skip that part.  Column layout:
 * quantity k of point i at [k * n + i]. */
enum { SONINE_PY_NSTATE = 10, SONINE_PY_NCLOSED = 12, SONINE_PY_NRATIO = 2 };

typedef struct {
  double *state;   /* T_star c T0_over_T c0 gamma_star gamma0_star chi chi0 R R0 (the paper's) */
  double *closed;  /* nu1 nu2 nu3 nu4 D1 D2 lambda1 lambda2 eps_2 eps0_2 eps_1 eps0_1 */
  double *ratio;   /* D(α)/D(1), λ(α)/λ(1) of the closed forms at Sonine order .ratio_order */
  size_t ratio_order;
  int *status;     /* per point status (may be NULL) */
} sonine_py_out;

/* First failure of a batch, and optionally the message of every failed point. */
typedef struct {
  int status;      /* its status code, 0 if none failed */
  size_t index;    /* its point */
  char message[512];
  size_t nfailed;  /* number of failed points */
  char *messages;  /* NULL, or the caller's n * message_size bytes: point i's message at
                      messages + i * message_size where it failed (kept by sonine_py_enter) */
  size_t message_size;
} sonine_py_error;

/* Evaluate every point; stop at the first failure when stop_on_error != 0, else fill the
 * failed points' outputs with NaN and go on (their status says why).  Returns the number of
 * failed points.  Silences the calling thread's error handler for the duration. */
size_t sonine_py_eval(const sonine_py_points *pts, sonine_py_out *out, int stop_on_error,
                      sonine_py_error *err);

/* Every parameter of every point of pts as the entry points read them (sonine_params_get
 * of the point's sonine_params: alpha0 follows alpha where not given, NaN where a parameter
 * has no value): out[k * n + i] for k < SONINE_PARAMS_COUNT. */
void sonine_py_point_values(const sonine_py_points *pts, double *out);

/* sonine_params_check of one point whose parameters are values[k] for k <
 * SONINE_PARAMS_COUNT (NaN: not given), with the closures evaluated; the status, the
 * message in *err. */
int sonine_py_params_check(const double *values, sonine_py_error *err);

/* Highest Sonine order of the orders (the engine's tested range). */
size_t sonine_py_max_order(void);

/* The one-point pipeline (sonine_converge.h) over a batch: a workspace with its result, made
 * once per options and reused across calls (the plans and tensors of a sweep); NULL with the
 * message in *err on bad options or no memory. */
typedef struct sonine_py_converge_ws sonine_py_converge_ws;
sonine_py_converge_ws *sonine_py_converge_alloc(const sonine_converge_options *o,
                                                sonine_py_error *err);
void sonine_py_converge_free(sonine_py_converge_ws *ws);

/* The number of values of field `field` (sonine_converge_field_info) in ws's results. */
size_t sonine_py_converge_field_size(const sonine_py_converge_ws *ws, size_t field);

/* sonine_converge_point at every point, the fields fields[0 .. nfields) of each result written
 * one after the other (each its size) into values: point i at values[i * stride], stride the
 * sum of the sizes.  A point whose status is not SONINE_SUCCESS (SONINE_ENOCONV and
 * SONINE_ELOSS included) is a failure: with stop_on_error the batch stops there, otherwise
 * its values are NaN and status[i] (may be NULL) says why.  Returns the number of failed
 * points; the first failure in *err. */
size_t sonine_py_converge(const sonine_py_points *pts, sonine_py_converge_ws *ws,
                          const int *fields, size_t nfields, double *values, int *status,
                          void *corners, int stop_on_error, sonine_py_error *err);

/* corners (NULL: not kept) of sonine_py_converge: sonine_py_corner_size() bytes per point
 * (its sonine_converge_corner: what the point leaves for its shifts), point i at
 * i * sonine_py_corner_size(); a point not reached is left as it was (all zero bytes: no best
 * estimate).  sonine_py_converge_shifts: sonine_converge_shifts of every point from its
 * corner into shifts[2i] (shift_reference), shifts[2i + 1] (shift_grain_model), on a workspace of
 * the options that made the corners; status and the return as sonine_py_converge. */
size_t sonine_py_corner_size(void);
size_t sonine_py_converge_shifts(const sonine_py_points *pts, sonine_py_converge_ws *ws,
                                 const void *corners, double *shifts, int *status,
                                 int stop_on_error, sonine_py_error *err);

/* D(α)/D(1), λ(α)/λ(1) at every point by sonine_table_elastic_ratio (orders and the model's
 * options as sonine_converge_options names them); ratio as in sonine_py_out. */
typedef struct {
  size_t order, ref_order;
  int reference_model, grain_model;
  double *ratio;
  int *status;
} sonine_py_ratio_out;

size_t sonine_py_ratio(const sonine_py_points *pts, sonine_py_ratio_out *out, int stop_on_error,
                       sonine_py_error *err);

/* One DSMC run at point i of pts with options o (caller's progress callback included);
 * returns the status, the message of a failure in *err.  SONINE_EINTR: stopped by the
 * callback, r holds what was measured so far.  keep (may be NULL): receives the workspace
 * (for the series and histograms; the caller frees it) when the run succeeded or was
 * stopped.  phase (may be NULL): 0 when the failure came before the run (bad input), 1 from
 * the run itself (a numerical failure). */
int sonine_py_dsmc_run(const sonine_py_points *pts, size_t i, const sonine_dsmc_options *o,
                       sonine_dsmc_result *r, sonine_py_error *err, sonine_dsmc **keep,
                       int *phase);

#endif
