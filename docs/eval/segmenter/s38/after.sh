#!/bin/bash
# Export runs' checkpoints and compare them with the shipped files on five held-out sets (64 frames, seeds
# 2024 / 7 / 11 / 13 / 99), the products side by side at one thread each; session 38 (sandwich, lunchbox), and
# session 37's through ../s37/after.sh. Usage: after.sh [RUN_DIR [NOTES_DIR [PRODUCTS...]]] (defaults
# runs/s38seg, this folder, sandwich lunchbox): writes NOTES_DIR/compare_P.txt, P_bv.csv and P_bv.yaml, and the
# exported fp16 files to /tmp/w_<NOTES_DIR's name> (ship them with cp /tmp/w_s38/P_segnet.* c2f_pose_ros/models/weights/).
R=${1:-runs/s38seg}
H=${2:-docs/eval/segmenter/s38}
PRODUCTS=${*:3}
PRODUCTS=${PRODUCTS:-sandwich lunchbox}
cd "$(dirname "$0")/../../../.."
PY="env PYTHONPATH=. .venv/bin/python"
W=/tmp/w_$(basename "$H")
mkdir -p $W
for P in $PRODUCTS; do
  $PY -m c2f_pose_ros.tools.train_segmenter --export $R/${P}_bv.pt --out $W/${P}_segnet > /dev/null
  cp $R/${P}_bv.csv $H/${P}_bv.csv
  cp $W/${P}_segnet.yaml $H/${P}_bv.yaml
done
for P in $PRODUCTS; do
  $PY docs/eval/segmenter/s36/compare_weights.py $P c2f_pose_ros/models/weights/${P}_segnet.pt $W/${P}_segnet.pt 64 2024 7 11 13 99 > $H/compare_$P.txt 2>&1 &
done
wait
for P in $PRODUCTS; do cat $H/compare_$P.txt; done
