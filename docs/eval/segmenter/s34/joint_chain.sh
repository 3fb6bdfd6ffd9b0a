#!/bin/bash
# Session 34's joint-vs-per-product comparison, one thread, run beside the rice ball's training (the other core).
# sep_sandwich was started by hand first with the same command as sep_riceball.
set -e
D=runs/s34seg
while pgrep -f "out $D/sep_sandwich" > /dev/null; do sleep 20; done
PYTHONPATH=. .venv/bin/python -m c2f_pose_ros.tools.train_segmenter --product riceball --out $D/sep_riceball --budget-min 20 --seed 0 \
  --threads 1 --eval-every-s 100000 --ema-decay 0 > $D/sep_riceball_train.out 2>&1
PYTHONPATH=. .venv/bin/python docs/eval/segmenter/s34/joint.py train --budget-min 40 --out $D/joint > $D/joint_train.out 2>&1
PYTHONPATH=. .venv/bin/python docs/eval/segmenter/s34/joint.py score $D/joint.pt $D/sep_sandwich.pt $D/sep_riceball.pt --seeds 2024 7 \
  > $D/joint_score.txt 2>&1
echo done
