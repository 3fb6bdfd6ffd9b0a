#!/bin/bash
# Session 35: two fresh case (c) sets (seeds 11, 13) with the 128 px segmenters, to check a higher silhouette
# gate on frames it was not read from. Run from the repository root after after.sh (W=/tmp/w35).
W=/tmp/w35; D=runs/s35seg
E="env PYTHONPATH=. .venv/bin/python -m c2f_pose_ros.tools.evaluate --cases segmenter --presets ours --generators learned --frames 51 --threads 1 --weights-dir $W"
( for P in riceball sandwich; do for S in 11 13; do $E --products $P --seed $S --out $D/c_128_seed${S}_$P; done; done ) > $D/gate_a.log 2>&1 &
( for P in cupsoup lunchbox; do for S in 11 13; do $E --products $P --seed $S --out $D/c_128_seed${S}_$P; done; done ) > $D/gate_b.log 2>&1 &
wait
