"""The README's C quick-start runs as written (test docs_c_quickstart).

    check_quickstart.py README EXAMPLE QUICKSTART QUICKSTART_BAD SONINE_CONVERGE

1. The C block after the marker <!-- c-quickstart --> in README.md is examples/quickstart.c,
   byte for byte (the docs site and the C reference show that file).
2. The program built from it prints the full model's best estimate of eps0 - 1 with its
   error, the numbers of `sonine-converge --format json` at the same point (one answer: the
   same library calls, so equal to the printed digits: %.6e for the value, %.1e for the
   error).
3. The same program with a bad alpha (built from a copy with alpha = 3) exits 1 and prints the
   library's message naming the parameter and its valid range through sonine_last_error().
"""
import json
import re
import subprocess
import sys

from markdown_blocks import code_block

readme, example, good, bad, tool = sys.argv[1:6]


def block(path, marker):
    text = code_block(path, marker)
    if text is None:
        sys.exit("FAIL: %s has no code block after %s" % (path, marker))
    return text


fails = []
text = block(readme, "<!-- c-quickstart -->")
if text != open(example, encoding="utf-8").read():
    fails.append("the README's C quick-start differs from examples/quickstart.c")
if len(text.splitlines()) > 20:
    fails.append("the C quick-start has %d lines (at most 20)" % len(text.splitlines()))

p = subprocess.run([good], capture_output=True, text=True)
m = re.search(r"eps0 - 1 = (\S+) \+- (\S+)", p.stdout)
if p.returncode != 0 or not m:
    fails.append("quickstart: exit %d, output %r %r" % (p.returncode, p.stdout, p.stderr))
else:
    ref = json.loads(subprocess.run([tool, "--alpha", "0.3", "--format", "json"],
                                    capture_output=True, text=True, check=True).stdout)
    best = (ref[0] if isinstance(ref, list) else ref)["eps0_best"]
    want = ("%.6e" % (best["value"] - 1), "%.1e" % best["error"])
    if (m.group(1), m.group(2)) != want:
        fails.append("quickstart prints %s +- %s, sonine-converge %s +- %s"
                     % (m.group(1), m.group(2), *want))

p = subprocess.run([bad], capture_output=True, text=True)
expect = "error: alpha = 3 is outside its valid range (0, 1]"
if p.returncode != 1 or not p.stderr.startswith(expect) or p.stdout:
    fails.append("quickstart with alpha = 3: exit %d, stderr %r (expected exit 1 and %r)"
                 % (p.returncode, p.stderr, expect))
for f in fails:
    print("FAIL:", f)
print("%d passed, %d failed" % (3 - min(3, len(fails)), len(fails)))
sys.exit(1 if fails else 0)
