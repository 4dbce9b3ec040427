// Helpers of the browser tests (web_test.mjs): a static server for the site,
// Chromium through puppeteer-core, a small PNG reader (Node's zlib only), the
// CPU reference from the desktop tool and the pixel comparison of tests/gl.

import {execFileSync} from 'node:child_process';
import fs from 'node:fs';
import http from 'node:http';
import os from 'node:os';
import path from 'node:path';
import {fileURLToPath} from 'node:url';
import zlib from 'node:zlib';

import puppeteer from 'puppeteer-core';

export const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
export const siteDir = process.env.LIGHTLAB_WEB_SITE || path.join(root, 'build-web/site');
export const singleFile = process.env.LIGHTLAB_WEB_SINGLE || path.join(root, 'build-web/lightlab.html');
export const desktopBuild = process.env.LIGHTLAB_DESKTOP_BUILD || path.join(root, 'build');
export const lightlabBinary = path.join(desktopBuild, 'app/lightlab');
export const referenceTool = path.join(desktopBuild, 'tests/web/lightlab_cpu_reference_render');

export const kTolerance = 3;  // per channel, out of 255, as tests/gl

// ---- the site on 127.0.0.1, a free port ------------------------------------

const mimeTypes = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.wasm': 'application/wasm',
  '.json': 'application/json',
  '.data': 'application/octet-stream',
  '.png': 'image/png',
  '.css': 'text/css; charset=utf-8',
};

export function serveSite(folder = siteDir) {
  const server = http.createServer((req, res) => {
    const url = new URL(req.url, 'http://127.0.0.1');
    let rel = decodeURIComponent(url.pathname);
    if (rel.endsWith('/')) rel += 'index.html';
    const file = path.join(folder, path.normalize(rel));
    if (!file.startsWith(folder + path.sep) || !fs.existsSync(file) || !fs.statSync(file).isFile()) {
      res.writeHead(404, {'Content-Type': 'text/plain'});
      res.end('not found');
      return;
    }
    res.writeHead(200, {
      'Content-Type': mimeTypes[path.extname(file)] || 'application/octet-stream',
    });
    fs.createReadStream(file).pipe(res);
  });
  return new Promise((resolve, reject) => {
    server.on('error', reject);
    server.listen(0, '127.0.0.1', () => {
      const {port} = server.address();
      resolve({url: `http://127.0.0.1:${port}/`, close: () => new Promise((r) => server.close(r))});
    });
  });
}

// ---- Chromium --------------------------------------------------------------

export async function launchBrowser() {
  const userDataDir = fs.mkdtempSync(path.join(os.tmpdir(), 'lightlab-chromium-'));
  const browser = await puppeteer.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    headless: true,
    userDataDir,
    args: [
      '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--disable-background-networking',
      '--disable-component-update', '--no-first-run', '--allow-file-access-from-files',
    ],
  });
  const close = browser.close.bind(browser);
  browser.close = async () => {
    await close();
    fs.rmSync(userDataDir, {recursive: true, force: true});
  };
  return browser;
}

// A page in its own browser context (its own localStorage: what one test's
// viewer keeps cannot change what the next one opens), recording every
// console error and page error.
// `e2e`: window.lightlabE2E set before the page loads (the page then prints
// what LIGHTLAB_E2E_LOG prints on the desktop: where the exercise's editor
// and Grade button are).
// `media`: CSS media features the browser reports from the start, e.g.
// [{name: 'prefers-contrast', value: 'more'}] (set through the DevTools
// protocol: puppeteer's emulateMediaFeatures knows no prefers-contrast).
export async function openPage(browser, url, {width = 400, height = 300, waitFrames = true, e2e = false,
                                             media = null} = {}) {
  const context = await browser.createBrowserContext();
  const page = await context.newPage();
  if (e2e) await page.evaluateOnNewDocument(() => { window.lightlabE2E = true; });
  if (media) await (await page.createCDPSession()).send('Emulation.setEmulatedMedia', {features: media});
  await page.setViewport({width, height, deviceScaleFactor: 1});
  const log = {errors: [], messages: []};
  page.on('console', (m) => {
    log.messages.push(`${m.type()}: ${m.text()}`);
    if (m.type() === 'error') log.errors.push(m.text());
  });
  page.on('pageerror', (e) => log.errors.push(`pageerror: ${e.message}`));
  page.lightlabLog = log;
  page.closeAll = () => context.close();
  await page.goto(url, {waitUntil: 'load'});
  if (waitFrames) {
    try {
      await page.waitForFunction(() => window.lightlabFrames > 0, {polling: 200, timeout: 30000});
    } catch (e) {
      const status = await page.evaluate(() => document.getElementById('status')?.textContent).catch(() => '?');
      throw new Error(`${url}: no frame drawn in 30 s (status '${status}'); console: ${JSON.stringify(log.messages)}`);
    }
    await settle(page);
  }
  return page;
}

