#!/usr/bin/env bash
# The Debian packages from debian/: `dpkg-buildpackage -us -uc -b` in a scratch copy of the
# tree (the tracked files as they are in the working tree; nothing is written into it),
# then the three packages installed with apt-get (their dependencies from Debian), each
# smoke-tested, and removed again (purged: nothing of them is left).
#
#   scripts/check-debian.sh [--reuse] [WORK_DIR]   # as root or with sudo (it installs the .debs)
#
# --reuse (CI's step `debian`) packages the existing build $POLYCONE_BUILD_DIR (build/, what
# scripts/test.sh made: CI builds the project once) through debian/rules'
# POLYCONE_DEB_BUILD_DIR: its install paths are set to Debian's for the packaging
# (`cmake --install` into debian/tmp) and restored afterwards, nothing is recompiled. As this
# is a check, not a release, the packages are then written uncompressed
# (DPKG_DEB_COMPRESSOR_TYPE=none; xz took most of dpkg-buildpackage's time) and without
# -dbgsym packages (DEB_BUILD_OPTIONS=noddebs: a Release build has no debug information).
# Without --reuse, dpkg-buildpackage makes a build of its own (library, CLI and module,
# Release, without tests) with Debian's defaults, as a Debian builder does.
# WORK_DIR defaults to $POLYCONE_BUILD_DIR/debian-check. Each part prints how long it took.
# Needs debhelper (scripts/bootstrap.sh).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$(realpath "${POLYCONE_BUILD_DIR:-$root/build}")"
reuse=""
if [ "${1:-}" = "--reuse" ]; then
  reuse="$build"
  shift
  [ -f "$reuse/CMakeCache.txt" ] || { echo "check-debian: $reuse is not a CMake build directory" >&2; exit 1; }
fi
work="${1:-$build/debian-check}"
version="$(sed -n '1s/^polycone (\([^)]*\)).*/\1/p' "$root/debian/changelog")"
src="$work/polycone-$version"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
packages=(libpolycone-dev polycone python3-polycone)
for p in "${packages[@]}"; do
  if dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "ok installed"; then
    echo "check-debian: $p is installed already; remove it first" >&2
    exit 1
  fi
done
start=$SECONDS
mark=$SECONDS
lap() {  # how long each part took, for CI's log
  echo "check-debian: $1 in $((SECONDS - mark)) s"
  mark=$SECONDS
}

# 1. build, in a copy of the tree
rm -rf "$work"
mkdir -p "$src"
(cd "$root" && git ls-files -z | tar --null --ignore-failed-read -T - -cf -) | tar -C "$src" -xf -
if [ -z "$reuse" ] && [ -d "$root/web/node_modules/three" ]; then
  # the viewer's three.js (vendored by bootstrap.sh), embedded by the build; a reused build
  # has it embedded already
  mkdir -p "$src/web/node_modules"
  cp -r "$root/web/node_modules/three" "$src/web/node_modules/"
