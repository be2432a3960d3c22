"""lightshop.compile: GLSL and the interface, and errors exactly as lsc reports them."""
from __future__ import annotations

import struct
import subprocess

import pytest

import lightshop as ls

PROGRAM = """uniform LtFloat gain = 0.5;
uniform LtVec3 tint = LtVec3(1, 0.5, 0.25);
LtColor main(LtVec2 p) { return LtVec4(tint * gain, 1); }
"""

BROKEN = """LtColor main(LtVec2 currentPixel)
{
  LtColor col = LtVec4(0, 0, 0, 0);
  col += SampleLF(0, LiGetRay(0, currentPixel, LtVec2(0, 0)));
  return col;
}
"""


def test_glsl_and_interface():
    r = ls.compile(PROGRAM)
    assert r.glsl.startswith("#version 450")
    assert "void main()" in r.glsl
    names = {u["name"]: u for u in r.interface["uniforms"]}
    assert names["gain"]["type"] == "LtFloat" and names["gain"]["default"] == [0.5]
    assert names["tint"]["default"] == [1.0, 0.5, 0.25]


@pytest.mark.parametrize("target, first", [("glsl330", "#version 330"), ("glsles300", "#version 300 es")])
def test_targets(target, first):
    assert ls.compile(PROGRAM, target=target).glsl.startswith(first)


def test_spirv_is_a_module():
    r = ls.compile(PROGRAM, target="spirv")
    # r.glsl is the GLSL the module was made from, with explicit locations (docs/glsl-interface.md).
    assert "layout(location = 0) uniform " in r.glsl
    assert struct.unpack("<I", r.spirv[:4])[0] == 0x07230203


def test_errors_carry_structured_diagnostics_and_print_like_lsc(tmp_path, tool):
    with pytest.raises(ls.CompileError) as caught:
        ls.compile(BROKEN, filename="shader.lsl")
    e = caught.value
    assert len(e.diagnostics) == 1
    d = e.diagnostics[0]
    assert (d.code, d.file, d.line, d.column, d.severity) == ("E0201", "shader.lsl", 4, 10, "error")
    assert "unknown function `SampleLF`" in d.message
    assert any("LiSampleLF" in n.message for n in d.notes)
    # The same text as lsc prints for the same file.
    (tmp_path / "shader.lsl").write_text(BROKEN)
    lsc = subprocess.run([tool("lsc"), "--color", "never", "shader.lsl"], cwd=tmp_path, capture_output=True, text=True)
    assert lsc.returncode == 1
    assert str(e) == lsc.stderr.rstrip("\n")


def test_scene_names_are_checked(tmp_path):
    scene = ls.Scene(tmp_path)
    scene.add_camera("near", eye=(0, 0, 3))
    program = "LtColor main(LtVec2 p) { return LiSampleLF(cards, LiGetRay(near, p, LtVec2(0, 0))); }"
    with pytest.raises(ls.CompileError) as caught:
        ls.compile(program, scene=scene)
    assert [d.code for d in caught.value.diagnostics][0].startswith("E")
    assert "cards" in str(caught.value)
    scene.add_lightfield(tmp_path / "cards.lsf", name="cards")
    r = ls.compile(program, scene=scene)
    assert r.interface["lightfields_used"] == [0]


def test_a_bad_target_is_a_value_error():
    with pytest.raises(ValueError):
        ls.compile(PROGRAM, target="hlsl")


# ----------------------------------------------------------------------------- imports
MAIN_IMPORTING = 'import "lib/focus.lsl";\nLtColor main(LtVec2 p) { return LtVec4(twice(p.x)); }\n'
FOCUS = "LtFloat twice(LtFloat x) { return 2.0 * x; }\n"


def test_imports_from_sources():
    r = ls.compile(MAIN_IMPORTING, filename="main.lsl", sources={"lib/focus.lsl": FOCUS})
    assert "float twice(float x)" in r.glsl
    assert r.files == ["main.lsl", "lib/focus.lsl"]


def test_imports_through_a_loader():
    asked = []

    def loader(name):
        asked.append(name)
        return FOCUS if name == "src/lib/focus.lsl" else None

    r = ls.compile(MAIN_IMPORTING, filename="src/main.lsl", loader=loader)
    assert r.files == ["src/main.lsl", "src/lib/focus.lsl"]
    assert asked == ["src/lib/focus.lsl"]
    with pytest.raises(ls.CompileError) as e:
        ls.compile(MAIN_IMPORTING, filename="main.lsl", loader=lambda name: None)
    assert e.value.diagnostics[0].code == "E0700"


def test_imports_from_files_as_lsc_reads_them(tmp_path):
    (tmp_path / "inc").mkdir()
    (tmp_path / "inc" / "lib").mkdir()
    (tmp_path / "inc" / "lib" / "focus.lsl").write_text(FOCUS)
    r = ls.compile(MAIN_IMPORTING, filename=str(tmp_path / "main.lsl"), include_dirs=[tmp_path / "inc"])
    assert r.files[1] == str(tmp_path / "inc" / "lib" / "focus.lsl")
    with pytest.raises(ls.CompileError) as e:
        ls.compile(MAIN_IMPORTING, filename=str(tmp_path / "main.lsl"))
    assert e.value.diagnostics[0].code == "E0700"


def test_import_errors_name_the_imported_file():
    with pytest.raises(ls.CompileError) as e:
        ls.compile(MAIN_IMPORTING, filename="main.lsl",
                   sources={"lib/focus.lsl": "LtFloat twice(LtFloat x) {\n  return nope;\n}\n"})
    d = e.value.diagnostics[0]
    assert (d.code, d.file, d.line) == ("E0200", "lib/focus.lsl", 2)
    with pytest.raises(ValueError):
        ls.compile(MAIN_IMPORTING, sources={}, loader=lambda n: None)
