"""GLSL blocks kept in ``.glsl`` files, spliced into VTK's shader templates by tag name.

A shader file is a sequence of blocks. ``//@@ vertex //VTK::Tag::Impl`` (or ``fragment``) starts a
block that replaces that tag in the stage's template; a block that contains its own tag keeps
VTK's default code there. ``//@@ NAME`` starts a named block that ``//@@include NAME`` pastes into
other blocks. Compile-time options are ``#define`` lines inserted at ``//VTK::System::Dec``.
"""

from __future__ import annotations

import functools
from importlib import resources

import vtk

STAGES = ("vertex", "fragment")


@functools.cache
def shader_blocks(name: str) -> tuple[tuple[str, str, str], ...]:
    """Parse ``shaders/NAME.glsl`` into ``(stage, tag, code)`` blocks, includes resolved."""
    text = resources.files("tamkit.render").joinpath("shaders", f"{name}.glsl").read_text(encoding="utf-8")
    named: dict[str, list[str]] = {}
    blocks: list[tuple[str, str, list[str]]] = []
    current: list[str] | None = None
    for line in text.splitlines():
        if line.startswith("//@@include "):
            assert current is not None, f"{name}.glsl: include outside a block"
            current.append(f"\x00{line.split(None, 1)[1].strip()}")
        elif line.startswith("//@@ "):
            words = line[5:].split()
            current = []
            if words[0] in STAGES:
                blocks.append((words[0], words[1], current))
            else:
                named[words[0]] = current
        elif current is not None:
            current.append(line)

    def expand(lines: list[str]) -> str:
        return "\n".join("\n".join(named[ln[1:]]) if ln.startswith("\x00") else ln for ln in lines)

    return tuple((stage, tag, expand(lines) + "\n") for stage, tag, lines in blocks)


def apply_shader(prop: vtk.vtkShaderProperty, name: str, defines: dict[str, object] | None = None) -> None:
    """Replace the actor's shader code with the blocks of ``shaders/NAME.glsl``.

    Any earlier replacements are cleared first, so calling this again with other ``defines``
    switches variants (VTK recompiles at the next render).
    """
    prop.ClearAllShaderReplacements()
    header = "".join(f"#define {k} {'' if v is True else v}\n" for k, v in (defines or {}).items())
    for stage in STAGES:
        add = prop.AddVertexShaderReplacement if stage == "vertex" else prop.AddFragmentShaderReplacement
        if header:
            add("//VTK::System::Dec", True, "//VTK::System::Dec\n" + header, False)
        for block_stage, tag, code in shader_blocks(name):
            if block_stage == stage:
                add(tag, True, code, False)
