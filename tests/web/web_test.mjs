// tests/web/web_test.mjs: rasterstep's page in a real browser (tools/web --test; docs/web.md).
//
// Serves build-web/ on 127.0.0.1, drives Debian's chromium headless over the DevTools
// protocol (puppeteer-core), presses keys as a student does and reads what the app drew
// from the page's hook (window.rasterstep.state(): the layout report of the last frame).
// Each case has its own time limit; nothing reaches past 127.0.0.1.
//
//   node tests/web/web_test.mjs --test      the cases; exit 1 if any fails
//   node tests/web/web_test.mjs --figures   docs/web.md's figures (bytes, load, frame times, wasm speed)
import http from "node:http";
import fs from "node:fs";
import path from "node:path";
import zlib from "node:zlib";
import { execFileSync } from "node:child_process";
import { fileURLToPath } from "node:url";
import puppeteer from "puppeteer-core";

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../..");
const site = path.join(root, "build-web");
const shots = path.join(site, "shots");
const mode = process.argv[2] || "--test";
fs.mkdirSync(shots, { recursive: true });

// A static server for build-web/, on a free port of 127.0.0.1; it counts what it sent.
const types = { ".html": "text/html", ".js": "text/javascript", ".wasm": "application/wasm", ".data": "application/octet-stream", ".png": "image/png" };
let sent = {};
const server = http.createServer((req, res) => {
  const name = decodeURIComponent(new URL(req.url, "http://x").pathname).replace(/^\/+/, "") || "index.html";
  const file = path.join(site, name);
  if (!file.startsWith(site) || !fs.existsSync(file) || !fs.statSync(file).isFile()) {
    res.writeHead(404);
    return res.end();
  }
  const body = fs.readFileSync(file);
  sent[name] = body.length;
  res.writeHead(200, { "Content-Type": types[path.extname(file)] || "application/octet-stream" });
  res.end(body);
});
await new Promise((ok) => server.listen(0, "127.0.0.1", ok));
const base = `http://127.0.0.1:${server.address().port}/`;

const browser = await puppeteer.launch({
  executablePath: "/usr/bin/chromium",
  headless: "new",
  args: ["--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--disable-background-networking",
         "--disable-component-update", "--disable-sync", "--no-first-run", "--disable-quic", "--disable-features=Translate"],
});

// A page at a size (the canvas is the viewport less the page's 31-pixel bar), with its
// console errors kept.
async function open(query, width = 1280, height = 800, { context = null, ratio = 1 } = {}) {
  const page = await (context || browser).newPage();
  await page.setViewport({ width, height: height + 31, deviceScaleFactor: ratio });
  page.errors = [];
  page.on("console", (m) => { if (m.type() === "error" && !/favicon/.test(m.text()) && !/404/.test(m.text())) page.errors.push(m.text()); });
  page.on("pageerror", (e) => page.errors.push(e.message));
  await page.goto(base + query);
  await page.waitForFunction("window.rasterstep && window.rasterstep.ready", { timeout: 60000 });
  await settle(page);
  return page;
}
const sleep = (ms) => new Promise((ok) => setTimeout(ok, ms));
const state = (page) => page.evaluate(() => window.rasterstep.state());
// Waits until the app has drawn a few frames since now.
async function settle(page, frames = 4) {
  await page.evaluate((n) => new Promise((ok) => {
    let left = n;
    const next = () => (--left <= 0 ? ok() : requestAnimationFrame(next));
    requestAnimationFrame(next);
  }), frames);
  await sleep(150);
}
async function until(page, test, what, ms = 20000) {
  const end = Date.now() + ms;
  for (;;) {
    const s = await state(page);
    if (test(s)) return s;
    if (Date.now() > end) throw new Error(`${what}: not within ${ms} ms; the page shows ${JSON.stringify({ lesson: s.lesson, step: s.step, timelineStep: s.timelineStep, scene: s.scene, error: s.error, lessonError: s.lessonError })}`);
    await sleep(100);
  }
}
async function press(page, key, times = 1) {
  for (let i = 0; i < times; ++i) {
    await page.keyboard.press(key);
    await settle(page, 2);
  }
}

