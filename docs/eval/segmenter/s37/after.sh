#!/bin/bash
# Session 37: export the two runs' checkpoints and compare them with the shipped files on five held-out sets
# (64 frames, seeds 2024 / 7 / 11 / 13 / 99), the cup soup and rice ball side by side at one thread each.
# Usage: docs/eval/segmenter/s37/after.sh [RUN_DIR] (default runs/s37seg); writes compare_P.txt here.
R=${1:-runs/s37seg}
cd "$(dirname "$0")/../../../.."
H=docs/eval/segmenter/s37
PY="env PYTHONPATH=. .venv/bin/python"
mkdir -p /tmp/w37
for P in cupsoup riceball; do
  $PY -m c2f_pose_ros.tools.train_segmenter --export $R/${P}_bv.pt --out /tmp/w37/${P}_segnet > /dev/null
  cp $R/${P}_bv.csv $H/${P}_bv.csv
  cp /tmp/w37/${P}_segnet.yaml $H/${P}_bv.yaml
done
for P in cupsoup riceball; do
  $PY $H/../s36/compare_weights.py $P c2f_pose_ros/models/weights/${P}_segnet.pt /tmp/w37/${P}_segnet.pt 64 2024 7 11 13 99 > $H/compare_$P.txt 2>&1 &
done
wait
cat $H/compare_*.txt
