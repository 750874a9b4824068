// The mission page: a top-down map of the odom frame (x to the right, y up) with the robot,
// obstacle points, local plan and guide path from the bridge; the operator edits waypoints on
// it, publishes /waypoints + /waypoint_speeds and calls the track controller's services.
import { FoxgloveConnection } from "./foxglove.js";
import * as cdr from "./cdr.js";

const TOPICS = {
  odom: "/odom", obstacles: "/obstacle_points", localPlan: "/local_plan", guidePath: "/guide_path",
  waypoints: "/waypoints", speeds: "/waypoint_speeds", status: "/track_controller/status",
};
const SERVICES = { start: "/track_controller/start", stop: "/track_controller/stop", reset: "/track_controller/reset" };
const PICK_RADIUS_PX = 10;
const DRAG_THRESHOLD_PX = 4;
const TRAIL_LENGTH = 2000;

const state = {
  waypoints: [], // [{x, y, speed}] being edited
  published: null, // {poses, speeds} as last seen on the bridge
  dirty: false,
  robot: null, // {x, y, yaw, v, omega, stampNs}
  trail: [],
  obstacles: new Float32Array(0),
  localPlan: [],
  guidePath: [],
  view: { cx: 0, cy: 0, scale: 60 }, // world point at the canvas centre, px per m
  followRobot: true,
  lastReply: null,
  counts: { odom: 0 },
};

// ---- map geometry ----

const canvas = document.getElementById("map");
const ctx = canvas.getContext("2d");

function canvasSize() {
  const r = canvas.getBoundingClientRect();
  return { w: r.width, h: r.height };
}
/// World [m] → canvas CSS pixels.
function worldToCanvas(x, y) {
  const { w, h } = canvasSize();
  return { x: w / 2 + (x - state.view.cx) * state.view.scale, y: h / 2 - (y - state.view.cy) * state.view.scale };
}
function canvasToWorld(px, py) {
  const { w, h } = canvasSize();
  return { x: state.view.cx + (px - w / 2) / state.view.scale, y: state.view.cy - (py - h / 2) / state.view.scale };
}
function waypointAt(px, py) {
  let best = -1;
  let bestD = PICK_RADIUS_PX;
  state.waypoints.forEach((w, i) => {
    const p = worldToCanvas(w.x, w.y);
    const d = Math.hypot(p.x - px, p.y - py);
    if (d <= bestD) { best = i; bestD = d; }
  });
  return best;
}

// ---- drawing ----

function resize() {
  const { w, h } = canvasSize();
  const dpr = window.devicePixelRatio || 1;
  canvas.width = Math.round(w * dpr);
  canvas.height = Math.round(h * dpr);
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
}

function drawGrid(w, h) {
  const s = state.view.scale;
  const step = s > 40 ? 1 : s > 10 ? 5 : 10;
  const a = canvasToWorld(0, h);
  const b = canvasToWorld(w, 0);
  ctx.lineWidth = 1;
  for (let x = Math.floor(a.x / step) * step; x <= b.x; x += step) {
    const p = worldToCanvas(x, 0);
    ctx.strokeStyle = x === 0 ? "#9aa59f" : "#e4e7e3";
    ctx.beginPath(); ctx.moveTo(p.x, 0); ctx.lineTo(p.x, h); ctx.stroke();
  }
  for (let y = Math.floor(a.y / step) * step; y <= b.y; y += step) {
    const p = worldToCanvas(0, y);
    ctx.strokeStyle = y === 0 ? "#9aa59f" : "#e4e7e3";
    ctx.beginPath(); ctx.moveTo(0, p.y); ctx.lineTo(w, p.y); ctx.stroke();
  }
  ctx.fillStyle = "#66706b";
  ctx.font = "11px system-ui";
  ctx.fillText(`grid ${step} m · odom frame`, 8, h - 8);
}

function drawPolyline(points, color, width, dash = []) {
  if (points.length < 2) return;
  ctx.strokeStyle = color;
  ctx.lineWidth = width;
  ctx.setLineDash(dash);
  ctx.beginPath();
  points.forEach((p, i) => {
    const c = worldToCanvas(p.x, p.y);
    if (i === 0) ctx.moveTo(c.x, c.y); else ctx.lineTo(c.x, c.y);
  });
  ctx.stroke();
  ctx.setLineDash([]);
}

