// LightLab's web page in Debian's headless Chromium (software WebGL2 through
// SwiftShader), driven by puppeteer-core. The site (build-web/site) is served
// here on 127.0.0.1 at a free port; the desktop build (build/) gives the CPU
// reference (tests/web/cpu_reference_render.cpp) and `lightlab render`.
//
//   node --test tests/web/web_test.mjs        (tests/web/run_web_tests.sh builds and runs it)
//
// Environment: LIGHTLAB_WEB_SITE (another site folder, e.g. the broken-shader
// build), LIGHTLAB_DESKTOP_BUILD (default build/), CHROMIUM (default /usr/bin/chromium).

import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import {after, before, describe, test} from 'node:test';
import {pathToFileURL} from 'node:url';

import * as h from './helpers.mjs';

const W = 400, H = 300;
let site, browser;

before(async () => {
  for (const f of [path.join(h.siteDir, 'index.html'), h.lightlabBinary, h.referenceTool]) {
    assert.ok(fs.existsSync(f), `${f} is missing: run tests/web/run_web_tests.sh (it builds what the tests need)`);
  }
  site = await h.serveSite();
  browser = await h.launchBrowser();
});

after(async () => {
  await browser?.close();
  await site?.close();
  fs.rmSync(h.tmp, {recursive: true, force: true});
});

const link = (sceneJson, query = '?ui=0') => `${site.url}${query}#scene=${h.base64url(sceneJson)}`;
const noErrors = (page) => assert.deepEqual(page.lightlabLog.errors, [], 'console errors');
const bytes = (rgb) => rgb.map((v) => Math.round(v * 255));

// The page's view against core's CPU reference: interior pixels within 3/255,
// and enough of them on the object that the comparison means something.
// Returns the comparison (callers that expect a failure look at it).
async function agreement(page, name, sceneJson, {expectAgree = true, exclude = null} = {}) {
  const shot = await h.screenshot(page);
  const ref = h.cpuReference(name, sceneJson, W, H);
  if (exclude) {
    for (let y = exclude.y0; y <= exclude.y1; ++y) {
      for (let x = exclude.x0; x <= exclude.x1; ++x) ref.mask.rgba[(y * W + x) * 4] = 0;
    }
  }
  const background = bytes(JSON.parse(sceneJson).background ?? [0, 0, 0]);
  const c = h.compareImages(shot, ref.image, ref.mask, background);
  if (expectAgree && c.worst > h.kTolerance) {
    const file = h.writeDifferenceImage(name, shot, ref.image, ref.mask);
    assert.fail(`${name}: ${c.failing} of ${c.compared} interior pixels differ by more than ${h.kTolerance}/255; ` +
                `worst ${c.worst}/255 at (${c.worstAt}); difference image: ${file}`);
  }
  assert.ok(c.covered > c.pixels / 50, `${name}: the object covers only ${c.covered} compared pixels`);
  return c;
}

// ---- the scenes the links carry ---------------------------------------------

const {point, directional, object, scene} = h;  // the test scenes' parts (helpers.mjs)
const withLighting = (json, lighting) => {
  const s = JSON.parse(json);
  s.lighting = {...s.lighting, ...lighting};
  return JSON.stringify(s);
};

