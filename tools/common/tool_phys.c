/* Physical options.  The library's parameter table (sonine_params_info) names each option,
 * its field of sonine_params, its default, its valid range and the words a library message
 * uses for it; this file adds only what is the command line's own: the metavariable and the
 * help line (the default printed in it comes from the table). */
#include "tool_phys.h"

static void cli_names(char *msg, size_t len);
#include "tool_number.h"

#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
  const char *metavar;   /* help: argument */
  const char *help;      /* help: meaning and valid range, up to the default */
  const char *help_tail; /* after the default printed from the table (NULL: no default) */
} phys_spec;

static const phys_spec SPEC[TOOL_PHYS_COUNT] = {
  [TOOL_PHYS_D] = {"D", "dimension, 2 or 3 (default ", "; d = 2 has no default drag law: give --R, and --R0 unless σ0 = σ)"},
  [TOOL_PHYS_PHI] = {"X", "solid fraction of the grains, (0, 0.5] in d = 3, (0, 0.6] in d = 2 (default ", ")"},
  [TOOL_PHYS_TB_STAR] = {"X", "reduced bath temperature T_b* = T_b/(m σ² γ_St²) > 0 (default ", ")"},
  [TOOL_PHYS_ALPHA] = {"X", "grain-grain restitution α, (0, 1] (default ", ")"},
  [TOOL_PHYS_ALPHA0] = {"X", "intruder-grain restitution α0, (0, 1] (default: equal to α, point by point)", NULL},
  [TOOL_PHYS_MASS_RATIO] = {"X", "m0/m > 0 (default ", ")"},
  [TOOL_PHYS_SIZE_RATIO] = {"X", "σ0/σ > 0 (default ", ")"},
  [TOOL_PHYS_CHI] = {"X", "χ > 0: a plain value instead of the closure (2.18.1); χ0 follows it unless --chi0 is given", NULL},
  [TOOL_PHYS_CHI0] = {"X", "χ0 > 0: a plain value instead of the closure (3.16)", NULL},
  [TOOL_PHYS_R] = {"X", "R > 0: a plain value instead of the drag law (2.19.1); R0 follows it unless --R0 is given", NULL},
  [TOOL_PHYS_R0] = {"X", "R0 > 0: a plain value instead of the drag law (3.17)-(3.18)", NULL},
  [TOOL_PHYS_GAMMA_STAR] = {"X", "override γ* = γ/ν >= 0 (0: no bath on the grains)", NULL},
  [TOOL_PHYS_GAMMA0_STAR] = {"X", "override γ0* = γ0/ν >= 0 (0: no bath on the intruders)", NULL},
  [TOOL_PHYS_TAU0] = {"X", "override τ0 = T0/T > 0 instead of solving (3.15)", NULL},
  [TOOL_PHYS_C0] = {"X", "override the intruders' cumulant c0 instead of (3.14)", NULL},
  [TOOL_PHYS_C] = {"X", "override the grains' cumulant c instead of solving (2.15)", NULL},
  [TOOL_PHYS_SYSTEM] = {"S", "suspension (the paper's bath) or cooling (the freely cooling gas, in the\n"
                        "                     scaled units of its cooling state, docs/cooling.md) (default ", ")"},
  [TOOL_PHYS_FIELD_PROTOCOL] = {"F", "constant or scaled (E ∝ T(t)): the field on the intruders in time;\n"
                                "                     they differ in the cooling system only (default ", ")"},
};

/* The library's entry of option i (the tool's options are the table's, in its order). */
static const sonine_param_info *info(int i) { return sonine_params_info((size_t)i); }

void tool_phys_init(tool_phys *ph) { memset(ph, 0, sizeof *ph); }

void tool_phys_free(tool_phys *ph) {
  for (int i = 0; i < TOOL_PHYS_COUNT; i++) tool_sweep_free(&ph->sweep[i]);
  ph->npoints = 0;
}

const char *tool_phys_name(int i) { return info(i)->option; }

/* The default of option i as the help prints it (the table's: a number or a choice's word),
 * "" when it has none. */
static void default_text(int i, char *buf, size_t len) {
  if (isnan(info(i)->value)) snprintf(buf, len, "%s", "");
  else if (info(i)->kind == SONINE_PARAM_CHOICE)
    snprintf(buf, len, "%s", info(i)->choices[(int)info(i)->value]);
  else snprintf(buf, len, "%g", info(i)->value);
}

/* The help text of option i after its "--name METAVAR" column, with the table's default. */
static void help_text(int i, char *buf, size_t len) {
  char def[64];
  default_text(i, def, sizeof def);
  if (SPEC[i].help_tail) snprintf(buf, len, "%s%s%s", SPEC[i].help, def, SPEC[i].help_tail);
  else snprintf(buf, len, "%s", SPEC[i].help);
}

