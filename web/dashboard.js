// Helmsman's web dashboard: polls the bridge's GET /state (the same process and port) and
// draws the plan view, the heading / speed / cross-track plots (the bridge keeps their last
// 120 s, so a page opened late shows them too) and the service table. Plain ES module, no
// network beyond the bridge. What it shows also goes into data attributes of #live, for
// tests and scripts.
const POLL_MS = 200;
const PLOT_SPAN_S = 120;
const STALE_S = 3;  // a heartbeat older than this marks the service stale

const root = document.getElementById("live");
let updates = 0;

function fitView(state, canvas) {
  const pts = [];
  const add = (p) => { if (p) pts.push(p); };
  if (state.own) add([state.own.x, state.own.y]);
  state.track.forEach(add);
  state.plan.points.forEach(add);
  state.obstacles.forEach((o) => (o.margin.length ? o.margin : o.outline).forEach(add));
  if (state.mission) add(state.mission.goal);
  if (!pts.length) pts.push([0, 0]);
  let [minN, maxN, minE, maxE] = [Infinity, -Infinity, Infinity, -Infinity];
  for (const [n, e] of pts) {
    minN = Math.min(minN, n); maxN = Math.max(maxN, n);
    minE = Math.min(minE, e); maxE = Math.max(maxE, e);
  }
  const pad = 2;  // [m]
  const spanN = Math.max(maxN - minN + 2 * pad, 5);
  const spanE = Math.max(maxE - minE + 2 * pad, 5);
  const scale = Math.min(canvas.width / spanE, canvas.height / spanN);
  const midN = (minN + maxN) / 2, midE = (minE + maxE) / 2;
  // North up, east right.
  return { scale, toScreen: ([n, e]) => [canvas.width / 2 + (e - midE) * scale,
                                         canvas.height / 2 - (n - midN) * scale] };
}

function path(ctx, view, points, close) {
  ctx.beginPath();
  points.forEach((p, i) => {
    const [x, y] = view.toScreen(p);
    if (i === 0) ctx.moveTo(x, y); else ctx.lineTo(x, y);
  });
  if (close) ctx.closePath();
}

function drawShip(ctx, view, own) {
  const L = 0.97, B = 0.30;  // the Tito Neri [m]
  const c = Math.cos(own.psi), s = Math.sin(own.psi);
  const body = [[L / 2, 0], [L / 4, B / 2], [-L / 2, B / 2], [-L / 2, -B / 2], [L / 4, -B / 2]];
  const hull = body.map(([fx, fy]) => [own.x + fx * c - fy * s, own.y + fx * s + fy * c]);
  ctx.fillStyle = "#1a73f2";
  path(ctx, view, hull, true);
  ctx.fill();
  const [x, y] = view.toScreen([own.x, own.y]);
  ctx.strokeStyle = "#1a73f2";
  ctx.lineWidth = 1.5;
  ctx.beginPath();
  ctx.arc(x, y, 9, 0, 2 * Math.PI);  // visible at any zoom
  ctx.stroke();
}

function drawGrid(ctx, view, canvas) {
  const step = view.scale > 40 ? 1 : view.scale > 8 ? 5 : 10;  // [m]
  ctx.strokeStyle = "#18202a";
  ctx.lineWidth = 1;
  const [x0] = view.toScreen([0, 0]);
  const [, y0] = view.toScreen([0, 0]);
  const px = step * view.scale;
  for (let x = x0 % px; x < canvas.width; x += px) {
    ctx.beginPath(); ctx.moveTo(x, 0); ctx.lineTo(x, canvas.height); ctx.stroke();
  }
  for (let y = y0 % px; y < canvas.height; y += px) {
    ctx.beginPath(); ctx.moveTo(0, y); ctx.lineTo(canvas.width, y); ctx.stroke();
  }
  ctx.fillStyle = "#5c6b7d";
  ctx.fillText(`grid ${step} m, north up`, 8, canvas.height - 8);
}

function drawPlan(state) {
  const canvas = document.getElementById("plan");
  const ctx = canvas.getContext("2d");
  ctx.clearRect(0, 0, canvas.width, canvas.height);
  const view = fitView(state, canvas);
  drawGrid(ctx, view, canvas);
  ctx.lineWidth = 1.5;
  for (const o of state.obstacles) {
    if (o.margin.length) {
      ctx.setLineDash([5, 4]);
      ctx.strokeStyle = "#e68c33";
      path(ctx, view, o.margin, true);
      ctx.stroke();
      ctx.setLineDash([]);
    }
    ctx.fillStyle = "rgba(230,64,51,0.35)";
    ctx.strokeStyle = "#e64033";
    path(ctx, view, o.outline, true);
    ctx.fill();
    ctx.stroke();
  }
  if (state.mission) {
    const [x, y] = view.toScreen(state.mission.goal);
    ctx.strokeStyle = "#1abf4d";
    ctx.beginPath();
    ctx.arc(x, y, Math.max(state.mission.goal_tolerance * view.scale, 6), 0, 2 * Math.PI);
    ctx.stroke();
  }
  ctx.strokeStyle = "#1abf4d";
  ctx.lineWidth = 2;
  path(ctx, view, state.plan.points, false);
  ctx.stroke();
  ctx.strokeStyle = "#6fa8ff";
  ctx.lineWidth = 1.5;
  path(ctx, view, state.track, false);
  ctx.stroke();
  if (state.reference) {
    const [x, y] = view.toScreen(state.reference);
    ctx.fillStyle = "#ffd91a";
    ctx.fillRect(x - 4, y - 4, 8, 8);
  }
  if (state.own) drawShip(ctx, view, state.own);
}

