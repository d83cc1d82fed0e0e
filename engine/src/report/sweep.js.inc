R"JS(
// ---- sweep.html: the summary table, a heatmap of a metric over two axes, plugins side by side.
const AXES = DATA.axes, ROWS = DATA.rows;
const SYNTHETIC = { ok: "ok (completed or terminated)", completed: "completed" };
function metricValue(row, metric) {
  if (metric === "ok") return row.status === "completed" || row.status === "terminated" ? 1 : 0;
  if (metric === "completed") return row.status === "completed" ? 1 : 0;
  const v = row.values[metric];
  return typeof v === "number" && isFinite(v) ? v : null;
}
function metricName(m) { return SYNTHETIC[m] || m; }
function aggregate(values, how) {
  const v = values.filter(finite);
  if (!v.length) return null;
  if (how === "min") return Math.min(...v);
  if (how === "max") return Math.max(...v);
  if (how === "median") { const s2 = v.slice().sort((a, b) => a - b); const n = s2.length; return n % 2 ? s2[(n - 1) / 2] : 0.5 * (s2[n / 2 - 1] + s2[n / 2]); }
  return v.reduce((a, b) => a + b, 0) / v.length;
}
function quantile(sorted, q) {
  if (!sorted.length) return NaN;
  const p = q * (sorted.length - 1), i = Math.floor(p), f = p - i;
  return i + 1 < sorted.length ? sorted[i] + f * (sorted[i + 1] - sorted[i]) : sorted[i];
}
// Axis values without the dotted prefix they all share ("haptex.controller.hold_impedance" and
// "haptex.controller.explore_impedance" become "hold_impedance" and "explore_impedance").
function shortValues(values) {
  if (!values.length || !values.every((v) => /^[A-Za-z_][\w.]*$/.test(v))) return values.slice();
  if (values.length === 1) return [values[0].split(".").pop()];
  const parts = values.map((v) => v.split("."));
  let n = 0;
  while (parts.every((p) => p.length > n + 1 && p[n] === parts[0][n])) n++;
  return parts.map((p) => p.slice(n).join("."));
}
function wrapLabel(text, max) {
  const parts = String(text).split(" | ");
  const out = [];
  for (const p of parts) out.push(p.length > max ? p.slice(0, max - 1) + "…" : p);
  return out;
}

