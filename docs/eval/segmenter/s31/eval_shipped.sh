#!/bin/bash
# $1: products (quoted), $2: tag
for S in 2024 7 99; do
  PYTHONPATH=. .venv/bin/python -m c2f_pose_ros.tools.evaluate --products $1 --cases segmenter --presets ours --generators learned --frames 51 --seed $S --threads 1 --out runs/s31/c_shipped_seed${S}_$2
done
