#!/usr/bin/env bash
# Installs missing packages, builds Release (incrementally), then opens the main window on PATH
# or on the embedded phantom. Without a display it renders the phantom headless to a PNG.
set -u
. "$(dirname "$0")/lumen-env.sh"
lumen_install || { echo "lumen: package installation failed" >&2; exit 1; }
lumen_build || { echo "lumen: build failed" >&2; exit 1; }
if [ -n "${DISPLAY:-}" ]; then
  exec "$LUMEN_BUILD/bin/lumen" "$@"
fi
out="$LUMEN_BUILD/lumen-default-scene.png"
scene="the default scene"
input=()
if [ $# -gt 0 ]; then
  input=(--input "$1")
  scene="$1"
fi
"$LUMEN_BUILD/bin/lumen-render" "${input[@]}" --elevation -90 --zoom 1.3 --out "$out" >/dev/null || exit 1
echo "no display: rendered $scene headless to $out"
