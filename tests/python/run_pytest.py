"""ctest driver of the Python package's tests: build the extension against this build tree
into <build>/python, then run pytest on pycffi/tests with that copy first on sys.path.

Exit codes: pytest's (0 only when tests ran and passed; pytest's 5, "no tests collected", is
turned into a failure), 77 (ctest's skip) when a Python dependency is missing, 1 otherwise.
"""
import argparse
import importlib.util
import os
import subprocess
import sys

SKIP = 77

ap = argparse.ArgumentParser()
ap.add_argument("--source", required=True)
ap.add_argument("--build", required=True)
args = ap.parse_args()
args.source, args.build = os.path.abspath(args.source), os.path.abspath(args.build)

missing = [m for m in ("cffi", "numpy", "pytest", "hypothesis", "setuptools")
           if importlib.util.find_spec(m) is None]
if missing:
    print("SKIP: Python modules missing for %s: %s (python3 -m pip install \"./pycffi[test]\" "
          "installs them)" % (sys.executable, ", ".join(missing)))
    sys.exit(SKIP)

env = dict(os.environ)
env["SONINE_SOURCE_DIR"] = args.source
env["SONINE_BUILD_DIR"] = args.build
dest = os.path.join(args.build, "python")
builder = os.path.join(args.source, "pycffi", "sonine_build.py")
print("building the extension into", dest, flush=True)
if subprocess.call([sys.executable, builder, dest], env=env) != 0:
    print("FAIL: the extension did not build")
    sys.exit(1)

env["PYTHONPATH"] = os.pathsep.join([dest] + [p for p in [env.get("PYTHONPATH")] if p])
# The tests check that they import this copy, not an installed one.
env["SONINE_EXPECT_PACKAGE_DIR"] = os.path.join(dest, "sonine")
env["PYTHONDONTWRITEBYTECODE"] = "1"  # keep the source tree clean
env.setdefault("HYPOTHESIS_STORAGE_DIRECTORY", os.path.join(dest, ".hypothesis"))
rc = subprocess.call([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider",
                      "-o", "console_output_style=classic", "-rs",
                      os.path.join(args.source, "pycffi", "tests")], env=env, cwd=dest)
if rc == 5:
    print("FAIL: pytest collected no tests")
    rc = 1
sys.exit(rc)
