import sys, torch, numpy as np
torch.set_num_threads(1)
from c2f_pose_ros.estimation.estimator import CoarseToFineEstimator, EstimatorConfig, eq1_loss
from c2f_pose_ros.estimation.evaluation import make_test_set
from c2f_pose_ros.models.decoder import exact_decoder
from c2f_pose_ros.core.geometry import matrix_to_quat, geodesic_angle
from c2f_pose_ros.products import load_product
p = load_product(sys.argv[1])
G = exact_decoder(p)
est = CoarseToFineEstimator(G, EstimatorConfig())
frames = make_test_set(p, G.cfg.native_camera, n=25, case="gt")
def loss_at(T, tg, lv):
    q = torch.tensor(matrix_to_quat(T[:3,:3])[None], dtype=torch.float32); t = torch.tensor(T[None,:3,3], dtype=torch.float32)
    w, tt = est._window(t, lv, tg)
    with torch.no_grad():
        return float(eq1_loss(G(q, t, lv, w), tt))
for i in map(int, sys.argv[2:]):
    f = frames[i]
    tgt320 = est.prepare_target(f.mask, G.cfg.native_camera)
    tgs = est._targets(tgt320, levels=[2, 3, 4])
    r = est.estimate(f.mask, G.cfg.native_camera)
    err = float(np.degrees(geodesic_angle(r.T_cam_obj[:3,:3][None], f.T_cam_obj[:3,:3][None])[0]))
    print(i, f"err {err:.1f} deg conf {r.confidence:.2f}; loss est/truth " + "  ".join(f"{G.cfg.levels_px[lv]}px {loss_at(r.T_cam_obj, tgs[lv], lv):.4f}/{loss_at(f.T_cam_obj, tgs[lv], lv):.4f}" for lv in (2, 3, 4)), flush=True)
