"""The exact geometry of the crop decoder: viewing rays, allocentric rotations, the crop warp.

A virtual camera at the real camera's centre is turned onto the ray through the object
centre (``R_ray``) and given a focal length proportional to the distance, so the object
appears at one size, centred, in every crop. In that camera the object's pose is
``(R_allo, (0, 0, |t|))`` with the allocentric rotation ``R_allo = R_ray^T R``: the
crop depends on ``R_allo`` and ``|t|`` only. Placing the crop into the real image is the
homography ``K R_ray K_v^-1``; this module samples it backwards with ``grid_sample``,
differentiably in ``q`` and ``t``.

Shapes: B = batch, C = classes, S = crop side, N = output side.
"""

from __future__ import annotations

import numpy as np
import torch
import torch.nn.functional as F

from c2f_pose_ros.core.camera import PinholeCamera


def ray_rotation(t: torch.Tensor, eps: float = 1e-9) -> torch.Tensor:
    """The minimal rotation ``R_ray`` (B, 3, 3) taking the optical axis (0, 0, 1) onto ``t / |t|``.

    Closed-form Rodrigues: ``I + [k]x + [k]x^2 / (1 + r_z)`` with ``k = z x r``; smooth for
    every ray in front of the camera (r_z > -1).

    Args:
        t: (B, 3) object centres in the camera frame, metres (z > 0).
    """
    r = t / t.norm(dim=-1, keepdim=True).clamp_min(eps)
    a = (1.0 + r[..., 2:3]).clamp_min(eps).reciprocal()[..., None]  # (B, 1, 1)
    e = r * r.new_tensor([1.0, 1.0, 0.0])  # (r_x, r_y, 0)
    ez = r.new_tensor([0.0, 0.0, 1.0])
    # I + [k]x + [k]x^2 a = diag(1, 1, 0) - a e e^T + r z^T - z e^T: few tensor operations (this runs, and is
    # back-propagated through, several times in every estimator iteration).
    return r.new_tensor([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 0.0]]) - a * (e[..., :, None] * e[..., None, :]) + r[..., :, None] * ez - ez[:, None] * e[..., None, :]


def allocentric(R: torch.Tensor, t: torch.Tensor) -> torch.Tensor:
    """``R_allo = R_ray(t)^T R`` (B, 3, 3): the rotation as seen along the viewing ray."""
    return ray_rotation(t).transpose(-1, -2) @ R