// ---- heatmap ---------------------------------------------------------------------------------
const state = { metric: DATA.defaults.metric, x: DATA.defaults.x, y: DATA.defaults.y, how: "mean", log: null };
function heatmapControls() {
  const host = byId("heatmap-controls");
  const metrics = [...DATA.metrics, "ok", "completed"];
  const sel = (id, options, value, onchange) => {
    const e = h("select", { id }, options.map(([v, label]) => h("option", { value: v, selected: String(v) === String(value) ? true : null, text: label })));
    e.addEventListener("change", () => { onchange(e.value); renderHeatmap(); renderCompare(); });
    return e;
  };
  const axisOptions = AXES.map((a, i) => [i, a.label]);
  host.append(
    h("label", {}, "metric ", sel("hm-metric", metrics.map((m) => [m, metricName(m)]), state.metric, (v) => { state.metric = v; state.log = null; })),
    h("label", {}, "x axis ", sel("hm-x", axisOptions, state.x, (v) => { state.x = Number(v); })),
    h("label", {}, "y axis ", sel("hm-y", [[-1, "(none)"], ...axisOptions], state.y, (v) => { state.y = Number(v); })),
    h("label", {}, "over repeats and other axes: ", sel("hm-how", [["mean", "mean"], ["median", "median"], ["min", "min"], ["max", "max"]], state.how, (v) => { state.how = v; })));
  const log = h("input", { type: "checkbox", id: "hm-log" });
  log.addEventListener("change", () => { state.log = log.checked; renderHeatmap(); renderCompare(); });
  host.append(h("label", {}, log, " log colour scale"));
}
function renderHeatmap() {
  const host = byId("heatmap");
  host.replaceChildren();
  if (!AXES.length) { host.append(h("p", { class: "note", text: "This sweep has no axes." })); return; }
  const ax = AXES[state.x], ay = state.y >= 0 && state.y !== state.x ? AXES[state.y] : null;
  const nx = ax.values.length, ny = ay ? ay.values.length : 1;
  const cells = [];
  for (let j = 0; j < ny; j++) for (let i = 0; i < nx; i++) cells.push({ i, j, vals: [], rows: [] });
  for (const r of ROWS) {
    const i = r.axis[state.x], j = ay ? r.axis[state.y] : 0;
    if (i < 0 || j < 0) continue;
    const c = cells[j * nx + i];
    c.rows.push(r);
    c.vals.push(metricValue(r, state.metric));
  }
  for (const c of cells) c.value = aggregate(c.vals, state.how);
  const vals = cells.map((c) => c.value).filter(finite);
  let lo = vals.length ? Math.min(...vals) : 0, hi = vals.length ? Math.max(...vals) : 1;
  if (state.log === null) state.log = lo > 0 && hi / lo > 1e3;
  byId("hm-log").checked = state.log;
  const useLog = state.log && lo > 0;
  const tf = (v) => (useLog ? Math.log10(v) : v);
  const tlo = tf(lo), thi = tf(hi);
  const norm = (v) => (finite(v) ? (thi > tlo ? (tf(v) - tlo) / (thi - tlo) : 0.5) : NaN);
  const cw = Math.max(70, Math.min(150, 900 / nx)), ch = Math.max(38, Math.min(70, 420 / ny));
  const xv = shortValues(ax.values), yv = ay ? shortValues(ay.values) : [];
  const xl = nx > 0 ? Math.max(...xv.map((v) => wrapLabel(v, 24).length)) : 1;
  const ml = ay ? Math.min(240, 30 + 7 * Math.max(...yv.map((v) => Math.max(...wrapLabel(v, 30).map((p) => p.length))))) : 40;
  const mt = 8, mb = 34 + 13 * xl;
  const W = ml + nx * cw + 20, H = mt + ny * ch + mb;
  const svg = s("svg", { viewBox: "0 0 " + W + " " + H, width: W, height: H, id: "heatmap-svg" });
  host.append(h("h3", { text: metricName(state.metric) + " (" + state.how + (ROWS.length > nx * ny ? " over repeats and the other axes" : "") + ")" }));
  svg.append(s("defs", {}, s("pattern", { id: "hatch", width: 6, height: 6, patternUnits: "userSpaceOnUse", patternTransform: "rotate(45)" },
    s("rect", { width: 6, height: 6, fill: "#eee" }), s("line", { x1: 0, y1: 0, x2: 0, y2: 6, stroke: "#bbb", "stroke-width": 2 }))));
  for (const c of cells) {
    const x = ml + c.i * cw, y = mt + (ny - 1 - c.j) * ch;
    const t = norm(c.value);
    const failed = c.rows.filter((r) => !(r.status === "completed" || r.status === "terminated")).length;
    const g = s("g", { class: "cell", "data-i": c.i, "data-j": c.j });
    g.append(s("rect", { x, y, width: cw - 2, height: ch - 2, fill: finite(c.value) ? ramp(t) : "url(#hatch)", rx: 2 }));
    const ink = finite(c.value) ? rampInk(t) : "#555";
    g.append(s("text", { x: x + cw / 2 - 1, y: y + ch / 2 + (c.rows.length > 1 || failed ? -2 : 4), "text-anchor": "middle", "font-size": 12.5, "font-weight": 600, fill: ink, class: "cell-value",
      text: finite(c.value) ? fmt(c.value, 3) : c.rows.length ? "no value" : "–" }));
    if (c.rows.length > 1 || failed)
      g.append(s("text", { x: x + cw / 2 - 1, y: y + ch / 2 + 12, "text-anchor": "middle", "font-size": 9.5, fill: ink, text: "n = " + c.rows.length + (failed ? ", " + failed + " failed" : "") }));
    g.append(s("title", { text: ax.label + " = " + ax.values[c.i] + (ay ? "\n" + ay.label + " = " + ay.values[c.j] : "") + "\n" + metricName(state.metric) + ": " + c.vals.map((v) => fmt(v)).join(", ") }));
    svg.append(g);
  }
  for (let i = 0; i < nx; i++) {
    const lines = wrapLabel(xv[i], 24);
    lines.forEach((ln, k) => svg.append(s("text", { x: ml + i * cw + cw / 2, y: mt + ny * ch + 14 + 13 * k, "text-anchor": "middle", "font-size": 11, fill: "#333", text: ln })));
  }
  svg.append(s("text", { x: ml + nx * cw / 2, y: H - 8, "text-anchor": "middle", "font-size": 12, "font-weight": 600, text: ax.label }));
  if (ay) {
    for (let j = 0; j < ny; j++) {
      const lines = wrapLabel(yv[j], 30), y0 = mt + (ny - 1 - j) * ch + ch / 2 - 6.5 * (lines.length - 1) + 4;
      lines.forEach((ln, k) => svg.append(s("text", { x: ml - 8, y: y0 + 13 * k, "text-anchor": "end", "font-size": 11, fill: "#333", text: ln })));
    }
  }
  const wrap = h("div", { style: "display:flex;gap:10px;align-items:flex-start;flex-wrap:wrap" }, svg,
    vals.length ? colourBar(useLog ? tlo : lo, useLog ? thi : hi, "", Math.max(120, ny * ch - 16), useLog ? (v) => "1e" + Math.round(v) : null, useLog) : null);
  host.append(wrap);
  if (ay) host.append(h("p", { class: "caption", text: "y axis: " + ay.label + ". Hatched: no value (failed points or a metric the run did not compute). Hover a cell for its points." }));
  else host.append(h("p", { class: "caption", text: "Hatched: no value. Hover a cell for its points." }));
}