export const frames = (page) => page.evaluate(() => window.lightlabFrames);
export const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

// Waits until no frame has been drawn for `quietMs` (the page draws only
// after input or a change).
export async function settle(page, quietMs = 400, timeoutMs = 20000) {
  const end = Date.now() + timeoutMs;
  let last = await frames(page);
  let since = Date.now();
  while (Date.now() < end) {
    await sleep(100);
    const now = await frames(page);
    if (now !== last) {
      last = now;
      since = Date.now();
    } else if (Date.now() - since >= quietMs) {
      return now;
    }
  }
  throw new Error(`the page kept drawing for ${timeoutMs} ms (frames ${last})`);
}

export async function screenshot(page) {
  return decodePng(Buffer.from(await page.screenshot({type: 'png'})));
}

// ---- PNG -------------------------------------------------------------------

// Reads 8-bit non-interlaced greyscale, RGB, grey+alpha and RGBA PNGs into
// RGBA, and the text chunks (tEXt, uncompressed iTXt).
export function decodePng(buf) {
  const signature = Buffer.from([137, 80, 78, 71, 13, 10, 26, 10]);
  if (buf.length < 8 || !buf.subarray(0, 8).equals(signature)) throw new Error('not a PNG');
  let off = 8;
  let width = 0, height = 0, colourType = 0;
  const idat = [];
  const text = {};
  while (off + 8 <= buf.length) {
    const len = buf.readUInt32BE(off);
    const type = buf.toString('latin1', off + 4, off + 8);
    const data = buf.subarray(off + 8, off + 8 + len);
    off += 12 + len;
    if (type === 'IHDR') {
      width = data.readUInt32BE(0);
      height = data.readUInt32BE(4);
      const depth = data[8];
      colourType = data[9];
      if (depth !== 8 || data[12] !== 0) throw new Error(`unsupported PNG: depth ${depth}, interlace ${data[12]}`);
    } else if (type === 'IDAT') {
      idat.push(data);
    } else if (type === 'tEXt') {
      const z = data.indexOf(0);
      text[data.toString('latin1', 0, z)] = data.toString('latin1', z + 1);
    } else if (type === 'iTXt') {
      const z = data.indexOf(0);
      const keyword = data.toString('latin1', 0, z);
      const compressed = data[z + 1];
      let p = z + 3;
      p = data.indexOf(0, p) + 1;  // language tag
      p = data.indexOf(0, p) + 1;  // translated keyword
      const body = data.subarray(p);
      text[keyword] = (compressed ? zlib.inflateSync(body) : body).toString('utf8');
    } else if (type === 'IEND') {
      break;
    }
  }
  const channels = {0: 1, 2: 3, 4: 2, 6: 4}[colourType];
  if (!channels) throw new Error(`unsupported PNG colour type ${colourType}`);
  const raw = zlib.inflateSync(Buffer.concat(idat));
  const stride = width * channels;
  const cur = Buffer.alloc(stride);
  const prev = Buffer.alloc(stride);
  const rgba = Buffer.alloc(width * height * 4);
  for (let y = 0; y < height; ++y) {
    const start = y * (stride + 1);
    const filter = raw[start];
    for (let i = 0; i < stride; ++i) {
      const x = raw[start + 1 + i];
      const a = i >= channels ? cur[i - channels] : 0;
      const b = prev[i];
      const c = i >= channels ? prev[i - channels] : 0;
      let v;
      switch (filter) {
        case 0: v = x; break;
        case 1: v = x + a; break;
        case 2: v = x + b; break;
        case 3: v = x + ((a + b) >> 1); break;
        case 4: {
          const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
          v = x + (pa <= pb && pa <= pc ? a : pb <= pc ? b : c);
          break;
        }
        default: throw new Error(`bad PNG filter ${filter}`);
      }
      cur[i] = v & 255;
    }
    for (let px = 0; px < width; ++px) {
      const s = px * channels, d = (y * width + px) * 4;
      if (channels >= 3) {
        rgba[d] = cur[s]; rgba[d + 1] = cur[s + 1]; rgba[d + 2] = cur[s + 2];
        rgba[d + 3] = channels === 4 ? cur[s + 3] : 255;
      } else {
        rgba[d] = rgba[d + 1] = rgba[d + 2] = cur[s];
        rgba[d + 3] = channels === 2 ? cur[s + 1] : 255;
      }
    }
    cur.copy(prev);
  }
  return {width, height, rgba, text};
}

