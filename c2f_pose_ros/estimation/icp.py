"""The ICP baseline the paper compares against: point-to-plane ICP (Open3D) on a depth image.

ICP uses **depth**, which our method does not: it is given the same mask as the estimator, a
depth image with the noise and holes of a RealSense D435 looking at packaged food
(:class:`DepthNoise`, :func:`noisy_depth`), the product's mesh, and starts spread over the
rotations like the paper preset's 20 (translation from the masked points). Each start runs
point-to-plane ICP at a coarse distance (the scene points, camera frame, onto points sampled on
the mesh with its exact normals), the few with the most inliers go on to the finer distances,
and the one with the most inliers at the finest distance wins.

Open3D is an optional extra (``pip install 'open3d-cpu==0.20.0'``; on Debian it needs
``libusb-1.0-0``): nothing else in the package imports it.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import cv2
import numpy as np

from c2f_pose_ros.core.camera import PinholeCamera
from c2f_pose_ros.core.geometry import make_transform, random_rotations
from c2f_pose_ros.estimation.estimator import EstimateResult
from c2f_pose_ros.products import Product


@dataclass(frozen=True)
class DepthNoise:
    """How a RealSense D435 at 0.4-0.6 m corrupts a depth image of packaged products.

    Attributes:
        sigma_base_m, sigma_quad_per_m: axial noise std ``base + quad * z^2`` (1.6 mm at 0.45 m).
        lateral_px: std of the sub-pixel shift of the stereo match, pixels.
        edge_px: pixels within this distance of a depth edge are dropped (the SDK's filters
            remove flying pixels there).
        hole_prob: chance the product's film (transparent packaging) shows holes: the IR
            pattern is reflected or refracted away.
        hole_frac: (low, high) share of the product's pixels lost in those holes.
        quant_m: the depth unit (1 mm).
    """

    sigma_base_m: float = 0.0008
    sigma_quad_per_m: float = 0.004
    lateral_px: float = 0.3
    edge_px: int = 2
    hole_prob: float = 0.7
    hole_frac: tuple[float, float] = (0.05, 0.3)
    quant_m: float = 0.001


def noisy_depth(depth_m: np.ndarray, noise: DepthNoise, rng: np.random.Generator) -> np.ndarray:
    """(H, W) float32 depth in metres, 0 = no depth, from an exact rendered depth (0 = nothing hit)."""
    depth = np.asarray(depth_m, np.float32)
    valid = depth > 0
    out = depth + rng.normal(0.0, 1.0, depth.shape).astype(np.float32) * (noise.sigma_base_m + noise.sigma_quad_per_m * depth**2)
    if noise.lateral_px > 0:
        h, w = depth.shape
        dx, dy = (rng.normal(0.0, noise.lateral_px, 2)).astype(np.float32)
        grid_x, grid_y = np.meshgrid(np.arange(w, dtype=np.float32) + dx, np.arange(h, dtype=np.float32) + dy)
        out = cv2.remap(out, grid_x, grid_y, cv2.INTER_NEAREST)
        valid = cv2.remap(valid.astype(np.uint8), grid_x, grid_y, cv2.INTER_NEAREST) > 0
    if noise.edge_px > 0:
        # Depth edges: where the depth jumps by > 1 cm to a neighbour, or the object meets the void.
        d = np.where(valid, depth, 10.0)
        jump = np.maximum(np.abs(np.diff(d, axis=0, prepend=d[:1])), np.abs(np.diff(d, axis=1, prepend=d[:, :1]))) > 0.01
        k = 2 * noise.edge_px + 1
        valid &= cv2.dilate(jump.astype(np.uint8), np.ones((k, k), np.uint8)) == 0
    if valid.any() and rng.random() < noise.hole_prob:
        ys, xs = np.nonzero(valid)
        target = rng.uniform(*noise.hole_frac) * len(ys)
        holes = np.zeros(depth.shape, np.uint8)
        size = np.sqrt(len(ys))
        while (holes[ys, xs] > 0).sum() < target:
            i = int(rng.integers(len(ys)))
            axes = (int(rng.uniform(0.05, 0.2) * size) + 1, int(rng.uniform(0.05, 0.2) * size) + 1)
            cv2.ellipse(holes, (int(xs[i]), int(ys[i])), axes, float(rng.uniform(0, 180)), 0, 360, 1, -1)
        valid &= holes == 0
    out = np.round(out / noise.quant_m) * noise.quant_m if noise.quant_m > 0 else out
    return np.where(valid, out, 0.0).astype(np.float32)


@dataclass(frozen=True)
class ICPConfig:
    """Settings of the ICP baseline.

    Attributes:
        num_starts: initial rotations (well spread, as the paper preset's 20 random ones).
        distances_m: correspondence distances of the coarse-to-fine stages.
        iterations: ICP iterations per stage.
        keep: starts that go on from the coarsest distance to the finer ones (the most inliers).
        model_points: points sampled on the mesh (the target cloud).
        voxel_m: voxel size the scene cloud is thinned to.
        min_points: fewer valid masked depth pixels: no estimate.
        min_fitness: a result with fewer inliers (share of scene points within the finest
            distance) is flagged as failed.
        seed: seed of the starts and the model points.
    """

    num_starts: int = 20
    distances_m: tuple[float, ...] = (0.02, 0.008, 0.004)
    iterations: int = 15
    keep: int = 4
    model_points: int = 3000
    voxel_m: float = 0.002
    min_points: int = 50
    min_fitness: float = 0.6
    seed: int = 0


def _open3d():
    try:
        import open3d as o3d
    except ImportError as exc:  # an optional extra
        raise ImportError("the ICP baseline needs Open3D: pip install 'open3d-cpu==0.20.0' (Debian: apt install libusb-1.0-0)") from exc
    return o3d


class ICPBaseline:
    """Point-to-plane ICP of a masked depth image onto the product mesh (the paper's comparison)."""

    needs_depth = True

    def __init__(self, product: Product, config: ICPConfig = ICPConfig()) -> None:
        self.o3d = _open3d()
        self.product = product
        self.cfg = config
        rng = np.random.default_rng(config.seed)
        pts, face = product.mesh.sample(config.model_points, return_index=True, seed=int(rng.integers(2**31)))
        model = self.o3d.geometry.PointCloud(self.o3d.utility.Vector3dVector(np.asarray(pts, np.float64)))
        model.normals = self.o3d.utility.Vector3dVector(np.asarray(product.mesh.face_normals[face], np.float64))
        self._model = model
        self._rotations = random_rotations(config.num_starts, rng)
        self._centre_obj = np.asarray(product.center_of_mass_m, np.float64)

    def estimate(self, mask: np.ndarray, camera: PinholeCamera, depth_m: np.ndarray, init: np.ndarray | None = None) -> EstimateResult:
        """``T_cam_obj`` from the masked depth pixels.

        Args:
            mask: (H, W) class ids (0 = background), the estimator's input.
            camera: the camera of ``mask`` and ``depth_m``.
            depth_m: (H, W) depth in metres, 0 = no depth.
            init: (4, 4) ``T_cam_obj`` to start from instead of the spread starts (a prior).

        Raises:
            ValueError: mask and depth of different shapes.
        """
        t0 = time.perf_counter()
        if np.shape(mask) != np.shape(depth_m):
            raise ValueError(f"mask {np.shape(mask)} and depth {np.shape(depth_m)} differ in shape")
        v, u = np.nonzero((np.asarray(mask) > 0) & (np.asarray(depth_m) > 0))
        if len(u) < self.cfg.min_points:
            return EstimateResult(np.eye(4), float("inf"), 0.0, 0.0, 0.0, True, f"{len(u)} masked depth points (< {self.cfg.min_points})",
                                  has_pose=False, time_s=time.perf_counter() - t0)
        pts = camera.pixel_rays(u, v) * np.asarray(depth_m, np.float64)[v, u, None]  # (N, 3) camera frame, metres
        o3d = self.o3d
        scene = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(pts)).voxel_down_sample(self.cfg.voxel_m)
        centroid = pts.mean(axis=0)
        reg = o3d.pipelines.registration
        p2l = reg.TransformationEstimationPointToPlane()
        crit = reg.ICPConvergenceCriteria(max_iteration=self.cfg.iterations)
        iters = 0

        def key(res):
            return (round(res.fitness, 2), -res.inlier_rmse)

        # Every start at the coarsest distance, then the best few through the finer ones.
        if init is not None:
            starts = [np.asarray(init, np.float64)]
        else:
            # The visible surface lies in front of the centre: start the centre of mass behind the points' centroid.
            behind = centroid + centroid / np.linalg.norm(centroid) * self.product.diameter_m / 6
            starts = [make_transform(R, behind - R @ self._centre_obj) for R in self._rotations]
        runs = []
        for T_cam_obj in starts:
            runs.append(reg.registration_icp(scene, self._model, self.cfg.distances_m[0], np.linalg.inv(T_cam_obj), p2l, crit))
            iters += self.cfg.iterations
        runs = sorted(runs, key=key, reverse=True)[: self.cfg.keep]
        for dist in self.cfg.distances_m[1:]:
            runs = [reg.registration_icp(scene, self._model, dist, r.transformation, p2l, crit) for r in runs]
            iters += self.cfg.iterations * len(runs)
        res = max(runs, key=key)
        fitness, rmse = res.fitness, res.inlier_rmse
        failed = fitness < self.cfg.min_fitness
        return EstimateResult(
            T_cam_obj=np.linalg.inv(np.asarray(res.transformation)), loss=float(rmse), iou=float(fitness), face_iou=0.0, confidence=float(fitness),
            failed=failed, reason=f"fitness {fitness:.2f} < {self.cfg.min_fitness}" if failed else "",
            iterations={"icp": iters}, time_s=time.perf_counter() - t0)

