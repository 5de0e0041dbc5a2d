"""ctest driver of the Python packaging test: the package as a user gets it.

1. `python -m build` makes an sdist and a wheel of pycffi/ (the wheel is built from the sdist,
   so the sdist's vendored C sources compile libsonine; no build tree is used).
2. The sdist holds every lib/**/*.c of the source tree, the headers and the CMake files.
3. Each of the sdist and the wheel is installed, with its test extras, into a fresh virtual
   environment, and the package's tests (pycffi/tests, copied into a folder outside the
   source tree) run against that installed copy.
4. The sdist is installed once more with SONINE_USE_PKG_CONFIG=1 against libsonine installed
   from this build tree (cmake --install --prefix), and the physics and error tests run
   again; the extension must load that libsonine.so.

Python packages come from a wheelhouse in the work folder, filled from the package index on
the first run (pip download) and reused offline afterwards; if the index cannot be reached on
that first run the test is reported as skipped (77).

usage: run_packaging.py --source SRC --build BUILD [--cmake CMAKE] [--work DIR]
"""
import argparse
import glob
import json
import os
import re
import shutil
import subprocess
import sys
import tarfile

SKIP = 77
ap = argparse.ArgumentParser()
ap.add_argument("--source", required=True)
ap.add_argument("--build", required=True)
ap.add_argument("--work")
ap.add_argument("--cmake", default="cmake")
args = ap.parse_args()
src, build = os.path.abspath(args.source), os.path.abspath(args.build)
work = os.path.abspath(args.work or os.path.join(build, "python-packaging"))
pycffi = os.path.join(src, "pycffi")
wheelhouse = os.path.join(work, "wheelhouse")


def fail(msg):
    print("FAIL:", msg, flush=True)
    sys.exit(1)


def step(msg):
    print("==", msg, flush=True)


def run(cmd, env=None, cwd=None, check=True):
    print("$", " ".join(cmd), flush=True)
    rc = subprocess.call(cmd, env=env, cwd=cwd)
    if check and rc != 0:
        fail("%s exited with %d" % (cmd[0] if len(cmd) < 3 else " ".join(cmd[:3]), rc))
    return rc


def requirements():
    """Every distribution the test installs: build requirements, dependencies, test extras,
    and the build front end."""
    import tomllib  # Python >= 3.11; the caller checks
    with open(os.path.join(pycffi, "pyproject.toml"), "rb") as fh:
        meta = tomllib.load(fh)
    reqs = list(meta["build-system"]["requires"]) + list(meta["project"]["dependencies"])
    reqs += list(meta["project"]["optional-dependencies"].get("test", []))
    return sorted(set(reqs + ["build", "wheel", "setuptools>=61"]))


# A clean environment: nothing of the calling build or of the outer Python leaks in.
base_env = {k: v for k, v in os.environ.items()
            if not k.startswith(("SONINE_", "PIP_", "PYTHON", "VIRTUAL_ENV", "CONDA"))}
base_env["PYTHONNOUSERSITE"] = "1"
base_env["PYTHONDONTWRITEBYTECODE"] = "1"
offline = dict(base_env, PIP_NO_INDEX="1", PIP_FIND_LINKS=wheelhouse,
               PIP_DISABLE_PIP_VERSION_CHECK="1")

if sys.version_info < (3, 11):
    print("SKIP: the packaging test reads pyproject.toml with tomllib (Python >= 3.11)")
    sys.exit(SKIP)
for tool in ("pkg-config",):
    if shutil.which(tool) is None:
        print("SKIP: %s is not installed" % tool)
        sys.exit(SKIP)

# ---- work folder: everything but the wheelhouse is recreated ----
if not work.endswith("python-packaging"):
    fail("refusing to use unexpected work folder %s" % work)
os.makedirs(work, exist_ok=True)
for name in os.listdir(work):
    if name != "wheelhouse":
        path = os.path.join(work, name)
        shutil.rmtree(path) if os.path.isdir(path) and not os.path.islink(path) else os.remove(path)

step("wheelhouse of the Python requirements")
reqs = requirements()
marker = os.path.join(wheelhouse, "requirements.json")
have = None
if os.path.exists(marker):
    with open(marker, encoding="utf-8") as fh:
        have = json.load(fh)
if have != reqs:
    os.makedirs(wheelhouse, exist_ok=True)
    env = dict(base_env)
    env.pop("PIP_FIND_LINKS", None)
    rc = run([sys.executable, "-m", "pip", "download", "--only-binary=:all:", "-q", "-d",
              wheelhouse] + reqs, env=env, check=False)
    if rc != 0:
        print("SKIP: could not fetch %s from the package index (needed once)" % ", ".join(reqs))
        sys.exit(SKIP)
    with open(marker, "w", encoding="utf-8") as fh:
        json.dump(reqs, fh)


def venv(name):
    path = os.path.join(work, name)
    run([sys.executable, "-m", "venv", path], env=base_env)
    return os.path.join(path, "bin", "python")


