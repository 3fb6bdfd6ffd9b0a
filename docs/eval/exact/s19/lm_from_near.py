"""python lm_from_near.py: the 320 px Levenberg-Marquardt on the exact sandwich from 0.7 deg and 1-2 mm off: Eq. 1 per
iteration, the error left, and from the truth itself (it must stay)."""
import numpy as np, torch
torch.set_num_threads(1)
from c2f_pose_ros.core.geometry import matrix_to_quat, rotation_about, geodesic_angle, quat_to_matrix
from c2f_pose_ros.estimation.estimator import CoarseToFineEstimator, EstimatorConfig, _centres, _search_params
from c2f_pose_ros.models.decoder import exact_decoder
from c2f_pose_ros.products import load_product
from c2f_pose_ros.rendering.raycast import LabelRenderer
p = load_product("sandwich"); G = exact_decoder(p); cam = G.cfg.native_camera
R = rotation_about([0.4, -1.0, 0.3], 2.2); T = np.eye(4); T[:3,:3], T[:3,3] = R, [0.02, -0.015, 0.46]
mask = LabelRenderer(p).render_labels(T, cam)
est = CoarseToFineEstimator(G, EstimatorConfig(codebook_size=0))
tg = est._targets(est.prepare_target(mask, cam), levels=[4])[4]
qt = torch.tensor(matrix_to_quat(R)[None], dtype=torch.float32); st = _search_params(torch.tensor(T[None,:3,3])).float()
print("truth loss", float(est._render_loss(qt, st, 4, tg)[0]))
R0 = rotation_about([1.0, 0.5, 0.0], np.radians(0.7)) @ R
q0 = torch.tensor(matrix_to_quat(R0)[None], dtype=torch.float32)
s0 = _search_params(torch.tensor([[0.021, -0.014, 0.462]], dtype=torch.float64)).float()
h=[]
q, s, loss, n = est._lm_rendered(q0.clone(), s0.clone(), 4, tg, 30, h, [])
print(n, [round(x[2],4) for x in h])
print(float(np.degrees(geodesic_angle(quat_to_matrix(q.double()[0]).numpy(), R))))
q, s, loss, n = est._lm_rendered(qt.clone(), st.clone(), 4, tg, 30, h, [])
print("from truth", n, float(loss[0]), float(np.degrees(geodesic_angle(quat_to_matrix(q.double()[0]).numpy(), R))), (_centres(s.double())[0].numpy()-T[:3,3])*1000)
