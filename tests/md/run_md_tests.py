"""ctest driver of the molecular-dynamics tests: build the extension against this build tree
into <build>/md-python-<test file>, then run pytest on one test file of tests/md with that
copy first on sys.path.  Exit codes: pytest's (no tests collected is a failure), 77 (skip) when lmp or a
Python module is missing, 1 otherwise."""
import argparse
import importlib.util
import os
import shutil
import subprocess
import sys

ap = argparse.ArgumentParser()
ap.add_argument("--source", required=True)
ap.add_argument("--build", required=True)
ap.add_argument("test")
args = ap.parse_args()
src, build = os.path.abspath(args.source), os.path.abspath(args.build)
missing = [m for m in ("cffi", "numpy", "pytest", "setuptools")
           if importlib.util.find_spec(m) is None]
if missing or shutil.which("lmp") is None:
    print("SKIP: missing %s" % ", ".join(missing + ([] if shutil.which("lmp") else ["lmp"])))
    sys.exit(77)
env = dict(os.environ, SONINE_SOURCE_DIR=src, SONINE_BUILD_DIR=build,
           PYTHONDONTWRITEBYTECODE="1")
# one copy per test file, so that two md tests run in parallel (ctest -j) never race one build
dest = os.path.join(build, "md-python-" + os.path.splitext(os.path.basename(args.test))[0])
if subprocess.call([sys.executable, os.path.join(src, "pycffi", "sonine_build.py"), dest],
                   env=env) != 0:
    print("FAIL: the extension did not build")
    sys.exit(1)
env["PYTHONPATH"] = os.pathsep.join([dest] + [p for p in [env.get("PYTHONPATH")] if p])
env["SONINE_MD_TOOL"] = os.path.join(src, "tools", "sonine-md")
rc = subprocess.call([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", "-rs",
                      os.path.join(src, "tests", "md", args.test)], env=env, cwd=dest)
sys.exit(1 if rc == 5 else rc)