step("python -m build: sdist, then the wheel from the sdist")
tools_py = venv("venv-build")
run([tools_py, "-m", "pip", "install", "-q", "build"], env=offline)
dist = os.path.join(work, "dist")
run([tools_py, "-m", "build", "--outdir", dist, pycffi], env=offline, cwd=work)
sdists = glob.glob(os.path.join(dist, "sonine-*.tar.gz"))
wheels = glob.glob(os.path.join(dist, "sonine-*.whl"))
if len(sdists) != 1 or len(wheels) != 1:
    fail("expected one sdist and one wheel in %s, found %s" % (dist, os.listdir(dist)))
sdist, wheel = sdists[0], wheels[0]

step("the sdist vendors every C source of the library")
with tarfile.open(sdist) as tf:
    names = tf.getnames()
top = names[0].split("/")[0]
vendored = {n[len(top) + 1:] for n in names if n.startswith(top + "/libsonine-src/")}
want = set()
for root, _, files in os.walk(os.path.join(src, "lib")):
    for f in files:
        if f.endswith((".c", ".h")):
            want.add(os.path.relpath(os.path.join(root, f), src))
want |= {os.path.join("include", h) for h in os.listdir(os.path.join(src, "include"))}
want |= {"CMakeLists.txt", "lib/CMakeLists.txt"}
missing = sorted(w for w in want if "libsonine-src/" + w not in vendored)
if missing:
    fail("the sdist lacks %s" % ", ".join(missing))
if not any(n.startswith(top + "/tests/test_") for n in names):
    fail("the sdist lacks the package's tests")
print("%d C source files and headers vendored" % len(want))


def run_tests(py, label, extra_env=None, only=None):
    """The package's tests (or the files named in only) against the copy installed in the
    venv of py, from a folder that holds nothing but the tests."""
    where = os.path.join(work, "run-" + label)
    shutil.copytree(os.path.join(pycffi, "tests"), os.path.join(where, "tests"),
                    ignore=shutil.ignore_patterns("__pycache__", ".hypothesis"))
    site = subprocess.run([py, "-c", "import sysconfig; print(sysconfig.get_path('platlib'))"],
                          check=True, capture_output=True, text=True).stdout.strip()
    env = dict(base_env, **(extra_env or {}))
    env["SONINE_EXPECT_PACKAGE_DIR"] = os.path.join(site, "sonine")
    env["SONINE_SOURCE_DIR"] = where          # no source tree for the tests to find
    env["SONINE_BUILD_DIR"] = build           # the built tools, for the tool comparisons
    env["HYPOTHESIS_STORAGE_DIRECTORY"] = os.path.join(where, ".hypothesis")
    paths = [os.path.join("tests", f) for f in only] if only else ["tests"]
    rc = run([py, "-m", "pytest", "-q", "-p", "no:cacheprovider", "-rs"] + paths,
             env=env, cwd=where, check=False)
    if rc != 0:
        fail("the package's tests failed for the %s install (pytest exit %d)" % (label, rc))
    return os.path.join(site, "sonine")


step("install the sdist into a fresh venv (compiles libsonine) and run the tests")
py = venv("venv-sdist")
run([py, "-m", "pip", "install", "-q", sdist + "[test]"], env=offline, cwd=work)
run_tests(py, "sdist")

step("install the wheel into a fresh venv and run the tests")
py = venv("venv-wheel")
run([py, "-m", "pip", "install", "-q", wheel + "[test]"], env=offline, cwd=work)
pkg = run_tests(py, "wheel")
for so in glob.glob(os.path.join(pkg, "_sonine*.so")):
    deps = subprocess.run(["ldd", so], capture_output=True, text=True).stdout
    if "libsonine" in deps:
        fail("the wheel's extension loads a shared libsonine:\n" + deps)

step("SONINE_USE_PKG_CONFIG=1: the sdist against libsonine installed from this build tree")
prefix = os.path.join(work, "prefix")
run([args.cmake, "--install", build, "--prefix", prefix], env=base_env)
pcdir = [os.path.dirname(p) for p in glob.glob(os.path.join(prefix, "**", "sonine.pc"),
                                                recursive=True)]
if not pcdir:
    fail("no sonine.pc installed under %s" % prefix)
py = venv("venv-pkgconfig")
env = dict(offline, SONINE_USE_PKG_CONFIG="1", PKG_CONFIG_PATH=pcdir[0])
run([py, "-m", "pip", "install", "-q", "--no-cache-dir", sdist + "[test]"], env=env, cwd=work)
# The same extension code as above, linked differently: the physics and the error paths
# show that it calls the right library (the whole suite ran twice already).
pkg = run_tests(py, "pkgconfig", only=["test_physics.py", "test_errors.py"])
sos = glob.glob(os.path.join(pkg, "_sonine*.so"))
deps = subprocess.run(["ldd"] + sos, capture_output=True, text=True).stdout if sos else ""
if not re.search(r"libsonine\.so\S* => %s/" % re.escape(prefix), deps):
    fail("the pkg-config build does not load %s's libsonine.so:\n%s" % (prefix, deps))

step("all packaging checks passed")
