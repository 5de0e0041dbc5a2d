/* tool_number.h: strict parsing of numbers given on a command line. */
#ifndef SONINE_TOOL_NUMBER_H
#define SONINE_TOOL_NUMBER_H

/* Parse a finite double from all of s (surrounding blanks allowed); 0 on success, -1 if s is
 * empty, has trailing garbage, overflows or is NaN/infinite. */
int tool_parse_double(const char *s, double *out);

/* Parse a decimal integer from all of s; 0 on success, -1 otherwise (also on overflow). */
int tool_parse_long(const char *s, long *out);

/* Digits after the decimal point of a plain decimal literal ("0.05" -> 2, "3" -> 0), or -1
 * when s is written with an exponent or is not a plain decimal. */
int tool_decimal_places(const char *s);

#endif
