/* Strict number parsing: strtod/strtol accept prefixes ("1.5abc") and infinities, which a
 * command line must reject so that a typo never silently becomes a parameter value. */
#include "tool_number.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static int only_blanks(const char *s) {
  while (*s && isspace((unsigned char)*s)) s++;
  return *s == '\0';
}

int tool_parse_double(const char *s, double *out) {
  if (s == NULL || only_blanks(s)) return -1;
  char *end = NULL;
  errno = 0;
  double v = strtod(s, &end);
  /* ERANGE on underflow still yields a usable (tiny or zero) value; only overflow is fatal,
   * and that shows up as a non-finite result below. */
  if (end == s || !only_blanks(end) || !isfinite(v)) return -1;
  *out = v;
  return 0;
}

int tool_parse_long(const char *s, long *out) {
  if (s == NULL || only_blanks(s)) return -1;
  char *end = NULL;
  errno = 0;
  long v = strtol(s, &end, 10);
  if (end == s || !only_blanks(end) || errno == ERANGE) return -1;
  *out = v;
  return 0;
}

int tool_decimal_places(const char *s) {
  while (*s && isspace((unsigned char)*s)) s++;
  if (*s == '+' || *s == '-') s++;
  int digits = 0, places = -1;
  for (; *s && !isspace((unsigned char)*s); s++) {
    if (isdigit((unsigned char)*s)) {
      digits++;
      if (places >= 0) places++;
    } else if (*s == '.' && places < 0) {
      places = 0;
    } else {
      return -1; /* exponent, hex, inf, nan: not a plain decimal */
    }
  }
  if (digits == 0) return -1;
  return places < 0 ? 0 : places;
}
