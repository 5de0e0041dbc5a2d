/* Error reporting: status names, per-thread handler and last message. */
#include <check.h>
#include <pthread.h>
#include <string.h>

#include "check_run.h"
#include "sonine.h"

static int handler_calls;
static void counting_handler(const char *reason, const char *file, int line, int status) {
  (void)reason; (void)file; (void)line; (void)status;
  handler_calls++;
}

START_TEST(test_strerror_names_every_code) {
  for (int s = SONINE_SUCCESS; s <= SONINE_ESANITY; s++)
    ck_assert_str_ne(sonine_strerror(s), "unknown error");
  ck_assert_str_eq(sonine_strerror(9999), "unknown error");
}
END_TEST

START_TEST(test_handler_and_message) {
  sonine_error_handler_t *old = sonine_set_error_handler(counting_handler);
  handler_calls = 0;
  int st = SONINE_ERROR(SONINE_EDOM, "alpha = %g is outside (0, 1]", 1.5);
  ck_assert_int_eq(st, SONINE_EDOM);
  ck_assert_int_eq(handler_calls, 1);
  ck_assert_str_eq(sonine_last_error(), "alpha = 1.5 is outside (0, 1]");
  ck_assert_int_eq(sonine_last_status(), SONINE_EDOM);
  sonine_set_error_handler_off();
  SONINE_ERROR(SONINE_EINVAL, "quiet");
  ck_assert_int_eq(handler_calls, 1); /* off: handler not called, message still kept */
  ck_assert_str_eq(sonine_last_error(), "quiet");
  sonine_clear_error();
  ck_assert_str_eq(sonine_last_error(), "");
  sonine_set_error_handler(old);
}
END_TEST

static void *other_thread(void *arg) {
  (void)arg;
  sonine_set_error_handler_off();
  SONINE_ERROR(SONINE_ESING, "from the other thread");
  return NULL;
}

START_TEST(test_errors_are_per_thread) {
  sonine_set_error_handler_off();
  SONINE_ERROR(SONINE_EDOM, "main thread");
  pthread_t t;
  pthread_create(&t, NULL, other_thread, NULL);
  pthread_join(t, NULL);
  /* the other thread's failure must not overwrite this thread's message */
  ck_assert_str_eq(sonine_last_error(), "main thread");
  ck_assert_int_eq(sonine_last_status(), SONINE_EDOM);
}
END_TEST

START_TEST(test_version_matches_header) {
  ck_assert_str_eq(sonine_version(), SONINE_VERSION_STRING);
}
END_TEST

int main(void) {
  Suite *s = suite_create("errno");
  TCase *tc = tcase_create("core");
  tcase_add_test(tc, test_strerror_names_every_code);
  tcase_add_test(tc, test_handler_and_message);
  tcase_add_test(tc, test_errors_are_per_thread);
  tcase_add_test(tc, test_version_matches_header);
  suite_add_tcase(s, tc);
  return sonine_check_run(s);
}
