"""The API docs in a headless chromium with the network cut off: /docs (Swagger UI) and /redoc
draw the service's operations from assets the service serves itself, and no request leaves
the machine (every request to another host is recorded and refused)."""

from urllib.parse import urlsplit

import pytest

from app.main import create_app
from tests.navsite import service_settings, serving

pytestmark = pytest.mark.browser
playwright_api = pytest.importorskip("playwright.sync_api")

LOCAL_HOSTS = {"127.0.0.1", "localhost"}


@pytest.fixture(scope="module")
def api_url(tmp_path_factory):
    app = create_app(service_settings(tmp_path_factory.mktemp("docs")))
    with serving(app) as url:
        yield url


class OfflinePage:
    """A page whose requests to other hosts are refused and recorded; local answers too."""

    def __init__(self, browser):
        self.page = browser.new_page()
        self.outside: list[str] = []
        self.local: dict[str, int] = {}
        self.page.route("**/*", self._route)
        self.page.on("response", lambda r: self.local.__setitem__(urlsplit(r.url).path,
                                                                  r.status))

    def _route(self, route):
        url = route.request.url
        if urlsplit(url).hostname in LOCAL_HOSTS or url.startswith("data:"):
            route.continue_()
        else:
            self.outside.append(url)
            route.abort()


def test_swagger_ui_shows_the_operations_offline(browser, api_url):
    offline = OfflinePage(browser)
    page = offline.page
    page.goto(f"{api_url}/docs")
    page.get_by_text("/api/sites/{site}/graph/nodes/{node_id}").first.wait_for(timeout=60_000)
    for path in ("/api/missions/{mission_id}/cancel", "/api/sites/{site}/routes"):
        assert page.get_by_text(path, exact=True).count() >= 1
    assert page.locator(".opblock").count() >= 25  # one block per operation (28 now)
    page.close()
    assert offline.outside == []
    assert offline.local["/static-offline-docs/swagger-ui-bundle.js"] == 200
    assert offline.local["/static-offline-docs/swagger-ui.css"] == 200
    assert offline.local["/openapi.json"] == 200


def test_redoc_shows_the_operations_offline(browser, api_url):
    offline = OfflinePage(browser)
    page = offline.page
    page.goto(f"{api_url}/redoc")
    headings = page.locator("h2")  # one per operation, beside the menu
    headings.filter(has_text="Plan Route").first.wait_for(timeout=60_000)
    for summary in ("Replace Graph", "Create Mission", "List Nodes"):
        assert headings.filter(has_text=summary).count() == 1
    assert page.get_by_text("/api/sites/{site}/graph/versions/{version}/restore").count() >= 1
    page.close()
    assert offline.outside == []
    assert offline.local["/static-offline-docs/redoc.standalone.js"] == 200
    assert offline.local["/openapi.json"] == 200
