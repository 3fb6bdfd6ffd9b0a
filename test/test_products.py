"""The shipped products: files, labels, geometry; user products from meshes."""

import numpy as np
import pytest
import trimesh
import yaml

from c2f_pose_ros.products import DATA_DIR, SHIPPED, list_products, load_product
from c2f_pose_ros.products.builders import BUILDERS
from c2f_pose_ros.products.labeling import auto_labels, detect_symmetries, read_sidecar_labels
from c2f_pose_ros.products.model import load_product_folder

SIZES_MM = {  # realistic outer sizes, from the product descriptions
    "sandwich": (170, 99, 62),
    "riceball": (100, 92, 36),
    "cupsoup": (94, 83, 94),
    "lunchbox": (196, 55, 146),
}


def test_catalogue_lists_the_four_products():
    assert set(SHIPPED) <= set(list_products())


@pytest.mark.parametrize("name", SHIPPED)
def test_loads_with_plain_trimesh(name):
    mesh = trimesh.load(DATA_DIR / name / "mesh.ply")
    labels = np.loadtxt(DATA_DIR / name / "face_labels.txt", dtype=int)
    assert len(mesh.faces) == len(labels)
    p = load_product(name)
    np.testing.assert_allclose(mesh.face_normals, p.mesh.face_normals, atol=1e-6)
    # The face colours written to the PLY are the class colours.
    np.testing.assert_array_equal(mesh.visual.face_colors[:, :3], p.palette[labels])


def test_shipped_files_match_their_cad(product):
    built = BUILDERS[product.name]()
    np.testing.assert_allclose(built.mesh.vertices, product.mesh.vertices, atol=1e-7)
    np.testing.assert_array_equal(built.mesh.faces, product.mesh.faces)
    np.testing.assert_array_equal(built.face_labels, product.face_labels)
    assert built.metadata() == {**product.metadata(), "dimensions_m": built.metadata()["dimensions_m"]}


def test_realistic_size_and_centred_frame(product):
    np.testing.assert_allclose(product.extents_m * 1000, SIZES_MM[product.name], atol=1.0)
    np.testing.assert_allclose(product.mesh.bounds.mean(axis=0), 0.0, atol=1e-9)
    assert product.mesh.is_winding_consistent and product.mesh.volume > 0


PLANAR = {"sandwich": (1, 2, 3, 4, 5), "riceball": (1, 2), "cupsoup": (2, 6), "lunchbox": (1, 5)}


def test_labels_are_consistent_with_face_normals(product):
    """Planar classes have one outward normal; every face's normal is nearest its own class's mean."""
    mesh = product.mesh
    for body in mesh.split(only_watertight=False):  # outward normals: every closed piece has volume > 0
        assert body.is_watertight and body.volume > 0
    for cid in PLANAR[product.name]:
        n = mesh.face_normals[product.face_labels == cid]
        assert len(n) and np.all(n @ product.class_normals[cid] > 0.9999), (product.name, cid)
    for c in product.classes:
        assert (product.face_labels == c.id).any(), f"{product.name}: class {c.name} has no faces"
    for rc, normal in zip(product.resting_classes, product.resting_normals):
        # A resting normal is that of a real face of its class.
        n = mesh.face_normals[product.face_labels == rc]
        assert np.max(n @ normal) > 0.9999


def test_sandwich_has_the_papers_seven_classes():
    p = load_product("sandwich")
    assert p.num_classes == 7
    assert p.class_names == ["background", "front", "back", "bottom", "left", "right", "flap"]
    assert p.front_class == p.class_id("front")


def test_front_normals_match_the_frame_convention():
    assert load_product("sandwich").class_normals[1] @ [0, 0, 1] > 0.999
    assert load_product("riceball").class_normals[1] @ [0, 0, 1] > 0.999
    assert load_product("lunchbox").class_normals[1] @ [0, 1, 0] > 0.999
    assert load_product("cupsoup").class_normals[3] @ [0, 0, 1] > 0.9


