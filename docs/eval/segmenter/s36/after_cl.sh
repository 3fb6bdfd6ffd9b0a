#!/bin/bash
# Session 36, after 22 more minutes at 128 px for the cup soup and lunchbox: export to /tmp/w36b beside the shipped
# weights, compare with the shipped files (64 frames, seeds 2024 / 7 / 11), then case (c) over the five sets.
cd "$(dirname "$0")/../../../.."
while pgrep -f "out runs/s36seg/(cupsoup|lunchbox)_more" > /dev/null; do sleep 10; done
W=/tmp/w36b; rm -rf $W; mkdir -p $W; cp c2f_pose_ros/models/weights/*_crop.* c2f_pose_ros/models/weights/*_segnet.* $W/
for P in cupsoup lunchbox; do
  PYTHONPATH=. .venv/bin/python -m c2f_pose_ros.tools.train_segmenter --export runs/s36seg/${P}_more.pt --out $W/${P}_segnet
done
C="env PYTHONPATH=. .venv/bin/python docs/eval/segmenter/s36/compare_weights.py"
for P in cupsoup lunchbox; do
  $C $P c2f_pose_ros/models/weights/${P}_segnet.pt $W/${P}_segnet.pt 64 2024 7 11 > docs/eval/segmenter/s36/compare_$P.txt 2>&1 &
done
wait
mkdir -p runs/s36seg/new_cl
W=$W bash docs/eval/segmenter/s36/case_c.sh runs/s36seg/new_cl cupsoup lunchbox