const cases = [];
const test = (name, limitSeconds, body) => cases.push({ name, limitSeconds, body });
function check(ok, what) { if (!ok) throw new Error(what); }

const lessons = fs.readdirSync(path.join(root, "lessons")).filter((f) => /^\d\d-.*\.json$/.test(f)).sort()
  .map((f) => { const l = JSON.parse(fs.readFileSync(path.join(root, "lessons", f), "utf8")); return { id: l.id, steps: l.steps.length }; });

test("the tiler lesson: the right arrow steps the timeline, space plays, Page Down the lesson, the address follows", 90, async () => {
  const page = await open("?lesson=tiler&step=1");
  let s = await state(page);
  check(s.lesson === "tiler" && s.step === 1 && s.mode === "lesson", `opened at ${s.lesson} step ${s.step}, mode ${s.mode}`);
  await page.click("canvas", { offset: { x: 400, y: 700 } }).catch(() => {});
  const t0 = s.timelineStep;
  await press(page, "ArrowRight");
  s = await until(page, (x) => x.timelineStep === t0 + 1, "the right arrow moves the timeline one step");
  await press(page, "Space");
  s = await until(page, (x) => x.playing && x.timelineStep > t0 + 3, "space plays the timeline");
  await press(page, "Space");
  s = await until(page, (x) => !x.playing, "space again pauses it");
  await press(page, "PageDown");
  s = await until(page, (x) => x.step === 2, "Page Down goes to step 2");
  await sleep(200);
  check(new URL(page.url()).search === "?lesson=tiler&step=2", `the address says ${new URL(page.url()).search}, not ?lesson=tiler&step=2`);
  await page.screenshot({ path: path.join(shots, "tiler-step2-1280x800.png") });
  check(page.errors.length === 0, "console errors: " + page.errors.join(" | "));
  await page.close();
});

test("every lesson opens at its first and last step, Page Down walks every step, each with its OpenGL picture", 500, async () => {
  const ok = (s, l, step) => {
    check(s.lesson === l.id && s.step === step, `${l.id}: expected step ${step}, the page shows ${s.lesson} step ${s.step}`);
    check(!s.lessonError && !s.error, `${l.id} step ${step}: ${s.lessonError || s.error}`);
    check(s.glShipped, `${l.id} step ${step}: no OpenGL picture shipped for its scene (fingerprint ${s.fingerprint})`);
    check(Object.keys(s.panels).length > 0 && s.focus.length > 0, `${l.id} step ${step}: no panel drawn`);
  };
  for (const l of lessons) {
    const page = await open(`?lesson=${l.id}&step=1`);
    ok(await state(page), l, 1);
    await page.screenshot({ path: path.join(shots, `${l.id}-1.png`) });
    for (let step = 2; step <= l.steps; ++step) {
      await press(page, "PageDown");
      ok(await until(page, (x) => x.step === step, `${l.id}: Page Down to step ${step}`), l, step);
    }
    check(page.errors.length === 0, `${l.id}: console errors: ${page.errors.join(" | ")}`);
    await page.close();
    const last = await open(`?lesson=${l.id}&step=${l.steps}`);
    ok(await state(last), l, l.steps);
    check(last.errors.length === 0, `${l.id} step ${l.steps}: console errors: ${last.errors.join(" | ")}`);
    await last.close();
  }
});

test("a link with ?lesson=camera&step=3 opens there, and a wrong one says why in the app", 60, async () => {
  let page = await open("?lesson=camera&step=3");
  let s = await state(page);
  check(s.lesson === "camera" && s.step === 3, `opened ${s.lesson} step ${s.step}`);
  await page.close();
  page = await open("?lesson=nosuch&step=1");
  s = await state(page);
  check(/nosuch/.test(s.lessonError), `a lesson that does not exist: the app says "${s.lessonError}"`);
  await page.close();
});

