#!/bin/bash
# After the sandwich and lunchbox 42-minute resumes: export, bench (3 views, seeds 2024/7), two streams of one thread.
set -e
while pgrep -f "out runs/s34seg/(sandwich|lunchbox)_ema3" > /dev/null; do sleep 15; done
W=/tmp/w34b; rm -rf $W; mkdir -p $W; cp c2f_pose_ros/models/weights/*_crop.* c2f_pose_ros/models/weights/*_segnet.* $W/
for P in sandwich lunchbox; do PYTHONPATH=. .venv/bin/python -m c2f_pose_ros.tools.train_segmenter --export runs/s34seg/${P}_ema3.pt --out $W/${P}_segnet; done
B="PYTHONPATH=. .venv/bin/python -m c2f_pose_ros.tools.bench_segmenter --frames 64 --threads 1 --products sandwich lunchbox --weights-dir $W"
D=runs/s34seg
( eval $B > $D/bench_sl_ema3.txt 2>&1 ) &
( eval $B --seed 7 > $D/bench_sl_ema3_seed7.txt 2>&1 ) &
wait
echo done
