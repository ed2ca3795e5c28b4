"""Rendered pixels against the numpy reference (small offscreen windows through EGL/OSMesa)."""

import math

import numpy as np
import pytest
import pyvista as pv

from tamkit.errors import TamkitError
from tamkit.generate.builder import build_tam
from tamkit.generate.config import TamConfig
from tamkit.render.meshes import load_mesh, prepare
from tamkit.render.options import PreviewOptions
from tamkit.render.scene import HatchScene, frame_camera, make_plotter, render_image
from tamkit.shading.weights import hatch_weights
from tamkit.tam import Tam

W = 64  # window and texture size: at tile 2**k the plane's footprint selects exactly level k


@pytest.fixture(scope="module")
def tam():
    return build_tam(TamConfig(size=W, seed=3))


def light_for(hf: float) -> tuple[float, float, float]:
    """A light direction giving diff = hf / 7 on the +Z plane."""
    d = hf / 7
    return (math.sqrt(max(0.0, 1 - d * d)), 0.0, d)


class Plane:
    """The unit plane filling a W x W window exactly (parallel projection), for exact footprints."""

    def __init__(self, tam, **opts):
        self.plotter = make_plotter((W, W), off_screen=True)
        self.mesh = load_mesh("plane", resolution=1)
        self.scene = HatchScene(self.plotter, self.mesh, tam, PreviewOptions(**{"outline_width": 0.0, **opts}))
        frame_camera(self.plotter, self.mesh)
        cam = self.plotter.camera
        cam.parallel_projection = True
        cam.parallel_scale = 0.5

    def shade(self, **changes) -> np.ndarray:
        if changes:
            self.scene.set_options(**changes)
        return render_image(self.plotter)[..., 0].astype(np.float64) / 255


@pytest.fixture(scope="module")
def plane(tam):
    p = Plane(tam)
    yield p
    p.plotter.close()


def expected_tone(tam, hf, mode="continuous", level=0):
    means = np.array([tone.levels[level].image.mean() / 255 for tone in tam.tones])
    w = hatch_weights(hf / 7, mode)
    return float(w @ means + 1 - w.sum())


@pytest.mark.parametrize("weights_at", ["fragment", "vertex"])
@pytest.mark.parametrize("hf", [0.0, 0.5, 1.5, 2.5, 3.5, 4.5, 5.5, 5.2, 6.5])
def test_plane_tone_follows_the_weight_table(plane, tam, hf, weights_at):
    img = plane.shade(light_dir=light_for(hf), weights_at=weights_at, weights="continuous", tile_factor=1.0)
    assert abs(img.mean() - expected_tone(tam, hf)) < 0.02


def test_seed_and_continuous_differ_exactly_where_the_table_says(plane, tam):
    for hf in (0.5, 1.5, 2.5, 3.5, 4.5, 5.2, 5.8, 6.5):
        a = plane.shade(light_dir=light_for(hf), weights="seed", weights_at="fragment", tile_factor=1.0)
        b = plane.shade(weights="continuous")
        diff = a.mean() - b.mean()
        want = expected_tone(tam, hf, "seed") - expected_tone(tam, hf, "continuous")
        if 5 < hf <= 6:
            assert abs(diff - want) < 0.01 and abs(want) > 0.03
        else:
            assert np.abs(a - b).max() <= 1 / 255


def test_back_and_grazing_light_give_the_darkest_tone(plane, tam):
    darkest = tam.tones[5].levels[0].image.mean() / 255
    for light in [(0, 0, -1), (1, 0, 0), (0.3, -0.2, -1)]:
        img = plane.shade(light_dir=light, weights="continuous", tile_factor=1.0)
        assert abs(img.mean() - darkest) < 0.02


def test_each_footprint_samples_its_own_authored_level(tam):
    # replace every level by a flat grey of its own; tile 2**k gives a footprint of 2**k texels
    greys = Tam.from_images([[np.full_like(lv, 30 + 25 * j) for j, lv in enumerate(t.images)] for t in tam.tones])
    p = Plane(greys, light_dir=light_for(5.0))  # hf = 5: texture 0 alone
    try:
        for k in range(greys.level_count):
            got = p.shade(tile_factor=float(2**k), mips="authored")
            assert np.abs(got - (30 + 25 * k) / 255).max() <= 2 / 255, f"level {k}"
        # GPU-made mipmaps filter level 0 instead: the same flat grey everywhere
        got = p.shade(tile_factor=8.0, mips="auto")
        assert np.abs(got - 30 / 255).max() <= 2 / 255
    finally:
        p.plotter.close()


