"""The front-ends call the one-point pipeline, not its stages (docs/architecture.md).

No C file of tools/ or pycffi/csrc calls sonine_table_compute (or _with), an sonine_engine_*
function or sonine_spectrum_eval, except the files docs/architecture.md names: the
benchmarks of one component (sonine-bench: the engine; sonine-bench-spectrum: the engine
and the spectrum).
Comments and string literals are not calls.

usage: check_front_ends.py SOURCE_DIR
       check_front_ends.py --self-test
Exit status 0 when no other file calls them, 1 otherwise (naming each file, line and call)."""
import os
import re
import sys

CALL = re.compile(r"\b(sonine_table_compute\w*|sonine_engine_\w+|sonine_spectrum_eval)\s*\(")
# file (relative to the source dir) -> the calls it may make (docs/architecture.md, Benchmarks)
ALLOWED = {
    "tools/sonine-bench.c": re.compile(r"sonine_engine_\w+"),
    "tools/sonine-bench-spectrum.c": re.compile(r"sonine_engine_\w+|sonine_spectrum_eval"),
}
CODE = re.compile(r'/\*.*?\*/|//[^\n]*|"(?:\\.|[^"\\\n])*"|\'(?:\\.|[^\'\\\n])*\'', re.S)


def strip(text):
    """The text with comments and literals blanked, newlines kept (line numbers stay)."""
    return CODE.sub(lambda m: re.sub(r"[^\n]", " ", m.group(0)), text)


def calls(rel, text):
    """[(line, name)] of the stage calls of one file that its entry in ALLOWED does not allow."""
    allowed = ALLOWED.get(rel)
    out = []
    for m in CALL.finditer(strip(text)):
        if allowed is not None and allowed.fullmatch(m.group(1)):
            continue
        out.append((text.count("\n", 0, m.start()) + 1, m.group(1)))
    return out


def files(src):
    for d in ("tools", "pycffi/csrc"):
        for root, _, names in os.walk(os.path.join(src, d)):
            for n in sorted(names):
                if n.endswith((".c", ".h")):
                    path = os.path.join(root, n)
                    yield os.path.relpath(path, src).replace(os.sep, "/"), path


def self_test():
    """A planted call is found; comments, strings and the allowed files' own calls are not."""
    assert calls("tools/common/x.c", "int f(void) { return sonine_table_compute(p, 0, t); }") \
        == [(1, "sonine_table_compute")]
    assert calls("pycffi/csrc/y.c", "\n  sonine_engine_solve (e, p, s, r);") \
        == [(2, "sonine_engine_solve")]
    assert calls("tools/a.c", "/* sonine_spectrum_eval(sp) */ // sonine_engine_alloc(3)\n"
                 "puts(\"sonine_table_compute(\");") == []
    assert calls("tools/sonine-bench.c", "sonine_engine_alloc(3, N, o);") == []
    assert calls("tools/sonine-bench.c", "sonine_table_compute(p, 0, t);") \
        == [(1, "sonine_table_compute")]
    assert calls("tools/sonine-converge.c", "sonine_converge_point(w, p, r);") == []
    print("self-test passed")
    return 0


def main():
    if sys.argv[1:] == ["--self-test"]:
        return self_test()
    if len(sys.argv) != 2:
        print(__doc__)
        return 1
    src = sys.argv[1]
    bad, n = [], 0
    for rel, path in files(src):
        n += 1
        with open(path, encoding="utf-8") as f:
            bad += ["%s:%d: %s" % (rel, line, name) for line, name in calls(rel, f.read())]
    for b in bad:
        print("stage call in a front-end: " + b)
    missing = [rel for rel in ALLOWED if not os.path.exists(os.path.join(src, rel))]
    for rel in missing:  # an exception for a file that is gone is a stale exception
        print("allowed file missing (remove its exception here and in docs): " + rel)
    print("%d C files of tools/ and pycffi/csrc, %d stage call(s) outside the exceptions"
          % (n, len(bad)))
    return 1 if bad or missing or n == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
