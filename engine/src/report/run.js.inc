R"JS(
// ---- report.html: one run. Reads DATA (see run_report.cc) and fills the sections.
const FINGER = [{ ink: "#0b63b0", fill: "#cfe0f3", name: "left" }, { ink: "#c4501b", fill: "#f6d9c8", name: "right" }];
const SCENE = DATA.scene;
const FRAMES = DATA.frames || [];
const PHASES = DATA.phases || [];
const cursorHooks = [];   // called with the animation time
let seekAnimation = null; // set by the animation

function get(obj, path) {
  let v = obj;
  for (const k of path.split(".")) { if (v === null || typeof v !== "object" || !(k in v)) return undefined; v = v[k]; }
  return v;
}
function phaseAt(t) {
  for (const p of PHASES) if (t >= p.start_s - 1e-9 && t <= p.end_s + 1e-9) return p;
  return null;
}
function phaseBands() {
  return PHASES.map((p) => ({ x0: p.start_s, x1: p.end_s, fill: PHASE_FILL[p.phase] || "#f0f0f0", ink: PHASE_INK[p.phase], label: /^phase\d$/.test(p.phase) ? p.phase.slice(5) : "" }));
}

// ---- drawing the hand and the object in world coordinates ------------------------------------
// A view maps world metres to SVG pixels (y up in the world, down on the screen), same scale on x and y.
function makeView(width, margin) {
  const b = DATA.bounds_m || [-0.08, 0.08, -0.03, 0.12];
  const mg = margin || { l: 8, r: 8, t: 8, b: 8 };
  const k = (width - mg.l - mg.r) / (b[1] - b[0]);
  const height = Math.round((b[3] - b[2]) * k + mg.t + mg.b);
  return { k, width, height, mg, b, X: (x) => mg.l + (x - b[0]) * k, Y: (y) => mg.t + (b[3] - y) * k };
}
function polyD(poly, view) {
  let d = "";
  for (let i = 0; i < poly.length; i++) d += (i ? "L" : "M") + view.X(poly[i][0]).toFixed(1) + " " + view.Y(poly[i][1]).toFixed(1);
  return d + "Z";
}
// Capsule (stadium) around segment a-b of radius r, as a polygon.
function capsule(a, b, r) {
  const th = Math.atan2(b[1] - a[1], b[0] - a[0]);
  const out = [], N = 10;
  for (let i = 0; i <= N; i++) { const t = th - Math.PI / 2 + Math.PI * i / N; out.push([b[0] + r * Math.cos(t), b[1] + r * Math.sin(t)]); }
  for (let i = 0; i <= N; i++) { const t = th + Math.PI / 2 + Math.PI * i / N; out.push([a[0] + r * Math.cos(t), a[1] + r * Math.sin(t)]); }
  return out;
}
// The finger's collision outline as the world builds it: three capsules (the distal one ends at the
// link end) and the pad beyond the link end (a box for a flat tip, an arc for a round one).
function fingerPolygons(f, pts) {
  const cfg = SCENE.fingers[f], r = cfg.link_radius_m, tip = cfg.tip;
  const P = [[pts[0], pts[1]], [pts[2], pts[3]], [pts[4], pts[5]], [pts[6], pts[7]]];
  const polys = [capsule(P[0], P[1], r), capsule(P[1], P[2], r)];
  const ux0 = P[3][0] - P[2][0], uy0 = P[3][1] - P[2][1], L = Math.hypot(ux0, uy0) || 1;
  const u = [ux0 / L, uy0 / L], v = [-u[1], u[0]];
  const at = (base, a, b) => [base[0] + a * u[0] + b * v[0], base[1] + a * u[1] + b * v[1]];
  polys.push(capsule(P[2], L > r ? at(P[3], -r, 0) : P[2], r));
  const E = P[3], t = tip.thickness_m, hw = tip.half_width_m;
  if (tip.shape === "round" && tip.radius_m > hw) {
    const R = tip.radius_m, alpha = Math.asin(hw / R), xc = t - R, pad = [at(E, 0, -hw)];
    for (let i = 0; i <= 16; i++) { const a = -alpha + 2 * alpha * i / 16; pad.push(at(E, xc + R * Math.cos(a), R * Math.sin(a))); }
    pad.push(at(E, 0, hw));
    polys.push(pad);
  } else {
    polys.push([at(E, 0, -hw), at(E, t, -hw), at(E, t, hw), at(E, 0, hw)]);
  }
  return polys;
}
// Draws both fingers of `frame`: "end"/"anim" filled with a solid union outline, "start" dotted.
function drawHand(g, frame, view, style) {
  if (!DATA.has_hand || !frame) return;
  for (let f = 0; f < 2; f++) {
    if (!frame.fingers[f].pts.every(finite)) continue;  // a row without joint angles
    const polys = fingerPolygons(f, frame.fingers[f].pts);
    const d = polys.map((p) => polyD(p, view)).join("");
    const solid = style !== "start";
    // union outline: a stroked copy under a filled copy hides the strokes inside the union
    g.append(s("path", { d, fill: solid ? FINGER[f].ink : "none", stroke: FINGER[f].ink, "stroke-width": solid ? 2.4 : 1.3,
      "stroke-dasharray": solid ? null : "2.5 2.5", "stroke-linejoin": "round", class: "finger finger-" + FINGER[f].name + "-" + style, opacity: solid ? 1 : 0.85 }));
    if (solid) g.append(s("path", { d, fill: FINGER[f].fill, stroke: "none" }));
    const pts = frame.fingers[f].pts;
    if (solid) for (let j = 0; j < 3; j++)
      g.append(s("circle", { cx: view.X(pts[2 * j]).toFixed(1), cy: view.Y(pts[2 * j + 1]).toFixed(1), r: Math.max(1.6, 0.0018 * view.k), fill: "#fff", stroke: FINGER[f].ink, "stroke-width": 1 }));
  }
}
function objectPolygon(pose) {
  const c = Math.cos(pose[2]), sn = Math.sin(pose[2]);
  return SCENE.object.contour_O.map((p) => [pose[0] + c * p[0] - sn * p[1], pose[1] + sn * p[0] + c * p[1]]);
}
function drawObject(g, frame, view, style) {
  if (!SCENE || !SCENE.object.contour_O || !frame || !frame.obj.every(finite)) return;
  const d = polyD(objectPolygon(frame.obj), view);
  if (style === "start") g.append(s("path", { d, fill: "none", stroke: "#666", "stroke-width": 1.2, "stroke-dasharray": "2.5 2.5", class: "object-start" }));
  else g.append(s("path", { d, fill: "#e9e9e6", stroke: "#2b2b2b", "stroke-width": 1.6, class: "object" }));
  // a radius mark shows the object's orientation
  const c = Math.cos(frame.obj[2]), sn = Math.sin(frame.obj[2]);
  let rmax = 0;
  for (const p of SCENE.object.contour_O) rmax = Math.max(rmax, Math.hypot(p[0], p[1]));
  const r = 0.55 * rmax;
  g.append(s("line", { x1: view.X(frame.obj[0]), y1: view.Y(frame.obj[1]), x2: view.X(frame.obj[0] + r * c), y2: view.Y(frame.obj[1] + r * sn),
    stroke: style === "start" ? "#888" : "#444", "stroke-width": 1, "stroke-dasharray": style === "start" ? "2 2" : null, class: "object-mark" }));
  if (style !== "start") g.append(s("circle", { cx: view.X(frame.obj[0]), cy: view.Y(frame.obj[1]), r: 1.8, fill: "#444" }));
}
function drawPalm(g, view) {
  if (!SCENE || !SCENE.palm.enabled) return;
  const p = SCENE.palm;
  g.append(s("rect", { x: view.X(-p.width_m / 2), y: view.Y(p.top_y_m), width: p.width_m * view.k, height: p.thickness_m * view.k,
    fill: "#c9c9c4", stroke: "#8a8a86", "stroke-width": 1, class: "palm" }));
  for (let f = 0; f < 2; f++) {  // finger bases
    const fr = FRAMES[0];
    if (!fr || !DATA.has_hand) continue;
    const x = view.X(fr.fingers[f].pts[0]), y = view.Y(fr.fingers[f].pts[1]);
    g.append(s("path", { d: "M" + (x - 6) + " " + (y + 9) + "L" + x + " " + y + "L" + (x + 6) + " " + (y + 9) + "Z", fill: "#999", stroke: "#666" }));
  }
}
function drawContacts(g, frame, view, style, arrows) {
  if (!frame) return;
  for (let f = 0; f < 2; f++) {
    const c = frame.fingers[f].c;
    if (!c || !c.every(finite)) continue;
    const x = view.X(c[0]), y = view.Y(c[1]);
    if (arrows && finite(frame.fingers[f].fn)) {
      const len = frame.fingers[f].fn * 0.02 * view.k;  // 20 mm per newton
      const x2 = x + c[2] * len, y2 = y - c[3] * len;
      g.append(s("line", { x1: x, y1: y, x2, y2, stroke: FINGER[f].ink, "stroke-width": 1.8, class: "force-arrow" }));
      const a = Math.atan2(y2 - y, x2 - x), hl = 6;
      g.append(s("path", { d: "M" + x2 + " " + y2 + "L" + (x2 - hl * Math.cos(a - 0.4)) + " " + (y2 - hl * Math.sin(a - 0.4)) + "L" + (x2 - hl * Math.cos(a + 0.4)) + " " + (y2 - hl * Math.sin(a + 0.4)) + "Z", fill: FINGER[f].ink }));
    }
    g.append(s("circle", { cx: x.toFixed(1), cy: y.toFixed(1), r: style === "start" ? 2.6 : 3.4, fill: style === "start" ? "#fff" : FINGER[f].ink,
      stroke: style === "start" ? FINGER[f].ink : "#fff", "stroke-width": 1.2, class: "contact" }));
  }
  if (frame.palm_c) g.append(s("circle", { cx: view.X(frame.palm_c[0]), cy: view.Y(frame.palm_c[1]), r: style === "start" ? 2.4 : 3.2,
    fill: style === "start" ? "#fff" : "#555", stroke: style === "start" ? "#555" : "#fff", "stroke-width": 1.2, class: "contact" }));
}
function scaleBar(g, view, x, y) {
  const mm = 10, w = mm * 1e-3 * view.k;
  g.append(s("line", { x1: x, x2: x + w, y1: y, y2: y, stroke: "#333", "stroke-width": 2 }));
  g.append(s("text", { x: x + w / 2, y: y - 4, "text-anchor": "middle", "font-size": 10, fill: "#333", text: mm + " mm" }));
}

