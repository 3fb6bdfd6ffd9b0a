#!/bin/bash
# Session 36: cases (a) ground truth and (b) corrupted masks with the products' silhouette bars against the same
# products without one (0.80), 25 frames, the README's Measured set (seed 2024). /tmp/prod_nobar holds the product
# folders as c2f_make_products writes them with the min_silhouette_iou line removed.
cd "$(dirname "$0")/../../../.."
E="env PYTHONPATH=. .venv/bin/python -m c2f_pose_ros.tools.evaluate --cases gt corrupted --presets ours --frames 25 --threads 1"
( for P in riceball sandwich cupsoup; do $E --products $P --out runs/s36seg/ab_bars_$P; done ) > runs/s36seg/ab_bars.log 2>&1 &
( for P in riceball sandwich cupsoup; do $E --products /tmp/prod_nobar/$P --out runs/s36seg/ab_nobar_$P; done ) > runs/s36seg/ab_nobar.log 2>&1 &
wait
