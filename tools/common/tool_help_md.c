/* The option tables of the user guide (docs/cli.md) from what --help prints: the hidden option
 * --help-markdown.  The physical parameters come from the library's table with their --help
 * lines (tool_phys_help_markdown); every other section of the help that lists options
 * ("  --name METAVAR   text", continued on lines indented further) becomes one table of
 * option and meaning, so that the guide's tables and --help cannot say different things. */
#define _POSIX_C_SOURCE 200809L
#include "tool_opts.h"

#include <ctype.h>
#include <stdlib.h>
#include <string.h>

void tool_markdown_cell(FILE *out, const char *text) {
  for (const char *c = text; *c; c++) {
    /* an option named in the text ("--R0") as code, so that the site prints its dashes */
    if (c[0] == '-' && c[1] == '-' && isalpha((unsigned char)c[2]) &&
        (c == text || c[-1] == ' ' || c[-1] == '(')) {
      size_t n = 2;
      while (isalnum((unsigned char)c[n]) || c[n] == '-') n++;
      fprintf(out, "`%.*s`", (int)n, c);
      c += n - 1;
      continue;
    }
    if (*c == '\n') {
      while (c[1] == ' ') c++;
      fputc(' ', out);
    } else {
      if (strchr("|*`$\\", *c)) fputc('\\', out);
      fputc(*c, out);
    }
  }
}

/* A metavariable of the help ("N", "LIST"): capitals only. */
static int is_metavar(const char *s, size_t n) {
  if (n == 0) return 0;
  for (size_t i = 0; i < n; i++)
    if (!isupper((unsigned char)s[i])) return 0;
  return 1;
}

/* One option of the help: its "--name [METAVAR]" and its text, lines joined by a space. */
typedef struct {
  char opt[64];
  char *text;
  size_t len, cap;
} md_option;

static int append(md_option *o, const char *s, size_t n) {
  if (o->len + n + 2 > o->cap) {
    size_t nc = o->cap ? 2 * o->cap : 256;
    while (nc < o->len + n + 2) nc *= 2;
    char *p = realloc(o->text, nc);
    if (!p) return -1;
    o->text = p, o->cap = nc;
  }
  if (o->len) o->text[o->len++] = ' ';
  memcpy(o->text + o->len, s, n);
  o->text[o->len += n] = '\0';
  return 0;
}

static void flush_option(FILE *out, md_option *o) {
  if (!o->opt[0]) return;
  fprintf(out, "| `%s` | ", o->opt);
  tool_markdown_cell(out, o->text ? o->text : "");
  fputs(" |\n", out);
  o->opt[0] = '\0';
  o->len = 0;
  if (o->text) o->text[0] = '\0';
}

/* The title of a section header ("Model (the full model ...):" -> "Model"). */
static void print_title(FILE *out, const char *header) {
  size_t n = strcspn(header, "(:");
  while (n && header[n - 1] == ' ') n--;
  fprintf(out, "\n### %.*s\n\n| option | meaning |\n|---|---|\n", (int)n, header);
}

int tool_help_markdown(FILE *out, void (*usage)(FILE *), int phys) {
  char *help = NULL;
  size_t size = 0;
  FILE *mem = open_memstream(&help, &size);
  if (!mem) return -1;
  usage(mem);
  if (fclose(mem) != 0 || !help) {
    free(help);
    return -1;
  }
  if (phys) {
    fputs("### Physical parameters\n\n", out);
    tool_phys_help_markdown(out);
  }
  md_option o = {{0}, NULL, 0, 0};
  /* header: the paragraph of unindented lines being read; title: the header of the section
   * being read, printed (with the table's head) at its first option and then cleared */
  char header[512] = "", title[512] = "";
  int active = 0, status = 0;
  for (char *line = help, *next; line && *line; line = next) {
    next = strchr(line, '\n');
    const size_t n = next ? (size_t)(next - line) : strlen(line);
    if (next) next++;
    size_t indent = 0;
    while (indent < n && line[indent] == ' ') indent++;
    if (n == 0) { /* a blank line ends a paragraph, not a section */
      flush_option(out, &o);
      header[0] = '\0';
      continue;
    }
    if (indent == 0) { /* a line of a paragraph, which is a section's header if it ends in ':' */
      flush_option(out, &o);
      const size_t used = strlen(header);
      if (used + n + 2 < sizeof header)
        snprintf(header + used, sizeof header - used, "%s%.*s", used ? " " : "", (int)n, line);
      active = line[n - 1] == ':' && !(phys && strncmp(header, "Physical parameters", 19) == 0);
      snprintf(title, sizeof title, "%s", active ? header : "");
      continue;
    }
    if (!active) continue;
    if (indent == 2 && n > 3 && line[2] == '-' && line[3] == '-') { /* an option */
      flush_option(out, &o);
      if (title[0]) {
        print_title(out, title);
        title[0] = '\0';
      }
      const char *p = line + 2, *end = line + n;
      const char *name_end = p;
      while (name_end < end && *name_end != ' ') name_end++;
      const char *q = name_end;
      while (q < end && *q == ' ') q++;
      const char *meta_end = q;
      while (meta_end < end && *meta_end != ' ') meta_end++;
      const char *text = q;
      if (is_metavar(q, (size_t)(meta_end - q))) {
        snprintf(o.opt, sizeof o.opt, "%.*s %.*s", (int)(name_end - p), p, (int)(meta_end - q), q);
        text = meta_end;
      } else {
        snprintf(o.opt, sizeof o.opt, "%.*s", (int)(name_end - p), p);
      }
      while (text < end && *text == ' ') text++;
      if (append(&o, text, (size_t)(end - text)) != 0) status = -1;
    } else if (o.opt[0] && indent > 2) { /* the option's text continued */
      if (append(&o, line + indent, n - indent) != 0) status = -1;
    } else { /* a note of the section (not an option): the table ends */
      flush_option(out, &o);
    }
  }
  flush_option(out, &o);
  free(o.text);
  free(help);
  return status;
}
