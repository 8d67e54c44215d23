// rotseq explorer: the 12 sequences in their 4 forms, turned in 3D, with the
// formulas rotseq derives (./rotseq.mjs is `rotseq emit js`, generated at
// build time), the lock, the other solution, angle rates, and a trial from
// `rotseq joint-angles --format json` scrubbed frame by frame.
// window.explorer is the hook automated checks drive (see README, "Explorer").
import * as THREE from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
import katex from "katex";
import * as rotseq from "./rotseq.mjs";

const FORMS = ["frame-intrinsic", "frame-extrinsic", "vector-intrinsic", "vector-extrinsic"];
const SEQUENCES = [...new Set(Object.values(rotseq.formulas).map((f) => f.sequence))];
const DEG = Math.PI / 180;
const NEAR_WARN = 10 * DEG; // amber warning within 10 degrees of a lock value
const AT_LOCK = 1 * DEG; // red within 1 degree

// ---------------------------------------------------------------- state

const st = {
  sequence: "ZXY",
  form: "frame-intrinsic",
  angles: [20 * DEG, 30 * DEG, 40 * DEG],
  rates: [0.5, 0.3, 0.2], // rad/s
  degrees: true, // display unit
  trial: null, // {data, index, attached}
};

const key = () => `${st.sequence.toLowerCase()}_${st.form.replace("-", "_")}`;
const fn = (name) => rotseq[`${key()}_${name}`];
const formulasNow = () => rotseq.formulas[key()];
const isEuler = (seq) => seq[0] === seq[2];

/** Wraps an angle into (-pi, pi]. */
function wrap(a) {
  let w = a - 2 * Math.PI * Math.floor((a + Math.PI) / (2 * Math.PI));
  if (w <= -Math.PI) w += 2 * Math.PI;
  return w;
}

/** The other solution giving the same matrix: (a1 + pi, pi - a2, a3 + pi) for
 * the Cardan sequences, (a1 + pi, -a2, a3 + pi) for the Euler ones. */
function alternative(seq, a) {
  const a2 = isEuler(seq) ? -a[1] : Math.PI - a[1];
  return [wrap(a[0] + Math.PI), wrap(a2), wrap(a[2] + Math.PI)];
}

/** Everything the page shows, computed from st. */
function compute() {
  const angles = currentAngles();
  if (angles == null) {
    return { angles: null, matrix: null, locked: false, alternative: null, missing: true };
  }
  const matrix = fn("compose")(angles);
  const { locked } = fn("decompose")(matrix);
  const alt = locked ? null : alternative(st.sequence, angles);
  const f = formulasNow();
  // distance of the middle angle to each lock value (as angles, mod 2 pi)
  const dists = f.lock_at.map((v) => Math.abs(wrap(angles[1] - v)));
  const k = dists[0] <= dists[1] ? 0 : 1;
  const comboSum = f.lock_sum[k];
  const combo = comboSum ? angles[0] + angles[2] : angles[0] - angles[2];
  return { angles, matrix, locked, alternative: alt, lockIndex: k, lockDistance: dists[k], comboSum, combo, missing: false };
}

function currentAngles() {
  const t = st.trial;
  if (t && t.attached) {
    const row = t.data.rows[t.index];
    return row.raw == null ? null : row.raw.slice();
  }
  return st.angles.slice();
}

// ---------------------------------------------------------------- formatting

const unitName = () => (st.degrees ? "°" : " rad");
const toUnit = (r) => (st.degrees ? r / DEG : r);
const fromUnit = (v) => (st.degrees ? v * DEG : v);
const fmt = (x, d = 4) => (x == null || Number.isNaN(x) ? "NaN" : (Math.abs(x) < 5e-13 ? 0 : x).toFixed(d));
const fmtA = (r) => `${fmt(toUnit(r), st.degrees ? 2 : 4)}${unitName()}`;

function tex(el, latex) {
  katex.render(latex, el, { displayMode: true, throwOnError: false, output: "htmlAndMathml" });
}

