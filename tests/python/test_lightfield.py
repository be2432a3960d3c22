"""LightField: numpy in and out (without copies where the data allows), packs, imports."""
from __future__ import annotations

import numpy as np
import pytest

import lightshop as ls
from conftest import data_folder, pattern_views


def srgb_decode(v: np.ndarray) -> np.ndarray:
    """The sRGB transfer function, written here from its definition (IEC 61966-2-1)."""
    f = v.astype(np.float64) / 255.0
    return np.where(f <= 0.04045, f / 12.92, ((f + 0.055) / 1.055) ** 2.4)


def test_numpy_views_are_used_in_place():
    views = pattern_views(3, 4, 8, 6)
    g = ls.TwoPlane(uv_min=(-0.5, -0.5), uv_max=(0.5, 0.5), uv_z=0.0, st_min=(-1, -1), st_max=(1, 1), st_z=-2.0)
    field = ls.LightField.from_numpy(views, g)
    assert (field.rows, field.cols, field.height, field.width, field.encoding) == (3, 4, 8, 6, "rgba32f")
    assert field.geometry.st_z == -2.0 and field.geometry.uv_max == (0.5, 0.5)
    out = field.views
    assert out.shape == (3, 4, 8, 6, 4)
    assert np.shares_memory(out, views), "a C-contiguous float32 array is borrowed, not copied"
    assert not out.flags.writeable
    assert np.shares_memory(field.linear(), views)
    # Not contiguous: copied once, same values.
    strided = np.ascontiguousarray(views[:, ::-1])[:, ::-1]
    copied = ls.LightField.from_numpy(strided[:, :, :, :, :], g)
    np.testing.assert_array_equal(copied.views, views)


def test_the_array_outlives_its_name():
    field = ls.LightField.from_numpy(pattern_views(2, 2, 4, 4))
    import gc

    gc.collect()
    np.testing.assert_array_equal(field.views, pattern_views(2, 2, 4, 4))


def test_rgba8_views_decode_by_the_srgb_curve():
    rng = np.random.default_rng(3)
    views = rng.integers(0, 256, size=(2, 3, 5, 7, 4), dtype=np.uint8)
    field = ls.LightField.from_numpy(views)
    assert field.encoding == "rgba8"
    assert np.shares_memory(field.views, views)
    lin = field.linear()
    np.testing.assert_allclose(lin[..., :3], srgb_decode(views[..., :3]), atol=2e-6)
    np.testing.assert_allclose(lin[..., 3], views[..., 3] / 255.0, atol=1e-7)


def test_pack_and_open_round_trip(tmp_path):
    views = pattern_views(3, 3, 16, 16)
    field = ls.LightField.from_numpy(views, ls.TwoPlane(st_z=-1.5))
    field.pack(tmp_path / "f.lsf")  # rgba32f, as it is
    back = ls.LightField.open(tmp_path / "f.lsf")
    assert back.encoding == "rgba32f" and back.geometry.st_z == -1.5
    np.testing.assert_array_equal(back.views, views)
    field.pack(tmp_path / "f8.lsf", encoding="rgba8")
    eight = ls.LightField.open(tmp_path / "f8.lsf")
    assert eight.views.dtype == np.uint8
    # One 8-bit step of sRGB is at most ~1/80 in linear terms near white.
    assert np.abs(eight.linear() - views).max() < 1 / 64
    field.pack(tmp_path / "bc1.lsf", encoding="bc1", fast=True)
    bc1 = ls.LightField.open(tmp_path / "bc1.lsf")
    assert bc1.encoding == "bc1"
    with pytest.raises(ValueError):
        bc1.views
    assert bc1.linear().shape == (3, 3, 16, 16, 4)
    field.save(tmp_path / "folder")
    assert (tmp_path / "folder" / "lightfield.toml").exists()
    folder = ls.LightField.open(tmp_path / "folder")
    assert np.abs(folder.linear() - views).max() < 1 / 64


def test_errors_carry_codes(tmp_path):
    (tmp_path / "bad.lsf").write_bytes(b"not a light field at all" * 20)
    with pytest.raises(ls.LightFieldError) as caught:
        ls.LightField.open(tmp_path / "bad.lsf")
    assert caught.value.code == "LF301"
    assert "bad.lsf" in str(caught.value)
    with pytest.raises(ls.LightFieldError):
        ls.LightField.open(tmp_path / "missing")
    with pytest.raises(ValueError):
        ls.LightField.from_numpy(np.zeros((2, 2, 4, 4, 3), np.float32))


def test_import_hci_and_stanford():
    hci = data_folder() / "hci-antinous-9x9-512"
    if not hci.exists():
        pytest.skip(f"{hci} is absent (set LIGHTSHOP_DATA)")
    field = ls.LightField.import_source("hci", hci)
    assert (field.rows, field.cols, field.width, field.height) == (9, 9, 512, 512)
    assert field.views.shape == (9, 9, 512, 512, 4)
    knights = data_folder() / "stanford-lego-knights-17x17-256"
    if knights.exists():
        k = ls.LightField.open(knights, format="stanford")
        assert (k.rows, k.cols) == (17, 17)


