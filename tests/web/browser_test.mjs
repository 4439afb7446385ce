// browser_test.mjs - the GL path in a real browser. Serves build/web/ on
// 127.0.0.1 only, opens it in headless Chromium (SwiftShader's WebGL2 where
// there is no GPU) and runs two things there:
//   1. test_gl.html: tests/test_gl.c built with emscripten, on a WebGL2
//      context: the scene, the hard cases (1x1 ... 333x77, 64 samples,
//      blur radius 64), the float path, the caller's state, the errors,
//      every 8-bit stage against the CPU reference byte for byte;
//   2. index.html, the demo page: its own GPU-versus-CPU check of every
//      8-bit stage of the scrolling scene at several settings; its controls
//      as a visitor moves them (both ends of every slider reachable, a value
//      the library refuses shown beside its control with the page still
//      running, changes from JavaScript shown, help on every control); a
//      screenshot (build/web/screenshot.png);
//   3. the page on a phone (390x844 at DPR 3, touch): laid out for the
//      narrow screen (build/web/phone.png);
//   4. the page in a browser without WebGL: the CPU fallback draws a shaded
//      scene and says so (build/web/no_webgl.png);
//   5. minimal.html, examples/web/minimal.c: runs, and its box casts a
//      shadow on the ground.
// Prints "webgl2: N passed, N failed"; exits non-zero on any failure.
// usage: node tests/web/browser_test.mjs [build/web]
import http from 'node:http';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import puppeteer from 'puppeteer-core';

const root = path.resolve(process.argv[2] || 'build/web');
const chromium = process.env.CHROMIUM || '/usr/bin/chromium';
const types = { '.html': 'text/html', '.js': 'text/javascript', '.wasm': 'application/wasm', '.png': 'image/png' };
let passed = 0, failed = 0;
const result = (ok, what) => { if (ok) ++passed; else { ++failed; console.log(`FAIL: ${what}`); } };

const server = http.createServer((req, res) => {
  const file = path.join(root, decodeURIComponent(new URL(req.url, 'http://x').pathname));
  if (!file.startsWith(root) || !fs.existsSync(file) || !fs.statSync(file).isFile()) {
    res.writeHead(404).end();
    return;
  }
  res.writeHead(200, { 'Content-Type': types[path.extname(file)] || 'application/octet-stream' });
  fs.createReadStream(file).pipe(res);
});
await new Promise((ok) => server.listen(0, '127.0.0.1', ok));
const base = `http://127.0.0.1:${server.address().port}`;

const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'ambs-chromium-'));
const launch = (extra) => puppeteer.launch({
  executablePath: chromium,
  headless: true,
  userDataDir: fs.mkdtempSync(path.join(profile, 'p-')),
  args: ['--no-sandbox', '--headless=new', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
         '--no-first-run', '--disable-background-networking', '--disable-component-update',
         '--disable-sync', ...extra],
});
let browser = await launch([]);

// Opens a page, echoes its console, and resolves on the first console line
// that matches `until` (or rejects after `seconds`).
async function open(url, until, seconds, viewport) {
  const page = await browser.newPage();
  let done;
  const found = new Promise((ok, fail) => {
    done = ok;
    setTimeout(() => fail(new Error(`${url}: nothing matched ${until} in ${seconds} s`)), seconds * 1000);
  });
  page.on('console', (m) => {
    const t = m.text();
    console.log(`  [${path.basename(new URL(url).pathname)}] ${t}`);
    const hit = t.match(until);
    if (hit) done(hit);
  });
  page.on('pageerror', (e) => console.log(`  page error: ${e.message}`));
  page.failed = []; // resources that did not load (a favicon's 404 included)
  page.on('response', (r) => { if (r.status() >= 400) page.failed.push(`${r.status()} ${r.url()}`); });
  await page.setViewport(viewport || { width: 1280, height: 760 });
  await page.goto(url);
  return { page, found };
}

