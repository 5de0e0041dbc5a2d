"""cffi builder of the extension ``sonine._sonine`` (API mode, out of line).

The extension is linked with libsonine in one of three ways:

``bundled`` (the default)
    libsonine is compiled here, from the C sources, by the project's own CMake build
    (``CMakeLists.txt`` + ``lib/``), configured with the tools and tests off, into a private
    build folder; its position-independent static library ``libsonine.a`` is linked into the
    module together with GSL, FFTW and OpenMP.  The C sources are those of the project tree
    (the parent of this folder) or, in an sdist, the copy vendored in ``libsonine-src/``.
    CMake is the system's when it is recent enough, otherwise PyPI's ``cmake`` (the build
    backend in ``_build_backend/`` asks for it only then).
``SONINE_BUILD_DIR=DIR``
    the static library of an existing CMake build tree (``DIR/lib/libsonine.a``) is linked
    instead; nothing is compiled but the module.
``SONINE_USE_PKG_CONFIG=1``
    an installed libsonine found by ``pkg-config sonine`` (``PKG_CONFIG_PATH`` as usual) is
    linked dynamically, with a run path to its folder unless that is a system folder or
    ``SONINE_RPATH=0`` (a distribution package built against a staged DESTDIR tree).

In the first two cases the module needs no ``libsonine.so`` at run time.
``SONINE_SOURCE_DIR`` names the C sources explicitly.

Run as a script, ``python3 sonine_build.py DIR`` builds a complete importable copy of the
package into DIR/sonine (Python files plus the compiled module) without pip; the ctest
registration uses this (with SONINE_BUILD_DIR) to test the current build tree.
"""
import os
import re
import shlex
import shutil
import subprocess
import sys

from cffi import FFI

HERE = os.path.dirname(os.path.abspath(__file__))
SRC = os.path.join(HERE, "csrc")
PKG = os.path.join(HERE, "src", "sonine")
# Name of the vendored C sources inside an sdist, and what is vendored (setup.py copies them).
VENDORED = "libsonine-src"
VENDORED_ITEMS = ("CMakeLists.txt", "cmake", "include", "lib")
CMAKE_MIN = (3, 18)


def _is_c_tree(path):
    return all(os.path.exists(os.path.join(path, item)) for item in VENDORED_ITEMS)


def c_source_dir():
    """The C sources: SONINE_SOURCE_DIR, the project tree around this folder, or the sdist's
    vendored copy."""
    env = os.environ.get("SONINE_SOURCE_DIR")
    candidates = [env] if env else [os.path.join(HERE, ".."), os.path.join(HERE, VENDORED)]
    for cand in candidates:
        if _is_c_tree(cand):
            return os.path.abspath(cand)
    sys.exit("sonine: the C sources of libsonine were not found (looked in %s; each needs %s)"
             % (", ".join(os.path.abspath(c) for c in candidates), ", ".join(VENDORED_ITEMS)))


def mode():
    """How libsonine is linked: "pkg-config", "build-dir" or "bundled"."""
    if os.environ.get("SONINE_USE_PKG_CONFIG", "") not in ("", "0"):
        return "pkg-config"
    if os.environ.get("SONINE_BUILD_DIR"):
        return "build-dir"
    return "bundled"


def _cdef():
    """The declarations cffi needs: our batch header without its preprocessor lines."""
    body = ""
    for name in ("cdef_dsmc.h", "cdef_params.h", "cdef_converge.h", "sonine_py.h",
                 "cdef_spectrum.h", "cdef_closures.h", "cdef_units.h", "sonine_py_spectrum.h",
                 "cdef_model.h", "cdef_scale.h", "sonine_py_scale.h", "sonine_py_units.h",
                 "cdef_dsmcspec.h", "cdef_md.h"):
        with open(os.path.join(SRC, name), encoding="utf-8") as fh:
            body += "".join(line for line in fh
                            if not line.lstrip().startswith(("#include", "#ifndef", "#endif",
                                                              "#define SONINE_PY_H",
                                                              "#define SONINE_PY_SPECTRUM_H",
                                                              "#define SONINE_PY_UNITS_H",
                                                              "#define SONINE_PY_SCALE_H")))
    return body + """
const char *sonine_strerror(int status);
#define SONINE_SUCCESS ...
#define SONINE_EINVAL ...
#define SONINE_EDOM ...
#define SONINE_ENONFINITE ...
#define SONINE_EDIM ...
#define SONINE_ECLOSURE ...
#define SONINE_ENOROOT ...
#define SONINE_EMAXITER ...
#define SONINE_ESING ...
#define SONINE_ELOSS ...
#define SONINE_ENOMEM ...
#define SONINE_ENOSTEADY ...
#define SONINE_ENOCONV ...
#define SONINE_EINTR ...
#define SONINE_ESANITY ...
#define SONINE_REFERENCE_PAPER ...
#define SONINE_REFERENCE_FULL ...
#define SONINE_REFERENCE_PMAX ...
const char *sonine_version(void);
typedef void gsl_error_handler_t(const char *reason, const char *file, int line, int gsl_errno);
gsl_error_handler_t *gsl_set_error_handler_off(void);
double gsl_cdf_tdist_Q(double x, double nu);
double gsl_cdf_tdist_Qinv(double Q, double nu);
"""