def test_a_hand_edited_level_shows_as_edited(tam):
    edited = Tam.from_images([[lv.copy() for lv in t.images] for t in tam.tones])
    edited.tones[0].levels[2].image[:] = 0  # level 2 (16 px) of tone 0 painted black
    p = Plane(edited, light_dir=light_for(5.0))
    try:
        assert p.shade(tile_factor=4.0).mean() < 2 / 255
        assert p.shade(tile_factor=1.0).mean() > 0.5
    finally:
        p.plotter.close()


def test_only_textures_with_weight_are_fetched():
    # Static: GLSL compilers may fold 0 * x, so no rendered picture can tell a skipped fetch from a
    # wasted one; the skip is in the source or nowhere (benchmarks/bench_preview.py times it).
    import re

    from tamkit.render.glsl import shader_blocks

    code = "".join(c for _, _, c in shader_blocks("hatch"))
    blend = code[code.index("float hatchBlend(") :]
    blend = blend[: blend.index("return acc;")]
    calls = re.findall(r"^\s*(.*hatchTone\(hatch([AB]).*)$", blend, flags=re.M)
    assert [k for _, k in calls] == ["A", "B"]
    for (line, _), w in zip(calls, ("w012", "w345"), strict=True):
        assert line.startswith(f"if ({w}.x + {w}.y + {w}.z > 0.0) acc += dot({w}, hatchTone("), line


def test_outline_only_when_asked(tam):
    mesh = load_mesh("sphere", resolution=24)
    red = (1.0, 0.0, 0.0)
    for width, want in ((0.05, True), (0.0, False)):
        pl = make_plotter((96, 96), off_screen=True)
        try:
            scene = HatchScene(pl, mesh, tam, PreviewOptions(outline_width=width, outline_color=red))
            frame_camera(pl, mesh, zoom=1.0)
            img = render_image(pl).astype(int)
            is_red = (img[..., 0] > 200) & (img[..., 1] < 60) & (img[..., 2] < 60)
            assert (scene.outline is not None) == want
            assert (is_red.sum() > 50) == want
            if want:  # a ring: none in the middle of the sphere
                assert not is_red[40:56, 40:56].any()
            assert len(pl.renderer.actors) == (2 if want else 1)
        finally:
            pl.close()


def test_broken_normals_render_without_speckles(tam):
    good = load_mesh("sphere", resolution=24)
    bad = good.copy()
    n = np.asarray(bad.point_data["Normals"]).copy()
    n[::7] = 0.0
    n[3::11] = np.nan
    bad.point_data["Normals"] = n
    imgs = []
    for mesh in (good, bad):
        pl = make_plotter((96, 96), off_screen=True)
        try:
            HatchScene(pl, mesh, tam, PreviewOptions(outline_width=0.0, light_dir=(0, 0, 1)))
            frame_camera(pl, mesh, zoom=1.0)
            imgs.append(render_image(pl)[..., 0].astype(int))
        finally:
            pl.close()
    # the face-on light makes the middle white; broken vertex normals must not punch dark holes
    assert (imgs[1][36:60, 36:60] > 200).mean() > 0.9
    assert (np.abs(imgs[1] - imgs[0]) > 64).mean() < 0.03


def test_prepare_repairs_normals_and_refuses_empty_meshes():
    pts = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [2, 2, 0]], float)
    faces = np.array([3, 0, 1, 2, 3, 0, 0, 3])  # second triangle has zero area
    mesh = pv.PolyData(pts, faces)
    mesh.point_data["Normals"] = np.array([[np.nan, 0, 0], [0, 0, 0], [0, 0, 1], [0, 0, 0]], float)
    out = prepare(mesh)
    n = np.asarray(out.point_data["Normals"])
    np.testing.assert_allclose(n[:3], [[0, 0, 1]] * 3, atol=1e-6)
    assert np.isfinite(n).all()
    with pytest.raises(TamkitError, match="empty"):
        prepare(pv.PolyData())