function drawRobot(r) {
  const c = worldToCanvas(r.x, r.y);
  const len = Math.max(0.9 * state.view.scale, 12);
  const wid = Math.max(0.7 * state.view.scale, 9);
  ctx.save();
  ctx.translate(c.x, c.y);
  ctx.rotate(-r.yaw);
  ctx.fillStyle = "rgba(47,111,79,0.85)";
  ctx.strokeStyle = "#1d2421";
  ctx.lineWidth = 1.5;
  ctx.fillRect(-len / 2, -wid / 2, len, wid);
  ctx.strokeRect(-len / 2, -wid / 2, len, wid);
  ctx.beginPath();
  ctx.moveTo(len / 2, 0); ctx.lineTo(len / 2 - wid / 2, -wid / 3); ctx.lineTo(len / 2 - wid / 2, wid / 3);
  ctx.closePath();
  ctx.fillStyle = "#fff";
  ctx.fill();
  ctx.restore();
}

function drawWaypoints() {
  drawPolyline(state.waypoints, "#2f6f4f", 1.5, [6, 4]);
  state.waypoints.forEach((w, i) => {
    const c = worldToCanvas(w.x, w.y);
    const stop = w.speed === 0;
    ctx.fillStyle = stop ? "#b3261e" : "#2f6f4f";
    ctx.beginPath();
    if (stop) ctx.rect(c.x - 7, c.y - 7, 14, 14); else ctx.arc(c.x, c.y, 7, 0, 2 * Math.PI);
    ctx.fill();
    ctx.fillStyle = "#fff";
    ctx.font = "bold 10px system-ui";
    ctx.textAlign = "center";
    ctx.textBaseline = "middle";
    ctx.fillText(String(i + 1), c.x, c.y);
    ctx.textAlign = "start";
    ctx.textBaseline = "alphabetic";
  });
}

function drawPublished() {
  if (!state.published) return;
  ctx.strokeStyle = "rgba(29,36,33,0.5)";
  ctx.lineWidth = 1;
  for (const p of state.published.poses) {
    const c = worldToCanvas(p.x, p.y);
    ctx.beginPath(); ctx.arc(c.x, c.y, 11, 0, 2 * Math.PI); ctx.stroke();
  }
}

function draw() {
  const { w, h } = canvasSize();
  if (canvas.width !== Math.round(w * (window.devicePixelRatio || 1))) resize();
  if (state.followRobot && state.robot && !drag) { state.view.cx = state.robot.x; state.view.cy = state.robot.y; }
  ctx.clearRect(0, 0, w, h);
  drawGrid(w, h);
  ctx.fillStyle = "#7a4b2a";
  const pts = state.obstacles;
  for (let i = 0; i + 1 < pts.length; i += 2) {
    const c = worldToCanvas(pts[i], pts[i + 1]);
    ctx.fillRect(c.x - 1.5, c.y - 1.5, 3, 3);
  }
  drawPolyline(state.trail, "rgba(47,111,79,0.35)", 2);
  drawPolyline(state.guidePath, "#8a8f8c", 2, [3, 3]);
  drawPolyline(state.localPlan, "#1f5fbf", 2.5);
  drawPublished();
  drawWaypoints();
  if (state.robot) drawRobot(state.robot);
  showStaleness();
  requestAnimationFrame(draw);
}

/// Odometry older than this is flagged: the robot's localisation or the link is down.
const STALE_ODOM_MS = 1000;
function showStaleness() {
  if (!state.robot) return;
  const age = performance.now() - state.robot.receivedAt;
  const readout = document.getElementById("robot-readout");
  readout.classList.toggle("stale", age > STALE_ODOM_MS);
  if (age > STALE_ODOM_MS) {
    readout.textContent = `robot: no ${TOPICS.odom} for ${(age / 1000).toFixed(0)} s (last at x ${state.robot.x.toFixed(2)}, y ${state.robot.y.toFixed(2)})`;
  }
}

