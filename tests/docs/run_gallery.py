"""ctest driver of the example gallery (test docs_gallery_scripts): build the Python extension
from this build tree into BUILD/docs/gallery-test/python, then run every script of
examples/gallery, the README's Python quick-start (examples/quickstart.py, which must be the
README's block after <!-- python-quickstart --> and at most 10 lines) and the newcomer
tasks of examples/tasks as a user would (its own process, matplotlib's Agg backend, warnings as
errors) and check that it exits 0 and draws at least one figure; the figures are saved to
BUILD/docs/gallery-test/ to look at.  The documentation site runs the same scripts through
sphinx-gallery (`cmake --build build --target docs`).

Exit codes: 0 all passed, 1 a script failed, 77 (ctest's skip) when matplotlib or numpy is
missing from this python3 (the README's set-up installs them with "./pycffi[figures]").
"""
import argparse
import glob
import importlib.util
import os
import subprocess
import sys
import time

SKIP = 77
# Run inside each script's process: the script, then its figures saved and counted.
RUNNER = r"""
import runpy, sys, warnings
warnings.simplefilter("error")
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
path, out = sys.argv[1], sys.argv[2]
runpy.run_path(path, run_name="__main__")
nums = plt.get_fignums()
for k in nums:
    plt.figure(k).savefig("%s_%d.png" % (out, k))
print("FIGURES %d" % len(nums))
"""

ap = argparse.ArgumentParser()
ap.add_argument("--source", required=True)
ap.add_argument("--build", required=True)
args = ap.parse_args()
src, build = os.path.abspath(args.source), os.path.abspath(args.build)
missing = [m for m in ("numpy", "cffi", "matplotlib") if importlib.util.find_spec(m) is None]
if missing:
    print("SKIP: Python modules missing for %s: %s" % (sys.executable, ", ".join(missing)))
    sys.exit(SKIP)

out = os.path.join(build, "docs", "gallery-test")
dest = os.path.join(out, "python")
os.makedirs(out, exist_ok=True)
env = dict(os.environ, SONINE_SOURCE_DIR=src, SONINE_BUILD_DIR=build)
if subprocess.call([sys.executable, os.path.join(src, "pycffi", "sonine_build.py"), dest],
                   env=env, stdout=subprocess.DEVNULL) != 0:
    print("FAIL: the extension did not build")
    sys.exit(1)
env.update(PYTHONPATH=dest, PYTHONDONTWRITEBYTECODE="1", MPLBACKEND="Agg")

gallery = sorted(glob.glob(os.path.join(src, "examples", "gallery", "plot_*.py")))
quickstart = os.path.join(src, "examples", "quickstart.py")
# the README's Python quick-start and the newcomer tasks run as written too; a gallery page
# and the quick-start draw a figure, a task may only print
scripts = gallery + [quickstart] + sorted(glob.glob(os.path.join(src, "examples", "tasks",
                                                                 "*.py")))
failed = 0


def readme_block(marker):
    """The code block after `marker` in README.md, or None."""
    lines, inside, found = [], False, False
    for line in open(os.path.join(src, "README.md"), encoding="utf-8").read().split("\n"):
        if line == marker:
            found = True
        elif found and line.startswith("```"):
            if inside:
                return "\n".join(lines) + "\n"
            inside = True
        elif found and inside:
            lines.append(line)
    return None


text = readme_block("<!-- python-quickstart -->")
if text != open(quickstart, encoding="utf-8").read():
    print("FAIL: the README's Python quick-start (after <!-- python-quickstart -->) differs "
          "from examples/quickstart.py")
    failed += 1
elif len(text.splitlines()) > 10:
    print("FAIL: the Python quick-start has %d lines (at most 10)" % len(text.splitlines()))
    failed += 1
for path in scripts:
    name = os.path.splitext(os.path.basename(path))[0]
    t0 = time.time()
    p = subprocess.run([sys.executable, "-c", RUNNER, path, os.path.join(out, name)],
                       env=env, cwd=out, capture_output=True, text=True)
    figures = [int(l.split()[1]) for l in p.stdout.splitlines() if l.startswith("FIGURES ")]
    need = 1 if path in gallery or path == quickstart else 0
    ok = p.returncode == 0 and figures and figures[0] >= need and not p.stderr.strip()
    print("%-4s %-40s %5.1f s, %s figure(s)" % ("ok" if ok else "FAIL", name, time.time() - t0,
                                                figures[0] if figures else "no"))
    if not ok:
        failed += 1
        sys.stdout.write(p.stdout[-2000:] + p.stderr[-4000:])
print("%d scripts, %d failed" % (len(scripts), failed))
if not gallery:
    print("FAIL: no gallery scripts found")
    sys.exit(1)
sys.exit(1 if failed else 0)