const $ = (id) => document.getElementById(id);

// ---------------------------------------------------------------- 3D view

const view = $("view");
// preserveDrawingBuffer: the picture stays readable (toDataURL) after it is drawn
let renderer = null;
try {
  renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(1);
  renderer.setClearColor(0xffffff, 1);
  view.appendChild(renderer.domElement);
} catch (e) {
  // without WebGL the numbers and formulas still work; say why the view is empty
  renderer = null;
  const p = document.createElement("p");
  p.className = "error";
  p.textContent = `no 3D view: WebGL is not available in this browser (${e.message})`;
  view.appendChild(p);
}
const scene = new THREE.Scene();
const camera = new THREE.PerspectiveCamera(40, 1, 0.1, 100);
camera.up.set(0, 0, 1); // rotseq's fixed Z up
camera.position.set(2.3, -2.9, 1.9);
if (renderer) {
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.target.set(0.1, 0.1, 0.45);
  controls.update();
  controls.addEventListener("change", () => render());
}
scene.add(new THREE.AmbientLight(0xffffff, 1.6));
const sun = new THREE.DirectionalLight(0xffffff, 1.6);
sun.position.set(3, -2, 5);
scene.add(sun);

const AXIS_COLORS = [0xd62728, 0x2ca02c, 0x1f5fd6];

function labelSprite(text, color, size) {
  const c = document.createElement("canvas");
  c.width = 128;
  c.height = 64;
  const g = c.getContext("2d");
  g.font = "bold 44px sans-serif";
  g.textAlign = "center";
  g.textBaseline = "middle";
  g.fillStyle = color;
  g.fillText(text, 64, 32);
  const tex2 = new THREE.CanvasTexture(c);
  const s = new THREE.Sprite(new THREE.SpriteMaterial({ map: tex2, depthTest: false, transparent: true }));
  s.scale.set(size * 2, size, 1);
  return s;
}

/** A frame: three arrows along its local x, y, z. */
function makeFrame({ length, radius, opacity = 1, colors = AXIS_COLORS, labels = null, labelColor = null }) {
  const group = new THREE.Group();
  for (let i = 0; i < 3; i++) {
    const mat = new THREE.MeshLambertMaterial({ color: colors[i], transparent: opacity < 1, opacity, depthWrite: opacity >= 1 });
    const shaft = new THREE.Mesh(new THREE.CylinderGeometry(radius, radius, length * 0.86, 12), mat);
    shaft.position.y = length * 0.43;
    const head = new THREE.Mesh(new THREE.ConeGeometry(radius * 2.6, length * 0.14, 16), mat);
    head.position.y = length * 0.93;
    const arrow = new THREE.Group();
    arrow.add(shaft, head);
    // cylinders lie along +y: turn them onto x, y, z
    if (i === 0) arrow.rotation.z = -Math.PI / 2;
    if (i === 2) arrow.rotation.x = Math.PI / 2;
    group.add(arrow);
    if (labels) {
      const s = labelSprite(labels[i], labelColor ?? `#${colors[i].toString(16).padStart(6, "0")}`, 0.16);
      const tip = new THREE.Vector3().setComponent(i, length + 0.14);
      s.position.copy(tip);
      group.add(s);
    }
  }
  group.matrixAutoUpdate = false;
  return group;
}

const grey = [0x8a8f98, 0x8a8f98, 0x8a8f98];
const frames = {
  fixed: makeFrame({ length: 1.45, radius: 0.012, colors: grey, labels: ["X", "Y", "Z"], labelColor: "#555" }),
  first: makeFrame({ length: 0.95, radius: 0.01, opacity: 0.55, labels: ["x′", "y′", "z′"] }),
  second: makeFrame({ length: 1.05, radius: 0.01, opacity: 0.55, labels: ["x″", "y″", "z″"] }),
  moving: makeFrame({ length: 1.2, radius: 0.03, labels: ["x‴", "y‴", "z‴"] }),
  ghost1: makeFrame({ length: 0.95, radius: 0.009, opacity: 0.35, colors: [0x9467bd, 0x9467bd, 0x9467bd] }),
  ghost2: makeFrame({ length: 1.05, radius: 0.009, opacity: 0.35, colors: [0x9467bd, 0x9467bd, 0x9467bd] }),
};
for (const f of Object.values(frames)) scene.add(f);
frames.fixed.matrix.identity();
const omegaArrow = new THREE.ArrowHelper(new THREE.Vector3(0, 0, 1), new THREE.Vector3(), 1, 0xc026d3, 0.12, 0.06);
scene.add(omegaArrow);

