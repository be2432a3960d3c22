"""Tracks and camera paths from Python (docs/animation.md): added and listed, checked by the
scene file's validator, evaluated by Scene.at and by the renderer's time against values computed
here by hand, and written back by to_toml."""
from __future__ import annotations

import math

import numpy as np
import pytest

import lightshop as ls

CAMERA = """[[camera]]
name = "view"
eye = [0.0, 0.0, 2.0]
target = [0.0, 0.0, 0.0]
focus_distance = 2.0
"""

# The lens centre as the colour (float32, linear: no encoding between).
POSITION = """uniform LtFloat gain = 1.0;
LtColor main(LtVec2 p) {
  LtRay ray = LiGetRay(0, p, LtVec2(0, 0));
  return LtVec4(ray.pos.x / 4 + 0.5, ray.pos.y / 4 + 0.5, ray.pos.z / 4 + 0.5, gain);
}
"""


def test_a_focus_pull_is_evaluated_linearly_or_by_smoothstep():
    s = ls.Scene.from_toml(CAMERA)
    s.add_track(camera="view", path="focus_pull", to=4.0, duration=2.0, start=1.0)
    assert s.tracks == [{"camera": "view", "path": "focus_pull", "interpolation": "smooth", "duration": 2.0,
                         "start": 1.0, "to": 4.0}]
    assert s.duration == 3.0
    u = 0.25 * 0.25 * (3 - 2 * 0.25)  # a quarter of the way, eased
    assert s.at(1.5).cameras[0]["focus_distance"] == pytest.approx(2.0 + 2.0 * u, abs=1e-12)
    assert s.at(0.0).cameras[0]["focus_distance"] == 2.0
    assert s.at(9.0).cameras[0]["focus_distance"] == 4.0
    assert s.at(2.0).tracks == []  # a still
    s.clear_tracks()
    s.add_track(camera="view", attribute="aperture", keys=[(0, 0.0), (2, 0.4)])
    assert s.at(0.5).cameras[0]["aperture"] == pytest.approx(0.1, abs=1e-12)


def test_refused_tracks_carry_the_scene_files_codes():
    s = ls.Scene.from_toml(CAMERA)
    cases = [
        (dict(camera="view", attribute="fov", keys=[(1, 40.0), (1, 30.0)]), "S0014"),
        (dict(camera="view", attribute="aperture", keys=[(0, -0.1)]), "S0015"),
        (dict(camera="view", attribute="eye", keys=[(0, [0.0, 0.0])]), "S0015"),
        (dict(camera="view", attribute="fov", keys=[(math.nan, 40.0)]), "S0016"),
        (dict(camera="view", attribute="zoom", keys=[(0, 1.0)]), "S0013"),
        (dict(camera="nope", attribute="fov", keys=[(0, 1.0)]), "S0013"),
        (dict(camera="view", path="orbit"), "S0017"),  # no duration
        (dict(uniform="gain", keys=[(i, 1.0) for i in range(4097)]), "S0012"),
    ]
    for spec, code in cases:
        with pytest.raises(ls.SettingError) as e:
            s.add_track(**spec)
        assert e.value.code == code, (spec, str(e.value))
    assert s.tracks == []


def test_the_renderers_time_moves_the_orbit_and_the_uniform():
    s = ls.Scene.from_toml(CAMERA)
    s.add_track(camera="view", path="orbit", duration=4.0)
    s.add_track(uniform="gain", keys=[(0, 0.0), (4, 1.0)])
    r = ls.Renderer(s, POSITION, width=4, height=4)
    for t in (0.0, 0.5, 1.0, 2.5, 4.0):
        frame = np.asarray(r.render(time=t))
        angle = 2 * math.pi * t / 4  # a turn in 4 s, about the camera's up (+y), from +z to +x
        pos = (frame[0, 0, :3] - 0.5) * 4
        assert pos == pytest.approx([2 * math.sin(angle), 0.0, 2 * math.cos(angle)], abs=1e-5), t
        assert frame[0, 0, 3] == pytest.approx(t / 4, abs=1e-6)
    # A sequence is frame i at i/fps, as lsrender --frames.
    seq = r.render_sequence(3, fps=2)
    assert (seq[2, 0, 0, :3] - 0.5) * 4 == pytest.approx([2.0, 0.0, 0.0], abs=1e-5)


def test_tracks_survive_to_toml(tmp_path):
    s = ls.Scene.from_toml(CAMERA)
    s.add_track(camera="view", path="circle", radius=0.25, duration=2.0)
    s.add_track(uniform="gain", keys=[(0, [1.0, 0.0]), (1, [0.0, 1.0])], interpolation="smooth")
    s.save(tmp_path / "scene.toml")
    again = ls.Scene.load(tmp_path / "scene.toml")
    assert again.tracks == s.tracks
    for t in (0.0, 0.3, 1.7):
        assert again.at(t).cameras[0]["eye"] == pytest.approx(s.at(t).cameras[0]["eye"], abs=1e-12)
        assert again.at(t).uniforms["gain"] == pytest.approx(s.at(t).uniforms["gain"], abs=1e-12)
