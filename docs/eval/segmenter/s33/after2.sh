#!/bin/bash
# Rice ball and cup soup, after their short resumes: export, bench (three views, two streams), case (c) (two streams).
W=/tmp/w33b; rm -rf $W; mkdir -p $W; cp c2f_pose_ros/models/weights/*_crop.* c2f_pose_ros/models/weights/*_segnet.* $W/
for P in riceball cupsoup; do PYTHONPATH=. .venv/bin/python -m c2f_pose_ros.tools.train_segmenter --export runs/s33seg/${P}_ema2.pt --out $W/${P}_segnet; done
D=runs/s33seg
B="PYTHONPATH=. .venv/bin/python -m c2f_pose_ros.tools.bench_segmenter --frames 64 --threads 1 --products riceball cupsoup --weights-dir $W"
( eval $B > $D/bench_rc_views3.txt 2>&1 ) &
( eval $B --seed 7 > $D/bench_rc_views3_seed7.txt 2>&1 ) &
wait
E="PYTHONPATH=. .venv/bin/python -m c2f_pose_ros.tools.evaluate --cases segmenter --presets ours --generators learned --frames 51 --threads 1 --weights-dir $W"
( for S in 2024 7 99; do eval $E --products riceball --seed $S --out $D/c_rc_seed${S}_riceball; done ) > $D/eval_c.log 2>&1 &
( for S in 2024 7 99; do eval $E --products cupsoup --seed $S --out $D/c_rc_seed${S}_cupsoup; done ) > $D/eval_d.log 2>&1 &
wait
echo done