def test_depth_is_numpy_and_round_trips_through_a_pack(tmp_path):
    field = ls.LightField.from_numpy(pattern_views(2, 3, 4, 5))
    assert field.depth is None
    depth = np.arange(2 * 3 * 4 * 5, dtype=np.float32).reshape(2, 3, 4, 5) * 0.5
    depth[0, 0, 0, 0] = np.nan
    depth[1, 2, 3, 4] = np.inf
    field.depth = depth
    got = field.depth
    assert got.shape == (2, 3, 4, 5) and got.dtype == np.float32 and not got.flags.writeable
    np.testing.assert_array_equal(got, depth)
    field.pack(tmp_path / "d.lsf")
    back = ls.LightField.open(tmp_path / "d.lsf")
    np.testing.assert_array_equal(back.depth, depth)
    # One validator: a negative depth is refused here as in files (LF603), a wrong shape too.
    bad = depth.copy()
    bad[0, 1, 2, 3] = -1
    with pytest.raises(ls.LightFieldError, match="LF603"):
        field.depth = bad
    with pytest.raises(ValueError):
        field.depth = depth[:, :, :2]
    field.depth = None
    assert field.depth is None


def _rgbd_photo(path):
    """A 16x12 side-by-side RGB-D photo: a colour ramp on the left, a depth ramp (white near) right."""
    h, w = 12, 16
    colour = np.zeros((h, w, 4), np.float32)
    colour[..., 0] = np.linspace(0, 1, w)[None, :]
    colour[..., 1] = np.linspace(0, 1, h)[:, None]
    colour[..., 3] = 1
    grey = np.repeat(np.linspace(0.2, 0.9, w)[None, :, None], h, axis=0)
    depth = np.concatenate([grey, grey, grey, np.ones((h, w, 1))], axis=-1).astype(np.float32)
    ls.write_image(np.concatenate([colour, depth], axis=1), path)


def test_rgbd_import_takes_lsfields_options_and_its_checks(tmp_path, tool):
    import subprocess
    photo = tmp_path / "photo.png"
    _rgbd_photo(photo)
    options = dict(views=(3, 2), baseline=0.2, fov=50.0, focus=1.1, near=0.8, far=2.0, depth_curve="linear")
    field = ls.LightField.import_source("rgbd", photo, **options)
    assert (field.cols, field.rows, field.width, field.height) == (3, 2, 16, 12)
    assert field.depth is not None
    # The same import through lsfield, option for option: the same views and depth.
    r = subprocess.run([tool("lsfield"), "import", "rgbd", str(photo), "--views", "3x2", "--baseline", "0.2",
                        "--fov", "50", "--focus", "1.1", "--near", "0.8", "--far", "2", "--depth-curve", "linear",
                        "-o", str(tmp_path / "cli.lsf"), "-q"], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    cli = ls.LightField.open(tmp_path / "cli.lsf")
    np.testing.assert_array_equal(field.views, cli.views)
    np.testing.assert_array_equal(field.depth, cli.depth)
    # Defaults are lsfield's defaults.
    plain = ls.LightField.import_source("rgbd", photo)
    assert (plain.cols, plain.rows) == (9, 9)
    # A value lsfield refuses is refused here, by the same check (LF503).
    for bad in (dict(focus=0.0), dict(near=2.0, far=1.0), dict(fov=180.0), dict(baseline=0.0)):
        with pytest.raises(ls.LightFieldError, match="LF503"):
            ls.LightField.import_source("rgbd", photo, **bad)
    with pytest.raises(ls.LightFieldError, match="LF503"):
        ls.LightField.import_source("rgbd", photo, depth_curve="cubic")
    with pytest.raises(ValueError):
        ls.LightField.import_source("grid", photo, grid=(2, 1), near=1.0)


def test_quilt_view_cone_default_is_the_librarys(tmp_path):
    # A 4x2 quilt of 8x8 tiles without a recorded geometry: the cameras span the view cone, so
    # uv_max.x is tan(cone / 2) (docs/lightfield-format.md, "Quilts").
    quilt = tmp_path / "q_qs4x2a1.png"
    ls.write_image(np.full((16, 32, 4), 0.5, np.float32), quilt)
    assert ls.QUILT_VIEWCONE_DEGREES == 35
    field = ls.LightField.import_source("quilt", quilt)
    assert field.cols == 8
    assert field.geometry.uv_max[0] == pytest.approx(np.tan(np.radians(35 / 2)))
    wide = ls.LightField.import_source("quilt", quilt, viewcone=60)
    assert wide.geometry.uv_max[0] == pytest.approx(np.tan(np.radians(30)))