// The controls as a visitor uses them, on an open demo page.
async function controls(page, gl) {
  const where = gl ? 'WebGL2' : 'no WebGL';
  const ui = await page.evaluate(async () => {
    const M = window.Module, sleep = (ms) => new Promise((ok) => setTimeout(ok, ms));
    const byLabel = (l) => document.querySelector(`[data-label="${l}"]`);
    const move = (input, v) => { input.value = v; input.dispatchEvent(new Event('input')); };
    const errorOf = (input) => input.closest('label').nextElementSibling;
    const out = { ends: [], refused: {}, titles: 0, rows: 0 };
    M._demo_reset();
    // every slider's ends: the control gets there, and the demo holds that
    // value or refuses it with a reason and shows what is in force
    for (const input of document.querySelectorAll('input[type=range]')) {
      for (const end of [input.min, input.max]) {
        M._demo_reset();
        move(input, end);
        const i = +input.id.split('-')[1], inForce = +M._demo_get(i).toPrecision(6);
        const err = errorOf(input).textContent;
        out.ends.push({ label: input.dataset.label, end: +end, shown: +input.value, inForce, err,
                        ok: err ? +input.value === inForce && +input.value !== +end : +input.value === +end && inForce === +end });
      }
    }
    // strength to 0 and threshold above cutoff: refused, the page keeps running
    for (const [label, v] of [['strength', 0], ['threshold', 0.15]]) {
      M._demo_reset();
      const input = byLabel(label), before = M._demo_frames();
      move(input, v);
      await sleep(400);
      out.refused[label] = { shown: +input.value, err: errorOf(input).textContent, frames: M._demo_frames() - before,
                             check: M._demo_has_gl() ? M._demo_check() : 0 };
    }
    // a change from JavaScript shows on its control
    M._demo_reset();
    M._demo_set(+byLabel('spread x (px)').id.split('-')[1], 12);
    await sleep(400);
    out.fromJs = +byLabel('spread x (px)').value;
    // samples: only at the seed level
    const quality = byLabel('quality');
    quality.value = 1;
    quality.dispatchEvent(new Event('change'));
    out.samplesDisabledAtLow = byLabel('samples (seed set)').disabled;
    M._demo_reset();
    await sleep(300);
    out.samplesEnabledAtSeed = !byLabel('samples (seed set)').disabled;
    for (const row of document.querySelectorAll('#controls label')) { ++out.rows; out.titles += row.title.length > 10; }
    out.optionTitles = [...quality.options].every((o) => o.title.length > 10);
    out.checkbox = byLabel('depth-aware blur').closest('label').querySelector('output').value;
    M._demo_reset();
    return out;
  });
  for (const e of ui.ends) result(e.ok, `${where}: ${e.label} to ${e.end}: shows ${e.shown}, in force ${e.inForce}${e.err ? ', refused: ' + e.err : ''}`);
  for (const [label, r] of Object.entries(ui.refused))
    result(r.shown !== (label === 'strength' ? 0 : 0.15) && /refused/.test(r.err) && r.frames > 0 && r.check === 0,
           `${where}: ${label} refused in place: ${JSON.stringify(r)}`);
  result(ui.fromJs === 12, `${where}: Module._demo_set shows on the control (${ui.fromJs})`);
  result(ui.samplesDisabledAtLow && ui.samplesEnabledAtSeed, `${where}: the seed's sample count disabled where it does nothing`);
  result(ui.rows > 10 && ui.titles === ui.rows && ui.optionTitles, `${where}: help on every control (${ui.titles} of ${ui.rows}) and quality option`);
  result(ui.checkbox === 'off', `${where}: the checkbox says off, not 0 (${ui.checkbox})`);
}