test("a bad file gives its one-line error and leaves the open scene open; an OBJ and a PNG open", 90, async () => {
  const page = await open("?scene=teapot");
  let s = await state(page);
  const before = s.scene;
  check(/teapot\.json$/.test(before), `?scene=teapot opened ${before}`);
  const bad = path.join(shots, "bad-scene.json");
  fs.writeFileSync(bad, '{ "width": 64, "height": -3 }');
  const input = await page.$("#file");
  await input.uploadFile(bad);
  s = await until(page, (x) => x.error !== "", "the bad scene's error");
  check(/bad-scene\.json/.test(s.error) && /height/.test(s.error) && !s.error.includes("\n"), `the error line: "${s.error}"`);
  check(s.scene === before, `the open scene changed to ${s.scene}`);
  check(s.panels.scene && s.panels.scene.front, "the scene panel (its error) is not in front");
  await page.screenshot({ path: path.join(shots, "bad-file.png") });
  await input.uploadFile(path.join(root, "assets", "teapot.obj"));
  s = await until(page, (x) => /teapot\.obj$/.test(x.scene), "the OBJ opens");
  check(s.error === "", `the OBJ: ${s.error}`);
  await input.uploadFile(path.join(root, "assets", "mandrill.png"));
  s = await until(page, (x) => /mandrill\.png$/.test(x.scene), "the PNG opens");
  check(s.error === "" && !s.glShipped, `the PNG: error "${s.error}", OpenGL picture ${s.glShipped} (none is shipped of a student's file)`);
  await page.screenshot({ path: path.join(shots, "mandrill-opened.png") });
  check(page.errors.length === 0, "console errors: " + page.errors.join(" | "));
  await page.close();
});

test("a student's progress survives a reload", 60, async () => {
  const context = await browser.createBrowserContext();
  let page = await open("?lesson=tiler&step=4", 1280, 800, { context });
  await page.waitForFunction("window.rasterstep.saves > 0", { timeout: 10000 });
  await sleep(500);  // (IndexedDB writes behind the page)
  await page.goto(base + "?lesson=tiler");
  await page.waitForFunction("window.rasterstep && window.rasterstep.ready", { timeout: 60000 });
  await settle(page);
  const s = await state(page);
  check(s.lesson === "tiler" && s.step === 4, `after a reload with no step, the tiler is at step ${s.step}, not the 4 the student left`);
  await page.close();
  await context.close();
});