// ---- metric cards -------------------------------------------------------------------------------
function cards() {
  const S = DATA.summary, host = byId("cards");
  const items = [
    ["sim_time_s", "simulated", (v) => fmt(v) + " s"],
    ["wall_time_s", "wall time", (v) => fmt(v, 3) + " s"],
    ["real_time_factor", "real-time factor", (v) => fmt(v, 3) + "×"],
    ["object_rotation_deg", "object rotation", (v) => fmt(v, 3) + "°"],
    ["coverage.either", "perimeter touched", (v) => fmt(100 * v, 3) + " %"],
    ["cycles", "cycles", fmt], ["transitions", "transitions", fmt], ["bypass_count", "bypasses", fmt],
    ["grasp_margin_deg.hold_min", "min grasp margin", (v) => fmt(v, 3) + "°"],
    ["time_at_joint_limits_s", "at joint limits", (v) => fmt(v, 3) + " s"],
    ["hold.force_balance_rel_error", "force-balance error", (v) => fmt(v, 3)],
    ["object_max_drift_m", "max object drift", (v) => fmt(1e3 * v, 3) + " mm"],
    ["curvature_error.rms_1_m", "curvature error (rms)", (v) => fmt(v, 3) + " 1/m"],
    ["features.precision", "feature precision", (v) => fmt(v, 3)],
    ["features.recall", "feature recall", (v) => fmt(v, 3)],
  ];
  for (const [k, label, f] of items) {
    const v = get(S, k);
    if (typeof v !== "number") continue;
    host.append(h("div", { class: "card", title: k }, h("div", { class: "v", text: f(v) }), h("div", { class: "k", text: label })));
  }
  const pc = S.phase_counts;
  if (pc && Object.keys(pc).length)
    host.append(h("div", { class: "card", title: "phase_counts" }, h("div", { class: "v", text: Object.keys(pc).sort().map((k) => pc[k]).join(" / ") }),
      h("div", { class: "k", text: "phases " + Object.keys(pc).sort().map((k) => k.replace("phase", "")).join(" / ") })));
}

