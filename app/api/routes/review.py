"""The review page of a mission (/missions/{id}/review) and the assets the service's pages load.

The page is HTML with empty plot containers; app/api/static/review.js fetches the mission's
statistics and site map from /missions/{id}/review/data and draws them with plotly.js, the copy
the `plotly` Python package ships, served here at /assets/plotly.min.js. Every script and style
comes from the service itself (a content security policy keeps the page on it), so the page
works without a network.
"""

import html
from pathlib import Path

import plotly
from fastapi import APIRouter, HTTPException
from fastapi.responses import FileResponse, HTMLResponse

from app.autonomy.graph import GraphError
from app.deps import GraphsDep, MissionId, StoreDep
from app.mission_records import statistics_of
from app.mission_states import ACTIVE, FINAL, MissionState
from app.site_map import building_footprints, graph_drawing
from app.store import Mission, Store
from sim.site import SiteError

router = APIRouter(tags=["review"], include_in_schema=False)

STATIC = Path(__file__).resolve().parents[1] / "static"
ASSETS = {
    "plotly.min.js": (Path(plotly.__file__).parent / "package_data" / "plotly.min.js",
                      "text/javascript"),
    "review.js": (STATIC / "review.js", "text/javascript"),
    "home.js": (STATIC / "home.js", "text/javascript"),
    "citynav.css": (STATIC / "citynav.css", "text/css"),
}
PAGE_POLICY = ("default-src 'self'; script-src 'self'; style-src 'self' 'unsafe-inline'; "
               "img-src 'self' data: blob:; font-src 'self' data:; connect-src 'self'; "
               "worker-src 'self' blob:")
COMPARE_LIMIT = 25

PLOTS = (  # container id, title, columns of the three it spans
    ("plot-path", "Path on the site map, coloured by speed", 2),
    ("plot-heat", "Visitation heat map (1 m cells)", 1),
    ("plot-speed-hist", "Speed while moving (> 0.2 m/s)", 1),
    ("plot-cot-hist", "Mechanical cost of transport while moving", 1),
    ("plot-tracking-hist", "Velocity tracking error (commanded > 0.5 m/s)", 1),
    ("plot-speed", "Speed over time", 3),
    ("plot-cot", "COT over time", 3),
    ("plot-loc", "Localization error against ground truth", 3),
    ("plot-gait", "Gait sequence: wheel contact", 3),
    ("plot-events", "Events", 3),
)


@router.get("/assets/{name}")
def asset(name: str) -> FileResponse:
    if name not in ASSETS:
        raise HTTPException(404, f"no asset {name!r}")
    path, media_type = ASSETS[name]
    return FileResponse(path, media_type=media_type,
                        headers={"Cache-Control": "public, max-age=3600"})


@router.get("/missions/{mission_id}/review", response_class=HTMLResponse)
def review_page(store: StoreDep, mission_id: MissionId) -> HTMLResponse:
    mission = store.get_mission(mission_id)
    if mission is None:
        return page(f"Mission {mission_id}", f"<main><h1>No mission {mission_id}</h1>"
                    "<p><a href='/'>All missions</a></p></main>", status=404)
    goals = " &rarr; ".join(html.escape(g.get("name") or f"node {g['node']}")
                            for g in mission.goals)
    started = f" &middot; started {mission.started_at:%Y-%m-%d %H:%M:%S} UTC" \
        if mission.started_at else ""
    plots = "".join(
        f'<section class="panel span{span}"><h2>{title}</h2>'
        f'<div id="{pid}" class="plot"></div></section>' for pid, title, span in PLOTS)
    running = mission.state in ACTIVE or mission.state == MissionState.QUEUED
    body = f"""
<main class="review" data-mission="{mission.id}" data-site="{html.escape(mission.site)}">
  <div class="title-row">
    <h1>Mission {mission.id} {badge(mission.state)}</h1>
    <div class="actions"><a class="button" href="/api/missions/{mission.id}/mcap">Download MCAP</a>
      <a class="button ghost" href="/api/missions/{mission.id}/statistics">Statistics JSON</a>
    </div>
  </div>
  <p class="sub">site <b>{html.escape(mission.site)}</b> &middot; {len(mission.goals)} goal(s):
    {goals}{started}</p>
  <p id="partial" class="note"{"" if running else " hidden"}>The mission has not ended: these are
    its statistics so far (redrawn every 5 s).</p>
  <p id="load-error" class="note error" hidden></p>
  <section id="cards" class="cards"></section>
  <div class="grid">{plots}</div>
  <section class="panel wide"><h2>Event log</h2>
    <table class="table" id="event-table"><thead><tr><th>t (s)</th><th>kind</th>
    <th>message</th></tr></thead><tbody></tbody></table></section>
  <section class="panel wide"><h2>Compare missions on {html.escape(mission.site)}</h2>
    {compare_table(store, mission)}</section>
</main>"""
    return page(f"Mission {mission.id} review", body,
                scripts=("/assets/plotly.min.js", "/assets/review.js"))


