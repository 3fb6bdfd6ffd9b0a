"""Face analysis: visible faces, the widest graspable one, the suction point, rejections with reasons."""

import numpy as np
import pytest

from c2f_pose_ros.core.camera import PinholeCamera
from c2f_pose_ros.core.geometry import look_at_rotation, make_transform, rotation_about
from c2f_pose_ros.grasping.faces import (
    analyze_faces,
    cup_contact,
    planar_faces,
    resting_faces,
    sealing_points,
    suction_faces,
    suction_point,
    widest_graspable_face,
)
from c2f_pose_ros.products import load_product

CAM = PinholeCamera.realsense_d435_color()
UP = np.array([0.0, 0.0, -1.0])  # camera looking straight down at the table


def _resting(product, class_id, yaw=0.3, t=(0.0, 0.0, 0.45)):
    """``T_cam_obj`` with ``class_id``'s face on the table under a downward-looking camera."""
    n = product.support_normal(class_id)
    R_rest_obj = look_at_rotation(-n).T  # the resting normal to -z of the table frame
    R_cam_table = look_at_rotation(UP)
    return make_transform(R_cam_table @ rotation_about([0, 0, 1], yaw) @ R_rest_obj, t)


@pytest.mark.parametrize(
    "name,rest_on,expected_face",
    [
        ("sandwich", "back", "front"),
        ("sandwich", "front", "back"),
        ("sandwich", "bottom", None),  # standing on its long side: the two slopes are 45 deg, the ridge flap is not graspable
        ("riceball", "back", "front"),
        ("lunchbox", "bottom", "lid"),
        ("lunchbox", "lid", "bottom"),
        ("cupsoup", "bottom", "lid"),
    ],
)
def test_widest_graspable_face_table(name, rest_on, expected_face):
    p = load_product(name)
    cands = analyze_faces(p, _resting(p, p.class_id(rest_on)), CAM, UP)
    best = widest_graspable_face(cands)
    if expected_face is None:
        assert best is None or p.class_names[best.face.class_id] in ("left", "right")
    else:
        assert best is not None and p.class_names[best.face.class_id] == expected_face
        assert best.tilt_deg < 1.0
        # Visible faces come first by projected area; the one on the table is rejected as such.
        down = [c for c in cands if p.class_names[c.face.class_id] == rest_on and c.face.area_m2 > 1e-3]
        assert down and all(c.reason in ("facing the table", "hidden", "too steep") for c in down)


def test_rejection_reasons():
    p = load_product("sandwich")
    cands = analyze_faces(p, _resting(p, p.class_id("back")), CAM, UP)
    reasons = {(p.class_names[c.face.class_id], c.reason) for c in cands}
    assert ("flap", "not graspable") in reasons
    assert ("back", "facing the table") in reasons
    assert any(r == "too steep" for _, r in reasons)
    tiny = analyze_faces(p, _resting(p, p.class_id("back")), CAM, UP, cup_radius_m=0.08)
    assert all(c.reason for c in tiny) and any(c.reason == "too small" for c in tiny)


def test_suction_point_is_inset_and_near_the_centre_of_mass():
    p = load_product("lunchbox")
    lid = next(f for f in planar_faces(p) if f.class_id == p.class_id("lid"))
    # The centre of mass projects inside: the point is the projection itself.
    pt = suction_point(lid, np.zeros(3), inset_m=0.02)
    np.testing.assert_allclose(pt[[0, 2]], 0.0, atol=1e-9)
    np.testing.assert_allclose(pt @ lid.normal_obj, lid.origin_obj @ lid.normal_obj, atol=1e-9)
    # A centre of mass far to one side is clamped to the inset outline.
    pt = suction_point(lid, np.array([0.5, 0.0, 0.0]), inset_m=0.02)
    assert pt[0] == pytest.approx(0.196 / 2 - 0.02, abs=1e-6)
    assert suction_point(lid, np.zeros(3), inset_m=0.2) is None


def test_projected_area_matches_the_face_size_seen_head_on():
    p = load_product("lunchbox")
    cands = analyze_faces(p, _resting(p, p.class_id("bottom"), t=(0.0, 0.0, 0.5)), CAM, UP)
    lid = widest_graspable_face(cands)
    assert lid.projected_area_m2 == pytest.approx(0.196 * 0.146, rel=0.03)


def _cup_at(point, normal, tilt_deg=0.0):
    """``T_obj_tcp`` of a cup at ``point`` pressing along ``-normal``, its axis tilted by ``tilt_deg``."""
    R = look_at_rotation(-np.asarray(normal, dtype=np.float64))
    return make_transform(R @ rotation_about([1, 0, 0], np.radians(tilt_deg)), point)


