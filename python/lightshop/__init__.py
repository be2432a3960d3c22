"""LightShop from Python: compile ray-shading programs, build scenes, move light fields to and
from numpy, and render them headless (EGL or OSMesa on Mesa's llvmpipe).

    import lightshop as ls

    field = ls.LightField.open("knights.lsf")              # or LightField.import_source("hci", folder)
    scene = ls.Scene()
    cam = scene.add_camera(eye=(0, 0, 3), target=(0, 0, 0), fov=40)
    scene.add_lightfield(field, name="knights")
    r = ls.Renderer(scene=scene, program=open("refocus.lsl").read(), width=512, height=512)
    image = r.render(uniforms={"stepSizeX": 0.125})        # float32 [H, W, 4], linear premultiplied

Everything here is a thin layer over the C++ libraries that ``lsc``, ``lsrender`` and ``lsfield`` use
(docs/embedding.md); nothing is implemented twice.
"""
from __future__ import annotations

import enum
import os
from dataclasses import dataclass, field
from typing import Any, Callable, Dict, Iterable, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from . import _lightshop
from .errors import (CompileError, Diagnostic, DiagnosticsError, LightFieldError, LightShopError, Note, RenderError,
                     SceneError, SettingError, UnknownNameError)

__all__ = [
    "compile", "CompiledProgram", "LightField", "TwoPlane", "Scene", "Renderer", "Image", "to_srgb8", "write_image",
    "write_video", "DEFAULT_VIDEO_QUALITY",
    "LightShopError", "DiagnosticsError", "CompileError", "SceneError", "LightFieldError", "RenderError",
    "SettingError", "UnknownNameError",
    "Diagnostic", "Note", "__version__", "DEFAULT_FRAME_COUNT", "MAX_FRAME_COUNT", "QUILT_VIEWCONE_DEGREES", "gpus",
    "Sampling", "Wrap", "Content",
]

__version__: str = _lightshop.version()
# Progressive refinement's frame counts (docs/language.md), the runtime's own.
DEFAULT_FRAME_COUNT: int = _lightshop.DEFAULT_FRAME_COUNT
QUILT_VIEWCONE_DEGREES: float = _lightshop.QUILT_VIEWCONE_DEGREES


def _mode_enum(type_name: str) -> Any:
    """One kind of light-field mode as a ``str`` enum, from the C++ table (modes/modes.def): each
    member's value is the text scene files spell it with, so a member stands wherever that text does."""
    members = [(name, text) for (kind, name, _, text) in _lightshop.modes() if kind == type_name]
    cls = enum.Enum(type_name, members, type=str, module=__name__)
    cls.__doc__ = f"A light field's {type_name.lower()}: " + ", ".join(f'``"{text}"``' for _, text in members) + "."
    return cls


# ``Sampling.nearest == "nearest"``; LightFieldRef attributes and ``Renderer.set_lightfield`` take either.
Sampling = _mode_enum("Sampling")
Wrap = _mode_enum("Wrap")
Content = _mode_enum("Content")
MAX_FRAME_COUNT: int = _lightshop.MAX_FRAME_COUNT

PathLike = Union[str, "os.PathLike[str]"]
Values = Union[float, int, bool, Sequence[float], np.ndarray]
TwoPlane = _lightshop.TwoPlane
TwoPlane.__doc__ = """Two-plane geometry in the light field's local frame (docs/lightfield-format.md):
the camera (uv) rectangle at z = uv_z and the image (st) rectangle at z = st_z."""


def gpus() -> List[Dict[str, Any]]:
    """The EGL devices a Renderer can be given as ``gpu=INDEX``, as ``lsrender --list-gpus`` lists
    them: dicts of ``index``, ``kind`` ("hardware" or "software"), ``renderer`` and ``vendor``
    (GL_RENDERER and GL_VENDOR of a context on it), ``drm_file`` ("" when none), ``usable`` and
    ``problem`` (why not usable). Empty where EGL cannot enumerate devices."""
    return list(_lightshop.gpus())


def _gpu_text(gpu: Union[int, str, None]) -> Optional[str]:
    if gpu is None:
        return None
    if isinstance(gpu, bool) or not isinstance(gpu, (int, str)):
        raise SettingError(f"gpu= takes \"auto\" or a device index, not {gpu!r}", "R0110")
    return str(gpu)