// ---- editing ----

let drag = null; // {kind: "waypoint"|"pan"|"pending", index, startX, startY, moved}

function setDirty(dirty) {
  state.dirty = dirty;
  document.getElementById("dirty").hidden = !dirty;
}

function renderTable() {
  const body = document.querySelector("#waypoints tbody");
  body.replaceChildren();
  state.waypoints.forEach((w, i) => {
    const tr = document.createElement("tr");
    tr.className = w.speed === 0 ? "stop" : "";
    tr.dataset.index = String(i);
    const cell = (text) => { const td = document.createElement("td"); td.textContent = text; return td; };
    const fixed = (v) => (Math.abs(v) < 0.005 ? 0 : v).toFixed(2); // no "-0.00"
    tr.append(cell(String(i + 1)), cell(fixed(w.x)), cell(fixed(w.y)));
    const speedCell = document.createElement("td");
    const input = document.createElement("input");
    input.type = "number"; input.min = "0"; input.max = "2"; input.step = "0.05";
    input.value = String(w.speed);
    input.className = "speed";
    input.setAttribute("aria-label", `speed of waypoint ${i + 1}`);
    input.addEventListener("change", () => {
      const v = Number(input.value);
      if (!Number.isFinite(v) || v < 0) { input.value = String(w.speed); return; }
      w.speed = v;
      setDirty(true);
      renderTable();
    });
    speedCell.append(input);
    const removeCell = document.createElement("td");
    const remove = document.createElement("button");
    remove.className = "remove"; remove.textContent = "✕"; remove.title = "remove";
    remove.addEventListener("click", () => removeWaypoint(i));
    removeCell.append(remove);
    tr.append(speedCell, removeCell);
    body.append(tr);
  });
}

function addWaypoint(x, y) {
  const speed = Number(document.getElementById("default-speed").value);
  state.waypoints.push({ x, y, speed: Number.isFinite(speed) && speed >= 0 ? speed : 0.5 });
  setDirty(true);
  renderTable();
}
function removeWaypoint(i) {
  state.waypoints.splice(i, 1);
  setDirty(true);
  renderTable();
}

function localPoint(e) {
  const r = canvas.getBoundingClientRect();
  return { x: e.clientX - r.left, y: e.clientY - r.top };
}

canvas.addEventListener("pointerdown", (e) => {
  if (e.button !== 0) return;
  const p = localPoint(e);
  const i = waypointAt(p.x, p.y);
  drag = { kind: i >= 0 ? "waypoint" : "pending", index: i, startX: p.x, startY: p.y, view: { ...state.view }, moved: false };
  canvas.setPointerCapture(e.pointerId);
});
canvas.addEventListener("pointermove", (e) => {
  if (!drag) return;
  const p = localPoint(e);
  if (Math.hypot(p.x - drag.startX, p.y - drag.startY) > DRAG_THRESHOLD_PX) drag.moved = true;
  if (!drag.moved) return;
  if (drag.kind === "waypoint") {
    const wpt = canvasToWorld(p.x, p.y);
    Object.assign(state.waypoints[drag.index], { x: wpt.x, y: wpt.y });
    setDirty(true);
  } else {
    drag.kind = "pan";
    state.followRobot = false;
    document.getElementById("follow").checked = false;
    state.view.cx = drag.view.cx - (p.x - drag.startX) / state.view.scale;
    state.view.cy = drag.view.cy + (p.y - drag.startY) / state.view.scale;
  }
});
canvas.addEventListener("pointerup", (e) => {
  if (!drag) return;
  const p = localPoint(e);
  if (drag.kind === "pending" && !drag.moved) {
    const wpt = canvasToWorld(p.x, p.y);
    addWaypoint(wpt.x, wpt.y);
  } else if (drag.kind === "waypoint") {
    renderTable();
  }
  drag = null;
});
canvas.addEventListener("contextmenu", (e) => {
  e.preventDefault();
  const p = localPoint(e);
  const i = waypointAt(p.x, p.y);
  if (i >= 0) removeWaypoint(i);
});
canvas.addEventListener("wheel", (e) => {
  e.preventDefault();
  const p = localPoint(e);
  const before = canvasToWorld(p.x, p.y);
  state.view.scale = Math.min(400, Math.max(2, state.view.scale * Math.exp(-e.deltaY * 0.001)));
  const after = canvasToWorld(p.x, p.y);
  state.view.cx += before.x - after.x;
  state.view.cy += before.y - after.y;
}, { passive: false });
document.getElementById("follow").addEventListener("change", (e) => (state.followRobot = e.target.checked));

