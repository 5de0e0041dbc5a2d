#!/bin/bash
# Installed-library test: a relocated install (configured for one prefix, installed into
# another, then moved), its files, SONAME and DESTDIR staging, and the example built against
# it through pkg-config (shared, static) and find_package(sonine 0.1).  Arguments: source dir,
# work dir (wiped and recreated; it must be a scratch directory), in-tree example binary,
# in-tree sonine-converge, C compiler, cmake, consumer project dir, build type (that of the
# calling build, so that the installed library is compiled like the in-tree one; the
# sanitizers are left out).  Nothing outside the work dir is written.
set -euo pipefail
src=$1 work=$2 example_tree=$3 converge_tree=$4 cc=$5 cmake=$6 consumer=$7 build_type=${8:-Release}

case "$work" in
  */install-test) ;;
  *) echo "refusing to wipe unexpected work dir $work" >&2; exit 1 ;;
esac
rm -rf "$work"
mkdir -p "$work"
prefix=$work/prefix
log=$work/log.txt
fail() { echo "FAIL: $*" >&2; echo "--- last lines of $log:" >&2; tail -n 30 "$log" >&2 || true; exit 1; }
step() { echo "== $*"; }

# Configured for one prefix, installed into another with `cmake --install --prefix`, then the
# whole tree moved: everything below must work from where the files are, not from where the
# build was told they would go.
configured=$work/configured-prefix
staging=$work/staging
step "configure for $configured, install with --prefix $staging, move it to $prefix"
"$cmake" -S "$src" -B "$work/build" -DCMAKE_BUILD_TYPE="$build_type" -DBUILD_TESTING=OFF \
  -DSONINE_SANITIZE=OFF -DCMAKE_C_COMPILER="$cc" -DCMAKE_INSTALL_PREFIX="$configured" >>"$log" 2>&1 \
  || fail "configure"
"$cmake" --build "$work/build" -j2 >>"$log" 2>&1 || fail "build"
"$cmake" --install "$work/build" --prefix "$staging" >>"$log" 2>&1 || fail "install --prefix"
[ ! -e "$configured" ] || fail "install --prefix wrote into the configured prefix $configured"
mv "$staging" "$prefix"

step "no installed file names the build, source or a prefix"
# Text files (pkg-config, CMake package, headers) and the ELF run paths.
while IFS= read -r f; do
  if grep -Iq . "$f" 2>/dev/null; then
    if grep -qF -e "$work" -e "$src" "$f"; then fail "$f names a build-time path: $(grep -F -e "$work" -e "$src" "$f" | head -n 2)"; fi
  elif readelf -h "$f" >/dev/null 2>&1; then
    rp=$(readelf -d "$f" | grep -E 'RPATH|RUNPATH' || true)
    case "$rp" in *"$work"*|*"$src"*) fail "$f has a build-time run path: $rp" ;; esac
  fi
done < <(find "$prefix" -type f)

