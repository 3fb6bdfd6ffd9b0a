#!/bin/bash
# Session 36: case (c) with the first pass through three squares (the new default), the shipped 128 px segmenters,
# seeds 2024 / 7 / 99 (the README's sets) and 11 / 13 (the fresh sets of session 35's gate check). Session 35's runs
# of the same sets with the centred square are in runs/s35seg/c_128_seed*_P. Usage: [W=WEIGHTS_DIR] case_c.sh OUT_DIR [PRODUCTS...]
D=${1:-runs/s36seg}; shift
PRODUCTS=${@:-riceball sandwich cupsoup lunchbox}
cd "$(dirname "$0")/../../../.."
E="env PYTHONPATH=. .venv/bin/python -m c2f_pose_ros.tools.evaluate --cases segmenter --presets ours --generators learned --frames 51 --threads 1 ${W:+--weights-dir $W}"
jobs=()
for P in $PRODUCTS; do for S in 2024 7 99 11 13; do jobs+=("$P $S"); done; done
run() { for j in "$@"; do set -- $j; $E --products $1 --seed $2 --out $D/c_seed$2_$1; done; }
half=$(( (${#jobs[@]} + 1) / 2 ))
( run "${jobs[@]:0:$half}" ) > $D/case_c_a.log 2>&1 &
( run "${jobs[@]:$half}" ) > $D/case_c_b.log 2>&1 &
wait
