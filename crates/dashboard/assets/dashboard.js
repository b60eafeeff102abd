// rtdas driver display: draws what the server computes (crate rtdas-dashboard, view.rs).
// Events on /events: `header` (once), `frame` (a DisplayFrame), `end`.
// Space pauses and resumes drawing (the replay goes on; the newest frame is drawn on resume).
"use strict";

const byId = (id) => document.getElementById(id);
const SVG = "http://www.w3.org/2000/svg";
// The strip's margins in pixels (its size is the element's, so text keeps its shape).
const MARGIN = { left: 54, right: 14, top: 48, bottom: 34 };
const LABEL_CHAR_PX = 9;

const dashboard = {
  header: null,
  latest: null,
  drawn: null,
  paused: false,
  ended: false,
  frames: 0,
  states: {},
  pause() { this.paused = true; byId("status").textContent = "paused"; },
  resume() { this.paused = false; if (this.latest) draw(this.latest); status(); },
};
window.dashboard = dashboard;

function round(value, step) { return Math.round(value / step) * step; }

function formatDistance(metres) {
  if (metres >= 1000) return (metres / 1000).toFixed(1) + " km";
  if (metres >= 100) return round(metres, 10) + " m";
  return Math.max(0, Math.round(metres)) + " m";
}

function formatTime(seconds) {
  const whole = Math.max(0, Math.floor(seconds));
  const minutes = Math.floor(whole / 60);
  const rest = String(whole % 60).padStart(2, "0");
  return minutes + ":" + rest;
}

function status() {
  const text = dashboard.ended ? "replay ended" : dashboard.paused ? "paused" : "live";
  byId("status").textContent = text;
}

function showHeader(header) {
  dashboard.header = header;
  byId("label").textContent = header.label || header.source;
  byId("vehicle").textContent = header.vehicle ? "· " + header.vehicle : "";
  const speedup = header.speedup === 1 ? "real time" : "×" + header.speedup + " real time";
  byId("attribution").textContent =
    (header.attribution ? "Map data " + header.attribution + " · " : "") +
    "replay " + speedup + " · " + header.source;
  const box = byId("problems");
  const list = byId("problems-list");
  list.textContent = "";
  if (header.problem_count > 0) {
    const more = header.problem_count - header.problems.length;
    byId("problems-title").textContent =
      "Replay file: " + header.problem_count + " bad line" + (header.problem_count === 1 ? "" : "s") +
      " skipped" + (more > 0 ? " (first " + header.problems.length + " shown)" : "");
    for (const problem of header.problems) {
      const item = document.createElement("li");
      item.textContent = problem;
      list.appendChild(item);
    }
    box.hidden = false;
  } else {
    box.hidden = true;
  }
}

function setCue(state, headline, distance, time, detail, target, reason) {
  const cue = byId("cue");
  cue.dataset.state = state;
  document.body.classList.toggle("no-advice", state === "no_advice" || state === "offline");
  byId("cue-headline").textContent = headline;
  byId("cue-distance").textContent = distance;
  byId("cue-time").textContent = time;
  byId("cue-detail").textContent = detail;
  byId("cue-target").textContent = target;
  byId("cue-reason").textContent = reason;
}

function drawCue(cue) {
  switch (cue.state) {
    case "release": {
      const target = String(Math.round(cue.target_speed_kmh));
      const detail = cue.detail || cue.reason + " in " + formatDistance(cue.critical_distance_m);
      if (cue.due) {
        setCue("release_due", "Release the gas", "now", "coast to " + target + " km/h", detail, target, cue.reason);
      } else {
        setCue("release", "Release the gas", "in " + formatDistance(cue.distance_m),
          Math.max(0, Math.round(cue.time_s)) + " s", detail, target, cue.reason);
      }
      break;
    }
    case "brake":
      setCue("brake", "Brake", "", "to " + Math.round(cue.profile_speed_kmh) + " km/h now",
        (cue.detail || cue.reason) + " in " + formatDistance(cue.critical_distance_m) +
        " · " + cue.deceleration_mps2.toFixed(1) + " m/s²",
        String(Math.round(cue.target_speed_kmh)), cue.reason);
      break;
    case "clear":
      setCue("clear", "Drive on", "", "", "nothing to do in the next " + formatDistance(cue.preview_m), "", "");
      break;
    default:
      setCue("no_advice", "No advice", "", cue.title, cue.detail, "", "");
  }
}

