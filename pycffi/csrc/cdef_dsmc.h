/* cffi declarations of the DSMC types used by the bindings (the compiler fills in the rest
 * of each struct: "..." keeps them in step with include/sonine_dsmc.h).  Not compiled. */
typedef int (*sonine_dsmc_progress_fn)(double fraction, void *ctx);

typedef struct {
  size_t grains;
  size_t intruders;
  int replicas;
  int threads;
  uint64_t seed;
  double time;
  double warmup;
  double dt;
  double field;
  int bath;
  int splitting;
  double msd_window;
  double vacf_time;
  size_t vacf_intruders;
  int sample_every;
  int blocks;
  sonine_dsmc_progress_fn progress;
  void *progress_ctx;
  double progress_every;
  ...;
} sonine_dsmc_options;

typedef struct {
  double value, err;
  long n;
} sonine_dsmc_estimate;

typedef struct {
  sonine_dsmc_estimate T_star, c, T0_over_T, c0, D_star, D_star_gk, lambda_star,
      lambda_star_2E, linearity, eps, eps0, coll_freq, coll_freq0, D_s, mu_E;
  double n, chi, chi0, gamma, gamma0, nu_b, nu, dt, E;
  long long steps, collisions, collisions0, candidates, candidates0;
  double g_max, g0_max, wall_s, measured_time;
  int interrupted;
  ...;
} sonine_dsmc_result;

#define SONINE_DSMC_BATH_EXACT ...
#define SONINE_DSMC_BATH_PAPER ...
#define SONINE_DSMC_SPLIT_STRANG ...
#define SONINE_DSMC_SPLIT_SEQUENTIAL ...

void sonine_dsmc_options_default(sonine_dsmc_options *o);

/* Called by the DSMC from its worker threads; defined in Python (sonine._dsmc). */
extern "Python" int sonine_py_dsmc_progress(double fraction, void *ctx);
