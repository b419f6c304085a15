#!/usr/bin/env bash
# Configures holzer in ./build (Release, warnings as errors, Ninja) and builds it: everything,
# or only the targets named with --target (README command 1 builds just the main study). Ninja
# starts a unit as soon as its own inputs exist (make waits for each library target to finish),
# which keeps both cores busy.
# Usage: scripts/build.sh [--target TARGET]... [extra cmake configure args]
set -euo pipefail
cd "$(dirname "$0")/.."
targets=()
configure=()
while (($#)); do
  if [[ $1 == --target ]]; then
    (($# >= 2)) || { echo "build.sh: --target needs a target name" >&2; exit 2; }
    targets+=(--target "$2")
    shift 2
  else
    configure+=("$1")
    shift
  fi
done
generator=()
[[ -f build/CMakeCache.txt ]] || generator=(-G Ninja)  # an existing tree keeps its generator
cmake -S . -B build "${generator[@]}" -DCMAKE_BUILD_TYPE=Release -DHOLZER_WERROR=ON "${configure[@]}"
cmake --build build -j "$(nproc)" "${targets[@]}"