// ---- bridge ----

// Same origin: wss:// when the page came over https:// (the bridge with TLS), else ws://.
const url = new URLSearchParams(location.search).get("ws") ??
  `${location.protocol === "https:" ? "wss" : "ws"}://${location.host}`;
const bridge = new FoxgloveConnection(url);

function log(text, level = "info") {
  const li = document.createElement("li");
  li.className = level;
  li.textContent = `${new Date().toLocaleTimeString()} ${text}`;
  const list = document.getElementById("log");
  list.prepend(li);
  while (list.children.length > 100) list.lastChild.remove();
}

function setConnection(ok, text) {
  const badge = document.getElementById("connection");
  badge.textContent = text;
  badge.className = `badge ${ok ? "ok" : "bad"}`;
}

bridge.addEventListener("open", () => setConnection(true, `connected to ${url}`));
bridge.addEventListener("close", () => setConnection(false, "disconnected, retrying…"));
bridge.addEventListener("status", (e) => log(`bridge: ${e.detail.message}`, ["info", "warning", "error"][e.detail.level] ?? "info"));
bridge.addEventListener("advertise", () => {
  if (bridge.channels.has(TOPICS.status)) document.getElementById("controller-state").textContent = "waiting for status…";
});

const safely = (name, f) => (bytes) => {
  try { f(bytes); } catch (err) { log(`cannot decode ${name}: ${err.message}`, "warning"); }
};

bridge.subscribe(TOPICS.odom, safely(TOPICS.odom, (bytes) => {
  const m = cdr.decodeOdometry(bytes);
  const p = m.pose.position;
  state.robot = { x: p.x, y: p.y, yaw: cdr.yawOf(m.pose.orientation), v: m.twist.linear.x, omega: m.twist.angular.z,
    receivedAt: performance.now() };
  state.counts.odom++;
  const last = state.trail[state.trail.length - 1];
  if (!last || Math.hypot(last.x - p.x, last.y - p.y) > 0.05) {
    state.trail.push({ x: p.x, y: p.y });
    if (state.trail.length > TRAIL_LENGTH) state.trail.shift();
  }
  const r = state.robot;
  document.getElementById("robot-readout").textContent =
    `robot: x ${r.x.toFixed(2)} m, y ${r.y.toFixed(2)} m, yaw ${(r.yaw * 180 / Math.PI).toFixed(0)}°, v ${r.v.toFixed(2)} m/s`;
  document.getElementById("motion").textContent = Math.abs(r.v) > 0.02 || Math.abs(r.omega) > 0.02
    ? `moving at ${r.v.toFixed(2)} m/s (from ${TOPICS.odom})` : `at rest (from ${TOPICS.odom})`;
}));
bridge.subscribe(TOPICS.obstacles, safely(TOPICS.obstacles, (bytes) => (state.obstacles = cdr.decodeCloudXY(bytes).points)));
const pathPoints = (bytes) => cdr.decodePath(bytes).poses.map((p) => ({ x: p.position.x, y: p.position.y }));
bridge.subscribe(TOPICS.localPlan, safely(TOPICS.localPlan, (bytes) => (state.localPlan = pathPoints(bytes))));
bridge.subscribe(TOPICS.guidePath, safely(TOPICS.guidePath, (bytes) => (state.guidePath = pathPoints(bytes))));
bridge.subscribe(TOPICS.waypoints, safely(TOPICS.waypoints, (bytes) => {
  const poses = cdr.decodePoseArray(bytes).poses.map((p) => ({ x: p.position.x, y: p.position.y }));
  state.published = { ...(state.published ?? {}), poses };
}));
bridge.subscribe(TOPICS.speeds, safely(TOPICS.speeds, (bytes) => {
  state.published = { poses: [], ...(state.published ?? {}), speeds: cdr.decodeFloat32MultiArray(bytes).data };
}));
// The track controller's state and feasibility report, once it publishes them (docs/bridge.md):
// std_msgs/String with a JSON object {state, target, waypoints, held, feasible, issues: [...]}.
bridge.subscribe(TOPICS.status, safely(TOPICS.status, (bytes) => showControllerStatus(cdr.decodeString(bytes).data)));