/** Places a frame group at the rotation rotseq's matrix m (row-major) describes:
 * for the frame forms the moving axes are T's rows, for the vector forms A's columns. */
function place(group, m) {
  const vector = st.form.startsWith("vector");
  const r = vector ? m : [m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]];
  group.matrix.set(r[0], r[1], r[2], 0, r[3], r[4], r[5], 0, r[6], r[7], r[8], 0, 0, 0, 0, 1);
  group.matrixWorldNeedsUpdate = true;
}

function resize() {
  if (!renderer) return;
  const w = view.clientWidth;
  const h = view.clientHeight;
  renderer.setSize(w, h, false);
  renderer.domElement.style.width = `${w}px`;
  renderer.domElement.style.height = `${h}px`;
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
  render();
}

let frameCount = 0;
function render() {
  if (!renderer) return;
  renderer.render(scene, camera);
  frameCount++;
}

// ---------------------------------------------------------------- controls

function fillSelects() {
  $("sequence").innerHTML = SEQUENCES.map((s) => `<option>${s}</option>`).join("");
  $("form").innerHTML = FORMS.map((f) => `<option>${f}</option>`).join("");
  $("sequence").addEventListener("change", (e) => set({ sequence: e.target.value }));
  $("form").addEventListener("change", (e) => set({ form: e.target.value }));
  $("unit").addEventListener("change", (e) => {
    st.degrees = e.target.value === "deg";
    update();
  });
  $("ghost").addEventListener("change", () => update());
}

const angleInputs = [];
const rateInputs = [];
function buildAngleRows() {
  const rows = $("angle-rows");
  for (let i = 0; i < 3; i++) {
    const div = document.createElement("div");
    div.className = "angle-row";
    div.innerHTML = `<span class="name"></span><input type="range"><input type="number" step="any">`;
    rows.appendChild(div);
    const [name, range, num] = div.children;
    range.addEventListener("input", () => {
      // the browser keeps ~15 digits of a range's value: its ends are the range limits themselves
      const [lo, hi] = angleRange(i);
      const v = fromUnit(Number(range.value));
      setAngle(i, Math.abs(v - hi) < 1e-9 ? hi : Math.abs(v - lo) < 1e-9 ? lo : v);
    });
    num.addEventListener("change", () => {
      const v = Number(num.value);
      if (num.value.trim() !== "" && Number.isFinite(v)) setAngle(i, fromUnit(v));
      else update();
    });
    angleInputs.push({ name, range, num });
  }
  const rr = $("rate-rows");
  for (let i = 0; i < 3; i++) {
    const div = document.createElement("div");
    div.className = "rate-row";
    div.innerHTML = `<span class="name"></span><input type="number" step="any"><span class="unit"></span>`;
    rr.appendChild(div);
    const [name, num, unit] = div.children;
    num.addEventListener("change", () => {
      const v = Number(num.value);
      if (num.value.trim() !== "" && Number.isFinite(v)) st.rates[i] = fromUnit(v);
      update();
    });
    rateInputs.push({ name, num, unit });
  }
}

/** The slider's range of angle i: a1, a3 in [-pi, pi]; a2 in [-pi/2, pi/2] (Cardan) or [0, pi] (Euler). */
function angleRange(i) {
  if (i !== 1) return [-Math.PI, Math.PI];
  return isEuler(st.sequence) ? [0, Math.PI] : [-Math.PI / 2, Math.PI / 2];
}