def _pkg_config(args):
    try:
        out = subprocess.run(["pkg-config"] + args, check=True, capture_output=True,
                             text=True).stdout
        return shlex.split(out)
    except (OSError, subprocess.CalledProcessError):
        return None


def _pkg_config_libs(packages):
    return _pkg_config(["--libs"] + packages)


def _private_libs(build_dir):
    """Link flags the static library needs: read from the build tree's sonine.pc, which CMake
    writes with the libraries (and OpenMP flag) it used; pkg-config resolves GSL and FFTW."""
    pc = os.path.join(build_dir, "sonine.pc")
    private, requires = ["-lm", "-lpthread"], ["gsl", "fftw3"]
    if os.path.exists(pc):
        with open(pc, encoding="utf-8") as fh:
            text = fh.read()
        m = re.search(r"^Libs\.private:(.*)$", text, re.M)
        if m:
            private = shlex.split(m.group(1))
        m = re.search(r"^Requires\.private:(.*)$", text, re.M)
        if m:
            requires = m.group(1).replace(",", " ").split()
    deps = _pkg_config_libs(requires)
    if deps is None:  # no pkg-config: Debian's names
        deps = ["-lgsl", "-lgslcblas", "-lfftw3"]
    return deps + private


def cmake_command():
    """A cmake of at least CMAKE_MIN: the one on PATH, else PyPI's cmake module."""
    found = []
    exe = shutil.which("cmake")
    if exe:
        found.append(exe)
    try:
        import cmake as _pypi_cmake  # PyPI's cmake, when the build backend installed it
        found.append(os.path.join(_pypi_cmake.CMAKE_BIN_DIR, "cmake"))
    except ImportError:
        pass
    for exe in found:
        try:
            out = subprocess.run([exe, "--version"], check=True, capture_output=True,
                                 text=True).stdout
        except (OSError, subprocess.CalledProcessError):
            continue
        m = re.search(r"version (\d+)\.(\d+)", out)
        if m and (int(m.group(1)), int(m.group(2))) >= CMAKE_MIN:
            return exe
    return None


def build_bundled(build_dir):
    """Configure and build libsonine's static library from the C sources into build_dir."""
    cmake = cmake_command()
    if cmake is None:
        sys.exit("sonine: CMake >= %d.%d is needed to compile libsonine (python3 -m pip install "
                 "cmake, or the system's package)" % CMAKE_MIN)
    source = c_source_dir()
    configure = [cmake, "-S", source, "-B", build_dir, "-DCMAKE_BUILD_TYPE=Release",
                 "-DBUILD_TESTING=OFF", "-DSONINE_BUILD_TOOLS=OFF", "-DSONINE_SANITIZE=OFF"]
    jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL") or str(min(os.cpu_count() or 1, 4))
    build = [cmake, "--build", build_dir, "--target", "sonine_static", "--parallel", jobs]
    for cmd in (configure, build):
        print("sonine:", " ".join(shlex.quote(c) for c in cmd), flush=True)
        if subprocess.call(cmd) != 0:
            sys.exit("sonine: building libsonine failed (%s)" % " ".join(cmd[:2]))
    return build_dir


def link_options(bundled_build_dir=None):
    """Compiler and linker arguments of the extension for the selected mode; in the bundled
    mode this compiles libsonine first (into bundled_build_dir)."""
    how = mode()
    if how == "pkg-config":
        cflags = _pkg_config(["--cflags", "sonine", "gsl"])
        libs = _pkg_config(["--libs", "sonine", "gsl"])
        if cflags is None or libs is None or "-lsonine" not in libs:
            sys.exit("sonine: SONINE_USE_PKG_CONFIG is set but `pkg-config --libs sonine` "
                     "fails: install libsonine and set PKG_CONFIG_PATH to its pkgconfig folder")
        libdirs = [a[2:] for a in libs if a.startswith("-L")]
        system = ("/usr/lib", "/usr/lib64", "/lib", "/lib64", "/usr/local/lib")
        rpath = [] if os.environ.get("SONINE_RPATH") == "0" else [d for d in libdirs
                 if not (os.path.realpath(d) in system
                         or re.match(r"^/(usr/)?lib/[^/]+-linux-gnu[^/]*$", os.path.realpath(d)))]
        return dict(include_dirs=[a[2:] for a in cflags if a.startswith("-I")],
                    extra_compile_args=[a for a in cflags if not a.startswith("-I")],
                    library_dirs=libdirs,
                    libraries=[a[2:] for a in libs if a.startswith("-l")],
                    runtime_library_dirs=rpath,
                    extra_objects=[], extra_link_args=[], depends=[])
    if how == "build-dir":
        build_dir = os.path.abspath(os.environ["SONINE_BUILD_DIR"])
    else:
        build_dir = build_bundled(os.path.abspath(bundled_build_dir))
    static_lib = os.path.join(build_dir, "lib", "libsonine.a")
    if not os.path.exists(static_lib):
        sys.exit(
            "sonine: the C library is not built: %s is missing.\n"
            "Build it first (cmake -S . -B build -DCMAKE_BUILD_TYPE=Release && "
            "cmake --build build -j2), point SONINE_BUILD_DIR at a build tree, or unset "
            "SONINE_BUILD_DIR to let the package compile libsonine itself." % static_lib)
    source = c_source_dir()
    link = _private_libs(build_dir)
    include = os.path.join(source, "include")
    return dict(include_dirs=[include, os.path.join(build_dir, "include")],
                extra_compile_args=[], library_dirs=[], runtime_library_dirs=[],
                extra_objects=[static_lib],
                extra_link_args=[a for a in link if not a.startswith("-l")],
                libraries=[a[2:] for a in link if a.startswith("-l")],
                # A rebuilt library must relink the module even when the generated C file is
                # unchanged.
                depends=[static_lib] + [os.path.join(include, h) for h in
                                        sorted(os.listdir(include)) if h.endswith(".h")])


