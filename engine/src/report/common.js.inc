R"JS(
// ---- shared by report.html and sweep.html: DOM helpers, number formatting, SVG line plots,
// ---- colour ramps, sortable tables and the self-test harness. Written for haptex; no libraries.
const SVGNS = "http://www.w3.org/2000/svg";
const DATA = JSON.parse(document.getElementById("haptex-data").textContent);
const ERRORS = [];
window.addEventListener("error", (e) => { ERRORS.push(String(e.message || e)); });

function h(tag, attrs, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs || {})) {
    if (v === null || v === undefined || v === false) continue;
    if (k === "text") e.textContent = v;
    else if (k === "onclick" || k === "oninput" || k === "onchange") e.addEventListener(k.slice(2), v);
    else e.setAttribute(k, v === true ? "" : v);
  }
  for (const c of children.flat()) if (c !== null && c !== undefined) e.append(c instanceof Node ? c : String(c));
  return e;
}
function s(tag, attrs, ...children) {
  const e = document.createElementNS(SVGNS, tag);
  for (const [k, v] of Object.entries(attrs || {})) {
    if (v === null || v === undefined || v === false) continue;
    if (k === "text") e.textContent = v;
    else e.setAttribute(k, v);
  }
  for (const c of children.flat()) if (c) e.append(c);
  return e;
}
function byId(id) { return document.getElementById(id); }
function finite(v) { return typeof v === "number" && isFinite(v); }

// Numbers for people: 4 significant digits, no exponent between 1e-3 and 1e6.
function fmt(v, digits) {
  if (v === null || v === undefined) return "–";
  if (typeof v !== "number") return String(v);
  if (!isFinite(v)) return String(v);
  const d = digits || 4;
  if (v === 0) return "0";
  const a = Math.abs(v);
  if (a >= 1e6 || a < 1e-3) return v.toExponential(d - 1).replace("e+", "e");
  const s = v.toPrecision(d);
  return s.includes(".") && !s.includes("e") ? s.replace(/0+$/, "").replace(/\.$/, "") : s;
}

// Tick positions at 1, 2 or 5 times a power of ten, about `count` of them over [lo, hi].
function niceTicks(lo, hi, count) {
  if (!(hi > lo)) return { ticks: [lo], step: 1 };
  const raw = (hi - lo) / Math.max(count, 1);
  const p = Math.pow(10, Math.floor(Math.log10(raw)));
  const m = raw / p;
  const step = (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10) * p;
  const ticks = [];
  for (let t = Math.ceil(lo / step - 1e-9) * step; t <= hi + step * 1e-9; t += step) ticks.push(Math.abs(t) < step * 1e-9 ? 0 : t);
  return { ticks, step };
}
function tickLabel(v, step) {
  const decimals = Math.max(0, -Math.floor(Math.log10(step) + 1e-9));
  return Math.abs(v) >= 1e5 || (step < 1e-4) ? fmt(v, 3) : v.toFixed(decimals);
}

// Colours per finger and for the other series of the plots (colour-blind safe set).
const SERIES_COLOURS = ["#0b63b0", "#c4501b", "#7f7f7f", "#222222", "#009e73", "#cc79a7", "#009e73", "#e69f00", "#cc79a7", "#56b4e9"];
const PHASE_FILL = { phase1: "#e3ecf7", phase2: "#fbe9d6", phase3: "#e2f1e2", trial: "#f2f2f2" };
const PHASE_INK = { phase1: "#3b6aa3", phase2: "#b0651d", phase3: "#3e8a3e", trial: "#777" };
function phaseLabel(name) { return /^phase(\d)$/.test(name) ? "Phase " + name.slice(5) : name; }

// A sequential colour ramp from dark blue through teal to pale yellow; t in [0, 1].
const RAMP = [[21, 28, 72], [38, 86, 150], [33, 145, 140], [122, 194, 96], [236, 226, 120], [255, 250, 215]];
function ramp(t) {
  if (!finite(t)) return "#dddddd";
  t = Math.min(1, Math.max(0, t)) * (RAMP.length - 1);
  const i = Math.min(Math.floor(t), RAMP.length - 2), f = t - i;
  const c = RAMP[i].map((a, k) => Math.round(a + f * (RAMP[i + 1][k] - a)));
  return "rgb(" + c.join(",") + ")";
}
function rampInk(t) { return finite(t) && t > 0.55 ? "#1d1d1d" : "#ffffff"; }

// A polyline path through (x[i], y[i]) with breaks at null/NaN.
function pathThrough(xs, ys, X, Y) {
  let d = "", pen = false;
  for (let i = 0; i < xs.length; i++) {
    const x = xs[i], y = ys[i];
    if (!finite(x) || !finite(y)) { pen = false; continue; }
    d += (pen ? "L" : "M") + X(x).toFixed(1) + " " + Y(y).toFixed(1);
    pen = true;
  }
  return d;
}

