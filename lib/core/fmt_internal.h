/* Numbers in messages: the shortest decimal that reads back as the same double, so that a
 * message about a violated bound shows the violation (0.5000001 is not printed as 0.5). */
#ifndef SONINE_FMT_INTERNAL_H
#define SONINE_FMT_INTERNAL_H

/* Writes x into buf (at least SONINE_G_LEN bytes) with the fewest significant digits, 6 to
 * 17, that strtod reads back as x ("%g" style; "nan", "inf" as printf prints them) and
 * returns buf. */
#define SONINE_G_LEN 32
const char *sonine_internal_g(char *buf, double x);

/* A temporary buffer that lives until the end of the enclosing full expression's block:
 * SONINE_ERROR(st, "x = %s", SONINE_G(x)). */
#define SONINE_G(x) sonine_internal_g((char[SONINE_G_LEN]){0}, (x))

#endif
