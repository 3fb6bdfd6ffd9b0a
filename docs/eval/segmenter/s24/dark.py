"""python dark.py PRODUCT: the segmenter's label accuracy on product pixels by brightness (max channel), from diag.py's npz."""
import sys, numpy as np
d = np.load(f"diag_{sys.argv[1]}.npz")  # written by diag.py
bins = [0, 20, 40, 70, 110, 256]
tot = np.zeros(5); ok = np.zeros(5); bgfp = np.zeros(5); bgtot = np.zeros(5)
for k in d.files:
    if not k.startswith("rgb"): continue
    i = k[3:]; rgb, gt, lab = d[k], d["gt" + i], d["lab" + i]
    v = rgb.max(-1)
    b = np.digitize(v, bins) - 1
    for j in range(5):
        m = (gt > 0) & (b == j); tot[j] += m.sum(); ok[j] += (lab[m] == gt[m]).sum()
        m2 = (gt == 0) & (b == j); bgtot[j] += m2.sum(); bgfp[j] += (lab[m2] > 0).sum()
for j in range(5):
    print(f"brightness {bins[j]:3d}-{bins[j+1]:3d}: product px {tot[j]/tot.sum():.3f} share, acc {ok[j]/max(tot[j],1):.3f}; bg fp {bgfp[j]:.0f}")
print("errors share by bin:", np.round((tot - ok) / (tot - ok).sum(), 3))