// A line plot in SVG: axes with ticks, labels and units, legend, shaded bands and a time cursor.
// spec: {title, xlabel, ylabel, series: [{name, t, y, colour, dash, width, opacity}], bands:
// [{x0, x1, fill, label}], hlines: [{y, label}], vlines: [{x, label, colour}], xrange, yrange,
// width, height, onpick(x)}
function linePlot(spec) {
  const W = spec.width || 620, H = spec.height || 270;
  const m = { l: 64, r: 16, t: 44, b: 44 };
  const pw = W - m.l - m.r, ph = H - m.t - m.b;
  let x0 = spec.xrange ? spec.xrange[0] : Infinity, x1 = spec.xrange ? spec.xrange[1] : -Infinity;
  let y0 = Infinity, y1 = -Infinity;
  for (const se of spec.series) {
    for (let i = 0; i < se.t.length; i++) {
      if (!spec.xrange && finite(se.t[i])) { x0 = Math.min(x0, se.t[i]); x1 = Math.max(x1, se.t[i]); }
      if (finite(se.y[i]) && finite(se.t[i])) { y0 = Math.min(y0, se.y[i]); y1 = Math.max(y1, se.y[i]); }
    }
  }
  for (const hl of spec.hlines || []) if (finite(hl.y) && (hl.force || (hl.y >= y0 - 0.5 * (y1 - y0) && hl.y <= y1 + 0.5 * (y1 - y0)))) { y0 = Math.min(y0, hl.y); y1 = Math.max(y1, hl.y); }
  if (spec.yrange) { y0 = spec.yrange[0]; y1 = spec.yrange[1]; }
  if (!isFinite(x0) || !isFinite(x1)) { x0 = 0; x1 = 1; }
  if (x1 <= x0) x1 = x0 + 1;
  if (!isFinite(y0) || !isFinite(y1)) { y0 = 0; y1 = 1; }
  if (y1 - y0 < 1e-12 * Math.max(1, Math.abs(y0))) { const c = y0, r = Math.abs(c) > 0 ? Math.abs(c) * 0.1 : 1; y0 = c - r; y1 = c + r; }
  else if (!spec.yrange) { const pad = 0.06 * (y1 - y0); y0 -= pad; y1 += pad; }
  const X = (v) => m.l + (v - x0) / (x1 - x0) * pw;
  const Y = (v) => m.t + (y1 - v) / (y1 - y0) * ph;
  const clipId = "clip" + (linePlot.counter = (linePlot.counter || 0) + 1);
  const svg = s("svg", { viewBox: "0 0 " + W + " " + H, width: W, height: H, class: "lineplot", role: "img", "aria-label": spec.title || "" });
  svg.append(s("defs", {}, s("clipPath", { id: clipId }, s("rect", { x: m.l, y: m.t, width: pw, height: ph }))));
  svg.append(s("rect", { x: m.l, y: m.t, width: pw, height: ph, fill: "#fff" }));
  const inner = s("g", { "clip-path": "url(#" + clipId + ")" });
  for (const b of spec.bands || []) {
    const a = Math.max(b.x0, x0), z = Math.min(b.x1, x1);
    if (!(z > a)) continue;
    inner.append(s("rect", { x: X(a), y: m.t, width: Math.max(0.5, X(z) - X(a)), height: ph, fill: b.fill, class: "band" }));
    if (b.label && X(z) - X(a) > 14) inner.append(s("text", { x: (X(a) + X(z)) / 2, y: m.t + 11, "text-anchor": "middle", "font-size": 9.5, fill: b.ink || "#777", text: b.label }));
  }
  const xt = niceTicks(x0, x1, spec.xticks || 8), yt = niceTicks(y0, y1, 5);
  const grid = s("g", { stroke: "#e4e4e4", "stroke-width": 1 });
  for (const t of xt.ticks) grid.append(s("line", { x1: X(t), x2: X(t), y1: m.t, y2: m.t + ph }));
  for (const t of yt.ticks) grid.append(s("line", { x1: m.l, x2: m.l + pw, y1: Y(t), y2: Y(t) }));
  svg.append(grid);
  svg.append(inner);
  for (const hl of spec.hlines || []) {
    if (!finite(hl.y) || hl.y < y0 || hl.y > y1) continue;
    inner.append(s("line", { x1: m.l, x2: m.l + pw, y1: Y(hl.y), y2: Y(hl.y), stroke: hl.colour || "#555", "stroke-width": 1, "stroke-dasharray": hl.y === 0 && !hl.label ? "" : "5 4", opacity: 0.75 }));
    if (hl.label) inner.append(s("text", { x: m.l + pw - 4, y: Y(hl.y) - 3, "text-anchor": "end", "font-size": 10, fill: "#444", text: hl.label }));
  }
  for (const vl of spec.vlines || []) {
    if (!finite(vl.x) || vl.x < x0 || vl.x > x1) continue;
    inner.append(s("line", { x1: X(vl.x), x2: X(vl.x), y1: m.t, y2: m.t + ph, stroke: vl.colour || "#777", "stroke-width": 1, "stroke-dasharray": vl.dash || "3 3", opacity: 0.8 }));
    if (vl.label) inner.append(s("text", { x: X(vl.x) + 3, y: m.t + 12 + (vl.row || 0) * 11, "font-size": 9.5, fill: vl.colour || "#555", text: vl.label }));
  }
  // marks along the time axis at the bottom of the plot: "true" a thin tick, "detected" a triangle
  for (const mk of spec.marks || []) {
    if (!finite(mk.t) || mk.t < x0 || mk.t > x1) continue;
    const x = X(mk.t), yb = m.t + ph;
    if (mk.kind === "detected")
      inner.append(s("path", { d: "M" + x.toFixed(1) + " " + (yb - 9) + "l-4 -8h8z", fill: mk.colour || "#333", class: "mark-detected" }));
    else
      inner.append(s("line", { x1: x.toFixed(1), x2: x.toFixed(1), y1: yb, y2: yb - 7, stroke: mk.colour || "#333", "stroke-width": 1, class: "mark-true" }));
  }
  const lines = s("g", { fill: "none", "stroke-linejoin": "round", "stroke-linecap": "round" });
  for (const se of spec.series) {
    lines.append(s("path", { d: pathThrough(se.t, se.y, X, Y), stroke: se.colour, "stroke-width": se.width || 1.5,
      "stroke-dasharray": se.dash || null, opacity: se.opacity || null, class: "series", "data-name": se.name }));
    if (se.markers) {
      for (let i = 0; i < se.t.length; i++) if (finite(se.t[i]) && finite(se.y[i]))
        lines.append(s("circle", { cx: X(se.t[i]).toFixed(1), cy: Y(se.y[i]).toFixed(1), r: 2.6, fill: se.colour, stroke: "none" }));
    }
  }
  inner.append(lines);
  const cursor = s("line", { x1: m.l, x2: m.l, y1: m.t, y2: m.t + ph, stroke: "#111", "stroke-width": 1, opacity: 0, class: "cursor" });
  inner.append(cursor);
  svg.append(s("rect", { x: m.l, y: m.t, width: pw, height: ph, fill: "none", stroke: "#888", "stroke-width": 1 }));
  const axis = s("g", { "font-size": 11, fill: "#333" });
  for (const t of xt.ticks) {
    axis.append(s("line", { x1: X(t), x2: X(t), y1: m.t + ph, y2: m.t + ph + 4, stroke: "#888" }));
    axis.append(s("text", { x: X(t), y: m.t + ph + 16, "text-anchor": "middle", text: tickLabel(t, xt.step) }));
  }
  for (const t of yt.ticks) {
    axis.append(s("line", { x1: m.l - 4, x2: m.l, y1: Y(t), y2: Y(t), stroke: "#888" }));
    axis.append(s("text", { x: m.l - 7, y: Y(t) + 4, "text-anchor": "end", text: tickLabel(t, yt.step) }));
  }
  axis.append(s("text", { x: m.l + pw / 2, y: H - 8, "text-anchor": "middle", "font-size": 12, text: spec.xlabel || "" }));
  axis.append(s("text", { x: 14, y: m.t + ph / 2, "text-anchor": "middle", "font-size": 12, transform: "rotate(-90 14 " + (m.t + ph / 2) + ")", text: spec.ylabel || "" }));
  axis.append(s("text", { x: m.l, y: 15, "font-size": 13, "font-weight": 600, fill: "#111", text: spec.title || "" }));
  svg.append(axis);
  // legend: one row under the title, from the left edge of the plot
  const legend = s("g", { "font-size": 11, fill: "#333" });
  let lx = m.l;
  for (const se of spec.series) {
    if (se.legend === false) continue;
    legend.append(s("line", { x1: lx, x2: lx + 18, y1: 30, y2: 30, stroke: se.colour, "stroke-width": 2.2, "stroke-dasharray": se.dash || null, opacity: se.opacity || null }));
    legend.append(s("text", { x: lx + 22, y: 34, text: se.name }));
    lx += 6.4 * se.name.length + 38;
  }
  svg.append(legend);
  if (spec.onpick) {
    svg.addEventListener("click", (ev) => {
      const r = svg.getBoundingClientRect();
      const px = (ev.clientX - r.left) / r.width * W;
      if (px >= m.l && px <= m.l + pw) spec.onpick(x0 + (px - m.l) / pw * (x1 - x0));
    });
  }
  return {
    svg, X, Y, x0, x1, y0, y1,
    setCursor(x) {
      if (!finite(x) || x < x0 || x > x1) { cursor.setAttribute("opacity", 0); return; }
      cursor.setAttribute("x1", X(x)); cursor.setAttribute("x2", X(x)); cursor.setAttribute("opacity", 0.55);
    },
  };
}

