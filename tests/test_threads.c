/* Thread safety: the state and the closed forms for 200 parameter points solved in two
 * threads at once give bit-identical results to a serial run, and failures in one thread do
 * not show up in the other's sonine_last_error(). */
#include <check.h>
#include <math.h>
#include <pthread.h>
#include <string.h>

#include "sonine.h"

#define NPOINTS 200
#define PASSES 20

typedef struct {
  double v[12];
  int status;
} result;

static void point(int i, sonine_params *p) {
  sonine_params_default(p);
  p->d = 2 + i % 2;
  if (p->d == 2) {
    p->R.kind = p->R0.kind = SONINE_CLOSURE_VALUE;
    p->R.value = 1.5 + 0.01 * i;
    p->R0.value = 1.8;
  }
  p->alpha = 0.1 + 0.9 * ((i * 37) % 101) / 100.0;
  p->alpha0 = 0.1 + 0.9 * ((i * 53) % 97) / 96.0;
  p->mass_ratio = pow(10.0, -1.0 + 2.0 * ((i * 17) % 89) / 88.0);
  p->size_ratio = 0.5 + ((i * 11) % 7) * 0.25;
  p->phi = 0.02 + 0.3 * ((i * 7) % 13) / 12.0;
  p->Tb_star = 0.5 + 0.1 * (i % 9);
}

static void solve_point(int i, result *r) {
  sonine_params p;
  point(i, &p);
  sonine_state s;
  sonine_closed_form cf;
  memset(r, 0, sizeof *r);
  r->status = sonine_state_solve(&p, &s);
  if (!r->status) r->status = sonine_closed_form_eval(&p, &s, &cf);
  if (r->status) return;
  const double v[12] = {s.T_star, s.c, s.tau0, s.c0, s.gamma0_star, cf.nu1,
                        cf.nu3,   cf.nu4, cf.D2, cf.lambda2, cf.eps_2, cf.eps0_2};
  memcpy(r->v, v, sizeof v);
}

typedef struct {
  int first, stride, with_errors;
  result *out;
  int foreign_error; /* set if this thread saw a message it did not cause */
  int own_errors;
} job;

static void *worker(void *arg) {
  job *j = arg;
  sonine_set_error_handler_off();
  sonine_clear_error();
  /* several passes so that the two threads really overlap in time */
  for (int pass = 0; pass < PASSES; pass++)
  for (int i = j->first; i < NPOINTS; i += j->stride) {
    solve_point(i, &j->out[i]);
    if (j->with_errors) {
      /* a failure of this thread's own making, interleaved with the good solves */
      sonine_params bad;
      sonine_params_default(&bad);
      bad.alpha0 = 1.5;
      sonine_state s;
      if (sonine_state_solve(&bad, &s) == SONINE_EDOM &&
          strstr(sonine_last_error(), "alpha0 = 1.5") != NULL)
        j->own_errors++;
    } else if (sonine_last_error()[0] != '\0' || sonine_last_status() != 0) {
      j->foreign_error = 1;
    }
  }
  return NULL;
}

START_TEST(test_parallel_equals_serial) {
  static result serial[NPOINTS], parallel[NPOINTS];
  sonine_set_error_handler_off();
  for (int i = 0; i < NPOINTS; i++) {
    solve_point(i, &serial[i]);
    ck_assert_msg(serial[i].status == 0, "point %d failed: %s", i, sonine_last_error());
  }
  sonine_clear_error();
  job a = {0, 2, 1, parallel, 0, 0}, b = {1, 2, 0, parallel, 0, 0};
  pthread_t ta, tb;
  ck_assert_int_eq(pthread_create(&ta, NULL, worker, &a), 0);
  ck_assert_int_eq(pthread_create(&tb, NULL, worker, &b), 0);
  pthread_join(ta, NULL);
  pthread_join(tb, NULL);
  for (int i = 0; i < NPOINTS; i++) {
    ck_assert_int_eq(parallel[i].status, 0);
    for (int k = 0; k < 12; k++)
      ck_assert_msg(serial[i].v[k] == parallel[i].v[k], "point %d value %d: %.17g vs %.17g", i,
                    k, serial[i].v[k], parallel[i].v[k]);
  }
  ck_assert_int_eq(a.own_errors, PASSES * NPOINTS / 2);
  ck_assert_int_eq(b.foreign_error, 0);
  ck_assert_str_eq(sonine_last_error(), ""); /* nor in the main thread */
}
END_TEST

int main(void) {
  Suite *s = suite_create("threads");
  TCase *tc = tcase_create("core");
  tcase_set_timeout(tc, 60);
  tcase_add_test(tc, test_parallel_equals_serial);
  suite_add_tcase(s, tc);
  SRunner *sr = srunner_create(s);
  srunner_run_all(sr, CK_NORMAL);
  int failed = srunner_ntests_failed(sr);
  srunner_free(sr);
  return failed ? 1 : 0;
}
