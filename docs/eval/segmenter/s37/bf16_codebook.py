"""Session 37: is the sandwich's bf16 flip (session 36, ../s36/bf16_gt.py) a precision fault? The estimator with
bf16 autocast as shipped (``bf16``), with its codebook (the starts' ranking and level 1's linearisation) built in
float32 (``cb32``), and in float32 throughout (``fp32``), on 25 frames of a case and seed.

    PYTHONPATH=. .venv/bin/python docs/eval/segmenter/s37/bf16_codebook.py PRODUCT gt|corrupted SEED MODE [MODE ...]
"""
import sys, numpy as np, torch
torch.set_num_threads(1)
from c2f_pose_ros.estimation import estimator as E
from c2f_pose_ros.estimation.evaluation import evaluate, make_test_set
from c2f_pose_ros.models.decoder_training import load_generator
from c2f_pose_ros.products import load_product
p = load_product(sys.argv[1]); G = load_generator(p); cam = G.cfg.native_camera
frames = make_test_set(p, cam, n=25, case=sys.argv[2], seed=int(sys.argv[3]))
orig_build = E.CoarseToFineEstimator._build_codebook
def build_fp32(self):
    b = self._bf16; self._bf16 = False
    try: return orig_build(self)
    finally: self._bf16 = b
for mode in sys.argv[4:]:
    E.CoarseToFineEstimator._build_codebook = build_fp32 if mode == "cb32" else orig_build
    est = E.CoarseToFineEstimator(G, E.EstimatorConfig(bf16=mode != "fp32"))
    rows = evaluate(est, p, frames, cam)
    rot = np.array([r["rot_deg"] for r in rows]); t = np.array([r["time_s"] for r in rows])
    tz = np.array([r["tz_mm"] for r in rows]); print(sys.argv[1], sys.argv[2], sys.argv[3], mode, f"tz {tz.mean():.2f} failed {sum(r['failed'] for r in rows)} mean rot {rot.mean():.2f}", [(i, "flagged" if rows[i]["failed"] else "PUBLISHED") for i, r in enumerate(rot) if r > 30], f"median s {np.median(t):.2f}", flush=True)