// A colour bar for ramp(): vertical, with min and max labelled.
// `format` labels a tick (default fmt); `integers` puts ticks on whole numbers only (log scales).
function colourBar(lo, hi, label, height, format, integers) {
  const H = height || 160, W = 64;
  const svg = s("svg", { viewBox: "0 0 " + W + " " + (H + 30), width: W, height: H + 30 });
  const id = "grad" + (colourBar.counter = (colourBar.counter || 0) + 1);
  const grad = s("linearGradient", { id, x1: 0, y1: 1, x2: 0, y2: 0 });
  for (let i = 0; i <= 10; i++) grad.append(s("stop", { offset: i / 10, "stop-color": ramp(i / 10) }));
  svg.append(s("defs", {}, grad));
  svg.append(s("rect", { x: 4, y: 16, width: 14, height: H, fill: "url(#" + id + ")", stroke: "#999" }));
  const t = niceTicks(lo, hi, 4);
  for (const v of t.ticks) {
    if (v < lo || v > hi || (integers && Math.abs(v - Math.round(v)) > 1e-9)) continue;
    const y = 16 + H - (v - lo) / (hi - lo || 1) * H;
    svg.append(s("line", { x1: 18, x2: 22, y1: y, y2: y, stroke: "#666" }));
    svg.append(s("text", { x: 24, y: y + 4, "font-size": 10, fill: "#333", text: format ? format(v) : fmt(v, 3) }));
  }
  svg.append(s("text", { x: 2, y: 10, "font-size": 10, fill: "#333", text: label || "" }));
  return svg;
}

