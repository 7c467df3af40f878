# Sourced by run.sh and test.sh: installs what Lumen needs and builds it.
# Debian 12 packages only; safe to call again (installs only what is missing, builds incrementally).

LUMEN_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
LUMEN_BUILD=${LUMEN_BUILD:-$LUMEN_ROOT/build}
LUMEN_PACKAGES="cmake make g++ pkg-config libvtk9-dev libvtk9-qt-dev qtbase5-dev libgdcm-dev \
libvtkgdcm-dev libgdcm-tools libopencv-dev libgtest-dev libbenchmark-dev xvfb xauth \
libgl1-mesa-dri libx11-dev"

lumen_install() {
  local missing=""
  for p in $LUMEN_PACKAGES; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
  done
  [ -z "$missing" ] && return 0
  echo "lumen: installing$missing"
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo=sudo
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq || return 1
  # shellcheck disable=SC2086
  $sudo apt-get install -y -qq --no-install-recommends $missing >/dev/null || return 1
}

lumen_build() {
  if [ ! -f "$LUMEN_BUILD/CMakeCache.txt" ]; then
    cmake -S "$LUMEN_ROOT" -B "$LUMEN_BUILD" -DCMAKE_BUILD_TYPE=Release \
      -DLUMEN_WARNINGS_AS_ERRORS=ON "$@" || return 1
  fi
  cmake --build "$LUMEN_BUILD" -j"$(nproc)" || return 1
}

# Starts a private Xvfb when there is no DISPLAY; sets LUMEN_XVFB_PID. lumen_stop_xvfb stops it.
lumen_start_xvfb() {
  LUMEN_XVFB_PID=""
  [ -n "${DISPLAY:-}" ] && return 0
  local fifo
  fifo=$(mktemp -u)
  mkfifo "$fifo"
  Xvfb -displayfd 3 -screen 0 1920x1200x24 -nolisten tcp -noreset 3>"$fifo" >/dev/null 2>&1 &
  LUMEN_XVFB_PID=$!
  local number
  read -r -t 20 number <"$fifo"
  rm -f "$fifo"
  if [ -z "$number" ]; then
    echo "lumen: Xvfb did not start" >&2
    kill "$LUMEN_XVFB_PID" 2>/dev/null
    LUMEN_XVFB_PID=""
    return 1
  fi
  export DISPLAY=":$number"
}

lumen_stop_xvfb() {
  if [ -n "${LUMEN_XVFB_PID:-}" ]; then
    kill "$LUMEN_XVFB_PID" 2>/dev/null
    wait "$LUMEN_XVFB_PID" 2>/dev/null
    unset DISPLAY
  fi
}
