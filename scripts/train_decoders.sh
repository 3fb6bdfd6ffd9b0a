#!/usr/bin/env bash
# Reproduce the shipped decoder weights (README "Trained weights"): one CPU run per product from scratch
# (seed 0, THREADS threads, default 1, cosine LR over the budget; session 17 ran two such runs side by side on
# a 2-core Intel Xeon with AMX; session 30 the lunchbox alone with THREADS=2 on an AMD Zen 4 with AVX512-BF16:
# its hour needs a CPU that computes bf16, a Zen 3 in float32 ran 0.28x the steps), or a resumed run where
# runs/<product>_crop.pt exists, then the fp16 export.
#   bash scripts/train_decoders.sh [MINUTES] [PRODUCTS...]      (default: 60 minutes, all four products)
#   THREADS=2 bash scripts/train_decoders.sh 60 lunchbox         (the shipped lunchbox)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
minutes=${1:-60}
shift || true
products=${*:-sandwich riceball cupsoup lunchbox}
threads=${THREADS:-1}
source scripts/ros_env.sh
mkdir -p runs
for p in $products; do
  if [ -f "runs/${p}_crop.pt" ]; then
    c2f_train_decoder --resume "runs/${p}_crop.pt" --out "runs/${p}_crop" --budget-min "$minutes" --lr 5e-4 --threads "$threads"
  else
    crop=()
    # The shipped lunchbox (session 30): 192 px top crop, batch 8, progressive growing, class balancing.
    if [ "$p" = lunchbox ]; then crop=(--crop-top-px 192 --batch 8 --grow-at 0.5 0.75 --class-balance 0.5 --workers 1); fi
    c2f_train_decoder --product "$p" "${crop[@]}" --out "runs/${p}_crop" --budget-min "$minutes" --seed 0 --threads "$threads" --eval-every-s 600
  fi
  c2f_train_decoder --export "runs/${p}_crop.pt" --out "c2f_pose_ros/models/weights/${p}_crop"
done