// A table whose columns sort on a click on the header (numbers numerically, blanks last).
function sortableTable(columns, rows, opts) {
  // columns: [{name, key(row) -> value, render(row) -> Node|string, numeric}]
  const table = h("table", { class: "sortable" + (opts && opts.cls ? " " + opts.cls : "") });
  const thead = h("thead"), tbody = h("tbody");
  const tr = h("tr");
  let sortCol = -1, asc = true;
  const render = () => {
    const order = rows.slice();
    if (sortCol >= 0) {
      const c = columns[sortCol];
      order.sort((a, b) => {
        const va = c.key(a), vb = c.key(b);
        const ea = va === null || va === undefined || va === "", eb = vb === null || vb === undefined || vb === "";
        if (ea || eb) return ea === eb ? 0 : ea ? 1 : -1;
        const r = typeof va === "number" && typeof vb === "number" ? va - vb : String(va).localeCompare(String(vb), undefined, { numeric: true });
        return asc ? r : -r;
      });
    }
    tbody.replaceChildren(...order.map((row) => h("tr", { "data-id": opts && opts.id ? opts.id(row) : null },
      columns.map((c) => h("td", { class: c.numeric ? "num" : null }, c.render ? c.render(row) : fmt(c.key(row)))))));
  };
  columns.forEach((c, i) => {
    const th = h("th", { text: c.name, title: c.title || c.name });
    th.addEventListener("click", () => {
      asc = sortCol === i ? !asc : true;
      sortCol = i;
      for (const x of tr.children) x.classList.remove("sorted-asc", "sorted-desc");
      th.classList.add(asc ? "sorted-asc" : "sorted-desc");
      render();
    });
    tr.append(th);
  });
  thead.append(tr);
  table.append(thead, tbody);
  render();
  return table;
}

// Self-test: report.html#selftest runs the page's checks and writes the outcome into #selftest.
function selftestRequested() { return location.hash === "#selftest"; }
function finishSelftest(checks) {
  const failed = checks.filter((c) => !c.ok);
  if (ERRORS.length) failed.push({ name: "page errors: " + ERRORS.join("; "), ok: false });
  const box = byId("selftest");
  box.hidden = false;
  box.setAttribute("data-status", failed.length ? "fail" : "pass");
  box.textContent = (failed.length ? "fail: " : "pass: ") + checks.map((c) => (c.ok ? "ok " : "FAILED ") + c.name).join("; ") +
    (ERRORS.length ? "; errors: " + ERRORS.join("; ") : "");
}
)JS"