def egocentric(R_allo: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Inverse of :func:`allocentric` in NumPy: ``R = R_ray(t) R_allo`` (B, 3, 3)."""
    Rr = ray_rotation(torch.as_tensor(np.asarray(t, dtype=np.float64).reshape(-1, 3))).numpy()
    return Rr @ np.asarray(R_allo, dtype=np.float64).reshape(-1, 3, 3)


def crop_focal_px(distance_m, crop_px: int, diameter_m: float, fill: float):
    """Focal length (px) of the virtual crop camera: the object's diameter spans ``fill * crop_px``."""
    return fill * crop_px * distance_m / diameter_m


def crop_camera(distance_m: float, crop_px: int, diameter_m: float, fill: float) -> PinholeCamera:
    """The virtual crop camera (centred principal point) for a distance, as a :class:`PinholeCamera`."""
    f = float(crop_focal_px(distance_m, crop_px, diameter_m, fill))
    c = (crop_px - 1) / 2.0
    return PinholeCamera(crop_px, crop_px, f, f, c, c)


def warp_crops(crops: torch.Tensor, t: torch.Tensor, camera: PinholeCamera, diameter_m: float, fill: float,
               turn_rad: torch.Tensor | None = None) -> torch.Tensor:
    """Place object-centred class-probability crops into full images of ``camera``.

    Every output pixel's ray is turned into the virtual camera (``R_ray^T``), projected
    with the virtual intrinsics, and the crop is sampled bilinearly there. Outside the
    crop the foreground classes are 0 and the background takes the rest (channel 0 =
    1 - sum of the others), so the output is again a probability image.

    Args:
        crops: (B, C, S, S) class probabilities, channel 0 = background.
        t: (B, 3) object centres in the camera frame, metres.
        camera: the output camera (e.g. the 80x80 square view); N = camera.width = camera.height.
        diameter_m: product diameter used by the decoder's virtual camera.
        fill: the decoder's crop fill factor.
        turn_rad: (B,) optional: place the crops of ``Rz(turn) R_allo`` instead of ``R_allo``'s, a
            turn of the product about the viewing ray (radians; the crop camera's z axis). Exact:
            that turn rotates the crop camera's image about its centre.

    Returns:
        (B, C, H, W) class probabilities in ``camera``.
    """
    return sample_crops(crops, crop_grid(t, camera, crops.shape[-1], diameter_m, fill, turn_rad))


def crop_grid(t: torch.Tensor, camera: PinholeCamera, crop_px: int, diameter_m: float, fill: float,
              turn_rad: torch.Tensor | None = None) -> torch.Tensor:
    """(B, H, W, 2) where each pixel of ``camera`` samples the crops of centres ``t`` (B, 3) metres
    (``grid_sample`` coordinates, ``align_corners=True``; :func:`warp_crops`, which samples them)."""
    return grid_at_rays(crop_maps(t, crop_px, diameter_m, fill, turn_rad), ray_grid(camera, t.device))


def crop_maps(t: torch.Tensor, crop_px: int, diameter_m: float, fill: float, turn_rad: torch.Tensor | None = None) -> torch.Tensor:
    """(B, 3, 3): per crop, the map from a pixel's ray to its homogeneous ``grid_sample`` coordinates (see
    :func:`grid_at_rays`) for the centres ``t`` (B, 3) metres, turned by ``turn_rad`` (B,) about the ray."""
    tt = t.to(torch.float32)
    # Turned into the virtual camera (R_ray^T), turned back by the turn about its axis, scaled by its focal
    # length over the crop's half side (align_corners=True, the crop centre at 0). The whole warp is a few
    # tensor operations (it runs, and is back-propagated through, in every estimator iteration).
    H = ray_rotation(tt).transpose(-1, -2)  # (B, 3, 3)
    if turn_rad is not None:  # sample the unturned crop at Rz(-turn) of each point
        c, s = torch.cos(turn_rad).to(H.dtype), torch.sin(turn_rad).to(H.dtype)
        top = torch.stack([c[:, None] * H[:, 0] + s[:, None] * H[:, 1], c[:, None] * H[:, 1] - s[:, None] * H[:, 0]], dim=1)
        H = torch.cat([top, H[:, 2:]], dim=1)
    g = 2.0 * crop_focal_px(tt.norm(dim=-1), crop_px, diameter_m, fill) / (crop_px - 1)  # (B,)
    return H * torch.stack([g, g, torch.ones_like(g)], dim=-1)[:, :, None]


def grid_at_rays(maps: torch.Tensor, rays: torch.Tensor) -> torch.Tensor:
    """(B, ..., 2) ``grid_sample`` coordinates of the rays (..., 3) (e.g. ``K^-1 (u, v, 1)`` of pixels) under the
    crop maps (B, 3, 3) of :func:`crop_maps`."""
    p = torch.einsum("bij,...j->b...i", maps, rays)
    return p[..., :2] / p[..., 2:].clamp_min(1e-6)


def sample_crops(crops: torch.Tensor, grid: torch.Tensor) -> torch.Tensor:
    """(B, C, H, W) class probabilities of the crops (B, C, S, S) sampled bilinearly at ``grid`` (B, H, W, 2):
    outside the crop the foreground classes are 0 and the background takes the rest."""
    fg = F.grid_sample(crops[:, 1:].float(), grid, mode="bilinear", padding_mode="zeros", align_corners=True)
    bg = (1.0 - fg.sum(dim=1, keepdim=True)).clamp_min(0.0)
    return torch.cat([bg, fg], dim=1).to(crops.dtype)


def ray_grid(camera: PinholeCamera, device) -> torch.Tensor:
    """(H, W, 3) float32 rays ``K^-1 (u, v, 1)`` of every pixel of ``camera``."""
    v, u = torch.meshgrid(torch.arange(camera.height, dtype=torch.float32, device=device),
                          torch.arange(camera.width, dtype=torch.float32, device=device), indexing="ij")
    return torch.stack([(u - camera.cx) / camera.fx, (v - camera.cy) / camera.fy, torch.ones_like(u)], dim=-1)


def crop_view(image: torch.Tensor, t: torch.Tensor, camera: PinholeCamera, crop_px: int, diameter_m: float, fill: float,
              supersample: int = 4, turn_rad=0.0) -> torch.Tensor:
    """The inverse of :func:`warp_crops`: ``image`` as the virtual crop camera of the centre ``t`` sees it.

    Every crop pixel is the mean of ``supersample``^2 nearest samples of ``image`` (an area
    average, like the area-downsampled labels the crops are trained on); outside ``image`` is
    background. Comparing this with G's crops scores rotations at a translation without warping
    each crop into the image.

    Args:
        image: (C, H, W) class probabilities or one-hot in ``camera``, channel 0 = background.
        t: (3,) object centre in the camera frame, metres (z > 0).
        crop_px: S, the crop side.
        turn_rad: the view of a crop camera turned by this angle about its axis: a crop ``P`` of ``R_allo``
            compared with it scores ``Rz(turn) R_allo`` (the crop of that rotation is ``P`` turned,
            :func:`warp_crops`), so one crop scores every turn about the viewing ray. A float, or a
            sequence of T angles: the T views at once.

    Returns:
        (C, S, S) class probabilities; (T, C, S, S) for T turns.
    """
    S, k = crop_px, supersample
    tt = torch.as_tensor(t, dtype=torch.float32).reshape(1, 3)
    f_v = float(crop_focal_px(float(tt.norm()), S, diameter_m, fill))
    pos = torch.arange(S * k, dtype=torch.float32) / k + (0.5 / k - 0.5)  # sub-pixel centres in crop pixels
    yv, xv = torch.meshgrid(pos, pos, indexing="ij")
    c_v = (S - 1) / 2.0
    turns = torch.as_tensor(turn_rad, dtype=torch.float32).reshape(-1, 1, 1)  # (T, 1, 1)
    c, s = torch.cos(turns), torch.sin(turns)
    xv, yv = c * (xv - c_v) - s * (yv - c_v), s * (xv - c_v) + c * (yv - c_v)  # (T, Sk, Sk) offsets from the centre, turned
    rays_v = torch.stack([xv / f_v, yv / f_v, torch.ones_like(xv)], dim=-1)  # (T, Sk, Sk, 3)
    rays = rays_v @ ray_rotation(tt)[0].T  # R_ray applied to every virtual ray
    z = rays[..., 2].clamp_min(1e-6)
    u = camera.fx * rays[..., 0] / z + camera.cx
    v = camera.fy * rays[..., 1] / z + camera.cy
    H, W = image.shape[-2:]
    grid = torch.stack([u / (W - 1) * 2 - 1, v / (H - 1) * 2 - 1], dim=-1).reshape(1, -1, S * k, 2)  # the T views stacked in rows
    fg = F.grid_sample(image[None, 1:].float(), grid, mode="nearest", padding_mode="zeros", align_corners=True)
    fg = F.avg_pool2d(fg, k)[0].unflatten(1, (len(turns), S)).transpose(0, 1)  # (T, C - 1, S, S)
    out = torch.cat([(1.0 - fg.sum(dim=1, keepdim=True)).clamp_min(0.0), fg], dim=1)
    return out[0] if np.ndim(turn_rad) == 0 else out
