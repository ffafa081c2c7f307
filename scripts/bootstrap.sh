#!/usr/bin/env bash
# Installs the Debian packages that polycone needs to build, test and benchmark, where
# they are missing. Safe to run again: it installs nothing when all are present.
#
#   scripts/bootstrap.sh          # as root, or with sudo available
#   scripts/bootstrap.sh --peers  # also the other cone tools, for the shared yardstick
#                                 # (../shared/bench): PPL, Normaliz, lrs, hyperfine
#   scripts/bootstrap.sh --callgrind  # also valgrind, for bench/callgrind/guard.sh
#   scripts/bootstrap.sh --cgal   # also CGAL, the peer of bench/decomposition (GPL; never
#                                 # linked with polycone, not needed by the tests)
#   scripts/bootstrap.sh --clang  # also Clang 14 with its sanitizer and libFuzzer runtimes,
#                                 # clang-format and clang-tidy: the reliability checks
#                                 # (scripts/fuzz.sh, scripts/check-*.sh, .ci/run)
#                                 # (the flags combine: --peers --callgrind --clang --cgal)
set -euo pipefail

packages=(
  build-essential cmake pkg-config  # toolchain
  libgmp-dev                        # exact integers and rationals (the library's only dependency)
  libcli11-dev nlohmann-json3-dev   # the command line tool
  libgtest-dev libgmock-dev         # tests
  libbenchmark-dev                  # benchmarks
  libcdd-dev libcdd-tools           # cddlib: test and benchmark oracle only (GPL, never linked into the library)
  python3
  python3-dev pybind11-dev          # the Python module (POLYCONE_BUILD_PYTHON)
  python3-numpy python3-pytest      # its numpy inputs and its tests
  python3-setuptools python3-wheel python3-pip python3-venv python3-build  # pip install . / the wheel (pyproject.toml), offline
  jupyter-nbconvert python3-ipykernel  # the example notebook, executed (examples/python/05_notebook.ipynb)
  debhelper                         # dpkg-buildpackage of debian/ (scripts/check-debian.sh)
  python3-gmpy2                     # gmpy2 numbers into polycone.cdd.gmp (its tests; pycddlib's gmp tests)
  librsvg2-bin                      # rsvg-convert: tests render the SVG pictures to PNG
  chromium                          # tests/browser: the --html viewer in a real browser (headless)
  libopenmpi-dev openmpi-bin        # synthesis over MPI ranks (optional at build time: POLYCONE_MPI)
)
for arg in "$@"; do
  if [ "$arg" = "--peers" ]; then
    # GPL peers, used by the yardstick's drivers only; polycone never links them
    packages+=(libppl-dev libnormaliz-dev libeantic-dev liblrs-dev lrslib hyperfine)
  fi
  if [ "$arg" = "--clang" ]; then
    packages+=(clang-14 libclang-rt-14-dev clang-format-14 clang-tidy-14
               libc6-dev-arm64-cross libstdc++-12-dev-arm64-cross)  # check-portable.sh
  fi
  if [ "$arg" = "--cgal" ]; then
    packages+=(libcgal-dev)  # bench/decomposition's cgal_decomposition only
  fi
  if [ "$arg" = "--callgrind" ]; then
    # the instruction-count regression guard (bench/callgrind/guard.sh), a separate step
    packages+=(valgrind)
  fi
done

# npm vendors three.js for the --html viewer (web/package-lock.json); Debian's npm where none
# is installed (a node from elsewhere brings its own npm)
command -v npm >/dev/null || packages+=(npm)

# web/node_modules: three.js at the exact version of web/package-lock.json, by `npm ci` from
# the npm registry; nothing is fetched when that version is already there (offline-safe).
vendor_web() {
  local web
  web="$(cd "$(dirname "$0")/.." && pwd)/web"
  local want have=""
  want="$(sed -n '/"node_modules\/three"/,/}/s/.*"version": "\([^"]*\)".*/\1/p' "$web/package-lock.json")"
  if [ -f "$web/node_modules/three/package.json" ]; then
    have="$(sed -n 's/^  "version": "\([^"]*\)".*/\1/p' "$web/node_modules/three/package.json")"
  fi
  if [ -n "$want" ] && [ "$want" = "$have" ]; then
    echo "bootstrap: three.js $have vendored in web/node_modules"
    return
  fi
  echo "bootstrap: npm ci in web/ (three.js $want)"
  (cd "$web" && npm ci --no-audit --no-fund --loglevel=error)
}

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "bootstrap: all packages present"
  vendor_web
  exit 0
fi

echo "bootstrap: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "bootstrap: need root or sudo to install ${missing[*]}" >&2; exit 1; }
  SUDO="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
vendor_web
