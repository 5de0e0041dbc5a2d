/* state_and_transport: the steady state and the second-Sonine transport of intruders for the
 * paper's default case (d = 3, φ = 0.1, T_b* = 1, σ0 = σ, m0/m = 0.5, α = α0 = 0.5).
 *
 * Build against an installed sonine:
 *   cc state_and_transport.c $(pkg-config --cflags --libs sonine) -o state_and_transport
 * or in CMake: find_package(sonine REQUIRED) and link to sonine::sonine. */
#include <stdio.h>

#include <sonine.h>

int main(void) {
  /* Statuses are tested below, so the library's own printing is not needed. */
  sonine_set_error_handler_off();

  sonine_params p;
  sonine_params_default(&p);
  /* Change fields here, e.g. p.alpha = p.alpha0 = 0.8; p.mass_ratio = 2; */

  sonine_state s;
  sonine_closed_form cf;
  int status = sonine_state_solve(&p, &s);
  if (status == SONINE_SUCCESS) status = sonine_closed_form_eval(&p, &s, &cf);
  if (status != SONINE_SUCCESS) {
    fprintf(stderr, "sonine: %s (%s)\n", sonine_last_error(), sonine_strerror(status));
    return 1;
  }

  printf("sonine %s\n", sonine_version());
  printf("T*       = %.15g\n", s.T_star);   /* grain temperature T/(m σ² γ_St²) */
  printf("T0/T     = %.15g\n", s.tau0);     /* intruder-to-grain temperature ratio */
  printf("D*[2]    = %.15g\n", cf.D2);      /* reduced diffusion coefficient, second Sonine */
  printf("eps0[2]  = %.15g\n", cf.eps0_2);  /* Einstein ratio D/(T0 λ), second Sonine */
  return 0;
}