try {
  // 1. The GL test suite itself.
  const t = await open(`${base}/test_gl.html`, /^test_gl: (\d+) passed, (\d+) failed/, 480);
  const hit = await t.found;
  passed += +hit[1];
  failed += +hit[2];
  if (+hit[1] === 0) result(false, 'test_gl ran no test');
  await t.page.close();

  // 2. The demo page: its own check at a few settings, then a screenshot.
  const d = await open(`${base}/index.html`, /^web_demo: running/, 120);
  await d.found;
  await d.page.waitForFunction('window.ambsDemoReady === true', { timeout: 60000 });
  const settings = [
    { name: 'defaults, scrolled', set: {} },
    { name: 'depth-aware blur, tint, strength 0.7', set: { 'depth-aware blur': 1, 'strength': 0.7, 'tint blue': 90 } },
    { name: 'wide spread, large blur', set: { 'spread x (px)': 30, 'spread y (px)': 20, 'cutoff': 0.3, 'blur sigma (px)': 9 } },
    { name: 'quality low (interleaved, box blur)', set: { 'quality': 1 } },
    { name: 'quality ultra (16 of 64, interleaved)', set: { 'quality': 4, 'scroll speed (px/frame)': 3 } },
  ];
  for (const s of settings) {
    const bad = await d.page.evaluate((set) => {
      const M = window.Module;
      M._demo_reset();
      for (let i = 0; i < M._demo_control_count(); ++i) {
        const label = M.UTF8ToString(M._demo_control_label(i));
        if (label in set) M._demo_set(i, set[label]);
      }
      return M._demo_check();
    }, s.set);
    result(bad === 0, `demo page, ${s.name}: ${bad} stage(s) differ from the CPU`);
  }
  const readMs = await d.page.evaluate(() => { const M = window.Module; M._demo_time_read(); return M._demo_time_read(); });
  console.log(`  ambs_gl_read of the 800x600 RGBA colour target: ${readMs.toFixed(1)} ms (one glReadPixels)`);
  await d.page.evaluate(() => window.Module._demo_reset());
  await new Promise((ok) => setTimeout(ok, 1500)); // a few frames of scrolling
  await d.page.screenshot({ path: path.join(root, 'screenshot.png') });
  result(fs.statSync(path.join(root, 'screenshot.png')).size > 10000, 'screenshot written');
  result(d.page.failed.length === 0, `demo page: every resource loads (${d.page.failed.join(', ') || 'none failed'})`);
  await controls(d.page, true);
  const times = await d.page.evaluate(() => { const M = window.Module;
    return { running: M._demo_running(), chose: M._demo_auto_choice(), gl: M._demo_auto_ms(1), cpu: M._demo_auto_ms(2) }; });
  console.log(`  renderer: ${times.running === 2 ? 'CPU path (wasm SIMD128)' : 'WebGL2'} runs; auto measured a frame's work: WebGL2 ${times.gl.toFixed(1)} ms, CPU ${times.cpu.toFixed(1)} ms`);
  result(times.gl > 0 && times.cpu > 0 && times.running === times.chose && times.chose === (times.gl <= times.cpu ? 1 : 2),
         `auto renderer: the faster measured one runs (${JSON.stringify(times)})`);
  await d.page.close();

  // 5. The minimal example: running, and a shadow on its ground.
  const m = await open(`${base}/minimal.html`, /^minimal: (running|no WebGL2.*)$/, 120);
  const mhit = await m.found;
  const shade = await m.page.evaluate(() => {
    const c = document.getElementById('canvas'), t = document.createElement('canvas');
    t.width = c.width;
    t.height = c.height;
    t.getContext('2d').drawImage(c, 0, 0);
    const px = t.getContext('2d').getImageData(0, 0, t.width, t.height).data;
    let ground = 0, shaded = 0;
    for (let i = 0; i < px.length; i += 4) {
      const [r, g, b] = [px[i], px[i + 1], px[i + 2]];
      if (r === 90 && g === 140 && b === 60) ++ground;                                      // the ground, lit
      else if (r < 90 && g < 140 && b < 60 && g > 20 && Math.abs(g * 90 - r * 140) < 900) ++shaded; // the ground, darker
    }
    return { ground, shaded };
  });
  console.log(`  minimal.html: ${mhit[1]}; ground pixels lit ${shade.ground}, shaded ${shade.shaded}`);
  result(mhit[1] === 'running' && shade.ground > 1000 && shade.shaded > 100, `minimal example: shadows drawn (${JSON.stringify(shade)})`);
  await m.page.close();

  // 3. A phone: the layout fits the narrow screen, controls are touch-sized.
  const p = await open(`${base}/index.html`, /^web_demo: running/, 120,
                       { width: 390, height: 844, deviceScaleFactor: 3, isMobile: true, hasTouch: true });
  await p.found;
  await p.page.waitForFunction('window.ambsDemoReady === true', { timeout: 60000 });
  const phone = await p.page.evaluate(() => {
    const r = (e) => e.getBoundingClientRect();
    const visible = [...document.querySelectorAll('canvas')].find((c) => c.style.display !== 'none');
    const sliders = [...document.querySelectorAll('input[type=range]')].map(r);
    return { scroll: document.documentElement.scrollWidth, canvas: r(visible).width,
             sliderMinH: Math.min(...sliders.map((b) => b.height)), sliderMinW: Math.min(...sliders.map((b) => b.width)),
             font: parseFloat(getComputedStyle(document.body).fontSize),
             viewport: !!document.querySelector('meta[name=viewport]') };
  });
  console.log(`  phone 390x844: ${JSON.stringify(phone)}`);
  result(phone.viewport && phone.scroll <= 390, `phone: no sideways scrolling (page ${phone.scroll} px wide)`);
  result(phone.canvas >= 340 && phone.canvas <= 390, `phone: the picture is the screen's width (${phone.canvas} px)`);
  result(phone.sliderMinH >= 28 && phone.sliderMinW >= 120, `phone: sliders touch-sized (${phone.sliderMinW}x${phone.sliderMinH} px)`);
  result(phone.font >= 14, `phone: text ${phone.font} px`);
  await p.page.screenshot({ path: path.join(root, 'phone.png') });
  await p.page.close();
  await browser.close();

  // 4. No WebGL at all: the CPU fallback, said so, every control alive.
  browser = await launch(['--disable-webgl', '--disable-3d-apis']);
  const n = await open(`${base}/index.html`, /^web_demo: running/, 120);
  await n.found;
  await n.page.waitForFunction('window.ambsDemoReady === true', { timeout: 60000 });
  await new Promise((ok) => setTimeout(ok, 800));
  const fallback = await n.page.evaluate(async () => {
    const M = window.Module, notice = document.getElementById('notice'), sleep = (ms) => new Promise((ok) => setTimeout(ok, ms));
    const label = (l) => { for (let i = 0; i < M._demo_control_count(); ++i) if (M.UTF8ToString(M._demo_control_label(i)) === l) return i; };
    const pixels = () => { const c = document.getElementById('canvas2d'); return c.getContext('2d').getImageData(0, 0, c.width, c.height).data; };
    M._demo_set(label('scroll speed (px/frame)'), 0); // a still frame: the two stages below are of one scene
    await sleep(300);
    const final = pixels();
    M._demo_set(label('stage'), 0);
    await sleep(300);
    const colour = pixels();
    let darker = 0, brighter = 0, lit = 0;
    for (let i = 0; i < final.length; i += 4) {
      const f = final[i] + final[i + 1] + final[i + 2], c = colour[i] + colour[i + 1] + colour[i + 2];
      darker += f < c - 6; brighter += f > c; lit += c > 30;
    }
    M._demo_reset();
    const px = final.length / 4;
    return { running: M._demo_running(), notice: getComputedStyle(notice).display !== 'none' ? notice.textContent : '',
             shown: document.getElementById('canvas2d').style.display, check: document.getElementById('check').disabled,
             darker: darker / px, brighter: brighter / px, lit: lit / px };
  });
  console.log(`  no WebGL: ${JSON.stringify(fallback)}`);
  result(fallback.running === 2 && fallback.shown === 'block', 'no WebGL: the CPU path runs, its canvas shows');
  result(/CPU fallback/.test(fallback.notice) && /WebGL2/.test(fallback.notice), `no WebGL: the page says so: "${fallback.notice}"`);
  result(fallback.check === true, 'no WebGL: check is disabled (nothing to compare)');
  result(fallback.lit > 0.5 && fallback.darker > 0.02 && fallback.brighter === 0,
         `no WebGL: a shaded scene drawn (${(100 * fallback.darker).toFixed(1)}% of pixels darker than the colour stage, none brighter)`);
  await controls(n.page, false);
  await n.page.screenshot({ path: path.join(root, 'no_webgl.png') });
} catch (e) {
  result(false, e.message);
} finally {
  await browser.close();
  server.close();
  fs.rmSync(profile, { recursive: true, force: true });
}
console.log(`webgl2: ${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
