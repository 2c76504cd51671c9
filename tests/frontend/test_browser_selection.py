"""Two browsers authoring at once, in headless chromium: each has its own selection (its panel
line, its markers, what its buttons act on), while the draft they edit is shared.

The dashboard, camera and pixel helpers are those of tests/frontend/test_browser.py.
"""

import pytest

from frontend.scene import NODE_LIFT
from tests.frontend.test_browser import VIEWPORT, dashboard, open_view, to_pixel

pytestmark = pytest.mark.browser
__all__ = ["dashboard"]  # a fixture used here (`browser` is conftest's)


def test_each_browser_has_its_own_selection(browser, dashboard):
    first, second = open_view(browser, dashboard), open_view(browser, dashboard)
    first.get_by_role("combobox").first.click()  # the mode is shared: both now author
    first.get_by_role("option", name="Author graph").click()
    for page in (first, second):
        page.get_by_role("button", name="Save").wait_for(timeout=10_000)

    first.mouse.click(*to_pixel((0.0, 0.0, NODE_LIFT)))    # node 1
    first.mouse.click(*to_pixel((10.0, 0.0, NODE_LIFT)))   # node 2
    second.mouse.click(*to_pixel((10.0, 0.0, NODE_LIFT)))  # node 2 only
    first.get_by_text("Selected nodes: 1, 2 (a one-way").wait_for(timeout=10_000)
    second.get_by_text("Selected nodes: 2 (click").wait_for(timeout=10_000)
    assert first.get_by_text("Selected nodes: 2 (click").count() == 0
    clients = sorted(dashboard.view.server.get_clients())
    assert [dashboard.view.selection(c) for c in clients] == [[1, 2], [2]]

    second.get_by_role("button", name="Connect both ways").click()  # needs two: refused there
    second.get_by_text("select two nodes").wait_for(timeout=10_000)
    assert first.get_by_text("select two nodes").count() == 0  # told to the one who acted
    first.get_by_role("button", name="Connect one-way (1st -> 2nd)").click()
    for page in (first, second):  # the shared draft changed for both
        page.get_by_text("(unsaved changes)").wait_for(timeout=10_000)
    assert [dashboard.view.selection(c) for c in clients] == [[1, 2], [2]]
    first.close()
    second.close()
    assert sum(1 for e in dashboard.view.draft.edges if (e.start, e.end) == (1, 2)) == 2
    assert VIEWPORT == (960, 600)  # the pixels above assume test_browser's camera