test("the tiler's stage view is core's same picture as the desktop app's", 120, async () => {
  const page = await open("?lesson=tiler&step=3");
  const s = await state(page);
  const web = path.join(shots, "tiler-3-web.png");
  await page.screenshot({ path: web, clip: { x: 0, y: 31, width: 1280, height: 800 } });
  await page.close();
  const desk = path.join(shots, "tiler-3-desktop.png"), deskReport = path.join(shots, "tiler-3-desktop.json");
  execFileSync("xvfb-run", ["-a", "-s", "-screen 0 1280x800x24", path.join(root, "build", "rasterstep"), "--lesson", "tiler", "--step", "3",
    "--window-size", "1280x800", "--screenshot", desk, "--layout-report", deskReport],
    { env: { ...process.env, RASTERSTEP_NO_PROGRESS: "1" }, stdio: "ignore", timeout: 60000 });
  const d = JSON.parse(fs.readFileSync(deskReport, "utf8"));
  const a = s.panels.stage.picture, b = d.panels.stage.picture;
  check(JSON.stringify(a) === JSON.stringify(b), `the stage picture is at ${a} on the page, ${b} on the desktop`);
  const [x0, y0, x1, y1] = a.map(Math.round);
  // Both PNGs through ImageMagick into raw RGB, the stage picture's rectangle only.
  const raw = (file) => execFileSync("convert", [file, "-crop", `${x1 - x0}x${y1 - y0}+${x0}+${y0}`, "+repage", "-depth", "8", "rgb:-"], { maxBuffer: 1 << 26 });
  const p = raw(web), q = raw(desk);
  check(p.length === q.length, "the crops differ in size");
  const cw = x1 - x0, ch = y1 - y0;
  const diff = (i) => Math.max(Math.abs(p[i] - q[i]), Math.abs(p[i + 1] - q[i + 1]), Math.abs(p[i + 2] - q[i + 2]));
  let differ = 0, far = 0;
  for (let i = 0; i < p.length; i += 3) {
    if (diff(i) > 0) ++differ;
    if (diff(i) > 48) ++far;
  }
  const total = p.length / 3;
  // The big pixels themselves: the screen pixel at each one's center (the overlay's lines,
  // marks and labels cross a few of them, and ImGui's lines are rasterized by each GL).
  const [bw, bh] = s.stageSize;
  let centers = 0, centersDiffer = 0;
  for (let j = 0; j < bh; ++j)
    for (let i = 0; i < bw; ++i) {
      const x = Math.floor((i + 0.5) * cw / bw), y = Math.floor((j + 0.5) * ch / bh);
      ++centers;
      if (diff((y * cw + x) * 3) > 8) ++centersDiffer;
    }
  console.log(`    stage view ${cw} x ${ch}: ${differ} of ${total} screen pixels differ (${far} by more than 48 levels); ` +
              `${centersDiffer} of ${centers} big pixels' centers differ`);
  fs.writeFileSync(path.join(shots, "stage-compare.json"), JSON.stringify({ total, differ, far, centers, centersDiffer }) + "\n");
  check(centersDiffer <= centers * 0.02, `${centersDiffer} of ${centers} big pixels differ from the desktop's`);
  check(far <= total * 0.01, `${far} of ${total} stage pixels differ by more than 48 levels from the desktop's`);
});

test("the chart: the committed one at once on the Phong lesson's chart step; measuring steps between frames", 150, async () => {
  let page = await open("?lesson=phong&step=5");
  let s = await until(page, (x) => x.chart.points === 104, "the committed chart's 104 points", 10000);
  check(s.focus[0] === "chart" && s.panels.chart && s.panels.chart.picture, "the chart is not in front with its plot");
  await page.screenshot({ path: path.join(shots, "phong-chart-committed.png") });
  await page.close();
  page = await open("?scene=teapot&measure=1");
  s = await until(page, (x) => x.chart.measuring && x.chart.total > 0, "a quick measurement starts");
  const total = s.chart.total;
  s = await until(page, (x) => x.chart.done >= 3, "three points measured, a frame apart", 120000);
  check(s.chart.total === total, "the measurement's plan changed under way");
  await page.screenshot({ path: path.join(shots, "chart-measuring.png") });
  check(page.errors.length === 0, "console errors: " + page.errors.join(" | "));
  await page.close();
});

test("screenshots at 1280 x 800 and 1920 x 1080, presentation too", 120, async () => {
  for (const [w, h] of [[1280, 800], [1920, 1080]]) {
    for (const q of [`?lesson=tiler&step=3&font=2`, `?lesson=shadow-buffer&step=2&font=1.5`, `?lesson=camera&step=2&font=2&present=1`]) {
      const page = await open(q, w, h);
      const s = await state(page);
      check(s.window[0] === w && s.window[1] === h, `${q}: the app's window is ${s.window}, the canvas ${w} x ${h}`);
      check(s.labelOverlaps === 0 && s.brokenNumbers === 0, `${q} at ${w} x ${h}: ${s.labelOverlaps} overlapping labels, ${s.brokenNumbers} broken numbers`);
      const name = q.replace(/[?&=]/g, "_").replace(/^_/, "");
      await page.screenshot({ path: path.join(shots, `${name}-${w}x${h}.png`) });
      check(page.errors.length === 0, "console errors: " + page.errors.join(" | "));
      await page.close();
    }
  }
  // A screen of twice the pixels (a laptop's retina display): the canvas has the device's
  // pixels, and the font is twice as large, times the address's font.
  const hi = await open("?lesson=tiler&step=3&font=1.25", 1280, 800, { ratio: 2 });
  const t = await state(hi);
  check(t.window[0] === 2560 && t.window[1] === 1600, `at a pixel ratio of 2 the app's window is ${t.window}, not 2560 x 1600`);
  check(t.font === Math.round(13 * 2.5), `at a pixel ratio of 2 and font 1.25 the font is ${t.font} pixels, not ${Math.round(13 * 2.5)}`);
  await hi.screenshot({ path: path.join(shots, "tiler-3-ratio2.png") });
  await hi.close();
  // The window follows the browser's: a resize reaches the app.
  const page = await open("?lesson=tiler&step=1", 1280, 800);
  await page.setViewport({ width: 1000, height: 700 + 31 });
  await until(page, (x) => x.window[0] === 1000 && x.window[1] === 700, "the app follows a resize to 1000 x 700");
  await page.close();
});

