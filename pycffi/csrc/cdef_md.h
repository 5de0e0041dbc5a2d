/* cffi declarations used by sonine.md (the molecular-dynamics front-end): the library's
 * reduction n(φ) of (2.6) and ν(T) of (2.17), so that the mapping of the model onto LAMMPS
 * units has a single home.  Not compiled. */
double sonine_dsmc_density(int d, double phi);
double sonine_dsmc_nu(int d, double n, double chi, double T);
