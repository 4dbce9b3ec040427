#!/usr/bin/env node
// The web page's figures (issue 16), each beside the desktop's where there is
// one, measured in one run:
//   a. the site gzipped (each file and the total; goal 4 MB) and the
//      single-file page gzipped; the desktop binary gzipped beside them;
//   b. navigation start to the first frame (window.lightlabFrames >= 1) and to
//      the `load` event in headless Chromium at 1280x720, median of N fresh
//      page loads (a fresh browser context each: nothing cached); the single
//      file from file:// too; beside them the desktop viewer under Xvfb,
//      process start to its first frame;
//   c. frames per second while the α slider is dragged with the mouse at
//      1280x720 on software WebGL2 (SwiftShader), on the default sphere and on
//      builtin:shininess-sweep (opened by a scene link), with the median and
//      95th percentile frame interval; beside them bench/viewer_frames.py's
//      desktop figures (--desktop-json) when given.
// A measurement, not a test: it prints a table and writes JSON. The site is
// copied to a temporary folder first, so a rebuild of build-web/ during the
// run cannot mix two builds.
//
//   node bench/web_bench.mjs [--site build-web/site] [--single build-web/lightlab.html]
//        [--lightlab build-bench/app/lightlab] [--json bench-results/web.json]
//        [--desktop-json bench-results/viewer_frames.json] [--loads 5] [--seconds 5]
//        [--chromium /usr/bin/chromium]
//
// puppeteer-core comes from tests/web/node_modules (npm ci there).

import {execFileSync, spawn} from 'node:child_process';
import fs from 'node:fs';
import http from 'node:http';
import {createRequire} from 'node:module';
import os from 'node:os';
import path from 'node:path';
import {fileURLToPath, pathToFileURL} from 'node:url';
import zlib from 'node:zlib';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const require = createRequire(path.join(root, 'tests/web/package.json'));
let puppeteer;
try {
  puppeteer = require('puppeteer-core');
} catch {
  console.error('web_bench: puppeteer-core is missing: (cd tests/web && npm ci)');
  process.exit(1);
}

// ---- options ------------------------------------------------------------------

const defaults = {
  site: path.join(root, 'build-web/site'),
  single: path.join(root, 'build-web/lightlab.html'),
  lightlab: fs.existsSync(path.join(root, 'build-bench/app/lightlab')) ? path.join(root, 'build-bench/app/lightlab')
                                                                        : path.join(root, 'build/app/lightlab'),
  json: path.join(root, 'bench-results/web.json'),
  'desktop-json': '',
  loads: '5',
  seconds: '5',
  chromium: process.env.CHROMIUM || '/usr/bin/chromium',
};
const opt = {...defaults};
for (let i = 2; i < process.argv.length; ++i) {
  const a = process.argv[i];
  const key = a.replace(/^--/, '');
  if (!a.startsWith('--') || !(key in defaults) || i + 1 >= process.argv.length) {
    console.error(`web_bench: unknown or incomplete option ${a}\nusage: node bench/web_bench.mjs ` +
                  Object.keys(defaults).map((k) => `[--${k} X]`).join(' '));
    process.exit(2);
  }
  opt[key] = process.argv[++i];
}
const loads = Number(opt.loads);
const dragSeconds = Number(opt.seconds);
const W = 1280, H = 720;