function agreementScenes() {
  const eight = [];
  for (let i = 0; i < 8; ++i) {
    const a = i * 0.785398;
    eight.push(point([3 * Math.cos(a), 2, 3 * Math.sin(a)], [0.25, 0.25, 0.25], [1, 0.1, 0.02]));
  }
  return [
    // Both slide scenes (per-vertex, k_s = 0), and the specular one per fragment in both models.
    ['slides_point_lighted_cube', h.builtinSceneJson('slides-point-lighted-cube')],
    ['slides_translated_rotated_cube', h.builtinSceneJson('slides-translated-rotated-cube')],
    ['slides_point_lighted_cube_specular_fragment_blinn',
     withLighting(h.builtinSceneJson('slides-point-lighted-cube-specular'),
                  {model: 'blinn-phong', shading: 'fragment'})],
    ['default_sphere_phong', h.builtinSceneJson('default')],
    ['sphere_blinn_phong_32', scene([object('sphere')], [point([2, 3, 4])], {model: 'blinn-phong'})],
    ['sphere_four_coloured_lights',
     scene([object('sphere', [], 64)],
           [point([3, 0, 3], [1, 0, 0]), point([-3, 0, 3], [0, 1, 0]), point([0, 3, 3], [0, 0, 1]),
            directional([0, -1, 1], [0.5, 0.5, 0.5])])],
    ['plane_point_attenuated',
     scene([object('plane', [{scale: [3, 1, 3]}], 50)], [point([0.3, 1.2, 0.5], [1, 1, 1], [1, 0.5, 0.25])],
           {eye: [0, 4, 5]})],
    ['torus_eight_attenuated_lights',
     scene([object('torus', [{rotate: {angle_deg: 30, axis: [1, 0, 0]}}, {scale: [1.5, 1.5, 1.5]}])], eight)],
    ['sphere_vertex_shaded_phong', scene([object('sphere', [], 8)], [point([2, 3, 4])], {shading: 'vertex'})],
    ['torus_vertex_shaded_blinn_attenuated',
     scene([object('torus', [{scale: [1.5, 1.5, 1.5]}], 8)], [point([1, 2, 2], [1, 1, 1], [0.5, 0.2, 0.1])],
           {model: 'blinn-phong', shading: 'vertex'})],
    ['cube_nonuniform_scale_point_and_directional',
     scene([object('cube', [{rotate: {angle_deg: 35, axis: [1, 1, 0]}}, {scale: [1.8, 0.5, 1]}], 16)],
           [point([1.5, 3, 3], [1, 0.8, 0.6]), directional([-1, 1, 0.5], [0.3, 0.4, 1])])],
    ['two_lights_torus', h.builtinSceneJson('two-lights-torus')],
  ];
}

// ---- a. loads, WebGL2, no error, frames -------------------------------------

test('a. the page loads with a WebGL2 context, no console error, and draws frames', {timeout: 60000}, async () => {
  const page = await h.openPage(browser, site.url, {width: 1280, height: 720});
  try {
    const gl = await page.evaluate(() => {
      const canvas = document.getElementById('canvas');
      // getContext with the type the page created returns that context; any other type null.
      const ctx = canvas.getContext('webgl2');
      return {webgl2: ctx instanceof WebGL2RenderingContext, version: ctx && ctx.getParameter(ctx.VERSION),
              width: canvas.width, height: canvas.height, status: !!document.getElementById('status')};
    });
    assert.ok(gl.webgl2, 'the canvas has no WebGL2 context');
    assert.match(gl.version, /WebGL 2\.0/);
    assert.deepEqual([gl.width, gl.height], [1280, 720], 'the canvas fills the viewport at dpr 1');
    assert.equal(gl.status, false, 'the loading message is still shown');
    assert.ok(await h.frames(page) > 0);
    // The default scene with its panels: not a blank canvas.
    const shot = await h.screenshot(page);
    const colours = new Set();
    for (let i = 0; i < shot.rgba.length; i += 4 * 97) colours.add(shot.rgba.readUInt32BE(i));
    assert.ok(colours.size > 50, `the page shows only ${colours.size} colours`);
    noErrors(page);
  } finally {
    await page.closeAll();
  }
});

// ---- b. scene links against core's CPU reference -----------------------------

describe('b. scene links agree with the CPU reference (interior pixels within 3/255)', {concurrency: 2}, () => {
  for (const [name, json] of agreementScenes()) {
    test(name, {timeout: 60000}, async (t) => {
      const page = await h.openPage(browser, link(json), {width: W, height: H});
      try {
        const c = await agreement(page, name, json);
        t.diagnostic(`worst ${c.worst}/255 over ${c.compared} interior pixels, ${c.covered} of them on objects`);
        noErrors(page);
      } finally {
        await page.closeAll();
      }
    });
  }
});