# ----------------------------------------------------------------------------- images
class Image(np.ndarray):
    """A rendered frame: a numpy array ``[height, width, 4]``, rows top first.

    float32 frames are linear, premultiplied RGBA; uint8 frames are sRGB-encoded with straight alpha
    (what PNG files hold). In Jupyter the frame shows itself (``_repr_png_``).
    """

    def _repr_png_(self) -> bytes:
        a = np.asarray(self)
        if a.dtype == np.uint8:
            a = _from_srgb8(a)
        return _lightshop.png_bytes(np.ascontiguousarray(a, dtype=np.float32))


def _from_srgb8(a: np.ndarray) -> np.ndarray:
    """uint8 straight-alpha sRGB → float linear premultiplied (for display only)."""
    f = a.astype(np.float32) / 255.0
    rgb = np.where(f[..., :3] <= 0.04045, f[..., :3] / 12.92, ((f[..., :3] + 0.055) / 1.055) ** 2.4)
    return np.concatenate([rgb * f[..., 3:], f[..., 3:]], axis=-1).astype(np.float32)


def to_srgb8(image: np.ndarray) -> np.ndarray:
    """Linear premultiplied float RGBA → straight-alpha sRGB uint8 (the rule PNG output uses)."""
    return _lightshop.to_srgb8(image)


def write_image(image: np.ndarray, path: PathLike) -> None:
    """Writes a float32 linear premultiplied ``[H, W, 4]`` image as PNG/JPEG/TIFF (8-bit sRGB) or EXR
    (linear half float), chosen by the extension, atomically (as ``lsrender -o`` does)."""
    _lightshop.write_image(np.asarray(image, dtype=np.float32), os.fspath(path))


#: ``quality`` of :func:`write_video` unless given (H.264 CRF 18, VP9 CRF 22; docs/animation.md).
DEFAULT_VIDEO_QUALITY: int = _lightshop.DEFAULT_VIDEO_QUALITY


def write_video(frames: Iterable[np.ndarray], path: PathLike, *, fps: float = 24.0,
                quality: Optional[int] = None) -> str:
    """Encodes float32 linear premultiplied ``[H, W, 4]`` frames (an iterable, or one
    ``[n, H, W, 4]`` array) into an MP4 (H.264), WebM (VP9) or GIF chosen by the extension, as
    ``lsrender --frames A-B -o out.mp4`` does (docs/animation.md): yuv420p tagged BT.709, or a
    palette per frame; ``quality`` 0-100. Frames are encoded as they come, so a generator never
    holds the whole video. Atomic: nothing is written unless every frame is. Returns the file
    written. Raises :class:`RenderError` (R0203) for what lsrender refuses (an odd size for MP4 or
    WebM, a rate or quality out of range, a build without FFmpeg)."""
    writer = None
    for frame in frames:
        f = np.asarray(frame, dtype=np.float32)
        if f.ndim != 3 or f.shape[2] != 4:
            raise ValueError("a frame must have the shape [height, width, 4]")
        if writer is None:
            writer = _lightshop.VideoWriter(os.fspath(path), int(f.shape[1]), int(f.shape[0]), float(fps),
                                            DEFAULT_VIDEO_QUALITY if quality is None else int(quality))
        writer.add(f)
    if writer is None:
        raise ValueError("write_video needs at least one frame")
    writer.finish()
    return os.fspath(writer.path)


# ----------------------------------------------------------------------------- compiling
@dataclass(frozen=True)
class CompiledProgram:
    """What :func:`compile` returns: the GLSL text (or SPIR-V words) and the program's interface
    (docs/glsl-interface.md, "Reflection": uniforms with defaults, cameras and light fields used)."""

    glsl: str
    spirv: bytes
    interface: Dict[str, Any]
    warnings: List[Diagnostic] = field(default_factory=list)
    warnings_text: str = ""
    files: List[str] = field(default_factory=list)  # every file read: the program's, then each import


