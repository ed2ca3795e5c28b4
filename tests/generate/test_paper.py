import numpy as np

from tamkit.generate.builder import build_tam
from tamkit.generate.config import TamConfig
from tamkit.generate.paper import deposit_maps, paper_height
from tamkit.generate.styles import StrokeStyle


def test_the_paper_is_uniform_tileable_and_deterministic():
    h = paper_height(256, seed=4, scale=2.0)
    assert h.min() > 0 and h.max() < 1 and abs(h.mean() - 0.5) < 0.03
    hist = np.histogram(h, bins=10, range=(0, 1))[0] / h.size
    assert hist.min() > 0.06  # about uniform
    interior = np.abs(np.diff(h, axis=1)).mean()
    seam = np.abs(h[:, 0] - h[:, -1]).mean()  # across the wrap: no step
    assert seam < 1.3 * interior
    assert np.array_equal(h, paper_height(256, seed=4, scale=2.0))
    assert not np.array_equal(h, paper_height(256, seed=5, scale=2.0))


def test_smaller_levels_average_the_same_sheet():
    maps = deposit_maps(64, seed=1, grain=0.7, scale=1.0, levels=4)
    for big, small in zip(maps, maps[1:], strict=False):
        n = int(np.sqrt(small.size))
        np.testing.assert_allclose(big.reshape(n, 2, n, 2).mean(axis=(1, 3)).ravel(), small)
    assert deposit_maps(64, seed=1, grain=0.0, scale=1.0, levels=4) == []


def test_grain_shows_the_same_paper_under_every_tone_and_keeps_tone_and_nesting(on_tone_and_nested):
    cfg = TamConfig(size=64, seed=2, style=StrokeStyle(grain=0.8, grain_scale=1.0, width=3.0))
    tam = build_tam(cfg)
    paper = paper_height(64, seed=2, scale=1.0)
    on_tone_and_nested(tam, cfg.ladder)
    # the ink sits where the paper is high: darkness correlates with the height in every tone
    for tone in tam.tones[2:]:
        ink = 255.0 - tone.levels[0].image
        assert np.corrcoef(ink.ravel(), paper.ravel())[0, 1] > 0.2
