"""The service's home page: links to the 3D view, the API docs and the sites."""

import html

from fastapi import APIRouter, Request
from fastapi.responses import HTMLResponse

from app.deps import GraphsDep, ServicesDep, SettingsDep, StoreDep

router = APIRouter(tags=["home"], include_in_schema=False)

PAGE = """<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>citynav</title>
<style>body{{font-family:system-ui,sans-serif;max-width:50em;margin:2em auto;padding:0 1em}}
td,th{{padding:.2em .8em;text-align:left}}</style></head>
<body><h1>citynav dashboard</h1>
<p><a id="viewer" href="{viewer}">Open the 3D view</a> (site <b>{site}</b>) &middot;
<a href="/docs">API docs</a> &middot; <a href="/api/sites">/api/sites</a> &middot;
<a href="/api/missions">/api/missions</a></p>
<h2>Sites</h2><ul>{sites}</ul>
<h2>Recent missions</h2>
<table><tr><th>id</th><th>site</th><th>state</th><th>goals</th><th>length</th>
<th>created</th></tr>{missions}</table>
</body></html>"""


@router.get("/", response_class=HTMLResponse)
def home(request: Request, services: ServicesDep, settings: SettingsDep, graphs: GraphsDep,
         store: StoreDep) -> HTMLResponse:
    host = request.url.hostname or settings.host
    viewer = f"{request.url.scheme}://{host}:{services.viewer_port or settings.viewer_port}/"
    sites = "".join(f"<li><a href='/api/sites/{html.escape(n)}'>{html.escape(n)}</a></li>"
                    for n in graphs.site_names())
    recent, _ = store.list_missions(limit=10)
    rows = "".join(
        f"<tr><td><a href='/api/missions/{m.id}'>{m.id}</a></td><td>{html.escape(m.site)}</td>"
        f"<td>{m.state.value}</td><td>{len(m.goals)}</td>"
        f"<td>{m.plan.get('length_m', 0):.0f} m</td>"
        f"<td>{m.created_at:%Y-%m-%d %H:%M}</td></tr>" for m in recent)
    return HTMLResponse(PAGE.format(viewer=html.escape(viewer), site=html.escape(settings.site),
                                    sites=sites, missions=rows))
