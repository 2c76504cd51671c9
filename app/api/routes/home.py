"""The service's home page: the missions with their state (kept live by app/api/static/home.js
polling /api/missions), their review pages and recordings, the sites, the 3D view and the API
docs."""

import html

from fastapi import APIRouter, Request
from fastapi.responses import HTMLResponse

from app.api.routes.review import badge, fmt, page
from app.autonomy.graph import GraphError
from app.deps import GraphsDep, ServicesDep, SettingsDep, StoreDep
from app.mission_states import ACTIVE, MissionState
from app.site_graphs import SiteGraphs
from app.store import Mission
from sim.site import SiteError

router = APIRouter(tags=["home"], include_in_schema=False)
MISSIONS_SHOWN = 50


@router.get("/", response_class=HTMLResponse)
def home(request: Request, services: ServicesDep, settings: SettingsDep, graphs: GraphsDep,
         store: StoreDep) -> HTMLResponse:
    host = request.url.hostname or settings.host
    viewer = f"{request.url.scheme}://{host}:{services.viewer_port or settings.viewer_port}/"
    missions, total = store.list_missions(limit=MISSIONS_SHOWN)
    counts = {s: store.list_missions(state=s, limit=1)[1] for s in MissionState}
    running = counts[MissionState.RUNNING] + counts[MissionState.PAUSED]
    rows = "".join(mission_row(m) for m in missions) or EMPTY_ROW
    tiles = "".join(f'<div class="tile"><div class="tile-value" id="count-{key}">{value}</div>'
                    f'<div class="tile-label">{label}</div></div>' for key, value, label in (
                        ("total", total, "missions"), ("active", running, "running now"),
                        ("queued", counts[MissionState.QUEUED], "queued"),
                        ("succeeded", counts[MissionState.SUCCEEDED], "succeeded"),
                        ("failed", counts[MissionState.FAILED], "failed")))
    body = f"""
<main class="home">
  <div class="title-row">
    <h1>Missions</h1>
    <div class="actions">
      <a id="viewer" class="button" href="{html.escape(viewer)}">Open the 3D view</a>
      <a class="button ghost" href="/docs">API docs</a>
    </div>
  </div>
  <p class="sub">Site <b>{html.escape(settings.site)}</b> in the 3D view &middot; click goals
    there to start a mission, or <code>POST /api/missions</code>. <span id="live"
    class="live">live</span></p>
  <section class="tiles">{tiles}</section>
  <section class="panel wide">
    <table class="table missions" id="missions"><thead><tr><th>mission</th><th>site</th>
      <th>state</th><th>goals</th><th>progress</th><th class="num">distance (m)</th>
      <th class="num">avg speed (m/s)</th><th class="num">COT</th><th>created</th>
      <th></th></tr></thead>
      <tbody>{rows}</tbody></table>
  </section>
  <section class="panel wide"><h2>Sites</h2>
    <table class="table"><thead><tr><th>site</th><th>description</th><th class="num">nodes</th>
      <th class="num">edges</th><th>goals</th><th></th></tr></thead>
      <tbody>{site_rows(graphs)}</tbody></table>
  </section>
</main>"""
    return page("Missions", body, scripts=("/assets/home.js",),
                header_links=f'<a href="{html.escape(viewer)}">3D view</a>')


EMPTY_ROW = ("<tr class='empty'><td colspan='10'>No missions yet: click goals in the 3D view, "
             "or <code>citynav mission</code> / <code>POST /api/missions</code>.</td></tr>")


def mission_row(m: Mission) -> str:
    """One mission as home.js draws it too (keep the two alike)."""
    s = m.summary
    goals = ", ".join(html.escape(g.get("name") or f"node {g['node']}") for g in m.goals)
    return (f"<tr data-id='{m.id}'><td><a href='/missions/{m.id}/review'>#{m.id}</a></td>"
            f"<td>{html.escape(m.site)}</td><td>{badge(m.state)}</td>"
            f"<td class='goals' title='{goals}'>{goals}</td><td>{progress(m)}</td>"
            f"<td class='num'>{fmt(s.get('distance_m'), 1)}</td>"
            f"<td class='num'>{fmt(s.get('avg_speed_mps'), 2)}</td>"
            f"<td class='num'>{fmt(s.get('cot_mech'), 3)}</td>"
            f"<td>{m.created_at:%Y-%m-%d %H:%M}</td>"
            f"<td class='links'><a href='/missions/{m.id}/review'>review</a>"
            f"<a href='/api/missions/{m.id}/mcap'>mcap</a>"
            f"<a href='/api/missions/{m.id}/events'>events</a></td></tr>")


def progress(m: Mission) -> str:
    if m.state not in ACTIVE:
        reached = m.summary.get("goals_reached")
        return "" if reached is None else f"{reached}/{len(m.goals)} goals"
    p = m.summary.get("progress") or {}
    goal = min(p.get("goal_index", 0), len(m.goals))
    share = (goal + p.get("leg_fraction", 0.0)) / max(len(m.goals), 1)
    text = f"goal {goal + 1}/{len(m.goals)}"
    if "distance_remaining_m" in p:
        text += f" &middot; {p['distance_remaining_m']:.0f} m &middot; ETA {p['eta_s']:.0f} s"
    return (f"<div class='progress'><div class='progress-bar' style='width:{100 * share:.0f}%'>"
            f"</div></div><div class='progress-text'>{text}</div>")


def site_rows(graphs: SiteGraphs) -> str:
    rows = []
    for name in graphs.site_names():
        try:
            sg = graphs.get(name)
            description = sg.site.description
            nodes, edges = len(sg.graph.nodes), len(sg.graph.edges)
            goals = ", ".join(html.escape(g) for g in sorted(sg.graph.goals().values())[:6])
        except (SiteError, GraphError) as err:
            description, nodes, edges, goals = f"cannot be used: {err}", 0, 0, ""
        n = html.escape(name)
        rows.append(f"<tr><td><b>{n}</b></td><td>{html.escape(description)}</td>"
                    f"<td class='num'>{nodes}</td><td class='num'>{edges}</td>"
                    f"<td class='goals'>{goals}</td><td class='links'>"
                    f"<a href='/api/sites/{n}'>site</a><a href='/api/sites/{n}/graph'>graph</a>"
                    "</td></tr>")
    return "".join(rows)
