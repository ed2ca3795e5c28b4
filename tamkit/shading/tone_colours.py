"""The colours of the tone view: paper and each of the six tones in its own colour, so a mesh shows
which tone (blend of tones) every pixel takes. One table, spliced into the shader as a define and
drawn under the studio's tone strip as its key.

Light to dark, sampled from viridis (light yellow → dark purple), so the colours also darken
with the tones they stand for; paper (no tone) is white.
"""

from __future__ import annotations

#: Paper, then tones 0 (lightest) … 5 (darkest): sRGB in [0, 1].
TONE_COLOURS: tuple[tuple[float, float, float], ...] = (
    (1.0, 1.0, 1.0),
    (0.993, 0.906, 0.144),
    (0.553, 0.843, 0.251),
    (0.208, 0.718, 0.475),
    (0.129, 0.565, 0.553),
    (0.231, 0.322, 0.545),
    (0.267, 0.005, 0.329),
)


def tone_colours_glsl() -> str:
    """`TONE_COLOURS` as a GLSL ``vec3[7]`` constructor (the shader's ``HATCH_TONE_COLOURS``).

    Examples
    --------
    >>> tone_colours_glsl()[:40]
    'vec3[7](vec3(1.0, 1.0, 1.0), vec3(0.993,'
    """
    return f"vec3[{len(TONE_COLOURS)}](" + ", ".join(f"vec3({r!r}, {g!r}, {b!r})" for r, g, b in TONE_COLOURS) + ")"
