"""Rendering: the hatching preview through pyvista/VTK. The only part of tamkit that imports VTK.

Import `tamkit.render.scene` (or use ``tamkit preview``); importing this package alone loads
nothing heavy.
"""