// ---- plugins side by side ------------------------------------------------------------------
function renderCompare() {
  const host = byId("compare");
  host.replaceChildren();
  const pluginAxes = AXES.map((a, i) => [a, i]).filter(([a]) => a.plugin);
  if (!pluginAxes.length) { host.append(h("p", { class: "note", id: "compare-none", text: "No axis of this sweep chooses a plugin; add one (e.g. controller.plugin) to compare plugins side by side." })); return; }
  for (const [axis, ai] of pluginAxes) {
    const short = shortValues(axis.values);
    const groups = axis.values.map((v, k) => ({ label: short[k], vals: ROWS.filter((r) => r.axis[ai] === k).map((r) => metricValue(r, state.metric)).filter(finite).sort((a, b) => a - b),
      n: ROWS.filter((r) => r.axis[ai] === k).length }));
    const all = groups.flatMap((g) => g.vals);
    let lo = all.length ? Math.min(...all) : 0, hi = all.length ? Math.max(...all) : 1;
    if (hi - lo < 1e-12 * Math.max(1, Math.abs(hi))) { const c = hi, r = Math.abs(c) > 0 ? Math.abs(c) * 0.1 : 1; lo = c - r; hi = c + r; }
    const pad = 0.08 * (hi - lo); lo -= pad; hi += pad;
    const gw = Math.max(160, Math.min(220, 900 / groups.length)), W = 80 + groups.length * gw, H = 300, mt = 10, mb = 64, ph = H - mt - mb;
    const Y = (v) => mt + (hi - v) / (hi - lo) * ph;
    const svg = s("svg", { viewBox: "0 0 " + W + " " + H, width: W, height: H, class: "compare-svg", "data-axis": ai });
    host.append(h("h3", { text: metricName(state.metric) + " per " + axis.label }));
    const yt = niceTicks(lo, hi, 5);
    for (const t of yt.ticks) {
      svg.append(s("line", { x1: 70, x2: W - 10, y1: Y(t), y2: Y(t), stroke: "#eee" }));
      svg.append(s("text", { x: 64, y: Y(t) + 4, "text-anchor": "end", "font-size": 11, fill: "#333", text: tickLabel(t, yt.step) }));
    }
    svg.append(s("line", { x1: 70, x2: 70, y1: mt, y2: mt + ph, stroke: "#888" }));
    groups.forEach((g, k) => {
      const cx = 70 + gw * (k + 0.5), colour = SERIES_COLOURS[[0, 1, 4, 7, 5, 9, 3][k % 7]];
      const grp = s("g", { class: "compare-group", "data-label": g.label });
      if (g.vals.length) {
        const q1 = quantile(g.vals, 0.25), q2 = quantile(g.vals, 0.5), q3 = quantile(g.vals, 0.75);
        grp.append(s("line", { x1: cx, x2: cx, y1: Y(g.vals[0]), y2: Y(g.vals[g.vals.length - 1]), stroke: colour, "stroke-width": 1.2 }));
        grp.append(s("rect", { x: cx - gw * 0.22, y: Y(q3), width: gw * 0.44, height: Math.max(1.5, Y(q1) - Y(q3)), fill: colour, "fill-opacity": 0.18, stroke: colour, "stroke-width": 1.4 }));
        grp.append(s("line", { x1: cx - gw * 0.22, x2: cx + gw * 0.22, y1: Y(q2), y2: Y(q2), stroke: colour, "stroke-width": 2.4 }));
        g.vals.forEach((v, i) => {
          const jitter = ((i * 0.618034) % 1 - 0.5) * gw * 0.3;
          grp.append(s("circle", { cx: cx + jitter, cy: Y(v), r: 3, fill: colour, "fill-opacity": 0.75, stroke: "#fff", "stroke-width": 0.8 }));
        });
      }
      wrapLabel(g.label, 30).forEach((ln, i) => grp.append(s("text", { x: cx, y: mt + ph + 16 + 12 * i, "text-anchor": "middle", "font-size": 10.5, fill: "#333", text: ln })));
      grp.append(s("text", { x: cx, y: H - 8, "text-anchor": "middle", "font-size": 10, fill: "#777", text: "n = " + g.n + (g.vals.length ? " · median " + fmt(quantile(g.vals, 0.5), 3) : " · no values") }));
      svg.append(grp);
    });
    host.append(svg);
    // every metric per choice, side by side
    const metrics = [...DATA.metrics, "ok"];
    const table = h("table", { class: "compare-table" }, h("tr", {}, h("th", { text: "metric (mean)" }), short.map((v) => h("th", { text: v }))),
      metrics.map((m) => h("tr", {}, h("td", {}, h("code", { text: metricName(m) })), axis.values.map((v, k) =>
        h("td", { class: "num", text: fmt(aggregate(ROWS.filter((r) => r.axis[ai] === k).map((r) => metricValue(r, m)), "mean"), 4) })))));
    host.append(h("div", { class: "scroll", style: "max-height:none" }, table));
  }
  host.append(h("p", { class: "caption", text: "Box: quartiles and median; whisker: range; dots: the points (all repeats and other axes)." }));
}

