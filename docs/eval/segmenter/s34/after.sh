#!/bin/bash
# After the rice ball's EMA run: export, bench (3 views, seeds 2024/7) and case (c) (3 seeds), two streams of one thread.
set -e
W=/tmp/w34; rm -rf $W; mkdir -p $W; cp c2f_pose_ros/models/weights/*_crop.* c2f_pose_ros/models/weights/*_segnet.* $W/
PYTHONPATH=. .venv/bin/python -m c2f_pose_ros.tools.train_segmenter --export runs/s34seg/riceball_ema3.pt --out $W/riceball_segnet
B="PYTHONPATH=. .venv/bin/python -m c2f_pose_ros.tools.bench_segmenter --frames 64 --threads 1 --products riceball --weights-dir $W"
D=runs/s34seg
E="PYTHONPATH=. .venv/bin/python -m c2f_pose_ros.tools.evaluate --cases segmenter --presets ours --generators learned --frames 51 --threads 1 --weights-dir $W --products riceball"
( eval $B > $D/bench_ema3.txt 2>&1; eval $E --seed 2024 --out $D/c_v3_seed2024_riceball ) > $D/eval_a.log 2>&1 &
( eval $B --seed 7 > $D/bench_ema3_seed7.txt 2>&1; eval $E --seed 7 --out $D/c_v3_seed7_riceball; eval $E --seed 99 --out $D/c_v3_seed99_riceball ) > $D/eval_b.log 2>&1 &
wait
echo done
