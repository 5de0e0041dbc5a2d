"""The tools' outputs byte for byte: a fixed set of invocations of sonine-converge and
sonine-dsmc (text, JSON and CSV; one point, sweeps, --table, --omega, the sampled estimator,
the paper's model, d = 2, overrides, refusals, --help; a small DSMC run and its dry run)
against the outputs committed in tests/data/golden, one file per invocation: its arguments,
exit status, stdout and stderr.  What differs from run to run is masked before the
comparison, in the committed files and in the new outputs alike: the wall times (JSON's and
CSV's wall_s, the DSMC text's closing seconds).  Every number of the outputs is compared as
printed, so that any change of a digit, a key, a column or a message fails.

    check_golden.py TOOLS_DIR GOLDEN_DIR              compare (exit 1 naming each difference)
    check_golden.py TOOLS_DIR GOLDEN_DIR --regenerate write the golden files anew

The numbers are those of this build configuration (Release, the compiler's defaults for
x86-64, no -march: no fused multiply-adds): another compiler or libm may change last digits,
and then the files are regenerated on it as after a change.  After an intended change of an
output, regenerate from the build of the change
(`python3 tests/tool/check_golden.py build/tools tests/data/golden --regenerate`), read the
diff of tests/data/golden (`git diff --stat`, then the files), and commit it with the
change, saying in the message which outputs changed and why."""
import difflib
import os
import re
import subprocess
import sys
import time

C, D = "sonine-converge", "sonine-dsmc"
SMALL_DSMC = ["--grains", "500", "--intruders", "300", "--time", "8", "--seed", "3"]

# sonine-converge's cases, each in the three formats
CONVERGE = [
    ("default", []),
    ("point", ["--alpha", "0.3", "--order", "6"]),
    ("alpha-sweep", ["--alpha", "0.1:1:0.1", "--order", "4"]),
    ("grid", ["--phi", "0.1,0.3", "--mass-ratio", "0.5,5", "--order", "3"]),
    ("table", ["--table", "--order", "5"]),
    ("mc", ["--estimator", "mc", "--samples", "64", "--replicas", "2", "--order", "3"]),
    ("paper-model", ["--reference", "paper", "--ref-order", "2", "--grain-model", "maxwellian"]),
    ("d2", ["--d", "2", "--alpha", "0.7", "--R", "3", "--order", "6"]),
    ("overrides", ["--chi", "2", "--R", "3", "--order", "4"]),
    ("cooling", ["--system", "suspension,cooling", "--field-protocol", "constant,scaled",
                 "--alpha", "0.8", "--order", "3"]),
    # a failing point beside a computed one (exit 1), and orders refused (exit 1)
    ("numeric-failure", ["--alpha", "0.5", "--gamma-star", "0.4,0", "--order", "3"]),
    ("refused-orders", ["--tau0", "0.02", "--c0", "0", "--order", "6", "--reference", "paper",
                        "--ref-order", "2", "--grain-model", "maxwellian"]),
]
CASES = [(n + "." + fmt, C, a + ["--format", fmt]) for fmt in ("text", "json", "csv")
         for n, a in CONVERGE]
CASES += [("omega." + f, C, ["--omega", "0,1,10", "--order", "4", "--format", f])
          for f in ("text", "json")]
CASES += [("omega-sweep.json", C, ["--omega", "0:10:5", "--alpha", "0.3,0.6", "--order", "3",
                                   "--format", "json"]),
          ("high-order.json", C, ["--alpha", "0.1", "--order", "20", "--format", "json"])]
CASES += [
    ("refuse-alpha", C, ["--alpha", "2"]),
    ("refuse-order", C, ["--order", "0"]),
    ("refuse-number", C, ["--phi", "abc"]),
    ("refuse-omega", C, ["--omega", "-1"]),
    ("refuse-former-grains", C, ["--grains", "maxwellian"]),
    ("help", C, ["--help"]),
]
CASES += [("dsmc." + f, D, SMALL_DSMC + ["--format", f]) for f in ("json", "csv", "text")]
CASES += [
    ("dsmc-dry-run", D, SMALL_DSMC + ["--dry-run"]),
    ("dsmc-refuse-alpha", D, ["--alpha", "7"]),
    ("dsmc-help", D, ["--help"]),
]

# What changes from run to run (wall times), masked in both the golden files and the outputs:
# JSON's "wall_s", the CSV column of that name, the text's wall time ending the DSMC's
# "# gamma = ..." line ("...; 0.0 s").
WALL_JSON = re.compile(r'("wall_s":\s*)[-+0-9.eE]+')
WALL_TEXT = re.compile(r'^(# gamma = .*; )[0-9.]+ s$', re.M)


def mask(text):
    text = WALL_TEXT.sub(r"\1* s", WALL_JSON.sub(r'\1"*"', text))
    lines, cols = text.split("\n"), None
    for i, line in enumerate(lines):
        fields = line.split(",")
        if any(f.endswith("wall_s") for f in fields):  # a CSV header: mask its rows' column
            cols = (len(fields), [j for j, f in enumerate(fields) if f.endswith("wall_s")])
        elif cols and len(fields) == cols[0]:
            lines[i] = ",".join("*" if j in cols[1] else f for j, f in enumerate(fields))
    return "\n".join(lines)


def record(tools, binary, args):
    env = dict(os.environ, LC_ALL="C", OMP_NUM_THREADS="2")
    p = subprocess.run([os.path.join(tools, binary)] + args, capture_output=True, text=True,
                       timeout=120, env=env)
    return mask("$ %s %s\nexit %d\n--- stdout\n%s--- stderr\n%s" % (
        binary, " ".join(args), p.returncode, p.stdout, p.stderr))


def main():
    if len(sys.argv) not in (3, 4) or sys.argv[3:] not in ([], ["--regenerate"]):
        print(__doc__)
        return 2
    tools, golden = sys.argv[1], sys.argv[2]
    regenerate = sys.argv[3:] == ["--regenerate"]
    names = [n for n, _, _ in CASES]
    assert len(set(names)) == len(names), "case names repeat"
    bad, t0 = [], time.time()
    for name, binary, args in CASES:
        path = os.path.join(golden, name + ".txt")
        got = record(tools, binary, args)
        if regenerate:
            with open(path, "w", encoding="utf-8") as f:
                f.write(got)
            continue
        try:
            with open(path, encoding="utf-8") as f:
                want = f.read()
        except FileNotFoundError:
            bad.append("%s: no golden file %s (regenerate, see the docstring)" % (name, path))
            continue
        if got != want:
            diff = "".join(list(difflib.unified_diff(want.splitlines(True), got.splitlines(True),
                                                     "golden/" + name, "now/" + name))[:40])
            bad.append("%s differs:\n%s" % (name, diff))
    if regenerate:
        stale = sorted({f for f in os.listdir(golden) if f.endswith(".txt")}
                       - {n + ".txt" for n in names})
        for s in stale:
            os.remove(os.path.join(golden, s))
        print("wrote %d golden files in %s (%.1f s)%s" % (len(CASES), golden, time.time() - t0,
              "; removed %s" % ", ".join(stale) if stale else ""))
        return 0
    for b in bad:
        print("FAIL:", b)
    print("%d of %d invocations byte-identical to tests/data/golden (%.1f s)"
          % (len(CASES) - len(bad), len(CASES), time.time() - t0))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
