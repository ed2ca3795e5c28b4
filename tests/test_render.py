"""Rendered pixels against the numpy reference (small offscreen windows through EGL/OSMesa)."""

import math

import numpy as np
import pytest

from tamkit.builder import build_tam
from tamkit.config import make_config
from tamkit.errors import UserError
from tamkit.mipatlas import atlas_shape, build_atlas, level_origin
from tamkit.render.options import PreviewOptions, make_options
from tamkit.weights import hatch_weights

pv = pytest.importorskip("pyvista")
from tamkit.render.meshes import load_mesh, prepare  # noqa: E402
from tamkit.render.scene import HatchScene, frame_camera, make_plotter, render_image  # noqa: E402

W = 64  # window and texture size: at tile 2**k the plane's footprint selects exactly level k


@pytest.fixture(scope="module")
def levels():
    return build_tam(make_config(size=W, seed=3)).images


def light_for(hf: float) -> tuple[float, float, float]:
    """A light direction giving diff = hf / 7 on the +Z plane."""
    d = hf / 7
    return (math.sqrt(max(0.0, 1 - d * d)), 0.0, d)


class Plane:
    """The unit plane filling a W x W window exactly (parallel projection), for exact footprints."""

    def __init__(self, levels, **opts):
        self.plotter = make_plotter((W, W), off_screen=True)
        self.mesh = load_mesh("plane", resolution=1)
        self.scene = HatchScene(self.plotter, self.mesh, levels, PreviewOptions(**{"outline_width": 0.0, **opts}))
        frame_camera(self.plotter, self.mesh)
        cam = self.plotter.camera
        cam.parallel_projection = True
        cam.parallel_scale = 0.5

    def shade(self, **changes) -> np.ndarray:
        if changes:
            self.scene.set_options(**changes)
        return render_image(self.plotter)[..., 0].astype(np.float64) / 255


@pytest.fixture(scope="module")
def plane(levels):
    p = Plane(levels)
    yield p
    p.plotter.close()


def expected_tone(levels, hf, mode="continuous", level=0):
    means = np.array([tone[level].mean() / 255 for tone in levels])
    w = hatch_weights(hf / 7, mode)
    return float(w @ means + 1 - w.sum())


@pytest.mark.parametrize("weights_at", ["fragment", "vertex"])
@pytest.mark.parametrize("hf", [0.0, 0.5, 1.5, 2.5, 3.5, 4.5, 5.5, 5.2, 6.5])
def test_plane_tone_follows_the_weight_table(plane, levels, hf, weights_at):
    img = plane.shade(light_dir=light_for(hf), weights_at=weights_at, weights="continuous", tile_factor=1.0)
    assert abs(img.mean() - expected_tone(levels, hf)) < 0.02


def test_seed_and_continuous_differ_exactly_where_the_table_says(plane, levels):
    for hf in (0.5, 1.5, 2.5, 3.5, 4.5, 5.2, 5.8, 6.5):
        a = plane.shade(light_dir=light_for(hf), weights="seed", weights_at="fragment", tile_factor=1.0)
        b = plane.shade(weights="continuous")
        diff = a.mean() - b.mean()
        want = expected_tone(levels, hf, "seed") - expected_tone(levels, hf, "continuous")
        if 5 < hf <= 6:
            assert abs(diff - want) < 0.01 and abs(want) > 0.03
        else:
            assert np.abs(a - b).max() <= 1 / 255


def test_back_and_grazing_light_give_the_darkest_tone(plane, levels):
    darkest = levels[5][0].mean() / 255
    for light in [(0, 0, -1), (1, 0, 0), (0.3, -0.2, -1)]:
        img = plane.shade(light_dir=light, weights="continuous", tile_factor=1.0)
        assert abs(img.mean() - darkest) < 0.02


def test_each_footprint_samples_its_own_authored_level(levels):
    # replace every level by a flat grey of its own; tile 2**k gives a footprint of 2**k texels
    greys = [[np.full_like(lv, 30 + 25 * j) for j, lv in enumerate(tone)] for tone in levels]
    p = Plane(greys, light_dir=light_for(5.0))  # hf = 5: texture 0 alone
    try:
        for k in range(len(greys[0])):
            got = p.shade(tile_factor=float(2**k), mips="authored")
            assert np.abs(got - (30 + 25 * k) / 255).max() <= 2 / 255, f"level {k}"
        # GPU-made mipmaps filter level 0 instead: the same flat grey everywhere
        got = p.shade(tile_factor=8.0, mips="auto")
        assert np.abs(got - 30 / 255).max() <= 2 / 255
    finally:
        p.plotter.close()