// ---- Fig. 3: one panel per phase ---------------------------------------------------------------
const MAX_PANELS = 60;
function phasePanels() {
  const host = byId("phase-panels");
  if (!SCENE || !FRAMES.length) { host.replaceWith(h("p", { class: "note", text: "No hand or object geometry in this run: nothing to draw." })); return; }
  let list = PHASES;
  if (!list.length) list = [{ index: 1, phase: "trial", start_s: FRAMES[0].t, end_s: FRAMES[FRAMES.length - 1].t, start: FRAMES[0], end: FRAMES[FRAMES.length - 1],
    reason: DATA.summary.termination_reason || "", rotation_deg: (FRAMES[FRAMES.length - 1].obj[2] - FRAMES[0].obj[2]) * 180 / Math.PI }];
  const view = makeView(300, { l: 6, r: 6, t: 6, b: 6 });
  for (const p of list.slice(0, MAX_PANELS)) {
    const svg = s("svg", { viewBox: "0 0 " + view.width + " " + view.height, width: view.width, height: view.height });
    svg.append(s("rect", { x: 0, y: 0, width: view.width, height: view.height, fill: "#fff" }));
    const g = s("g");
    drawPalm(g, view);
    drawObject(g, p.start, view, "start");
    drawHand(g, p.start, view, "start");
    drawObject(g, p.end, view, "end");
    drawHand(g, p.end, view, "end");
    drawContacts(g, p.end, view, "end", false);
    svg.append(g);
    scaleBar(svg, view, 10, view.height - 8);
    const title = (p.phase === "trial" ? "Whole trial (no phases)" : phaseLabel(p.phase)) + (p.phase === "trial" ? "" : "  ·  #" + p.index);
    const sub = fmt(p.start_s, 4) + "–" + fmt(p.end_s, 4) + " s" + (finite(p.rotation_deg) ? "  ·  Δθ " + fmt(p.rotation_deg, 3) + "°" : "") +
      (p.reason ? "  ·  " + p.reason : p.end_event ? "  ·  " + p.end_event : "") + (p.bypass ? "  ·  bypass" : "");
    const panel = h("div", { class: "phase-panel", "data-phase": p.phase, "data-index": p.index },
      h("div", { class: "ph", style: "color:" + (PHASE_INK[p.phase] || "#333") }, title), h("div", { class: "sub", text: sub }), svg);
    panel.addEventListener("click", () => { if (seekAnimation) { seekAnimation(p.start_s); byId("sec-animation").scrollIntoView(); } });
    host.append(panel);
  }
  if (list.length > MAX_PANELS)
    host.after(h("p", { class: "note", text: "Showing the first " + MAX_PANELS + " of " + list.length + " phases; the animation covers the whole run." }));
  host.after(h("div", { class: "legend-row" },
    h("span", {}, h("span", { class: "swatch", style: "background:" + FINGER[0].ink }), "left finger"),
    h("span", {}, h("span", { class: "swatch", style: "background:" + FINGER[1].ink }), "right finger"),
    h("span", {}, h("span", { class: "swatch", style: "background:#e9e9e6;border:1px solid #333" }), "object (true contour)"),
    h("span", {}, "dotted: start of the phase · solid: end · click a panel to play it")));
}

