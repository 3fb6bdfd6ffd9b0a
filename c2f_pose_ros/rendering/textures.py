"""Procedural and image-based textures and backgrounds for synthetic RGB.

Every generator takes a NumPy ``Generator`` and returns float32 RGB in [0, 1], shape
(size, size, 3) for textures and (H, W, 3) for backgrounds. Styles are named so that a
held-out evaluation can render with styles that training never used.
"""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

TEXTURE_STYLES = ("solid", "gradient", "stripes", "checker", "noise", "label", "food", "dots",
                  "label_round", "layers", "brushed", "radial_metal", "speckle")
BACKGROUND_STYLES = ("wood", "shelf", "tray", "table", "noise", "clutter")

# Texture families per surface appearance (SurfaceClass.appearance): (training styles, held-out styles).
# A held-out evaluation renders with styles training never saw, for every appearance.
APPEARANCE_STYLES = {
    "label": (("label",), ("label_round",)),
    "film": (("food",), ("layers",)),
    "foil": (("brushed",), ("radial_metal",)),
    "paper": (("solid", "gradient", "stripes"), ("dots", "checker")),
    "plastic": (("solid", "noise"), ("speckle",)),
    "any": (("solid", "gradient", "stripes", "noise", "label", "food"), ("checker", "dots", "speckle")),
}
BACKGROUND_SPLIT = {"train": ("wood", "shelf", "table", "noise"), "heldout": ("tray", "clutter")}


def appearance_styles(appearance: str, split: str) -> tuple[str, ...]:
    """Texture styles of an appearance for ``split`` ("train", "heldout" or "all")."""
    train, held = APPEARANCE_STYLES[appearance]
    return {"train": train, "heldout": held, "all": train + held}[split]


def _color(rng: np.random.Generator, sat=(0.2, 1.0), val=(0.25, 1.0)) -> np.ndarray:
    hsv = np.array([[[rng.uniform(0, 180), rng.uniform(*sat) * 255, rng.uniform(*val) * 255]]], dtype=np.uint8)
    return cv2.cvtColor(hsv, cv2.COLOR_HSV2RGB)[0, 0].astype(np.float32) / 255.0


