"""Exceptions raised by lightshop, carrying the structured diagnostics of the libraries.

``str(error)`` is exactly what the command-line tools print (``lsc``, ``lsrender``)::

    shader.lsl:13:14: error[E0201]: unknown function `SampleLF`
            col += SampleLF(0, LiGetRay(0, currentPixel, LtVec2(i, j)));
                   ^^^^^^^^
    shader.lsl:13:14: note: did you mean `LiSampleLF`?
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, List, Optional


@dataclass(frozen=True)
class Note:
    """A note attached to a diagnostic; ``file`` is None (and line/column 0) when it has no place."""

    message: str
    file: Optional[str] = None
    line: int = 0
    column: int = 0


@dataclass(frozen=True)
class Diagnostic:
    """One diagnostic: ``file:line:column: severity[code]: message`` plus notes (docs/diagnostics.md)."""

    severity: str
    code: str
    message: str
    file: Optional[str]
    line: int
    column: int
    end_line: int = 0
    end_column: int = 0
    notes: List[Note] = field(default_factory=list)

    @staticmethod
    def from_json(d: dict[str, Any]) -> "Diagnostic":
        """One entry of the ``diagnostics`` list of ``lsc --diagnostics json`` (docs/diagnostics.md)."""
        notes = [Note(message=n.get("message", ""), file=n.get("file") or None, line=n.get("line", 0),
                      column=n.get("column", 0)) for n in d.get("notes", [])]
        return Diagnostic(severity=d.get("severity", "error"), code=d.get("code", ""), message=d.get("message", ""),
                          file=d.get("file") or None, line=d.get("line", 0), column=d.get("column", 0),
                          end_line=d.get("end_line", 0), end_column=d.get("end_column", 0), notes=notes)

    def __str__(self) -> str:
        where = f"{self.file}:{self.line}:{self.column}: " if self.file else ""
        return f"{where}{self.severity}[{self.code}]: {self.message}"


class LightShopError(Exception):
    """Base class of every lightshop error."""


class DiagnosticsError(LightShopError):
    """An error with diagnostics in source files (a program, a scene file)."""

    def __init__(self, rendered: str, diagnostics: List[dict[str, Any]]):
        super().__init__(rendered)
        self.rendered = rendered
        self.diagnostics: List[Diagnostic] = [Diagnostic.from_json(d) for d in diagnostics]

    def __str__(self) -> str:
        return self.rendered.rstrip("\n")


class CompileError(DiagnosticsError):
    """A ray-shading program did not compile (codes E…)."""


class SceneError(DiagnosticsError):
    """A scene (TOML) did not parse or check (codes S…)."""


class LightFieldError(LightShopError):
    """A light field could not be read, imported or written (codes LF…)."""

    def __init__(self, rendered: str, code: str, file: str, line: int, column: int, message: str):
        super().__init__(rendered)
        self.code, self.file, self.line, self.column, self.message = code, file, line, column, message


class RenderError(LightShopError):
    """The renderer failed without a place in a file: no GL context, a GL limit (codes R…)."""

    def __init__(self, message: str, code: str):
        super().__init__(message)
        self.code = code


class SettingError(RenderError, ValueError):
    """A uniform or camera value the renderer refuses, by the rule ``lsrender --set`` applies (one
    check in the C++ libraries for every entry point): ``code`` R0102 for a uniform's value (an
    ``LtInt`` set to 1.5, 2**31 or NaN), R0105 for a camera key its form lacks or a value it cannot
    take. A ``ValueError`` too."""


class UnknownNameError(RenderError, KeyError):
    """A uniform the program does not declare (``code`` R0101; the message lists those it does) or
    a camera the scene lacks (R0104). A ``KeyError`` too."""

    def __str__(self) -> str:
        return str(self.args[0]) if self.args else ""
