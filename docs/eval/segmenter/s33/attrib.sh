#!/bin/bash
# Lunchbox case (c): which of the two changes moved its median depth error (new weights one view; old weights three views).
D=runs/s33seg
E="PYTHONPATH=. .venv/bin/python -m c2f_pose_ros.tools.evaluate --cases segmenter --presets ours --generators learned --frames 51 --threads 1 --products lunchbox"
( for S in 2024 7 99; do eval $E --seed $S --weights-dir /tmp/w33 --roi-margin-offsets 0 --out $D/c_v1_seed${S}_lunchbox; done ) > $D/attrib_a.log 2>&1 &
( for S in 2024 7 99; do eval $E --seed $S --weights-dir /tmp/w32l --out $D/c_s32v3_seed${S}_lunchbox; done ) > $D/attrib_b.log 2>&1 &
wait
