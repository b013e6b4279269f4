// The sketch page: draw the route on the canvas, read it live through sketch_server (which asks
// ril_interpreter_node's convert_sketch service), send it to the interpreter. Plain JS, no
// libraries, no network but the page's own server.
"use strict";
(function () {
  // The robot's image, in canvas pixels: the origin of the sketch (x right, y up the page).
  const ORIGIN = { x: 480, y: 600 };
  const PICK = 22;  // px: how near a press must be to the path or to a landmark
  const CLASS_COLOUR = { Shape: "#7b5ea7", Color: "#2e8b57", Symbol: "#d2691e", Texture: "#8a8a8a" };

  const canvas = document.getElementById("canvas");
  const ctx = canvas.getContext("2d");
  const el = (id) => document.getElementById(id);

  let lexicon = { landmarks: [], junction: "CrossRoads", route_topic: "/ril/route" };
  let sketch = emptySketch();
  const history = [];
  let drag = null;
  let seq = 0;
  let counter = 0;

  function emptySketch() {
    return { sketch: 1, robot: { at: [0, 0], heading: 90 }, landmarks: [], moves: [], junctions: [],
             notifies: [], stop: null };
  }

  // ---- geometry (sketch coordinates unless named canvas)
  const toSketch = (p) => [Math.round(p.x - ORIGIN.x), Math.round(ORIGIN.y - p.y)];
  const toCanvas = (q) => ({ x: ORIGIN.x + q[0], y: ORIGIN.y - q[1] });
  const dist = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1]);

  function pathPoints() {
    const pts = [sketch.robot.at];
    for (const m of sketch.moves) for (let k = 1; k < m.points.length; ++k) pts.push(m.points[k]);
    return pts;
  }
  const pathEnd = () => { const p = pathPoints(); return p[p.length - 1]; };

  // The nearest point of the path (or the robot, before any move) to a sketch point.
  function nearestOnPath(q) {
    const pts = pathPoints();
    let best = { point: pts[0], dist: dist(q, pts[0]) };
    for (let i = 1; i < pts.length; ++i) {
      const a = pts[i - 1], b = pts[i];
      const len2 = (b[0] - a[0]) ** 2 + (b[1] - a[1]) ** 2;
      let t = len2 > 0 ? ((q[0] - a[0]) * (b[0] - a[0]) + (q[1] - a[1]) * (b[1] - a[1])) / len2 : 0;
      t = Math.max(0, Math.min(1, t));
      const p = [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])];
      const d = dist(q, p);
      if (d < best.dist) best = { point: [Math.round(p[0]), Math.round(p[1])], dist: d };
    }
    return best;
  }

  function landmarkNear(q) {
    let best = null, bestD = PICK;
    for (const lm of sketch.landmarks) {
      const d = dist(q, lm.at);
      if (d <= bestD) { best = lm; bestD = d; }
    }
    return best;
  }

  const classOf = (name) => {
    const e = lexicon.landmarks.find((l) => l.name === name);
    return e ? e.class : "";
  };

  // ---- editing
  function commit(change) {
    history.push(JSON.stringify(sketch));
    change();
    changed();
  }

  function serialise() {
    const out = Object.assign({}, sketch);
    if (!out.stop) delete out.stop;
    return out;
  }

  function changed() {
    draw();
    el("json").value = JSON.stringify(serialise(), null, 1);
    convert();
  }

  const tool = () => document.querySelector("input[name=tool]:checked").value;
  const hint = (text) => { el("hint").textContent = text; };
  const nextId = (prefix) => prefix + (++counter);

  function eventPoint(e) {
    // Canvas pixels: the bounding box includes the border, the drawing does not.
    const r = canvas.getBoundingClientRect();
    const w = r.width - 2 * canvas.clientLeft, h = r.height - 2 * canvas.clientTop;
    return { x: (e.clientX - r.left - canvas.clientLeft) * (canvas.width / w),
             y: (e.clientY - r.top - canvas.clientTop) * (canvas.height / h) };
  }

  canvas.addEventListener("mousedown", (e) => {
    e.preventDefault();
    const p = eventPoint(e), q = toSketch(p);
    const t = tool();
    if (t === "move") {
      drag = { tool: t, start: toCanvas(pathEnd()), now: p };
    } else if (t === "notify") {
      const on = nearestOnPath(q);
      if (on.dist > PICK) { hint("Press on the path (or the robot), then drag to a landmark."); return; }
      drag = { tool: t, start: toCanvas(on.point), from: on.point, now: p };
    } else if (t === "stop") {
      drag = { tool: t, start: toCanvas(pathEnd()), now: p };
    } else {
      drag = { tool: t, start: p, now: p };
    }
    draw();
  });

  canvas.addEventListener("mousemove", (e) => {
    if (!drag) return;
    drag.now = eventPoint(e);
    draw();
  });

  canvas.addEventListener("mouseup", (e) => {
    if (!drag) return;
    const d = drag;
    drag = null;
    const p = eventPoint(e), q = toSketch(p);
    if (d.tool === "move") {
      const from = pathEnd();
      if (dist(from, q) < 6) { draw(); hint("Drag from the end of the path to draw a straight line."); return; }
      commit(() => sketch.moves.push({ id: nextId("m"), points: [from, q] }));
      hint("Move " + sketch.moves.length + " drawn.");
    } else if (d.tool === "junction") {
      const on = nearestOnPath(q);
      if (sketch.moves.length === 0 || on.dist > PICK) { draw(); hint("Click on the path to mark a junction."); return; }
      commit(() => sketch.junctions.push({ id: nextId("j"), at: on.point }));
    } else if (d.tool === "landmark") {
      const name = el("landmark-name").value;
      if (!name) return;
      const slug = name.toLowerCase().replace(/[^a-z0-9]+/g, "");
      commit(() => sketch.landmarks.push({ id: nextId(slug), name: name, at: q }));
    } else if (d.tool === "notify") {
      const lm = landmarkNear(q);
      if (!lm) { draw(); hint("Release the notify line on a landmark."); return; }
      const kind = el("notify-kind").value;
      const n = { id: nextId("n"), from: d.from, landmark: lm.id };
      if (kind !== "auto") n.kind = kind;
      commit(() => sketch.notifies.push(n));
    } else if (d.tool === "stop") {
      const lm = landmarkNear(q);
      if (!lm) { draw(); hint("Drag from the end of the path to the landmark the target is told by."); return; }
      commit(() => {
        if (!sketch.stop) sketch.stop = { id: "target", landmarks: [] };
        if (!sketch.stop.landmarks.includes(lm.id)) sketch.stop.landmarks.push(lm.id);
      });
    }
  });

  canvas.addEventListener("mouseleave", () => { if (drag) { drag = null; draw(); } });

  el("undo").addEventListener("click", () => {
    if (!history.length) return;
    sketch = JSON.parse(history.pop());
    changed();
  });
  el("clear").addEventListener("click", () => commit(() => { sketch = emptySketch(); }));
  el("load").addEventListener("click", () => {
    let doc;
    try { doc = JSON.parse(el("json").value); } catch (err) { hint("Not JSON: " + err.message); return; }
    if (!doc || typeof doc !== "object" || Array.isArray(doc)) { hint("A sketch is a JSON object."); return; }
    commit(() => { sketch = Object.assign(emptySketch(), doc); });
  });

  // ---- drawing, in the style of ril_sketch render
  function line(a, b, colour, width, dashed) {
    ctx.beginPath();
    ctx.setLineDash(dashed ? [3 * width + 4, 2 * width + 4] : []);
    ctx.strokeStyle = colour;
    ctx.lineWidth = width;
    ctx.moveTo(a.x, a.y);
    ctx.lineTo(b.x, b.y);
    ctx.stroke();
    ctx.setLineDash([]);
  }

  function polygon(pts, fill, stroke) {
    ctx.beginPath();
    ctx.moveTo(pts[0][0], pts[0][1]);
    for (const p of pts.slice(1)) ctx.lineTo(p[0], p[1]);
    ctx.closePath();
    ctx.fillStyle = fill;
    ctx.fill();
    ctx.strokeStyle = stroke;
    ctx.lineWidth = 1.5;
    ctx.stroke();
  }

  function label(text, x, y, colour, bold) {
    ctx.font = (bold ? "bold " : "") + "12px 'DejaVu Sans', sans-serif";
    ctx.fillStyle = colour;
    ctx.textAlign = "center";
    ctx.fillText(text, x, y);
  }

  function junction(c) {
    const r = 8;
    polygon([[c.x - r, c.y - r], [c.x + r, c.y - r], [c.x + r, c.y + r], [c.x - r, c.y + r]], "#f2d64b", "#444");
    line({ x: c.x - r, y: c.y }, { x: c.x + r, y: c.y }, "#444", 1.5, false);
    line({ x: c.x, y: c.y - r }, { x: c.x, y: c.y + r }, "#444", 1.5, false);
  }

  function icon(lm) {
    const c = toCanvas(lm.at), r = 13;
    const cls = classOf(lm.name);
    const fill = CLASS_COLOUR[cls] || "#cc0000";
    if (cls === "Shape") {
      polygon([[c.x - r, c.y + r], [c.x - r, c.y - r * 0.2], [c.x, c.y - r], [c.x + r, c.y - r * 0.2], [c.x + r, c.y + r]], fill, "#222");
    } else if (cls === "Color") {
      ctx.beginPath();
      ctx.arc(c.x, c.y, r, 0, 2 * Math.PI);
      ctx.fillStyle = fill;
      ctx.fill();
      ctx.strokeStyle = "#222";
      ctx.lineWidth = 1.5;
      ctx.stroke();
    } else {
      polygon([[c.x - r, c.y - r], [c.x + r, c.y - r], [c.x + r, c.y + r], [c.x - r, c.y + r]], fill, "#222");
      if (cls === "Symbol") {
        ctx.font = "bold 15px 'DejaVu Sans', sans-serif";
        ctx.fillStyle = "#fff";
        ctx.textAlign = "center";
        ctx.fillText(lm.name.charAt(0), c.x, c.y + 5);
      } else {
        for (const k of [-0.5, 0, 0.5]) line({ x: c.x - r, y: c.y + k * r }, { x: c.x + r, y: c.y + k * r }, "#fff", 1.2, false);
      }
    }
    label(lm.name, c.x, c.y + r + 14, "#111", false);
  }

  function draw() {
    ctx.clearRect(0, 0, canvas.width, canvas.height);
    ctx.fillStyle = "#ffffff";
    ctx.fillRect(0, 0, canvas.width, canvas.height);
    const byId = {};
    for (const lm of sketch.landmarks) byId[lm.id] = lm;
    for (const n of sketch.notifies) {
      const lm = byId[n.landmark];
      if (lm) line(toCanvas(n.from), toCanvas(lm.at), "#3060c0", 2.5, true);
    }
    const end = toCanvas(pathEnd());
    if (sketch.stop) {
      for (const id of sketch.stop.landmarks || []) if (byId[id]) line(end, toCanvas(byId[id].at), "#c03030", 2.5, true);
    }
    const pts = pathPoints().map(toCanvas);
    if (pts.length > 1) {
      ctx.beginPath();
      ctx.strokeStyle = "#111";
      ctx.lineWidth = 6;
      ctx.lineJoin = "round";
      ctx.lineCap = "round";
      ctx.moveTo(pts[0].x, pts[0].y);
      for (const p of pts.slice(1)) ctx.lineTo(p.x, p.y);
      ctx.stroke();
    }
    for (const j of sketch.junctions) junction(toCanvas(j.at));
    for (const n of sketch.notifies) {
      const lm = byId[n.landmark];
      if (lm && lm.name === lexicon.junction) junction(toCanvas(n.from));
    }
    for (const lm of sketch.landmarks) icon(lm);
    // The robot, looking up the page.
    const o = toCanvas(sketch.robot.at);
    ctx.beginPath();
    ctx.arc(o.x, o.y, 15, 0, 2 * Math.PI);
    ctx.fillStyle = "#fff";
    ctx.fill();
    ctx.strokeStyle = "#111";
    ctx.lineWidth = 2;
    ctx.stroke();
    polygon([[o.x, o.y - 13], [o.x - 8, o.y + 8], [o.x + 8, o.y + 8]], "#111", "#111");
    label("robot", o.x, o.y + 30, "#111", true);
    if (sketch.moves.length) {
      line(end, { x: end.x, y: end.y - 30 }, "#c03030", 2.5, false);
      polygon([[end.x, end.y - 30], [end.x + 18, end.y - 24], [end.x, end.y - 18]], "#c03030", "#c03030");
      label("target", end.x + 36, end.y - 12, "#c03030", true);
    }
    if (drag && (drag.tool === "move" || drag.tool === "notify" || drag.tool === "stop")) {
      const colour = drag.tool === "move" ? "#555" : drag.tool === "notify" ? "#3060c0" : "#c03030";
      line(drag.start, drag.now, colour, drag.tool === "move" ? 4 : 2.5, drag.tool !== "move");
    }
  }

  // ---- the live reading
  function status(text, ok) {
    const s = el("status");
    s.textContent = text;
    s.className = ok ? "ok" : "bad";
  }

  function show(reply) {
    el("ril").textContent = reply.ril;
    el("script").textContent = reply.route.script;
    const list = el("diagnostics");
    list.textContent = "";
    for (const d of reply.diagnostics) {
      const li = document.createElement("li");
      li.className = d.severity;
      li.textContent = (d.element ? d.element + ": " : "") + d.severity + ": " + d.message +
                       (d.expected ? " (expected: " + d.expected + ")" : "");
      list.appendChild(li);
    }
    for (const d of reply.route.diagnostics) {
      const li = document.createElement("li");
      li.className = d.severity;
      li.textContent = "RIL " + d.line + ":" + d.column + ": " + d.severity + ": " + d.message;
      list.appendChild(li);
    }
    const sendable = reply.readable && reply.route.executable && reply.ril.length > 0;
    el("send").disabled = !sendable;
    document.body.dataset.readable = String(sendable);
  }

  async function post(what, body) {
    const r = await fetch("api/" + what, { method: "POST", headers: { "Content-Type": "application/json" }, body: body });
    const reply = await r.json();
    if (!r.ok) throw new Error(reply.error || ("HTTP " + r.status));
    return reply;
  }

  async function convert() {
    const mine = ++seq;
    document.body.dataset.converted = "false";
    let reply;
    try {
      reply = await post("convert", JSON.stringify(serialise()));
    } catch (err) {
      if (mine === seq) status("converter: " + err.message, false);
      return;
    }
    if (mine !== seq) return;  // a newer drawing is on its way
    show(reply);
    status(reply.readable ? "" : "the sketch has errors (see the diagnostics)", reply.readable);
    document.body.dataset.converted = "true";
  }

  el("send").addEventListener("click", async () => {
    el("send").disabled = true;
    try {
      const reply = await post("send", JSON.stringify(serialise()));
      show(reply);
      status(reply.sent ? "sent to " + lexicon.route_topic : "not sent: the sketch has errors", reply.sent);
      document.body.dataset.sent = String(reply.sent);
    } catch (err) {
      status("not sent: " + err.message, false);
      el("send").disabled = false;
    }
  });

  async function start() {
    try {
      const r = await fetch("api/lexicon");
      lexicon = await r.json();
    } catch (err) {
      status("cannot read the lexicon: " + err.message, false);
    }
    el("route-topic").textContent = lexicon.route_topic;
    const select = el("landmark-name");
    for (const lm of lexicon.landmarks) {
      const o = document.createElement("option");
      o.value = lm.name;
      o.textContent = lm.name + " (" + lm.class + ")";
      select.appendChild(o);
    }
    hint("Move: drag from anywhere; each line starts at the end of the path.");
    changed();
    document.body.dataset.ready = "true";
  }

  start();
})();