def compile(source: str, scene: Union["Scene", PathLike, None] = None, target: str = "glsl450", *,
            filename: str = "<program>", validate: bool = True,
            sources: Optional[Mapping[str, str]] = None, loader: Optional[Callable[[str], Optional[str]]] = None,
            include_dirs: Sequence[PathLike] = ()) -> CompiledProgram:
    """Compiles a LightShop ray-shading program, as ``lsc`` does.

    ``scene`` (a :class:`Scene` or a scene file's path) lets the compiler check the names and ids
    of cameras and light fields. ``target`` is ``"glsl330"``, ``"glsl450"``, ``"glsles300"`` or
    ``"spirv"``. Raises :class:`CompileError` (or :class:`SceneError`) whose ``diagnostics`` hold
    code, file, line, column, message and notes, and whose ``str()`` is what ``lsc`` prints.

    Imports (``import "focus.lsl";``) are found in ``sources``, a mapping of file names to texts
    (``"lib/focus.lsl"``; an import is looked for relative to the importing file's name, then as
    written); or through ``loader``, called with the imported file's name, relative to the
    importing file's folder, that returns its text or ``None``; or else in files, as ``lsc``
    finds them: beside ``filename``, in ``include_dirs``, the scene's ``include_dirs``,
    ``LIGHTSHOP_INCLUDE_PATH`` and the library. ``files`` of the result lists every file read.
    """
    native_scene = None
    if scene is not None:
        native_scene = (scene if isinstance(scene, Scene) else Scene.load(scene))._native
    r = _lightshop.compile(source, filename, native_scene, target, validate,
                           dict(sources) if sources is not None else None, loader,
                           [os.fspath(d) for d in include_dirs])
    return CompiledProgram(glsl=r["glsl"], spirv=r["spirv"], interface=r["interface"],
                           warnings=[Diagnostic.from_json(d) for d in r["warnings"]], warnings_text=r["warnings_text"],
                           files=list(r["files"]))