function setAngle(i, radians) {
  const a = currentAngles() ?? st.angles;
  detach();
  st.angles = a;
  st.angles[i] = radians;
  update();
}

/** Editing the angles by hand leaves the trial's frame (seek follows it again). */
function detach() {
  if (st.trial && st.trial.attached) {
    const raw = st.trial.data.rows[st.trial.index].raw;
    if (raw) st.angles = raw.slice();
    st.trial.attached = false;
    stopPlay();
  }
}

// ---------------------------------------------------------------- update

let last = null;
let lastFormulaKey = null;

function update() {
  const c = compute();
  last = c;
  const f = formulasNow();
  $("sequence").value = st.sequence;
  $("form").value = st.form;
  $("unit").value = st.degrees ? "deg" : "rad";
  const euler = isEuler(st.sequence);
  const names = ["a1", "a2", "a3"];

  // angle rows
  for (let i = 0; i < 3; i++) {
    const { name, range, num } = angleInputs[i];
    const [lo, hi] = angleRange(i);
    name.innerHTML = "";
    katex.render(`${names[i][0]}_${names[i][1]} = ${f.names[i]}`, name, { throwOnError: false });
    range.min = String(toUnit(lo));
    range.max = String(toUnit(hi));
    // "any" in radians: a step grid from -pi/2 would never reach pi/2 itself
    range.step = st.degrees ? "0.1" : "any";
    if (c.angles) {
      range.value = String(toUnit(c.angles[i]));
      if (document.activeElement !== num) num.value = String(+toUnit(c.angles[i]).toFixed(st.degrees ? 6 : 8));
    } else {
      num.value = "";
    }
  }

  // matrix
  const letter = st.form.startsWith("vector") ? "A" : "T";
  $("matrix-title").textContent = `Matrix ${letter} = compose(a1, a2, a3), row-major`;
  $("matrix").innerHTML = c.matrix
    ? [0, 1, 2].map((r) => `<tr>${[0, 1, 2].map((j) => `<td>${fmt(c.matrix[3 * r + j], 6)}</td>`).join("")}</tr>`).join("")
    : `<tr><td>missing frame</td></tr>`;

  // lock
  const lockPanel = $("lock-panel");
  const banner = $("lock-banner");
  lockPanel.classList.remove("warn-near", "warn-lock");
  banner.className = "";
  if (c.angles) {
    const lockVal = f.lock_at[c.lockIndex];
    const level = c.locked || c.lockDistance < AT_LOCK ? "warn-lock" : c.lockDistance < NEAR_WARN ? "warn-near" : "";
    if (level) lockPanel.classList.add(level);
    const frac = Math.min(1, c.lockDistance / (Math.PI / 2));
    const comboName = `a1 ${c.comboSum ? "+" : "−"} a3`;
    $("lock-text").innerHTML =
      `<div>a2 = ${fmtA(c.angles[1])}; nearest lock value a2 = ${fmtA(lockVal)}; distance <b class="num" id="lock-distance">${fmtA(c.lockDistance)}</b></div>` +
      `<div class="meter" title="distance to the lock, 0 (left) to 90°"><div style="width:${(frac * 100).toFixed(1)}%"></div></div>` +
      `<div>module lock flag: <b id="lock-flag">${c.locked ? "locked" : "not locked"}</b>` +
      (c.locked ? " (a3 is set to 0 and a1 holds the combination)" : "") + `</div>` +
      `<div>at this lock only ${comboName} is determined: now ${comboName} = ${fmtA(wrap(c.combo))}</div>`;
    tex($("lock-formula"), f.locks[c.lockIndex]);
    if (level) {
      banner.hidden = false;
      banner.className = level;
      banner.textContent = c.locked
        ? `GIMBAL LOCK: a2 at ${fmtA(lockVal)}; only ${comboName} is determined (${fmtA(wrap(c.combo))})`
        : `near the lock: a2 is ${fmtA(c.lockDistance)} from ${fmtA(lockVal)}`;
    } else {
      banner.hidden = true;
    }
  } else {
    $("lock-text").textContent = "missing frame";
    banner.hidden = true;
  }

  // other solution
  if (c.alternative) {
    const am = fn("compose")(c.alternative);
    const diff = Math.max(...am.map((v, i) => Math.abs(v - c.matrix[i])));
    $("alt-text").innerHTML =
      `<div class="num" id="alt-angles">a1 = ${fmtA(c.alternative[0])}, a2 = ${fmtA(c.alternative[1])}, a3 = ${fmtA(c.alternative[2])}</div>` +
      `<div>${euler ? "(a1 + π, −a2, a3 + π)" : "(a1 + π, π − a2, a3 + π)"}: the same matrix (largest entry difference ${diff.toExponential(1)}); ` +
      `a2 lies outside the principal range, so decompose returns the first.</div>`;
  } else {
    $("alt-text").textContent = c.locked
      ? "At the lock there is no second isolated solution: every (a1, a3) with the same combination gives the matrix."
      : "missing frame";
  }

  // rates
  for (let i = 0; i < 3; i++) {
    const { name, num, unit } = rateInputs[i];
    name.innerHTML = "";
    katex.render(`\\dot{${f.names[i]}}`, name, { throwOnError: false });
    if (document.activeElement !== num) num.value = String(+toUnit(st.rates[i]).toFixed(6));
    unit.textContent = `${st.degrees ? "°" : "rad"}/s`;
  }
  if (c.angles) {
    const w = fn("angular_velocity")(c.angles, st.rates);
    const back = fn("angle_rates")(c.angles, w.moving);
    const v = (x) => `(${x.map((e) => fmt(toUnit(e), 4)).join(", ")}) ${st.degrees ? "°" : "rad"}/s`;
    $("rate-out").innerHTML =
      `<div>ω moving coordinates: <span class="num" id="omega-moving">${v(w.moving)}</span></div>` +
      `<div>ω fixed coordinates: <span class="num" id="omega-fixed">${v(w.fixed)}</span></div>` +
      `<div>angle rates back from ω moving: <span class="num">${back.singular ? "singular (NaN): a2 at the lock" : v(back.rates)}</span></div>`;
    const wf = new THREE.Vector3(...w.fixed);
    const len = wf.length();
    omegaArrow.visible = len > 1e-9;
    if (omegaArrow.visible) {
      omegaArrow.setDirection(wf.clone().normalize());
      const l = Math.min(1.6, 0.25 + len * 0.6);
      omegaArrow.setLength(l, 0.12, 0.06);
    }
  } else {
    $("rate-out").textContent = "missing frame";
    omegaArrow.visible = false;
  }

  // formulas (rendered again only when the form changes)
  if (lastFormulaKey !== key()) {
    lastFormulaKey = key();
    tex($("formula-matrix"), f.matrix);
    const order = ["3rd", "1st", "2nd"]; // decompose evaluates a2, a3, then a1
    $("formula-angles").innerHTML = f.angles
      .map((_, i) => `<div class="formula-row"><div class="label">a${i + 1} (computed ${order[i]})</div><div id="fa${i}"></div></div>`)
      .join("");
    f.angles.forEach((l, i) => tex($(`fa${i}`), l));
    $("formula-locks").innerHTML = `<div id="fl0"></div><div id="fl1"></div>`;
    tex($("fl0"), f.locks[0]);
    tex($("fl1"), f.locks[1]);
    $("formula-rates").innerHTML = `<div id="fr0"></div><div id="fr1"></div><div id="fr2"></div>`;
    tex($("fr0"), f.rates[0]);
    tex($("fr1"), f.rates[2]);
    tex($("fr2"), f.rates[4]);
  }

  // which axis turns at each step: the moving frame's for the intrinsic forms, the fixed one's for the extrinsic
  const ax = st.sequence.split("");
  const primes = ["", "′", "″"];
  const intrinsic = st.form.endsWith("intrinsic");
  $("steps").innerHTML = "Steps: " + ax
    .map((l, i) => `${i + 1}. a${i + 1} about ${intrinsic ? `${l.toLowerCase()}${primes[i]}` : l}${c.angles ? ` by ${fmtA(c.angles[i])}` : ""}`)
    .join("; ") + (intrinsic ? " (the axes of the frame turned so far: intrinsic)" : " (the fixed axes: extrinsic)") +
    (st.form.startsWith("vector") ? "; the matrix A rotates vectors (its columns are the moving axes)." : "; the matrix T maps fixed to moving coordinates (its rows are the moving axes).");

  // 3D
  const show = !!c.angles;
  for (const g of [frames.first, frames.second, frames.moving]) g.visible = show;
  if (show) {
    const a = c.angles;
    place(frames.first, fn("compose")([a[0], 0, 0]));
    place(frames.second, fn("compose")([a[0], a[1], 0]));
    place(frames.moving, c.matrix);
  }
  const ghost = show && c.alternative && $("ghost").checked;
  frames.ghost1.visible = frames.ghost2.visible = !!ghost;
  if (ghost) {
    const b = c.alternative;
    place(frames.ghost1, fn("compose")([b[0], 0, 0]));
    place(frames.ghost2, fn("compose")([b[0], b[1], 0]));
  }
  render();

  // trial readout
  updateTrialView();
  $("mode").textContent = st.trial && st.trial.attached
    ? `trial row ${st.trial.index} of ${st.trial.data.rows.length}`
    : "free angles";
}

