#!/usr/bin/env bash
# creepdem's bonded workload beside LAMMPS's bonded-disk deck (bench/peers/lammps/, ~10,500 disks),
# interleaved so that both see the same machine: each round runs LAMMPS on 1 and 2 MPI ranks and
# creepdem on 1 and 2 threads, minutes apart at most. Prints the median of each and the ratios, and
# writes them to bench/results/<machine>/side_by_side.csv (machines differ and drift from day to day:
# compare ratios measured together, never figures from another day).
#
# usage: bench/side_by_side.sh [rounds=3] [lammps_steps=20000]
# needs: Debian's lammps, bc and gcc (installed here if missing), and build/release/creepdem.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
rounds="${1:-3}"
steps="${2:-20000}"
exe="$root/build/release/creepdem"
[ -x "$exe" ] || { echo "side_by_side.sh: build creepdem first (scripts/build.sh release)" >&2; exit 2; }
if ! command -v lmp >/dev/null || ! command -v bc >/dev/null || ! command -v gcc >/dev/null; then
  apt-get install -y lammps bc gcc >/dev/null
fi
machine="$(nproc)core-$(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //; s/(R)//g; s/(TM)//g' | tr 'A-Z ' 'a-z-' | tr -s '-')"
out="$root/bench/results/$machine"
mkdir -p "$out"

declare -A runs
for r in $(seq "$rounds"); do
  for np in 1 2; do
    v=$("$here/peers/lammps/run_lammps.sh" small "$np" "$steps" 2>/dev/null | grep -o 'particle_steps_per_s=[0-9.e+-]*' | cut -d= -f2)
    runs[lammps_$np]="${runs[lammps_$np]:-} $v"
    v=$(cd "$root" && "$exe" bench --workload bonded --sizes 10000 --threads "$np" --seconds 5 2>/dev/null | tail -1 | awk '{print $6}')
    runs[creepdem_$np]="${runs[creepdem_$np]:-} $v"
    echo "round $r, $np: lammps ${runs[lammps_$np]##* }  creepdem ${runs[creepdem_$np]##* }" >&2
  done
done
median() { echo "$@" | tr ' ' '\n' | grep . | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
csv="$out/side_by_side.csv"
[ -s "$csv" ] || echo "date,configuration,lammps_particle_steps_per_s,creepdem_particle_steps_per_s,ratio,lammps_runs,creepdem_runs" > "$csv"
{
  for np in 1 2; do
    l=$(median ${runs[lammps_$np]}); c=$(median ${runs[creepdem_$np]})
    echo "$(date -u +%Y-%m-%dT%H:%M),bonded 10k $np thread(s)/rank(s),$l,$c,$(awk -v c="$c" -v l="$l" 'BEGIN {printf "%.3f", c / l}'),${runs[lammps_$np]# },${runs[creepdem_$np]# }"
  done
} | tee -a "$csv"