// The bounding box (2 px wider) of the strongly red pixels: an error notice.
function redBox(shot) {
  let box = null;
  for (let y = 0; y < shot.height; ++y) {
    for (let x = 0; x < shot.width; ++x) {
      const i = (y * shot.width + x) * 4;
      const [r, g, b] = [shot.rgba[i], shot.rgba[i + 1], shot.rgba[i + 2]];
      if (r > 90 && r > g + 50 && r > b + 50) {
        box = box ? {x0: Math.min(box.x0, x), y0: Math.min(box.y0, y), x1: Math.max(box.x1, x), y1: Math.max(box.y1, y)}
                  : {x0: x, y0: y, x1: x, y1: y};
      }
    }
  }
  if (!box) return null;
  return {x0: Math.max(0, box.x0 - 2), y0: Math.max(0, box.y0 - 2), x1: Math.min(shot.width - 1, box.x1 + 2),
          y1: Math.min(shot.height - 1, box.y1 + 2)};
}

// ---- e. bad links ------------------------------------------------------------

describe('e. a bad link shows its errors and opens the default scene', () => {
  const defaultJson = () => h.builtinSceneJson('default');
  const cases = [
    ['invalid JSON', '{"version": 1, "objects": [', /^lightlab: scene link: .*invalid JSON/],
    ['a light position of 2 numbers', JSON.stringify({version: 1, lights: [{type: 'point', position: [1, 2]}]}),
     /^lightlab: scene link: lights\[0\]\.position: /],
  ];
  for (const [what, text, expected] of cases) {
    test(what, {timeout: 60000}, async () => {
      const page = await h.openPage(browser, link(text), {width: W, height: H});
      try {
        const errors = page.lightlabLog.errors;
        assert.ok(errors.some((e) => expected.test(e)), `no console error matching ${expected}: ${JSON.stringify(errors)}`);
        assert.ok(errors.every((e) => e.includes('scene link')), `other errors: ${JSON.stringify(errors)}`);
        // The errors are shown in the page too: a red notice over the view.
        const notice = redBox(await h.screenshot(page));
        assert.ok(notice, 'no error notice drawn in the page');
        assert.ok(notice.x1 - notice.x0 > 100 && notice.y1 - notice.y0 > 30, `notice ${JSON.stringify(notice)}`);
        // Around it, the default scene.
        await agreement(page, `bad_link_${what.replace(/\W+/g, '_')}`, defaultJson(), {exclude: notice});
      } finally {
        await page.closeAll();
      }
    });
  }
});

// ---- g. the single file from file:// -----------------------------------------

test('g. the single-file lightlab.html opened from file:// draws the default scene', {timeout: 60000}, async () => {
  assert.ok(fs.existsSync(h.singleFile), `${h.singleFile} is missing`);
  const url = pathToFileURL(h.singleFile).href;
  const page = await h.openPage(browser, `${url}?ui=0`, {width: W, height: H});
  try {
    assert.ok(await h.frames(page) > 0);
    noErrors(page);
    await agreement(page, 'single_file_default', h.builtinSceneJson('default'));
  } finally {
    await page.closeAll();
  }
});

// ---- i. idle -------------------------------------------------------------------

test('i. idle: no frame is drawn for 5 s without input, and input draws again', {timeout: 60000}, async () => {
  const page = await h.openPage(browser, site.url, {width: 800, height: 600});
  try {
    const first = await h.frames(page);
    assert.ok(first > 0);
    await h.sleep(5000);
    assert.equal(await h.frames(page), first, 'frames were drawn without input');
    // The counter is alive: orbiting the view draws.
    await page.mouse.move(600, 300);
    await page.mouse.down();
    await page.mouse.move(650, 320, {steps: 5});
    await page.mouse.up();
    await page.waitForFunction((n) => window.lightlabFrames > n, {polling: 200, timeout: 10000}, first);
    noErrors(page);
  } finally {
    await page.closeAll();
  }
});

