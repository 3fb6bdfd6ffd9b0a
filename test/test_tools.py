"""The product command-line tools, run as real processes from the installed console scripts."""

import shutil
import subprocess

import numpy as np
import pytest
import trimesh

from c2f_pose_ros.products import load_product
from c2f_pose_ros.products.model import load_product_folder


def _run(*args):
    exe = shutil.which(args[0])
    assert exe, f"console script {args[0]} is not installed"
    return subprocess.run([exe, *args[1:]], capture_output=True, text=True, timeout=120)


def test_add_product_from_a_millimetre_obj(tmp_path):
    mesh = trimesh.creation.box(extents=(120.0, 60.0, 30.0))  # a user's box, in mm
    mesh.apply_translation([500.0, 20.0, 0.0])  # origin far from the centre
    mesh.export(tmp_path / "box.obj")
    out = _run("c2f_add_product", "--mesh", str(tmp_path / "box.obj"), "--name", "my_box", "--out", str(tmp_path / "cat"))
    assert out.returncode == 0, out.stderr
    p = load_product_folder(tmp_path / "cat" / "my_box")
    np.testing.assert_allclose(sorted(p.extents_m), [0.03, 0.06, 0.12], atol=1e-9)
    np.testing.assert_allclose(p.mesh.bounds.mean(0), 0.0, atol=1e-9)
    assert p.num_classes == 7  # six faces + background
    assert (tmp_path / "cat" / "my_box" / "labels_preview.png").stat().st_size > 1000
    assert p.front_class == 1 and p.resting_classes


def test_add_product_with_sidecar_labels(tmp_path):
    mesh = trimesh.creation.box(extents=(0.1, 0.1, 0.1))
    mesh.export(tmp_path / "cube.ply")
    labels = np.where(mesh.face_normals[:, 2] > 0.5, 2, 1)
    np.savetxt(tmp_path / "cube.txt", labels, fmt="%d")
    out = _run("c2f_add_product", "--mesh", str(tmp_path / "cube.ply"), "--labels", str(tmp_path / "cube.txt"), "--name", "cube", "--out", str(tmp_path))
    assert out.returncode == 0, out.stderr
    p = load_product_folder(tmp_path / "cube")
    np.testing.assert_array_equal(p.face_labels, labels)
    # Only the +z face differs: the labelled cube is symmetric about z only (90 deg).
    assert [(s.kind, s.axis, s.angle_deg) for s in p.symmetries] == [("discrete", (0.0, 0.0, 1.0), 90.0)]


@pytest.mark.parametrize("content,msg", [("not a mesh", "no triangle mesh"), (None, "such file")])
def test_add_product_bad_input_is_a_clean_error(tmp_path, content, msg):
    path = tmp_path / "bad.obj"
    if content is not None:
        path.write_text(content)
    out = _run("c2f_add_product", "--mesh", str(path), "--name", "bad", "--out", str(tmp_path))
    assert out.returncode == 2
    assert "error" in out.stderr and "Traceback" not in out.stderr


def test_make_products_rewrites_identical_files(tmp_path):
    out = _run("c2f_make_products", "--out", str(tmp_path), "riceball")
    assert out.returncode == 0, out.stderr
    again = load_product_folder(tmp_path / "riceball")
    np.testing.assert_array_equal(again.face_labels, load_product("riceball").face_labels)


def test_bench_nodes_summary_from_demo_rows():
    """c2f_bench_nodes' figures: medians over published frames, overhead = latency - segmentation - estimator,
    tracking rate after the first pose (the acquisition), rejected frames answered but not counted as poses."""
    from c2f_pose_ros.tools.bench_nodes import format_row, summary_row

    rows = [{"published": True, "rot_deg": 1.0, "trans_mm": 2.0, "latency_s": 2.0, "seg_s": 0.05, "estimator_s": 1.9, "arrival_s": 10.0}]
    rows += [{"published": True, "rot_deg": 1.0, "trans_mm": 2.0, "latency_s": 0.25, "seg_s": 0.05, "estimator_s": 0.15, "arrival_s": 12.0 + 0.2 * k}
             for k in range(6)]
    rows += [{"published": False, "rot_deg": 30.0, "seg_s": 0.05, "estimator_s": 0.2}, {"published": False}]
    s = summary_row("lunchbox", "tracking", rows)
    assert (s["frames"], s["answered"], s["poses"]) == (9, 8, 7)
    assert s["latency_med"] == 0.25 and np.isnan(s["overhead"])
    assert abs(summary_row("lunchbox", "continuous", rows)["overhead"] - 0.05) < 1e-12
    assert abs(s["rate_hz"] - 5.0) < 1e-9  # 5 intervals of 0.2 s after the first pose
    assert np.isnan(summary_row("lunchbox", "continuous", rows)["rate_hz"])
    assert (s["rot_med"], s["trans_med"]) == (1.0, 2.0)  # the rejected 30 deg estimate is not a published pose
    assert format_row(s).split()[:5] == ["lunchbox", "tracking", "9", "8", "7"]