// ---------------------------------------------------------------- trial

/** Checks a trial document's shape; throws an Error saying what is wrong. */
function checkTrial(d) {
  if (d == null || typeof d !== "object") throw new Error("a trial JSON is an object");
  const seq = String(d.sequence ?? "").toUpperCase();
  if (!SEQUENCES.includes(seq)) throw new Error(`unknown sequence ${JSON.stringify(d.sequence)}`);
  const form = String(d.form ?? "").toLowerCase().replace("_", "-");
  if (!FORMS.includes(form)) throw new Error(`unknown form ${JSON.stringify(d.form)}`);
  if (!Array.isArray(d.rows) || d.rows.length === 0) throw new Error("the trial has no rows");
  for (const r of d.rows) {
    if (r.raw != null && (!Array.isArray(r.raw) || r.raw.length !== 3)) throw new Error(`row of frame ${r.frame}: raw is not 3 numbers`);
  }
  return { ...d, sequence: seq, form };
}

function attachTrial(d) {
  st.trial = { data: checkTrial(d), index: 0, attached: true };
  const n = st.trial.data.rows.length;
  $("trial-scrub").max = String(n - 1);
  $("trial-body").hidden = false;
  $("trial-error").hidden = true;
  seek(0);
  return { rows: n, sequence: st.trial.data.sequence, form: st.trial.data.form };
}