// ---- animation -----------------------------------------------------------------------------------
function animation() {
  const host = byId("animation");
  if (!SCENE || !FRAMES.length) { host.append(h("p", { class: "note", text: "No frames to animate in this run." })); return; }
  const view = makeView(720, { l: 52, r: 14, t: 12, b: 40 });
  const svg = s("svg", { viewBox: "0 0 " + view.width + " " + view.height, width: view.width, height: view.height, id: "anim-svg" });
  svg.append(s("rect", { x: 0, y: 0, width: view.width, height: view.height, fill: "#fff" }));
  // axes in millimetres
  const b = view.b, ax = s("g", { "font-size": 10.5, fill: "#444" }), grid = s("g", { stroke: "#eeeeea" });
  const xt = niceTicks(b[0] * 1e3, b[1] * 1e3, 8), yt = niceTicks(b[2] * 1e3, b[3] * 1e3, 6);
  for (const t of xt.ticks) { const x = view.X(t / 1e3); grid.append(s("line", { x1: x, x2: x, y1: view.Y(b[3]), y2: view.Y(b[2]) })); ax.append(s("text", { x, y: view.height - 24, "text-anchor": "middle", text: tickLabel(t, xt.step) })); }
  for (const t of yt.ticks) { const y = view.Y(t / 1e3); grid.append(s("line", { x1: view.X(b[0]), x2: view.X(b[1]), y1: y, y2: y })); ax.append(s("text", { x: view.mg.l - 6, y: y + 4, "text-anchor": "end", text: tickLabel(t, yt.step) })); }
  ax.append(s("text", { x: view.X((b[0] + b[1]) / 2), y: view.height - 6, "text-anchor": "middle", "font-size": 12, text: "x [mm]" }));
  ax.append(s("text", { x: 14, y: view.Y((b[2] + b[3]) / 2), "text-anchor": "middle", "font-size": 12, transform: "rotate(-90 14 " + view.Y((b[2] + b[3]) / 2) + ")", text: "y [mm]" }));
  svg.append(grid, ax);
  svg.append(s("rect", { x: view.mg.l, y: view.mg.t, width: view.width - view.mg.l - view.mg.r, height: view.height - view.mg.t - view.mg.b, fill: "none", stroke: "#999" }));
  const staticG = s("g"); drawPalm(staticG, view); svg.append(staticG);
  const dyn = s("g", { id: "anim-dynamic" });
  svg.append(dyn);

  const slider = h("input", { type: "range", id: "anim-slider", min: 0, max: FRAMES.length - 1, step: 1, value: 0, "aria-label": "time" });
  const play = h("button", { id: "anim-play", type: "button", text: "▶ play" });
  const speed = h("select", { id: "anim-speed", "aria-label": "speed" }, [0.1, 0.25, 0.5, 1, 2, 5].map((v) => h("option", { value: v, selected: v === 1 ? true : null, text: v + "× real time" })));
  const tlabel = h("div", { class: "big", id: "anim-time" });
  const info = h("div", { class: "anim-info" });
  // the slider's track shows the phases
  const track = s("svg", { viewBox: "0 0 720 8", width: "100%", height: 8, preserveAspectRatio: "none" });
  const T0 = DATA.time_range_s[0], T1 = DATA.time_range_s[1] > T0 ? DATA.time_range_s[1] : T0 + 1;
  for (const p of PHASES) track.append(s("rect", { x: (p.start_s - T0) / (T1 - T0) * 720, y: 0, width: Math.max(0.5, (p.end_s - p.start_s) / (T1 - T0) * 720), height: 8, fill: PHASE_INK[p.phase] || "#999", opacity: 0.55 }));
  const left = h("div", {}, svg, h("div", { class: "controls" }, play, speed, h("label", { text: "frame " }), h("span", { id: "anim-frame" })), track, slider);
  const legend = h("div", { class: "legend-row" },
    h("span", {}, h("span", { class: "swatch", style: "background:" + FINGER[0].ink }), "left"),
    h("span", {}, h("span", { class: "swatch", style: "background:" + FINGER[1].ink }), "right"),
    h("span", {}, h("span", { class: "swatch", style: "background:#e9e9e6;border:1px solid #333" }), "object"),
    SCENE.planner_model ? h("span", {}, h("span", { class: "swatch", style: "border:1.5px dashed #6b3fa0" }), "planner's model at the estimated pose") : null,
    h("span", {}, "arrows: normal force, 20 mm per N · small dots: contacts so far, on the object"));
  host.append(h("div", { class: "anim-wrap" }, left, h("div", {}, tlabel, info, legend)));

  const trace = DATA.contact_trace_O || [];
  let current = 0;
  function show(i) {
    i = Math.max(0, Math.min(FRAMES.length - 1, i | 0));
    current = i;
    const fr = FRAMES[i];
    dyn.replaceChildren();
    drawObject(dyn, fr, view, "anim");
    if (SCENE.planner_model && fr.est && fr.est.every(finite)) {
      const m = SCENE.planner_model, style = { fill: "none", stroke: "#6b3fa0", "stroke-width": 1.3, "stroke-dasharray": "6 4", class: "model" };
      if (m.shape === "box" || m.shape === "ellipse") {
        // the outline in the model's frame, turned by the estimated orientation
        const hx = m.size_m[0] / 2, hy = m.size_m[1] / 2, c = Math.cos(fr.est[2]), sn = Math.sin(fr.est[2]);
        const local = m.shape === "box" ? [[hx, hy], [-hx, hy], [-hx, -hy], [hx, -hy]]
          : Array.from({ length: 72 }, (_, k) => [hx * Math.cos(k * Math.PI / 36), hy * Math.sin(k * Math.PI / 36)]);
        const d = local.map(([x, y], k) => (k ? "L" : "M") + view.X(fr.est[0] + c * x - sn * y).toFixed(1) + " " + view.Y(fr.est[1] + sn * x + c * y).toFixed(1)).join("") + "Z";
        dyn.append(s("path", Object.assign({ d }, style)));
      } else {
        dyn.append(s("circle", Object.assign({ cx: view.X(fr.est[0]), cy: view.Y(fr.est[1]), r: m.radius_m * view.k }, style)));
      }
    }
    // the contacts so far, carried with the object
    if (SCENE.object.contour_O && fr.obj.every(finite)) {
      const c = Math.cos(fr.obj[2]), sn = Math.sin(fr.obj[2]);
      for (let f = 0; f < 2; f++) {
        let d = "";
        for (let k = 0; k <= i && k < trace.length; k++) {
          const p = trace[k] && trace[k][f];
          if (!p) continue;
          d += "M" + view.X(fr.obj[0] + c * p[0] - sn * p[1]).toFixed(1) + " " + view.Y(fr.obj[1] + sn * p[0] + c * p[1]).toFixed(1) + "l0.01 0";
        }
        if (d) dyn.append(s("path", { d, stroke: FINGER[f].ink, "stroke-width": 2.6, "stroke-linecap": "round", opacity: 0.55, fill: "none", class: "trace" }));
      }
    }
    drawHand(dyn, fr, view, "anim");
    drawContacts(dyn, fr, view, "end", true);
    slider.value = i;
    const p = phaseAt(fr.t);
    tlabel.textContent = "t = " + fr.t.toFixed(3) + " s";
    byId("anim-frame").textContent = (i + 1) + " / " + FRAMES.length;
    const rows = [["phase", p ? phaseLabel(p.phase) + " (#" + p.index + ")" : "–"],
      ["object rotation", fmt((fr.obj[2] - FRAMES[0].obj[2]) * 180 / Math.PI, 3) + "°"],
      ["object position", fmt(fr.obj[0] * 1e3, 3) + ", " + fmt(fr.obj[1] * 1e3, 3) + " mm"]];
    for (let f = 0; f < 2; f++) rows.push([FINGER[f].name + " tip normal force", fmt(fr.fingers[f].fn, 3) + " N" + (fr.fingers[f].c ? "" : " (no tip contact)")]);
    rows.push(["palm contact", fr.palm_c ? "yes" : "no"]);
    info.replaceChildren(h("table", {}, rows.map((r) => h("tr", {}, h("td", { text: r[0] }), h("td", { text: r[1] })))));
    for (const hook of cursorHooks) hook(fr.t);
  }
  slider.addEventListener("input", () => show(Number(slider.value)));
  // play: advances in simulated time at the chosen multiple of real time (a timer rather than
  // requestAnimationFrame, which headless browsers run only now and then)
  let playing = false, last = 0, simT = 0;
  function tick() {
    if (!playing) return;
    const now = performance.now();
    const dt = Math.min(0.1, (now - last) / 1000);
    last = now;
    simT += dt * Number(speed.value);
    let i = current;
    while (i + 1 < FRAMES.length && FRAMES[i + 1].t <= simT) i++;
    if (i !== current) show(i);
    if (current >= FRAMES.length - 1) { setPlaying(false); return; }
    setTimeout(tick, 33);
  }
  function setPlaying(on) {
    playing = on;
    play.textContent = on ? "❚❚ pause" : "▶ play";
    if (on) {
      if (current >= FRAMES.length - 1) show(0);
      simT = FRAMES[current].t;
      last = performance.now();
      setTimeout(tick, 33);
    }
  }
  play.addEventListener("click", () => setPlaying(!playing));
  seekAnimation = (t) => {
    let i = 0;
    while (i + 1 < FRAMES.length && FRAMES[i + 1].t <= t) i++;
    show(i);
  };
  show(0);
}