def apply_link_options(ext, opts):
    """Add the options of link_options() to a setuptools Extension."""
    for key, values in opts.items():
        setattr(ext, key, list(getattr(ext, key, None) or []) + list(values))


def make_ffibuilder(relative_sources, opts=None):
    """The FFI builder.  setuptools insists on source paths relative to setup.py, while
    FFI.compile() runs in its own temporary folder and needs them absolute.  Under setuptools
    opts is None: setup.py's build_ext adds the link options (and compiles libsonine) only
    when the extension is built, so that making an sdist compiles nothing."""
    source = os.path.join(SRC, "sonine_py.c")
    extra_sources = [os.path.join(SRC, "sonine_py_spectrum.c")]
    extra_sources += [os.path.join(SRC, f) for f in ("sonine_py_closures.c", "sonine_py_units.c")]
    # Every csrc/*.c is compiled in, listed above or not (each once).
    extra_sources = sorted(set(extra_sources) | {os.path.join(SRC, f) for f in os.listdir(SRC)
                                                 if f.endswith(".c")} - {source})
    opts = dict(opts or {})
    builder = FFI()
    builder.cdef(_cdef())
    builder.set_source(
        "sonine._sonine",
        '#include <gsl/gsl_errno.h>\n#include <gsl/gsl_cdf.h>\n#include "sonine.h"\n'
        '#include "sonine_py.h"\n'
        '#include "sonine_py_spectrum.h"\n'
        '#include "sonine_py_units.h"\n'
        '#include "sonine_py_scale.h"\n'
        '#include "sonine_py_dsmcspec.h"\n',
        sources=[os.path.relpath(f, HERE) if relative_sources else f
                 for f in [source] + extra_sources],
        include_dirs=[SRC] + opts.pop("include_dirs", []),
        extra_compile_args=["-std=c11", "-O2"] + opts.pop("extra_compile_args", []),
        depends=[os.path.join(SRC, h) for h in sorted(os.listdir(SRC)) if h.endswith(".h")]
        + opts.pop("depends", []),
        **opts)
    return builder


# What setup.py's cffi_modules picks up (setuptools runs with setup.py's folder as cwd).
ffibuilder = make_ffibuilder(relative_sources=True) if __name__ != "__main__" else None


def build_into(dest):
    """Importable copy of the package in dest/sonine, compiled with link_options() (in the
    bundled mode libsonine is compiled into dest/libsonine-build)."""
    dest = os.path.abspath(dest)
    pkg = os.path.join(dest, "sonine")
    os.makedirs(pkg, exist_ok=True)
    for root, _, names in os.walk(PKG):        # the package and its subpackages (sonine.md)
        if "__pycache__" in root:
            continue
        out = os.path.join(pkg, os.path.relpath(root, PKG))
        os.makedirs(out, exist_ok=True)
        for name in names:
            if name.endswith(".py") or name == "py.typed":
                shutil.copy2(os.path.join(root, name), os.path.join(out, name))
    tmp = os.path.join(dest, "cffi-tmp")
    os.makedirs(tmp, exist_ok=True)
    opts = link_options(os.path.join(dest, "libsonine-build"))
    so = make_ffibuilder(relative_sources=False, opts=opts).compile(tmpdir=tmp, verbose=False)
    for old in os.listdir(pkg):
        if old.startswith("_sonine.") and old.endswith(".so"):
            os.remove(os.path.join(pkg, old))
    shutil.copy2(so, os.path.join(pkg, os.path.basename(so)))
    return pkg


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: python3 sonine_build.py DEST_DIR")
    print(build_into(sys.argv[1]))