// ---- scenes and the CPU reference -------------------------------------------

// Parts of the test scenes (web_test.mjs, export_webgl_test.mjs): a point or
// directional light, an object with a fixed material, and the scene's JSON
// (`camera` and `lighting` in the options are merged over the defaults).
export const point = (position, colour = [1, 1, 1], attenuation = [1, 0, 0]) =>
    ({type: 'point', position, ambient: 0.1, diffuse: colour, specular: colour, attenuation});
export const directional = (direction, colour = [1, 1, 1]) =>
    ({type: 'directional', direction, ambient: 0.1, diffuse: colour, specular: colour});
export const object = (mesh, transforms = [], shininess = 32) =>
    ({mesh, transforms, material: {ka: [0.3, 0.2, 0.1], kd: [0.7, 0.4, 0.3], ks: 0.9, shininess}});
export const scene = (objects, lights, {eye = [3, 2.5, 5], model = 'phong', shading = 'fragment', camera = {},
                                        lighting = {}} = {}) => JSON.stringify({
  version: 1,
  background: [0.05, 0.1, 0.15],
  camera: {eye, target: [0, 0, 0], fovy_deg: 40, near: 0.5, far: 50, ...camera},
  lighting: {model, shading, ...lighting},
  lights,
  objects,
});

export const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'lightlab-web-test-'));
export const failureDir = process.env.LIGHTLAB_WEB_FAILURES || path.join(root, 'build/web-test-failures');

