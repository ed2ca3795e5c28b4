import numpy as np

from tamkit.hatchset import HatchSet, LevelImage
from tamkit.measure import measure_set


def set_of(levels_per_tone):
    return HatchSet(
        tones=[[LevelImage(f"t{k}_{j}", img) for j, img in enumerate(lv)] for k, lv in enumerate(levels_per_tone)]
    )


def test_flags_each_kind():
    light = np.full((64, 64), 230, np.uint8)
    dark = np.full((64, 64), 120, np.uint8)
    lighter_than_light = np.full((64, 64), 240, np.uint8)
    rep = measure_set(
        set_of([[light, light[:32, :32]], [dark, np.zeros((32, 32), np.uint8)], [lighter_than_light]]), "t"
    )
    kinds = {(f["kind"], f["tone"], f["level"]) for f in rep["flags"]}
    assert ("tone_drift", 1, 1) in kinds  # a level gone black
    assert ("not_darker", 2, 0) in kinds and ("not_nested", 2, 0) in kinds
    assert rep["pairs"][0] == {"tones": [0, 1], "level": 0, "size": [64, 64], "darker": True, "nesting_violations": 0.0}
    assert all(set(f) == {"tone", "level", "size", "kind", "detail"} for f in rep["flags"])


def test_targets_give_errors_and_tone_error_flags():
    img = np.full((8, 8), 128, np.uint8)  # L* 53.59
    hs = set_of([[img]])
    hs.targets = [50.0]
    rep = measure_set(hs, "t")
    assert abs(rep["tones"][0]["levels"][0]["error_L"] - 3.59) < 0.01
    assert rep["flags"][0]["kind"] == "tone_error"
    assert rep["summary"]["max_error_L"] == rep["tones"][0]["levels"][0]["error_L"]
