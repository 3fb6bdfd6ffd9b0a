"""Synthetic RGB frames of a product for training and testing the surface segmenter.

A frame is a background (table, shelf, tray, clutter or a user's photo), the target
product with a random texture on each surface class, optional distractor products that
may occlude it, shading with a key and a fill light, specular highlights like the
transparent film of store packaging, then blur, sensor noise, colour jitter and JPEG.
The labels are exact: they come from the same ray cast as the colours, with occluded
target pixels set to background.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import cv2
import numpy as np

from c2f_pose_ros.core.camera import PinholeCamera
from c2f_pose_ros.core.geometry import make_transform, random_rotations
from c2f_pose_ros.core.sampling import PickingArea
from c2f_pose_ros.products.model import Product
from c2f_pose_ros.rendering.raycast import MeshRaycaster
from c2f_pose_ros.rendering.textures import (
    BACKGROUND_SPLIT,
    BACKGROUND_STYLES,
    ImageBank,
    appearance_styles,
    background,
    procedural_texture,
    product_look,
    scatter_shapes,
)


@dataclass(frozen=True)
class RGBConfig:
    """Appearance randomisation of synthetic frames (all probabilities in [0, 1]).

    Attributes:
        texture_split: which texture families each surface draws from, by its appearance
            (``"train"``, ``"heldout"`` or ``"all"``; see ``APPEARANCE_STYLES``).
        background_styles: procedural background styles to draw from.
        image_dirs: folders of photos used as textures/backgrounds besides the procedural ones.
        image_prob: chance a texture or background comes from ``image_dirs`` when it has any.
        texture_scale_m: (low, high) size in metres one texture tile covers on the product.
        max_distractors: up to this many other products in the scene.
        ambient: (low, high) ambient light level.
        key_light: (low, high) key light intensity.
        specular_prob: chance of film-like specular highlights.
        specular: (low, high) specular strength.
        blur_prob: chance of Gaussian or motion blur.
        blur_sigma_px: (low, high) blur sigma.
        noise_std: (low, high) additive sensor noise std (0..1 scale).
        jitter_prob: chance of brightness/contrast/saturation/hue jitter.
        jpeg_prob: chance of JPEG re-compression at quality 40..95.
        gamma_prob: chance of a camera-response curve ``rgb ** g``, ``g`` drawn from ``gamma``: g > 1
            darkens the shaded faces against the lit ones (a harder light or a darker exposure than
            the renderer's training ambient gives), g < 1 lifts them. The training appearance draws it;
            the held-out one does not (its low ambient is the unseen counterpart).
        gamma: (low, high) range of ``g``.
        face_shade_prob: chance the target's surfaces are shaded one by one: each surface class
            then, with probability one half, has its diffuse and ambient light scaled by a factor
            drawn from ``face_shade`` (a face turned from the light, or in a shelf's shadow: the
            light of one face no longer predicts the others'). Training draws it when asked
            (``c2f_train_segmenter --face-shade-prob``; off by default: two 40-minute fine-tunings
            with it at 0.5 scored lower, session 25); the held-out appearance never does (its low
            ambient and hard key light are the unseen counterpart).
        face_shade: (low, high) range of that factor.
        shapes_prob: chance of flat textured shapes (price tags, labels, packaging) drawn over
            the background (:func:`~c2f_pose_ros.rendering.textures.scatter_shapes`), textured
            from ``texture_split``'s ``"any"`` families. The training appearance draws them; the
            held-out one does not (its ``clutter`` background is their unseen counterpart).
        look_prob: chance each surface of the target shows the product's own design
            (:func:`~c2f_pose_ros.rendering.textures.product_look`, printed once across the face)
            instead of a random texture of its appearance.
        look_seed: seed of the procedural design when the product has no photos.
    """

    texture_split: str = "all"
    background_styles: tuple[str, ...] = BACKGROUND_STYLES
    image_dirs: tuple[str, ...] = ()
    image_prob: float = 0.5
    texture_scale_m: tuple[float, float] = (0.04, 0.2)
    max_distractors: int = 2
    ambient: tuple[float, float] = (0.25, 0.6)
    key_light: tuple[float, float] = (0.4, 0.9)
    specular_prob: float = 0.6
    specular: tuple[float, float] = (0.2, 0.9)
    blur_prob: float = 0.3
    blur_sigma_px: tuple[float, float] = (0.3, 1.5)
    noise_std: tuple[float, float] = (0.0, 0.04)
    jitter_prob: float = 0.8
    jpeg_prob: float = 0.3
    gamma_prob: float = 0.0
    gamma: tuple[float, float] = (0.7, 2.0)
    face_shade_prob: float = 0.0
    face_shade: tuple[float, float] = (0.2, 0.8)
    shapes_prob: float = 0.0
    look_prob: float = 0.0
    look_seed: int = 0

    @classmethod
    def training(cls, **overrides) -> RGBConfig:
        """The segmenter's training appearance: training texture families, backgrounds and lights."""
        return cls(**{"texture_split": "train", "background_styles": BACKGROUND_SPLIT["train"], "ambient": (0.3, 0.65),
                      "shapes_prob": 0.5, "gamma_prob": 0.5, **overrides})

    @classmethod
    def heldout(cls, **overrides) -> RGBConfig:
        """Textures, backgrounds and lighting that :meth:`training` never produces."""
        return cls(**{"texture_split": "heldout", "background_styles": BACKGROUND_SPLIT["heldout"],
                      "ambient": (0.12, 0.25), "key_light": (0.9, 1.3), **overrides})


@dataclass(frozen=True)
class SyntheticFrame:
    """One synthetic frame.

    Attributes:
        rgb: (H, W, 3) uint8 RGB image.
        labels: (H, W) uint8 surface class ids of the target (0 = background, incl. distractors).
        depth_m: (H, W) float32 depth of whatever is nearest (0 = background plane).
        T_cam_obj: (4, 4) pose of the target.
    """

    rgb: np.ndarray
    labels: np.ndarray
    depth_m: np.ndarray
    T_cam_obj: np.ndarray


@dataclass
class _Layer:
    color: np.ndarray  # (H, W, 3) float32
    depth: np.ndarray  # (H, W) float32, inf where empty
    labels: np.ndarray  # (H, W) uint8


@dataclass
class RGBSynthesizer:
    """Renders :class:`SyntheticFrame`s of ``product`` with ``distractors`` around it."""

    product: Product
    config: RGBConfig = field(default_factory=RGBConfig)
    distractors: tuple[Product, ...] = ()

    def __post_init__(self) -> None:
        self._casters = {id(p): MeshRaycaster(p.mesh) for p in (self.product, *self.distractors)}
        self._images = ImageBank(self.config.image_dirs)
        self._look = product_look(self.product, self.config.look_seed) if self.config.look_prob > 0 else None
        self._look_placement = self._placements(self.product) if self._look is not None else {}

    @staticmethod
    def _placements(product: Product) -> dict[int, tuple[float, np.ndarray]]:
        """Per class, ``(scale_m, offset)`` of the box mapping that spans the design once across the face."""
        mesh = product.mesh
        labels = np.asarray(product.face_labels)
        out = {}
        for c in product.classes:
            faces = np.nonzero(labels == c.id)[0]
            axis = np.bincount(np.argmax(np.abs(mesh.face_normals[faces]), axis=1), minlength=3).argmax()
            pts = mesh.triangles[faces].reshape(-1, 3)[:, [[1, 2], [0, 2], [0, 1]][axis]]
            lo, hi = pts.min(0), pts.max(0)
            scale = float(max((hi - lo).max(), 1e-6))
            out[c.id] = (scale, -lo / scale)
        return out

    # ------------------------------------------------------------------ pieces
    def _texture(self, rng: np.random.Generator, appearance: str = "any") -> np.ndarray:
        if len(self._images) and rng.random() < self.config.image_prob:
            return self._images.sample(rng, 256, 256)
        return procedural_texture(rng, styles=appearance_styles(appearance, self.config.texture_split))

    def _background(self, rng: np.random.Generator, camera: PinholeCamera) -> np.ndarray:
        cfg = self.config
        if len(self._images) and rng.random() < cfg.image_prob:
            img = self._images.sample(rng, camera.height, camera.width)
        else:
            img = background(rng, camera.height, camera.width, styles=cfg.background_styles)
        if cfg.shapes_prob > 0 and rng.random() < cfg.shapes_prob:  # no draw at 0: held-out frames stay as they were
            img = scatter_shapes(rng, img, appearance_styles("any", cfg.texture_split))
        return img

    def _shade_product(self, product: Product, T_cam_obj: np.ndarray, camera: PinholeCamera, rng: np.random.Generator, light) -> _Layer:
        cfg = self.config
        hits = self._casters[id(product)].cast(T_cam_obj, camera)
        h, w = hits.face.shape
        color = np.zeros((h, w, 3), np.float32)
        depth = np.where(hits.mask, hits.depth_m, np.inf).astype(np.float32)
        labels = np.zeros((h, w), np.uint8)
        if not hits.mask.any():
            return _Layer(color, depth, labels)
        faces = hits.face[hits.mask]
        cls = np.asarray(product.face_labels)[faces]
        labels[hits.mask] = cls
        n_obj = product.mesh.face_normals[faces]
        pts = hits.points_obj
        # Box mapping: project each hit point on the plane of its normal's dominant axis.
        axis = np.argmax(np.abs(n_obj), axis=1)
        uv_axes = np.array([[1, 2], [0, 2], [0, 1]])[axis]
        uv = np.take_along_axis(pts, uv_axes, axis=1)
        albedo = np.zeros((len(faces), 3), np.float32)
        appearance = {c.id: c.appearance for c in product.classes}
        for c in np.unique(cls):
            sel = cls == c
            if self._look is not None and product is self.product and rng.random() < cfg.look_prob:
                # The product's design, printed once across the face (its extent in the mapped plane).
                tex = self._look[int(c)]
                scale, off = self._look_placement[int(c)]
            else:
                tex = self._texture(rng, appearance[int(c)])
                scale = rng.uniform(*cfg.texture_scale_m)
                off = rng.random(2)
            tx = ((uv[sel] / scale + off) % 1.0 * (tex.shape[1] - 1)).astype(int)
            albedo[sel] = tex[tx[:, 1], tx[:, 0]]
        key_dir, key, ambient, spec, shininess = light
        n_cam = n_obj @ T_cam_obj[:3, :3].T
        view = -(pts @ T_cam_obj[:3, :3].T + T_cam_obj[:3, 3])
        view /= np.linalg.norm(view, axis=1, keepdims=True)
        n_cam = np.where(np.sum(n_cam * view, axis=1, keepdims=True) < 0, -n_cam, n_cam)
        diffuse = np.clip(n_cam @ key_dir, 0.0, None)[:, None]
        half = key_dir[None] + view
        half /= np.linalg.norm(half, axis=1, keepdims=True)
        highlight = spec * np.clip(np.sum(n_cam * half, axis=1), 0, None)[:, None] ** shininess
        shade = ambient + key * diffuse
        if product is self.product and cfg.face_shade_prob > 0 and rng.random() < cfg.face_shade_prob:  # no draw at 0
            factor = np.where(rng.random(product.num_classes) < 0.5, rng.uniform(*cfg.face_shade, product.num_classes), 1.0)
            shade = shade * factor[cls, None].astype(np.float32)
        color[hits.mask] = albedo * shade + highlight
        return _Layer(color, depth, labels)

    def _light(self, rng: np.random.Generator):
        cfg = self.config
        # Unit direction from the surface towards the key light, always on the camera's side (z < 0).
        d = rng.normal(size=3)
        d[2] = -abs(d[2]) - 0.5
        d /= np.linalg.norm(d)
        spec = rng.uniform(*cfg.specular) if rng.random() < cfg.specular_prob else 0.0
        return d, rng.uniform(*cfg.key_light), rng.uniform(*cfg.ambient), spec, rng.uniform(8, 80)

    def _distractor_poses(self, rng: np.random.Generator, T_target: np.ndarray, n: int) -> np.ndarray:
        R = random_rotations(n, rng)
        t = T_target[:3, 3] + np.column_stack([rng.uniform(-0.15, 0.15, n), rng.uniform(-0.15, 0.15, n), rng.uniform(-0.12, 0.08, n)])
        t[:, 2] = np.maximum(t[:, 2], 0.2)
        return make_transform(R, t)

    @staticmethod
    def _post(rgb: np.ndarray, rng: np.random.Generator, cfg: RGBConfig) -> np.ndarray:
        if cfg.gamma_prob > 0 and rng.random() < cfg.gamma_prob:  # no draw at 0: held-out frames stay as they were
            rgb = np.clip(rgb, 0, 1) ** np.float32(rng.uniform(*cfg.gamma))
        if rng.random() < cfg.jitter_prob:
            rgb = (rgb - 0.5) * rng.uniform(0.7, 1.3) + 0.5 + rng.uniform(-0.15, 0.15)
            hsv = cv2.cvtColor(np.clip(rgb, 0, 1).astype(np.float32), cv2.COLOR_RGB2HSV)
            hsv[..., 0] = (hsv[..., 0] + rng.uniform(-12, 12)) % 360
            hsv[..., 1] = np.clip(hsv[..., 1] * rng.uniform(0.6, 1.4), 0, 1)
            rgb = cv2.cvtColor(hsv, cv2.COLOR_HSV2RGB)
        if rng.random() < cfg.blur_prob:
            s = rng.uniform(*cfg.blur_sigma_px)
            if rng.random() < 0.5:
                rgb = cv2.GaussianBlur(rgb, (0, 0), s)
            else:
                k = max(3, int(s * 4) | 1)
                kernel = np.zeros((k, k), np.float32)
                kernel[k // 2] = 1.0 / k
                M = cv2.getRotationMatrix2D((k / 2 - 0.5, k / 2 - 0.5), rng.uniform(0, 180), 1.0)
                kernel = cv2.warpAffine(kernel, M, (k, k))
                rgb = cv2.filter2D(rgb, -1, kernel / max(kernel.sum(), 1e-6))
        rgb = rgb + rng.normal(0, rng.uniform(*cfg.noise_std), rgb.shape).astype(np.float32)
        out = (np.clip(rgb, 0, 1) * 255 + 0.5).astype(np.uint8)
        if rng.random() < cfg.jpeg_prob:
            ok, buf = cv2.imencode(".jpg", out[..., ::-1], [cv2.IMWRITE_JPEG_QUALITY, int(rng.integers(40, 96))])
            out = cv2.imdecode(buf, cv2.IMREAD_COLOR)[..., ::-1].copy()
        return out

    # ------------------------------------------------------------------ public
    def render(self, T_cam_obj: np.ndarray, camera: PinholeCamera, rng: np.random.Generator) -> SyntheticFrame:
        """Render one frame of the target at ``T_cam_obj``."""
        cfg = self.config
        light = self._light(rng)
        bg = self._background(rng, camera)
        color, depth = bg.copy(), np.full(bg.shape[:2], np.inf, np.float32)
        target = self._shade_product(self.product, T_cam_obj, camera, rng, light)
        layers = [target]
        if self.distractors and cfg.max_distractors > 0:
            n = int(rng.integers(0, cfg.max_distractors + 1))
            for T in self._distractor_poses(rng, T_cam_obj, n):
                p = self.distractors[int(rng.integers(len(self.distractors)))]
                layers.append(self._shade_product(p, T, camera, rng, light))
        labels = np.zeros(bg.shape[:2], np.uint8)
        for i, layer in enumerate(layers):
            front = layer.depth < depth
            color[front] = layer.color[front]
            depth[front] = layer.depth[front]
            labels[front] = layer.labels[front] if i == 0 else 0
        rgb = self._post(color, rng, cfg)
        return SyntheticFrame(rgb=rgb, labels=labels, depth_m=np.where(np.isfinite(depth), depth, 0).astype(np.float32), T_cam_obj=T_cam_obj)

    def sample_pose(self, camera: PinholeCamera, rng: np.random.Generator, area: PickingArea | None = None, border_prob: float = 0.1) -> np.ndarray:
        """(4, 4) ``T_cam_obj`` in ``area`` (resting or free); with ``border_prob`` the product is cut by ``camera``'s border."""
        area = area or PickingArea()
        if rng.random() < area.resting_fraction and self.product.resting_classes:
            T = area.sample_resting(1, rng, self.product.resting_normals)[0]
        else:
            T = area.sample_free(1, rng)[0]
        if rng.random() < border_prob:
            # Push the centre onto a border so part of the product leaves the view.
            axis = int(rng.integers(2))
            size, f, c = (camera.width, camera.fx, camera.cx) if axis == 0 else (camera.height, camera.fy, camera.cy)
            edge_px = float(rng.choice([-0.5, size - 0.5]))
            jitter = rng.uniform(-0.3, 0.3) * self.product.diameter_m
            T[axis, 3] = (edge_px - c) / f * T[2, 3] + jitter
        return T

    def sample(self, camera: PinholeCamera, rng: np.random.Generator, area: PickingArea | None = None, border_prob: float = 0.1) -> SyntheticFrame:
        """Render a frame at a random pose (:meth:`sample_pose`)."""
        return self.render(self.sample_pose(camera, rng, area, border_prob), camera, rng)