export function base64url(text) {
  return Buffer.from(text, 'utf8').toString('base64').replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

// A built-in scene's JSON, as the desktop stamps it into the PNG it renders.
export function builtinSceneJson(id) {
  const out = path.join(tmp, `builtin-${id}.png`);
  execFileSync(lightlabBinary, ['render', `builtin:${id}`, '-o', out, '--width', '16', '--height', '12'],
               {env: {...process.env, EGL_PLATFORM: 'surfaceless'}, stdio: ['ignore', 'ignore', 'pipe']});
  const json = decodePng(fs.readFileSync(out)).text['lightlab:scene'];
  if (!json) throw new Error(`no lightlab:scene chunk in the render of builtin:${id}`);
  return json;
}

export function cpuReference(name, sceneJson, width, height) {
  const scene = path.join(tmp, `${name}.json`);
  fs.writeFileSync(scene, sceneJson);
  const prefix = path.join(tmp, name);
  execFileSync(referenceTool, [scene, String(width), String(height), prefix], {stdio: ['ignore', 'ignore', 'pipe']});
  return {
    image: decodePng(fs.readFileSync(`${prefix}-reference.png`)),
    mask: decodePng(fs.readFileSync(`${prefix}-mask.png`)),
  };
}

// Interior pixels (mask white) of `shot` against `reference`: the worst
// channel difference, how many exceed the tolerance, how many show an object.
export function compareImages(shot, reference, mask, background) {
  if (shot.width !== reference.width || shot.height !== reference.height) {
    throw new Error(`size ${shot.width}x${shot.height} against the reference's ${reference.width}x${reference.height}`);
  }
  const r = {worst: 0, worstAt: null, failing: 0, compared: 0, covered: 0, pixels: shot.width * shot.height};
  for (let i = 0; i < r.pixels; ++i) {
    if (mask.rgba[i * 4] < 128) continue;
    ++r.compared;
    let diff = 0;
    let differsFromBackground = false;
    for (let ch = 0; ch < 3; ++ch) {
      diff = Math.max(diff, Math.abs(shot.rgba[i * 4 + ch] - reference.rgba[i * 4 + ch]));
      if (background && Math.abs(reference.rgba[i * 4 + ch] - background[ch]) > 1) differsFromBackground = true;
    }
    if (differsFromBackground) ++r.covered;
    if (diff > kTolerance) ++r.failing;
    if (diff > r.worst) {
      r.worst = diff;
      r.worstAt = [i % shot.width, Math.floor(i / shot.width)];
    }
  }
  return r;
}

// page | reference | |difference| × 16 (masked-out pixels dark red), as tests/gl writes.
export function writeDifferenceImage(name, shot, reference, mask) {
  fs.mkdirSync(failureDir, {recursive: true});
  const w = shot.width, h = shot.height;
  const out = Buffer.alloc(w * 3 * h * 3);
  for (let y = 0; y < h; ++y) {
    for (let x = 0; x < w; ++x) {
      const i = (y * w + x) * 4;
      for (let ch = 0; ch < 3; ++ch) {
        const at = (panel) => (y * w * 3 + panel * w + x) * 3 + ch;
        out[at(0)] = shot.rgba[i + ch];
        out[at(1)] = reference.rgba[i + ch];
        out[at(2)] = mask.rgba[i] >= 128 ? Math.min(255, Math.abs(shot.rgba[i + ch] - reference.rgba[i + ch]) * 16)
                                         : (ch === 0 ? 40 : 0);
      }
    }
  }
  const file = path.join(failureDir, `${name}.png`);
  fs.writeFileSync(file, encodePngRgb(w * 3, h, out));
  return file;
}

function crc32(buf) {
  let c, crc = 0xffffffff;
  for (let n = 0; n < buf.length; n++) {
    c = (crc ^ buf[n]) & 0xff;
    for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
    crc = (crc >>> 8) ^ c;
  }
  return (crc ^ 0xffffffff) >>> 0;
}

// For the difference images a person looks at after a failure, nothing else.
function encodePngRgb(width, height, rgb) {
  const chunk = (type, data) => {
    const len = Buffer.alloc(4);
    len.writeUInt32BE(data.length);
    const td = Buffer.concat([Buffer.from(type, 'latin1'), data]);
    const crc = Buffer.alloc(4);
    crc.writeUInt32BE(crc32(td));
    return Buffer.concat([len, td, crc]);
  };
  const ihdr = Buffer.alloc(13);
  ihdr.writeUInt32BE(width, 0);
  ihdr.writeUInt32BE(height, 4);
  ihdr[8] = 8;
  ihdr[9] = 2;
  const raw = Buffer.alloc((width * 3 + 1) * height);
  for (let y = 0; y < height; ++y) rgb.copy(raw, y * (width * 3 + 1) + 1, y * width * 3, (y + 1) * width * 3);
  return Buffer.concat([
    Buffer.from([137, 80, 78, 71, 13, 10, 26, 10]), chunk('IHDR', ihdr), chunk('IDAT', zlib.deflateSync(raw)),
    chunk('IEND', Buffer.alloc(0)),
  ]);
}

// `lightlab render SCENE -o OUT --width W --height H` on the desktop (EGL, no display).
export function desktopRender(scene, out, width, height) {
  execFileSync(lightlabBinary, ['render', scene, '-o', out, '--width', String(width), '--height', String(height)],
               {env: {...process.env, EGL_PLATFORM: 'surfaceless'}, stdio: ['ignore', 'ignore', 'pipe']});
}

// --- the page's mirror (page.js), as a keyboard or a screen reader uses it ---

// The page at 1280×720 with its mirror filled (the first frame's panels).
export async function openMirrored(browser, url, {width = 1280, height = 720} = {}) {
  const page = await openPage(browser, url, {width, height});
  await page.waitForFunction(() => document.querySelectorAll('#lightlab-controls .lightlab-control').length > 0,
                             {timeout: 20000});
  return page;
}

// Every node of Chromium's accessibility tree (what a screen reader reads), flattened.
export async function accessibilityNodes(page) {
  const out = [];
  const walk = (node) => {
    if (!node) return;
    out.push(node);
    (node.children || []).forEach(walk);
  };
  walk(await page.accessibility.snapshot({interestingOnly: true}));
  return out;
}

// axe-core's WCAG 2.0/2.1 A and AA violations of the page, one line each.
const axeSource = path.join(root, 'tests/web/node_modules/axe-core/axe.min.js');
export async function axeViolations(page) {
  await page.addScriptTag({path: axeSource});
  const result = await page.evaluate(
      () => window.axe.run(document, {runOnly: {type: 'tag', values: ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa']}}));
  return result.violations.map(
      (v) => `${v.id} (${v.impact}): ${v.help}: ${v.nodes.slice(0, 3).map((n) => n.target.join(' ')).join('; ')}`);
}

// The menu bar's menu named `menu`, then its items named in `items` (a
// submenu, then its item), each pressed as a click on the mirror's button is.
export async function chooseFromMenu(page, menu, ...items) {
  await page.evaluate((name) => [...document.querySelectorAll('#lightlab-controls [role=menubar] button')]
                                    .find((b) => b.textContent === name).click(), menu);
  let opened = menu;
  for (const item of items) {
    const within = `#lightlab-controls [role=menu][aria-label="${opened}"]`;
    await page.waitForSelector(within, {timeout: 10000});
    const names = await page.$$eval(`${within} button`, (bs) => bs.map((b) => b.textContent));
    if (!names.includes(item)) throw new Error(`${opened} holds no ${item} (${names.join(', ')})`);
    await page.evaluate((w, name) => [...document.querySelectorAll(`${w} button`)].find((b) => b.textContent === name)
                                         .click(), within, item);
    opened = item;
  }
}

// A button of the mirror named `label`, pressed once it is there.
export async function pressButton(page, label) {
  await page.waitForFunction((l) => [...document.querySelectorAll('#lightlab-controls button')]
                                 .some((b) => b.textContent === l || b.getAttribute('aria-label') === l),
                             {timeout: 10000}, label);
  await page.evaluate((l) => [...document.querySelectorAll('#lightlab-controls button')]
                                 .find((b) => b.textContent === l || b.getAttribute('aria-label') === l).click(),
                      label);
}

// With LIGHTLAB_WEB_SHOTS=folder, a screenshot of the page as PREFIX-NAME.png there.
export async function keepShot(page, prefix, name) {
  const folder = process.env.LIGHTLAB_WEB_SHOTS;
  if (!folder) return;
  fs.mkdirSync(folder, {recursive: true});
  await page.screenshot({path: path.join(folder, `${prefix}-${name}.png`)});
}

// Waits until a window titled `title` is open (its heading in the mirror), or with `open` false, closed.
export async function waitForWindow(page, title, {open = true} = {}) {
  await page.waitForFunction(
      (t, o) => [...document.querySelectorAll('#lightlab-controls h2')].some((e) => e.textContent === t) === o,
      {timeout: 10000}, title, open);
}
