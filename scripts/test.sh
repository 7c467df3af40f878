#!/usr/bin/env bash
# Installs missing packages, builds, runs the whole test suite under Xvfb when there is no
# display, and prints ctest's summary. The exit status is ctest's.
set -u
. "$(dirname "$0")/lumen-env.sh"
lumen_install || { echo "lumen: package installation failed" >&2; exit 1; }
lumen_build || { echo "lumen: build failed" >&2; exit 1; }
lumen_start_xvfb || exit 1
trap lumen_stop_xvfb EXIT
cd "$LUMEN_BUILD" || exit 1
ctest --output-on-failure -j"$(nproc)" "$@"
status=$?
exit $status
