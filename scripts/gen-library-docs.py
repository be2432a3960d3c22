#!/usr/bin/env python3
"""Writes the library references of docs/language.md from their sources.

- The built-in library: stdlib/library.def, the single source of its signatures and documentation,
  rendered between the `<!-- library:begin -->` and `<!-- library:end -->` markers.
- The library written in LightShop: the files of stdlib/lsl/ (imported as `lightshop/NAME.lsl`),
  rendered between
  `<!-- lsl-library:begin -->` and `<!-- lsl-library:end -->`. A file's leading `//!` lines
  describe the file; the `///` lines right before a struct or function describe it. Every struct
  and function at file scope must have them (an undocumented one is an error here).

With --check it only verifies that the docs are up to date (the test suite runs that).
"""
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
DEF = ROOT / "stdlib" / "library.def"
LSL = ROOT / "stdlib" / "lsl"
DOC = ROOT / "docs" / "language.md"
BEGIN, END = "<!-- library:begin -->", "<!-- library:end -->"
LSL_BEGIN, LSL_END = "<!-- lsl-library:begin -->", "<!-- lsl-library:end -->"

GENERIC = {
    "genF": "LtFloat|LtVec2|LtVec3|LtVec4 (`genF`)",
}


def render():
    out = []
    section = None
    rows = []

    def flush():
        if section and rows:
            out.append(f"### {section}\n")
            out.append("| signature | meaning |")
            out.append("|---|---|")
            out.extend(rows)
            out.append("")

    for raw in DEF.read_text(encoding="utf-8").splitlines():
        line = raw.strip()
        if line.startswith("## "):
            flush()
            section = line[3:]
            rows = []
            continue
        if not line or line.startswith("#"):
            continue
        doc = ""
        if " | " in line:
            line, doc = line.split(" | ", 1)
        doc = doc.replace("|", "\\|")
        if line.startswith("constant "):
            _, type_, name, _, value = line.split(None, 4)
            rows.append(f"| `const {type_} {name} = {value}` | {doc} |")
        elif line.startswith("function "):
            sig = line[len("function "):].split(" => ")[0].strip()
            sig = sig.replace("LtCameraId", "LtInt").replace("LtLightFieldId", "LtInt")
            rows.append(f"| `{sig}` | {doc} |")
    flush()
    return "\n".join(out).rstrip() + "\n"


def declaration(lines, i):
    """The declaration starting at lines[i]: a struct with its fields, or a function's signature.
    Returns (text, next index)."""
    if lines[i].startswith("struct "):
        fields = []
        j = i + 1
        while not lines[j].startswith("}"):
            fields.append(lines[j].strip())
            j += 1
        return lines[i].rstrip(" {") + " { " + " ".join(fields) + " };", j + 1
    sig = []
    j = i
    while True:
        part = lines[j].strip()
        if part == "{" or part.endswith("{") or part.endswith(";"):
            sig.append(part.rstrip("{;").strip())
            break
        sig.append(part)
        j += 1
    return " ".join(s for s in sig if s), j + 1


def render_lsl():
    out = []
    errors = []
    for path in sorted(LSL.glob("*.lsl")):
        rel = "lightshop/" + path.name
        lines = path.read_text(encoding="utf-8").splitlines()
        intro = []
        i = 0
        while i < len(lines) and lines[i].startswith("//!"):
            intro.append(lines[i][4:] if len(lines[i]) > 3 else "")
            i += 1
        imports = []
        rows = []
        doc = []
        while i < len(lines):
            line = lines[i]
            if line.startswith("///"):
                doc.append(line[4:])
                i += 1
                continue
            if line.startswith("import "):
                imports.append(line.split('"')[1])
            top = line and not line[0].isspace() and not line.startswith(("//", "}", "{", "import "))
            if top and "(" in line or line.startswith("struct "):
                start = i + 1
                text, i = declaration(lines, i)
                if not doc:
                    errors.append(f"{rel}:{start}: `{text}` has no `///` documentation")
                rows.append(f"| `{text}` | {' '.join(doc).replace('|', chr(92) + '|')} |")
                doc = []
                continue
            doc = []
            i += 1
        out.append(f"#### `{rel}`\n")
        out.append("\n".join(intro).strip() + "\n")
        if imports:
            out.append("Imports " + ", ".join(f"`{name}`" for name in imports) + ".\n")
        out.append("| declaration | meaning |")
        out.append("|---|---|")
        out.extend(rows)
        out.append("")
    if errors:
        sys.stderr.write("\n".join(errors) + "\n")
        sys.exit(1)
    return "\n".join(out).rstrip() + "\n"


def replace(text, begin, end, body):
    start, stop = text.index(begin) + len(begin), text.index(end)
    return text[:start] + "\n" + body + text[stop:]


def main():
    text = DOC.read_text(encoding="utf-8")
    new = replace(text, BEGIN, END, render())
    new = replace(new, LSL_BEGIN, LSL_END, render_lsl())
    if "--check" in sys.argv:
        if new != text:
            sys.stderr.write("docs/language.md: a library reference is out of date; run scripts/gen-library-docs.py\n")
            return 1
        return 0
    DOC.write_text(new, encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
