#!/bin/bash
# The API reference: C from the public headers (Doxygen, docs/api/Doxyfile), Python from the
# package's docstrings (pdoc).  Fails on any Doxygen warning (an undocumented function, type,
# field, enumerator or macro included), on any pdoc warning, and on a public Python name
# without a docstring.
#   docs/api/build.sh SOURCE_DIR BUILD_DIR [--c-only]
# Output: BUILD_DIR/docs/api/c/index.html and BUILD_DIR/docs/api/python/index.html.
# The Python part needs the build tree's static library (it builds the extension from it,
# as ctest does) and installs pdoc from PyPI into a virtual environment under BUILD_DIR.
set -euo pipefail
src=$(cd "$1" && pwd) build=$(cd "$2" && pwd) only=${3:-}
out=$build/docs/api
python=${SONINE_PYTHON:-python3}
mkdir -p "$out"

version=$(sed -n 's/^#define SONINE_VERSION_STRING "\(.*\)".*/\1/p' "$build/include/sonine_version.h")
echo "== C reference (Doxygen) -> $out/c"
rm -rf "$out/c"
SONINE_VERSION=$version SONINE_DOCS_OUT=$out SONINE_SOURCE_DIR=$src SONINE_BUILD_DIR=$build \
  SONINE_PYTHON=$python doxygen "$src/docs/api/Doxyfile" || {
  echo "FAIL: Doxygen warnings:" >&2; cat "$out/doxygen-warnings.txt" >&2; exit 1; }
if [ -s "$out/doxygen-warnings.txt" ]; then
  echo "FAIL: Doxygen warnings:" >&2; cat "$out/doxygen-warnings.txt" >&2; exit 1
fi
[ "$only" = "--c-only" ] && exit 0

echo "== Python reference (pdoc) -> $out/python"
venv=$build/docs/venv
[ -x "$venv/bin/python" ] || "$python" -m venv --system-site-packages "$venv"
"$venv/bin/python" -c 'import pdoc' 2>/dev/null || "$venv/bin/python" -m pip install -q "pdoc>=14"
SONINE_SOURCE_DIR=$src SONINE_BUILD_DIR=$build "$venv/bin/python" "$src/pycffi/sonine_build.py" \
  "$build/docs/python" >/dev/null
rm -rf "$out/python"
export PYTHONPATH=$build/docs/python PYTHONDONTWRITEBYTECODE=1
"$venv/bin/python" - "$build/docs/python" <<'PY'
import inspect, os, sys
import sonine
assert os.path.dirname(os.path.abspath(sonine.__file__)) == os.path.join(sys.argv[1], "sonine"), sonine.__file__
missing = [n for n in sonine.__all__ if not n.startswith("__")
           and (inspect.isroutine(getattr(sonine, n)) or inspect.isclass(getattr(sonine, n)))
           and not (inspect.getdoc(getattr(sonine, n)) or "").strip()]
if missing:
    sys.exit("FAIL: public names without a docstring: " + ", ".join(missing))
print("%d public names, all documented" % len(sonine.__all__))
PY
"$venv/bin/python" -W error::UserWarning -m pdoc --no-show-source -o "$out/python" sonine
echo "== API reference in $out/c/index.html and $out/python/index.html"