function drawSpeed(frame) {
  byId("speed").textContent = Math.round(frame.speed_kmh);
  const advised = frame.profile_speed_kmh;
  byId("advised").textContent = advised === null ? "–" : Math.round(advised);
  byId("cruise").textContent = frame.cruise_speed_kmh === null ? "–" : Math.round(frame.cruise_speed_kmh);
  const top = Math.max(60, Math.ceil(Math.max(frame.speed_kmh, advised || 0, frame.cruise_speed_kmh || 0) / 20) * 20);
  const over = advised !== null && frame.speed_kmh > advised + 3;
  byId("advised").parentElement.classList.toggle("over", over);
  const fill = byId("speed-fill");
  fill.style.width = Math.min(100, (100 * frame.speed_kmh) / top) + "%";
  fill.classList.toggle("over", over);
  const mark = byId("speed-mark");
  mark.hidden = advised === null;
  if (advised !== null) mark.style.left = Math.min(100, (100 * advised) / top) + "%";
}

function element(name, attributes, text) {
  const node = document.createElementNS(SVG, name);
  for (const [key, value] of Object.entries(attributes)) node.setAttribute(key, value);
  if (text !== undefined) node.textContent = text;
  return node;
}

function drawStrip(frame) {
  const svg = byId("strip");
  svg.textContent = "";
  const width = Math.max(300, svg.clientWidth);
  const height = Math.max(120, svg.clientHeight);
  svg.setAttribute("viewBox", `0 0 ${width} ${height}`);
  const STRIP = { left: MARGIN.left, right: width - MARGIN.right, top: MARGIN.top, bottom: height - MARGIN.bottom };
  const ahead = frame.ahead;
  if (!ahead) {
    svg.appendChild(element("text", { x: STRIP.left, y: height / 2 }, "no road data in this replay"));
    return;
  }
  const top = Math.max(60, Math.ceil(Math.max(frame.speed_kmh,
    ...ahead.cruise.map((step) => step.speed_kmh), ...ahead.profile.map((p) => p.speed_kmh)) / 20) * 20);
  const x = (distance) => STRIP.left + ((distance - ahead.from_m) / (ahead.to_m - ahead.from_m)) * (STRIP.right - STRIP.left);
  const y = (kmh) => STRIP.bottom - (Math.max(0, kmh) / top) * (STRIP.bottom - STRIP.top);
  const clip = (distance) => Math.min(ahead.to_m, Math.max(ahead.from_m, distance));
  for (let kmh = 0; kmh <= top; kmh += 20) {
    svg.appendChild(element("line", { x1: STRIP.left, x2: STRIP.right, y1: y(kmh), y2: y(kmh), class: "grid" }));
    svg.appendChild(element("text", { x: 8, y: y(kmh) + 5 }, String(kmh)));
  }
  svg.appendChild(element("text", { x: 8, y: 16 }, "km/h"));
  for (let metres = 0; metres <= ahead.to_m && x(metres) + 30 <= width; metres += 250) {
    svg.appendChild(element("line", { x1: x(metres), x2: x(metres), y1: STRIP.bottom, y2: STRIP.bottom + 6, class: "grid" }));
    svg.appendChild(element("text", { x: x(metres) - 18, y: STRIP.bottom + 24 }, metres === 0 ? "0 m" : metres + " m"));
  }
  // Road speed (cruise) as steps.
  let path = "";
  ahead.cruise.forEach((step, index) => {
    const from = clip(step.distance_m);
    const next = index + 1 < ahead.cruise.length ? clip(ahead.cruise[index + 1].distance_m) : ahead.to_m;
    path += (index === 0 ? "M" : "L") + x(from) + " " + y(step.speed_kmh) + " L" + x(next) + " " + y(step.speed_kmh) + " ";
  });
  if (path) svg.appendChild(element("path", { d: path, class: "cruise-line" }));
  // The profile, coloured by mode.
  for (let index = 0; index + 1 < ahead.profile.length; index += 1) {
    const from = ahead.profile[index];
    const to = ahead.profile[index + 1];
    if (to.distance_m < ahead.from_m || from.distance_m > ahead.to_m) continue;
    svg.appendChild(element("line", {
      x1: x(clip(from.distance_m)), y1: y(from.speed_kmh), x2: x(clip(to.distance_m)), y2: y(to.speed_kmh),
      class: "profile-" + from.mode,
    }));
  }
  for (const release of ahead.release_m) {
    const at = x(release);
    svg.appendChild(element("path", { d: `M${at} ${STRIP.bottom - 16} L${at - 8} ${STRIP.bottom} L${at + 8} ${STRIP.bottom} Z`, class: "release" }));
  }
  // Labels in two rows; one that fits in neither is left out (its line stays).
  const rowEnds = [-Infinity, -Infinity];
  for (const point of ahead.critical) {
    const at = x(point.distance_m);
    svg.appendChild(element("line", { x1: at, x2: at, y1: STRIP.top - 8, y2: STRIP.bottom, class: "critical-line" }));
    const label = point.label + " " + Math.round(point.speed_kmh);
    const row = rowEnds.findIndex((end) => at > end + 8);
    if (row < 0 || at + label.length * LABEL_CHAR_PX > width) continue;
    rowEnds[row] = at + 4 + label.length * LABEL_CHAR_PX;
    svg.appendChild(element("text", { x: at + 4, y: 16 + row * 18, class: "critical-label" }, label));
  }
  if (ahead.end_m !== null) {
    svg.appendChild(element("line", { x1: x(ahead.end_m), x2: x(ahead.end_m), y1: STRIP.top, y2: STRIP.bottom, class: "end-line" }));
  }
  svg.appendChild(element("line", { x1: x(0), x2: x(0), y1: STRIP.top - 8, y2: STRIP.bottom, class: "vehicle-line" }));
  svg.appendChild(element("circle", { cx: x(0), cy: y(frame.speed_kmh), r: 8, class: "vehicle-dot" }));
}

