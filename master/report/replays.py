"""The report's 3-D replays: traces (evosig's trace CSV, one row per control step) packed for the page,
and the HTML and JavaScript of the players (three.js from Debian's libjs-three, inlined).

Each replay on the page: the torso (box) and the 18 leg segments (capsules) posed from the trace, the
ground, a trail of the torso path, play/pause/scrub/speed, the gait diagram with a cursor, and the
result beside it. One WebGL context draws every player in turn (browsers cap the number of contexts),
copying each frame to the player's own canvas. `index.html#t=2.5` opens every player paused at 2.5 s.

Packing per replay, every `stride`-th control step: the torso position as float32 and, as int16, every
body's quaternion (× 32767) and each leg segment's position relative to the torso (units of 50 µm);
contacts one byte per control step (bit = leg). All little-endian, base64.
"""

import base64
import csv
import html
import json
import math
import os
import re

import numpy as np

THREE_JS_DEFAULT = "/usr/share/javascript/three/three.min.js"
SEGMENTS = ("coxa", "femur", "tibia")
POSITION_UNIT = 5e-5  # m per int16 step of a leg segment's offset from the torso (±1.6 m)
# The budget of all replays' packed frames on the page; the frame stride grows to stay within it.
FRAME_BYTES_BUDGET = 6_000_000
MIN_STRIDE = 3

GEOMETRY_FIELDS = ("torso_size_x", "torso_size_y", "torso_size_z", "coxa_radius", "coxa_length",
                   "femur_radius", "femur_length", "tibia_radius", "tibia_length", "control_step")


def three_js_path():
    return os.environ.get("EVOSIG_THREE_JS") or THREE_JS_DEFAULT


def geometry(config_text):
    """The robot's dimensions from config.textproto (its simulation block is complete)."""
    out = {}
    for name in GEOMETRY_FIELDS:
        m = re.search(r"^\s*" + name + r":\s*([-0-9.eE+]+)\s*$", config_text or "", re.MULTILINE)
        if not m:
            raise ValueError(f"config.textproto has no simulation field {name}")
        out[name] = float(m.group(1))
    return out


def read_trace(path):
    with open(path, newline="") as f:
        header = next(csv.reader(f))
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    col = {name: i for i, name in enumerate(header)}
    return col, data


def pack(col, data, stride):
    """The page's form of one trace (see the module's docstring)."""
    rows = data[::stride]
    n = len(rows)
    torso = rows[:, [col[f"torso_{a}"] for a in "xyz"]]
    quats = [rows[:, [col[f"torso_q{a}"] for a in "wxyz"]]]
    offsets = []
    present = []
    for leg in range(6):
        present.append(bool(np.isfinite(rows[0, col[f"leg{leg}_coxa_x"]])))
        for s in SEGMENTS:
            p = rows[:, [col[f"leg{leg}_{s}_{a}"] for a in "xyz"]] - torso
            offsets.append(np.nan_to_num(p))
            quats.append(np.nan_to_num(rows[:, [col[f"leg{leg}_{s}_q{a}"] for a in "wxyz"]]))
    quat = np.clip(np.rint(np.stack(quats, axis=1) * 32767), -32767, 32767).astype("<i2")  # n × 19 × 4
    offset = np.clip(np.rint(np.stack(offsets, axis=1) / POSITION_UNIT), -32767, 32767).astype("<i2")  # n × 18 × 3
    contacts = np.zeros(len(data), dtype=np.uint8)
    for leg in range(6):
        contacts |= (data[:, col[f"contact_leg{leg}"]] > 0.5).astype(np.uint8) << leg

    def b64(a):
        return base64.b64encode(np.ascontiguousarray(a).tobytes()).decode("ascii")

    return {"frames": n, "stride": stride, "present": present, "torso": b64(torso.astype("<f4")),
            "quat": b64(quat), "offset": b64(offset), "contacts": b64(contacts), "steps": len(data)}