function showTrialError(e) {
  $("trial-error").hidden = false;
  $("trial-error").textContent = `cannot load the trial: ${e.message}`;
}

async function loadTrial(url) {
  const res = await fetch(url);
  if (!res.ok) throw new Error(`${url}: HTTP ${res.status}`);
  return attachTrial(await res.json());
}

function seek(i) {
  const t = st.trial;
  if (!t) throw new Error("seek: no trial loaded (loadTrial first)");
  if (!Number.isInteger(i) || i < 0 || i >= t.data.rows.length) {
    throw new RangeError(`seek: row ${i} is not in 0..${t.data.rows.length - 1}`);
  }
  t.index = i;
  t.attached = true;
  st.sequence = t.data.sequence;
  st.form = t.data.form;
  update();
  return state();
}

function updateTrialView() {
  const t = st.trial;
  if (!t) return;
  const d = t.data;
  const row = d.rows[t.index];
  $("trial-scrub").value = String(t.index);
  const time = row.time == null ? "" : `, t = ${row.time.toFixed(4)} s`;
  $("trial-where").textContent = `row ${t.index} / ${d.rows.length - 1}: frame ${row.frame}${time}${t.attached ? "" : " (angles edited: seek to follow the trial)"}`;
  const unit = d.unit === "degrees" ? "°" : " rad";
  const names = d.names ?? ["a1", "a2", "a3"];
  const rep = row.angles
    ? names.map((n, i) => `${n} ${fmt(row.angles[i], 2)}${unit}`).join(", ")
    : "missing";
  const raw = row.raw ? row.raw.map((v) => fmtA(v)).join(", ") : "missing";
  $("trial-readout").innerHTML =
    `<div>${d.preset ? `preset ${d.preset}, ` : ""}${d.sequence} ${d.form}; signs (${(d.signs ?? [1, 1, 1]).join(", ")})</div>` +
    `<div>reported (clinical signs): <span class="num" id="trial-reported">${rep}</span>; lock: ${row.lock}</div>` +
    `<div>decomposition of T_c (a1, a2, a3 before the signs): <span class="num">${raw}</span></div>`;
  drawCurves();
}

