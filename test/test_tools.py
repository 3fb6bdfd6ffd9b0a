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