step "bin/ holds the user tools only; the benchmarks stay in the build tree"
ls "$work/build/tools"/sonine-bench* >/dev/null 2>&1 || fail "no benchmark was built"
for f in "$prefix"/bin/*; do
  case "$(basename "$f")" in
    sonine-bench*) fail "benchmark $(basename "$f") installed into bin/" ;;
    sonine-*) ;;
    *) fail "unexpected file $(basename "$f") in bin/" ;;
  esac
done
[ -x "$prefix/bin/sonine-converge" ] && [ -x "$prefix/bin/sonine-dsmc" ] || fail "user tools missing from bin/"

step "shared library: SONAME, symbolic links, version header"
so=$(find "$prefix" -name 'libsonine.so.*.*.*' | head -n 1)
[ -n "$so" ] || fail "libsonine.so.MAJOR.MINOR.PATCH not installed"
soname=$(readelf -d "$so" | sed -n 's/.*Library soname: \[\(.*\)\]/\1/p')
[ "$soname" = "libsonine.so.0" ] || fail "SONAME is '$soname', expected libsonine.so.0"
[ -L "$(dirname "$so")/$soname" ] && [ -L "$(dirname "$so")/libsonine.so" ] || fail "SONAME or development link missing"
vh=$(find "$prefix" -name sonine_version.h | head -n 1)
for part in MAJOR MINOR PATCH; do
  grep -Eq "^#define SONINE_VERSION_$part [0-9]+( |$)" "$vh" || fail "sonine_version.h lacks SONINE_VERSION_$part"
done

step "DESTDIR staging (as a distribution package build does it)"
rm -f "$work/build/install_manifest.txt"
DESTDIR="$work/destdir" "$cmake" --install "$work/build" >>"$log" 2>&1 || fail "DESTDIR install"
[ ! -e "$configured" ] || fail "DESTDIR install wrote outside DESTDIR"
[ -f "$work/build/install_manifest.txt" ] || fail "no install manifest"
while IFS= read -r f; do
  # (the manifest names the final paths, without DESTDIR)
  case "$f" in "$configured"/*) ;; *) fail "DESTDIR install put $f outside the prefix" ;; esac
  [ -e "$work/destdir$f" ] || [ -L "$work/destdir$f" ] || fail "manifest lists $f, missing under DESTDIR"
done <"$work/build/install_manifest.txt"
n_dest=$(cd "$work/destdir$configured" && find . \( -type f -o -type l \) | sort)
n_pref=$(cd "$prefix" && find . \( -type f -o -type l \) | sort)
[ "$n_dest" = "$n_pref" ] || fail "DESTDIR and --prefix installs hold different files"

# The reference output: the in-tree build of the same example.
"$example_tree" >"$work/expected.txt" || fail "in-tree example"
grep -q '^D\*\[2\]' "$work/expected.txt" || fail "in-tree example printed no D*[2]"

pc=$(find "$prefix" -name sonine.pc | head -n 1)
[ -n "$pc" ] || fail "sonine.pc not installed"
libdir=$(dirname "$(dirname "$pc")")

# Run the out-of-tree programs with no library path from the environment: they must find the
# installed library by themselves (RPATH), not the build tree's.
run_clean() { env -u LD_LIBRARY_PATH "$@"; }
uses_prefix_lib() {
  local line so
  line=$(run_clean ldd "$1" | grep libsonine || true)
  so=$(awk '{print $3}' <<<"$line")
  [ -z "$line" ] || case "$so" in "$prefix"/*) ;; *) fail "$1: ldd says '$line', not the installed library" ;; esac
}

step "pkg-config: shared"
export PKG_CONFIG_PATH="$libdir/pkgconfig"
flags=$(pkg-config --cflags --libs sonine) || fail "pkg-config --cflags --libs sonine"
pc_libdir=$(pkg-config --variable=libdir sonine)
# sonine.pc says ${pcfiledir}/../..: compare the directories, not the spellings.
[ "$(realpath "$pc_libdir")" = "$(realpath "$libdir")" ] || fail "sonine.pc libdir $pc_libdir, installed in $libdir"
pc_libdir=$(realpath "$pc_libdir")
# shellcheck disable=SC2086  # the flags are a word list
"$cc" -std=c11 -Wall -o "$work/example_pc" "$src/examples/state_and_transport.c" $flags \
  -Wl,-rpath,"$pc_libdir" >>"$log" 2>&1 || fail "compile with pkg-config ($flags)"
uses_prefix_lib "$work/example_pc"
run_clean "$work/example_pc" >"$work/pc.txt" || fail "pkg-config example run"
diff -u "$work/expected.txt" "$work/pc.txt" || fail "pkg-config example differs"

step "pkg-config: static (Libs.private, Requires.private)"
static_libs=$(pkg-config --static --libs sonine) || fail "pkg-config --static"
static_libs=${static_libs/-lsonine/-Wl,-Bstatic -lsonine -Wl,-Bdynamic}
# shellcheck disable=SC2086
"$cc" -std=c11 -Wall -o "$work/example_pc_static" "$src/examples/state_and_transport.c" \
  $(pkg-config --cflags sonine) $static_libs >>"$log" 2>&1 || fail "static link ($static_libs)"
# (ldd output is captured first: grep -q closing the pipe early would fail under pipefail)
deps=$(run_clean ldd "$work/example_pc_static")
if grep -q libsonine <<<"$deps"; then
  fail "static example still loads libsonine.so"
fi
run_clean "$work/example_pc_static" >"$work/pc_static.txt" || fail "static example run"
diff -u "$work/expected.txt" "$work/pc_static.txt" || fail "static pkg-config example differs"
unset PKG_CONFIG_PATH

step "CMake package: find_package(sonine), sonine::sonine and sonine::sonine_static"
"$cmake" -S "$consumer" -B "$work/consumer" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_C_COMPILER="$cc" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF \
  -DEXAMPLE_SOURCE="$src/examples/state_and_transport.c" >>"$log" 2>&1 || fail "consumer configure"
grep -q "sonine package: $prefix/" "$log" || fail "find_package found sonine outside $prefix"
"$cmake" --build "$work/consumer" -j2 >>"$log" 2>&1 || fail "consumer build"
for kind in shared static; do
  exe=$work/consumer/example_$kind
  uses_prefix_lib "$exe"
  run_clean "$exe" >"$work/cmake_$kind.txt" || fail "CMake $kind example run"
  diff -u "$work/expected.txt" "$work/cmake_$kind.txt" || fail "CMake $kind example differs"
done

step "installed sonine-converge runs from the prefix (RPATH)"
installed=$prefix/bin/sonine-converge
[ -x "$installed" ] || fail "sonine-converge not installed"
uses_prefix_lib "$installed"
deps=$(run_clean ldd "$installed")
grep -q "libsonine.*$prefix/" <<<"$deps" || fail "sonine-converge does not load the installed libsonine"
run_clean "$installed" --format json >"$work/converge_installed.json" || fail "installed sonine-converge run"
"$converge_tree" --format json >"$work/converge_tree.json" || fail "in-tree sonine-converge run"
diff -u "$work/converge_tree.json" "$work/converge_installed.json" || fail "installed tool output differs"

step "all installed-library checks passed"
cat "$work/expected.txt"
