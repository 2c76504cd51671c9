// citynav mission review: draws a mission's statistics with plotly.js (served by the service).
"use strict";
(function () {
  const root = document.querySelector("main.review");
  const missionId = root.dataset.mission;
  const REFRESH_MS = 5000;
  const CONFIG = { displaylogo: false, responsive: true };
  const BASE = {
    margin: { l: 52, r: 16, t: 10, b: 40 }, paper_bgcolor: "rgba(0,0,0,0)",
    plot_bgcolor: "#ffffff", font: { family: "system-ui, sans-serif", size: 12, color: "#17202b" },
    xaxis: { gridcolor: "#eef1f5", zeroline: false }, yaxis: { gridcolor: "#eef1f5", zeroline: false },
  };
  const BLUE = "#1f6feb", GREEN = "#1a7f37", ORANGE = "#d29922", GREY = "#8c959f", RED = "#cf222e";

  const esc = (s) => String(s).replace(/[&<>"']/g, (c) => (
    { "&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;", "'": "&#39;" }[c]));
  const num = (v, d) => (typeof v === "number" && isFinite(v) ? v.toFixed(d) : "\u2013");
  const layout = (extra) => {
    const out = Object.assign({}, BASE, extra);
    out.xaxis = Object.assign({}, BASE.xaxis, extra.xaxis || {});
    out.yaxis = Object.assign({}, BASE.yaxis, extra.yaxis || {});
    return out;
  };
  const draw = (id, traces, extra) => Plotly.react(id, traces, layout(extra || {}), CONFIG);
  const centers = (edges) => edges.slice(0, -1).map((e, i) => (e + edges[i + 1]) / 2);

  function cards(s) {
    const items = [
      ["Distance", num(s.distance_m, 1), "m"],
      ["Duration", num(s.duration_s, 0), "s"],
      ["Avg speed", num(s.avg_speed_mps, 2), "m/s"],
      ["COT (mech)", num(s.cot_mech, 3), ""],
      ["Tracking error", num(s.tracking_error_mps, 3), "m/s"],
      ["Loc. error mean / max", `${num(s.loc_ate_mean_m, 2)} / ${num(s.loc_ate_max_m, 2)}`, "m"],
      ["Sum \u03c4\u00b2 (legs)", num(s.leg_tau_sq.mean_nm2, 0), "Nm\u00b2"],
      ["Stepping", num(100 * (s.gait.stepping_fraction ?? NaN), 1), "% of time"],
      ["Re-plans", String(s.replans), ""],
      ["Min. clearance to people", num(s.min_person_clearance_m, 2), "m"],
    ];
    document.getElementById("cards").innerHTML = items.map(([label, value, unit]) =>
      `<div class="card"><div class="card-value">${value}<span class="card-unit">${unit}</span>` +
      `</div><div class="card-label">${label}</div></div>`).join("");
  }

  function mapTraces(map) {
    const xs = [], ys = [];
    for (const [x0, y0, x1, y1] of map.segments) { xs.push(x0, x1, null); ys.push(y0, y1, null); }
    const goals = map.nodes.filter((n) => n.goal);
    return [
      { x: xs, y: ys, mode: "lines", name: "graph", line: { color: "#c4ccd6", width: 2 },
        hoverinfo: "skip" },
      { x: goals.map((n) => n.x), y: goals.map((n) => n.y), mode: "markers+text", name: "goals",
        text: goals.map((n) => n.goal), textposition: "top center", textfont: { size: 10, color: GREY },
        marker: { size: 7, color: "#ffffff", line: { color: GREY, width: 1.5 } } },
    ];
  }

  function buildingShapes(map) {
    return map.buildings.map(([x0, y0, x1, y1]) => ({
      type: "rect", x0, y0, x1, y1, layer: "below", line: { width: 0 }, fillcolor: "#e4e8ee" }));
  }

  const equal = { yaxis: { scaleanchor: "x", scaleratio: 1 } };

  function path(data) {
    const s = data.statistics.series, map = data.map, mission = data.mission;
    const route = mission.route || [];
    const traces = [
      ...mapTraces(map),
      { x: route.map((p) => p[0]), y: route.map((p) => p[1]), mode: "lines", name: "planned route",
        line: { color: BLUE, width: 1.5, dash: "dot" }, hoverinfo: "skip" },
      { x: s.x, y: s.y, mode: "lines", name: "path", line: { color: "#5f6b7a", width: 1 },
        hoverinfo: "skip", showlegend: false },
      { x: s.x, y: s.y, mode: "markers", name: "speed",
        marker: { size: 5, color: s.speed_mps, colorscale: "Viridis", cmin: 0,
                  colorbar: { title: { text: "m/s" }, thickness: 12 } },
        text: s.t.map((t, i) => `t ${num(t, 1)} s, ${num(s.speed_mps[i], 2)} m/s`),
        hoverinfo: "text" },
    ];
    if (s.x.length) {
      traces.push({ x: [s.x[0]], y: [s.y[0]], mode: "markers", name: "start",
                    marker: { size: 11, symbol: "circle-open", color: GREEN, line: { width: 2.5 } } });
    }
    draw("plot-path", traces, Object.assign({ shapes: buildingShapes(map), hovermode: "closest",
      legend: { orientation: "h", y: 1.02, x: 0 }, xaxis: { title: { text: "x (m)" } } }, {
      yaxis: { scaleanchor: "x", scaleratio: 1, title: { text: "y (m)" } } }));
  }

  function heat(data) {
    const h = data.statistics.heat_map;
    const z = h.counts.map((row) => row.map((c) => (c > 0 ? c / 10 : null)));  // 10 Hz: seconds
    const traces = [...mapTraces(data.map).slice(0, 1)];
    if (z.length) {
      traces.push({ type: "heatmap", z, x0: h.x0 + h.cell_m / 2, dx: h.cell_m,
                    y0: h.y0 + h.cell_m / 2, dy: h.cell_m, colorscale: "YlOrRd", reversescale: true,
                    colorbar: { title: { text: "s" }, thickness: 12 },
                    hovertemplate: "x %{x:.0f} m, y %{y:.0f} m: %{z:.1f} s<extra></extra>" });
    }
    draw("plot-heat", traces, Object.assign({ showlegend: false, shapes: buildingShapes(data.map) },
                                            equal));
  }

  function histogram(id, hist, color, xlabel) {
    const width = hist.edges.length > 1 ? hist.edges[1] - hist.edges[0] : 1;
    draw(id, [{ type: "bar", x: centers(hist.edges), y: hist.counts, width: width * 0.92,
                marker: { color }, hovertemplate: "%{x}: %{y} samples<extra></extra>" }],
         { xaxis: { title: { text: xlabel } }, yaxis: { title: { text: "samples" } }, bargap: 0 });
  }

  function overTime(id, traces, ylabel) {
    draw(id, traces, { xaxis: { title: { text: "t (s)" } }, yaxis: { title: { text: ylabel } },
                       legend: { orientation: "h", y: 1.08, x: 0 }, hovermode: "x unified" });
  }

  function gait(s) {
    const g = s.gait;
    draw("plot-gait", [{ type: "heatmap", x: g.t, y: g.legs, z: g.legs.map((leg) => g.contact[leg]),
                         zmin: 0, zmax: 1, colorscale: [[0, "#ffffff"], [1, "#17202b"]],
                         colorbar: { title: { text: "contact" }, thickness: 12 },
                         hovertemplate: "%{y} t %{x:.1f} s: %{z:.2f}<extra></extra>" }],
         { xaxis: { title: { text: "t (s)" } }, yaxis: { autorange: "reversed" } });
  }

  const EVENT_COLOURS = { replan: ORANGE, localization_lost: RED, localization_degenerate: ORANGE,
                          goal_reached: GREEN, end: BLUE, start: BLUE };

  function events(s) {
    const timed = s.events.filter((e) => e.t !== null);
    draw("plot-events", [{ x: timed.map((e) => e.t), y: timed.map((e) => e.kind), mode: "markers",
                           marker: { size: 11, symbol: "diamond",
                                     color: timed.map((e) => EVENT_COLOURS[e.kind] || GREY) },
                           text: timed.map((e) => e.message), hovertemplate:
                             "t %{x:.1f} s: %{text}<extra>%{y}</extra>" }],
         { xaxis: { title: { text: "t (s)" } }, margin: { l: 150, r: 16, t: 10, b: 40 } });
    document.querySelector("#event-table tbody").innerHTML = s.events.map((e) =>
      `<tr><td class="num">${num(e.t, 1)}</td><td>${esc(e.kind)}</td><td>${esc(e.message)}</td></tr>`
    ).join("");
  }

  function render(data) {
    const s = data.statistics, series = s.series, loc = s.localization;
    cards(s);
    path(data);
    heat(data);
    histogram("plot-speed-hist", s.speed_histogram, BLUE, "speed (m/s)");
    histogram("plot-cot-hist", s.cot_histogram, GREEN, "COT_mech");
    histogram("plot-tracking-hist", s.tracking.histogram, ORANGE, "|v - v_cmd| (m/s)");
    overTime("plot-speed", [
      { x: series.t, y: series.speed_mps, mode: "lines", name: "speed", line: { color: BLUE } },
      { x: series.t, y: series.cmd_speed_mps, mode: "lines", name: "command",
        line: { color: GREY, dash: "dot" } }], "m/s");
    overTime("plot-cot", [{ x: series.t, y: series.cot_mech, mode: "lines", name: "COT_mech",
                            line: { color: GREEN }, connectgaps: false }], "COT_mech");
    overTime("plot-loc", [{ x: loc.t, y: loc.error_m, mode: "lines", name: "position error",
                            line: { color: RED } }], "m");
    gait(s);
    events(s);
  }

  async function load() {
    const note = document.getElementById("load-error");
    try {
      const r = await fetch(`/missions/${missionId}/review/data`);
      if (!r.ok) throw new Error(`${r.status} ${r.statusText}`);
      const data = await r.json();
      render(data);
      note.hidden = true;
      document.getElementById("partial").hidden = !data.mission.partial;
      if (data.mission.partial) setTimeout(load, REFRESH_MS);
    } catch (err) {
      note.textContent = `Could not load the statistics: ${err.message}`;
      note.hidden = false;
      setTimeout(load, REFRESH_MS);
    }
  }

  load();
})();