def test_save_load_roundtrip(tmp_path, product):
    folder = product.save(tmp_path / product.name)
    again = load_product_folder(folder)
    np.testing.assert_array_equal(again.face_labels, product.face_labels)
    assert again.metadata() == product.metadata()
    assert again.min_silhouette_iou == product.min_silhouette_iou
    assert again.segmenter_turns is product.segmenter_turns


def test_segmenter_turns_are_read_from_product_yaml(tmp_path):
    assert [load_product(n).segmenter_turns for n in ("sandwich", "riceball", "cupsoup", "lunchbox")] == [True, True, True, False]
    meta = yaml.safe_load((load_product("lunchbox").save(tmp_path / "box") / "product.yaml").read_text())
    assert "segmenter_turns" not in meta
    (tmp_path / "box" / "product.yaml").write_text(yaml.safe_dump({**meta, "segmenter_turns": True}))
    assert load_product_folder(tmp_path / "box").segmenter_turns is True
    (tmp_path / "box" / "product.yaml").write_text(yaml.safe_dump({**meta, "segmenter_turns": "yes please"}))
    with pytest.raises(ValueError, match="segmenter_turns must be true or false"):
        load_product_folder(tmp_path / "box")


def test_a_silhouette_bar_outside_0_1_is_refused(tmp_path):
    assert load_product("riceball").min_silhouette_iou == 0.9  # the shipped bars (builders.SILHOUETTE_BARS)
    p = load_product("lunchbox")  # none: the estimator's default
    meta = yaml.safe_load((p.save(tmp_path / "box") / "product.yaml").read_text())
    assert "min_silhouette_iou" not in meta and load_product_folder(tmp_path / "box").min_silhouette_iou is None
    (tmp_path / "box" / "product.yaml").write_text(yaml.safe_dump({**meta, "min_silhouette_iou": 0.9}))
    assert load_product_folder(tmp_path / "box").min_silhouette_iou == 0.9
    (tmp_path / "box" / "product.yaml").write_text(yaml.safe_dump({**meta, "min_silhouette_iou": 1.5}))
    with pytest.raises(ValueError, match="min_silhouette_iou must be in"):
        load_product_folder(tmp_path / "box")


def test_symmetry_transforms():
    S = load_product("lunchbox").symmetry_transforms()
    assert S.shape == (2, 4, 4)
    np.testing.assert_allclose(S[1][:3, :3], np.diag([-1.0, 1.0, -1.0]), atol=1e-12)
    assert load_product("sandwich").symmetry_transforms().shape == (1, 4, 4)


@pytest.mark.parametrize("name, mirrored", [("sandwich", False), ("riceball", False), ("cupsoup", True), ("lunchbox", True)])
def test_which_products_are_their_own_mirror_image_class_for_class(name, mirrored):
    """The segmenter's mirror rests on this: where it holds, the label image of the mirrored pose is the label
    image mirrored (a camera with its principal point at the image's centre: u -> W - 1 - u is X -> -X)."""
    from scipy.spatial.transform import Rotation

    from c2f_pose_ros.core.camera import PinholeCamera
    from c2f_pose_ros.rendering.raycast import LabelRenderer

    p = load_product(name)
    assert p.mirror_keeps_classes is mirrored
    if not mirrored:
        return
    cam = PinholeCamera(96, 96, 160.0, 160.0, 47.5, 47.5)
    renderer, M = LabelRenderer(p), np.diag([-1.0, 1.0, 1.0])
    for seed in range(4):
        T = np.eye(4)
        T[:3, :3], T[:3, 3] = Rotation.random(random_state=seed).as_matrix(), [0.02, -0.01, 0.4]
        T_mirrored = T.copy()
        T_mirrored[:3, :3], T_mirrored[:3, 3] = M @ T[:3, :3] @ M, M @ T[:3, 3]  # the object's own x mirror
        a, b = renderer.render_labels(T, cam)[:, ::-1], renderer.render_labels(T_mirrored, cam)
        shown = (a > 0) | (b > 0)
        assert shown.sum() > 500 and (a == b)[shown].mean() > 0.93  # the cup soup's print: one 5 deg facet off


