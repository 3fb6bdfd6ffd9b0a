#!/bin/bash
# Session 36, after the two training runs: export them (fp16) to /tmp/w36 beside the shipped weights, and compare
# each with the shipped file on held-out sets 2024 / 7 / 11 (64 frames), one product per core.
cd "$(dirname "$0")/../../../.."
while pgrep -f "out runs/s36seg/" > /dev/null; do sleep 15; done
W=/tmp/w36; rm -rf $W; mkdir -p $W; cp c2f_pose_ros/models/weights/*_crop.* c2f_pose_ros/models/weights/*_segnet.* $W/
PYTHONPATH=. .venv/bin/python -m c2f_pose_ros.tools.train_segmenter --export runs/s36seg/riceball_fv6.pt --out $W/riceball_segnet
PYTHONPATH=. .venv/bin/python -m c2f_pose_ros.tools.train_segmenter --export runs/s36seg/sandwich_more.pt --out $W/sandwich_segnet
C="env PYTHONPATH=. .venv/bin/python docs/eval/segmenter/s36/compare_weights.py"
$C riceball c2f_pose_ros/models/weights/riceball_segnet.pt $W/riceball_segnet.pt 64 2024 7 11 > docs/eval/segmenter/s36/compare_riceball.txt 2>&1 &
$C sandwich c2f_pose_ros/models/weights/sandwich_segnet.pt $W/sandwich_segnet.pt 64 2024 7 11 > docs/eval/segmenter/s36/compare_sandwich.txt 2>&1 &
wait
