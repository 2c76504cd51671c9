// citynav home page: keeps the missions table and the counts live by polling the REST API.
"use strict";
(function () {
  const POLL_MS = 2000;
  const ACTIVE = new Set(["running", "paused"]);
  const body = document.querySelector("#missions tbody");
  const live = document.getElementById("live");

  const esc = (s) => String(s).replace(/[&<>"']/g, (c) => (
    { "&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;", "'": "&#39;" }[c]));
  const fmt = (v, d) => (typeof v === "number" && isFinite(v) ? v.toFixed(d) : "&ndash;");
  const badge = (state) => `<span class="badge state-${esc(state)}">${esc(state)}</span>`;
  const goalName = (g) => g.name || `node ${g.node}`;
  const created = (iso) => {
    const d = new Date(iso);
    const p = (n) => String(n).padStart(2, "0");
    return `${d.getUTCFullYear()}-${p(d.getUTCMonth() + 1)}-${p(d.getUTCDate())} ` +
      `${p(d.getUTCHours())}:${p(d.getUTCMinutes())}`;
  };

  function progress(m) {
    const s = m.summary || {};
    if (!ACTIVE.has(m.state)) {
      return s.goals_reached === undefined ? "" : `${s.goals_reached}/${m.goals.length} goals`;
    }
    const p = s.progress || {};
    const n = Math.max(m.goals.length, 1);
    const goal = Math.min(p.goal_index || 0, m.goals.length);
    const share = (goal + (p.leg_fraction || 0)) / n;
    let text = `goal ${goal + 1}/${m.goals.length}`;
    if (p.distance_remaining_m !== undefined) {
      text += ` &middot; ${p.distance_remaining_m.toFixed(0)} m &middot; ETA ${p.eta_s.toFixed(0)} s`;
    }
    return `<div class="progress"><div class="progress-bar" style="width:${(100 * share).toFixed(0)}%">` +
      `</div></div><div class="progress-text">${text}</div>`;
  }

  function row(m) {
    const s = m.summary || {};
    const goals = esc(m.goals.map(goalName).join(", "));
    return `<tr data-id="${m.id}"><td><a href="/missions/${m.id}/review">#${m.id}</a></td>` +
      `<td>${esc(m.site)}</td><td>${badge(m.state)}</td>` +
      `<td class="goals" title="${goals}">${goals}</td><td>${progress(m)}</td>` +
      `<td class="num">${fmt(s.distance_m, 1)}</td><td class="num">${fmt(s.avg_speed_mps, 2)}</td>` +
      `<td class="num">${fmt(s.cot_mech, 3)}</td><td>${created(m.created_at)}</td>` +
      `<td class="links"><a href="/missions/${m.id}/review">review</a>` +
      `<a href="/api/missions/${m.id}/mcap">mcap</a>` +
      `<a href="/api/missions/${m.id}/events">events</a></td></tr>`;
  }

  async function count(state) {
    const r = await fetch(`/api/missions?state=${state}&limit=1`);
    return r.ok ? (await r.json()).count : 0;
  }

  function setCount(key, value) {
    const el = document.getElementById(`count-${key}`);
    if (el) el.textContent = value;
  }

  async function poll() {
    try {
      const r = await fetch("/api/missions?limit=50");
      if (!r.ok) throw new Error(r.statusText);
      const page = await r.json();
      if (page.data.length) {
        body.innerHTML = page.data.map(row).join("");
      }
      setCount("total", page.count);
      const [running, paused, queued, succeeded, failed] = await Promise.all(
        ["running", "paused", "queued", "succeeded", "failed"].map(count));
      setCount("active", running + paused);
      setCount("queued", queued);
      setCount("succeeded", succeeded);
      setCount("failed", failed);
      live.classList.remove("stale");
      live.textContent = "live";
    } catch (err) {
      live.classList.add("stale");
      live.textContent = "service unreachable";
    }
  }

  setInterval(poll, POLL_MS);
})();
