"""Session 38: case (c) with the estimator in float32 (``estimator.bf16:=false``): c2f_evaluate's own run with the
estimator's bf16 autocast turned off, the segmenter unchanged. Are the sandwich's seed-7 180 degree flips bf16's?

    PYTHONPATH=. .venv/bin/python docs/eval/segmenter/s38/case_c_fp32.py C2F_EVALUATE_ARGS...
"""
import sys

from c2f_pose_ros.estimation import estimator
from c2f_pose_ros.tools import evaluate

estimator.use_bf16 = lambda requested: False
sys.exit(evaluate.main(sys.argv[1:]))
