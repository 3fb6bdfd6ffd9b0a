"""Paired tracking A/B like ../../s15/tools/track_ab.py, with a config key _reach that sets CHORD_REACH_STEPS for that estimator.

    PYTHONPATH=. python docs/eval/speed/s16/tools/track_ab_reach.py PRODUCT THREADS 'dict(track_chords=False)' 'dict()' 'dict(_reach=1e9)'
"""
import sys

import numpy as np
import torch

from c2f_pose_ros.core.metrics import per_axis_errors, rotation_error_deg
from c2f_pose_ros.core.sampling import PickingArea
from c2f_pose_ros.estimation.estimator import CoarseToFineEstimator, EstimatorConfig
from c2f_pose_ros.models.decoder_training import load_generator
from c2f_pose_ros.products import load_product
from c2f_pose_ros.rendering.raycast import LabelRenderer
from c2f_pose_ros.tools.record_bag import sequence_poses

torch.set_num_threads(int(sys.argv[2]))
name = sys.argv[1]
cfgs = [eval(a) for a in sys.argv[3:]]
p = load_product(name)
G = load_generator(p, "learned")
cam = G.cfg.native_camera
Rd = LabelRenderer(p)
S = p.symmetry_transforms()
import c2f_pose_ros.estimation.estimator as E
reach = [c.pop("_reach", 2.0) for c in cfgs]
ests = [CoarseToFineEstimator(G, EstimatorConfig(**c)) for c in cfgs]
res = [[] for _ in cfgs]
for seed in (5, 6, 7):
    poses = list(sequence_poses(p, 10, np.random.default_rng(seed), PickingArea()))
    for e in ests:
        e.reset_tracking()
    for i, T in enumerate(poses):
        m = Rd.render_labels(T, cam)
        for k, e in enumerate(ests):
            E.CHORD_REACH_STEPS = reach[k]; r = e.estimate(m, cam, track=True)
            if i:
                pe = per_axis_errors(r.T_cam_obj, T, S)
                res[k].append((r.time_s, rotation_error_deg(r.T_cam_obj, T, S), pe["tx_mm"], pe["ty_mm"], pe["tz_mm"], r.failed))
for c, r in zip(cfgs, res):
    a = np.array(r, dtype=float)
    print(f"{name} track {c}: median {1000*np.median(a[:,0]):.0f} ms mean {1000*a[:,0].mean():.0f} ms rot {a[:,1].mean():.2f} t {a[:,2].mean():.2f}/{a[:,3].mean():.2f}/{a[:,4].mean():.2f} failed {int(a[:,5].sum())}/{len(a)}")