// ---- summary table ----------------------------------------------------------------------------
function renderTable() {
  const cols = [{ name: "id", key: (r) => r.id, numeric: true, render: (r) => String(r.id) }];
  AXES.forEach((a, i) => cols.push({ name: a.label, key: (r) => (a.numeric && r.axis[i] >= 0 ? a.numbers[r.axis[i]] : r.axis[i] >= 0 ? a.values[r.axis[i]] : ""),
    render: (r) => (r.axis[i] >= 0 ? a.values[r.axis[i]] : "?"), numeric: a.numeric }));
  const ci = (name) => DATA.columns.indexOf(name);
  if (ci("repeat") >= 0) cols.push({ name: "repeat", key: (r) => Number(r.cells[ci("repeat")]), numeric: true });
  cols.push({ name: "status", key: (r) => r.status, render: (r) => h("span", { class: "badge status-" + r.status, text: r.status }) });
  if (ci("termination_reason") >= 0) cols.push({ name: "reason", key: (r) => r.cells[ci("termination_reason")], render: (r) => r.cells[ci("termination_reason")] });
  for (const m of DATA.metrics) cols.push({ name: m, key: (r) => { const v = r.values[m]; return v === null || v === undefined ? null : v; }, numeric: true,
    render: (r) => { const v = r.values[m]; return typeof v === "number" ? fmt(v, 4) : v === null || v === undefined ? "" : String(v); } });
  cols.push({ name: "run", key: (r) => r.path, render: (r) => (r.report ? h("a", { href: r.path + "/report.html", text: "report" }) : h("code", { text: r.path })) });
  byId("table").append(h("div", { class: "scroll" }, sortableTable(cols, ROWS, { id: (r) => r.id, cls: "summary" })));
}

heatmapControls();
renderHeatmap();
renderCompare();
renderTable();

if (selftestRequested()) {
  const checks = [];
  const ax = AXES[state.x], ay = state.y >= 0 && state.y !== state.x ? AXES[state.y] : null;
  const expected = ax ? ax.values.length * (ay ? ay.values.length : 1) : 0;
  const nCells = document.querySelectorAll("#heatmap-svg g.cell").length;
  checks.push({ name: "heatmap cells " + nCells + " (expected " + expected + ")", ok: nCells === expected && expected > 0 });
  const valued = [...document.querySelectorAll("#heatmap-svg text.cell-value")].filter((t) => /\d/.test(t.textContent)).length;
  checks.push({ name: "heatmap cells with a value " + valued, ok: valued > 0 });
  const rowsShown = document.querySelectorAll("#table tbody tr").length;
  checks.push({ name: "table rows " + rowsShown + " (expected " + ROWS.length + ")", ok: rowsShown === ROWS.length });
  const th = document.querySelector("#table th");
  th.click(); th.click();  // id, descending
  const firstId = Number(document.querySelector("#table tbody tr").getAttribute("data-id"));
  const maxId = Math.max(...ROWS.map((r) => r.id));
  checks.push({ name: "sorting by id puts " + firstId + " first (expected " + maxId + ")", ok: firstId === maxId });
  if (DATA.metrics.length >= 1) {
    const before = [...document.querySelectorAll("#heatmap-svg text.cell-value")].map((t) => t.textContent).join();
    const sel = byId("hm-metric");
    sel.value = "ok"; sel.dispatchEvent(new Event("change"));
    const after = [...document.querySelectorAll("#heatmap-svg text.cell-value")].map((t) => t.textContent).join();
    checks.push({ name: "choosing another metric redraws the heatmap", ok: before !== after || DATA.metrics.length === 0 });
    sel.value = DATA.defaults.metric; sel.dispatchEvent(new Event("change"));
  }
  const pluginAxes = AXES.filter((a) => a.plugin);
  const groups = document.querySelectorAll("#compare .compare-group").length;
  const expectGroups = pluginAxes.reduce((n, a) => n + a.values.length, 0);
  checks.push({ name: "comparison groups " + groups + " (expected " + expectGroups + ")", ok: groups === expectGroups });
  finishSelftest(checks);
}
)JS"