const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'lightlab-web-bench-'));
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
const median = (v) => {
  if (!v.length) return null;
  const s = [...v].sort((a, b) => a - b);
  return s.length % 2 ? s[(s.length - 1) / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
};
// The same percentile as bench/viewer_frames.py.
const p95 = (v) => (v.length ? [...v].sort((a, b) => a - b)[Math.floor(0.95 * (v.length - 1))] : null);
const gzipSize = (buf) => zlib.gzipSync(buf, {level: 9}).length;

// ---- the site on 127.0.0.1, a free port (a copy of it) ------------------------

function copySite(from) {
  if (!fs.existsSync(path.join(from, 'index.html'))) {
    throw new Error(`${from}/index.html is missing: bash scripts/build-web.sh`);
  }
  const to = path.join(tmp, 'site');
  fs.cpSync(from, to, {recursive: true});
  return to;
}

const mimeTypes = {
  '.html': 'text/html; charset=utf-8', '.js': 'text/javascript; charset=utf-8', '.wasm': 'application/wasm',
  '.json': 'application/json', '.data': 'application/octet-stream', '.png': 'image/png', '.css': 'text/css',
};

function serve(folder) {
  const server = http.createServer((req, res) => {
    let rel = decodeURIComponent(new URL(req.url, 'http://127.0.0.1').pathname);
    if (rel.endsWith('/')) rel += 'index.html';
    const file = path.join(folder, path.normalize(rel));
    if (!file.startsWith(folder + path.sep) || !fs.existsSync(file) || !fs.statSync(file).isFile()) {
      res.writeHead(404, {'Content-Type': 'text/plain'});
      res.end('not found');
      return;
    }
    res.writeHead(200, {'Content-Type': mimeTypes[path.extname(file)] || 'application/octet-stream',
                        'Cache-Control': 'no-store'});
    fs.createReadStream(file).pipe(res);
  });
  return new Promise((resolve, reject) => {
    server.on('error', reject);
    server.listen(0, '127.0.0.1', () => resolve({url: `http://127.0.0.1:${server.address().port}/`,
                                                 close: () => new Promise((r) => server.close(r))}));
  });
}

// ---- a. sizes -------------------------------------------------------------------

function sizes(site) {
  const files = fs.readdirSync(site).filter((f) => fs.statSync(path.join(site, f)).isFile()).sort().map((f) => {
    const buf = fs.readFileSync(path.join(site, f));
    return {file: f, bytes: buf.length, gzip_bytes: gzipSize(buf)};
  });
  const total = {bytes: files.reduce((s, f) => s + f.bytes, 0), gzip_bytes: files.reduce((s, f) => s + f.gzip_bytes, 0)};
  const out = {site_files: files, site_total: total, goal_gzip_bytes: 4e6, within_goal: total.gzip_bytes <= 4e6};
  if (fs.existsSync(opt.single)) {
    const buf = fs.readFileSync(opt.single);
    out.single_file = {file: path.relative(root, opt.single), bytes: buf.length, gzip_bytes: gzipSize(buf)};
  }
  if (fs.existsSync(opt.lightlab)) {
    const buf = fs.readFileSync(opt.lightlab);
    out.desktop_binary = {file: path.relative(root, opt.lightlab), bytes: buf.length, gzip_bytes: gzipSize(buf)};
  }
  return out;
}

// ---- Chromium ---------------------------------------------------------------------

async function launchBrowser() {
  const userDataDir = fs.mkdtempSync(path.join(tmp, 'chromium-'));
  return puppeteer.launch({
    executablePath: opt.chromium,
    headless: true,
    userDataDir,
    args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--disable-background-networking',
           '--disable-component-update', '--no-first-run', '--allow-file-access-from-files'],
  });
}

// Installed before the page's own scripts: every write of window.lightlabFrames
// (the page writes it after each frame it draws) is stamped with
// performance.now(), milliseconds since navigation start.
function recordFrames() {
  let value;
  window.__benchFrameStamps = [];
  Object.defineProperty(window, 'lightlabFrames', {
    configurable: true,
    get: () => value,
    set: (v) => {
      value = v;
      if (v > 0) window.__benchFrameStamps.push([performance.now(), v]);
    },
  });
}