async function figures() {
  const out = {};
  // Bytes: what a first visit transfers, and gzip's size of it (what a server compresses).
  sent = {};
  const t0 = Date.now();
  const page = await open("?lesson=tiler&step=1");
  out.loadToFirstFrameMs = Date.now() - t0;
  let raw = 0, gz = 0;
  out.files = {};
  for (const [name, bytes] of Object.entries(sent)) {
    const z = zlib.gzipSync(fs.readFileSync(path.join(site, name)), { level: 9 }).length;
    raw += bytes, gz += z;
    out.files[name] = { bytes, gzip: z };
  }
  out.bytes = raw, out.gzipBytes = gz;
  await page.close();
  // Frame times while playing the tiler (software WebGL, SwiftShader).
  for (const [w, h] of [[1280, 800], [1920, 1080]]) {
    const p = await open("?lesson=tiler&step=1", w, h);
    await p.click("canvas", { offset: { x: 300, y: 300 } }).catch(() => {});
    await p.keyboard.press("Space");
    const times = await p.evaluate(() => new Promise((ok) => {
      const t = [];
      let last = performance.now();
      const tick = (now) => { t.push(now - last); last = now; if (t.length < 180) requestAnimationFrame(tick); else ok(t); };
      requestAnimationFrame(tick);
    }));
    times.sort((a, b) => a - b);
    out[`frameMs${w}x${h}`] = { median: times[times.length >> 1], p95: times[Math.floor(times.length * 0.95)] };
    await p.close();
  }
  // Core's fast path in wasm, the teapot at 1024 x 1024 (against `rasterstep-cli bench`).
  const p = await open("?scene=teapot");
  out.wasmTeapot1024Ms = await p.evaluate(() => Module.ccall("rs_web_bench", "number", ["string", "number", "number", "number"],
                                                            ["/data/scenes/teapot.json", 1024, 1024, 15]));
  await p.close();
  const native = JSON.parse(execFileSync(path.join(root, "build", "rasterstep-cli"),
    ["bench", path.join(root, "assets", "scenes", "teapot.json"), "--size", "1024x1024", "--frames", "15"], { encoding: "utf8" }));
  out.nativeTeapot1024Ms = native.medianMilliseconds.core;
  out.wasmOverNative = out.wasmTeapot1024Ms / out.nativeTeapot1024Ms;
  console.log(JSON.stringify(out, null, 2));
}

let failed = 0;
try {
  if (mode === "--figures") {
    await figures();
  } else {
    for (const c of cases) {
      const start = Date.now();
      try {
        await Promise.race([c.body(), sleep(c.limitSeconds * 1000).then(() => { throw new Error(`over its ${c.limitSeconds} s`); })]);
        console.log(`ok    ${c.name} (${((Date.now() - start) / 1000).toFixed(1)} s)`);
      } catch (e) {
        ++failed;
        console.log(`FAIL  ${c.name}: ${e.message}`);
      }
    }
    console.log(`${cases.length - failed} of ${cases.length} browser cases passed; screenshots in ${shots}`);
  }
} finally {
  await browser.close();
  server.close();
}
process.exit(failed ? 1 : 0);
