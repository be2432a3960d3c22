"""The package as a hostile user meets it: every refusal is the C++ libraries' own (the check
`lsrender --set` and the scene file make), never a hang, a signal or a truncated value."""
from __future__ import annotations

import math
import os
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import lightshop as ls
from conftest import pattern_views

INT_PROGRAM = "uniform LtInt count = 1;\nLtColor main(LtVec2 p) { return LtVec4(LtFloat(count) / 8.0, 0, 0, 1); }\n"


def run_python(code: str, timeout: float = 60) -> subprocess.CompletedProcess:
    """`code` in a fresh interpreter (the package as this one imports it); ended at `timeout`."""
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path))
    return subprocess.run([sys.executable, "-c", textwrap.dedent(code)], capture_output=True, text=True,
                          timeout=timeout, env=env)


@pytest.fixture
def fifo(tmp_path):
    path = tmp_path / "scene.toml"
    os.mkfifo(path)
    return path


def test_a_fifo_is_refused_at_once_everywhere_a_scene_or_program_is_read(fifo):
    # Each in a child with a timeout: a hang fails the test instead of stalling the suite.
    for call in ["ls.Scene.load(path)", "ls.compile('LtColor main(LtVec2 p) { return LtVec4(1); }', scene=path)",
                 "ls.Renderer(scene=path, width=2, height=2)", "ls.Renderer(width=2, height=2).load_program(path)"]:
        r = run_python(f"""
            import lightshop as ls
            path = {str(fifo)!r}
            try:
                {call}
            except (ls.SceneError, OSError) as e:
                print("refused:", e)
            """, timeout=30)
        assert r.returncode == 0, r.stderr
        assert "refused:" in r.stdout and "FIFO" in r.stdout, (call, r.stdout)


def test_scene_save_writes_through_a_temporary_and_refuses_what_is_no_regular_file(tmp_path, fifo):
    s = ls.Scene(tmp_path)
    s.add_camera("main", eye=(0, 0, 3), target=(0, 0, 0))
    out = tmp_path / "out.toml"
    out.write_text("old")
    s.save(out)
    assert ls.Scene.load(out).cameras[0]["name"] == "main"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out.toml", "scene.toml"]  # no temporary
    with pytest.raises(OSError, match="FIFO"):
        s.save(fifo)  # never renamed over the FIFO
    assert fifo.is_fifo()
    with pytest.raises(OSError, match="folder"):
        s.save(tmp_path)


def test_a_jpeg_onto_a_full_disk_raises_and_leaves_nothing(tmp_path):
    # The file-size limit makes the disk full for this child alone (SIGXFSZ ignored: writes fail
    # with EFBIG instead of ending it), as a full file system does.
    r = run_python(f"""
        import resource, signal
        import numpy as np
        import lightshop as ls
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (4096, 4096))
        noise = np.random.default_rng(1).uniform(0, 1, (512, 512, 4)).astype(np.float32)
        noise[..., 3] = 1
        for name in ["out.jpg", "out.png", "out.exr"]:
            try:
                ls.write_image(noise, {str(tmp_path)!r} + "/" + name)
                print("written", name)
            except ls.RenderError as e:
                print("refused", name, e.code)
        """)
    assert r.returncode == 0, r.stderr
    for name in ["out.jpg", "out.png", "out.exr"]:
        assert f"refused {name} R0201" in r.stdout, r.stdout
    assert list(tmp_path.iterdir()) == []


def test_int_min_divided_by_minus_one_is_a_value_not_a_signal():
    r = run_python("""
        import lightshop as ls
        program = ("LtColor main(LtVec2 p) { LtInt a = -2147483647 - 1; LtInt b = -1;\\n"
                   "  return LtVec4(LtFloat(a / b) * 0.0 + LtFloat(a % b) * 0.0 + 0.5, 0, 0, 1); }\\n")
        print(ls.Renderer(program=program, width=2, height=2).render()[0, 0, 0])
        """)
    assert r.returncode == 0, r.stderr
    assert float(r.stdout.split()[-1]) == pytest.approx(0.5)


@pytest.mark.parametrize("bad", [dict(uv_min=(math.nan, 0)), dict(st_z=math.inf), dict(st_max=(-1, 1)),
                                 dict(uv_z=-1.0, st_z=-1.0)])
def test_geometry_lsfield_would_refuse_is_never_built(bad):
    with pytest.raises(ValueError):
        ls.TwoPlane(**bad)


