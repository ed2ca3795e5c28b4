"""tamkit: author tonal art maps (hatch textures) and preview hatched shading.

The numpy core — `tamkit.strokes`, `tamkit.builder`, `tamkit.tone`, `tamkit.analysis`,
`tamkit.measure`, `tamkit.folder`, `tamkit.report`, `tamkit.weights`, `tamkit.mipatlas`, and the
writers `tamkit.dds`, `tamkit.ktx2`, `tamkit.export` — needs no display and never imports VTK;
`tamkit.render` is the only part that does. `tamkit.pipeline` holds the commands' jobs.
"""

__version__ = "0.1.0"