def test_a_hand_edited_level_shows_as_edited(levels):
    edited = [[lv.copy() for lv in tone] for tone in levels]
    edited[0][2][:] = 0  # level 2 (16 px) of tone 0 painted black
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


def test_outline_only_when_asked(levels):
    mesh = load_mesh("sphere", resolution=24)
    red = (1.0, 0.0, 0.0)
    for width, want in ((0.05, True), (0.0, False)):
        pl = make_plotter((96, 96), off_screen=True)
        try:
            scene = HatchScene(pl, mesh, levels, PreviewOptions(outline_width=width, outline_color=red))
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


def test_broken_normals_render_without_speckles(levels):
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
            HatchScene(pl, mesh, levels, PreviewOptions(outline_width=0.0, light_dir=(0, 0, 1)))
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
    with pytest.raises(UserError, match="empty"):
        prepare(pv.PolyData())


@pytest.mark.parametrize("tile", [0.01, 1e4])
def test_extreme_tile_factors_stay_clean(plane, levels, tile):
    img = plane.shade(light_dir=light_for(5.0), tile_factor=tile, mips="authored", weights="continuous")
    tone0 = levels[0]
    if tile > 1:  # the footprint spans whole tiles: the 1x1 level, flat
        assert np.abs(img - tone0[-1][0, 0] / 255).max() <= 3 / 255
    else:  # 1 % of one texture magnified: smooth, within the texture's range
        assert tone0[0].min() / 255 - 1 / 255 <= img.min() and img.max() <= tone0[0].max() / 255 + 1 / 255
        assert np.abs(np.diff(img, axis=1)).max() < 0.1


def test_mip_view_tints_levels(levels):
    p = Plane(levels, light_dir=(0, 0, 1))  # white: the tint alone shows
    try:
        p.scene.set_options(mip_view=True)
        rgb = []
        for k in range(3):
            p.scene.set_options(tile_factor=float(2**k))
            rgb.append(render_image(p.plotter).reshape(-1, 3).mean(axis=0))
        assert len({tuple(np.round(c / 16)) for c in rgb}) == 3  # three different colours
    finally:
        p.plotter.close()


def test_atlas_layout_matches_the_formula():
    chain = [np.full((16 >> j, 16 >> j), j, np.uint8) for j in range(5)]
    atlas = build_atlas(chain, pad=2)
    assert atlas.shape == atlas_shape(16, 5, 2)
    for j, img in enumerate(chain):
        x, y = level_origin(16, j, 2)
        n = img.shape[0]
        assert (atlas[y - 2 : y + n + 2, x - 2 : x + n + 2] == j).all()
    ramp = np.arange(16, dtype=np.uint8).reshape(4, 4)
    a = build_atlas([ramp, ramp[:2, :2], ramp[:1, :1]], pad=2)
    x, y = level_origin(4, 0, 2)
    assert (a[y - 1, x : x + 4] == ramp[-1]).all() and (a[y : y + 4, x - 1] == ramp[:, -1]).all()  # wrapped


def test_bad_preview_options():
    with pytest.raises(UserError, match="must not be zero"):
        make_options(light_dir="0,0,0")
    with pytest.raises(UserError, match="3 comma-separated"):
        make_options(light_dir="1,2")
    with pytest.raises(UserError, match="--tile-factor"):
        make_options(tile_factor=0.0)
    with pytest.raises(UserError, match="--color"):
        make_options(color="2,3,400")
    assert make_options(color="#ff8000").color == (1.0, 128 / 255, 0.0)


@pytest.mark.parametrize("k", range(1, 7))
def test_rendered_tone_is_continuous_across_each_band_edge(plane, k):
    eps = 1e-5 * 7  # in hf: a step far below the 8-bit output's resolution
    shots = [
        plane.shade(light_dir=light_for(k + s), weights="continuous", tile_factor=1.0).mean() for s in (-eps, 0.0, eps)
    ]
    assert max(shots) - min(shots) <= 1 / 255


def test_window_keys_change_the_scene(levels, monkeypatch, tmp_path):
    from tamkit.render.interactive import bind_keys
    from tamkit.render.keys import KEYS

    monkeypatch.chdir(tmp_path)
    mesh = load_mesh("sphere", resolution=12)
    pl = make_plotter((64, 64), off_screen=True)
    try:
        scene = HatchScene(pl, mesh, levels, PreviewOptions())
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
        assert {"o", "k", "n", "m", "l", "i"} <= listed
    finally:
        pl.close()
