"""Scene: the paper's modeling calls in Python, and scene TOML in and out."""
from __future__ import annotations

import math

import numpy as np
import pytest

import lightshop as ls
from conftest import ROOT


def matrix(lf) -> np.ndarray:
    return np.array(lf["transform"]).reshape(4, 4)


def rotation_z(degrees: float) -> np.ndarray:
    a = math.radians(degrees)
    return np.array([[math.cos(a), -math.sin(a), 0, 0], [math.sin(a), math.cos(a), 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])


def test_modeling_calls(tmp_path):
    s = ls.Scene(tmp_path)
    cam = s.add_camera("main", eye=(0, 0, 3), target=(0, 0, 0), fov=35)
    assert cam == 0
    s.set_camera("main", "aperture", 0.2)
    c = s.cameras[0]
    assert c["form"] == "look_at" and c["fov"] == 35 and c["aperture"] == pytest.approx(0.2)
    lf = s.add_lightfield(tmp_path / "cards.lsf", name="cards", translate=(0, 0, -1))
    s.set_lightfield(lf, "rotate", (0, 0, 30))
    s.set_lightfield("cards", "scale", 2.0)
    s.set_lightfield("cards", "wrap", "clamp")
    s.set_lightfield("cards", "sampling", 0)
    t = np.eye(4)
    t[2, 3] = -1
    expected = np.diag([2.0, 2.0, 2.0, 1.0]) @ rotation_z(30) @ t  # each on top of the current
    np.testing.assert_allclose(matrix(s.lightfields[0]), expected, atol=1e-12)
    assert s.lightfields[0]["wrap"] == "clamp" and s.lightfields[0]["sampling"] == "nearest"
    s.set_uniform("stepSizeX", 0.125)
    s.set_uniform("count", 3)
    s.set_uniform("flag", True)
    assert s.uniforms == {"stepSizeX": 0.125, "count": 3.0, "flag": True}


def test_bad_attributes_are_value_errors(tmp_path):
    s = ls.Scene(tmp_path)
    s.add_camera()
    with pytest.raises(ValueError, match="unknown camera attribute `zoom`"):
        s.set_camera(0, "zoom", 2)
    with pytest.raises(ValueError):
        s.set_camera(0, "fov", 200)
    with pytest.raises(IndexError):
        s.set_camera(3, "fov", 20)
    s.add_lightfield("x.lsf")
    with pytest.raises(ValueError):
        s.set_lightfield(0, "scale", 0)
    with pytest.raises(KeyError):
        s.set_lightfield("nope", "scale", 1)


def test_camera_attributes_are_the_scene_files(tmp_path):
    # One table (scene/camera_attributes.h) names the keys of scene files, `lsrender --set`, the C API
    # and this package; the modeling API adds the host's inverse view-projection.
    scene_keys = {"position", "lower_left", "right", "up", "lens_width", "lens_height", "focal_distance",
                  "eye", "target", "fov", "aperture", "focus_distance"}
    assert set(ls.Scene.camera_attributes) == scene_keys | {"inverse_view_projection"}
    s = ls.Scene(tmp_path)
    s.add_camera("plane", position=(0, 0, 1), lower_left=(-1, -1, 0), right=(2, 0, 0), up=(0, 2, 0))
    s.add_camera("look", eye=(0, 0, 3), target=(0, 0, 0), fov=40)
    plane, look = s.cameras
    assert set(plane) - {"id", "name", "form"} == {"position", "lower_left", "right", "up", "lens_width", "lens_height", "focal_distance"}
    assert set(look) - {"id", "name", "form"} == {"eye", "target", "up", "fov", "aperture", "focus_distance"}
    # Defaults resolved: an unset focal distance is the image plane's distance.
    assert plane["focal_distance"] == pytest.approx(1.0) and look["fov"] == 40
    # The table's ranges and messages, as a scene file gets them.
    for key, value, message in [("fov", 180, "`fov` must be between 0 and 180 degrees, found 180"),
                                ("lens_width", -1, "`lens_width` must be zero or positive, found -1"),
                                ("focal_distance", 0, "`focal_distance` must be positive, found 0"),
                                ("eye", (1, 2), "`eye` must be 3 numbers, found 2 values")]:
        with pytest.raises(ValueError, match=message):
            s.set_camera("look", key, value)
    with pytest.raises(ls.SceneError, match="`fov` must be between 0 and 180 degrees, found 180"):
        ls.Scene.from_toml("[[camera]]\neye = [0, 0, 3]\ntarget = [0, 0, 0]\nfov = 180\n")
    # Setting a key of the other form changes the camera's form, as in a scene file.
    s.set_camera("look", "position", (0, 0, 2))
    assert s.cameras[1]["form"] == "image_plane"
    assert set(ls.Scene.lightfield_attributes) == {"transform", "translate", "rotate", "scale", "sampling", "wrap"}


def test_toml_round_trip(tmp_path):
    s = ls.Scene(tmp_path)
    s.add_camera("a", position=(0.1, 0.2, 1.0), lower_left=(-1, -1, -1), right=(2, 0, 0), up=(0, 2, 0),
                 lens_width=0.3, lens_height=0.2, focal_distance=1.7)
    s.add_camera("b", eye=(1, 2, 3), target=(0, 0.5, 0), up=(0, 1, 0.1), fov=33.3, aperture=0.01, focus_distance=2.5)
    s.add_lightfield("data/cards.lsf", name="cards", rotate=(10, 20, 30), translate=(0.1, 0.2, 0.3))
    s.add_lightfield("raw", format="stanford", sampling="nearest", wrap="repeat")
    s.set_uniform("stepSizeX", 0.1)
    s.set_uniform("n", 4)
    s.set_uniform("on", False)
    s.set_uniform("v", (1.5, 2.5, 3.5))
    path = tmp_path / "scene.toml"
    s.save(path)
    back = ls.Scene.load(path)
    assert back.cameras == s.cameras
    assert [{k: v for k, v in l.items() if k != "transform"} for l in back.lightfields] == \
           [{k: v for k, v in l.items() if k != "transform"} for l in s.lightfields]
    for a, b in zip(back.lightfields, s.lightfields):
        np.testing.assert_allclose(matrix(a), matrix(b), atol=1e-15)
    assert back.uniforms == s.uniforms


def test_example_scenes_load_and_write_back():
    for example in ["refocus", "toy", "multifocal", "hci-refocus"]:
        path = ROOT / "examples" / example / "scene.toml"
        s = ls.Scene.load(path)
        again = ls.Scene.from_toml(s.to_toml(), folder=path.parent)
        assert again.cameras == s.cameras, example
        assert again.lightfields == s.lightfields, example
        assert again.uniforms == s.uniforms, example


def test_scene_errors_print_like_lsrender(tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text('[[camera]]\nfocal_distnce = 2.0\n')
    with pytest.raises(ls.SceneError) as caught:
        ls.Scene.load(path)
    d = caught.value.diagnostics[0]
    assert d.code.startswith("S") and d.line == 2 and d.file == str(path)
    assert str(caught.value).startswith(f"{path}:2:1: error[")


def test_the_modes_are_the_cpp_tables():
    # modes/modes.def, in its order; each member stands where its text does.
    assert [m.value for m in ls.Sampling] == ["nearest", "quadralinear"]
    assert [m.value for m in ls.Wrap] == ["border", "clamp", "repeat"]
    assert ls.Content.ray_table == "ray-table"
    field = ls.LightField.from_numpy(np.zeros((2, 2, 4, 4, 4), np.float32))
    assert field.content == ls.Content.color
    scene = ls.Scene()
    scene.add_lightfield(field, name="f", sampling=ls.Sampling.nearest, wrap=ls.Wrap.repeat)
    assert (scene.lightfields[0]["sampling"], scene.lightfields[0]["wrap"]) == ("nearest", "repeat")
    scene.set_lightfield("f", "wrap", 1)  # LiAttributeLF's number: the table's value for clamp
    assert scene.lightfields[0]["wrap"] == "clamp"
    with pytest.raises(ValueError, match='wrap is "border", "clamp" or "repeat"'):
        scene.set_lightfield("f", "wrap", "mirror")
    with pytest.raises(ValueError, match=r"`sampling` is 0 \(nearest\) or 1 \(quadralinear\)"):
        scene.set_lightfield("f", "sampling", 0.5)