def test_a_packed_light_field_reads_back_with_lsfield(tmp_path, tool):
    lf = ls.LightField.from_numpy(pattern_views(2, 2, 4, 4))
    lf.pack(tmp_path / "ok.lsf")
    r = subprocess.run([tool("lsfield"), "info", str(tmp_path / "ok.lsf")], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    # Views spread over a uv span of zero: refused where lsfield would refuse the manifest.
    with pytest.raises(ValueError, match="uv_max"):
        ls.LightField.from_numpy(pattern_views(2, 2, 4, 4), ls.TwoPlane(uv_min=(0, 0), uv_max=(0, 0)))


def test_cameras_follow_the_scene_files_limit_and_name_rule():
    s = ls.Scene()
    for bad in ["not a name", "1st", "", "main"]:
        if bad == "main":
            s.add_camera("main")
        with pytest.raises(ValueError):
            s.add_camera(bad)
    many = ls.Scene()
    for _ in range(1024):
        many.add_camera()
    with pytest.raises(ValueError, match="at most 1024 cameras"):
        many.add_camera()
    with pytest.raises(ValueError, match="finite"):
        s.set_uniform("x", math.nan)


@pytest.mark.parametrize("value", [1.5, 2 ** 31, math.nan])
def test_an_ltint_uniform_refuses_what_lsrender_refuses(value, tool):
    r = ls.Renderer(program=INT_PROGRAM, width=2, height=2)
    with pytest.raises(ls.SettingError) as e:
        r.set_uniform("count", value)
    assert e.value.code == "R0102"
    with pytest.raises(ValueError):  # a SettingError is a ValueError too
        r.render(uniforms={"count": value})
    # The same value through lsrender --set: the same code.
    text = "nan" if isinstance(value, float) and math.isnan(value) else str(value)
    assert_lsrender_refuses(tool, INT_PROGRAM, "[[camera]]\n", f"count={text}", "R0102" if text != "nan" else "R010")
    r.set_uniform("count", 4)
    assert r.render()[0, 0, 0] == pytest.approx(0.5)


def assert_lsrender_refuses(tool, program: str, scene: str, setting: str, code: str) -> None:
    import tempfile
    with tempfile.TemporaryDirectory() as d:
        open(os.path.join(d, "p.lsl"), "w").write(program)
        open(os.path.join(d, "s.toml"), "w").write(scene)
        r = subprocess.run([tool("lsrender"), "--backend", "cpu", "--size", "2x2", os.path.join(d, "s.toml"),
                            os.path.join(d, "p.lsl"), "--set", setting, "-o", os.path.join(d, "o.png")],
                           capture_output=True, text=True, timeout=120)
        assert r.returncode != 0 and f"error[{code}" in r.stderr, r.stderr


def test_an_unknown_uniform_lists_the_uniforms_as_the_cli_does():
    r = ls.Renderer(program=INT_PROGRAM, width=2, height=2)
    with pytest.raises(ls.UnknownNameError, match=r"no uniform `counts` \(it declares: count\)") as e:
        r.set_uniform("counts", 1)
    assert e.value.code == "R0101"
    with pytest.raises(KeyError):
        r.set_uniform("counts", 1)


def test_a_uniform_the_program_never_reads_is_set_with_a_warning_as_lsrender_warns():
    program = "uniform LtFloat gain = 1;\nuniform LtFloat spare = 1;\nLtColor main(LtVec2 p) { return LtVec4(gain); }\n"
    r = ls.Renderer(program=program, width=2, height=2)
    with pytest.warns(UserWarning, match=r"warning\[R0101\]: the program declares uniform `spare` but never reads it"):
        r.set_uniform("spare", 2)
    import warnings
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        r.set_uniform("gain", 0.5)  # read: no warning


def test_a_look_at_cameras_focal_distance_is_refused_as_lsrender_set_refuses_it(tool):
    scene = "[[camera]]\nname = \"look\"\neye = [0, 0, 3]\ntarget = [0, 0, 0]\n"
    program = "LtColor main(LtVec2 p) { return LtVec4(LiGetRay(0, p, LtVec2(0, 0)).dir, 1); }\n"
    r = ls.Renderer(ls.Scene.from_toml(scene), program, width=2, height=2)
    with pytest.raises(ls.SettingError, match="`focal_distance` belongs to the image-plane form") as e:
        r.set_camera("look", focal_distance=2.0)
    assert e.value.code == "R0105"
    with pytest.raises(ls.SettingError) as e:
        r.render(cameras={"look": {"fov": 200}})
    assert e.value.code == "R0105"
    assert r.scene.cameras[0]["form"] == "look_at"
    r.set_camera("look", focus_distance=2.0)  # the look-at form's own key
    assert_lsrender_refuses(tool, program, scene, "look.focal_distance=2", "R0105")


def test_a_truncated_pack_in_use_is_data_or_an_error_never_a_signal(tmp_path):
    path = tmp_path / "lf.lsf"
    ls.LightField.from_numpy(pattern_views(3, 3, 32, 32)).pack(path)
    r = run_python(f"""
        import os
        import numpy as np
        import lightshop as ls
        lf = ls.LightField.open({str(path)!r})
        before = np.array(lf.views)
        os.truncate({str(path)!r}, 4096)
        print("same", bool((np.asarray(lf.views) == before).all()), float(np.asarray(lf.linear()).sum()) > 0)
        try:
            ls.LightField.open({str(path)!r})
        except ls.LightFieldError as e:
            print("refused", e.code)
        """)
    assert r.returncode == 0, r.stderr
    assert "same True True" in r.stdout and "refused LF303" in r.stdout, r.stdout