// A page in a fresh browser context (its own cache and storage), its console
// errors kept; resolves once the page has drawn its first frame.
async function openPage(browser, url) {
  const context = await browser.createBrowserContext();
  const page = await context.newPage();
  await page.setViewport({width: W, height: H, deviceScaleFactor: 1});
  const errors = [];
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  await page.evaluateOnNewDocument(recordFrames);
  await page.goto(url, {waitUntil: 'load', timeout: 120000});
  try {
    await page.waitForFunction(() => window.lightlabFrames >= 1, {polling: 200, timeout: 120000});
  } catch (e) {
    throw new Error(`${url.slice(0, 80)}: no frame drawn (${e.message}); console errors: ${JSON.stringify(errors)}`);
  }
  page.benchErrors = errors;
  page.closeAll = () => context.close();
  return page;
}

async function settle(page, quietMs = 600, timeoutMs = 30000) {
  const end = Date.now() + timeoutMs;
  let last = await page.evaluate(() => window.lightlabFrames);
  let since = Date.now();
  while (Date.now() < end) {
    await sleep(100);
    const now = await page.evaluate(() => window.lightlabFrames);
    if (now !== last) [last, since] = [now, Date.now()];
    else if (Date.now() - since >= quietMs) return;
  }
}

// ---- b. navigation start to the first frame ----------------------------------------

async function firstFrames(browser, url, what) {
  const runs = [];
  for (let i = 0; i < loads; ++i) {
    const page = await openPage(browser, url);
    try {
      runs.push(await page.evaluate(() => {
        const nav = performance.getEntriesByType('navigation')[0];
        return {first_frame_ms: window.__benchFrameStamps[0][0], load_event_ms: nav.loadEventStart,
                dom_content_loaded_ms: nav.domContentLoadedEventStart, response_end_ms: nav.responseEnd,
                transfer_bytes: nav.transferSize};
      }));
      if (i === 0) {
        runs[0].renderer = await page.evaluate(() => {
          const gl = document.createElement('canvas').getContext('webgl2');
          const info = gl && gl.getExtension('WEBGL_debug_renderer_info');
          return gl ? `${gl.getParameter(gl.VERSION)}; ${info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : '?'}` : 'none';
        });
      }
    } finally {
      await page.closeAll();
    }
  }
  return {
    what, loads: runs,
    first_frame_ms_median: median(runs.map((r) => r.first_frame_ms)),
    load_event_ms_median: median(runs.map((r) => r.load_event_ms)),
    renderer: runs[0].renderer,
  };
}

// The desktop viewer under its own Xvfb (throwaway HOME, the default window):
// process start to the first frame it logs (LIGHTLAB_FRAME_LOG; the viewer
// stamps steady_clock, the monotonic clock process.hrtime reads too).
async function desktopFirstFrames() {
  if (!fs.existsSync(opt.lightlab)) return {skipped: `${opt.lightlab} is missing`};
  let xvfb;
  const display = await new Promise((resolve, reject) => {
    xvfb = spawn('Xvfb', ['-displayfd', '3', '-screen', '0', '1600x1000x24', '-nolisten', 'tcp', '-noreset'],
                 {stdio: ['ignore', 'ignore', 'ignore', 'pipe']});
    xvfb.on('error', reject);
    let text = '';
    xvfb.stdio[3].on('data', (d) => {
      text += d;
      if (text.includes('\n')) resolve(`:${text.trim()}`);
    });
  }).catch((e) => null);
  if (!display) return {skipped: 'Xvfb is not installed'};
  const runs = [];
  try {
    for (let i = 0; i < loads; ++i) {
      const home = fs.mkdtempSync(path.join(tmp, 'home-'));
      const log = path.join(home, 'frames.log');
      const env = {...process.env, HOME: home, XDG_CONFIG_HOME: path.join(home, 'config'), DISPLAY: display,
                   LIGHTLAB_FRAME_LOG: log};
      const t0 = Number(process.hrtime.bigint()) / 1e9;
      const viewer = spawn(opt.lightlab, [], {env, stdio: 'ignore'});
      const exited = new Promise((r) => viewer.on('exit', r));
      let first = null;
      for (const end = Date.now() + 60000; Date.now() < end && first === null;) {
        await sleep(20);
        if (fs.existsSync(log)) {
          const line = fs.readFileSync(log, 'utf8').split('\n')[0];
          if (line) first = Number(line);
        }
      }
      viewer.kill('SIGTERM');
      const timer = setTimeout(() => viewer.kill('SIGKILL'), 5000);
      await exited;
      clearTimeout(timer);
      if (first === null) throw new Error('the desktop viewer drew no frame in 60 s');
      runs.push({first_frame_ms: 1000 * (first - t0)});
    }
  } finally {
    xvfb.kill('SIGTERM');
  }
  return {what: 'desktop viewer under Xvfb, process start → first frame', loads: runs,
          first_frame_ms_median: median(runs.map((r) => r.first_frame_ms))};
}

