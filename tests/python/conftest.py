"""Shared helpers for the Python package's tests: light fields built in numpy, the data folder,
and the command-line tools of the same build (for comparisons with what they print)."""
from __future__ import annotations

import os
import pathlib

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


def data_folder() -> pathlib.Path:
    return pathlib.Path(os.environ.get("LIGHTSHOP_DATA", ROOT.parent / "shared" / "data"))


def pattern_views(rows: int, cols: int, h: int, w: int, seed: int = 7) -> np.ndarray:
    """float32 [rows, cols, h, w, 4], linear premultiplied: every texel differs, alpha too."""
    rng = np.random.default_rng(seed)
    a = rng.uniform(0.4, 1.0, size=(rows, cols, h, w, 1)).astype(np.float32)
    rgb = rng.uniform(0.0, 1.0, size=(rows, cols, h, w, 3)).astype(np.float32) * a
    return np.ascontiguousarray(np.concatenate([rgb, a], axis=-1))


@pytest.fixture
def tool():
    """Path of a command-line tool of this build (lsc, lsrender, lsfield), or a skip."""

    def find(name: str) -> str:
        path = os.environ.get(f"LIGHTSHOP_{name.upper()}")
        if not path or not os.path.exists(path):
            pytest.skip(f"{name} is not known to this run (set LIGHTSHOP_{name.upper()})")
        return path

    return find