@pytest.mark.parametrize("tile", [0.01, 1e4])
def test_extreme_tile_factors_stay_clean(plane, tam, tile):
    img = plane.shade(light_dir=light_for(5.0), tile_factor=tile, mips="authored", weights="continuous")
    tone0 = tam.tones[0].images
    if tile > 1:  # the footprint spans whole tiles: the 1x1 level, flat
        assert np.abs(img - tone0[-1][0, 0] / 255).max() <= 3 / 255
    else:  # 1 % of one texture magnified: smooth, within the texture's range
        assert tone0[0].min() / 255 - 1 / 255 <= img.min() and img.max() <= tone0[0].max() / 255 + 1 / 255
        assert np.abs(np.diff(img, axis=1)).max() < 0.1


def test_mip_view_tints_levels(tam):
    p = Plane(tam, light_dir=(0, 0, 1))  # white: the tint alone shows
    try:
        p.scene.set_options(mip_view=True)
        rgb = []
        for k in range(3):
            p.scene.set_options(tile_factor=float(2**k))
            rgb.append(render_image(p.plotter).reshape(-1, 3).mean(axis=0))
        assert len({tuple(np.round(c / 16)) for c in rgb}) == 3  # three different colours
    finally:
        p.plotter.close()


@pytest.mark.parametrize("k", range(1, 7))
def test_rendered_tone_is_continuous_across_each_band_edge(plane, k):
    eps = 1e-5 * 7  # in hf: a step far below the 8-bit output's resolution
    shots = [
        plane.shade(light_dir=light_for(k + s), weights="continuous", tile_factor=1.0).mean() for s in (-eps, 0.0, eps)
    ]
    assert max(shots) - min(shots) <= 1 / 255


def test_window_keys_change_the_scene(tam, monkeypatch, tmp_path):
    from tamkit.render.interactive import bind_keys
    from tamkit.render.keys import KEYS

    monkeypatch.chdir(tmp_path)
    mesh = load_mesh("sphere", resolution=12)
    pl = make_plotter((64, 64), off_screen=True)
    try:
        scene = HatchScene(pl, mesh, tam, PreviewOptions())
        frame_camera(pl, mesh)
        render_image(pl)
        bind_keys(scene, 0.01)
        keys = pl.iren._key_press_event_callbacks

        def press(key):
            for cb in keys[key]:
                cb()

        press("k")
        assert scene.options.weights == "seed"
        press("n")
        assert scene.options.weights_at == "vertex"
        press("m")
        assert scene.options.mips == "auto"
        press("l")
        assert scene.options.mip_view
        gamma = render_image(pl)
        press("g")
        assert scene.options.pipeline == "linear"
        assert not np.array_equal(render_image(pl), gamma)  # the pipeline changed what is drawn
        press("o")
        assert scene.outline is None and scene.options.outline_width == 0
        press("o")
        assert scene.outline is not None
        before = scene.options.light_unit
        press("Right")
        press("bracketright")
        after = scene.options.light_unit
        assert before != after and abs(np.linalg.norm(after) - 1) < 1e-9
        press("i")
        assert (tmp_path / "tamkit-preview-0.png").exists()
        listed = {k for k, _ in KEYS}
        assert {"o", "k", "n", "m", "l", "g", "i"} <= listed
    finally:
        pl.close()


@pytest.mark.parametrize("hf", [0.5, 1.5, 2.25, 3.0, 4.6, 5.5, 6.5])
def test_tone_view_blends_the_tone_colours_by_the_weight_table(tam, hf):
    from tamkit.shading.tone_colours import TONE_COLOURS

    p = Plane(tam, light_dir=light_for(hf), tone_view=True)
    try:
        rgb = render_image(p.plotter).reshape(-1, 3).astype(np.float64) / 255
    finally:
        p.plotter.close()
    w = hatch_weights(hf / 7, "continuous")
    palette = np.array(TONE_COLOURS)
    want = (1 - w.sum()) * palette[0] + w @ palette[1:]
    assert np.abs(rgb - want).max() <= 1.5 / 255  # flat light: every pixel the same blend
