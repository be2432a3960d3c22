"""Renderer: frames as numpy arrays, judged against analytic expectations (a pinhole at a view
through the st rectangle sees exactly that view; uniforms and time appear as written)."""
from __future__ import annotations

import numpy as np
import pytest

import lightshop as ls
from conftest import pattern_views

PINHOLE = "LtColor main(LtVec2 p) { return LiSampleLF(0, LiGetRay(0, p, LtVec2(0, 0))); }"


def view_camera(scene: ls.Scene, g: ls.TwoPlane, rows: int, cols: int, row: int, col: int, camera: int = 0) -> None:
    """Camera `camera` at view (row, col) on the uv plane, image plane = the st rectangle."""
    for key, value in view_attributes(g, rows, cols, row, col).items():
        scene.set_camera(camera, key, value)


def view_attributes(g: ls.TwoPlane, rows: int, cols: int, row: int, col: int) -> dict:
    u = g.uv_min[0] + col * (g.uv_max[0] - g.uv_min[0]) / (cols - 1)
    v = g.uv_max[1] - row * (g.uv_max[1] - g.uv_min[1]) / (rows - 1)
    return {"position": (u, v, g.uv_z), "lower_left": (g.st_min[0], g.st_min[1], g.st_z),
            "right": (g.st_max[0] - g.st_min[0], 0, 0), "up": (0, g.st_max[1] - g.st_min[1], 0)}


@pytest.fixture(scope="module")
def field():
    views = pattern_views(3, 4, 16, 24)
    return views, ls.LightField.from_numpy(views)


@pytest.fixture(scope="module")
def renderer(field):
    views, lf = field
    s = ls.Scene()
    s.add_camera()
    s.add_lightfield(lf, name="pattern")
    view_camera(s, lf.geometry, 3, 4, 0, 0)
    return ls.Renderer(s, PINHOLE, width=24, height=16)


def test_a_pinhole_at_a_view_sees_that_view(field, renderer):
    views, lf = field
    for row, col in [(0, 0), (2, 3), (1, 2)]:
        image = renderer.render(cameras={0: view_attributes(lf.geometry, 3, 4, row, col)})
        assert image.shape == (16, 24, 4) and image.dtype == np.float32
        np.testing.assert_allclose(image, views[row, col], atol=1e-4, err_msg=f"view {row},{col}")


def test_uint8_frames_are_srgb_with_straight_alpha(field, renderer):
    views, lf = field
    image = renderer.render(dtype="uint8", cameras={0: view_attributes(lf.geometry, 3, 4, 1, 1)})
    assert image.dtype == np.uint8
    v = views[1, 1].astype(np.float64)
    straight = v[..., :3] / v[..., 3:]
    encoded = np.where(straight <= 0.0031308, straight * 12.92, 1.055 * straight ** (1 / 2.4) - 0.055)
    expected = np.concatenate([encoded, v[..., 3:]], axis=-1) * 255
    assert np.abs(image.astype(np.float64) - expected).max() <= 1.0


def test_sequences_with_per_frame_cameras(field, renderer):
    views, lf = field
    frames = [{"cameras": {0: view_attributes(lf.geometry, 3, 4, r, c)}} for r, c in [(0, 1), (1, 3), (2, 0)]]
    seq = renderer.render_sequence(frames)
    assert seq.shape == (3, 16, 24, 4)
    for frame, (r, c) in zip(seq, [(0, 1), (1, 3), (2, 0)]):
        np.testing.assert_allclose(frame, views[r, c], atol=1e-4)


def test_per_frame_uniforms_and_time():
    program = """uniform LtFloat level = 0.25;
uniform LtVec2 pair = LtVec2(0, 0);
LtColor main(LtVec2 p) { return LtVec4(level, pair.x, LiTime() / 10, 1); }
"""
    r = ls.Renderer(program=program, width=8, height=4)
    first = r.render()
    np.testing.assert_allclose(first[0, 0], [0.25, 0, 0, 1], atol=1e-6)
    seq = r.render_sequence([{"uniforms": {"level": 0.5}, "time": 1.0},
                             {"uniforms": {"pair": (0.75, 0.0)}, "time": 2.5}])
    np.testing.assert_allclose(seq[0, 2, 3], [0.5, 0.0, 0.1, 1.0], atol=1e-6)
    np.testing.assert_allclose(seq[1, 2, 3], [0.5, 0.75, 0.25, 1.0], atol=1e-6)
    timed = r.render_sequence(3, fps=10)
    np.testing.assert_allclose(timed[:, 0, 0, 2], [0.0, 0.01, 0.02], atol=1e-6)
    with pytest.raises(KeyError):
        r.set_uniform("nothing", 1.0)
    with pytest.raises(ValueError):
        r.set_uniform("pair", 1.0)


def test_frames_are_averaged_for_programs_that_read_the_frame_index():
    # Frame k of N draws k / (N - 1): the mean of 0, 1/3, 2/3, 1 is exactly 1/2, and of the 256
    # default frames too; a program without LiFrameIndex() is drawn once whatever the count.
    program = "LtColor main(LtVec2 p) { LtFloat n = LtFloat(max(LiFrameCount() - 1, 1));\n" \
              "  return LtVec4(LtFloat(LiFrameIndex()) / n, LtFloat(LiFrameCount()) / 256.0, 0, 1); }\n"
    r = ls.Renderer(program=program, width=4, height=2)
    np.testing.assert_allclose(r.render(accumulate=4)[1, 3], [0.5, 4 / 256, 0, 1], atol=1e-6)
    assert ls.DEFAULT_FRAME_COUNT == 256
    np.testing.assert_allclose(r.render()[0, 0], [0.5, 1.0, 0, 1], atol=1e-6)
    np.testing.assert_allclose(r.render(accumulate=1)[0, 0], [0.0, 1 / 256, 0, 1], atol=1e-6)
    for bad in (0, ls.MAX_FRAME_COUNT + 1):
        with pytest.raises(ls.RenderError) as e:
            r.render(accumulate=bad)
        assert e.value.code == "R0107"
    with pytest.raises(TypeError):
        r.render(accumulate=2.5)


