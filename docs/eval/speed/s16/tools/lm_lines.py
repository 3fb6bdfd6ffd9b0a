"""Time per line of the Levenberg-Marquardt step (its model and its loop), on calls captured from tracking updates or
(full) from full estimates, relinearisation turned off; old: with HEAD's model function.

    PYTHONPATH=. python docs/eval/speed/s16/tools/lm_lines.py PRODUCT [full] [old] [lv N]
"""
import sys, time, collections, types, importlib.util, re
import numpy as np, torch
src_path = "/work/main/c2f_pose_ros/estimation/estimator.py"
import subprocess
cur = open(src_path).read()
if "old" in sys.argv:
    head = subprocess.run(["git", "show", "HEAD:c2f_pose_ros/estimation/estimator.py"], capture_output=True, text=True).stdout
    def mt(s):
        return s.index('        def model(R_allo, s_, idx):'), s.index('        t = _centres(s)\n        R = allocentric(quat_to_matrix(q.float()), t.float())')
    a, b = mt(cur); ha, hb = mt(head); cur = cur[:a] + head[ha:hb] + cur[b:]
lines = cur.split("\n")
# instrument the body of model() inside _levenberg_marquardt
start = next(i for i,l in enumerate(lines) if l.strip().startswith("def model(R_allo, s_, idx)"))
end = next(i for i in range(start+1, len(lines)) if lines[i].strip().startswith("return q, s, loss, lin, n_it"))
out = lines[:start+2]
for i in range(start+2, end+1):
    l = lines[i]
    ind = len(l) - len(l.lstrip())
    prev = out[-1].rstrip() if out else ""
    if l.strip() and ind in (8, 12) and not l.strip().startswith(("#", ")", "torch.cat", "def ", '"""', "else", "elif")) and not prev.endswith((",", "(", "[", "\\")) and not (l.strip().startswith(("for ", "if ")) and ind == 8 and False):
        out.append(" "*ind + f"_TICK({i+1})")
    out.append(l)
out += lines[end+1:]
src = "\n".join(out)
import builtins
acc = collections.Counter(); last = [None, 0]
def _TICK(n):
    t = time.perf_counter()
    if last[0] is not None: acc[last[0]] += t - last[1]
    last[0] = n; last[1] = t
builtins._TICK = _TICK
import c2f_pose_ros.estimation as pkg
mod = types.ModuleType("c2f_pose_ros.estimation.estimator"); mod.__file__ = src_path
sys.modules["c2f_pose_ros.estimation.estimator"] = mod
exec(compile(src, src_path, "exec"), mod.__dict__)
from c2f_pose_ros.core.sampling import PickingArea
from c2f_pose_ros.models.decoder_training import load_generator
from c2f_pose_ros.products import load_product
from c2f_pose_ros.rendering.raycast import LabelRenderer
from c2f_pose_ros.tools.record_bag import sequence_poses
torch.set_num_threads(2)
p = load_product(sys.argv[1]); G = load_generator(p, "learned"); cam = G.cfg.native_camera
Rd = LabelRenderer(p)
est = mod.CoarseToFineEstimator(G, mod.EstimatorConfig())
caps=[]
f0 = est._levenberg_marquardt
def w(*a):
    caps.append(tuple(x.clone() if torch.is_tensor(x) else x for x in a[:7]))
    return f0(*a)
if "full" in sys.argv:
    from c2f_pose_ros.estimation.evaluation import make_test_set
    est._levenberg_marquardt = w
    for f in make_test_set(p, cam, n=8, case="gt"): est.estimate(f.mask, cam)
    est._levenberg_marquardt = f0
else:
  for seed in (5, 6, 7):
    poses = list(sequence_poses(p, 10, np.random.default_rng(seed), PickingArea()))
    est.reset_tracking()
    for i, T in enumerate(poses):
        if i: est._levenberg_marquardt = w
        est.estimate(Rd.render_labels(T, cam), cam, track=True)
        est._levenberg_marquardt = f0
est._relinearize = lambda lin, *a, **k: lin
LVSEL = int(sys.argv[sys.argv.index("lv") + 1]) if "lv" in sys.argv else None
if LVSEL is not None: caps = [c for c in caps if c[2] == LVSEL]
acc.clear()
import collections as _c
bylv=_c.Counter(); nlv=_c.Counter()
for rep in range(2):
  acc.clear(); bylv.clear(); nlv.clear()
  t=time.perf_counter()
  for c in caps:
    last[0]=None; t1=time.perf_counter(); f0(*c, [], []); bylv[c[2]] += time.perf_counter()-t1; nlv[c[2]] += 1
  tot=time.perf_counter()-t
print("per LM call ms", tot/len(caps)*1000, {k: round(1000*bylv[k]/nlv[k],1) for k in sorted(bylv)})
for k in sorted(acc): print(k, round(acc[k]/len(caps)*1000,2), lines[k-1].strip()[:90])
