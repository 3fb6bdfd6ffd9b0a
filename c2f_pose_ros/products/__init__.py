"""The product catalogue: the four shipped CSP-like products and any a user adds.

``load_product("sandwich")`` loads a shipped product; ``load_product("/path/to/folder")``
loads a user's product folder written by ``c2f_add_product``. Extra catalogue folders can
be listed in the ``C2F_PRODUCT_PATH`` environment variable (``:``-separated), searched
before the shipped ones.
"""

from __future__ import annotations

import os
from functools import lru_cache
from pathlib import Path

from c2f_pose_ros.products.model import Product, SuctionSpec, SurfaceClass, Symmetry, load_product_folder

DATA_DIR = Path(__file__).resolve().parent / "data"
SHIPPED = ("sandwich", "riceball", "cupsoup", "lunchbox")

__all__ = [
    "DATA_DIR",
    "SHIPPED",
    "Product",
    "SuctionSpec",
    "SurfaceClass",
    "Symmetry",
    "list_products",
    "load_product",
    "product_folder",
]


def _search_dirs() -> list[Path]:
    extra = [Path(p) for p in os.environ.get("C2F_PRODUCT_PATH", "").split(os.pathsep) if p]
    return [*extra, DATA_DIR]


def list_products() -> list[str]:
    """Names of every product found in the catalogue folders."""
    names: list[str] = []
    for d in _search_dirs():
        if d.is_dir():
            names += sorted(p.name for p in d.iterdir() if (p / "product.yaml").is_file() and p.name not in names)
    return names


def product_folder(name_or_path: str | os.PathLike) -> Path:
    """The folder of a product given by catalogue name or by path.

    Raises:
        KeyError: no such product, with the list of known ones.
    """
    p = Path(name_or_path)
    if p.is_dir() and (p / "product.yaml").is_file():
        return p.resolve()
    for d in _search_dirs():
        if (d / str(name_or_path) / "product.yaml").is_file():
            return (d / str(name_or_path)).resolve()
    raise KeyError(f"unknown product {str(name_or_path)!r}; known products: {', '.join(list_products())}")


@lru_cache(maxsize=32)
def _load_cached(folder: Path) -> Product:
    return load_product_folder(folder)


def load_product(name_or_path: str | os.PathLike) -> Product:
    """Load a product by catalogue name or folder path (cached; products are immutable)."""
    return _load_cached(product_folder(name_or_path))
