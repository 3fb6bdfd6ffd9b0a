"""python drift_at_truth.py PRODUCT i,j,...: the 320 px Levenberg-Marquardt started at the truth of test frames (51-frame
set): where the exact generator's own Eq. 1 minimum lies (rotation deg, |dt| mm per axis), and the decimated mesh's size."""
import sys
import numpy as np, torch
torch.set_num_threads(1)
from c2f_pose_ros.core.geometry import matrix_to_quat, geodesic_angle, quat_to_matrix
from c2f_pose_ros.estimation.estimator import CoarseToFineEstimator, EstimatorConfig, _centres, _search_params
from c2f_pose_ros.estimation.evaluation import make_test_set
from c2f_pose_ros.models.decoder import exact_decoder
from c2f_pose_ros.products import load_product
p = load_product(sys.argv[1]); G = exact_decoder(p); cam = G.cfg.native_camera
print("triangles", getattr(G.net, "num_triangles", None) or [v.shape for k, v in G.net.state_dict().items()][:2], flush=True)
est = CoarseToFineEstimator(G, EstimatorConfig())
frames = make_test_set(p, cam, n=51, case="gt")
for i in map(int, sys.argv[2].split(",")):
    f = frames[i]
    tg = est._targets(est.prepare_target(f.mask, cam), levels=[4])[4]
    q = torch.tensor(matrix_to_quat(f.T_cam_obj[:3, :3])[None], dtype=torch.float32)
    s = _search_params(torch.tensor(f.T_cam_obj[None, :3, 3])).float()
    l0 = float(est._render_loss(q, s, 4, tg)[0])
    q2, s2, loss, n = est._lm_rendered(q.clone(), s.clone(), 4, tg, 20, [], [])
    rot = float(np.degrees(geodesic_angle(quat_to_matrix(q2.double()[0]).numpy(), f.T_cam_obj[:3, :3])))
    dt = (_centres(s2.double())[0].numpy() - f.T_cam_obj[:3, 3]) * 1000
    print(f"frame {i}: Eq. 1 at truth {l0:.4f} -> {float(loss[0]):.4f} after {n}; drift {rot:.2f} deg, t {dt[0]:+.2f} {dt[1]:+.2f} {dt[2]:+.2f} mm", flush=True)