// ---- Fig. 4: time plots --------------------------------------------------------------------------
function plots() {
  const host = byId("plots");
  if (!DATA.plots.length) { host.append(h("p", { class: "note", text: "No time series to plot." })); return; }
  const bands = phaseBands();
  for (const p of DATA.plots) {
    const series = p.series.map((se) => {
      const c = SERIES_COLOURS[se.finger !== undefined ? se.finger : 3];
      return { name: se.name, t: se.t, y: se.y, colour: c, dash: se.style === "dashed" ? "6 3" : se.style === "dotted" ? "2 3" : null,
        width: se.style === "light" ? 1 : 1.6, opacity: se.style === "light" ? 0.45 : null };
    });
    const marks = (p.marks || []).map((mk) => ({ t: mk.t, kind: mk.kind, colour: FINGER[mk.finger] ? FINGER[mk.finger].ink : "#333" }));
    const plot = linePlot({ title: p.title, xlabel: "time [s]", ylabel: p.ylabel, series, bands, hlines: p.hlines, marks, xrange: DATA.time_range_s,
      onpick: (t) => { if (seekAnimation) seekAnimation(t); } });
    cursorHooks.push(plot.setCursor);
    const box = h("div", { class: "plot", id: "plot-" + p.id, "data-plot": p.id }, plot.svg);
    if (marks.length) {
      const n = (k) => marks.filter((mk) => mk.kind === k).length;
      box.append(h("div", { class: "legend-row" }, h("span", { text: "stick-slip: ▼ detected from the force (" + n("detected") + ") · | true slip onset of the world's friction model (" + n("true") + "); colour: the finger" })));
    }
    host.append(box);
  }
  if (PHASES.length) host.after(h("div", { class: "legend-row" }, ["phase1", "phase2", "phase3"].map((k) =>
    h("span", {}, h("span", { class: "swatch", style: "background:" + PHASE_FILL[k] + ";border:1px solid " + PHASE_INK[k] }), phaseLabel(k)))));
}

