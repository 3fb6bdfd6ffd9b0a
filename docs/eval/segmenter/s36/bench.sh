# Session 36: the benchmark with the first pass through three squares (the new default) and through the centred one,
# seeds 2024 and 7, two runs at a time on one thread each (scores only; the timing is first_pass_time.py's).
cd "$(dirname "$0")/../../../.."
b() { PYTHONPATH=. .venv/bin/python -m c2f_pose_ros.tools.bench_segmenter --frames 64 --threads 1 --seed $1 --first-pass-squares $2 > docs/eval/segmenter/s36/bench_seed$1_squares$2.txt 2>&1; }
(b 2024 3; b 2024 1) &
(b 7 3; b 7 1) &
wait