function drawCurves() {
  const t = st.trial;
  const cv = $("curves");
  const w = cv.clientWidth || 900;
  if (cv.width !== w) cv.width = w;
  const h = cv.height;
  const g = cv.getContext("2d");
  g.clearRect(0, 0, w, h);
  const rows = t.data.rows;
  const vals = rows.flatMap((r) => (r.angles ? r.angles : []));
  let lo = Math.min(...vals);
  let hi = Math.max(...vals);
  if (!(hi > lo)) { lo -= 1; hi += 1; }
  const padL = 44, padR = 8, padT = 8, padB = 18;
  const x = (i) => padL + ((w - padL - padR) * i) / Math.max(1, rows.length - 1);
  const y = (v) => padT + ((h - padT - padB) * (hi - v)) / (hi - lo);
  g.font = "11px sans-serif";
  g.fillStyle = "#666";
  g.strokeStyle = "#e3e5e8";
  for (const v of [lo, (lo + hi) / 2, hi]) {
    g.beginPath(); g.moveTo(padL, y(v)); g.lineTo(w - padR, y(v)); g.stroke();
    g.fillText(v.toFixed(1), 2, y(v) + 4);
  }
  if (lo < 0 && hi > 0) { g.strokeStyle = "#bbb"; g.beginPath(); g.moveTo(padL, y(0)); g.lineTo(w - padR, y(0)); g.stroke(); }
  const colors = ["#d62728", "#2ca02c", "#1f5fd6"];
  const names = t.data.names ?? ["a1", "a2", "a3"];
  for (let k = 0; k < 3; k++) {
    g.strokeStyle = colors[k];
    g.lineWidth = 1.5;
    g.beginPath();
    let pen = false;
    rows.forEach((r, i) => {
      if (!r.angles) { pen = false; return; }
      if (pen) g.lineTo(x(i), y(r.angles[k])); else g.moveTo(x(i), y(r.angles[k]));
      pen = true;
    });
    g.stroke();
    g.fillStyle = colors[k];
    g.fillText(names[k], padL + 8 + k * 130, h - 4);
  }
  g.lineWidth = 1;
  g.strokeStyle = "#111";
  g.beginPath(); g.moveTo(x(t.index), padT); g.lineTo(x(t.index), h - padB); g.stroke();
  cv.onclick = (e) => {
    const rect = cv.getBoundingClientRect();
    const fx = ((e.clientX - rect.left) * (w / rect.width) - padL) / (w - padL - padR);
    seek(Math.max(0, Math.min(rows.length - 1, Math.round(fx * (rows.length - 1)))));
  };
}