def frame_bytes(steps, stride):
    return math.ceil(steps / stride) * (12 + 19 * 8 + 18 * 6)


SCENARIO_RE = re.compile(r"^(?P<run>.+_r\d+)(?:_s(?P<s>\d+)_best)?$")


def collect(traces_dir):
    """{run label: {0: (trace, result), s: ...}} for every NAME.trace.csv with its NAME.result.json."""
    runs = {}
    if not traces_dir or not os.path.isdir(traces_dir):
        return runs
    for name in sorted(os.listdir(traces_dir)):
        if not name.endswith(".trace.csv"):
            continue
        stem = name[: -len(".trace.csv")]
        m = SCENARIO_RE.match(stem)
        result = os.path.join(traces_dir, stem + ".result.json")
        if not m or not os.path.exists(result):
            continue
        runs.setdefault(m.group("run"), {})[int(m.group("s") or 0)] = (os.path.join(traces_dir, name), result)
    return runs


def result_summary(path):
    with open(path) as f:
        r = json.load(f)
    reason = r.get("deathReason", r.get("death_reason", "DEATH_REASON_NONE"))
    return {"displacement": float(r.get("forwardDisplacement", r.get("forward_displacement", 0.0))),
            "angle": float(r.get("angleDegrees", r.get("angle_degrees", 0.0))),
            "dead": bool(r.get("dead", False)),
            "reason": reason.replace("DEATH_REASON_", "").replace("_", " ").lower() if r.get("dead") else "",
            "detail": r.get("deathDetail", r.get("death_detail", ""))}


def section(run_config_text, traces_dir, order, label_of, scenario_names):
    """The HTML of the replay section, or a note saying why there is none; also the replays' bytes."""
    three = three_js_path()
    runs = collect(traces_dir)
    if not runs:
        return ('<p class="missing">No 3-D replays: no champion has been traced yet (evolution has not '
                'finished, or the report was written without its traces).</p>\n'), 0
    if not os.path.exists(three):
        return (f'<p class="missing">3-D replays skipped: {html.escape(three)} is absent (install Debian\'s '
                f'libjs-three, or set EVOSIG_THREE_JS).</p>\n'), 0
    geo = geometry(run_config_text)
    traced = [(run, s, paths) for run, by in runs.items() for s, paths in sorted(by.items())]
    def rows(path):
        with open(path) as f:
            return sum(1 for _ in f) - 1

    steps = max(1, max(rows(p[0]) for _, _, p in traced))
    stride = MIN_STRIDE
    while frame_bytes(steps, stride) * len(traced) > FRAME_BYTES_BUDGET:
        stride += 1
    players = []
    def run_key(run):
        encoding, replicate = run.rsplit("_r", 1)
        return (order(encoding), int(replicate))
    for run in sorted(runs, key=run_key):
        encoding, replicate = run.rsplit("_r", 1)
        views = []
        for s, (trace, result) in sorted(runs[run].items()):
            col, data = read_trace(trace)
            if len(data) < 2:  # stopped at a death in its first step: nothing to play
                continue
            packed = pack(col, data, stride)
            packed["scenario"] = s
            packed["name"] = "intact" if s == 0 else scenario_names.get(s, f"scenario {s}")
            packed["result"] = result_summary(result)
            views.append(packed)
        if not views:
            continue
        players.append({"id": run, "title": f"{label_of(encoding)} — replicate {int(replicate)}",
                        "encoding": encoding, "views": views})
    data = json.dumps({"geometry": geo, "players": players}, separators=(",", ":"))
    with open(three, encoding="utf-8") as f:
        three_source = f.read()
    cards = []
    for p in players:
        options = "".join(f'<option value="{i}">{html.escape(v["name"])}</option>' for i, v in enumerate(p["views"]))
        cards.append(
            f'<div class="replay" id="replay-{html.escape(p["id"])}" data-replay="{html.escape(p["id"])}">'
            f'<h4>{html.escape(p["title"])}</h4><div class="replay-body">'
            f'<canvas class="replay-canvas" width="480" height="300" data-replay="{html.escape(p["id"])}"></canvas>'
            f'<div class="replay-side"><label>robot <select class="replay-view">{options}</select></label>'
            f'<dl class="replay-numbers"></dl></div></div>'
            f'<div class="replay-controls"><button class="replay-play">▶ play</button>'
            f'<input class="replay-scrub" type="range" min="0" max="1000" value="0">'
            f'<span class="replay-time">0.00 s</span><label>speed <select class="replay-speed">'
            f'<option>0.25</option><option>0.5</option><option selected>1</option><option>2</option>'
            f'</select>×</label></div>'
            f'<canvas class="replay-gait" width="480" height="78"></canvas></div>\n')
    text = ("<p>Each champion walking on the intact robot and, from the menu, the best individual of the last "
            "generation of each of its damage scenarios, replayed exactly by <code>evosig-master replay</code> "
            "(torso as a box, the 18 leg segments as capsules; line: the torso's path). Below each, its gait "
            "diagram (black: foot on the ground) with a cursor at the current time. Frames every "
            f"{stride * geo['control_step'] * 1000:.0f} ms, interpolated; "
            f"{len(traced)} replays.</p>\n"
            '<div id="replays">\n' + "".join(cards) + "</div>\n"
            f'<script id="replay-data" type="application/json">{data}</script>\n'
            f"<script>{three_source}</script>\n<script>{PLAYER_JS}</script>\n")
    return text, len(data)


