// The built explorer (explorer/dist/) in headless Chromium, driven through
// window.explorer: the matrix is the module's compose, the other solution
// gives the same matrix, the lock is flagged at the lock, KaTeX renders the
// sequence's formulas, the WebGL canvas is drawn and follows the angles, a
// trial from `rotseq joint-angles --format json` loads and seeks, and the
// page logs no error and asks for nothing off 127.0.0.1. Writes a
// screenshot to $EXPLORER_SCREENSHOT, else target/ci/explorer.png
// (EXPLORER_SCREENSHOT=docs/explorer.png renews the README's).
//
//   npm --prefix explorer ci && npm --prefix explorer run build
//   ROTSEQ_BIN=target/debug/rotseq node --test explorer/test/
//
// Needs Debian's chromium ($CHROMIUM, else /usr/bin/chromium) and the
// rotseq binary ($ROTSEQ_BIN, else target/release/rotseq, else
// target/debug/rotseq) to write the trial; a missing one fails the test.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { execFileSync } from "node:child_process";
import { createServer } from "node:http";
import { existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync, statSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { dirname, extname, isAbsolute, join, normalize, resolve, sep } from "node:path";
import { fileURLToPath, pathToFileURL } from "node:url";
import puppeteer from "puppeteer-core";

const here = dirname(fileURLToPath(import.meta.url));
const explorer = resolve(here, "..");
const root = resolve(explorer, "..");
const dist = join(explorer, "dist");

function rotseqBinary() {
  const env = process.env.ROTSEQ_BIN;
  if (env) {
    const bin = isAbsolute(env) ? env : resolve(process.env.INIT_CWD || process.cwd(), env);
    assert.ok(existsSync(bin), `ROTSEQ_BIN=${env}: no such file`);
    return bin;
  }
  for (const p of ["target/release/rotseq", "target/debug/rotseq"]) {
    if (existsSync(join(root, p))) return join(root, p);
  }
  throw new Error("no rotseq binary: set ROTSEQ_BIN or build the CLI");
}

const chromium = process.env.CHROMIUM || "/usr/bin/chromium";
const TYPES = { ".html": "text/html", ".js": "text/javascript", ".css": "text/css", ".json": "application/json",
  ".woff2": "font/woff2", ".woff": "font/woff", ".ttf": "font/ttf", ".png": "image/png" };

let server, base, browser, page, mod, tmp, trial;
const problems = []; // console errors, page errors, failed or outside requests

/** The largest absolute difference of two equally long number arrays. */
function maxDiff(a, b) {
  assert.equal(a.length, b.length);
  return Math.max(...a.map((v, i) => Math.abs(v - b[i])));
}

const key = (s) => `${s.sequence.toLowerCase()}_${s.form.replace("-", "_")}`;

before(async () => {
  assert.ok(existsSync(join(dist, "index.html")), "explorer/dist/index.html is missing: npm --prefix explorer run build");
  assert.ok(existsSync(chromium), `${chromium} is missing: apt-get install -y chromium`);
  mod = await import(pathToFileURL(join(explorer, "src", "rotseq.mjs")).href);
  tmp = mkdtempSync(join(tmpdir(), "rotseq-explorer-"));
  const bin = rotseqBinary();
  const trialPath = join(tmp, "trial.json");
  execFileSync(bin, ["joint-angles", join(root, "tests/data/c3d-org-sample03/gait-pig-nz.c3d"),
    "--preset", "pig-right-hip", "--proximal", "PELO,PELA,PELL,PELP", "--distal", "RFEO,RFEA,RFEL,RFEP",
    "--degrees", "--output", trialPath], { stdio: ["ignore", "ignore", "pipe"] });
  trial = JSON.parse(readFileSync(trialPath, "utf8"));

  server = createServer((req, res) => {
    const url = new URL(req.url, "http://127.0.0.1");
    let file = url.pathname === "/test-trial.json" ? trialPath : normalize(join(dist, decodeURIComponent(url.pathname)));
    if (file !== trialPath && !(file + sep).startsWith(dist + sep)) { res.writeHead(403).end(); return; }
    if (existsSync(file) && statSync(file).isDirectory()) file = join(file, "index.html");
    if (!existsSync(file)) { res.writeHead(404).end(); return; }
    res.writeHead(200, { "content-type": TYPES[extname(file)] ?? "application/octet-stream" });
    res.end(readFileSync(file));
  });
  await new Promise((ok) => server.listen(0, "127.0.0.1", ok));
  base = `http://127.0.0.1:${server.address().port}/`;

  browser = await puppeteer.launch({
    executablePath: chromium,
    headless: "shell", // passes --headless
    userDataDir: join(tmp, "profile"),
    args: ["--no-sandbox", "--disable-gpu", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
      "--disable-background-networking", "--disable-component-update", "--disable-sync", "--no-first-run"],
  });
  page = await browser.newPage();
  await page.setViewport({ width: 1400, height: 1000 });
  page.on("console", (m) => { if (m.type() === "error") problems.push(`console: ${m.text()}`); });
  page.on("pageerror", (e) => problems.push(`page error: ${e.message}`));
  page.on("requestfailed", (r) => problems.push(`request failed: ${r.url()}`));
  await page.setRequestInterception(true);
  page.on("request", (r) => {
    const u = r.url();
    if (u.startsWith(base) || u.startsWith("data:") || u.startsWith(`blob:${base.slice(0, -1)}`)) r.continue();
    else { problems.push(`outside request: ${u}`); r.abort(); }
  });
  await page.goto(base, { waitUntil: "networkidle0" });
  await page.waitForFunction(() => window.explorer !== undefined);
  await page.evaluate(() => document.fonts.ready);
});

after(async () => {
  await browser?.close();
  server?.close();
  if (tmp) rmSync(tmp, { recursive: true, force: true });
});

const set = (o) => page.evaluate((o) => window.explorer.set(o), o);
const state = () => page.evaluate(() => window.explorer.state());

/** Angles inside each form's principal ranges, from a fixed-seed generator. */
function* cases() {
  let s = 12345;
  const rnd = () => ((s = (s * 1103515245 + 12345) % 2147483648) / 2147483648);
  for (const sequence of ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"]) {
    for (const form of ["frame-intrinsic", "frame-extrinsic", "vector-intrinsic", "vector-extrinsic"]) {
      const euler = sequence[0] === sequence[2];
      const a2 = euler ? 0.1 + rnd() * (Math.PI - 0.2) : -1.4 + rnd() * 2.8;
      yield { sequence, form, angles: [-3 + rnd() * 6, a2, -3 + rnd() * 6] };
    }
  }
}

test("the page lists the 12 sequences and 4 forms, in the CLI's spelling", async () => {
  const { sequences, forms } = await page.evaluate(() => ({ sequences: window.explorer.sequences, forms: window.explorer.forms }));
  assert.equal(sequences.length, 12);
  assert.deepEqual(forms, ["frame-intrinsic", "frame-extrinsic", "vector-intrinsic", "vector-extrinsic"]);
  assert.equal(trial.form, "frame-intrinsic"); // the CLI's own spelling, as the page takes it
});

test("matrix = the module's compose, alternative gives the same matrix, for all 48 forms", async () => {
  let worstCompose = 0;
  let worstAlt = 0;
  for (const c of cases()) {
    const s = await set(c);
    assert.equal(s.sequence, c.sequence);
    assert.equal(s.form, c.form);
    assert.deepEqual(s.angles, c.angles);
    const m = mod[`${key(c)}_compose`](c.angles);
    worstCompose = Math.max(worstCompose, maxDiff(s.matrix, m));
    assert.equal(s.locked, mod[`${key(c)}_decompose`](m).locked);
    assert.equal(s.locked, false);
    assert.ok(Array.isArray(s.alternative), `${key(c)}: no alternative`);
    assert.ok(maxDiff(s.alternative, c.angles) > 0.1, `${key(c)}: the alternative is the same solution`);
    worstAlt = Math.max(worstAlt, maxDiff(mod[`${key(c)}_compose`](s.alternative), s.matrix));
    assert.equal(s.formula, mod.formulas[key(c)].matrix);
  }
  console.log(`48 forms: |matrix - compose| <= ${worstCompose.toExponential(2)}, |compose(alternative) - matrix| <= ${worstAlt.toExponential(2)}`);
  assert.ok(worstCompose <= 1e-15);
  assert.ok(worstAlt <= 1e-14);
});

test("set keeps what it is not given; degrees is the unit of the angles given; case of the sequence", async () => {
  await set({ sequence: "zyx", form: "vector-extrinsic", angles: [10, 20, 30], degrees: true });
  let s = await state();
  assert.equal(s.sequence, "ZYX");
  assert.deepEqual(s.angles, [10, 20, 30].map((d) => d * (Math.PI / 180)));
  s = await set({ form: "frame-extrinsic" });
  assert.equal(s.sequence, "ZYX");
  assert.deepEqual(s.angles, [10, 20, 30].map((d) => d * (Math.PI / 180)));
  s = await set({ angles: [0.1, 0.2, 0.3] });
  assert.equal(s.form, "frame-extrinsic");
  assert.deepEqual(s.angles, [0.1, 0.2, 0.3]);
  await assert.rejects(set({ sequence: "XXY" }), /unknown sequence/);
  await assert.rejects(set({ angles: [1, 2] }), /3 finite numbers/);
  assert.deepEqual((await state()).angles, [0.1, 0.2, 0.3]);
});

test("the lock: flagged at ZXY frame-intrinsic a2 = 90 deg, warned near it, not away from it", async () => {
  let s = await set({ sequence: "ZXY", form: "frame-intrinsic", angles: [30, 90, 20], degrees: true });
  assert.equal(s.locked, true);
  assert.equal(mod.zxy_frame_intrinsic_decompose(s.matrix).locked, true);
  assert.equal(s.alternative, null);
  let ui = await page.evaluate(() => ({
    banner: !document.getElementById("lock-banner").hidden && document.getElementById("lock-banner").className,
    text: document.getElementById("lock-banner").textContent,
    flag: document.getElementById("lock-flag").textContent,
  }));
  assert.equal(ui.banner, "warn-lock");
  assert.match(ui.text, /GIMBAL LOCK/);
  assert.equal(ui.flag, "locked");
  s = await set({ angles: [30, 85, 20], degrees: true });
  assert.equal(s.locked, false);
  assert.ok(Math.abs(s.lockDistance - 5 * Math.PI / 180) < 1e-12);
  ui = await page.evaluate(() => document.getElementById("lock-banner").className);
  assert.equal(ui, "warn-near");
  s = await set({ angles: [30, 40, 20], degrees: true });
  assert.equal(s.locked, false);
  assert.equal(await page.evaluate(() => document.getElementById("lock-banner").hidden), true);
  // an Euler sequence locks at a2 = 0
  s = await set({ sequence: "ZXZ", angles: [30, 0, 20], degrees: true });
  assert.equal(s.locked, true);
  assert.equal(s.alternative, null);
});

/** The LaTeX of the KaTeX output in #formula-matrix, and the count of .katex elements. */
const katexNow = () => page.evaluate(() => ({
  count: document.querySelectorAll("#formulas .katex").length,
  annotation: document.querySelector("#formula-matrix annotation")?.textContent,
  html: document.getElementById("formula-matrix").innerHTML,
  // KaTeX's own fonts: a glyph span measured in KaTeX_Main
  fontsLoaded: document.fonts.check("16px KaTeX_Main"),
}));

test("KaTeX renders the sequence's formulas and changes with the sequence", async () => {
  const a = await (async () => { await set({ sequence: "ZXY", form: "frame-intrinsic" }); return katexNow(); })();
  const b = await (async () => { await set({ sequence: "XYX", form: "frame-intrinsic" }); return katexNow(); })();
  assert.ok(a.count >= 8, `only ${a.count} .katex elements`);
  assert.equal(a.annotation, mod.formulas.zxy_frame_intrinsic.matrix);
  assert.equal(b.annotation, mod.formulas.xyx_frame_intrinsic.matrix);
  assert.notEqual(a.html, b.html);
  assert.equal(a.fontsLoaded, true);
  const angles = await page.evaluate(() => [0, 1, 2].map((i) => document.querySelector(`#fa${i} annotation`).textContent));
  assert.deepEqual(angles, mod.formulas.xyx_frame_intrinsic.angles);
});

/** The WebGL canvas's pixels: a data URL and the count of non-white and of red pixels. */
const canvasNow = () => page.evaluate(async () => {
  const c = document.querySelector("#view canvas");
  const gl = c.getContext("webgl2") || c.getContext("webgl");
  const url = c.toDataURL("image/png");
  const img = new Image();
  img.src = url;
  await img.decode();
  const cv = document.createElement("canvas");
  cv.width = img.width;
  cv.height = img.height;
  const g = cv.getContext("2d");
  g.drawImage(img, 0, 0);
  const d = g.getImageData(0, 0, cv.width, cv.height).data;
  let ink = 0, red = 0;
  for (let i = 0; i < d.length; i += 4) {
    if (d[i] < 245 || d[i + 1] < 245 || d[i + 2] < 245) ink++;
    if (d[i] > 150 && d[i + 1] < 90 && d[i + 2] < 90) red++;
  }
  return { url, ink, red, lost: gl ? gl.isContextLost() : null, w: c.width, h: c.height };
});

test("the WebGL canvas is drawn and changes when the angles change", async () => {
  await set({ sequence: "ZXY", form: "frame-intrinsic", angles: [20, 30, 40], degrees: true });
  const a = await canvasNow();
  await set({ angles: [-60, 10, 110], degrees: true });
  const b = await canvasNow();
  await set({ angles: [20, 30, 40], degrees: true });
  const c = await canvasNow();
  assert.equal(a.lost, false);
  assert.ok(a.w > 300 && a.h > 300);
  const px = a.w * a.h;
  console.log(`canvas ${a.w}x${a.h}: ${a.ink} drawn pixels (${(100 * a.ink / px).toFixed(1)}%), ${a.red} red`);
  assert.ok(a.ink > px * 0.01, `only ${a.ink} drawn pixels`);
  assert.ok(a.red > 200, `only ${a.red} red pixels: the x axes are not drawn`);
  assert.notEqual(a.url, b.url);
  assert.equal(a.url, c.url); // the same angles draw the same picture
});

test("a trial from rotseq joint-angles loads and seeks", async () => {
  const info = await page.evaluate(() => window.explorer.loadTrial("/test-trial.json"));
  assert.equal(info.rows, trial.rows.length);
  let s = await state();
  assert.equal(s.sequence, trial.sequence);
  assert.equal(s.form, trial.form);
  assert.equal(s.trial.index, 0);
  const n = trial.rows.length;
  const shots = [];
  for (const i of [0, 1, Math.floor(n / 3), Math.floor(n / 2), n - 1]) {
    s = await page.evaluate((i) => window.explorer.seek(i), i);
    const row = trial.rows[i];
    assert.equal(s.trial.index, i);
    assert.equal(s.trial.frame, row.frame);
    assert.deepEqual(s.angles, row.raw);
    const f = key(s);
    assert.deepEqual(s.matrix, mod[`${f}_compose`](row.raw));
    // the decomposition rebuilds the JSON's T_c
    assert.ok(maxDiff(s.matrix, row.T_c) < 1e-12, `row ${i}: compose(raw) is not T_c`);
    assert.equal(s.locked, mod[`${f}_decompose`](s.matrix).locked);
    // the reported angles are the raw ones with the preset's signs, in degrees
    assert.ok(maxDiff(row.angles, row.raw.map((r, k) => (r * trial.signs[k] * 180) / Math.PI)) < 1e-9);
    shots.push((await canvasNow()).url);
  }
  assert.notEqual(shots[2], shots[3]);
  await assert.rejects(page.evaluate((n) => window.explorer.seek(n), n), /not in 0\.\./);
  const curve = await page.evaluate(() => {
    const c = document.getElementById("curves");
    const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
    let ink = 0;
    for (let i = 3; i < d.length; i += 4) if (d[i] > 0) ink++;
    return ink;
  });
  assert.ok(curve > 1000, `the angle curves drew ${curve} pixels`);
  const text = await page.evaluate(() => document.getElementById("trial-reported").textContent);
  for (const name of trial.names) assert.ok(text.includes(name), `the readout lacks ${name}`);
});

test("a trial's missing frame shows as missing; a trial that is not one is refused", async () => {
  const rows = trial.rows.slice(0, 3).map((r) => ({ ...r }));
  rows[1] = { ...rows[1], angles: null, raw: null, lock: "missing", T_c: null };
  const missing = { ...trial, rows };
  const bad = { ...trial, sequence: "XXZ" };
  const r = await page.evaluate(async (missing, bad) => {
    const url = (o) => URL.createObjectURL(new Blob([JSON.stringify(o)], { type: "application/json" }));
    await window.explorer.loadTrial(url(missing));
    const s = window.explorer.seek(1);
    const back = window.explorer.seek(2);
    let err = null;
    try { await window.explorer.loadTrial(url(bad)); } catch (e) { err = e.message; }
    return { s, back, err, after: window.explorer.state() };
  }, missing, bad);
  assert.equal(r.s.angles, null);
  assert.equal(r.s.matrix, null);
  assert.equal(r.s.alternative, null);
  assert.deepEqual(r.back.angles, rows[2].raw);
  assert.match(r.err, /unknown sequence "XXZ"/);
  assert.deepEqual(r.after.angles, rows[2].raw); // the refused file left the loaded trial alone
  await page.evaluate(() => window.explorer.loadTrial("/test-trial.json"));
});

test("by hand: dragging the a2 slider to 90 deg shows the lock; the bundled example trial loads and plays", async () => {
  await set({ sequence: "ZXY", form: "frame-intrinsic", angles: [30, 40, 20], degrees: true });
  const slide = (v) => page.evaluate((v) => {
    const r = document.querySelectorAll("#angle-rows input[type=range]")[1];
    r.value = String(v);
    r.dispatchEvent(new Event("input"));
    return { max: r.max, banner: document.getElementById("lock-banner").className, state: window.explorer.state() };
  }, v);
  let r = await slide(85);
  assert.equal(r.max, "90");
  assert.equal(r.banner, "warn-near");
  assert.equal(r.state.locked, false);
  r = await slide(90);
  assert.equal(r.state.angles[1], Math.PI / 2);
  assert.equal(r.state.locked, true);
  assert.equal(r.banner, "warn-lock");
  // in radians the slider reaches pi/2 itself too
  await set({ angles: [0.5, 0.7, 0.2], degrees: false });
  r = await slide(String(Math.PI / 2));
  assert.equal(r.max, String(Math.PI / 2));
  assert.equal(r.state.angles[1], Math.PI / 2);
  assert.equal(r.state.locked, true);
  await page.click("#trial-example");
  await page.waitForFunction(() => window.explorer.state().trial?.index === 0 && window.explorer.state().trial.attached);
  const s = await state();
  assert.equal(s.sequence, "YXZ");
  assert.equal(s.trial.rows, trial.rows.length);
  assert.deepEqual(s.angles, trial.rows[0].raw); // the bundled trial is this one
  await page.click("#trial-play");
  await page.waitForFunction(() => window.explorer.state().trial.index >= 5, { timeout: 10000 });
  await page.click("#trial-play"); // pause
  const i = (await state()).trial.index;
  await new Promise((ok) => setTimeout(ok, 300));
  assert.equal((await state()).trial.index, i);
});

test("a screenshot; the page logged no errors", async () => {
  await page.evaluate(() => window.explorer.seek(Math.floor(window.explorer.state().trial.rows * 0.4)));
  await set({ sequence: "ZXY", form: "frame-intrinsic", angles: [35, 82, 25], degrees: true });
  const png = await page.screenshot({ fullPage: true, type: "png" });
  const out = process.env.EXPLORER_SCREENSHOT
    ? resolve(process.env.INIT_CWD || process.cwd(), process.env.EXPLORER_SCREENSHOT)
    : join(root, "target", "ci", "explorer.png");
  mkdirSync(dirname(out), { recursive: true });
  writeFileSync(out, png);
  assert.deepEqual(problems, []);
});