void tool_phys_help(FILE *out) {
  fputs("Physical parameters (each takes a value or a sweep list, see below):\n", out);
  for (int i = 0; i < TOOL_PHYS_COUNT; i++) {
    char opt[32], text[512];
    snprintf(opt, sizeof opt, "--%s %s", info(i)->option, SPEC[i].metavar);
    help_text(i, text, sizeof text);
    fprintf(out, "  %-18s %s\n", opt, text);
  }
  fputs("\nSweeps: any option above accepts a comma list (0.3,0.5,0.7), a range start:stop:step\n"
        "  (0.1:1:0.05 runs from 0.1 to 1 inclusive; step > 0; values are start + i*step rounded\n"
        "  to the decimals written) or a mixture (0.1:0.5:0.1,0.8); --system and --field-protocol\n"
        "  a comma list of their words (suspension,cooling).  Several swept options give their\n"
        "  Cartesian product, looped in the order listed above: --d outermost, --field-protocol\n"
        "  innermost (fastest varying).  Without --alpha0, α0 equals α at every point.\n",
        out);
}

void tool_phys_help_markdown(FILE *out) {
  fputs("| option | Python keyword | symbol | valid range | default | meaning (`--help`) |\n"
        "|---|---|---|---|---|---|\n", out);
  for (int i = 0; i < TOOL_PHYS_COUNT; i++) {
    char text[512], def[64];
    help_text(i, text, sizeof text);
    default_text(i, def, sizeof def);
    fprintf(out, "| `--%s %s` | `%s` | ", info(i)->option, SPEC[i].metavar, info(i)->name);
    tool_markdown_cell(out, info(i)->symbol);
    fputs(" | ", out);
    tool_markdown_cell(out, info(i)->range);
    fputs(" | ", out);
    tool_markdown_cell(out, *def ? def : "none (see its meaning)");
    fputs(" | ", out);
    tool_markdown_cell(out, text);
    fputs(" |\n", out);
  }
}

/* A comma list of the words of choice parameter i as its values. */
static int parse_choice(int i, const char *arg, tool_sweep *sw, char *msg, size_t msglen) {
  const size_t len = strlen(arg);
  sw->n = 0;
  sw->v = malloc((len / 2 + 1) * sizeof *sw->v);
  if (!sw->v) {
    snprintf(msg, msglen, "--%s: out of memory", info(i)->option);
    return -1;
  }
  const char *s = arg;
  for (;;) {
    const char *e = strchr(s, ',');
    const size_t n = e ? (size_t)(e - s) : strlen(s);
    char word[64];
    int v = -1;
    if (n < sizeof word) {
      memcpy(word, s, n);
      word[n] = '\0';
      v = sonine_params_choice((size_t)i, word);
    }
    if (v < 0) {
      snprintf(msg, msglen, "--%s: '%.*s' is not one of its choices (valid: %s, or a comma "
               "list of them)", info(i)->option, (int)(n < 64 ? n : 64), s, info(i)->range);
      tool_sweep_free(sw);
      return -1;
    }
    sw->v[sw->n++] = v;
    if (!e) break;
    s = e + 1;
  }
  return 0;
}

int tool_phys_parse(tool_phys *ph, int i, const char *arg, char *msg, size_t msglen) {
  char why[256];
  tool_sweep sw;
  if (info(i)->kind == SONINE_PARAM_CHOICE) {
    if (parse_choice(i, arg, &sw, msg, msglen) != 0) return -1;
    tool_sweep_free(&ph->sweep[i]);
    ph->sweep[i] = sw;
    return 0;
  }
  if (tool_sweep_parse(arg, &sw, why, sizeof why) != 0) {
    snprintf(msg, msglen, "--%s: %s (valid: %s, or a sweep list)", info(i)->option, why,
             info(i)->range);
    return -1;
  }
  if (info(i)->kind == SONINE_PARAM_DIMENSION) {
    for (size_t k = 0; k < sw.n; k++) {
      if (sw.v[k] != floor(sw.v[k]) || fabs(sw.v[k]) > 1e6) {
        snprintf(msg, msglen, "--%s: %g is not an integer (valid: %s)", info(i)->option, sw.v[k],
                 info(i)->range);
        tool_sweep_free(&sw);
        return -1;
      }
    }
  }
  tool_sweep_free(&ph->sweep[i]);
  ph->sweep[i] = sw;
  return 0;
}

