#!/bin/bash
# Case (c) with the second pass's three views, the weights in $1 (default /tmp/w33), two streams of one thread.
W=${1:-/tmp/w33}; D=runs/s33seg
E="PYTHONPATH=. .venv/bin/python -m c2f_pose_ros.tools.evaluate --cases segmenter --presets ours --generators learned --frames 51 --threads 1 --weights-dir $W"
( for S in 2024 7 99; do for P in sandwich riceball; do eval $E --products $P --seed $S --out $D/c_v3_seed${S}_$P; done; done ) > $D/eval_a.log 2>&1 &
( for S in 2024 7 99; do for P in lunchbox cupsoup; do eval $E --products $P --seed $S --out $D/c_v3_seed${S}_$P; done; done ) > $D/eval_b.log 2>&1 &
wait
echo done