# ----------------------------------------------------------------------------- light fields
class LightField:
    """A 4D light field: ``rows × cols`` views of ``height × width`` RGBA texels plus geometry.

    Colour is premultiplied in linear light. ``rgba8`` (and the S3TC ``bc1``/``bc3`` packs) store it
    sRGB-encoded; ``rgba16f``/``rgba32f`` store it linear.
    """

    def __init__(self, native: "_lightshop.LightField"):
        self._native = native

    @staticmethod
    def open(path: PathLike, format: Optional[str] = None, threads: int = 0) -> "LightField":
        """Opens a folder with ``lightfield.toml`` or a ``.lsf`` pack (read in one piece;
        truncating or rewriting the file afterwards does not affect it); with
        ``format`` ("stanford", "hci", "quilt", "grid") imports the folder on the fly."""
        return LightField(_lightshop.LightField.open(os.fspath(path), format or "", threads))

    @staticmethod
    def import_source(format: str, source: PathLike, *, grid: Optional[Tuple[int, int]] = None, pattern: str = "",
                      parameters: Optional[PathLike] = None, viewcone: Optional[float] = None,
                      depth: Optional[PathLike] = None, views: Optional[Tuple[int, int]] = None,
                      baseline: Optional[float] = None, fov: Optional[float] = None, focus: Optional[float] = None,
                      near: Optional[float] = None, far: Optional[float] = None,
                      depth_curve: Optional[str] = None) -> "LightField":
        """Imports what other tools write (``lsfield import``): ``"stanford"``, ``"hci"``, ``"quilt"``
        (``grid=(cols, rows)``, ``viewcone`` degrees, default ``QUILT_VIEWCONE_DEGREES``, lsfield's 35), ``"grid"`` (``grid``, ``pattern``) or
        ``"rgbd"``: a photo with its depth map (docs/depth.md, "RGB-D in"), side by side or with
        ``depth=`` its own image, and lsfield's options by the same names: ``views=(cols, rows)``,
        ``baseline``, ``fov``, ``focus``, ``near``, ``far``, ``depth_curve`` ("inverse" or
        "linear"); None keeps lsfield's default. The importer checks them as it does for lsfield
        (``LightShopError`` LF503 for a bad value)."""
        rgbd = {k: v for k, v in (("depth", os.fspath(depth) if depth is not None else None), ("views", views),
                                  ("baseline", baseline), ("fov", fov), ("focus", focus), ("near", near),
                                  ("far", far), ("depth_curve", depth_curve)) if v is not None}
        return LightField(_lightshop.LightField.import_source(format, os.fspath(source), grid, pattern,
                                                              os.fspath(parameters) if parameters else "",
                                                              QUILT_VIEWCONE_DEGREES if viewcone is None else viewcone,
                                                              rgbd))

    @staticmethod
    def from_numpy(views: np.ndarray, geometry: Optional[TwoPlane] = None, *, copy: bool = False) -> "LightField":
        """Your own views as a light field: ``views`` is ``[rows, cols, height, width, 4]``, uint8
        (sRGB-encoded, premultiplied in linear light: the rgba8 encoding) or float16/float32 (linear
        premultiplied). A C-contiguous array is used in place (no copy) and kept alive; anything else
        is copied once. ``geometry`` is the two-plane geometry (default: both rectangles [-1, 1]²,
        uv at z = 0, st at z = -1)."""
        return LightField(_lightshop.LightField.from_numpy(np.asarray(views), geometry or TwoPlane(), copy))

    @property
    def rows(self) -> int:
        """Rows of views (the v direction of the camera plane)."""
        return self._native.rows

    @property
    def cols(self) -> int:
        """Views in each row (the u direction of the camera plane)."""
        return self._native.cols

    @property
    def width(self) -> int:
        """Each view's width in pixels."""
        return self._native.width

    @property
    def height(self) -> int:
        """Each view's height in pixels."""
        return self._native.height

    @property
    def encoding(self) -> str:
        """"rgba8", "bc1", "bc3", "rgba16f" or "rgba32f"."""
        return self._native.encoding

    @property
    def content(self) -> str:
        """A ``Content`` value's text: "color" or "ray-table"."""
        return self._native.content

    @property
    def parameterization(self) -> str:
        """"two_plane" or "sphere_plane"."""
        return self._native.parameterization

    @property
    def geometry(self) -> TwoPlane:
        """The two-plane geometry (a copy; assign a changed one back to change it)."""
        return self._native.geometry

    @geometry.setter
    def geometry(self, value: TwoPlane) -> None:
        self._native.geometry = value

    @property
    def views(self) -> np.ndarray:
        """The stored texels as ``[rows, cols, height, width, 4]`` (ray tables: ``[rows, cols, 2, …]``),
        read-only and without a copy: uint8 for rgba8, float16 for rgba16f, float32 for rgba32f."""
        return self._native.views()

    @property
    def depth(self) -> Optional[np.ndarray]:
        """The depth per view (docs/lightfield-format.md, "Depth") as float32 ``[rows, cols, height,
        width]``, read-only and without a copy, or None when the light field has none: each value the
        distance along that view's camera axis to what the pixel sees; NaN unknown, +inf nothing there.
        Assign an array of that shape (copied, checked: negative depths raise
        :class:`LightFieldError` LF603) or None."""
        return self._native.depth()

    @depth.setter
    def depth(self, value: Optional[np.ndarray]) -> None:
        self._native.set_depth(None if value is None else np.asarray(value, dtype=np.float32))

    def linear(self) -> np.ndarray:
        """Linear premultiplied float32 ``[rows, cols, height, width, 4]``: the payload itself for
        rgba32f, else decoded once (and kept with the light field)."""
        return self._native.linear()

    def __array__(self, dtype: Any = None, copy: Any = None) -> np.ndarray:
        a = self.linear()
        return a.astype(dtype) if dtype is not None else a

    def converted(self, encoding: str, fast: bool = False) -> "LightField":
        """A copy in another encoding (``fast``: libsquish's range fit for bc1/bc3)."""
        return LightField(self._native.converted(encoding, fast))

    def pack(self, path: PathLike, encoding: Optional[str] = None, fast: bool = False) -> None:
        """Writes a ``.lsf`` pack (``lsfield pack``), in ``encoding`` (default: the current one)."""
        self._native.pack(os.fspath(path), encoding or "", fast)

    def save(self, path: PathLike) -> None:
        """Writes a folder with ``lightfield.toml`` and one image per view, or a ``.lsf`` pack when
        the path ends in ``.lsf``."""
        self._native.save(os.fspath(path))

    def __repr__(self) -> str:
        return (f"LightField({self.rows}x{self.cols} views of {self.width}x{self.height}, {self.encoding}, "
                f"{self.content}, {self.parameterization})")


