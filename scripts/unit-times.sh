#!/usr/bin/env bash
# Clean-builds holzer in a fresh tree (as scripts/build.sh does: Release, Ninja) and prints, per
# translation unit and per link, the wall time and peak memory (max RSS of the compiler), sorted
# by time, then the build's wall time, the summed CPU time and the peak memory of all jobs
# running at once.
#
# Usage: scripts/unit-times.sh [-j N] [-t TARGET] [-B DIR] [-- extra cmake args]
#   -j N       parallel jobs (default: nproc)
#   -t TARGET  build only TARGET (default: all)
#   -B DIR     build tree (default: build-times; wiped first)
# Every compiler and linker call goes through a launcher that records
# "seconds max_rss_kb kind output" in DIR/unit-times.log.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
target=all
dir=build-times
while getopts "j:t:B:" opt; do
  case $opt in
    j) jobs=$OPTARG ;;
    t) target=$OPTARG ;;
    B) dir=$OPTARG ;;
    *) echo "usage: $0 [-j N] [-t TARGET] [-B DIR] [-- cmake args]" >&2; exit 2 ;;
  esac
done
shift $((OPTIND - 1))

rm -rf "$dir"
mkdir -p "$dir"
dir=$(cd "$dir" && pwd)
log=$dir/unit-times.log
launcher=$dir/time-launcher.sh
cat >"$launcher" <<LAUNCH
#!/usr/bin/env bash
# Runs a compiler or linker command and appends its time and peak memory to the log.
out=unknown
kind=compile
prev=
for a in "\$@"; do
  [[ \$prev == -o ]] && out=\$a
  prev=\$a
done
[[ \$out == *.o ]] || kind=link
where=\${PWD#$dir}   # make runs in each target's folder, ninja in the tree's root
where=\${where#/}
exec /usr/bin/time -a -o "$log" -f "%e %M \$kind \${where:+\$where/}\${out/CMakeFiles\/}" "\$@"
LAUNCH
chmod +x "$launcher"

cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DHOLZER_WERROR=ON \
  -DCMAKE_CXX_COMPILER_LAUNCHER="$launcher" -DCMAKE_CXX_LINKER_LAUNCHER="$launcher" "$@" >/dev/null

# Sample the memory in use while the build runs: the peak of all concurrent jobs together.
used_kb() { awk '/MemTotal/ {t=$2} /MemAvailable/ {a=$2} END {print t - a}' /proc/meminfo; }
base=$(used_kb)
peak_file=$dir/peak-memory
( peak=0; while sleep 0.5; do u=$(used_kb); ((u > peak)) && peak=$u && echo $((peak - base)) >"$peak_file"; done ) &
sampler=$!
trap 'kill $sampler 2>/dev/null || true' EXIT

start=$(date +%s.%N)
cmake --build "$dir" -j "$jobs" --target "$target" >/dev/null
end=$(date +%s.%N)
kill $sampler 2>/dev/null || true

printf '%8s %9s  %-7s %s\n' seconds 'peak MiB' kind output
sort -k1,1 -g -r "$log" |
  awk '{printf "%8.1f %9.0f  %-7s %s\n", $1, $2 / 1024, $3, $4}'
awk -v wall="$(awk -v a="$start" -v b="$end" 'BEGIN {print b - a}')" -v jobs="$jobs" -v peak="$(cat "$peak_file" 2>/dev/null || echo 0)" '
  { cpu += $1; n++; if ($2 > m) m = $2 }
  END {
    printf "\n%d commands, wall %.1f s with -j %d, summed %.1f s, largest unit %.0f MiB,", n, wall, jobs, cpu, m / 1024
    printf " peak of the whole build %.0f MiB (memory in use above the start)\n", peak / 1024
  }' "$log"