// ---- c. frames per second while α is dragged ---------------------------------------

// The α slider, found as bench/viewer_frames.py finds it: the orange band that
// marks the metals range (α 100–500) along its lower edge, in the top-left
// quarter of a screenshot. Decoding the screenshot: raw RGBA through CDP is not
// offered, so the page draws the PNG into a 2D canvas and hands back the mask.
async function findAlphaSlider(page) {
  const png = await page.screenshot({type: 'png', encoding: 'base64'});
  const band = await page.evaluate(async (data, w, h) => {
    const img = new Image();
    img.src = `data:image/png;base64,${data}`;
    await img.decode();
    const c = document.createElement('canvas');
    [c.width, c.height] = [img.width, img.height];
    const ctx = c.getContext('2d');
    ctx.drawImage(img, 0, 0);
    const px = ctx.getImageData(0, 0, img.width, img.height).data;
    const out = [];
    for (let y = 0; y < Math.floor(h / 2); ++y) {
      for (let x = 0; x < Math.floor(w / 2); ++x) {
        const i = (y * img.width + x) * 4;
        if (px[i] > 200 && px[i + 1] > 140 && px[i + 1] < 205 && px[i + 2] < 110) out.push([x, y]);
      }
    }
    return out;
  }, png, W, H);
  if (band.length < 20) throw new Error("the α slider's metals band is not on screen");
  const xs = band.map(([x]) => x);
  return {x: Math.floor((Math.min(...xs) + Math.max(...xs)) / 2), y: Math.min(...band.map(([, y]) => y)) - 4,
          band_pixels: band.length};
}

// α of the first object, as the page keeps it (it writes the scene into its
// settings folder when asked to save its state).
const alphaOf = (page) => page.evaluate(() => {
  Module._lightlab_save_state();
  return JSON.parse(FS.readFile('/config/last-scene.json', {encoding: 'utf8'})).objects[0].material.shininess;
});

async function dragFps(browser, url, scene) {
  const page = await openPage(browser, url);
  try {
    await settle(page);  // first frames, shader compilation
    const alphaBefore = await alphaOf(page);
    const slider = await findAlphaSlider(page);
    await page.mouse.move(slider.x, slider.y);
    await page.mouse.down();
    // 2 px a move, 30 moves one way, then back (60 px: α about 100 … 1000, as
    // on the desktop), one every 4 ms for the drag's length, faster than frames
    // are drawn, so every frame has a new α. A move's promise resolves only
    // once the page has taken the event (about a frame later), so up to 8 are
    // kept in flight; awaiting each would tie the moves to the frames.
    const start = await page.evaluate(() => performance.now());
    const startFrames = await page.evaluate(() => window.lightlabFrames);
    const until = Date.now() + dragSeconds * 1000;
    let x = slider.x, moves = 0;
    const inFlight = new Set();
    while (Date.now() < until) {
      x += Math.floor(moves / 30) % 2 === 0 ? 2 : -2;
      const move = page.mouse.move(x, slider.y);
      inFlight.add(move);
      move.finally(() => inFlight.delete(move));
      ++moves;
      if (inFlight.size >= 8) await Promise.race(inFlight);
      await sleep(4);
    }
    await Promise.all(inFlight);
    const end = await page.evaluate(() => performance.now());
    const endFrames = await page.evaluate(() => window.lightlabFrames);
    await page.mouse.move(x + 40, slider.y);  // end off the start
    await page.mouse.up();
    await settle(page);
    const alphaAfter = await alphaOf(page);
    const stamps = (await page.evaluate(() => window.__benchFrameStamps)).map(([t]) => t).filter((t) => t >= start && t <= end);
    const intervals = stamps.slice(1).map((t, i) => t - stamps[i]);
    const seconds = (end - start) / 1000;
    return {
      scene, drag_seconds: seconds, mouse_moves: moves, mouse_moves_per_s: moves / seconds,
      frames: stamps.length, frames_by_counter: endFrames - startFrames, fps: stamps.length / seconds,
      frame_ms_median: median(intervals), frame_ms_p95: p95(intervals),
      alpha_before: alphaBefore, alpha_after: alphaAfter, slider_at: [slider.x, slider.y],
      console_errors: page.benchErrors,
    };
  } finally {
    await page.closeAll();
  }
}

