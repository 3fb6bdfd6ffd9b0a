"""python ambiguity_share.py PRODUCT N i,j,...: for test frames (N-frame set) at their true pose, the share of pixels on
which G's labels of the pose and of its closest 180 deg turn differ at 160 and 320 px (the ambiguity check's measure)."""
import sys
import numpy as np, torch
torch.set_num_threads(1)
from c2f_pose_ros.core.geometry import matrix_to_quat
from c2f_pose_ros.estimation.estimator import CoarseToFineEstimator, EstimatorConfig, _flipped
from c2f_pose_ros.estimation.evaluation import make_test_set
from c2f_pose_ros.models.decoder import exact_decoder
from c2f_pose_ros.products import load_product
p = load_product(sys.argv[1]); G = exact_decoder(p); cam = G.cfg.native_camera
est = CoarseToFineEstimator(G, EstimatorConfig(codebook_size=0))
frames = make_test_set(p, cam, n=int(sys.argv[2]), case="gt")
for i in map(int, sys.argv[3].split(",")):
    T = frames[i].T_cam_obj
    qf, tf = _flipped(T, est._centre_obj, angles_deg=(180.0,), symmetries=est._symmetries)
    q = torch.tensor(np.vstack([matrix_to_quat(T[:3, :3])[None], qf]), dtype=torch.float32)
    t = torch.tensor(np.vstack([T[:3, 3][None], tf]), dtype=torch.float32)
    out = []
    for lv in (3, 4):
        with torch.no_grad():
            lab = G(q, t, lv).max(dim=1).indices
        either = (lab[1:] > 0) | (lab[:1] > 0)
        differ = ((lab[1:] != lab[:1]) & either).sum(dim=(1, 2)) / either.sum(dim=(1, 2))
        out.append(f"{G.cfg.levels_px[lv]} px {100 * float(differ.min()):.2f}%")
    print(f"frame {i}: " + ", ".join(out), flush=True)
