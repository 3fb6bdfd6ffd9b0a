#!/bin/bash
# Session 38: case (c) (c2f_evaluate --cases segmenter --presets ours --generators learned --frames 51 --threads 1)
# over the README's seeds 2024 / 7 / 99, two jobs side by side. Usage: [W=WEIGHTS_DIR] case_c.sh OUT_DIR [PRODUCTS...]
# Rows: python docs/eval/segmenter/s26/table.py BAR LABEL=OUT_DIR/c_seedS_P/....csv
D=${1:-runs/s38seg/case_c}; shift
PRODUCTS=${@:-riceball sandwich cupsoup lunchbox}
cd "$(dirname "$0")/../../../.."
mkdir -p "$D"
E="env PYTHONPATH=. .venv/bin/python -m c2f_pose_ros.tools.evaluate --cases segmenter --presets ours --generators learned --frames 51 --threads 1 ${W:+--weights-dir $W}"
jobs=()
for P in $PRODUCTS; do for S in 2024 7 99; do jobs+=("$P $S"); done; done
run() { for j in "$@"; do set -- $j; $E --products $1 --seed $2 --out $D/c_seed$2_$1; done; }
half=$(( (${#jobs[@]} + 1) / 2 ))
( run "${jobs[@]:0:$half}" ) > $D/case_c_a.log 2>&1 &
( run "${jobs[@]:$half}" ) > $D/case_c_b.log 2>&1 &
wait
