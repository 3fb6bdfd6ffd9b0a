#!/bin/bash
# After the two fine-tunes: export, benchmark (2 threads), then case (c) over three seeds (two streams of one thread).
set -e
W=/tmp/w31; mkdir -p $W; cp c2f_pose_ros/models/weights/*_crop.* c2f_pose_ros/models/weights/*_segnet.* $W/
for P in riceball sandwich; do PYTHONPATH=. .venv/bin/python -m c2f_pose_ros.tools.train_segmenter --export runs/s31seg/${P}_ft2.pt --out $W/${P}_segnet; done
PYTHONPATH=. .venv/bin/python -m c2f_pose_ros.tools.bench_segmenter --products sandwich riceball --weights-dir $W --frames 64 --threads 2 > runs/s31seg/bench_ft2.txt 2>&1
for P in riceball sandwich; do
  ( for S in 2024 7 99; do PYTHONPATH=. .venv/bin/python -m c2f_pose_ros.tools.evaluate --products $P --cases segmenter --presets ours --generators learned --frames 51 --seed $S --threads 1 --weights-dir $W --out runs/s31seg/c_ft2_seed${S}_$P; done ) > runs/s31seg/eval_$P.log 2>&1 &
done
wait
echo done