@router.get("/missions/{mission_id}/review/data")
def review_data(store: StoreDep, graphs: GraphsDep, mission_id: MissionId) -> dict:
    """What review.js draws: the mission, its statistics, the site's map."""
    mission = store.get_mission(mission_id)
    if mission is None:
        raise HTTPException(404, f"no mission {mission_id}")
    found = statistics_of(store, mission)
    site_map: dict = {"segments": [], "nodes": [], "buildings": []}
    try:
        sg = graphs.get(mission.site)
        site_map = {**graph_drawing(sg.graph),
                    "buildings": building_footprints(sg.site.world_path)}
    except (SiteError, GraphError, OSError):
        pass  # a site since removed or broken: the path is drawn on its own
    return {"mission": {"id": mission.id, "site": mission.site, "state": mission.state.value,
                        "partial": mission.state not in FINAL
                        and mission.state != MissionState.INTERRUPTED,
                        "route": mission.plan.get("points", []),
                        "goals": [{"x": g.get("x"), "y": g.get("y"),
                                   "name": g.get("name") or f"node {g['node']}"}
                                  for g in mission.goals]},
            "statistics": found.data, "stored": found.stored, "map": site_map}


def compare_table(store: Store, current: Mission) -> str:
    """The site's recent missions side by side (statistics kept, else the runner's summary)."""
    missions, _ = store.list_missions(site=current.site, limit=COMPARE_LIMIT)
    headlines = store.statistics_headlines([m.id for m in missions])
    rows = []
    for m in missions:
        figures = {**m.summary, **headlines.get(m.id, {})}
        mark = ' class="current"' if m.id == current.id else ""
        rows.append(
            f"<tr{mark}><td><a href='/missions/{m.id}/review'>#{m.id}</a></td>"
            f"<td>{badge(m.state)}</td><td class='num'>{fmt(figures.get('distance_m'), 1)}</td>"
            f"<td class='num'>{fmt(figures.get('duration_s'), 0)}</td>"
            f"<td class='num'>{fmt(figures.get('avg_speed_mps'), 2)}</td>"
            f"<td class='num'>{fmt(figures.get('cot_mech'), 3)}</td>"
            f"<td class='num'>{fmt(figures.get('tracking_error_mps'), 3)}</td>"
            f"<td class='num'>{fmt(figures.get('loc_ate_mean_m'), 3)}</td>"
            f"<td class='num'>{fmt(figures.get('replans'), 0)}</td>"
            f"<td>{m.created_at:%Y-%m-%d %H:%M}</td></tr>")
    return ("<table class='table compare'><thead><tr><th>mission</th><th>state</th>"
            "<th class='num'>distance (m)</th><th class='num'>duration (s)</th>"
            "<th class='num'>avg speed (m/s)</th><th class='num'>COT</th>"
            "<th class='num'>tracking error (m/s)</th><th class='num'>loc. error (m)</th>"
            "<th class='num'>re-plans</th><th>created</th></tr></thead>"
            f"<tbody>{''.join(rows)}</tbody></table>")


def badge(state: MissionState) -> str:
    return f'<span class="badge state-{state.value}">{state.value}</span>'


def fmt(value, digits: int) -> str:
    if value is None or isinstance(value, str | dict | list):
        return "&ndash;"
    return f"{value:.{digits}f}"


def page(title: str, body: str, scripts: tuple[str, ...] = (), status: int = 200,
         header_links: str = "") -> HTMLResponse:
    """A page of the service: its bar (missions, API docs), the body, local scripts only."""
    tags = "".join(f'<script src="{s}"></script>' for s in scripts)
    answer = HTMLResponse(f"""<!doctype html>
<html lang="en"><head><meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>{html.escape(title)} &middot; citynav</title>
<link rel="icon" href="data:,">
<link rel="stylesheet" href="/assets/citynav.css"></head>
<body><header class="bar"><a class="brand" href="/"><span class="logo"></span>citynav</a>
<nav><a href="/">Missions</a>{header_links}<a href="/docs">API docs</a><a href="/redoc">ReDoc</a>
</nav></header>{body}{tags}</body></html>""", status_code=status)
    answer.headers["Content-Security-Policy"] = PAGE_POLICY
    return answer