// ---- d. the α slider, dragged with the mouse -------------------------------------

// The slider grab's colour (the dark theme's SliderGrab, (89, 158, 250): app/ui/theme.cpp).
const isGrab = (r, g, b) => r >= 40 && r <= 100 && g >= 110 && g <= 170 && b >= 190 && b <= 255;

// Connected runs of grab-coloured rows in the panel (x < panelWidth): [{y0, y1, x0, x1}].
function grabBlobs(shot, panelWidth) {
  const rows = [];
  for (let y = 0; y < shot.height; ++y) {
    let x0 = -1, x1 = -1;
    for (let x = 0; x < panelWidth; ++x) {
      const i = (y * shot.width + x) * 4;
      if (isGrab(shot.rgba[i], shot.rgba[i + 1], shot.rgba[i + 2])) {
        if (x0 < 0) x0 = x;
        x1 = x;
      }
    }
    rows.push(x0 < 0 ? null : {x0, x1});
  }
  const blobs = [];
  for (let y = 0; y < rows.length; ++y) {
    if (!rows[y]) continue;
    const last = blobs[blobs.length - 1];
    const wide = rows[y].x1 - rows[y].x0 > 40;
    if (last && last.y1 === y - 1 && last.wide === wide) {
      last.y1 = y;
      last.x0 = Math.min(last.x0, rows[y].x0);
      last.x1 = Math.max(last.x1, rows[y].x1);
    } else {
      blobs.push({y0: y, y1: y, x0: rows[y].x0, x1: rows[y].x1, wide});
    }
  }
  return blobs;
}

// The α slider's grab: the one the log slider's range bar (broad highlights
// < 100, a wide band of the same blue) lies right under.
function alphaGrab(shot) {
  const blobs = grabBlobs(shot, 400);
  for (let k = 0; k + 1 < blobs.length; ++k) {
    const g = blobs[k], bar = blobs[k + 1];
    if (!g.wide && g.y1 - g.y0 >= 10 && g.x1 - g.x0 <= 20 && bar.wide && bar.y0 - g.y1 <= 4) {
      return {x: (g.x0 + g.x1) / 2, y: (g.y0 + g.y1) / 2, bar};
    }
  }
  return null;
}

// Pixels of the 3D view (right of the panel) brighter than 220 in every channel.
function highlightArea(shot, fromX) {
  let n = 0;
  for (let y = 0; y < shot.height; ++y) {
    for (let x = fromX; x < shot.width; ++x) {
      const i = (y * shot.width + x) * 4;
      if (shot.rgba[i] > 220 && shot.rgba[i + 1] > 220 && shot.rgba[i + 2] > 220) ++n;
    }
  }
  return n;
}

// The scene as the page keeps it (last-scene.json, written when the state is saved).
const keptScene = (page) => page.evaluate(() => {
  Module._lightlab_save_state();
  return JSON.parse(FS.readFile('/config/last-scene.json', {encoding: 'utf8'}));
});

test('d. dragging the α slider with the mouse raises α and shrinks the highlight; it is kept on reload',
     {timeout: 90000}, async () => {
  const page = await h.openPage(browser, site.url, {width: 1280, height: 720});
  try {
    const before = await h.screenshot(page);
    const grab = alphaGrab(before);
    assert.ok(grab, 'the α slider was not found in the panel');
    const areaBefore = highlightArea(before, 420);
    assert.ok(areaBefore > 200, `the default highlight has only ${areaBefore} bright pixels`);

    await page.mouse.move(grab.x, grab.y);
    await page.mouse.down();
    await page.mouse.move(grab.x + 150, grab.y, {steps: 15});
    await page.mouse.up();
    await h.settle(page);

    const after = await h.screenshot(page);
    const moved = alphaGrab(after);
    assert.ok(moved && moved.x > grab.x + 100, `the grab did not follow the mouse: ${JSON.stringify(moved)}`);
    const alpha = (await keptScene(page)).objects[0].material.shininess;
    assert.ok(alpha > 300, `α is ${alpha} after dragging right from 32 on the log slider`);
    const areaAfter = highlightArea(after, 420);
    assert.ok(areaAfter * 4 < areaBefore, `the highlight did not shrink: ${areaBefore} → ${areaAfter} bright pixels`);

    // The page keeps the scene (localStorage): a reload opens it again.
    await page.reload({waitUntil: 'load'});
    await page.waitForFunction(() => window.lightlabFrames > 0, {polling: 200, timeout: 30000});
    await h.settle(page);
    assert.equal((await keptScene(page)).objects[0].material.shininess, alpha, 'α not kept across a reload');
    assert.ok(highlightArea(await h.screenshot(page), 420) * 4 < areaBefore, 'the reloaded page shows the old highlight');
    noErrors(page);
    assert.deepEqual(page.lightlabLog.messages.filter((m) => m.startsWith('warn')), [], 'warnings');
  } finally {
    await page.closeAll();
  }
});

