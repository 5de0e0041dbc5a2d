/* cffi declarations: DSMC replicas over processes, the library's part (sonine_dsmc.h); the
 * batch entry points are read from sonine_py_scale.h.  Not compiled. */
int sonine_dsmc_run_replicas(sonine_dsmc *w, int k0, int k1);
int sonine_dsmc_replicas_pack(const sonine_dsmc *w, int k0, int k1, void *buf, size_t *len);
int sonine_dsmc_replicas_unpack(sonine_dsmc *w, int k0, int k1, const void *buf, size_t len);
int sonine_dsmc_reduce_replicas(sonine_dsmc *w, int stopped, sonine_dsmc_result *r);