void tool_phys_point(const tool_phys *ph, size_t k, sonine_params *p) {
  sonine_params_default(p);
  /* Decompose k in mixed radix, the last option being the fastest digit. */
  for (int i = TOOL_PHYS_COUNT - 1; i >= 0; i--) {
    size_t n = ph->sweep[i].n;
    if (n == 0) continue;
    sonine_params_set(p, (size_t)i, ph->sweep[i].v[k % n]); /* d: integers (parse) */
    k /= n;
  }
  if (ph->sweep[TOOL_PHYS_ALPHA0].n == 0) sonine_params_follow_alpha(p);
}

int tool_phys_varies(const tool_phys *ph, int i) {
  if (i == TOOL_PHYS_ALPHA0 && ph->sweep[i].n == 0) return ph->sweep[TOOL_PHYS_ALPHA].n > 1;
  return ph->sweep[i].n > 1;
}

static int is_word_char(unsigned char ch) {
  return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') ||
         ch == '_';
}

/* The option whose name occurs first (as a whole word; the longest at a tie) in a library
 * message, or -1. */
static int option_in_message(const char *text) {
  int best = -1;
  size_t best_pos = 0, best_len = 0;
  for (int i = 0; i < TOOL_PHYS_COUNT; i++) {
    for (int w = 0; w < 4 && info(i)->words[w]; w++) {
      const char *word = info(i)->words[w];
      size_t len = strlen(word);
      for (const char *s = strstr(text, word); s; s = strstr(s + 1, word)) {
        int before = s > text && is_word_char((unsigned char)s[-1]);
        int after = is_word_char((unsigned char)s[len]);
        if (before || after) continue;
        size_t pos = (size_t)(s - text);
        if (best < 0 || pos < best_pos || (pos == best_pos && len > best_len)) {
          best = i;
          best_pos = pos;
          best_len = len;
        }
        break;
      }
    }
  }
  return best;
}

int tool_phys_finish(tool_phys *ph, char *msg, size_t msglen) {
  size_t n = 1;
  for (int i = 0; i < TOOL_PHYS_COUNT; i++) {
    if (ph->sweep[i].n == 0) continue;
    if (n > TOOL_SWEEP_MAX / ph->sweep[i].n) {
      snprintf(msg, msglen, "the sweep has more than %d points", TOOL_SWEEP_MAX);
      return -1;
    }
    n *= ph->sweep[i].n;
  }
  ph->npoints = n;
  for (size_t k = 0; k < n; k++) {
    sonine_params p;
    sonine_closure_values cv;
    tool_phys_point(ph, k, &p);
    sonine_clear_error();
    int status = sonine_params_check(&p);
    if (status == SONINE_SUCCESS) status = sonine_params_closures_eval(&p, &cv);
    if (status == SONINE_SUCCESS) {
      /* derived quantities are range-checked like inputs: an override that makes c or c0
       * inadmissible is bad input (SONINE_EDOM); other failures belong to the point */
      sonine_state s;
      status = sonine_state_solve(&p, &s);
      if (status != SONINE_EDOM) continue;
    }
    /* Library messages name the parameter and its valid range; only the bare status name
     * (no message) needs the option's range added. */
    const char *why = sonine_last_error();
    int bare = why[0] == '\0';
    if (bare) why = sonine_strerror(status);
    int opt = option_in_message(why);
    char where[256];
    tool_phys_describe(ph, &p, where, sizeof where);
    if (opt >= 0)
      snprintf(msg, msglen, "--%s: %s%s%s%s%s%s", info(opt)->option, why,
               bare ? "; valid: " : "", bare ? info(opt)->range : "", where[0] ? " (at " : "",
               where, where[0] ? ")" : "");
    else
      snprintf(msg, msglen, "invalid parameters%s%s%s: %s", where[0] ? " (at " : "", where,
               where[0] ? ")" : "", why);
    cli_names(msg, msglen);
    return -1;
  }
  return 0;
}

/* The library names its C fields (gamma_star, "supply R (value or callback)"); a tool user
 * knows the options: rewrite those names in a message in place (word boundaries only). */
static void cli_names(char *msg, size_t len) {
  static const struct { const char *from, *to; } MAP[] = {
    {"gamma0_star", "--gamma0-star"}, {"gamma_star", "--gamma-star"},
    {"size_ratio", "--size-ratio"}, {"mass_ratio", "--mass-ratio"}, {"Tb_star", "--Tb-star"},
    {"supply R0 (value or callback)", "supply --R0"}, {"supply R (value or callback)", "supply --R"},
    {"supply R0", "supply --R0"}, {"supply R ", "supply --R "},
  };
  char out[2048];
  for (size_t m = 0; m < sizeof MAP / sizeof MAP[0]; m++) {
    const size_t fl = strlen(MAP[m].from);
    size_t o = 0;
    const char *p = msg;
    while (*p && o + 1 < sizeof out) {
      const int start_ok = p == msg || !(isalnum((unsigned char)p[-1]) || p[-1] == '_' || p[-1] == '-');
      if (start_ok && strncmp(p, MAP[m].from, fl) == 0 &&
          !(isalnum((unsigned char)p[fl]) || p[fl] == '_')) {
        const size_t tl = strlen(MAP[m].to);
        if (o + tl + 1 >= sizeof out) break;
        memcpy(out + o, MAP[m].to, tl);
        o += tl;
        p += fl;
        continue;
      }
      out[o++] = *p++;
    }
    out[o] = '\0';
    snprintf(msg, len, "%s", out);
  }
}