// ---- f. glTF files dropped on the canvas and picked with the file input -------

const samples = path.join(h.root, 'tests/data/gltf-samples');
const invalid = path.join(h.root, 'tests/data/gltf-invalid');

// Drops files on the canvas as a browser does: dragover, then drop with a
// DataTransfer holding them (Emscripten's GLFW reads its files).
async function dropFiles(page, files) {
  const payload = files.map(([name, data]) => ({name, base64: Buffer.from(data).toString('base64')}));
  await page.evaluate((items) => {
    const dt = new DataTransfer();
    for (const it of items) {
      const bin = atob(it.base64);
      const bytes = new Uint8Array(bin.length);
      for (let i = 0; i < bin.length; ++i) bytes[i] = bin.charCodeAt(i);
      dt.items.add(new File([bytes], it.name));
    }
    const canvas = document.getElementById('canvas');
    const at = {bubbles: true, cancelable: true, dataTransfer: dt, clientX: 800, clientY: 360};
    canvas.dispatchEvent(new DragEvent('dragenter', at));
    canvas.dispatchEvent(new DragEvent('dragover', at));
    canvas.dispatchEvent(new DragEvent('drop', at));
  }, payload);
}

// How many pixels differ by more than 8 in some channel.
function changedPixels(a, b) {
  let n = 0;
  for (let i = 0; i < a.rgba.length; i += 4) {
    if (Math.abs(a.rgba[i] - b.rgba[i]) > 8 || Math.abs(a.rgba[i + 1] - b.rgba[i + 1]) > 8 ||
        Math.abs(a.rgba[i + 2] - b.rgba[i + 2]) > 8) {
      ++n;
    }
  }
  return n;
}

async function keepsDrawing(page) {
  const n = await h.frames(page);
  await page.mouse.move(800, 360);
  await page.mouse.down();
  await page.mouse.move(840, 380, {steps: 5});
  await page.mouse.up();
  await page.waitForFunction((k) => window.lightlabFrames > k, {polling: 200, timeout: 10000}, n);
  await h.settle(page);
}

// Box.gltf split into Box.gltf and Box.bin (the sample embeds its buffer as a data: URI).
function splitBox() {
  const gltf = JSON.parse(fs.readFileSync(path.join(samples, 'Box.gltf'), 'utf8'));
  const uri = gltf.buffers[0].uri;
  const bin = Buffer.from(uri.substring(uri.indexOf(',') + 1), 'base64');
  gltf.buffers[0].uri = 'Box.bin';
  const folder = fs.mkdtempSync(path.join(h.tmp, 'box-'));
  fs.writeFileSync(path.join(folder, 'Box.gltf'), JSON.stringify(gltf));
  fs.writeFileSync(path.join(folder, 'Box.bin'), bin);
  return [path.join(folder, 'Box.gltf'), path.join(folder, 'Box.bin')];
}

