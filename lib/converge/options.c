/* The options of the one-point pipeline: defaults, validation, and the words of the choices
 * that both front-ends print and parse. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "converge/converge_internal.h"
#include "sonine_errno.h"

void sonine_converge_options_default(sonine_converge_options *opt) {
  if (!opt) return;
  memset(opt, 0, sizeof *opt);
  opt->order = 10; /* D*, λ* of the default case converged to ~1e-10 there (docs/cli.md) */
  opt->reference_model = SONINE_REFERENCE_FULL;
  opt->ref_order = 0; /* SONINE_TABLE_P_DEFAULT(order) */
  opt->grain_model = SONINE_GRAIN_MODEL_SONINE;
  opt->estimator = SONINE_CONVERGE_EXACT;
  opt->samples = 1024;
  opt->replicas = 8;
  opt->seed = 1;
  opt->shifts = 1;
  opt->keep_table = 0;
  opt->nomega = 0;
  opt->omega = NULL;
}

/* The words of the choices, in the order their values count from 0. */
static const char *const ESTIMATORS[] = {"exact", "mc", "sobol"};
static const char *const REFERENCES[] = {"paper", "full"};  /* SONINE_REFERENCE_PAPER = 0 */
static const char *const GRAIN_MODELS[] = {"maxwellian", "sonine"}; /* SONINE_GRAIN_MODEL_MAXWELLIAN = 0 */

static const char *word_of(const char *const *words, int n, int v) {
  return v >= 0 && v < n ? words[v] : NULL;
}

const char *sonine_converge_estimator_name(int estimator) {
  return word_of(ESTIMATORS, 3, estimator);
}

const char *sonine_converge_reference_name(int reference_model) {
  return word_of(REFERENCES, 2, reference_model);
}

const char *sonine_converge_grain_model_name(int grain_model) { return word_of(GRAIN_MODELS, 2, grain_model); }

int sonine_converge_choice(const char *option, const char *word, int *value) {
  const struct { const char *option; const char *const *words; int n; } CHOICES[] = {
    {"estimator", ESTIMATORS, 3}, {"reference", REFERENCES, 2}, {"grain_model", GRAIN_MODELS, 2}};
  if (!option || !word || !value)
    return SONINE_ERROR(SONINE_EINVAL, "sonine_converge_choice: NULL argument");
  if (strcmp(option, "grains") == 0) /* the former name; grains are a count elsewhere */
    return SONINE_ERROR(SONINE_EINVAL, "sonine_converge_choice: option \"grains\" is now "
                        "\"grain_model\" (the grains' model in the collision integrals)");
  for (size_t c = 0; c < sizeof CHOICES / sizeof CHOICES[0]; c++) {
    if (strcmp(option, CHOICES[c].option)) continue;
    for (int k = 0; k < CHOICES[c].n; k++)
      if (!strcmp(word, CHOICES[c].words[k])) {
        *value = k;
        return SONINE_SUCCESS;
      }
    char valid[128] = "";
    for (int k = 0; k < CHOICES[c].n; k++)
      snprintf(valid + strlen(valid), sizeof valid - strlen(valid), "%s'%s'", k ? ", " : "",
               CHOICES[c].words[k]);
    return SONINE_ERROR(SONINE_EINVAL, "%s = '%s' is not valid (valid: %s)", option, word, valid);
  }
  return SONINE_ERROR(SONINE_EINVAL, "'%s' is not an option with choices (estimator, "
                      "reference, grains)", option);
}

/* Validate o into *out (ref_order resolved); SONINE_SUCCESS or the status with a message
 * naming the option and its valid range. */
int sonine_converge_options_check(const sonine_converge_options *o, sonine_converge_options *out) {
  if (o->order < 1 || o->order > SONINE_ENGINE_N_TESTED)
    return SONINE_ERROR(SONINE_EINVAL, "order = %zu is outside its valid range [1, %d]", o->order,
                        SONINE_ENGINE_N_TESTED);
  const size_t P = o->ref_order ? o->ref_order : SONINE_TABLE_P_DEFAULT(o->order);
  if (P < 2 || P > SONINE_REFERENCE_PMAX)
    return SONINE_ERROR(SONINE_EINVAL, "ref_order = %zu is outside its valid range [2, %d]",
                        o->ref_order, SONINE_REFERENCE_PMAX);
  if (!sonine_converge_reference_name(o->reference_model))
    return SONINE_ERROR(SONINE_EINVAL, "reference_model = %d is neither SONINE_REFERENCE_PAPER "
                        "nor SONINE_REFERENCE_FULL", o->reference_model);
  if (!sonine_converge_grain_model_name(o->grain_model))
    return SONINE_ERROR(SONINE_EINVAL, "grain_model = %d is neither SONINE_GRAIN_MODEL_MAXWELLIAN nor "
                        "SONINE_GRAIN_MODEL_SONINE", o->grain_model);
  if (!sonine_converge_estimator_name(o->estimator))
    return SONINE_ERROR(SONINE_EINVAL, "estimator = %d is not SONINE_CONVERGE_EXACT, _MC or "
                        "_SOBOL", o->estimator);
  if (o->estimator != SONINE_CONVERGE_EXACT) {
    if (o->samples < 2 || o->samples > SONINE_ENGINE_MC_SAMPLES_MAX)
      return SONINE_ERROR(SONINE_EINVAL, "samples = %zu is outside its valid range [2, %d]",
                          o->samples, SONINE_ENGINE_MC_SAMPLES_MAX);
    if (o->replicas < 2 || o->replicas > SONINE_ENGINE_MC_REPLICAS_MAX)
      return SONINE_ERROR(SONINE_EINVAL, "replicas = %zu is outside its valid range [2, %d]",
                          o->replicas, SONINE_ENGINE_MC_REPLICAS_MAX);
    if (o->seed > SONINE_ENGINE_MC_SEED_MAX)
      return SONINE_ERROR(SONINE_EINVAL, "seed = %lu is outside its valid range [0, %lu]",
                          o->seed, SONINE_ENGINE_MC_SEED_MAX);
  }
  if (o->nomega && !o->omega)
    return SONINE_ERROR(SONINE_EINVAL, "omega is NULL with nomega = %zu", o->nomega);
  /* the spectra solve the exact rules' matrix (sonine_spectrum.h): with a sampled estimator
   * the orders and the spectra would rest on different integrals */
  if (o->nomega && o->estimator != SONINE_CONVERGE_EXACT)
    return SONINE_ERROR(SONINE_EINVAL, "omega: the spectra use the exact rules only, and "
                        "estimator = %s samples the orders' collision integrals: give the "
                        "frequencies with the exact estimator", sonine_converge_estimator_name(
                            o->estimator));
  for (size_t k = 0; k < o->nomega; k++)
    if (!isfinite(o->omega[k]) || o->omega[k] < 0.0)
      return SONINE_ERROR(isfinite(o->omega[k]) ? SONINE_EDOM : SONINE_ENONFINITE,
                          "omega[%zu] = %g is outside its valid range [0, inf) (reduced "
                          "frequency ω* = ω/ν)", k, o->omega[k]);
  *out = *o;
  out->ref_order = P;
  out->shifts = o->shifts != 0;
  out->keep_table = o->keep_table != 0;
  return SONINE_SUCCESS;
}
