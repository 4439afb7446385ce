// browser_test.mjs - the GL path in a real browser. Serves build/web/ on
// 127.0.0.1 only, opens it in headless Chromium (SwiftShader's WebGL2 where
// there is no GPU) and runs two things there:
//   1. test_gl.html: tests/test_gl.c built with emscripten, on a WebGL2
//      context: the scene, the hard cases (1x1 ... 333x77, 64 samples,
//      blur radius 64), the float path, the caller's state, the errors,
//      every 8-bit stage against the CPU reference byte for byte;
//   2. index.html, the demo page: its own GPU-versus-CPU check of every
//      8-bit stage of the scrolling scene at several settings, then a
//      screenshot (build/web/screenshot.png).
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
const browser = await puppeteer.launch({
  executablePath: chromium,
  headless: true,
  userDataDir: profile,
  args: ['--no-sandbox', '--headless=new', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
         '--no-first-run', '--disable-background-networking', '--disable-component-update',
         '--disable-sync'],
});

// Opens a page, echoes its console, and resolves on the first console line
// that matches `until` (or rejects after `seconds`).
async function open(url, until, seconds) {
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
  await page.setViewport({ width: 1280, height: 760 });
  await page.goto(url);
  return { page, found };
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
} catch (e) {
  result(false, e.message);
} finally {
  await browser.close();
  server.close();
  fs.rmSync(profile, { recursive: true, force: true });
}
console.log(`webgl2: ${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