describe('f. glTF files', () => {
  const opened = async (page, file) => {
    await page.waitForFunction(() => window.lightlabFrames > 0, {polling: 200});
    await h.settle(page);
    const mesh = (await keptScene(page)).objects[0].mesh;
    assert.equal(typeof mesh === 'object' && path.basename(mesh.gltf), file, `the object is ${JSON.stringify(mesh)}`);
  };

  test('a dropped glTF sample renders, with no error', {timeout: 60000}, async () => {
    const page = await h.openPage(browser, site.url, {width: 1280, height: 720});
    try {
      const before = await h.screenshot(page);
      await dropFiles(page, [['Duck-like Box.gltf', fs.readFileSync(path.join(samples, 'Box.gltf'))]]);
      await page.waitForFunction(() => window.lightlabFrames > 0, {polling: 200});
      await h.settle(page);
      await opened(page, 'Duck-like Box.gltf');
      const after = await h.screenshot(page);
      const changed = changedPixels(before, after);
      assert.ok(changed > 20000, `only ${changed} pixels changed after the drop`);
      noErrors(page);
    } finally {
      await page.closeAll();
    }
  });

  test('a .gltf with its .bin, picked together in the file input, renders', {timeout: 60000}, async () => {
    const page = await h.openPage(browser, site.url, {width: 1280, height: 720});
    try {
      const before = await h.screenshot(page);
      const input = await page.$('#lightlab-open');
      await input.uploadFile(...splitBox());
      await page.waitForFunction((k) => window.lightlabFrames > k, {polling: 200, timeout: 20000},
                                 await h.frames(page));
      await opened(page, 'Box.gltf');
      const changed = changedPixels(before, await h.screenshot(page));
      assert.ok(changed > 20000, `only ${changed} pixels changed after opening Box.gltf + Box.bin`);
      noErrors(page);
    } finally {
      await page.closeAll();
    }
  });

  for (const [name, bytes] of [
    ['glb__truncated_chunk_header.glb', () => fs.readFileSync(path.join(invalid, 'glb__truncated_chunk_header.glb'))],
    ['json__invalid_object.gltf', () => fs.readFileSync(path.join(invalid, 'json__invalid_object.gltf'))],
    ['truncated Box.glb', () => Buffer.from('glTF\x02\x00\x00\x00\xff\xff\x00\x00', 'latin1')],
    ['buffer__not_found.gltf', () => fs.readFileSync(path.join(invalid, 'buffer__not_found.gltf'))],
  ]) {
    test(`a hostile file (${name}) gives an error and the page keeps drawing`, {timeout: 60000}, async () => {
      const page = await h.openPage(browser, site.url, {width: 1280, height: 720});
      try {
        const sceneBefore = await keptScene(page);
        await dropFiles(page, [[name.replace(/ /g, '_'), bytes()]]);
        await page.waitForFunction(() => window.lightlabFrames > 0, {polling: 200});
        await h.sleep(500);
        await h.settle(page);
        const errors = page.lightlabLog.errors;
        assert.ok(errors.length > 0, 'no error reported');
        assert.ok(errors.some((e) => e.includes(name.replace(/ /g, '_'))), `no error names the file: ${errors}`);
        assert.ok(!errors.some((e) => e.startsWith('pageerror')), `the page threw: ${errors}`);
        assert.ok(redBox(await h.screenshot(page)), 'no error notice in the page');
        assert.deepEqual((await keptScene(page)).objects, sceneBefore.objects, 'the scene changed');
        await keepsDrawing(page);
      } finally {
        await page.closeAll();
      }
    });
  }
});

// ---- h. a screenshot download reopens on the desktop to the same image -----------

