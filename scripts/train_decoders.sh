#!/usr/bin/env bash
# Reproduce the shipped decoder weights (README "Trained weights"): one CPU run per product
# (seed 0, cosine LR over the budget), an optional resumed run, then the fp16 export.
#   bash scripts/train_decoders.sh [MINUTES] [PRODUCTS...]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
minutes=${1:-25}
shift || true
products=${*:-sandwich riceball cupsoup lunchbox}
source scripts/ros_env.sh
mkdir -p runs
for p in $products; do
  if [ -f "runs/${p}_crop.pt" ]; then
    c2f_train_decoder --resume "runs/${p}_crop.pt" --out "runs/${p}_crop" --budget-min "$minutes" --lr 5e-4
  else
    c2f_train_decoder --product "$p" --out "runs/${p}_crop" --budget-min "$minutes" --seed 0
  fi
  c2f_train_decoder --export "runs/${p}_crop.pt" --out "c2f_pose_ros/models/weights/${p}_crop"
done
