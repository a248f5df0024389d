"""``humanbody impact``'s animation (issue 25, item 3), in headless Chromium: the occupant's
page loops and scrubs, the head drawn away from its start at the instant of the peak forward
head excursion (slowed ANIMATION_SLOWDOWN times) and back near it once the clip loops, with
no console error."""

from __future__ import annotations

import numpy as np
import pytest

from humanbody.reports.impact import ANIMATION_SLOWDOWN, write_impact
from humanbody.workflows.impact import impact
from tests.viewer.test_physics_view import _at, browser  # noqa: F401  (the fixture)

SKIN = (0.99, 0.80, 0.68)  # the head's colour in the page, as drawn lit (near)


def _head(img):
    """Centroid (column, row) of the head's skin-coloured pixels."""
    near = (np.abs(img[..., :3] - np.asarray(SKIN)).max(axis=-1) < 0.12)
    rows, cols = np.nonzero(near)
    assert len(rows) > 200, "the head is not drawn"
    return np.array([cols.mean(), rows.mean()]), len(rows)


@pytest.mark.slow  # headless Chromium
def test_the_animation_loops_and_moves_the_head_forward(browser, tmp_path):  # noqa: F811
    run = impact(1.75, 75.0, pulse="15g,0.1s", duration=0.2, step=2e-4)
    write_impact(tmp_path, run)
    r = run.result
    browser.navigate((tmp_path / "impact.html").as_uri())
    assert browser.evaluate("viewer.animator.actions[0].repetitions === Infinity")
    k = int(np.argmax(r.head_excursion[:, 0]))
    start, _ = _head(_at(browser, 0.0))
    peak, _ = _head(_at(browser, float(r.t[k] * ANIMATION_SLOWDOWN)))
    again, _ = _head(_at(browser, float((r.t[-1] + r.t[1]) * ANIMATION_SLOWDOWN) + 1e-3))
    moved = peak - start
    assert r.head_excursion[k, 0] > 0.1  # the simulation's peak: over 100 mm forward
    assert np.linalg.norm(moved) > 10.0  # pixels: the head drawn there, away from its start
    assert browser.console.errors() == []
    assert np.linalg.norm(again - start) < np.linalg.norm(moved)  # looped back near the start