// ---- tactile images ------------------------------------------------------------------------------
function tactileImage(arr, frame, cell, vmax, withAxes) {
  const R = arr.rows, C = arr.cols, pad = withAxes ? 18 : 1;
  const W = C * cell + 2 * pad, H = R * cell + 2 * pad;
  const svg = s("svg", { viewBox: "0 0 " + W + " " + H, width: W, height: H, class: "tactile-image" });
  for (let r = 0; r < R; r++) for (let c = 0; c < C; c++) {
    const v = frame.p[r * C + c];
    // v (rows) points out of the hand plane: row 0 drawn at the bottom
    svg.append(s("rect", { x: pad + c * cell, y: pad + (R - 1 - r) * cell, width: cell, height: cell, fill: ramp(finite(v) ? Math.max(0, v) / vmax : NaN), stroke: "#ffffff22" }));
  }
  svg.append(s("rect", { x: pad, y: pad, width: C * cell, height: R * cell, fill: "none", stroke: "#777" }));
  if (frame.in_contact && finite(frame.centroid_u_m) && arr.pitch_m > 0) {
    const cx = pad + (frame.centroid_u_m / arr.pitch_m + C / 2) * cell;
    const cy = pad + (R / 2 - (finite(frame.centroid_v_m) ? frame.centroid_v_m : 0) / arr.pitch_m) * cell;
    const a = Math.min(5, 0.45 * cell);
    svg.append(s("path", { d: "M" + (cx - a) + " " + cy + "h" + 2 * a + "M" + cx + " " + (cy - a) + "v" + 2 * a, stroke: "#e0115f", "stroke-width": cell > 12 ? 1.8 : 1.2, class: "centroid" }));
  }
  if (withAxes) {
    svg.append(s("text", { x: pad + C * cell / 2, y: H - 4, "text-anchor": "middle", "font-size": 10, fill: "#444", text: "u across the pad →" }));
    svg.append(s("text", { x: 11, y: pad + R * cell / 2, "text-anchor": "middle", "font-size": 10, fill: "#444", transform: "rotate(-90 11 " + (pad + R * cell / 2) + ")", text: "v (out of plane) →" }));
  }
  return svg;
}
let tactileFollow = null;
function tactile() {
  const host = byId("tactile");
  const arrays = DATA.tactile;
  if (!arrays || !arrays.length || !arrays[0].frames.length) { host.append(h("p", { class: "note", text: "No tactile sensor in this run (no tactile.npy or tactile.csv)." })); return; }
  host.append(h("p", { class: "caption", text: "Pressure over each fingertip array, as in the snapshots of Fig. 4: a strip of frames while the pad touches, then any frame. Cross: the measured centroid. Colour: pressure, one scale per array." }));
  const vmaxOf = (a) => { let m = 0; for (const fr of a.frames) for (const v of fr.p) if (finite(v) && v > m) m = v; return m > 0 ? m : 1; };
  const label = (a) => FINGER[a.finger] ? FINGER[a.finger].name + " fingertip" : "finger " + a.finger;
  for (const a of arrays) {
    const vmax = vmaxOf(a);
    let cand = a.frames.filter((f) => f.in_contact);
    if (cand.length < 2) cand = a.frames;
    const n = Math.min(8, cand.length), picks = [];
    for (let k = 0; k < n; k++) picks.push(cand[Math.round(k * (cand.length - 1) / Math.max(1, n - 1))]);
    host.append(h("h3", { style: "color:" + (FINGER[a.finger] ? FINGER[a.finger].ink : "#333"), text: label(a) + " (sensor " + a.sensor + ", " + a.rows + "×" + a.cols + ", pitch " + fmt(a.pitch_m * 1e3, 3) + " mm)" }));
    host.append(h("div", { class: "tactile-row" }, picks.map((fr) => h("figure", {}, tactileImage(a, fr, 9, vmax, false),
      h("figcaption", { text: fr.t.toFixed(2) + " s · " + fmt(fr.force_N, 2) + " N" }))), colourBar(0, vmax / 1e3, "kPa", 72)));
  }
  // the frame picker: one slider over the frames of the first array, the others at the nearest time
  const base = arrays[0].frames;
  const slider = h("input", { type: "range", id: "tactile-slider", min: 0, max: base.length - 1, step: 1, value: 0, "aria-label": "tactile frame" });
  const follow = h("input", { type: "checkbox", id: "tactile-follow", checked: true });
  const big = h("div", { class: "tactile-big", id: "tactile-big" });
  const tl = h("div", { class: "anim-info" });
  host.append(h("h3", { text: "Frame picker" }), h("div", { class: "controls" }, h("label", {}, follow, " follow the animation's time")), slider, tl, big);
  function show(i) {
    const t = base[i].t;
    big.replaceChildren();
    for (const a of arrays) {
      let k = 0;
      while (k + 1 < a.frames.length && Math.abs(a.frames[k + 1].t - t) <= Math.abs(a.frames[k].t - t)) k++;
      const fr = a.frames[k], vmax = vmaxOf(a);
      big.append(h("figure", {}, h("div", { class: "ph", style: "color:" + (FINGER[a.finger] ? FINGER[a.finger].ink : "#333"), text: label(a) }),
        h("div", { style: "display:flex;gap:6px;align-items:flex-start" }, tactileImage(a, fr, 24, vmax, true), colourBar(0, vmax / 1e3, "kPa", 192)),
        h("figcaption", { text: "t = " + fr.t.toFixed(3) + " s · " + (fr.in_contact ? "in contact" : "no contact") + " · total " + fmt(fr.force_N, 3) + " N" + (finite(fr.centroid_u_m) ? " · centroid u = " + fmt(fr.centroid_u_m * 1e3, 3) + " mm" : "") })));
    }
    slider.value = i;
    tl.textContent = "frame " + (i + 1) + " of " + base.length;
  }
  slider.addEventListener("input", () => { follow.checked = false; show(Number(slider.value)); });
  tactileFollow = (t) => {
    if (!follow.checked) return;
    let i = 0;
    while (i + 1 < base.length && base[i + 1].t <= t) i++;
    show(i);
  };
  cursorHooks.push((t) => tactileFollow(t));
  const firstContact = base.findIndex((f) => f.in_contact);
  show(Math.max(0, firstContact));
}

