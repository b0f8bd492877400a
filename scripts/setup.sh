#!/usr/bin/env bash
# Installs the Debian packages jumpsweep needs (if missing), then configures
# and builds it in build/. Idempotent: a second run only rebuilds what changed.
#   bash scripts/setup.sh [TARGET...]   (default: everything, the tests included;
#                                        scripts/reproduce.sh builds only jumpsweep)
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(
  cmake g++ make git pkg-config
  libeigen3-dev libceres-dev libsqlite3-dev sqlite3 libtbb-dev nlohmann-json3-dev
  doctest-dev libcli11-dev libssl-dev libbenchmark-dev
  libglpk-dev                       # the ridge walk's LP (engine/opt/linear_program.h)
  libsiconos-numerics-dev           # test-only: reference Lemke solver
  libmujoco-dev                     # jumpsweep validate: the replay in MuJoCo
  /usr/bin/python3 python3-matplotlib python3-numpy   # figures
  python3-dev pybind11-dev python3-pybind11 python3-pandas   # the Python module (python/)
  python3-pytest python3-scipy                         # test-only: its tests, the optimizer example
  chromium chromium-driver python3-selenium           # test-only: the HTML report in a headless browser
  clang-14 libclang-rt-14-dev                         # test-only: the libFuzzer harnesses (scripts/fuzz.sh)
)
missing=()
for p in "${PACKAGES[@]}"; do
  case "$p" in
    /*) [ -x "$p" ] || missing+=(python3) ;;
    *) dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p") ;;
  esac
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

BUILD_DIR=${BUILD_DIR:-build}
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release >/dev/null
targets=()
for t in "$@"; do targets+=(--target "$t"); done
cmake --build "$BUILD_DIR" -j "$(nproc)" "${targets[@]}"
echo "setup: built ${*:-everything} in $BUILD_DIR"