def test_cup_contact_on_a_flat_lid_its_edge_and_at_an_angle():
    p = load_product("lunchbox")
    lid = next(f for f in planar_faces(p) if f.class_id == p.class_id("lid"))
    ok = cup_contact(p, _cup_at(lid.origin_obj, lid.normal_obj), 0.01)
    assert ok.problem(p.suction.graspable_classes, 0.002, 12.0, (-0.001, 0.008)) == ""
    assert ok.press_m == pytest.approx(0.0, abs=1e-6) and ok.tilt_deg < 0.1 and ok.warp_m < 1e-6
    pressed = cup_contact(p, _cup_at(lid.origin_obj - 0.004 * lid.normal_obj, lid.normal_obj), 0.01)
    assert pressed.press_m == pytest.approx(0.004, abs=1e-6)
    assert "pressed" in cup_contact(p, _cup_at(lid.origin_obj - 0.02 * lid.normal_obj, lid.normal_obj), 0.01).problem(
        p.suction.graspable_classes, 0.002, 12.0, (-0.001, 0.008))
    # Half the cup over the lid's edge: part of the rim falls off (onto the rim class or past the box).
    edge = lid.origin_obj + lid.axes_obj.T @ np.array(lid.outline.exterior.coords[0]) * 0.999
    assert cup_contact(p, _cup_at(edge, lid.normal_obj), 0.01).problem(p.suction.graspable_classes, 0.002, 12.0)
    tilted = cup_contact(p, _cup_at(lid.origin_obj, lid.normal_obj, tilt_deg=20.0), 0.01)
    assert tilted.tilt_deg == pytest.approx(20.0, abs=0.5) and "deg to the cup axis" in tilted.problem(
        p.suction.graspable_classes, 0.002, 12.0)


def test_cup_contact_on_the_cup_soup_label_bends_the_lip_as_the_curvature_says():
    p = load_product("cupsoup")
    patches = [f for f in suction_faces(p) if f.curved and f.class_id == p.class_id("label")]
    assert len(patches) >= 8  # a 110 deg panel, one patch per 10 deg
    centre = patches[0]  # the seed nearest the panel's mean normal
    assert centre.normal_obj @ p.class_normals[p.class_id("label")] > np.cos(np.radians(5.0))
    point = sealing_points(p, centre, 0.01, 0.001, 6.0)[0]
    # Radius of the cone where the cup sits (its axis is the object's y axis).
    radius = float(np.hypot(point[0], point[2]))
    for r_cup in (0.01, 0.02):
        c = cup_contact(p, _cup_at(point, centre.normal_obj), r_cup)
        sag = r_cup**2 / (2 * radius)  # a circle's sagitta over the rim's half-width
        assert 0.3 * sag < c.warp_m < 0.7 * sag and c.tilt_deg < 1.0
    assert "warps" in cup_contact(p, _cup_at(point, centre.normal_obj), 0.02).problem(p.suction.graspable_classes, 0.002, 12.0)
    # The planner's points stay on the contact strip, the inset (cup + edge margin) from the panel's top and bottom.
    y = p.mesh.vertices[p.mesh.faces[p.face_labels == p.class_id("label")]][..., 1]
    inset = 0.01 + p.suction.edge_margin_m
    points = sealing_points(p, centre, 0.01, 0.001, 6.0)
    assert len(points) > 10
    for q in points:
        assert abs(float((q - centre.origin_obj) @ centre.normal_obj)) < 1e-9
        assert q[1] - y.min() > inset * np.cos(np.radians(8.0)) and y.max() - q[1] > inset * np.cos(np.radians(8.0))


def test_resting_faces_are_every_face_a_table_can_meet():
    """Both of the lunchbox's long sides (one class) are resting faces; the underside of the cup
    soup's lid flange (lid class, facing down, 79 mm inside the bottom) is not."""
    box = load_product("lunchbox")
    sides = [f.normal_obj for f in resting_faces(box) if f.class_id == box.class_id("long_side")]
    np.testing.assert_allclose(sorted(n[2] for n in sides), [-1.0, 1.0], atol=1e-6)
    assert len(box.resting_normals) == len(box.resting_classes) == 3  # the samplers' one face per class
    cup = load_product("cupsoup")
    faces = resting_faces(cup)
    assert {f.class_id for f in faces} == set(cup.resting_classes)
    assert all(f.normal_obj[1] > 0.99 for f in faces if f.class_id == cup.class_id("lid"))  # the lid's top only
