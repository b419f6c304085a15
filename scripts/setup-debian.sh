#!/usr/bin/env bash
# Installs the Debian 12 packages holzer builds with (run as root). Safe to re-run.
# --tests: also those only the test suite needs (chromium: the sensitivity report is rendered
# headless in tests/studies/render_report.sh).
# Usage: scripts/setup-debian.sh [--tests]
set -euo pipefail
# liblapack-dev and libblas-dev: Ipopt's pkg-config file links -llapack -lblas, whose
# unversioned libraries coinor-libipopt-dev does not pull in without recommends.
packages=(cmake ninja-build g++ make pkg-config libeigen3-dev libnlopt-cxx-dev coinor-libipopt-dev
          liblapack-dev libblas-dev libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev
          nlohmann-json3-dev libyaml-cpp-dev libfmt-dev libboost-dev)
case "${1:-}" in
  --tests) packages+=(chromium) ;;
  "") ;;
  *) echo "setup-debian.sh: expected no argument or --tests, got '$1'" >&2; exit 2 ;;
esac
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update
  apt-get install -y --no-install-recommends "${missing[@]}"
fi
