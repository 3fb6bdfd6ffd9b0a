"""Session 27: the lunchbox label image is unchanged by its half turn about +y (5 random poses, 320 px): python symchk.py"""
import numpy as np
from c2f_pose_ros.products import load_product
from c2f_pose_ros.rendering.raycast import LabelRenderer
from c2f_pose_ros.core.camera import PinholeCamera
from c2f_pose_ros.core.geometry import rotvec_to_matrix
p = load_product("lunchbox"); r = LabelRenderer(p)
cam = PinholeCamera(640,480,615,615,319.5,239.5).square_view(320)
S = p.symmetry_transforms()
print(S.shape, S[1].round(3))
rng = np.random.default_rng(1)
for k in range(5):
    T = np.eye(4); T[:3,:3] = rotvec_to_matrix(rng.normal(size=3)); T[:3,3] = [0.01,-0.02,0.45]
    a = r.render_labels(T, cam); b = r.render_labels(T @ S[1], cam)
    print((a>0).sum(), (a!=b).sum())
