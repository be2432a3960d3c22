"""The EGL device choice from Python: ``lightshop.gpus()`` lists what ``lsrender --list-gpus``
lists, ``Renderer(gpu=…)`` takes what ``lsrender --gpu`` takes and refuses what it refuses (R0110),
and ``LIGHTSHOP_GPU`` applies when ``gpu`` is not given. Nothing here needs a GPU."""
from __future__ import annotations

import os
import subprocess

import pytest

import lightshop as ls

PROGRAM = "LtColor main(LtVec2 p) { return LtVec4(p.x / 8.0, 0.5, 0.25, 1); }"


def scene() -> ls.Scene:
    s = ls.Scene()
    s.add_camera()
    return s


def test_gpus_lists_what_lsrender_lists():
    devices = ls.gpus()
    assert [d["index"] for d in devices] == list(range(len(devices)))
    for d in devices:
        assert d["kind"] in ("hardware", "software")
        assert d["usable"] == (d["problem"] == "")
    lsrender = os.environ.get("LIGHTSHOP_LSRENDER")
    if lsrender:
        listed = subprocess.run([lsrender, "--list-gpus"], capture_output=True, text=True, check=True).stdout
        assert [line.split(" ")[:2] for line in listed.splitlines()] == [[str(d["index"]), d["kind"]] for d in devices]


def test_an_index_renders_on_that_device_and_the_variable_agrees(monkeypatch):
    devices = ls.gpus()
    if not devices:
        pytest.skip("EGL lists no devices here")
    r = ls.Renderer(scene(), PROGRAM, width=8, height=8, gpu=0)
    assert f"; EGL device 0 ({devices[0]['kind']}" in r.device
    if devices[0]["usable"]:
        assert r.device.startswith(devices[0]["renderer"])
    monkeypatch.setenv("LIGHTSHOP_GPU", "0")
    from_variable = ls.Renderer(scene(), PROGRAM, width=8, height=8)
    assert from_variable.device == r.device
    assert (from_variable.render() == r.render()).all()
    # The argument wins, and the variable is not read then.
    monkeypatch.setenv("LIGHTSHOP_GPU", "nonsense")
    assert ls.Renderer(scene(), PROGRAM, width=8, height=8, gpu="auto").device.endswith(")")


@pytest.mark.parametrize("bad", [-1, "x", "1.5", "0x1", " 1", "99999", 1024, True, 1.0, "AUTO"])
def test_values_that_are_no_device_are_r0109(bad):
    with pytest.raises(ls.SettingError) as caught:
        ls.Renderer(scene(), PROGRAM, width=8, height=8, gpu=bad)
    assert caught.value.code == "R0110"
    assert isinstance(caught.value, ValueError)


def test_an_index_past_the_last_device_is_r0109_from_the_argument_and_the_variable(monkeypatch):
    missing = len(ls.gpus())
    with pytest.raises(ls.SettingError) as caught:
        ls.Renderer(scene(), PROGRAM, width=8, height=8, gpu=missing)
    assert caught.value.code == "R0110"
    assert f"gpu= {missing}: there is no EGL device {missing}" in str(caught.value)
    monkeypatch.setenv("LIGHTSHOP_GPU", str(missing))
    with pytest.raises(ls.SettingError) as caught:
        ls.Renderer(scene(), PROGRAM, width=8, height=8)
    assert caught.value.code == "R0110"
    assert f"LIGHTSHOP_GPU {missing}: there is no EGL device {missing}" in str(caught.value)
    monkeypatch.setenv("LIGHTSHOP_GPU", "x")
    with pytest.raises(ls.SettingError) as caught:
        ls.Renderer(scene(), PROGRAM, width=8, height=8)
    assert "LIGHTSHOP_GPU `x` is not a device" in str(caught.value)


def test_gpu_needs_the_egl_backend():
    with pytest.raises(ls.SettingError):
        ls.Renderer(scene(), PROGRAM, backend="osmesa", width=8, height=8, gpu=0)
