#!/usr/bin/env bash
# Usage: specimen.sh small|large  -> prints path of the specimen file (generated + cached on first use)
#   small: 50 x 100 mm,  large: 158 x 316 mm; radii U(0.2,0.5) mm, seed 1.
#   Radius expansion to porosity 0.15 (overlaps counted), then each radius is reduced by half its
#   largest residual overlap -> overlap-free specimen, final porosity ~0.17 (printed).
#   Bond every pair with d <= 1.03 (ri+rj)  (coordination ~4.3, PFC-like).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
cache="${PEER_BENCH_CACHE:-$HOME/.cache/creepdem_peer_bench}"
mkdir -p "$cache"
size="${1:-small}"
case "$size" in
  small) W=0.05;  H=0.1;   ;;
  large) W=0.158; H=0.316; ;;
  *) echo "unknown size $size" >&2; exit 2 ;;
esac
RMIN=0.0002 RMAX=0.0005 POR=0.15 SEED=1 BTOL=0.03
exe="$cache/gen_pack"
if [ ! -x "$exe" ] || [ "$here/gen_pack.c" -nt "$exe" ]; then
  gcc -O3 -march=native "$here/gen_pack.c" -o "$exe" -lm
fi
out="$cache/spec_${size}_s${SEED}.txt"
if [ ! -s "$out" ]; then
  t0=$(date +%s.%N)
  "$exe" $W $H $RMIN $RMAX $POR $SEED $BTOL "$out.tmp" 2>&1 | tee "$out.log" >&2
  mv "$out.tmp" "$out"
  echo "specimen $size generated in $(echo "$(date +%s.%N) - $t0" | bc) s" >&2
fi
echo "$out"
