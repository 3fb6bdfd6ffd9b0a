"""Session 36: score rules that pick one first-pass candidate per frame, from ``candidates.py``'s records.

    PYTHONPATH=. .venv/bin/python docs/eval/segmenter/s36/choose.py docs/eval/segmenter/s36/cand_sandwich_2024.npz [...]
"""

from __future__ import annotations

import sys

import numpy as np


def pooled(iu: np.ndarray) -> float:
    """Mean surface IoU of a set from its frames' (F, 2, C-1) intersections and unions (summed over the set)."""
    i, u = iu[:, 0].sum(0), iu[:, 1].sum(0)
    ok = u > 0
    return float((i[ok] / u[ok]).mean())


def pick(d: dict, first: int, score) -> np.ndarray:
    """(F, 2, C-1) the chosen candidate's intersections and unions per frame (``score(d, rows)`` -> the row to keep)."""
    frames = np.unique(d["frame"]).astype(int)
    out = []
    for f in frames:
        rows = np.flatnonzero((d["frame"] == f) & (d["first"] == first))
        if not len(rows):
            rows = np.flatnonzero((d["frame"] == f) & (d["first"] == -1))
            out.append(d["iu"][rows[0]])
            continue
        out.append(d["iu"][score(d, rows)])
    return np.stack(out)


def by(feature: str, sign: float = 1.0):
    return lambda d, rows: rows[int(np.argmax(sign * d[feature][rows]))]


RULES = {
    "largest (shipped)": lambda d, rows: rows[int(np.argmin(d["rank"][rows]))],
    "oracle (best true-box IoU)": by("true_box_iou"),
    "second-pass area": by("area2"),
    "second-pass confidence": by("conf2"),
    "second-pass fg prob": by("fg2"),
    "second-pass mass": by("mass2"),
    "consistency": by("consist"),
    "first-pass fg prob": by("fg1"),
    "first-pass conf": by("conf1"),
    "conf2 x consist": lambda d, rows: rows[int(np.argmax(d["conf2"][rows] * d["consist"][rows]))],
    "fg2 x consist": lambda d, rows: rows[int(np.argmax(d["fg2"][rows] * d["consist"][rows]))],
    "conf2 x fg2": lambda d, rows: rows[int(np.argmax(d["conf2"][rows] * d["fg2"][rows]))],
    "fg1 x area1^0.5": lambda d, rows: rows[int(np.argmax(d["fg1"][rows] * np.sqrt(d["area1"][rows])))],
}


def main() -> None:
    for path in sys.argv[1:]:
        d = dict(np.load(path))
        print(path)
        for name, rule in RULES.items():
            cells = "   ".join(f"{label} {pooled(pick(d, k, rule)):.3f}" for k, label in enumerate(("centred", "three squares", "two squares"))
                             if (d["first"] == k).any())
            print(f"  {name:<28} {cells}")


if __name__ == "__main__":
    main()
