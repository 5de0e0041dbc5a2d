/* cffi declarations of the one-point pipeline (include/sonine_converge.h): its options, the
 * words of its choices and the names of the numbers of a result, read by sonine._base and
 * sonine._core.  Not compiled. */
#define SONINE_CONVERGE_EXACT ...
#define SONINE_CONVERGE_MC ...
#define SONINE_CONVERGE_SOBOL ...
#define SONINE_CONVERGE_SCALAR ...
#define SONINE_CONVERGE_PER_ORDER ...
#define SONINE_CONVERGE_PER_CELL ...
#define SONINE_CONVERGE_PER_P ...
#define SONINE_CONVERGE_PER_COEFF ...
#define SONINE_CONVERGE_PER_OMEGA ...
#define SONINE_CONVERGE_PER_FREQUENCY ...
typedef struct {
  size_t order;
  int reference_model;
  size_t ref_order;
  int grain_model;
  int estimator;
  size_t samples;
  size_t replicas;
  unsigned long seed;
  int shifts;
  size_t nomega;
  const double *omega;
  ...;
} sonine_converge_options;
typedef struct {
  const char *group;
  const char *key;
  const char *symbol;
  const char *doc;
  int shape;
  int stage;
} sonine_converge_field;
void sonine_converge_options_default(sonine_converge_options *opt);
const char *sonine_converge_estimator_name(int estimator);
const char *sonine_converge_reference_name(int reference_model);
const char *sonine_converge_grain_model_name(int grain_model);
const sonine_converge_field *sonine_converge_field_info(size_t i);