def test_light_field_attributes_between_frames(field):
    views, lf = field
    s = ls.Scene()
    s.add_camera()
    s.add_lightfield(lf)
    view_camera(s, lf.geometry, 3, 4, 1, 1)
    r = ls.Renderer(s, PINHOLE, width=24, height=16)
    np.testing.assert_allclose(r.render(), views[1, 1], atol=1e-4)
    # Moving the light field one view step (2/3) to the right puts the camera at view (1, 0) of
    # its local frame, with the image plane 2/3 left of the st rectangle: 8 of the 24 pixels.
    step = (lf.geometry.uv_max[0] - lf.geometry.uv_min[0]) / 3
    moved = r.render(lightfields={0: {"translate": (step, 0, 0)}})
    np.testing.assert_allclose(moved[:, 8:], views[1, 0][:, :-8], atol=1e-4)
    assert np.abs(moved[:, :7]).max() < 1e-6, "outside the st rectangle: transparent"
    back = r.render(lightfields={0: {"transform": np.eye(4).ravel()}})
    np.testing.assert_allclose(back, views[1, 1], atol=1e-4)


def test_compile_errors_leave_the_previous_program(renderer, field):
    views, lf = field
    with pytest.raises(ls.CompileError) as caught:
        renderer.set_program("LtColor main(LtVec2 p) { return nope; }")
    assert caught.value.diagnostics[0].code == "E0200"
    image = renderer.render(cameras={0: view_attributes(lf.geometry, 3, 4, 0, 0)})
    np.testing.assert_allclose(image, views[0, 0], atol=1e-4)


def test_osmesa_gives_the_egl_image(field):
    views, lf = field
    frames = []
    for backend in ["egl", "osmesa"]:
        s = ls.Scene()
        s.add_camera(eye=(0.2, 0.1, 1.0), target=(0, 0, -1), fov=60, aperture=0.2)
        s.add_lightfield(lf)
        r = ls.Renderer(s, PINHOLE, backend=backend, width=20, height=20)
        assert r.backend == backend
        frames.append(r.render())
    np.testing.assert_array_equal(frames[0], frames[1])


def test_images_show_in_jupyter(renderer, tmp_path):
    image = renderer.render()
    png = image._repr_png_()
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    assert renderer._repr_png_()[:8] == b"\x89PNG\r\n\x1a\n"
    ls.write_image(image, tmp_path / "frame.png")
    assert (tmp_path / "frame.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_bad_backend():
    with pytest.raises(ValueError):
        ls.Renderer(backend="vulkan")


def _read_pfm(path):
    with open(path, "rb") as f:
        assert f.readline().strip() == b"Pf"
        w, h = map(int, f.readline().split())
        scale = float(f.readline())
        a = np.frombuffer(f.read(), dtype="<f4" if scale < 0 else ">f4").reshape(h, w)
    return a[::-1]


def test_depth_and_rgbd_are_lsrenders(tmp_path, tool):
    """render_depth is `lsrender --aov depth`, render_rgbd `lsrender --rgbd`: one CameraDepth."""
    import subprocess
    lsf = tmp_path / "cards.lsf"
    subprocess.run([tool("lsfield"), "synth", "refocus", "--views", "5x5", "--size", "32x32", "-o", str(lsf), "-q"],
                   check=True, timeout=60)
    (tmp_path / "scene.toml").write_text(
        '[[camera]]\nname = "cam"\nposition = [0.0, 0.0, 2.0]\nlower_left = [-0.2, -0.2, 1.0]\n'
        'right = [0.4, 0.0, 0.0]\nup = [0.0, 0.4, 0.0]\n\n[[lightfield]]\nname = "lf"\npath = "cards.lsf"\n')
    program = "LtColor main(LtVec2 p) { return LiSampleLF(lf, LiGetRay(0, p, LtVec2(0.0))); }"
    (tmp_path / "s.lsl").write_text(program + "\n")
    r = ls.Renderer(ls.Scene.load(tmp_path / "scene.toml"), program, width=20, height=16)
    depth = r.render_depth()
    assert depth.shape == (16, 20) and depth.dtype == np.float32
    subprocess.run([tool("lsrender"), str(tmp_path / "scene.toml"), str(tmp_path / "s.lsl"), "--size", "20x16",
                    "--aov", "depth", "-o", str(tmp_path / "d.pfm"), "-q"], check=True, timeout=120)
    np.testing.assert_array_equal(depth, _read_pfm(tmp_path / "d.pfm"))
    assert np.isinf(depth[0, -1])  # the top-right corner sees past the cards
    rgbd = r.render_rgbd(accumulate=1)
    assert rgbd.shape == (16, 40, 4)
    np.testing.assert_allclose(rgbd[:, :20, :3], r.render(accumulate=1)[:, :, :3], atol=1e-6)
    grey = rgbd[:, 20:, 0]
    finite = np.isfinite(depth)
    assert grey[finite][np.argmin(depth[finite])] == pytest.approx(1.0)  # nearest white
    assert np.all(grey[~finite] == 0)  # nothing: black
    # No depth to read: R0008, as lsrender says.
    plain = ls.Scene()
    plain.add_camera()
    plain.add_lightfield(ls.LightField.from_numpy(pattern_views(2, 2, 8, 8)), name="lf")
    with pytest.raises(ls.RenderError, match="R0008|R0004"):
        ls.Renderer(plain, program, width=4, height=4).render_depth()