test('h. a screenshot download (Ctrl+S) is a PNG whose scene chunk renders to the same image on the desktop',
     {timeout: 90000}, async () => {
  const json = h.builtinSceneJson('two-lights-torus');
  const page = await h.openPage(browser, link(json), {width: W, height: H});
  const downloads = fs.mkdtempSync(path.join(h.tmp, 'downloads-'));
  try {
    const cdp = await page.createCDPSession();
    await cdp.send('Page.setDownloadBehavior', {behavior: 'allow', downloadPath: downloads});
    const view = await h.screenshot(page);
    await page.keyboard.down('Control');
    await page.keyboard.press('KeyS');
    await page.keyboard.up('Control');
    await page.waitForFunction(() => (window.lightlabDownloads || []).length > 0, {polling: 200, timeout: 20000});
    const [listed] = await page.evaluate(() => window.lightlabDownloads);
    assert.match(listed.name, /^lightlab-\d{8}-\d{6}\.png$/);
    const file = path.join(downloads, listed.name);
    const deadline = Date.now() + 20000;
    while (!(fs.existsSync(file) && fs.statSync(file).size === listed.size) && Date.now() < deadline) await h.sleep(200);
    assert.ok(fs.existsSync(file), `the download ${listed.name} did not arrive in ${downloads}`);
    const shot = h.decodePng(fs.readFileSync(file));
    assert.deepEqual([shot.width, shot.height], [W, H], 'the screenshot has the view\'s size');
    // The PNG is the view the page shows.
    const same = h.compareImages(shot, view, {rgba: Buffer.alloc(W * H * 4, 255)});
    assert.equal(same.worst, 0, `the screenshot differs from the page's view by up to ${same.worst}/255`);
    // Its scene chunk is the scene, and the desktop renders it to the same image.
    const chunk = shot.text['lightlab:scene'];
    assert.ok(chunk, 'no lightlab:scene chunk');
    assert.deepEqual(JSON.parse(chunk), JSON.parse(json));
    const again = path.join(h.tmp, 'again.png');
    h.desktopRender(file, again, W, H);
    const desktop = h.decodePng(fs.readFileSync(again));
    const ref = h.cpuReference('screenshot_reopened', chunk, W, H);
    const c = h.compareImages(desktop, shot, ref.mask, bytes(JSON.parse(chunk).background));
    if (c.worst > h.kTolerance) {
      assert.fail(`the desktop's render of the screenshot differs from it: ${c.failing} of ${c.compared} pixels; ` +
                  `worst ${c.worst}/255 at (${c.worstAt}); ${h.writeDifferenceImage('screenshot_reopened', desktop, shot, ref.mask)}`);
    }
    assert.ok(c.covered > c.pixels / 50);
    noErrors(page);
  } finally {
    await page.closeAll();
  }
});

// ---- j. lessons in the browser ----------------------------------------------

test('j. #open=builtin:lesson-lighting and a lesson link open lessons; Page Down and Page Up step',
     {timeout: 90000}, async () => {
  const waitTitle = (page, re) =>
    page.waitForFunction((src) => new RegExp(src).test(document.title), {polling: 200, timeout: 20000}, re.source);
  let page = await h.openPage(browser, `${site.url}#open=builtin:lesson-lighting`, {width: 1280, height: 720});
  try {
    await waitTitle(page, /Lighting, step by step \(1\/11\)/);
    await page.keyboard.press('PageDown');
    await waitTitle(page, /\(2\/11\)/);
    await page.keyboard.press('ArrowRight');
    await waitTitle(page, /\(3\/11\)/);
    await page.keyboard.press('PageUp');
    await page.keyboard.press('PageUp');
    await waitTitle(page, /\(1\/11\)/);
    noErrors(page);
  } finally {
    await page.closeAll();
  }
  // A lesson carried whole in the link, one of its steps inline.
  const lesson = JSON.stringify({title: 'Linked', steps: [
    {title: 'Sphere', scene: 'builtin:default'},
    {title: 'Torus', scene: JSON.parse(h.builtinSceneJson('two-lights-torus')), set: ['objects[0].material.shininess=8']},
  ]});
  page = await h.openPage(browser, `${site.url}#scene=${h.base64url(lesson)}`, {width: 800, height: 500});
  try {
    await waitTitle(page, /Linked \(1\/2\)/);
    await page.keyboard.press('End');
    await waitTitle(page, /Linked \(2\/2\)/);
    noErrors(page);
  } finally {
    await page.closeAll();
  }
  // A broken step: the error names its key path, the default scene opens.
  const broken = JSON.stringify({steps: [{title: 'A', scene: {lights: [{position: [0, 1]}]}}]});
  page = await h.openPage(browser, `${site.url}#scene=${h.base64url(broken)}`, {width: 800, height: 500});
  try {
    assert.ok(page.lightlabLog.errors.some((e) => e.includes('steps[0].scene.lights[0].position')),
              `no console error names the key path: ${JSON.stringify(page.lightlabLog.errors)}`);
    assert.doesNotMatch(await page.title(), /\(1\/1\)/);
  } finally {
    await page.closeAll();
  }
});