let playing = null;
function stopPlay() {
  if (playing) cancelAnimationFrame(playing.raf);
  playing = null;
  $("trial-play").textContent = "play";
}
function startPlay() {
  const t = st.trial;
  if (!t) return;
  if (t.index >= t.data.rows.length - 1) seek(0);
  const rows = t.data.rows;
  const t0 = performance.now();
  const i0 = t.index;
  const time0 = rows[i0].time;
  const step = (now) => {
    const el = (now - t0) / 1000;
    let i = t.index;
    if (time0 != null) {
      while (i < rows.length - 1 && rows[i + 1].time != null && rows[i + 1].time - time0 <= el) i++;
    } else {
      i = Math.min(rows.length - 1, i0 + Math.floor(el * 60));
    }
    if (i !== t.index) seek(i);
    if (i >= rows.length - 1) { stopPlay(); return; }
    playing.raf = requestAnimationFrame(step);
  };
  playing = { raf: requestAnimationFrame(step) };
  $("trial-play").textContent = "pause";
}

function bindTrialControls() {
  $("trial-scrub").addEventListener("input", (e) => seek(Number(e.target.value)));
  $("trial-play").addEventListener("click", () => (playing ? stopPlay() : startPlay()));
  $("trial-example").addEventListener("click", () => loadTrial("trials/gait-pig-nz-right-hip.json").catch(showTrialError));
  $("trial-file").addEventListener("change", async (e) => {
    const file = e.target.files[0];
    if (!file) return;
    try {
      attachTrial(JSON.parse(await file.text()));
    } catch (err) {
      showTrialError(err);
    }
  });
}

// ---------------------------------------------------------------- the hook

function normSequence(s) {
  const seq = String(s).toUpperCase();
  if (!SEQUENCES.includes(seq)) throw new Error(`set: unknown sequence ${JSON.stringify(s)} (one of ${SEQUENCES.join(", ")})`);
  return seq;
}
function normForm(s) {
  const form = String(s).toLowerCase().replace("_", "-");
  if (!FORMS.includes(form)) throw new Error(`set: unknown form ${JSON.stringify(s)} (one of ${FORMS.join(", ")})`);
  return form;
}

/** set({sequence, form, angles, degrees}): any subset, the others keep their
 * values; `degrees` is the unit of the angles given (radians without it) and
 * becomes the display unit. Leaves a trial's frame. */
function set(opts = {}) {
  const seq = opts.sequence !== undefined ? normSequence(opts.sequence) : null;
  const form = opts.form !== undefined ? normForm(opts.form) : null;
  let angles = null;
  if (opts.angles !== undefined) {
    const a = Array.from(opts.angles ?? []);
    if (a.length !== 3 || !a.every((v) => typeof v === "number" && Number.isFinite(v))) {
      throw new TypeError(`set: angles must be 3 finite numbers, got ${JSON.stringify(opts.angles)}`);
    }
    angles = opts.degrees ? a.map((v) => v * DEG) : a;
  }
  detach();
  if (seq) st.sequence = seq;
  if (form) st.form = form;
  if (angles) st.angles = angles;
  if (opts.degrees !== undefined) st.degrees = !!opts.degrees;
  update();
  return state();
}

/** What the page shows, for checks: angles in radians, matrix row-major. */
function state() {
  const c = last ?? compute();
  const t = st.trial;
  return {
    sequence: st.sequence,
    form: st.form,
    angles: c.angles ? c.angles.slice() : null,
    matrix: c.matrix ? Array.from(c.matrix) : null,
    locked: c.locked,
    alternative: c.alternative ? c.alternative.slice() : null,
    formula: formulasNow().matrix,
    lockDistance: c.angles ? c.lockDistance : null,
    degrees: st.degrees,
    frames: frameCount,
    trial: t
      ? { rows: t.data.rows.length, index: t.index, attached: t.attached, frame: t.data.rows[t.index].frame, reported: t.data.rows[t.index].angles }
      : null,
  };
}

fillSelects();
buildAngleRows();
bindTrialControls();
window.addEventListener("resize", resize);
update();
resize();
window.explorer = { set, state, loadTrial, seek, sequences: SEQUENCES.slice(), forms: FORMS.slice() };
