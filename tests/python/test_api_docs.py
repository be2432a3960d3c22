"""The package's promise of docstrings and type hints (docs/embedding.md, "Rendering"): every public
name, and every public method and property of the public classes written in Python, says what it
is and is annotated (the extension module's own classes are described by _lightshop.pyi)."""
import inspect

import lightshop as ls


def python_class(obj):
    return inspect.isclass(obj) and obj.__module__ in ("lightshop", "lightshop.errors")


def public_members(cls):
    for name, value in vars(cls).items():
        if name.startswith("_"):
            continue
        if isinstance(value, property):
            yield name, value.fget
        elif isinstance(value, (staticmethod, classmethod)):
            yield name, value.__func__
        elif inspect.isfunction(value):
            yield name, value


def test_every_public_name_has_a_docstring():
    missing = [name for name in ls.__all__ if not (inspect.getdoc(getattr(ls, name)) or "").strip()]
    assert missing == []


def test_every_public_method_and_property_has_a_docstring():
    missing = []
    for name in ls.__all__:
        obj = getattr(ls, name)
        if python_class(obj):
            missing += [f"{name}.{m}" for m, f in public_members(obj) if not (f.__doc__ or "").strip()]
    assert missing == []


def test_public_functions_and_methods_have_type_hints():
    unhinted = []
    for name in ls.__all__:
        obj = getattr(ls, name)
        members = [(name, obj)] if inspect.isfunction(obj) else []
        if python_class(obj):
            members += [(f"{name}.{m}", f) for m, f in public_members(obj)]
        for label, f in members:
            hints = inspect.signature(f)
            params = [p for p in hints.parameters.values() if p.name not in ("self", "cls")
                      and p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD)]
            if any(p.annotation is inspect.Parameter.empty for p in params) or hints.return_annotation is inspect.Signature.empty:
                unhinted.append(label)
    assert unhinted == []