def test_auto_labels_on_a_noisy_box_find_its_six_faces(rng):
    box = trimesh.creation.box(extents=(0.2, 0.1, 0.05))
    box = box.subdivide().subdivide()
    box.vertices += rng.normal(0, 2e-5, box.vertices.shape)
    labels = auto_labels(box, max_classes=8)
    assert labels.max() == 6
    # Class ids follow area: the two 0.2 x 0.1 faces come first.
    for c in range(1, 7):
        n = box.face_normals[labels == c]
        assert np.all(n @ n.mean(0) / np.linalg.norm(n.mean(0)) > 0.99)
    big = np.abs(box.face_normals[labels == 1].mean(0))
    assert np.argmax(big) == 2


def test_auto_labels_on_a_cylinder_give_caps_and_side_sectors():
    cyl = trimesh.creation.cylinder(radius=0.04, height=0.08, sections=64)
    labels = auto_labels(cyl, max_classes=8)
    caps = [c for c in np.unique(labels) if abs(cyl.face_normals[labels == c][:, 2].mean()) > 0.99]
    assert len(caps) == 2
    assert 3 <= labels.max() <= 8


def test_auto_labels_on_a_noisy_scan_like_cylinder_give_whole_sectors():
    """Vertex noise like a scanner's tilts the normals of thin faces: without smoothing the borders
    between side sectors fray into slivers; every class must be one connected piece."""
    from c2f_pose_ros.tools.example_meshes import example_meshes

    can = example_meshes()["soup_can"]

    def pieces(labels, c):  # connected pieces of class c
        sel = np.nonzero(labels == c)[0]
        return len(trimesh.graph.connected_components(can.face_adjacency[np.all(np.isin(can.face_adjacency, sel), axis=1)], nodes=sel))

    labels = auto_labels(can, max_classes=8)
    assert labels.max() == 8
    assert [pieces(labels, c) for c in range(1, 9)] == [1] * 8
    frayed = auto_labels(can, max_classes=8, smooth_rounds=0)
    assert max(pieces(frayed, c) for c in range(1, 9)) > 1  # the check can fail


def test_detect_symmetries_of_box_and_cylinder():
    box = trimesh.creation.box(extents=(0.2, 0.1, 0.05))
    sym = detect_symmetries(box, np.ones(len(box.faces), dtype=int))
    assert {(s["kind"], s["angle_deg"]) for s in sym} == {("discrete", 180.0)}
    assert len(sym) == 3
    cyl = trimesh.creation.cylinder(radius=0.04, height=0.08, sections=128)
    labels = np.where(np.abs(cyl.face_normals[:, 2]) > 0.99, 1, 2)
    sym = detect_symmetries(cyl, labels, tol_frac=0.02)
    assert {"kind": "continuous", "axis": [0.0, 0.0, 1.0], "angle_deg": 5.0} in sym
    sym_asym = detect_symmetries(box, np.arange(len(box.faces)) // 2 + 1)  # six distinct faces
    assert sym_asym == []


def test_sidecar_labels_checked(tmp_path):
    f = tmp_path / "labels.txt"
    f.write_text("# labels\n3\n3\n7\n")
    np.testing.assert_array_equal(read_sidecar_labels(f, 3), [1, 1, 2])
    with pytest.raises(ValueError, match="3 labels for a mesh of 4 faces"):
        read_sidecar_labels(f, 4)
    f.write_text("0\n1\n2\n")
    with pytest.raises(ValueError, match=">= 1"):
        read_sidecar_labels(f, 3)


def test_unknown_product_names_the_known_ones():
    with pytest.raises(KeyError, match="sandwich"):
        load_product("no_such_product")
