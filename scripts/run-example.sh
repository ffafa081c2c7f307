#!/usr/bin/env bash
# One command from a fresh Debian machine to the main job: installs what is missing,
# builds, and runs `polycone analyze` on the paper's Fig. 5 scene.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/bootstrap.sh"
"$root/scripts/build.sh" -DPOLYCONE_BUILD_TESTS=OFF -DPOLYCONE_BUILD_BENCH=OFF
build="${POLYCONE_BUILD_DIR:-$root/build}"
echo
echo "\$ polycone analyze examples/scenes/fig5.json --svg docs/fig5.svg"
"$build/polycone" analyze "$root/examples/scenes/fig5.json" --svg "$root/docs/fig5.svg"
echo
echo "The picture is in docs/fig5.svg (open it in a browser)."