function showControllerStatus(text) {
  let s;
  try { s = JSON.parse(text); } catch { document.getElementById("controller-state").textContent = text; return; }
  const target = s.target !== undefined && s.waypoints ? `, target ${s.target + 1} of ${s.waypoints}` : "";
  document.getElementById("controller-state").textContent = `${s.state ?? "?"}${target}${s.held ? ", held (press Start)" : ""}`;
  const f = document.getElementById("feasibility");
  if (s.feasible === undefined) return;
  f.className = s.feasible ? "" : "bad";
  f.replaceChildren();
  if (s.feasible) { f.textContent = "every waypoint is feasible"; return; }
  const ul = document.createElement("ul");
  for (const issue of s.issues ?? []) {
    const li = document.createElement("li");
    li.textContent = `waypoint ${issue.index + 1}: ${issue.reason}${issue.message ? ` – ${issue.message}` : ""}`;
    ul.append(li);
  }
  f.append(ul);
}

// ---- mission and controller commands ----

/// Each waypoint faces the next one (the last keeps the heading of its incoming segment).
function headings(points) {
  return points.map((p, i) => {
    const a = i + 1 < points.length ? p : points[i - 1] ?? p;
    const b = i + 1 < points.length ? points[i + 1] : p;
    return a === b ? 0 : Math.atan2(b.y - a.y, b.x - a.x);
  });
}

function publishMission() {
  if (state.waypoints.length === 0) { log("add at least one waypoint first", "warning"); return; }
  const yaw = headings(state.waypoints);
  try {
    bridge.publish(TOPICS.waypoints, "geometry_msgs/msg/PoseArray",
      cdr.encodePoseArray("odom", state.waypoints.map((w, i) => ({ x: w.x, y: w.y, yaw: yaw[i] }))));
    bridge.publish(TOPICS.speeds, "std_msgs/msg/Float32MultiArray",
      cdr.encodeFloat32MultiArray(state.waypoints.map((w) => w.speed)));
  } catch (err) {
    log(`publish failed: ${err.message}`, "error");
    return;
  }
  setDirty(false);
  log(`published ${state.waypoints.length} waypoints on ${TOPICS.waypoints} + ${TOPICS.speeds}`);
}

async function callTrigger(name) {
  const service = SERVICES[name];
  if (name === "start" && state.dirty) log("the map has edits that are not published: the robot drives the last published mission", "warning");
  const reply = document.getElementById("last-reply");
  try {
    const r = cdr.decodeTriggerResponse(await bridge.call(service, cdr.encodeTriggerRequest()));
    state.lastReply = { service: name, ...r };
    reply.textContent = `${name}: ${r.success ? "ok" : "refused"}${r.message ? ` – ${r.message}` : ""}`;
    log(`${service}: ${r.success ? "ok" : "refused"} ${r.message}`, r.success ? "info" : "warning");
  } catch (err) {
    state.lastReply = { service: name, success: false, message: err.message };
    reply.textContent = `${name}: failed – ${err.message}`;
    log(`${service}: ${err.message}`, "error");
  }
}

document.getElementById("publish").addEventListener("click", publishMission);
document.getElementById("clear").addEventListener("click", () => { state.waypoints = []; setDirty(true); renderTable(); });
for (const name of Object.keys(SERVICES)) {
  document.getElementById(name).addEventListener("click", () => callTrigger(name));
}

// For scripted use (the browser test) and the console: geometry and state, read-only.
window.mission = { worldToCanvas, canvasToWorld, state, bridge };

resize();
window.addEventListener("resize", resize);
requestAnimationFrame(draw);
