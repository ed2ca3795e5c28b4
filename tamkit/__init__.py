"""tamkit: author tonal art maps (hatch textures) and preview hatched shading.

The numpy core — `tamkit.strokes`, `tamkit.builder`, `tamkit.tone`, `tamkit.analysis`,
`tamkit.folder`, `tamkit.report` — needs no display and never imports VTK.
"""

__version__ = "0.1.0"