/* The params.* fields: the real parameters d, phi, Tb_star, alpha, alpha0, mass_ratio,
 * size_ratio (the table's first ones), keyed "params.<name>" and labelled by their symbol. */
#define NREAL_COLUMNS ((size_t)TOOL_PHYS_CHI)
#define NPARAM_COLUMNS (NREAL_COLUMNS + 2)
static const char *const PARAM_KEYS[NPARAM_COLUMNS] = {
  "params.d", "params.phi", "params.Tb_star", "params.alpha", "params.alpha0",
  "params.mass_ratio", "params.size_ratio", "params.system", "params.field_protocol"};

/* The parameter of params.* column c. */
static int column_param(size_t c) {
  return c < NREAL_COLUMNS ? (int)c : c == NREAL_COLUMNS ? TOOL_PHYS_SYSTEM : TOOL_PHYS_FIELD_PROTOCOL;
}

static double param_value(const sonine_params *p, int i) {
  double v;
  sonine_params_get(p, (size_t)i, &v);
  return v;
}

int tool_phys_columns(const tool_phys *ph, tool_table *t) {
  char fixed[512] = "";
  size_t used = 0;
  sonine_params p;
  tool_phys_point(ph, 0, &p);
  for (size_t c = 0; c < NPARAM_COLUMNS; c++) {
    const int i = column_param(c);
    int varies = tool_phys_varies(ph, i);
    if (tool_table_column(t, PARAM_KEYS[c], varies ? info(i)->symbol : NULL) != 0)
      return -1;
    if (varies || used >= sizeof fixed) continue;
    if (info(i)->kind == SONINE_PARAM_CHOICE) {
      /* a choice at its default is not repeated in every table's note */
      const int v = (int)param_value(&p, i);
      if (v != (int)info(i)->value)
        used += (size_t)snprintf(fixed + used, sizeof fixed - used, "%s%s = %s", used ? ", " : "",
                                 info(i)->symbol, info(i)->choices[v]);
    } else {
      used += (size_t)snprintf(fixed + used, sizeof fixed - used, "%s%s = %g", used ? ", " : "",
                               info(i)->symbol, param_value(&p, i));
    }
  }
  /* Closures and overrides given as a single value are part of the fixed setting too. */
  for (int i = TOOL_PHYS_CHI; i < TOOL_PHYS_SYSTEM; i++) {
    if (ph->sweep[i].n != 1 || used >= sizeof fixed) continue;
    used += (size_t)snprintf(fixed + used, sizeof fixed - used, "%s--%s %g", used ? ", " : "",
                             info(i)->option, ph->sweep[i].v[0]);
  }
  if (used && tool_table_note(t, "fixed: %s", fixed) != 0) return -1;
  return 0;
}

const char *tool_phys_param_key(size_t i) {
  return i < NPARAM_COLUMNS ? PARAM_KEYS[i] : NULL;
}

int tool_phys_record(const sonine_params *p, tool_table *t) {
  for (size_t c = 0; c < NPARAM_COLUMNS; c++) {
    const int i = column_param(c);
    int status = c == TOOL_PHYS_D ? tool_table_set_int(t, PARAM_KEYS[c], p->d)
                 : info(i)->kind == SONINE_PARAM_CHOICE
                     ? tool_table_set_str(t, PARAM_KEYS[c], info(i)->choices[(int)param_value(p, i)])
                     : tool_table_set_num(t, PARAM_KEYS[c], param_value(p, i));
    if (status != 0) return -1;
  }
  return 0;
}

void tool_phys_describe(const tool_phys *ph, const sonine_params *p, char *buf, size_t len) {
  size_t used = 0;
  buf[0] = '\0';
  for (int i = 0; i < TOOL_PHYS_COUNT && used < len; i++) {
    if (!tool_phys_varies(ph, i)) continue;
    if (info(i)->kind == SONINE_PARAM_CHOICE)
      used += (size_t)snprintf(buf + used, len - used, "%s%s=%s", used ? ", " : "",
                               info(i)->name, info(i)->choices[(int)param_value(p, i)]);
    else
      used += (size_t)snprintf(buf + used, len - used, "%s%s=%.10g", used ? ", " : "",
                               info(i)->name, param_value(p, i));
  }
}