PLAYER_JS = r"""
(function () {
  "use strict";
  const all = JSON.parse(document.getElementById("replay-data").textContent);
  const geo = all.geometry;
  const W = 480, H = 300;
  const renderer = new THREE.WebGLRenderer({antialias: true, preserveDrawingBuffer: true});
  renderer.setSize(W, H, false);
  renderer.setClearColor(0xdde6ee);

  function bytes(b64) {
    const s = atob(b64), out = new Uint8Array(s.length);
    for (let i = 0; i < s.length; ++i) out[i] = s.charCodeAt(i);
    return out.buffer;
  }
  function capsule(radius, length, material) {
    // Along the body's z axis, as ODE's capsule; `length` includes the two caps.
    const group = new THREE.Group();
    const cylinder = Math.max(length - 2 * radius, 1e-4);
    const body = new THREE.Mesh(new THREE.CylinderBufferGeometry(radius, radius, cylinder, 16), material);
    body.rotation.x = Math.PI / 2;
    group.add(body);
    for (const side of [-1, 1]) {
      const cap = new THREE.Mesh(new THREE.SphereBufferGeometry(radius, 16, 8), material);
      cap.position.z = side * cylinder / 2;
      group.add(cap);
    }
    return group;
  }
  const torsoMaterial = new THREE.MeshLambertMaterial({color: 0xe07020});
  const legMaterials = [new THREE.MeshLambertMaterial({color: 0x2050a0}),
                        new THREE.MeshLambertMaterial({color: 0x3070c0}),
                        new THREE.MeshLambertMaterial({color: 0x202830})];
  const segment = [[geo.coxa_radius, geo.coxa_length], [geo.femur_radius, geo.femur_length],
                   [geo.tibia_radius, geo.tibia_length]];

  function decode(view) {
    view.torsoXYZ = new Float32Array(bytes(view.torso));
    view.quatI = new Int16Array(bytes(view.quat));
    view.offsetI = new Int16Array(bytes(view.offset));
    view.contactB = new Uint8Array(bytes(view.contacts));
    view.frameDt = view.stride * geo.control_step;
    view.duration = (view.frames - 1) * view.frameDt;
  }

  function Player(card, spec) {
    this.card = card;
    this.spec = spec;
    this.canvas = card.querySelector(".replay-canvas");
    this.ctx = this.canvas.getContext("2d");
    this.gait = card.querySelector(".replay-gait");
    this.time = 0;
    this.speed = 1;
    this.playing = false;
    this.scene = new THREE.Scene();
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x667788, 0.9));
    const sun = new THREE.DirectionalLight(0xffffff, 0.6);
    sun.position.set(1, -1, 2);
    this.scene.add(sun);
    const ground = new THREE.Mesh(new THREE.PlaneBufferGeometry(20, 20),
                                  new THREE.MeshLambertMaterial({color: 0xb8c4a8}));
    this.scene.add(ground);
    this.bodies = [new THREE.Mesh(new THREE.BoxBufferGeometry(geo.torso_size_x, geo.torso_size_y, geo.torso_size_z),
                                  torsoMaterial)];
    for (let leg = 0; leg < 6; ++leg)
      for (let j = 0; j < 3; ++j) this.bodies.push(capsule(segment[j][0], segment[j][1], legMaterials[j]));
    for (const b of this.bodies) this.scene.add(b);
    this.trailGeometry = new THREE.BufferGeometry();
    this.trail = new THREE.Line(this.trailGeometry, new THREE.LineBasicMaterial({color: 0xd01010}));
    this.scene.add(this.trail);
    this.camera = new THREE.PerspectiveCamera(40, W / H, 0.01, 50);
    this.camera.up.set(0, 0, 1);
    this.select(0);
    const self = this;
    card.querySelector(".replay-view").addEventListener("change", e => self.select(+e.target.value));
    card.querySelector(".replay-play").addEventListener("click", () => self.setPlaying(!self.playing));
    card.querySelector(".replay-speed").addEventListener("change", e => { self.speed = +e.target.value; });
    card.querySelector(".replay-scrub").addEventListener("input", e => {
      self.setPlaying(false);
      self.seek(e.target.value / 1000 * self.view.duration);
    });
  }
  Player.prototype.select = function (index) {
    this.view = this.spec.views[index];
    if (!this.view.torsoXYZ) decode(this.view);
    const v = this.view, points = new Float32Array(v.frames * 3);
    for (let f = 0; f < v.frames; ++f)
      for (let a = 0; a < 3; ++a) points[3 * f + a] = a === 2 ? 0.004 : v.torsoXYZ[3 * f + a];  // on the ground
    this.trailGeometry.setAttribute("position", new THREE.BufferAttribute(points, 3));
    for (let leg = 0; leg < 6; ++leg)
      for (let j = 0; j < 3; ++j) this.bodies[1 + 3 * leg + j].visible = v.present[leg];
    const r = v.result, dl = this.card.querySelector(".replay-numbers");
    dl.innerHTML = "<dt>forward displacement</dt><dd>" + r.displacement.toFixed(3) + " m</dd>" +
      "<dt>angle δ</dt><dd>" + r.angle.toFixed(1) + "°</dd>" +
      "<dt>dead</dt><dd>" + (r.dead ? "yes: " + r.reason : "no") + "</dd>" +
      (r.dead && r.detail ? "<dt>why</dt><dd>" + r.detail.replace(/</g, "&lt;") + "</dd>" : "");
    this.drawGaitDiagram();
    this.seek(Math.min(this.time, v.duration));
  };
  Player.prototype.setPlaying = function (on) {
    this.playing = on;
    this.card.querySelector(".replay-play").textContent = on ? "❚❚ pause" : "▶ play";
    if (on && this.time >= this.view.duration) this.time = 0;
  };
  Player.prototype.pose = function (t) {
    const v = this.view, x = Math.min(Math.max(t / v.frameDt, 0), v.frames - 1);
    const f0 = Math.floor(x), f1 = Math.min(f0 + 1, v.frames - 1), w = x - f0;
    const q0 = new THREE.Quaternion(), q1 = new THREE.Quaternion();
    const torso = new THREE.Vector3();
    for (let a = 0; a < 3; ++a)
      torso.setComponent(a, (1 - w) * v.torsoXYZ[3 * f0 + a] + w * v.torsoXYZ[3 * f1 + a]);
    for (let b = 0; b < 19; ++b) {
      const i0 = (f0 * 19 + b) * 4, i1 = (f1 * 19 + b) * 4;
      q0.set(v.quatI[i0 + 1], v.quatI[i0 + 2], v.quatI[i0 + 3], v.quatI[i0]).normalize();
      q1.set(v.quatI[i1 + 1], v.quatI[i1 + 2], v.quatI[i1 + 3], v.quatI[i1]).normalize();
      const body = this.bodies[b];
      THREE.Quaternion.slerp(q0, q1, body.quaternion, w);
      body.position.copy(torso);
      if (b > 0) {
        const o0 = (f0 * 18 + b - 1) * 3, o1 = (f1 * 18 + b - 1) * 3;
        for (let a = 0; a < 3; ++a)
          body.position.setComponent(a, torso.getComponent(a) +
            ((1 - w) * v.offsetI[o0 + a] + w * v.offsetI[o1 + a]) * 5e-5);
      }
    }
    this.trailGeometry.setDrawRange(0, f0 + 1);
    this.camera.position.set(torso.x + 0.75, torso.y - 0.55, 0.45);
    this.camera.lookAt(torso.x, torso.y, 0.03);
  };
  Player.prototype.seek = function (t) {
    this.time = Math.min(Math.max(t, 0), this.view.duration);
    this.pose(this.time);
    renderer.render(this.scene, this.camera);
    this.ctx.drawImage(renderer.domElement, 0, 0, W, H);
    this.canvas.dataset.rendered = "1";
    this.card.querySelector(".replay-time").textContent = this.time.toFixed(2) + " s";
    this.card.querySelector(".replay-scrub").value = Math.round(this.time / this.view.duration * 1000);
    this.drawCursor();
  };
  Player.prototype.drawGaitDiagram = function () {
    const v = this.view, c = this.gait.getContext("2d"), w = this.gait.width, h = this.gait.height - 12;
    c.clearRect(0, 0, w, this.gait.height);
    c.fillStyle = "#fff";
    c.fillRect(0, 0, w, h);
    c.fillStyle = "#111";
    const cell = w / v.steps;
    for (let k = 0; k < v.steps; ++k)
      for (let leg = 0; leg < 6; ++leg)
        if (v.contactB[k] & (1 << leg)) c.fillRect(k * cell, leg * h / 6, Math.ceil(cell), h / 6 - 1);
    this.gaitImage = c.getImageData(0, 0, w, this.gait.height);
  };
  Player.prototype.drawCursor = function () {
    const c = this.gait.getContext("2d"), v = this.view, w = this.gait.width, h = this.gait.height;
    c.putImageData(this.gaitImage, 0, 0);
    const x = (this.time / (v.steps * geo.control_step)) * w;
    c.fillStyle = "#d02020";
    c.fillRect(x - 1, 0, 2, h - 12);
    c.fillStyle = "#444";
    c.font = "10px sans-serif";
    c.fillText("legs RF RM RR LR LM LF (top to bottom); time " + this.time.toFixed(2) + " s", 2, h - 2);
  };

  const players = [];
  for (const spec of all.players) {
    const card = document.querySelector('.replay[data-replay="' + spec.id + '"]');
    if (card) players.push(new Player(card, spec));
  }
  const hash = /[#&]t=([0-9.]+)/.exec(window.location.hash);
  if (hash) {
    for (const p of players) p.seek(parseFloat(hash[1]));
    const first = document.getElementById("replays");
    if (first) first.scrollIntoView();
  }
  let last = null;
  function tick(now) {
    const dt = last === null ? 0 : (now - last) / 1000;
    last = now;
    for (const p of players)
      if (p.playing) {
        p.seek(p.time + dt * p.speed);
        if (p.time >= p.view.duration) p.setPlaying(false);
      }
    window.requestAnimationFrame(tick);
  }
  window.requestAnimationFrame(tick);
  document.body.dataset.replaysReady = String(players.length);
})();
"""