# ----------------------------------------------------------------------------- scenes
class Scene:
    """Cameras, light fields and uniform values, as a scene file holds them (docs/scene-format.md)
    and as the paper's modeling calls build them (``LiCamera``, ``LiAttributeCam``, ``LiLightField``,
    ``LiAttributeLF``). Ids count from 0 in creation order; programs name objects by id or name.

    Attributes are the scene file's keys: cameras ``position, lower_left, right, up, lens_width,
    lens_height, focal_distance`` (image-plane form) or ``eye, target, up, fov, aperture,
    focus_distance`` (look-at form), plus ``inverse_view_projection`` (16 numbers, column-major);
    light fields ``transform`` (16, row-major, replaces), ``translate``, ``rotate``, ``scale``
    (each on top of the current transform), ``sampling`` and ``wrap``.
    """

    def __init__(self, folder: PathLike = ".", _native: Optional["_lightshop.Scene"] = None):
        """An empty scene; relative light-field paths resolve against ``folder``."""
        self._native = _native if _native is not None else _lightshop.Scene(os.fspath(folder))

    @staticmethod
    def load(path: PathLike) -> "Scene":
        """Reads a scene file; raises :class:`SceneError` with the diagnostics ``lsrender`` prints."""
        return Scene(_native=_lightshop.Scene.load(os.fspath(path)))

    @staticmethod
    def from_toml(text: str, folder: PathLike = ".") -> "Scene":
        """Parses scene TOML; relative paths resolve against ``folder``."""
        return Scene(_native=_lightshop.Scene.from_toml(text, os.fspath(folder)))

    def to_toml(self, folder: Optional[PathLike] = None) -> str:
        """The scene as TOML that :meth:`load` reads back to the same scene; paths relative to
        ``folder`` (default: the scene's own folder)."""
        return self._native.to_toml(os.fspath(folder) if folder is not None else None)

    def save(self, path: PathLike) -> None:
        """Writes the scene file by the rule every LightShop tool writes by (the same C++ helper): a
        temporary file beside it, then renamed onto it; only where nothing or a regular file is (a
        FIFO, a device or a folder raises ``OSError``); a symlink is followed."""
        path = os.fspath(path)
        text = self.to_toml(os.path.dirname(os.path.abspath(path)))
        _lightshop.write_text(path, text)

    @property
    def folder(self) -> str:
        """The folder relative paths in the scene resolve against (a scene file's own folder)."""
        return os.fspath(self._native.folder)

    def add_camera(self, name: Optional[str] = None, **attributes: Values) -> int:
        """``LiCamera``: a new camera (id returned), with attributes given as keywords."""
        camera = self._native.add_camera(name)
        for key, value in attributes.items():
            self.set_camera(camera, key, value)
        return camera

    def set_camera(self, camera: Union[int, str], attribute: str, values: Values) -> None:
        """``LiAttributeCam``: sets one attribute of a camera (by id or name)."""
        self._native.set_camera(camera, attribute, values)

    def add_lightfield(self, source: Union[PathLike, LightField], name: Optional[str] = None,
                       format: Optional[str] = None, **attributes: Union[Values, str]) -> int:
        """``LiLightField``: a light field by path (a folder, a ``.lsf`` pack, or a folder to import
        with ``format``) or as data (a :class:`LightField`), with attributes as keywords."""
        src = source._native if isinstance(source, LightField) else os.fspath(source)
        lf = self._native.add_lightfield(src, name, format)
        for key, value in attributes.items():
            self.set_lightfield(lf, key, value)
        return lf

    def set_lightfield(self, lightfield: Union[int, str], attribute: str, values: Union[Values, str]) -> None:
        """``LiAttributeLF``: sets one attribute of a light field (``sampling`` and ``wrap`` also
        take their scene-file words, e.g. ``"nearest"``, ``"clamp"``, or ``Sampling``/``Wrap`` members)."""
        self._native.set_lightfield(lightfield, attribute, values)

    def set_uniform(self, name: str, value: Values) -> None:
        """A value for the program's ``uniform`` of that name (the scene file's ``[uniforms]``)."""
        self._native.set_uniform(name, value)

    def add_track(self, *, camera: Optional[Union[int, str]] = None, lightfield: Optional[str] = None,
                  uniform: Optional[str] = None, attribute: Optional[str] = None, path: Optional[str] = None,
                  keys: Optional[Iterable[Tuple[float, Values]]] = None, interpolation: Optional[str] = None,
                  **parameters: Values) -> None:
        """A ``[[track]]`` (docs/scene-format.md, "Animation"): keyframes ``[(time, value), ...]`` of a
        camera ``attribute``, a light field's ``translate``/``rotate``/``scale`` or a ``uniform``, or a
        camera ``path`` (``orbit``, ``circle``, ``lawnmower``, ``dolly``, ``focus_pull``) with its
        parameters as keywords (``duration=4.0, turns=1``). Checked as a scene file's track is: a
        refused one raises :class:`SettingError` with its S code."""
        self._native.add_track({"camera": camera, "lightfield": lightfield, "uniform": uniform,
                                "attribute": attribute, "path": path, "interpolation": interpolation,
                                "keys": None if keys is None else list(keys), **parameters})

    def clear_tracks(self) -> None:
        """Removes every track: the scene holds still."""
        self._native.clear_tracks()

    @property
    def tracks(self) -> List[Dict[str, Any]]:
        """Each track as :meth:`add_track` takes it (keys as ``(time, value)`` pairs; a snapshot)."""
        return self._native.tracks

    @property
    def duration(self) -> float:
        """Seconds until the last keyframe or path ends (0 without tracks)."""
        return self._native.duration

    def at(self, time: float) -> "Scene":
        """The scene as its tracks make it at ``time`` (seconds), without tracks: what a renderer
        draws at that time."""
        return Scene(_native=self._native.at(time))

    @property
    def cameras(self) -> List[Dict[str, Any]]:
        """Each camera's id, name, form (``"image_plane"`` or ``"look_at"``) and the attributes of its
        form by their scene-file keys (:attr:`camera_attributes`), defaults resolved: an unset
        ``focal_distance`` or ``focus_distance`` is the distance the renderer uses. A snapshot."""
        return self._native.cameras

    @property
    def lightfields(self) -> List[Dict[str, Any]]:
        """Each light field's id, name, path (None for data), format, sampling, wrap, transform."""
        return self._native.lightfields

    @property
    def uniforms(self) -> Dict[str, Any]:
        """The scene's ``[uniforms]`` values by name (a snapshot)."""
        return self._native.uniforms

    camera_attributes: List[str] = _lightshop.Scene.camera_attributes()
    lightfield_attributes: List[str] = _lightshop.Scene.lightfield_attributes()

    def __repr__(self) -> str:
        return f"Scene({len(self.cameras)} cameras, {len(self.lightfields)} light fields, {len(self.uniforms)} uniforms)"


