/* cffi declarations: DSMC replicas over processes (sonine_dsmc.h, sonine_py_scale.h). */
int sonine_dsmc_run_replicas(sonine_dsmc *w, int k0, int k1);
int sonine_dsmc_replicas_pack(const sonine_dsmc *w, int k0, int k1, void *buf, size_t *len);
int sonine_dsmc_replicas_unpack(sonine_dsmc *w, int k0, int k1, const void *buf, size_t len);
int sonine_dsmc_reduce_replicas(sonine_dsmc *w, int stopped, sonine_dsmc_result *r);
int sonine_py_dsmc_block(const sonine_py_points *pts, size_t i, const sonine_dsmc_options *o,
                         int k0, int k1, unsigned char **bytes, size_t *len, sonine_py_error *err);
void sonine_py_scale_free(void *p);
int sonine_py_dsmc_gather(const sonine_py_points *pts, size_t i, const sonine_dsmc_options *o,
                          int nblk, const int *cuts, unsigned char **bytes, const size_t *lens,
                          int stopped, sonine_dsmc_result *r, sonine_py_error *err,
                          sonine_dsmc **keep, int *phase);