function draw(frame) {
  dashboard.drawn = frame;
  drawCue(frame.cue);
  drawSpeed(frame);
  drawStrip(frame);
  byId("clock").textContent = formatTime(frame.time_s);
  byId("distance").textContent = (frame.offset_m / 1000).toFixed(1) + " km";
  const length = dashboard.header && dashboard.header.length_m;
  byId("progress-fill").style.width = length ? Math.min(100, (100 * frame.offset_m) / length) + "%" : "0";
}

function connect() {
  const source = new EventSource("/events");
  source.addEventListener("header", (event) => { showHeader(JSON.parse(event.data)); status(); });
  source.addEventListener("frame", (event) => {
    const frame = JSON.parse(event.data);
    dashboard.latest = frame;
    dashboard.frames += 1;
    const key = frame.cue.state === "release" && frame.cue.due ? "release_due" : frame.cue.state;
    dashboard.states[key] = (dashboard.states[key] || 0) + 1;
    if (!dashboard.paused) draw(frame);
  });
  source.addEventListener("end", () => {
    dashboard.ended = true;
    source.close();
    status();
  });
  source.onerror = () => {
    if (dashboard.ended) return;
    setCue("offline", "No advice", "", "No connection to rtdas", "reconnecting…", "", "");
    byId("status").textContent = "offline";
  };
}

document.addEventListener("keydown", (event) => {
  if (event.code !== "Space") return;
  event.preventDefault();
  if (dashboard.paused) dashboard.resume(); else dashboard.pause();
});

connect();