# ----------------------------------------------------------------------------- rendering
CameraAttributes = Mapping[Union[int, str], Mapping[str, Values]]


class Renderer:
    """Renders a scene with a ray-shading program on a headless GL context (``backend`` "egl",
    the default, or "osmesa"), as ``lsrender`` does.

    ``gpu`` picks the EGL device as ``lsrender --gpu`` does: ``"auto"`` (the first hardware
    device, else Mesa's surfaceless llvmpipe) or an index of :func:`gpus`; ``None`` leaves the
    choice to ``LIGHTSHOP_GPU``. A value refused there is refused here (``SettingError``, R0110).

    Frames are numpy arrays ``[height, width, 4]`` (rows top first): float32 linear premultiplied,
    or uint8 sRGB with straight alpha (``dtype="uint8"``). Uniforms, camera and light-field
    attributes and the time may change per frame; what is set stays set for later frames.
    """

    def __init__(self, scene: Union[Scene, PathLike, None] = None, program: Optional[str] = None, *,
                 backend: str = "egl", width: int = 512, height: int = 512, program_name: str = "<program>",
                 gpu: Union[int, str, None] = None):
        self._native = _lightshop.Renderer(backend, width, height, _gpu_text(gpu))
        self._last: Optional[np.ndarray] = None
        self._scene: Optional[Scene] = None
        if scene is not None:
            self.scene = scene
        if program is not None:
            self.set_program(program, program_name)

    @property
    def backend(self) -> str:
        """The GL context in use: ``"egl"`` or ``"osmesa"``."""
        return self._native.backend

    @property
    def device(self) -> str:
        """The GL renderer, version and vendor, then the device, e.g. "llvmpipe (LLVM 15.0.6, 256 bits) /
        4.5 (Core Profile) Mesa 22.3.6 / Mesa; EGL surfaceless (Mesa)"."""
        return self._native.device

    @property
    def width(self) -> int:
        """The output's width in pixels (the frames render() returns)."""
        return self._native.width

    @width.setter
    def width(self, value: int) -> None:
        self._native.width = value

    @property
    def height(self) -> int:
        """The output's height in pixels."""
        return self._native.height

    @height.setter
    def height(self, value: int) -> None:
        self._native.height = value

    @property
    def scene(self) -> Optional[Scene]:
        """The scene last assigned: a :class:`Scene` or a scene file's path (read into a Scene). The
        renderer takes a copy: edits to the Scene afterwards need assigning it again, and attributes
        given to :meth:`render` change the renderer's copy only. The program, if any, stays."""
        return self._scene

    @scene.setter
    def scene(self, scene: Union[Scene, PathLike]) -> None:
        s = scene if isinstance(scene, Scene) else Scene.load(scene)
        self._native.set_scene(s._native)
        self._scene = s

    def set_program(self, source: str, filename: str = "<program>") -> None:
        """Compiles and loads a ray-shading program against the scene; raises :class:`CompileError`.
        The previous program stays when this one fails."""
        self._native.set_program(source, filename)

    def load_program(self, path: PathLike) -> None:
        """:meth:`set_program` with a file's text (diagnostics name the file)."""
        # Read as the command-line tools read: a FIFO or a device raises OSError at once.
        self.set_program(_lightshop.read_text(os.fspath(path)), os.fspath(path))

    @property
    def glsl(self) -> str:
        """The generated GLSL of the loaded program."""
        return self._native.glsl

    @property
    def interface(self) -> Dict[str, Any]:
        """The program's interface, as ``lsc --interface`` writes it (uniforms with their defaults and
        design metadata, cameras and light fields used, time/resolution/mouse use)."""
        return self._native.interface

    def set_uniform(self, name: str, value: Values) -> None:
        """A uniform's value for the next frames (over the program's default and the scene's).

        A uniform the program declares but never reads is set with a ``UserWarning``
        (``warning[R0101]``): the value changes nothing."""
        self._native.set_uniform(name, value)

    def set_camera(self, camera: Union[int, str], **attributes: Values) -> None:
        """Camera attributes for the next frames (no recompilation)."""
        self._native.set_cameras({camera: attributes})

    def set_lightfield(self, lightfield: Union[int, str], **attributes: Union[Values, str]) -> None:
        """Light-field attributes for the next frames (a changed sampling or wrap relinks)."""
        self._native.set_lightfields({lightfield: attributes})

    def set_view_camera(self, camera: Union[int, str]) -> None:
        """``lsrender --camera``: camera id 0 becomes this one."""
        self._native.set_view_camera(str(camera))

    @property
    def time(self) -> float:
        """Seconds, as ``LiTime()`` sees them; setting it also sets the scene's tracks to their
        values at that time (docs/animation.md), as ``lsrender --time`` does."""
        return self._native.time

    @time.setter
    def time(self, seconds: float) -> None:
        self._native.time = seconds

    def render(self, width: Optional[int] = None, height: Optional[int] = None, *, dtype: str = "float32",
               time: Optional[float] = None, uniforms: Optional[Mapping[str, Values]] = None,
               cameras: Optional[CameraAttributes] = None,
               lightfields: Optional[Mapping[Union[int, str], Mapping[str, Union[Values, str]]]] = None,
               accumulate: Optional[int] = None) -> Image:
        """One frame, ``[height, width, 4]``. ``time``, ``uniforms``, ``cameras`` ({camera: {attribute:
        values}}) and ``lightfields`` apply from this frame on. A program that reads
        ``LiFrameIndex()`` is drawn ``accumulate`` times (default ``DEFAULT_FRAME_COUNT``, 256; 1 to
        ``MAX_FRAME_COUNT``) and the frames averaged, as ``lsrender --accumulate`` does
        (docs/language.md, "Progressive refinement"); a count outside raises ``RenderError``
        (R0107)."""
        if time is not None:
            self.time = time
        for name, value in (uniforms or {}).items():
            self.set_uniform(name, value)
        if cameras:
            self._native.set_cameras(dict(cameras))
        if lightfields:
            self._native.set_lightfields(dict(lightfields))
        frames = DEFAULT_FRAME_COUNT if accumulate is None else accumulate
        if isinstance(frames, bool) or not isinstance(frames, int):
            raise TypeError("accumulate is a number of frames")
        frame = self._native.render(width or self.width, height or self.height, frames)
        self._last = frame
        if dtype == "uint8":
            frame = to_srgb8(frame)
        elif dtype != "float32":
            raise ValueError('dtype is "float32" (linear premultiplied) or "uint8" (sRGB, straight alpha)')
        return frame.view(Image)

    def render_depth(self, width: Optional[int] = None, height: Optional[int] = None) -> np.ndarray:
        """The depth the view camera's rays meet, ``[height, width]`` float32 (+inf where nothing),
        as ``lsrender --aov depth`` writes it (docs/depth.md, "Depth out"): the light fields the
        program samples that have depth, read from the scene's files; ``RenderError`` R0008 when
        none has."""
        return self._native.render_depth(width or self.width, height or self.height)

    def render_rgbd(self, width: Optional[int] = None, height: Optional[int] = None, *, dtype: str = "float32",
                    accumulate: Optional[int] = None) -> Image:
        """Colour and depth side by side, ``[height, 2 * width, 4]``, as ``lsrender --rgbd`` writes
        them (the Looking Glass RGB-D convention: the frame over black on the left, the depth in
        grey on the right, near white; docs/depth.md, "Depth out"). ``dtype`` and ``accumulate``
        as for :meth:`render`."""
        frames = DEFAULT_FRAME_COUNT if accumulate is None else accumulate
        if isinstance(frames, bool) or not isinstance(frames, int):
            raise TypeError("accumulate is a number of frames")
        frame = self._native.render_rgbd(width or self.width, height or self.height, frames)
        if dtype == "uint8":
            frame = to_srgb8(frame)
        elif dtype != "float32":
            raise ValueError('dtype is "float32" (linear premultiplied) or "uint8" (sRGB, straight alpha)')
        return frame.view(Image)

    def render_sequence(self, frames: Union[int, Iterable[Mapping[str, Any]]], *, fps: float = 24.0,
                        width: Optional[int] = None, height: Optional[int] = None, dtype: str = "float32") -> np.ndarray:
        """Several frames as ``[n, height, width, 4]``: ``frames`` is a count (frame i at time i/fps,
        as ``lsrender --frames``) or one dict per frame of :meth:`render`'s keywords
        (``time``, ``uniforms``, ``cameras``, ``lightfields``)."""
        specs: Iterable[Mapping[str, Any]] = ({"time": i / fps} for i in range(frames)) if isinstance(frames, int) else frames
        out = [np.asarray(self.render(width, height, dtype=dtype, **dict(spec))) for spec in specs]
        if not out:
            return np.zeros((0, height or self.height, width or self.width, 4), dtype=np.uint8 if dtype == "uint8" else np.float32)
        return np.stack(out)

    def render_video(self, path: PathLike, frames: Union[int, Iterable[Mapping[str, Any]]], *, fps: float = 24.0,
                     quality: Optional[int] = None, width: Optional[int] = None,
                     height: Optional[int] = None) -> str:
        """Renders frames as :meth:`render_sequence` does (a count, frame i at time i/fps, or one
        dict of :meth:`render`'s keywords per frame) straight into a video file (:func:`write_video`:
        ``.mp4``, ``.webm`` or ``.gif``), one frame in memory at a time. Returns the file written."""
        specs: Iterable[Mapping[str, Any]] = ({"time": i / fps} for i in range(frames)) if isinstance(frames, int) else frames
        return write_video((np.asarray(self.render(width, height, **dict(spec))) for spec in specs), path, fps=fps,
                           quality=quality)

    def draw(self, width: Optional[int] = None, height: Optional[int] = None) -> None:
        """Draws a frame and waits for it, without reading it back (for timing)."""
        self._native.draw(width or self.width, height or self.height)

    def _repr_png_(self) -> Optional[bytes]:
        """Jupyter: the last frame rendered."""
        return None if self._last is None else _lightshop.png_bytes(self._last)
