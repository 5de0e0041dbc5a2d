"""cffi builder of the extension ``sonine._sonine`` (API mode, out of line).

The extension links the position-independent static library of the CMake build tree
(``<build>/lib/libsonine.a``) plus GSL, FFTW and OpenMP, so the installed module needs no
``libsonine.so`` at run time and keeps working when the build tree is removed.

Where things are found:
  SONINE_SOURCE_DIR  the project's source tree (default: the parent of this folder)
  SONINE_BUILD_DIR   its CMake build tree (default: <source>/build)

Run as a script, ``python3 sonine_build.py DIR`` builds a complete importable copy of the
package into DIR/sonine (Python files plus the compiled module) without pip; the ctest
registration uses this to test the current build tree.
"""
import os
import re
import shlex
import shutil
import subprocess
import sys

from cffi import FFI

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE_DIR = os.path.abspath(os.environ.get("SONINE_SOURCE_DIR") or os.path.join(HERE, ".."))
BUILD_DIR = os.path.abspath(os.environ.get("SONINE_BUILD_DIR") or os.path.join(SOURCE_DIR, "build"))
STATIC_LIB = os.path.join(BUILD_DIR, "lib", "libsonine.a")
SRC = os.path.join(HERE, "csrc")
PKG = os.path.join(HERE, "src", "sonine")


def _cdef():
    """The declarations cffi needs: our batch header without its preprocessor lines."""
    body = ""
    for name in ("cdef_dsmc.h", "sonine_py.h", "cdef_md.h", "cdef_spectrum.h", "cdef_closures.h",
                 "cdef_units.h", "sonine_py_spectrum.h"):
        with open(os.path.join(SRC, name), encoding="utf-8") as fh:
            body += "".join(line for line in fh
                            if not line.lstrip().startswith(("#include", "#ifndef", "#endif",
                                                              "#define SONINE_PY_H",
                                                              "#define SONINE_PY_SPECTRUM_H")))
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
"""


def _pkg_config_libs(packages):
    try:
        out = subprocess.run(["pkg-config", "--libs"] + packages, check=True,
                             capture_output=True, text=True).stdout
        return shlex.split(out)
    except (OSError, subprocess.CalledProcessError):
        return None


def _private_libs():
    """Link flags the static library needs: read from the build tree's sonine.pc, which CMake
    writes with the libraries (and OpenMP flag) it used; pkg-config resolves GSL and FFTW."""
    pc = os.path.join(BUILD_DIR, "sonine.pc")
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


def _check_build_tree():
    if not os.path.exists(STATIC_LIB):
        sys.exit(
            "sonine: the C library is not built: %s is missing.\n"
            "Build it first (cmake -S . -B build -DCMAKE_BUILD_TYPE=Release && "
            "cmake --build build -j2) or point SONINE_BUILD_DIR at the build tree." % STATIC_LIB)


def make_ffibuilder(relative_sources):
    """The FFI builder.  setuptools insists on source paths relative to setup.py, while
    FFI.compile() runs in its own temporary folder and needs them absolute."""
    _check_build_tree()
    link = _private_libs()
    source = os.path.join(SRC, "sonine_py.c")
    extra_sources = [os.path.join(SRC, "sonine_py_spectrum.c")]
    extra_sources += [os.path.join(SRC, f) for f in ("sonine_py_closures.c", "sonine_py_units.c")]
    builder = FFI()
    builder.cdef(_cdef())
    builder.set_source(
        "sonine._sonine",
        '#include <gsl/gsl_errno.h>\n#include "sonine.h"\n#include "sonine_py.h"\n'
        '#include "sonine_py_spectrum.h"\n'
        '#include "sonine_py_units.h"\n',
        sources=[os.path.relpath(f, HERE) if relative_sources else f
                 for f in [source] + extra_sources],
        include_dirs=[SRC, os.path.join(SOURCE_DIR, "include"), os.path.join(BUILD_DIR, "include")],
        extra_compile_args=["-std=c11", "-O2"],
        # A rebuilt library must relink the module even when the generated C file is unchanged.
        depends=[STATIC_LIB, os.path.join(SRC, "sonine_py.h"), os.path.join(SRC, "cdef_dsmc.h")]
        + [os.path.join(SRC, f) for f in ("cdef_spectrum.h", "sonine_py_spectrum.h",
                                          "sonine_py_internal.h")]
        + [os.path.join(SRC, f) for f in ("cdef_closures.h", "sonine_py_closures.h", "cdef_units.h",
                                          "sonine_py_units.h")]
        + [os.path.join(SOURCE_DIR, "include", h)
           for h in sorted(os.listdir(os.path.join(SOURCE_DIR, "include"))) if h.endswith(".h")],
        extra_objects=[STATIC_LIB],
        extra_link_args=[a for a in link if not a.startswith("-l")],
        libraries=[a[2:] for a in link if a.startswith("-l")],
    )
    return builder


# What setup.py's cffi_modules picks up (setuptools runs with setup.py's folder as cwd).
ffibuilder = make_ffibuilder(relative_sources=True) if __name__ != "__main__" else None


def build_into(dest):
    """Importable copy of the package in dest/sonine, compiled against the current build tree."""
    dest = os.path.abspath(dest)
    pkg = os.path.join(dest, "sonine")
    os.makedirs(pkg, exist_ok=True)
    for name in os.listdir(PKG):
        if name.endswith(".py"):
            shutil.copy2(os.path.join(PKG, name), os.path.join(pkg, name))
    tmp = os.path.join(dest, "cffi-tmp")
    os.makedirs(tmp, exist_ok=True)
    so = make_ffibuilder(relative_sources=False).compile(tmpdir=tmp, verbose=False)
    for old in os.listdir(pkg):
        if old.startswith("_sonine.") and old.endswith(".so"):
            os.remove(os.path.join(pkg, old))
    shutil.copy2(so, os.path.join(pkg, os.path.basename(so)))
    return pkg


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: python3 sonine_build.py DEST_DIR")
    print(build_into(sys.argv[1]))