def value_noise(rng: np.random.Generator, h: int, w: int, cells: int) -> np.ndarray:
    """(h, w) float32 smooth noise in [0, 1]: a random grid of ``cells`` per side, bicubic-upsampled."""
    grid = rng.random((cells + 3, cells + 3)).astype(np.float32)
    up = cv2.resize(grid, (w + 2 * w // cells, h + 2 * h // cells), interpolation=cv2.INTER_CUBIC)
    oy, ox = h // cells, w // cells
    return np.clip(up[oy : oy + h, ox : ox + w], 0.0, 1.0)


def procedural_texture(rng: np.random.Generator, style: str | None = None, size: int = 256, styles=TEXTURE_STYLES) -> np.ndarray:
    """A (size, size, 3) float32 texture of ``style`` (random among ``styles`` if None)."""
    style = style or str(rng.choice(styles))
    c1, c2 = _color(rng), _color(rng)
    yy, xx = np.mgrid[0:size, 0:size].astype(np.float32) / size
    if style == "solid":
        img = np.broadcast_to(c1, (size, size, 3)).copy()
        img *= 0.9 + 0.1 * value_noise(rng, size, size, 8)[..., None]
    elif style == "gradient":
        a = rng.uniform(0, 2 * np.pi)
        f = np.clip((np.cos(a) * xx + np.sin(a) * yy + 1) / 2, 0, 1)[..., None]
        img = c1 * f + c2 * (1 - f)
    elif style == "stripes":
        a, period = rng.uniform(0, np.pi), rng.uniform(0.05, 0.3)
        f = (np.sin((np.cos(a) * xx + np.sin(a) * yy) * 2 * np.pi / period) > rng.uniform(-0.5, 0.5))[..., None]
        img = np.where(f, c1, c2)
    elif style == "checker":
        k = int(rng.integers(2, 12))
        f = (((xx * k).astype(int) + (yy * k).astype(int)) % 2 == 0)[..., None]
        img = np.where(f, c1, c2)
    elif style == "noise":
        n = value_noise(rng, size, size, int(rng.integers(3, 24)))[..., None]
        img = c1 * n + c2 * (1 - n)
    elif style == "label":
        img = np.broadcast_to(c1, (size, size, 3)).copy()
        for _ in range(int(rng.integers(2, 6))):  # printed panels
            x0, y0 = rng.integers(0, size, 2)
            x1, y1 = x0 + rng.integers(size // 8, size // 2), y0 + rng.integers(size // 10, size // 3)
            cv2.rectangle(img, (int(x0), int(y0)), (int(x1), int(y1)), _color(rng).tolist(), -1)
        for _ in range(int(rng.integers(3, 10))):  # text-like lines
            y = int(rng.integers(0, size))
            x0 = int(rng.integers(0, size // 2))
            cv2.line(img, (x0, y), (x0 + int(rng.integers(size // 6, size // 2)), y), _color(rng, val=(0, 0.4)).tolist(), int(rng.integers(2, 6)))
        if rng.random() < 0.6:  # barcode
            x0, y0 = int(rng.integers(0, size * 2 // 3)), int(rng.integers(0, size * 2 // 3))
            x = x0
            while x < x0 + size // 4:
                w = int(rng.integers(1, 4))
                if rng.random() < 0.5:
                    img[y0 : y0 + size // 8, x : x + w] = 0.05
                x += w
    elif style == "food":
        img = np.broadcast_to(c1, (size, size, 3)).copy()
        for _ in range(int(rng.integers(10, 40))):
            cx, cy = rng.integers(0, size, 2)
            ax = tuple(int(v) for v in rng.integers(size // 40 + 1, size // 8, 2))
            cv2.ellipse(img, (int(cx), int(cy)), ax, float(rng.uniform(0, 180)), 0, 360, _color(rng).tolist(), -1)
        img = cv2.GaussianBlur(img, (0, 0), rng.uniform(0.5, 3))
    elif style == "dots":
        img = np.broadcast_to(c1, (size, size, 3)).copy()
        step = int(rng.integers(12, 48))
        for y in range(0, size, step):
            for x in range(0, size, step):
                cv2.circle(img, (x + (y // step % 2) * step // 2, y), step // 4, c2.tolist(), -1)
    elif style == "label_round":
        img = np.broadcast_to(c1, (size, size, 3)).copy()
        for _ in range(int(rng.integers(1, 4))):  # logo discs
            cv2.circle(img, tuple(int(v) for v in rng.integers(0, size, 2)), int(rng.integers(size // 10, size // 3)), _color(rng).tolist(), -1)
        for _ in range(int(rng.integers(3, 8))):  # vertical text columns
            x = int(rng.integers(0, size))
            y0 = int(rng.integers(0, size // 2))
            cv2.line(img, (x, y0), (x, y0 + int(rng.integers(size // 6, size // 2))), _color(rng, val=(0, 0.4)).tolist(), int(rng.integers(2, 5)))
        y0 = int(rng.integers(0, size * 3 // 4))
        for x in range(size // 8, size // 8 + size // 5, 3):  # barcode
            if rng.random() < 0.5:
                img[y0 : y0 + size // 10, x : x + int(rng.integers(1, 3))] = 0.05
    elif style == "layers":  # a cut sandwich or rice through the film: horizontal bands of filling
        img = np.empty((size, size, 3), np.float32)
        y = 0
        while y < size:
            h = int(rng.integers(size // 12, size // 4))
            img[y : y + h] = _color(rng, sat=(0.2, 0.9))
            y += h
        img *= (0.8 + 0.2 * value_noise(rng, size, size, 16))[..., None]
    elif style == "brushed":
        streaks = cv2.resize(rng.random((size, 8)).astype(np.float32), (size, size), interpolation=cv2.INTER_LINEAR)
        img = np.clip(c1 * 0.3 + 0.6, 0, 1) * (0.75 + 0.25 * streaks[..., None])
    elif style == "radial_metal":
        r = np.hypot(xx - rng.random(), yy - rng.random())
        img = np.clip(c1 * 0.3 + 0.6, 0, 1) * (0.7 + 0.3 * np.cos(r * rng.uniform(8, 30)))[..., None]
    elif style == "speckle":
        img = np.broadcast_to(c1, (size, size, 3)).copy()
        spk = rng.random((size, size)) < rng.uniform(0.02, 0.1)
        img[spk] = c2
    else:
        raise ValueError(f"unknown texture style {style!r}; known: {TEXTURE_STYLES}")
    return np.clip(img, 0, 1).astype(np.float32)


def background(rng: np.random.Generator, height: int, width: int, style: str | None = None, styles=BACKGROUND_STYLES) -> np.ndarray:
    """A (height, width, 3) float32 background: a table, shelf, tray or clutter."""
    style = style or str(rng.choice(styles))
    yy, xx = np.mgrid[0:height, 0:width].astype(np.float32)
    if style == "wood":
        base = _color(rng, sat=(0.3, 0.7), val=(0.3, 0.8))
        grain = np.sin((xx * rng.uniform(0.02, 0.08) + 8 * value_noise(rng, height, width, 4)) * rng.uniform(3, 8))
        img = base * (0.8 + 0.2 * grain[..., None])
    elif style == "shelf":
        img = np.broadcast_to(_color(rng, sat=(0, 0.3)), (height, width, 3)).copy()
        period = int(rng.integers(40, 160))
        edge = (yy.astype(int) % period) < period // 6
        img[edge] = _color(rng, sat=(0, 0.4))
        img *= (0.85 + 0.15 * value_noise(rng, height, width, 6))[..., None]
    elif style == "tray":
        c = _color(rng)
        r = np.hypot(xx / width - 0.5, yy / height - 0.5)
        img = c * (1.0 - 0.5 * r[..., None])
    elif style == "table":
        img = np.broadcast_to(_color(rng, sat=(0, 0.5)), (height, width, 3)) * (0.9 + 0.1 * value_noise(rng, height, width, 30))[..., None]
    elif style == "noise":
        n = value_noise(rng, height, width, int(rng.integers(4, 40)))[..., None]
        img = _color(rng) * n + _color(rng) * (1 - n)
    elif style == "clutter":
        img = np.broadcast_to(_color(rng), (height, width, 3)).copy()
        for _ in range(int(rng.integers(5, 25))):
            p0 = tuple(int(v) for v in (rng.integers(0, width), rng.integers(0, height)))
            p1 = tuple(int(v) for v in (rng.integers(0, width), rng.integers(0, height)))
            cv2.rectangle(img, p0, p1, _color(rng).tolist(), -1)
        img = cv2.GaussianBlur(img, (0, 0), rng.uniform(0.5, 2.0))
    else:
        raise ValueError(f"unknown background style {style!r}; known: {BACKGROUND_STYLES}")
    return np.clip(img, 0, 1).astype(np.float32)


def scatter_shapes(rng: np.random.Generator, img: np.ndarray, styles: tuple[str, ...], count=(3, 15)) -> np.ndarray:
    """``img`` (H, W, 3) float32 with flat textured shapes drawn over it: store clutter (price tags,
    shelf labels, other packaging) with the straight edges and flat print a product face has.

    Each shape is a rotated convex polygon of 3-7 corners or an ellipse, up to 70% of the image side,
    filled with a procedural texture of ``styles`` shaded by a random factor, with hard edges.
    Without such clutter in training a segmenter takes any flat, sharp-edged patch of colour for
    a product face (measured on the held-out ``clutter`` backgrounds, which stay held out).
    """
    h, w = img.shape[:2]
    out = img.copy()
    for _ in range(int(rng.integers(count[0], count[1] + 1))):
        r = rng.uniform(0.08, 0.7) * min(h, w) / 2
        cx, cy = rng.uniform(0, w), rng.uniform(0, h)
        mask = np.zeros((h, w), np.uint8)
        if rng.random() < 0.7:
            ang = np.sort(rng.uniform(0, 2 * np.pi, int(rng.integers(3, 8))))
            rad = r * rng.uniform(0.5, 1.0, len(ang))
            pts = np.column_stack([cx + rad * np.cos(ang), cy + rng.uniform(0.3, 1.0) * rad * np.sin(ang)])
            rot = rng.uniform(0, np.pi)
            c, s = np.cos(rot), np.sin(rot)
            pts = (pts - [cx, cy]) @ np.array([[c, s], [-s, c]]) + [cx, cy]
            cv2.fillConvexPoly(mask, np.round(pts).astype(np.int32), 1)
        else:
            axes = (max(int(r), 1), max(int(r * rng.uniform(0.3, 1.0)), 1))
            cv2.ellipse(mask, (int(cx), int(cy)), axes, float(rng.uniform(0, 180)), 0, 360, 1, -1)
        sel = mask.astype(bool)
        if not sel.any():
            continue
        ys, xs = np.nonzero(sel)
        y0, x0 = ys.min(), xs.min()
        tex = procedural_texture(rng, size=64, styles=styles)
        tex = cv2.resize(tex, (int(xs.max() - x0 + 1), int(ys.max() - y0 + 1)), interpolation=cv2.INTER_LINEAR)
        out[ys, xs] = tex[ys - y0, xs - x0] * rng.uniform(0.4, 1.1)
    return np.clip(out, 0, 1).astype(np.float32)


class ImageBank:
    """Image files (PNG/JPEG) used as textures and backgrounds: a user's photos of real packaging.

    Args:
        folders: folders searched recursively for ``*.png``, ``*.jpg``, ``*.jpeg``.
    """

    def __init__(self, folders=()) -> None:
        self.paths = sorted(p for f in folders for p in Path(f).rglob("*") if p.suffix.lower() in (".png", ".jpg", ".jpeg"))
        self._cache: dict[Path, np.ndarray] = {}

    def __len__(self) -> int:
        return len(self.paths)

    def sample(self, rng: np.random.Generator, height: int, width: int) -> np.ndarray:
        """A random crop of a random image resized to (height, width, 3) float32."""
        if not self.paths:
            raise ValueError("the image bank is empty")
        p = self.paths[int(rng.integers(len(self.paths)))]
        if p not in self._cache:
            bgr = cv2.imread(str(p), cv2.IMREAD_COLOR)
            if bgr is None:
                raise ValueError(f"cannot read image {p}")
            self._cache[p] = cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB).astype(np.float32) / 255.0
        img = self._cache[p]
        h, w = img.shape[:2]
        ch, cw = int(h * rng.uniform(0.4, 1.0)), int(w * rng.uniform(0.4, 1.0))
        y0, x0 = int(rng.integers(0, h - ch + 1)), int(rng.integers(0, w - cw + 1))
        return cv2.resize(img[y0 : y0 + ch, x0 : x0 + cw], (width, height), interpolation=cv2.INTER_AREA)


LOOK_FOLDER = "look"


def product_look(product, seed: int = 0, size: int = 256) -> dict[int, np.ndarray]:
    """The product's own printed design: one (size, size, 3) float32 texture per surface class.

    A real SKU looks the same every time; its faces differ by print, not only by shape. The
    texture of class ``c`` is the photo ``<product folder>/look/<c>.png`` (or ``.jpg``) when the
    user supplied one, else a procedural texture of the class's appearance (training styles),
    seeded by ``seed`` and the class id, so the shipped products have a fixed, reproducible look.
    """
    look = {}
    root = getattr(product, "root", None)
    for c in product.classes:
        photo = None
        if root is not None:
            for ext in (".png", ".jpg", ".jpeg"):
                path = Path(root) / LOOK_FOLDER / f"{c.id}{ext}"
                if path.is_file():
                    photo = cv2.imread(str(path), cv2.IMREAD_COLOR)
                    break
        if photo is not None:
            look[c.id] = cv2.resize(photo[..., ::-1], (size, size), interpolation=cv2.INTER_AREA).astype(np.float32) / 255.0
        else:
            rng = np.random.default_rng([seed, c.id])
            look[c.id] = procedural_texture(rng, size=size, styles=appearance_styles(c.appearance, "train"))
    return look