function drawPlot(id, series, color) {
  const canvas = document.getElementById(id);
  const ctx = canvas.getContext("2d");
  ctx.clearRect(0, 0, canvas.width, canvas.height);
  if (series.length < 2) return;
  const t0 = -PLOT_SPAN_S;  // t: seconds before the newest sample
  let lo = Math.min(...series.map((p) => p[1])), hi = Math.max(...series.map((p) => p[1]));
  if (hi - lo < 1e-3) { lo -= 0.5; hi += 0.5; }
  const m = (hi - lo) * 0.1;
  lo -= m; hi += m;
  const X = (t) => 40 + ((t - t0) / PLOT_SPAN_S) * (canvas.width - 48);
  const Y = (v) => canvas.height - 14 - ((v - lo) / (hi - lo)) * (canvas.height - 22);
  ctx.fillStyle = "#5c6b7d";
  ctx.fillText(hi.toFixed(2), 2, 12);
  ctx.fillText(lo.toFixed(2), 2, canvas.height - 16);
  ctx.fillText(`last ${PLOT_SPAN_S} s`, canvas.width - 70, canvas.height - 2);
  if (lo < 0 && hi > 0) {
    ctx.strokeStyle = "#283241";
    ctx.beginPath(); ctx.moveTo(40, Y(0)); ctx.lineTo(canvas.width, Y(0)); ctx.stroke();
  }
  ctx.strokeStyle = color;
  ctx.lineWidth = 1.5;
  ctx.beginPath();
  series.forEach(([t, v], i) => (i ? ctx.lineTo(X(t), Y(v)) : ctx.moveTo(X(t), Y(v))));
  ctx.stroke();
}

function cell(row, text, cls) {
  const td = row.insertCell();
  td.textContent = text;
  if (cls) td.className = cls;
}

function drawServices(services) {
  const body = document.getElementById("services");
  body.replaceChildren();
  for (const s of services) {
    const row = body.insertRow();
    row.dataset.service = s.name;
    cell(row, s.name);
    cell(row, s.state, s.state);
    cell(row, s.host);
    cell(row, String(s.pid));
    cell(row, s.uptime.toFixed(1));
    cell(row, String(s.warnings), s.warnings ? "finalized" : "");
    cell(row, String(s.errors), s.errors ? "error" : "");
    cell(row, s.age.toFixed(1), s.age > STALE_S ? "stale" : "");
  }
}

function showVerdict(verdict) {
  const el = document.getElementById("verdict");
  el.textContent = `mission: ${verdict || "-"}`;
  el.className = "badge " + (verdict === "succeeded" ? "ok" : verdict.startsWith("failed") ? "bad"
                             : verdict ? "run" : "");
}

// One plot's [t, value] pairs from the bridge's rows [t, heading, speed, cross-track].
function series(plots, column, scale = 1) {
  return plots.filter((p) => p[column] !== null).map((p) => [p[0], p[column] * scale]);
}

function showState(state) {
  if (state.own) {
    document.getElementById("readout").textContent =
      `N ${state.own.x.toFixed(2)} m  E ${state.own.y.toFixed(2)} m  ` +
      `heading ${((state.own.psi * 180) / Math.PI).toFixed(1)} deg  ` +
      `speed ${state.own.speed.toFixed(2)} m/s  plan ${state.plan.id} (${state.plan.mode || "-"})` +
      (state.control ? `  control ${state.control.controller} ${state.control.mode}` : "");
  }
  drawPlan(state);
  drawPlot("plot-heading", series(state.plots, 1, 180 / Math.PI), "#6fa8ff");
  drawPlot("plot-speed", series(state.plots, 2), "#1abf4d");
  drawPlot("plot-xte", series(state.plots, 3), "#e68c33");
  drawServices(state.services);
  showVerdict(state.verdict);
  updates += 1;
  root.dataset.updates = String(updates);
  if (state.own) {
    root.dataset.ownX = state.own.x.toFixed(3);
    root.dataset.ownY = state.own.y.toFixed(3);
  }
  root.dataset.services = state.services.map((s) => `${s.name}:${s.state}`).join(",");
  root.dataset.verdict = state.verdict;
}

async function poll() {
  const link = document.getElementById("link");
  try {
    const response = await fetch("state", { cache: "no-store" });
    if (!response.ok) throw new Error(`HTTP ${response.status}`);
    showState(await response.json());
    link.textContent = "live";
    link.className = "badge ok";
  } catch (e) {
    link.textContent = `no data: ${e.message}`;
    link.className = "badge bad";
  }
  setTimeout(poll, POLL_MS);
}

poll();
