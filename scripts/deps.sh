#!/bin/sh
# Installs the Debian packages Skog builds and tests with, those that are
# missing. Idempotent, and silent when everything is already there.
set -eu

# The table of docs/architecture (shared/design/architecture.md), plus the
# tools that the build and tests run: clang and its runtime for libFuzzer,
# abigail-tools for make checkabi, gnuplot for plots, pkg-config; GNU
# parallel, Slurm and munge for skog-sweep's engines.
PACKAGES="build-essential pkg-config
  libccd-dev
  libode-dev
  liblcm-dev liblcm-bin liblcm-java libglib2.0-dev
  default-jdk-headless libjchart2d-java xvfb imagemagick python3-venv iproute2
  libsundials-dev
  libeigen3-dev
  libqhull-dev
  libcmocka-dev
  abigail-tools
  clang libclang-rt-14-dev
  gnuplot-nox gdal-bin libgdal-dev
  parallel slurm-wlm munge"

missing=""
for p in $PACKAGES; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing="$missing $p"
  fi
done
[ -z "$missing" ] && exit 0

# One installer at a time: two builds on one machine may both find
# packages missing.
if command -v flock >/dev/null 2>&1 && [ -z "${SKOG_DEPS_LOCKED:-}" ]; then
  SKOG_DEPS_LOCKED=1 exec flock /tmp/skog-deps.lock sh "$0" "$@"
fi

echo "deps: installing$missing" >&2
SUDO=""
if [ "$(id -u)" != 0 ]; then
  command -v sudo >/dev/null 2>&1 || { echo "deps: need root (or sudo) to install:$missing" >&2; exit 1; }
  SUDO=sudo
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq >&2
# shellcheck disable=SC2086
$SUDO apt-get install -y -qq --no-install-recommends $missing >&2
