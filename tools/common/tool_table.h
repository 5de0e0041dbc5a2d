/* tool_table.h: a small record writer shared by the tools: rows of named fields written as an
 * aligned text table, CSV or JSON.
 *
 * Columns have a key "group.name" (one level of nesting; a key without a dot is top-level) and
 * an optional text label.  JSON writes a list with one object per row, nesting groups
 * ({"group": {"name": ...}}) and holding only the fields set in that row; numbers use %.17g
 * (round-trip exact) and a non-finite number becomes null.  CSV writes a header of keys
 * (the dotted names, as pandas.json_normalize would flatten the JSON) and one line per row,
 * empty where a field is not set.  Text writes "# " note lines, then a header of labels and
 * aligned rows with numbers in %.6g and "-" where a field is not set; columns without a label
 * or without any value are left out.  The table buffers all rows: write it at the end. */
#ifndef SONINE_TOOL_TABLE_H
#define SONINE_TOOL_TABLE_H

#include <stdio.h>

typedef enum { TOOL_FORMAT_TEXT, TOOL_FORMAT_CSV, TOOL_FORMAT_JSON } tool_format;

/* Parse "text", "csv" or "json"; 0 on success, -1 otherwise. */
int tool_format_parse(const char *s, tool_format *fmt);

typedef struct tool_table tool_table;

/* New empty table (NULL when out of memory). */
tool_table *tool_table_alloc(tool_format fmt);

/* Release the table and everything it holds (NULL is allowed). */
void tool_table_free(tool_table *t);

/* Declare a column (fixes the column order); label NULL keeps it out of the text table.
 * Declaring an existing key again updates its label.  0 on success, -1 out of memory. */
int tool_table_column(tool_table *t, const char *key, const char *label);

/* Declare a column shown only in the text table (CSV and JSON leave it out). */
int tool_table_text_column(tool_table *t, const char *key, const char *label);

/* Start a new row; the set functions fill the current row.  0 on success, -1 out of memory. */
int tool_table_row(tool_table *t);

/* Set a field of the current row; an undeclared key is declared without a label. */
int tool_table_set_num(tool_table *t, const char *key, double value);
int tool_table_set_int(tool_table *t, const char *key, long value);
int tool_table_set_str(tool_table *t, const char *key, const char *value);

/* Set a field of the current row to a JSON value written verbatim (a list or an object built
 * by the caller); the column becomes JSON-only: CSV and text leave it out. */
int tool_table_set_raw(tool_table *t, const char *key, const char *json);

/* Significant digits of the column's numbers in the text table (default 6; CSV and JSON always
 * use %.17g).  Declares the column without a label if it does not exist. */
int tool_table_digits(tool_table *t, const char *key, int digits);

/* Add a note line printed above a text table (ignored by CSV and JSON). */
int tool_table_note(tool_table *t, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* Number of rows so far. */
size_t tool_table_rows(const tool_table *t);

/* Write the whole table in its format; 0 on success, -1 on an output error. */
int tool_table_write(const tool_table *t, FILE *out);

/* Rows from..rows-1 as bytes: for each row its set fields in column order, by key, type and
 * value (numbers by their bits).  *bytes is malloc'd (free it).  0, or -1 out of memory. */
int tool_table_pack_rows(const tool_table *t, size_t from, void **bytes, size_t *len);

/* Append the rows packed by tool_table_pack_rows, e.g. in another process, as if their fields
 * had been set here in column order (a key not declared here is declared without a label).
 * 0, or -1 out of memory or malformed bytes. */
int tool_table_unpack_rows(tool_table *t, const void *bytes, size_t len);

#endif
