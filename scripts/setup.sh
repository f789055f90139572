#!/usr/bin/env bash
# Installs what is missing (Debian packages, npm chart assets) and configures + builds Release.
# Usage: scripts/setup.sh [BUILD_DIR]   (default: build). Idempotent: a second run only rebuilds.
# PB_CMAKE_ARGS (e.g. "-DPB_BUILD_BENCHMARKS=ON", as scripts/nightly.sh sets) is passed to cmake.
# PB_BUILD_TARGETS (e.g. "perceptbench", as scripts/run.sh sets) builds only those targets; default all.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}

packages=(build-essential cmake ninja-build ccache pkg-config git
  libpcl-dev libopencv-dev libopencv-contrib-dev libvtk9-dev mpi-default-dev libeigen3-dev libflann-dev libnanoflann-dev libboost-dev
  libosmesa6-dev libassimp-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libfmt-dev libspdlog-dev
  libtbb-dev libssl-dev libzstd-dev coinor-libcbc-dev libglpk-dev liboctomap-dev libotbsiftfast-8.1-1 libgtest-dev libgmock-dev libbenchmark-dev clang libclang-rt-14-dev lld
  chromium xvfb xauth slurm-wlm munge parallel)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# Node.js may come from another source than Debian (its npm is then bundled, and Debian's npm
# package conflicts with it): install Debian's only when no npm is on PATH.
command -v npm >/dev/null 2>&1 || missing+=(nodejs npm)
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${#missing[@]} Debian packages: ${missing[*]}"
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# Chart assets (Vega-Lite), pinned in reports/assets/package-lock.json, inlined into every report.
if [ -f "$root/reports/assets/package.json" ] && [ ! -d "$root/reports/assets/node_modules" ]; then
  echo "setup: installing chart assets with npm"
  (cd "$root/reports/assets" && npm ci --no-audit --no-fund --loglevel=error)
fi

export CCACHE_DIR=${CCACHE_DIR:-$HOME/.cache/ccache}
# Relative paths in ccache's hash, so a second clone of the repository reuses the first one's cache.
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$root}
# Precompiled headers (PB_PRECOMPILED_HEADERS) are cacheable only with these sloppiness settings.
export CCACHE_SLOPPINESS=${CCACHE_SLOPPINESS:-pch_defines,time_macros,include_file_mtime,include_file_ctime}
# Extra cache entries (PB_CMAKE_ARGS) re-run the configure step on an existing build folder too.
read -r -a cmake_args <<< "${PB_CMAKE_ARGS:-}"
if [ ! -f "$build/build.ninja" ] || [ ${#cmake_args[@]} -gt 0 ]; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release "${cmake_args[@]}" >/dev/null
fi
start=$(date +%s)
read -r -a targets <<< "${PB_BUILD_TARGETS:-}"
if [ ${#targets[@]} -gt 0 ]; then
  cmake --build "$build" -j "$(nproc)" --target "${targets[@]}"
else
  cmake --build "$build" -j "$(nproc)"
fi
echo "setup: build finished in $(( $(date +%s) - start )) s"
