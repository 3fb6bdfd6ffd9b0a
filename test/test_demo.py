"""The README's demo (c2f_demo) as a user runs it: a shipped bag through the real nodes, grasp included."""

import shutil
import subprocess
from pathlib import Path

from ros_harness import free_domain_id

BAGS = Path(__file__).resolve().parent / "data" / "bags"


def test_demo_runs_a_shipped_bag_through_every_node(tmp_path):
    """frame_replay -> segmentation_node -> pose_node (default gate) -> grasp_node in sim, each a process:
    both cup soup frames are published within the per-frame bars and picked and placed in the simulated cell."""
    out = tmp_path / "report"
    run = subprocess.run([shutil.which("c2f_demo"), "--bags", str(BAGS / "cupsoup"), "--out", str(out),
                          "--domain-id", str(free_domain_id(61))], capture_output=True, text=True, timeout=400)
    assert run.returncode == 0, run.stdout + run.stderr
    report = (out / "report.md").read_text()
    assert "masks: segmenter" in report and "poses published: 2, rejected by pose_node: 0" in report, report
    assert "grasp_node in sim: 2 of 2 published poses picked and placed" in report, report
    rows = [line.split() for line in report.splitlines() if line.startswith("cupsoup ")]
    assert len(rows) == 2 and all(float(r[2]) < 10 and float(r[3]) < 15 for r in rows), report
    assert len(list((out / "overlays").glob("cupsoup_*.png"))) == 2 and (out / "convergence_cupsoup.png").is_file()