fi
deb_options="parallel=${POLYCONE_JOBS:-2}"
restore=()
if [ -n "$reuse" ]; then  # the build's install paths as they were, to put back afterwards
  for v in CMAKE_INSTALL_PREFIX CMAKE_INSTALL_LIBDIR POLYCONE_PYTHON_INSTALL_DIR; do
    restore+=("-D$v=$(sed -n "s/^$v:[A-Z]*=//p" "$reuse/CMakeCache.txt")")
  done
  deb_options="$deb_options noddebs"
  export DPKG_DEB_COMPRESSOR_TYPE="${DPKG_DEB_COMPRESSOR_TYPE:-none}"
fi
status=0
(cd "$src" && POLYCONE_DEB_BUILD_DIR="$reuse" DEB_BUILD_OPTIONS="$deb_options" \
   dpkg-buildpackage -us -uc -b >"$work/build.log" 2>&1) || status=$?
restoring=""
if [ -n "$reuse" ]; then
  # put the build's paths back while the packages are installed and tried (they do not use
  # the build); waited for below
  cmake "$reuse" "${restore[@]}" >"$work/restore.log" 2>&1 &
  restoring=$!
fi
if [ "$status" -ne 0 ]; then
  [ -z "$restoring" ] || wait "$restoring" || true
  tail -40 "$work/build.log" >&2
  echo "check-debian: dpkg-buildpackage failed (log: $work/build.log)" >&2
  exit 1
fi
built=$((SECONDS - start))
debs=()
for p in "${packages[@]}"; do
  deb="$(ls "$work"/"${p}"_"${version}"_*.deb)"
  debs+=("$deb")
done
lap "built ${debs[*]##*/}"

# 2. install them, smoke-test each, remove them whatever happens
cleanup() {
  if [ -n "$restoring" ]; then wait "$restoring" 2>/dev/null || true; fi
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get purge -y -q "${packages[@]}" >/dev/null 2>&1 || true
}
trap cleanup EXIT
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${debs[@]}" >"$work/install.log" 2>&1 || {
  cat "$work/install.log" >&2
  exit 1
}
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}\n' "$p" | grep -q "install ok installed"
done
lap "installed"

# the library: a consumer through find_package(polycone) and one through pkg-config alone,
# compiled side by side (two cores) while the CLI and the module are tried
consumer="$src/tests/consumer/project"
(cmake -S "$consumer" -B "$work/consumer-cmake" -DCMAKE_BUILD_TYPE=Release >/dev/null &&
   cmake --build "$work/consumer-cmake" >/dev/null) >"$work/consumer-cmake.log" 2>&1 &
consumer_cmake=$!
[ "$(pkg-config --modversion polycone)" = "$version" ]
# shellcheck disable=SC2046  # pkg-config's words are flags
c++ $(pkg-config --cflags polycone) "$consumer/main.cpp" -o "$work/consumer-pc" \
  $(pkg-config --libs polycone) >"$work/consumer-pc.log" 2>&1 &
consumer_pc=$!

# the CLI: the paper's Fig. 5 (not form closed; F = {fx <= 0})
report="$(cd / && polycone analyze "$src/examples/scenes/fig5.json" --json)"
grep -q '"form_closure": false' <<<"$report"
[ "$(command -v polycone)" = /usr/bin/polycone ]

# the Python module, Debian's python3, from outside any source tree
(cd / && /usr/bin/python3 -c "
import polycone
assert polycone.__file__.startswith('/usr/lib/python3/dist-packages/polycone/'), polycone.__file__
r = polycone.analyze('$src/examples/scenes/fig5.json')
assert r.force_set.faces == [[1, 0, 0]] and not r.form_closure, r
print('check-debian: python3-polycone', polycone.__version__, 'at', polycone.__file__)
")

wait "$consumer_cmake" || { cat "$work/consumer-cmake.log" >&2; exit 1; }
"$work/consumer-cmake/consumer" | grep -q "rays 8"
wait "$consumer_pc" || { cat "$work/consumer-pc.log" >&2; exit 1; }
"$work/consumer-pc" | grep -q "rays 8"
echo "check-debian: libpolycone-dev: find_package(polycone) and pkg-config consumers run"
lap "smoke-tested"

# 3. removed cleanly
cleanup
trap - EXIT
for p in "${packages[@]}"; do
  if dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "ok installed"; then
    echo "check-debian: $p is still installed after purge" >&2
    exit 1
  fi
done
for f in /usr/bin/polycone /usr/include/polycone /usr/lib/python3/dist-packages/polycone; do
  if [ -e "$f" ]; then
    echo "check-debian: $f is left after purge" >&2
    exit 1
  fi
done
if [ -n "$restoring" ]; then
  wait "$restoring" || { cat "$work/restore.log" >&2; echo "check-debian: restoring $reuse's install paths failed" >&2; exit 1; }
fi
lap "purged"
echo "check-debian: passed in $((SECONDS - start)) s (dpkg-buildpackage ${built} s)"