// builtin:shininess-sweep's JSON, from the lightlab:scene iTXt chunk of a PNG
// the desktop renders.
function builtinSceneJson(id) {
  const out = path.join(tmp, `${id}.png`);
  execFileSync(opt.lightlab, ['render', `builtin:${id}`, '-o', out, '--width', '16', '--height', '12'],
               {env: {...process.env, EGL_PLATFORM: 'surfaceless'}, stdio: ['ignore', 'ignore', 'pipe']});
  const buf = fs.readFileSync(out);
  for (let off = 8; off + 8 <= buf.length;) {
    const len = buf.readUInt32BE(off);
    const type = buf.toString('latin1', off + 4, off + 8);
    const data = buf.subarray(off + 8, off + 8 + len);
    off += 12 + len;
    if (type !== 'iTXt') continue;
    const z = data.indexOf(0);
    if (data.toString('latin1', 0, z) !== 'lightlab:scene') continue;
    let p = data.indexOf(0, z + 3) + 1;  // after the language tag
    p = data.indexOf(0, p) + 1;  // after the translated keyword
    return (data[z + 1] ? zlib.inflateSync(data.subarray(p)) : data.subarray(p)).toString('utf8');
  }
  throw new Error(`no lightlab:scene chunk in the render of builtin:${id}`);
}
const base64url = (text) => Buffer.from(text, 'utf8').toString('base64').replace(/\+/g, '-').replace(/\//g, '_')
                                  .replace(/=+$/, '');

// ---- the run --------------------------------------------------------------------

const mb = (b) => `${(b / 1e6).toFixed(2)} MB`;
const ms = (v) => (v == null ? '—' : `${v.toFixed(0)} ms`);
const f1 = (v) => (v == null ? '—' : v.toFixed(1));

async function main() {
  const builtAt = fs.statSync(path.join(opt.site, 'index.wasm')).mtime.toISOString();
  const site = copySite(opt.site);
  const result = {machine: `${os.cpus().length} cores, ${os.cpus()[0]?.model}`, site_built: builtAt,
                  viewport: [W, H], sizes: sizes(site)};
  const server = await serve(site);
  const browser = await launchBrowser();
  result.chromium = await browser.version();
  let failed = false;
  try {
    result.first_frame = await firstFrames(browser, server.url, 'site over http://127.0.0.1');
    if (fs.existsSync(opt.single)) {
      const single = path.join(tmp, 'lightlab.html');
      fs.copyFileSync(opt.single, single);
      result.first_frame_single_file = await firstFrames(browser, pathToFileURL(single).href, 'lightlab.html from file://');
    }
    result.desktop_first_frame = await desktopFirstFrames();
    result.drag = [await dragFps(browser, server.url, 'builtin:default')];
    const sweep = builtinSceneJson('shininess-sweep');
    result.drag.push(await dragFps(browser, `${server.url}#scene=${base64url(sweep)}`, 'builtin:shininess-sweep'));
  } finally {
    await browser.close();
    await server.close();
  }
  if (opt['desktop-json'] && fs.existsSync(opt['desktop-json'])) {
    result.desktop_drag = JSON.parse(fs.readFileSync(opt['desktop-json'], 'utf8')).viewer_frames_while_dragging;
  }

  const s = result.sizes;
  console.log(`web page in ${result.chromium}, ${result.first_frame.renderer}; site built ${builtAt}`);
  console.log();
  console.log(`${'file'.padEnd(28)} ${'bytes'.padStart(10)} ${'gzip -9'.padStart(10)}`);
  for (const f of [...s.site_files, {file: 'site total', ...s.site_total}, s.single_file, s.desktop_binary]) {
    if (f) console.log(`${f.file.padEnd(28)} ${mb(f.bytes).padStart(10)} ${mb(f.gzip_bytes).padStart(10)}`);
  }
  console.log(`site gzipped ${mb(s.site_total.gzip_bytes)}: ${s.within_goal ? 'within' : 'OVER'} the 4 MB goal`);
  console.log();
  console.log(`${'first frame, median of ' + loads.toString()} ${''.padEnd(24)} ${'first frame'.padStart(12)} ${'load event'.padStart(11)}  all first frames`);
  for (const r of [result.first_frame, result.first_frame_single_file, result.desktop_first_frame]) {
    if (!r || r.skipped) continue;
    console.log(`${r.what.padEnd(48)} ${ms(r.first_frame_ms_median).padStart(12)} ${ms(r.load_event_ms_median).padStart(11)}  ` +
                r.loads.map((l) => l.first_frame_ms.toFixed(0)).join(' '));
  }
  console.log();
  console.log(`${'dragging α, 1280x720'.padEnd(44)} ${'fps'.padStart(6)} ${'median ms'.padStart(10)} ${'p95 ms'.padStart(8)} ` +
              `${'frames'.padStart(7)} ${'moves/s'.padStart(8)}  α before → after`);
  for (const r of result.drag) {
    const ok = r.alpha_after !== r.alpha_before && r.frames > 0;
    failed ||= !ok;
    console.log(`${('web ' + r.scene).padEnd(44)} ${f1(r.fps).padStart(6)} ${f1(r.frame_ms_median).padStart(10)} ` +
                `${f1(r.frame_ms_p95).padStart(8)} ${String(r.frames).padStart(7)} ${r.mouse_moves_per_s.toFixed(0).padStart(8)}  ` +
                `${r.alpha_before.toPrecision(4)} → ${r.alpha_after.toPrecision(4)}${ok ? '' : '  (the drag missed the α slider)'}`);
    const d = result.desktop_drag?.find((x) => x.scene === r.scene);
    if (d) {
      console.log(`${('desktop ' + r.scene).padEnd(44)} ${f1(d.fps).padStart(6)} ${f1(d.frame_ms_median).padStart(10)} ` +
                  `${f1(d.frame_ms_p95).padStart(8)} ${String(d.frames).padStart(7)} ${''.padStart(8)}  ` +
                  `web/desktop fps ${(r.fps / d.fps).toFixed(2)}`);
      r.fps_web_over_desktop = r.fps / d.fps;
    }
  }
  fs.mkdirSync(path.dirname(opt.json), {recursive: true});
  fs.writeFileSync(opt.json, JSON.stringify(result, null, 2));
  return failed ? 1 : 0;
}

main().then((rc) => {
  fs.rmSync(tmp, {recursive: true, force: true});
  process.exitCode = rc;
}, (e) => {
  console.error(`web_bench: ${e.stack || e}`);
  fs.rmSync(tmp, {recursive: true, force: true});
  process.exitCode = 1;
});