// ---- curvature profile and features ---------------------------------------------------------
function curvature() {
  const host = byId("curvature");
  const truth = DATA.truth, model = DATA.model;
  if (!model) host.append(h("p", { class: "note", id: "model-absent", text: "Object model: not estimated in this run (no object_model.json). The true curvature profile is shown for reference." }));
  else if (model.error) host.append(h("p", { class: "note", text: "object_model.json could not be read: " + model.error }));
  if (!truth) { host.append(h("p", { class: "note", text: "No ground truth for this object." })); return; }
  const row = h("div", { class: "plots" });
  host.append(row);
  const series = [{ name: "true", t: truth.s_m.map((v) => v * 1e3), y: truth.kappa_1_m, colour: "#222", width: 1.4 }];
  const est = model && model.curvature ? model.curvature : [];
  let lo = 0, hi = 0;
  const sorted = truth.kappa_1_m.filter(finite).map(Math.abs).sort((a, b) => a - b);
  const typical = sorted.length ? sorted[Math.floor(0.8 * (sorted.length - 1))] : 1;
  hi = Math.max(typical * 2.2, 1);
  lo = Math.min(0, ...truth.kappa_1_m.filter((v) => finite(v) && v > -typical * 2.2));
  if (est.length) {
    const bt = [], by = [];
    for (const e of est) {
      if (finite(e.sigma_1_m)) { bt.push(e.s_m * 1e3, e.s_m * 1e3, null); by.push(e.kappa_1_m - e.sigma_1_m, e.kappa_1_m + e.sigma_1_m, null); }
      hi = Math.max(hi, e.kappa_1_m + (finite(e.sigma_1_m) ? e.sigma_1_m : 0));
      lo = Math.min(lo, e.kappa_1_m - (finite(e.sigma_1_m) ? e.sigma_1_m : 0));
    }
    series.push({ name: "estimated ± σ", t: est.map((e) => e.s_m * 1e3), y: est.map((e) => e.kappa_1_m), colour: "#0b63b0", width: 1.2, markers: true });
    if (bt.length) series.push({ name: "σ", t: bt, y: by, colour: "#0b63b0", width: 1, opacity: 0.6, legend: false });
  }
  // true features: a surface feature (its roots and tops) as one shaded span, corners as lines
  const vlines = [], bands = [], groups = {};
  truth.features.forEach((f, i) => {
    if (f.source >= 0) (groups[f.source] = groups[f.source] || []).push(f);
    else vlines.push({ x: f.s_m * 1e3, label: f.label, colour: "#999", row: i % 2 });
  });
  for (const g of Object.values(groups)) {
    const a = Math.min(...g.map((f) => f.s_m)), b = Math.max(...g.map((f) => f.s_m));
    bands.push({ x0: a * 1e3, x1: b * 1e3, fill: "#ececec", ink: "#555", label: g[0].label.split("_")[0] + " (true)" });
  }
  if (model && model.features) for (const f of model.features) if (finite(f.s_m)) vlines.push({ x: f.s_m * 1e3, label: "▼ " + f.type + " (detected)", colour: "#0b63b0", dash: "1 0", row: 2 });
  const span = hi - lo;
  const plot = linePlot({ title: "Curvature along the contour", xlabel: "arc length s from the contour's start [mm]", ylabel: "curvature κ [1/m]",
    series, vlines, bands, xrange: [0, truth.perimeter_m * 1e3], yrange: [lo - 0.08 * span, hi + 0.12 * span], width: 700 });
  row.append(h("div", { class: "plot", id: "plot-curvature" }, plot.svg));
  // the shape: true contour and the reconstruction, in the object frame
  const W = 340, Hh = 300, pts = (SCENE && SCENE.object.contour_O) || [];
  let r = 0;
  for (const p of pts) r = Math.max(r, Math.abs(p[0]), Math.abs(p[1]));
  if (model && model.contour_O) for (const p of model.contour_O) r = Math.max(r, Math.abs(p[0]), Math.abs(p[1]));
  r = (r || 0.02) * 1.15;
  const k = (Hh - 40) / (2 * r), X = (x) => W / 2 + x * k, Y = (y) => 20 + (Hh - 40) / 2 - y * k;
  const svg = s("svg", { viewBox: "0 0 " + W + " " + Hh, width: W, height: Hh, id: "shape-svg" });
  svg.append(s("text", { x: 6, y: 14, "font-size": 13, "font-weight": 600, text: "Contour in the object frame" }));
  const v = { X, Y };
  if (pts.length) svg.append(s("path", { d: polyD(pts, v), fill: "#f1f1ee", stroke: "#222", "stroke-width": 1.4 }));
  if (model && model.contour_O && model.contour_O.length > 1)
    svg.append(s("path", { d: polyD(model.contour_O, v).replace(/Z$/, ""), fill: "none", stroke: "#0b63b0", "stroke-width": 1.6, "stroke-dasharray": "5 3" }));
  // where each fingertip touched the object over the run (contacts carried into O)
  for (let f = 0; f < 2; f++) {
    let d = "";
    for (const c of DATA.contact_trace_O || []) if (c && c[f]) d += "M" + X(c[f][0]).toFixed(1) + " " + Y(c[f][1]).toFixed(1) + "l0.01 0";
    if (d) svg.append(s("path", { d, stroke: FINGER[f].ink, "stroke-width": 3.2, "stroke-linecap": "round", opacity: 0.6, fill: "none", class: "touched" }));
  }
  for (const f of truth.features) svg.append(s("circle", { cx: X(f.p_O[0]), cy: Y(f.p_O[1]), r: 2.5, fill: "#999" }));
  if (model && model.features) for (const f of model.features) if (f.p_O)
    svg.append(s("path", { d: "M" + X(f.p_O[0]) + " " + (Y(f.p_O[1]) + 4) + "l-5 -9h10z", fill: "#0b63b0" }));
  svg.append(s("line", { x1: 10, x2: 10 + 0.01 * k, y1: Hh - 10, y2: Hh - 10, stroke: "#333", "stroke-width": 2 }));
  svg.append(s("text", { x: 10 + 0.005 * k, y: Hh - 14, "text-anchor": "middle", "font-size": 10, text: "10 mm" }));
  row.append(h("div", {}, svg, h("div", { class: "legend-row" }, h("span", {}, h("span", { class: "swatch", style: "background:#f1f1ee;border:1px solid #222" }), "true"),
    h("span", {}, h("span", { class: "swatch", style: "border:1.5px dashed #0b63b0" }), "reconstructed"), h("span", {}, "● true features · ▼ detected"),
    h("span", {}, "dots: touched by the left / right tip"))));
  if (model && !model.error) {
    const rowsT = [];
    if (model.features) for (const f of model.features) rowsT.push(["feature " + f.type, "s = " + fmt(f.s_m * 1e3, 4) + " mm" + (finite(f.height_m) ? " · height " + fmt(f.height_m * 1e3, 3) + " mm" : "") + (finite(f.width_m) ? " · width " + fmt(f.width_m * 1e3, 3) + " mm" : "")]);
    if (!model.features) rowsT.push(["features", "not estimated"]);
    const trueMu = { mu_k: SCENE && SCENE.object.friction_kinetic, mu_s: SCENE && SCENE.object.friction_static };
    if (model.friction) for (const [k2, v2] of Object.entries(model.friction))
      rowsT.push(["friction " + k2, fmt(v2, 3) + (finite(trueMu[k2]) ? " (true " + fmt(trueMu[k2], 3) + ")" : "")]);
    else rowsT.push(["friction", "not estimated"]);
    if (!model.curvature) rowsT.push(["curvature", "not estimated"]);
    for (const [k2, v2] of Object.entries(model.info || {})) rowsT.push([k2, typeof v2 === "number" ? fmt(v2) : String(v2)]);
    host.append(h("h3", { text: "Object model" }), h("table", { id: "model-table" }, rowsT.map((r2) => h("tr", {}, h("td", { text: r2[0] }), h("td", { text: r2[1] })))));
  }
}

