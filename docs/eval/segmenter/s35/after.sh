#!/bin/bash
# After the four 128 px resumes: export; case (c) (3 seeds) and the bench over seed 7 in two streams of one
# thread; then the bench over seed 2024 alone at 2 threads (the README's table, with times), and the shipped
# 96 px weights' times in the same sitting (8 frames). Run from the repository root.
set -e
while pgrep -f "out runs/s35seg/[a-z]+_128" > /dev/null; do sleep 15; done
W=/tmp/w35; rm -rf $W; mkdir -p $W; cp c2f_pose_ros/models/weights/*_crop.* $W/
for P in sandwich riceball cupsoup lunchbox; do
  PYTHONPATH=. .venv/bin/python -m c2f_pose_ros.tools.train_segmenter --export runs/s35seg/${P}_128.pt --out $W/${P}_segnet
done
B="PYTHONPATH=. .venv/bin/python -m c2f_pose_ros.tools.bench_segmenter --frames 64 --weights-dir $W"
D=runs/s35seg
E="PYTHONPATH=. .venv/bin/python -m c2f_pose_ros.tools.evaluate --cases segmenter --presets ours --generators learned --frames 51 --threads 1 --weights-dir $W"
( eval $B --threads 1 --seed 7 > $D/bench_128_seed7.txt 2>&1
  for P in sandwich riceball; do for S in 2024 7 99; do eval $E --products $P --seed $S --out $D/c_128_seed${S}_$P; done; done ) > $D/eval_a.log 2>&1 &
( for P in cupsoup lunchbox; do for S in 2024 7 99; do eval $E --products $P --seed $S --out $D/c_128_seed${S}_$P; done; done ) > $D/eval_b.log 2>&1 &
wait
eval $B --threads 2 > $D/bench_128.txt 2>&1
PYTHONPATH=. .venv/bin/python -m c2f_pose_ros.tools.bench_segmenter --frames 8 --threads 2 > $D/bench_96_shipped_times.txt 2>&1
echo done
