#!/bin/bash
# After the two EMA runs: export, then benchmarks in two streams of one thread (IoU is deterministic; timings contended).
set -e
W=/tmp/w33; rm -rf $W; mkdir -p $W; cp c2f_pose_ros/models/weights/*_crop.* c2f_pose_ros/models/weights/*_segnet.* $W/
for P in sandwich lunchbox; do PYTHONPATH=. .venv/bin/python -m c2f_pose_ros.tools.train_segmenter --export runs/s33seg/${P}_ema2.pt --out $W/${P}_segnet; done
B="PYTHONPATH=. .venv/bin/python -m c2f_pose_ros.tools.bench_segmenter --frames 64 --threads 1"
D=runs/s33seg
( eval $B > $D/bench_shipped_views3.txt 2>&1
  eval $B --products sandwich lunchbox --weights-dir $W --roi-margin-offsets 0 > $D/bench_ema2_views1.txt 2>&1
  eval $B --products sandwich lunchbox --weights-dir $W > $D/bench_ema2_views3.txt 2>&1 ) &
( eval $B --seed 7 > $D/bench_shipped_views3_seed7.txt 2>&1
  eval $B --products sandwich lunchbox --weights-dir $W --roi-margin-offsets 0 --seed 7 > $D/bench_ema2_views1_seed7.txt 2>&1
  eval $B --products sandwich lunchbox --weights-dir $W --seed 7 > $D/bench_ema2_views3_seed7.txt 2>&1 ) &
wait
echo done
