"""Exported-symbol check of libsonine.so.

The dynamic symbol table of the shared library (nm -D --defined-only) must list exactly the
functions (and any data) declared in the public headers: none missing (a declaration without
SONINE_API is hidden by the -fvisibility=hidden build), none extra (an internal function that
leaked).  Every public declaration must carry SONINE_API.

usage: check_exports.py --lib libsonine.so --nm nm HEADER_DIR...
       check_exports.py --self-test
Exit status 0 when the lists agree, 1 otherwise (with the differences printed).
"""
import argparse
import glob
import os
import re
import subprocess
import sys

# OpenMP's named critical sections (#pragma omp critical(name)) are program-wide locks that
# GCC emits as the global common symbol .gomp_critical_user_<name>; they are shared between
# modules by design and cannot collide with a C identifier (they start with a dot).
OPENMP_LOCK = re.compile(r"^\.gomp_critical_user_")
IDENT = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")


def strip_comments_and_directives(text):
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    text = re.sub(r"//[^\n]*", " ", text)
    text = re.sub(r"\\\n", " ", text)  # directive continuation lines
    text = "\n".join(line for line in text.split("\n") if not line.lstrip().startswith("#"))
    return text.replace('extern "C" {', " ")


def declarations(text):
    """(name, marked) of every file-scope function or object declaration in a header."""
    text = strip_comments_and_directives(text)
    # Drop brace bodies (struct, union, enum definitions) and the closing brace of extern "C".
    flat, depth = [], 0
    for ch in text:
        if ch == "{":
            depth += 1
        elif ch == "}":
            depth = max(depth - 1, 0)
        elif depth == 0:
            flat.append(ch)
    out = []
    for stmt in "".join(flat).split(";"):
        stmt = " ".join(stmt.split())
        if not stmt:
            continue
        words = IDENT.findall(stmt)
        if not words or words[0] == "typedef":
            continue
        marked = "SONINE_API" in words
        stmt_noattr = re.sub(r"__attribute__\s*\(\(.*\)\)", " ", stmt)
        if "(" in stmt_noattr:
            head = stmt_noattr.split("(", 1)[0]
            names = IDENT.findall(head)
            if names:
                out.append((names[-1], marked))
        elif words[0] in ("struct", "union", "enum") and len(words) <= 2:
            continue  # a tag declaration or a definition whose body was dropped
        elif words[0] == "extern":
            out.append((words[-1], marked))
    return out


def exported(lib, nm):
    res = subprocess.run([nm, "-D", "--defined-only", lib], check=True, capture_output=True,
                         text=True)
    names = set()
    for line in res.stdout.splitlines():
        parts = line.split()
        if len(parts) >= 2 and not OPENMP_LOCK.match(parts[-1]):
            names.add(parts[-1].split("@")[0])
    return names


def compare(decls, syms):
    """Messages describing every disagreement (empty when all agree)."""
    declared = {name for name, _ in decls}
    msgs = ["declared without SONINE_API: %s" % n for n, marked in sorted(decls) if not marked]
    msgs += ["declared in a public header but not exported: %s" % n
             for n in sorted(declared - syms)]
    msgs += ["exported but not declared in a public header: %s" % n
             for n in sorted(syms - declared)]
    return msgs


def self_test():
    """The checker itself must see each kind of disagreement."""
    header = r"""
/* int sonine_commented_out(void); */
#define SONINE_MACRO(x) sonine_macro_fn(x)
typedef void sonine_handler_t(const char *r);
typedef struct { double (*fn)(void *ctx); int sonine_field; } sonine_s;
enum { SONINE_A = 0,
       SONINE_B = 1 };
struct sonine_params { int d; };
#ifdef __cplusplus
extern "C" {
#endif
SONINE_API sonine_s *sonine_alloc(int d,
                                 size_t N);
SONINE_API int sonine_error_at(const char *f, ...)
    __attribute__((format(printf, 1, 2)));
double sonine_unmarked(double x);
SONINE_API double sonine_table_D_star(const sonine_s *t);
#ifdef __cplusplus
}
#endif
"""
    decls = declarations(header)
    want = [("sonine_alloc", True), ("sonine_error_at", True), ("sonine_unmarked", False),
            ("sonine_table_D_star", True)]
    assert decls == want, decls
    syms = {"sonine_alloc", "sonine_error_at", "sonine_table_D_star", "engine_internal"}
    msgs = compare(decls, syms)
    assert msgs == ["declared without SONINE_API: sonine_unmarked",
                    "declared in a public header but not exported: sonine_unmarked",
                    "exported but not declared in a public header: engine_internal"], msgs
    assert compare([d for d in decls if d[1]], syms - {"engine_internal"}) == []


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--lib")
    ap.add_argument("--nm", default="nm")
    ap.add_argument("--self-test", action="store_true")
    ap.add_argument("header_dirs", nargs="*")
    args = ap.parse_args()
    self_test()
    if args.self_test:
        print("self-test passed")
        return 0
    headers = sorted(h for d in args.header_dirs for h in glob.glob(os.path.join(d, "*.h")))
    if not headers or not args.lib:
        print("FAIL: no headers or no library given")
        return 1
    decls = []
    for h in headers:
        with open(h, encoding="utf-8") as fh:
            decls += declarations(fh.read())
    syms = exported(args.lib, args.nm)
    print("%d public headers, %d declarations, %d exported symbols"
          % (len(headers), len(decls), len(syms)))
    msgs = compare(decls, syms)
    for m in msgs:
        print("FAIL:", m)
    return 1 if msgs else 0


if __name__ == "__main__":
    sys.exit(main())