// ---- c. the comparison bites: a broken shader variant fails it ---------------------

test('c. a site with a broken shader (Phong and Blinn-Phong swapped) fails the comparison', {timeout: 90000},
     async (t) => {
  const brokenSite = process.env.LIGHTLAB_WEB_BROKEN_SITE || path.join(h.root, 'build-web/site-variant');
  assert.ok(fs.existsSync(path.join(brokenSite, 'index.html')),
            `${brokenSite} is missing: tests/web/build_broken_variant.sh builds it`);
  const variant = await h.serveSite(brokenSite);
  try {
    for (const [name, json] of [
      ['broken_default_sphere_phong', h.builtinSceneJson('default')],
      ['broken_sphere_blinn_phong_32', scene([object('sphere')], [point([2, 3, 4])], {model: 'blinn-phong'})],
    ]) {
      const page = await h.openPage(browser, `${variant.url}?ui=0#scene=${h.base64url(json)}`, {width: W, height: H});
      try {
        noErrors(page);
        const c = await agreement(page, name, json, {expectAgree: false});
        t.diagnostic(`${name}: ${c.failing} of ${c.compared} pixels beyond ${h.kTolerance}/255, worst ${c.worst}/255`);
        assert.ok(c.worst > h.kTolerance && c.failing > 20, `the broken variant went unnoticed on ${name}: ` +
                  `worst ${c.worst}/255, ${c.failing} pixels beyond the tolerance`);
      } finally {
        await page.closeAll();
      }
    }
  } finally {
    await variant.close();
  }
});

// ---- k. prefers-contrast: more on a first start ------------------------------------

// The most common colour of the sidebar (x < 300 below the menu bar): its panel.
function panelColour(shot) {
  const counts = new Map();
  for (let y = 60; y < shot.height - 20; y += 3) {
    for (let x = 0; x < 300; x += 3) {
      const i = (y * shot.width + x) * 4;
      const key = (shot.rgba[i] << 16) | (shot.rgba[i + 1] << 8) | shot.rgba[i + 2];
      counts.set(key, (counts.get(key) || 0) + 1);
    }
  }
  const [key] = [...counts.entries()].sort((a, b) => b[1] - a[1])[0];
  return [key >> 16, (key >> 8) & 255, key & 255];
}

test('k. a first start in a browser that prefers more contrast opens in the high-contrast theme', {timeout: 60000},
     async () => {
  // Each page has its own browser context: nothing is saved, a first start each.
  const more = await h.openPage(browser, site.url, {width: 1280, height: 720,
                                                    media: [{name: 'prefers-contrast', value: 'more'}]});
  try {
    assert.deepEqual(panelColour(await h.screenshot(more)), [0, 0, 0], 'the panels are the high-contrast black');
    noErrors(more);
  } finally {
    await more.closeAll();
  }
  const plain = await h.openPage(browser, site.url, {width: 1280, height: 720,
                                                     media: [{name: 'prefers-contrast', value: 'no-preference'}]});
  try {
    const [r, g, b] = panelColour(await h.screenshot(plain));
    assert.ok(r > 15 && r < 45 && b > r, `the panels are the dark theme's grey-blue, not (${r}, ${g}, ${b})`);
    noErrors(plain);
  } finally {
    await plain.closeAll();
  }
});
