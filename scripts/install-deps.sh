#!/usr/bin/env bash
# Installs the Debian 12 packages rlx builds with. Idempotent: prints nothing and installs
# nothing when every package is already present.
set -euo pipefail
packages=(
  build-essential cmake
  libeigen3-dev libyaml-cpp-dev libcli11-dev libsundials-dev libspdlog-dev libfmt-dev
  catch2 libmuparser-dev nlohmann-json3-dev zlib1g-dev libbenchmark-dev libboost-dev
  # The crane plant: MuJoCo (its CMake package config needs qhull's headers).
  libmujoco-dev libqhull-dev
  # rlx plot / rlx report: PLplot with its cairo driver (PNG) and one fixed font, so PNG
  # text renders the same on every machine that installs this list.
  libplplot-dev plplot-driver-cairo fonts-dejavu-core
  # The [browser] test opens a report in headless Chromium (large: ~100 MB installed).
  chromium
)
# scripts/test-slurm.sh: a one-node Slurm cluster for tests/slurm/run.sh.
[ "${RLX_WITH_SLURM:-0}" = 1 ] && packages+=(slurm-wlm munge)
# scripts/test-sanitize.sh clang and scripts/fuzz.sh: clang 14 with its sanitizer and
# libFuzzer runtimes (about 50 MB to download, 300 MB installed).
[ "${RLX_WITH_CLANG:-0}" = 1 ] && packages+=(clang-14 libclang-rt-14-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

sudo=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: need root (or sudo) to install: ${missing[*]}" >&2; exit 1; }
  sudo="sudo"
fi
echo "install-deps: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
# Try without refreshing the package lists first; refresh only if that fails.
if ! $sudo apt-get install -y -q "${missing[@]}" >/tmp/rlx-apt.log 2>&1; then
  $sudo apt-get update -q >>/tmp/rlx-apt.log 2>&1
  $sudo apt-get install -y -q "${missing[@]}" >>/tmp/rlx-apt.log 2>&1 ||
    { tail -n 30 /tmp/rlx-apt.log >&2; exit 1; }
fi
