"""python profile_searches.py PRODUCT i,j: each search of an exact estimate and its 320 px Levenberg-Marquardt, timed."""
import time, sys, torch, numpy as np
torch.set_num_threads(1)
import c2f_pose_ros.estimation.estimator as E
from c2f_pose_ros.estimation.evaluation import make_test_set
from c2f_pose_ros.models.decoder import exact_decoder
from c2f_pose_ros.products import load_product
p = load_product(sys.argv[1]); G = exact_decoder(p); cam = G.cfg.native_camera
est = E.CoarseToFineEstimator(G, E.EstimatorConfig())
frames = make_test_set(p, cam, n=25, case="gt")
orig = E.CoarseToFineEstimator._lm_rendered
orig_ours = E.CoarseToFineEstimator._estimate_ours
log = []
def lm(self, q, s, lv, target, iters, history, poses):
    t = time.perf_counter(); out = orig(self, q, s, lv, target, iters, history, poses)
    log.append(f"lm B={len(q)} it={out[3]} {time.perf_counter()-t:.2f}s"); return out
def ours(self, *a, **k):
    t = time.perf_counter(); out = orig_ours(self, *a, **k)
    log.append(f"search starts={'given' if k.get('starts') is not None else 'codebook'} {time.perf_counter()-t:.2f}s"); return out
E.CoarseToFineEstimator._lm_rendered = lm
E.CoarseToFineEstimator._estimate_ours = ours
for i in map(int, sys.argv[2].split(",")):
    log.clear(); r = est.estimate(frames[i].mask, cam)
    print(i, f"{r.time_s:.1f}s", "; ".join(log), flush=True)
