"""Videos from Python through the encoder lsrender uses (docs/animation.md): the file ffprobe sees,
the refusals lsrender makes, and nothing left behind by a refused or failed video."""
from __future__ import annotations

import json
import os
import shutil
import subprocess

import numpy as np
import pytest

import lightshop as ls
from lightshop import _lightshop

pytestmark = [
    pytest.mark.skipif(_lightshop.video_support() != "", reason="built without FFmpeg's libraries"),
    pytest.mark.skipif(shutil.which("ffprobe") is None, reason="ffprobe missing"),
]

WAVE = """LtColor main(LtVec2 p) {
  LtFloat t = LiTime();
  return LtVec4(0.5 + 0.5 * sin(p.x * 0.2 + t * 3.0), 0.5 + 0.5 * cos(p.y * 0.1 - t), 0.3, 1.0);
}
"""


def probe(path: str) -> dict:
    out = subprocess.run(["ffprobe", "-v", "error", "-select_streams", "v:0", "-count_frames", "-show_entries",
                          "stream=codec_name,width,height,pix_fmt,r_frame_rate,nb_read_frames,color_space",
                          "-of", "json", path], check=True, capture_output=True, text=True).stdout
    return json.loads(out)["streams"][0]


def test_render_video_streams_frames_into_an_mp4(tmp_path):
    r = ls.Renderer(program=WAVE, width=32, height=16)
    written = r.render_video(tmp_path / "wave.mp4", 12, fps=12)
    assert written == os.fspath(tmp_path / "wave.mp4")
    p = probe(written)
    assert (p["codec_name"], p["width"], p["height"], p["pix_fmt"]) == ("h264", 32, 16, "yuv420p")
    assert (p["r_frame_rate"], p["nb_read_frames"], p["color_space"]) == ("12/1", "12", "bt709")
    assert sorted(os.listdir(tmp_path)) == ["wave.mp4"]


def test_write_video_takes_an_array_of_frames(tmp_path):
    frames = np.zeros((5, 8, 10, 4), dtype=np.float32)
    frames[..., 3] = 1
    frames[:, :, :, 0] = np.linspace(0, 1, 5)[:, None, None]
    p = probe(ls.write_video(frames, tmp_path / "ramp.gif", fps=10))
    assert (p["codec_name"], p["width"], p["height"], p["nb_read_frames"]) == ("gif", 10, 8, "5")


def test_what_lsrender_refuses_python_refuses(tmp_path):
    odd = np.ones((3, 9, 9, 4), dtype=np.float32)
    with pytest.raises(ls.RenderError, match="even width and height") as e:
        ls.write_video(odd, tmp_path / "odd.mp4")
    assert e.value.code == "R0203"
    with pytest.raises(ls.RenderError, match="--quality"):
        ls.write_video(odd[:, :8, :8], tmp_path / "q.webm", quality=101)
    with pytest.raises(ls.RenderError, match="not a video name"):
        ls.write_video(odd, tmp_path / "x.png")
    with pytest.raises(ValueError):
        ls.write_video([], tmp_path / "none.mp4")
    (tmp_path / "taken.mp4").mkdir()
    with pytest.raises(ls.RenderError):
        ls.write_video(odd[:, :8, :8], tmp_path / "taken.mp4")
    assert sorted(os.listdir(tmp_path)) == ["taken.mp4"]
