#!/bin/bash
# Session 38: export the sandwich and lunchbox runs' checkpoints and compare them with the shipped files on five
# held-out sets (64 frames, seeds 2024 / 7 / 11 / 13 / 99), the two products side by side at one thread each.
# Usage: docs/eval/segmenter/s38/after.sh [RUN_DIR] (default runs/s38seg); writes compare_P.txt here and the
# exported fp16 files to /tmp/w38 (ship them with cp /tmp/w38/P_segnet.* c2f_pose_ros/models/weights/).
R=${1:-runs/s38seg}
cd "$(dirname "$0")/../../../.."
H=docs/eval/segmenter/s38
PY="env PYTHONPATH=. .venv/bin/python"
mkdir -p /tmp/w38
for P in sandwich lunchbox; do
  $PY -m c2f_pose_ros.tools.train_segmenter --export $R/${P}_bv.pt --out /tmp/w38/${P}_segnet > /dev/null
  cp $R/${P}_bv.csv $H/${P}_bv.csv
  cp /tmp/w38/${P}_segnet.yaml $H/${P}_bv.yaml
done
for P in sandwich lunchbox; do
  $PY $H/../s36/compare_weights.py $P c2f_pose_ros/models/weights/${P}_segnet.pt /tmp/w38/${P}_segnet.pt 64 2024 7 11 13 99 > $H/compare_$P.txt 2>&1 &
done
wait
cat $H/compare_*.txt
