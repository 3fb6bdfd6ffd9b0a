"""Paired A/B of a git revision's package (as c2f_head) against the working tree's, frame by frame in one process:

    rm -rf /tmp/headpkg && mkdir -p /tmp/headpkg && git archive HEAD c2f_pose_ros | tar -x -C /tmp/headpkg \
      && mv /tmp/headpkg/c2f_pose_ros /tmp/headpkg/c2f_head \
      && grep -rl c2f_pose_ros /tmp/headpkg/c2f_head --include=*.py | xargs sed -i 's/c2f_pose_ros/c2f_head/g'
    PYTHONPATH=.:/tmp/headpkg python docs/eval/speed/s16/tools/code_ab.py PRODUCT N [THREADS]
"""
import sys, importlib, numpy as np, torch
torch.set_num_threads(int(sys.argv[3]) if len(sys.argv) > 3 else 2)
name, n = sys.argv[1], int(sys.argv[2])
rows = {}
mods = {}
for pkg in ("c2f_head", "c2f_pose_ros"):
    E = importlib.import_module(pkg + ".estimation.estimator"); ev = importlib.import_module(pkg + ".estimation.evaluation")
    lg = importlib.import_module(pkg + ".models.decoder_training"); pr = importlib.import_module(pkg + ".products")
    p = pr.load_product(name); G = lg.load_generator(p, "learned")
    mods[pkg] = (E.CoarseToFineEstimator(G, E.EstimatorConfig()), ev, p, G, ev.make_test_set(p, G.cfg.native_camera, n=n, case=__import__("os").environ.get("CASE", "gt")))
    rows[pkg] = []
for i in range(n):
    for pkg, (est, ev, p, G, frames) in mods.items():
        rows[pkg] += ev.evaluate(est, p, [frames[i]], G.cfg.native_camera)
for pkg, r in rows.items():
    est, ev, p, G, frames = mods[pkg]
    s = ev.summarize(r, p.diameter_m)
    print(f"{name} {pkg}: rot {s['rx_deg_mean']:.2f}/{s['ry_deg_mean']:.2f}/{s['rz_deg_mean']:.2f} t {s['tx_mm_mean']:.2f}/{s['ty_mm_mean']:.2f}/{s['tz_mm_mean']:.2f} fail {s['failure_rate_30deg']:.2f} it {s['iterations_mean']:.0f} median {s['time_s_median']:.3f} s mean {s['time_s_mean']:.3f} s", flush=True)
    print("   per-frame rot", [round(x["rot_deg"], 1) for x in r], flush=True)
