#!/usr/bin/env bash
# The Debian packages from debian/: `dpkg-buildpackage -us -uc -b` in a scratch copy of the
# tree (the tracked files as they are in the working tree; nothing is written into it),
# then the three packages installed with apt-get (their dependencies from Debian), each
# smoke-tested, and removed again (purged: nothing of them is left).
#
#   scripts/check-debian.sh [--reuse] [WORK_DIR]   # as root or with sudo (it installs the .debs)
#
# --reuse packages the existing build $POLYCONE_BUILD_DIR (build/, what scripts/test.sh made:
# CI builds the project once) through debian/rules' POLYCONE_DEB_BUILD_DIR: its install paths
# are set to Debian's for the packaging and restored afterwards, nothing is recompiled.
# Without it, dpkg-buildpackage makes a build of its own (library, CLI and module, Release,
# without tests), as a Debian builder does. WORK_DIR defaults to $POLYCONE_BUILD_DIR/debian-check.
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

# 1. build, in a copy of the tree
rm -rf "$work"
mkdir -p "$src"
(cd "$root" && git ls-files -z | tar --null --ignore-failed-read -T - -cf -) | tar -C "$src" -xf -
if [ -d "$root/web/node_modules/three" ]; then  # the viewer's three.js, vendored by bootstrap.sh
  mkdir -p "$src/web/node_modules"
  cp -r "$root/web/node_modules/three" "$src/web/node_modules/"
fi
restore=()
if [ -n "$reuse" ]; then  # the build's install paths as they were, to put back afterwards
  for v in CMAKE_INSTALL_PREFIX CMAKE_INSTALL_LIBDIR POLYCONE_PYTHON_INSTALL_DIR; do
    restore+=("-D$v=$(sed -n "s/^$v:[A-Z]*=//p" "$reuse/CMakeCache.txt")")
  done
fi
status=0
(cd "$src" && POLYCONE_DEB_BUILD_DIR="$reuse" DEB_BUILD_OPTIONS="parallel=${POLYCONE_JOBS:-2}" \
   dpkg-buildpackage -us -uc -b >"$work/build.log" 2>&1) || status=$?
if [ -n "$reuse" ]; then
  cmake "$reuse" "${restore[@]}" >/dev/null
fi
if [ "$status" -ne 0 ]; then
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
echo "check-debian: built ${debs[*]##*/} in ${built} s"

# 2. install them, smoke-test each, remove them whatever happens
cleanup() {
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

# the library: a consumer through find_package(polycone) and one through pkg-config alone
consumer="$src/tests/consumer/project"
cmake -S "$consumer" -B "$work/consumer-cmake" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/consumer-cmake" >/dev/null
"$work/consumer-cmake/consumer" | grep -q "rays 8"
# shellcheck disable=SC2046  # pkg-config's words are flags
c++ $(pkg-config --cflags polycone) "$consumer/main.cpp" -o "$work/consumer-pc" $(pkg-config --libs polycone)
"$work/consumer-pc" | grep -q "rays 8"
[ "$(pkg-config --modversion polycone)" = "$version" ]
echo "check-debian: libpolycone-dev: find_package(polycone) and pkg-config consumers run"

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
echo "check-debian: passed in $((SECONDS - start)) s (dpkg-buildpackage ${built} s)"