// ---- events --------------------------------------------------------------------------------------
function events() {
  const host = byId("events");
  const ev = DATA.events || [];
  if (!ev.length) { host.append(h("p", { class: "note", text: "No events recorded." })); return; }
  const detail = (e) => {
    if (e.event === "phase_transition") return (e.from || "") + " → " + (e.to || "") + (e.reason ? ": " + e.reason : "") + (e.bypass ? " (bypass)" : "") +
      (finite(e.hold_margin_deg) ? " · hold margin " + fmt(e.hold_margin_deg, 3) + "°" : "") + (finite(e.next_grasp_margin_deg) ? " · next " + fmt(e.next_grasp_margin_deg, 3) + "°" : "");
    if (e.event === "slip_onset_true")
      return e.finger + " pad broke loose (world friction state, ground truth)" +
        (finite(e.stick_before_s) ? " · after a stick of " + fmt(e.stick_before_s * 1e3, 3) + " ms" : " · from rest") +
        (e.stick_slip ? " · stick-slip" : "") + (finite(e.feature_distance_m) ? " · " + fmt(e.feature_distance_m * 1e3, 3) + " mm from a feature" : "");
    if (e.event === "stick_slip")
      return e.finger + " finger · force drop " + fmt(Math.abs(e.drop_N), 3) + " N" +
        (finite(e.frequency_Hz) ? " · " + fmt(e.frequency_Hz, 3) + " Hz" : "") + (finite(e.normal_N) ? " · normal " + fmt(e.normal_N, 3) + " N" : "");
    if (e.finger) return e.finger + " finger";
    return [e.status, e.reason, e.detail].filter((x) => x).join(": ");
  };
  const table = sortableTable([
    { name: "t [s]", key: (e) => e.t_s, numeric: true, render: (e) => fmt(e.t_s, 5) },
    { name: "event", key: (e) => e.event },
    { name: "detail", key: detail, render: detail },
  ], ev, {});
  host.append(h("div", { class: "scroll" }, table));
}

// ---- the page ------------------------------------------------------------------------------------
function section(fn) {
  try { fn(); } catch (e) { ERRORS.push(fn.name + ": " + e.message); throw e; }
}
section(cards);
section(phasePanels);
section(animation);
section(plots);
section(tactile);
section(curvature);
section(events);

if (selftestRequested()) {
  const checks = [];
  const panels = document.querySelectorAll("#phase-panels .phase-panel").length;
  const expected = FRAMES.length && SCENE ? Math.min(MAX_PANELS, Math.max(1, PHASES.length)) : 0;
  checks.push({ name: "phase panels " + panels + " (expected " + expected + ")", ok: panels === expected });
  const plotsDrawn = [...document.querySelectorAll("#plots .plot")];
  const drawnSeries = plotsDrawn.filter((p) => [...p.querySelectorAll("path.series")].some((x) => (x.getAttribute("d") || "").split("L").length > 2)).length;
  checks.push({ name: "plots " + plotsDrawn.length + " with lines " + drawnSeries + " (expected " + DATA.plots.length + ")", ok: plotsDrawn.length === DATA.plots.length && drawnSeries === DATA.plots.length });
  const marksListed = DATA.plots.reduce((a, p) => a + (p.marks ? p.marks.length : 0), 0);
  const marksDrawn = document.querySelectorAll("#plots .mark-detected, #plots .mark-true").length;
  checks.push({ name: "stick-slip marks " + marksDrawn + " (listed " + marksListed + ")", ok: marksDrawn === marksListed });
  const slider = byId("anim-slider");
  const fingerD = () => [...document.querySelectorAll("#anim-dynamic path.finger")].map((p) => p.getAttribute("d")).join("|");
  const objectD = () => { const o = document.querySelector("#anim-dynamic path.object"); return o ? o.getAttribute("d") : ""; };
  if (slider) {
    slider.value = 0; slider.dispatchEvent(new Event("input"));
    const f0 = fingerD(), o0 = objectD(), t0 = byId("anim-time").textContent;
    slider.value = slider.max; slider.dispatchEvent(new Event("input"));
    const f1 = fingerD(), o1 = objectD(), t1 = byId("anim-time").textContent;
    checks.push({ name: "slider moves the fingers (" + f0.length + " chars of outline, " + t0 + " -> " + t1 + ")", ok: f0.length > 0 && f0 !== f1 && t0 !== t1 });
    checks.push({ name: "slider redraws the object", ok: o0.length > 0 && o1.length > 0 });
    const cursorsMoved = [...document.querySelectorAll("#plots line.cursor")].filter((c) => Number(c.getAttribute("opacity")) > 0).length;
    checks.push({ name: "time cursor on " + cursorsMoved + " plots", ok: cursorsMoved === DATA.plots.length });
    if (DATA.tactile && DATA.tactile.length) {
      const ts = byId("tactile-slider"), img = () => [...document.querySelectorAll("#tactile-big rect")].map((r) => r.getAttribute("fill")).join();
      ts.value = 0; ts.dispatchEvent(new Event("input"));
      const a = img();
      ts.value = ts.max; ts.dispatchEvent(new Event("input"));
      checks.push({ name: "tactile frame picker changes the image", ok: a.length > 0 && a !== img() });
    }
    // play: the slider must advance by itself
    slider.value = 0; slider.dispatchEvent(new Event("input"));
    byId("anim-speed").value = "5";
    byId("anim-play").click();
    setTimeout(() => {
      const v = Number(slider.value);
      if (v > 0 && byId("anim-play").textContent.includes("pause")) byId("anim-play").click();
      checks.push({ name: "play advances the slider to frame " + v, ok: v > 0 });
      finishSelftest(checks);
    }, 1500);
  } else {
    checks.push({ name: "animation slider present", ok: false });
    finishSelftest(checks);
  }
}
)JS"
