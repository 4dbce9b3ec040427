// The pages `lightlab export-webgl` writes (issue 25), in Debian's headless
// Chromium: each page's picture against core's CPU reference (interior
// pixels within 3/255, as the web page's own), with WebGL 2 and with WebGL 2
// hidden (the page's WebGL 1 path); no console error, no network request,
// HTML Tidy's approval; the canvas filling the window at its aspect; a drag
// orbiting; a glTF over the size limit refused with nothing written; and a
// deliberately broken specular term that the comparison must catch.
// Needs only the desktop build (lightlab, lightlab_cpu_reference_render) and
// tidy (scripts/install-web-deps.sh), not the Emscripten site.
//
//   LIGHTLAB_DESKTOP_BUILD=$PWD/build node --test --test-concurrency=1 tests/web/export_webgl_test.mjs

import assert from 'node:assert/strict';
import {execFileSync, spawnSync} from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import {after, before, describe, test} from 'node:test';
import {pathToFileURL} from 'node:url';

import * as h from './helpers.mjs';

const W = 400, H = 300;
const dir = path.join(h.tmp, 'export-webgl');
let browser;

before(async () => {
  for (const f of [h.lightlabBinary, h.referenceTool]) {
    assert.ok(fs.existsSync(f), `${f} is missing: build the desktop tree (scripts/build.sh)`);
  }
  fs.mkdirSync(dir, {recursive: true});
  browser = await h.launchBrowser();
});

after(async () => {
  await browser?.close();
  fs.rmSync(h.tmp, {recursive: true, force: true});
});

// `lightlab export-webgl SCENE -o OUT`; its exit status and output.
function exportPage(scene, out, env = {}) {
  const r = spawnSync(h.lightlabBinary, ['export-webgl', scene, '-o', out],
                      {env: {...process.env, ...env}, encoding: 'utf8'});
  return {status: r.status, stdout: r.stdout, stderr: r.stderr};
}

// The scene file for `json` and its exported page.
function exported(name, json, env = {}) {
  const scene = path.join(dir, `${name}.json`);
  fs.writeFileSync(scene, json);
  const page = path.join(dir, `${name}.html`);
  const r = exportPage(scene, page, env);
  assert.equal(r.status, 0, `export-webgl ${name}: ${r.stderr}`);
  return page;
}

// Opens `file` at W×H in a fresh context, recording console errors and every
// request but the page's own; `webgl1` hides WebGL 2 before the page runs.
async function openExported(file, {webgl1 = false, noWebgl = false, width = W, height = H} = {}) {
  const context = await browser.createBrowserContext();
  const page = await context.newPage();
  const url = pathToFileURL(file).href;
  page.errors = [];
  page.requests = [];
  page.on('console', (m) => { if (m.type() === 'error' || m.type() === 'warning') page.errors.push(m.text()); });
  page.on('pageerror', (e) => page.errors.push(`pageerror: ${e.message}`));
  page.on('request', (r) => { if (r.url() !== url) page.requests.push(r.url()); });
  if (webgl1 || noWebgl) {
    await page.evaluateOnNewDocument((hidden) => {
      const getContext = HTMLCanvasElement.prototype.getContext;
      HTMLCanvasElement.prototype.getContext = function(type, ...rest) {
        return hidden.includes(type) ? null : getContext.call(this, type, ...rest);
      };
    }, noWebgl ? ['webgl2', 'webgl'] : ['webgl2']);
  }
  await page.setViewport({width, height, deviceScaleFactor: 1});
  await page.goto(url, {waitUntil: 'load'});
  await drawn(page);
  page.closeAll = () => context.close();
  return page;
}

const drawn = (page) => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));

// Which WebGL the page's canvas has: getContext with the type it was created with returns it, any other null.
const contextKind = (page) => page.evaluate(() => {
  const canvas = document.querySelector('canvas');
  if (canvas.getContext('webgl2') instanceof WebGL2RenderingContext) return 'webgl2';
  return canvas.getContext('webgl') instanceof WebGLRenderingContext ? 'webgl1' : 'none';
});

async function agreement(page, name, sceneJson, {width = W, height = H} = {}) {
  const shot = await h.screenshot(page);
  const ref = h.cpuReference(name, sceneJson, width, height);
  const background = (JSON.parse(sceneJson).background ?? [0, 0, 0]).map((v) => Math.round(v * 255));
  const c = h.compareImages(shot, ref.image, ref.mask, background);
  c.differenceImage = () => h.writeDifferenceImage(name, shot, ref.image, ref.mask);
  assert.ok(c.covered > c.pixels / 50, `${name}: the objects cover only ${c.covered} compared pixels`);
  return c;
}

function assertAgrees(c, name) {
  if (c.worst > h.kTolerance) {
    assert.fail(`${name}: ${c.failing} of ${c.compared} interior pixels differ by more than ${h.kTolerance}/255; ` +
                `worst ${c.worst}/255 at (${c.worstAt}); difference image: ${c.differenceImage()}`);
  }
}

// ---- the scenes -----------------------------------------------------------------

const {point, directional, object, scene} = h;
const box = path.join(h.root, 'tests/data/gltf-samples/Box.gltf');

function exportScenes() {
  return [
    ['slides_point_lighted_cube', h.builtinSceneJson('slides-point-lighted-cube')],
    ['slides_translated_rotated_cube', h.builtinSceneJson('slides-translated-rotated-cube')],
    ['default', h.builtinSceneJson('default')],
    ['four_lights_point_and_directional',
     scene([object('sphere', [], 64)],
           [point([3, 0, 3], [1, 0, 0]), directional([0, -1, 1], [0.5, 0.5, 0.5]), point([-3, 0, 3], [0, 1, 0]),
            point([0, 3, 3], [0, 0, 1])])],
    ['plane_attenuated', scene([object('plane', [{scale: [3, 1, 3]}], 50)],
                               [point([0.3, 1.2, 0.5], [1, 1, 1], [1, 0.5, 0.25])], {eye: [0, 4, 5]})],
    ['torus_per_vertex_attenuated',
     scene([object('torus', [{scale: [1.5, 1.5, 1.5]}], 8)], [point([1, 2, 2], [1, 1, 1], [0.5, 0.2, 0.1])],
           {shading: 'vertex'})],
    ['sphere_and_cube_blinn_phong',
     scene([object('sphere', [{translate: [-1.1, 0, 0]}]),
            object('cube', [{translate: [1.2, 0, 0]}, {rotate: {angle_deg: 35, axis: [1, 1, 0]}}, {scale: [0.6, 0.9, 0.6]}],
                   16)],
           [point([2, 3, 4])], {model: 'blinn-phong'})],
    ['gltf_box_framed',
     scene([object({gltf: box}, [{rotate: {angle_deg: 25, axis: [0, 1, 0]}}], 20)], [point([2, 3, 4])],
           {camera: {frame: true}})],
    ['cube_energy_normalised_directional',
     scene([object('cube', [{rotate: {angle_deg: 35, axis: [1, 1, 0]}}, {scale: [1.8, 0.5, 1]}], 16)],
           [directional([-1, 1, 0.5], [0.3, 0.4, 1]), point([1.5, 3, 3], [1, 0.8, 0.6])],
           {lighting: {specular_normalisation: 'energy'}})],
  ];
}

// ---- a. every page draws what core computes --------------------------------------

describe('a. exported pages agree with the CPU reference (interior pixels within 3/255)', () => {
  for (const [name, json] of exportScenes()) {
    for (const webgl1 of [false, true]) {
      const label = `${name}${webgl1 ? ', WebGL 2 hidden' : ''}`;
      test(label, {timeout: 60000}, async (t) => {
        const file = exported(name, json);
        const page = await openExported(file, {webgl1});
        try {
          assert.equal(await contextKind(page), webgl1 ? 'webgl1' : 'webgl2');
          const c = await agreement(page, label.replace(/\W+/g, '_'), json);
          assertAgrees(c, label);
          t.diagnostic(`worst ${c.worst}/255 over ${c.compared} interior pixels, ${c.covered} of them on objects`);
          assert.deepEqual(page.errors, [], 'console errors or warnings');
          assert.deepEqual(page.requests, [], 'requests other than the page itself');
        } finally {
          await page.closeAll();
        }
      });
    }
  }
});

// ---- b. the page as a file and as a window ---------------------------------------

test('b. every exported page passes HTML Tidy with no warning', {timeout: 120000}, () => {
  for (const [name, json] of exportScenes()) {
    const file = exported(`tidy_${name}`, json);
    const r = spawnSync('tidy', ['-q', '-e', file], {encoding: 'utf8'});
    assert.equal(r.error, undefined, 'tidy is missing: bash scripts/install-web-deps.sh installs it');
    assert.equal(r.status, 0, `tidy on ${name}: ${r.stderr}`);
  }
});

test('c. the canvas fills the window with no scroll bar and follows its size at its aspect and pixel ratio', {timeout: 60000},
     async () => {
       const json = h.builtinSceneJson('default');
       const page = await openExported(exported('resized', json), {width: 1280, height: 720});
       try {
         const fills = () => page.evaluate(() => {
           const c = document.querySelector('canvas'), r = c.getBoundingClientRect();
           return [c.width, c.height, r.left, r.top, document.documentElement.scrollWidth,
                   document.documentElement.scrollHeight];
         });
         assert.deepEqual(await fills(), [1280, 720, 0, 0, 1280, 720]);
         // Narrower than tall: the camera takes the window's aspect, as LightLab's view does.
         await page.setViewport({width: 240, height: 360, deviceScaleFactor: 1});
         await drawn(page);
         assert.deepEqual(await fills(), [240, 360, 0, 0, 240, 360]);
         assertAgrees(await agreement(page, 'resized_240x360', json, {width: 240, height: 360}), 'resized to 240×360');
         // At two device pixels per CSS pixel the canvas has the screen's pixels, and still agrees.
         await page.setViewport({width: 320, height: 240, deviceScaleFactor: 2});
         await drawn(page);
         assert.deepEqual(await fills(), [640, 480, 0, 0, 320, 240]);
         assertAgrees(await agreement(page, 'dpr2_640x480', json, {width: 640, height: 480}), 'at 640×480, dpr 2');
         assert.deepEqual(page.errors, []);
       } finally {
         await page.closeAll();
       }
     });

test('d. dragging orbits the camera', {timeout: 60000}, async () => {
  const page = await openExported(exported('orbit', h.builtinSceneJson('slides-point-lighted-cube')));
  try {
    const before = await h.screenshot(page);
    await page.mouse.move(200, 150);
    await page.mouse.down();
    await page.mouse.move(260, 170, {steps: 6});
    await page.mouse.up();
    await drawn(page);
    const afterDrag = await h.screenshot(page);
    let changed = 0;
    for (let i = 0; i < before.rgba.length; i += 4) if (before.rgba[i] !== afterDrag.rgba[i]) ++changed;
    assert.ok(changed > (W * H) / 20, `only ${changed} pixels changed after a drag`);
    assert.deepEqual(page.errors, []);
  } finally {
    await page.closeAll();
  }
});

test('d2. without any WebGL the page says so, with no error', {timeout: 60000}, async () => {
  const page = await openExported(exported('no_webgl', h.builtinSceneJson('default')), {noWebgl: true});
  try {
    assert.match(await page.evaluate(() => document.body.textContent), /This browser has no WebGL/);
    assert.deepEqual(page.errors, []);
  } finally {
    await page.closeAll();
  }
});

// ---- c. refusals -----------------------------------------------------------------

// A .gltf of `triangles` separate triangles (3 vertices each) with its .bin beside it.
function writeLargeGltf(file, triangles) {
  const vertices = triangles * 3;
  const data = new Float32Array(vertices * 6);
  for (let v = 0; v < vertices; ++v) {
    const t = Math.floor(v / 3), corner = v % 3;
    data.set([(t % 300) * 0.01 + (corner === 1 ? 0.01 : 0), Math.floor(t / 300) * 0.01 + (corner === 2 ? 0.01 : 0), 0],
             v * 3);
    data.set([0, 0, 1], vertices * 3 + v * 3);
  }
  const bin = file.replace(/\.gltf$/, '.bin');
  fs.writeFileSync(bin, Buffer.from(data.buffer));
  const bytes = vertices * 12;
  const max = [2.99 + 0.01, Math.floor((triangles - 1) / 300) * 0.01 + 0.01, 0];
  fs.writeFileSync(file, JSON.stringify({
    asset: {version: '2.0'},
    scenes: [{nodes: [0]}],
    nodes: [{mesh: 0}],
    meshes: [{primitives: [{attributes: {POSITION: 0, NORMAL: 1}}]}],
    buffers: [{uri: path.basename(bin), byteLength: 2 * bytes}],
    bufferViews: [{buffer: 0, byteOffset: 0, byteLength: bytes}, {buffer: 0, byteOffset: bytes, byteLength: bytes}],
    accessors: [
      {bufferView: 0, componentType: 5126, count: vertices, type: 'VEC3', min: [0, 0, 0], max},
      {bufferView: 1, componentType: 5126, count: vertices, type: 'VEC3'},
    ],
  }));
}

test('e. a glTF model over the size limit is refused, naming the limit, and nothing is written', () => {
  const folder = path.join(dir, 'large');
  fs.mkdirSync(folder, {recursive: true});
  writeLargeGltf(path.join(folder, 'large.gltf'), 22000);  // 66000 vertices
  const sceneFile = path.join(folder, 'large.json');
  fs.writeFileSync(sceneFile, scene([object({gltf: 'large.gltf'})], [point([2, 3, 4])], {camera: {frame: true}}));
  const out = path.join(folder, 'page.html');
  const before = fs.readdirSync(folder).sort();
  const r = exportPage(sceneFile, out);
  assert.equal(r.status, 1, r.stderr);
  assert.match(r.stderr, /large\.json: objects\[0\]: large\.gltf: 66000 vertices; an exported page draws at most 65536/);
  assert.match(r.stderr, /nothing written to .*page\.html/);
  assert.deepEqual(fs.readdirSync(folder).sort(), before, 'a file was left behind');
  // Under the limit the same model is exported.
  writeLargeGltf(path.join(folder, 'large.gltf'), 21000);
  assert.equal(exportPage(sceneFile, out).status, 0);
  assert.ok(fs.existsSync(out));
});

test('f. a bad scene names the file, the place and what was expected; nothing is written', () => {
  const sceneFile = path.join(dir, 'bad.json');
  fs.writeFileSync(sceneFile, JSON.stringify({version: 1, lights: [{type: 'point', position: [1, 2]}]}));
  const out = path.join(dir, 'bad.html');
  const r = exportPage(sceneFile, out);
  assert.equal(r.status, 1);
  assert.match(r.stderr, /bad\.json.*lights\[0\]\.position: /);
  assert.ok(!fs.existsSync(out));
  const png = path.join(dir, 'page.png');
  const wrong = exportPage('builtin:default', png);
  assert.equal(wrong.status, 1);
  assert.match(wrong.stderr, /page\.png: expected a \.html file/);
  assert.ok(!fs.existsSync(png));
});

// ---- d. the comparison bites -----------------------------------------------------

test('g. a page with the specular term\'s sign flipped (r = 2(n·l)n + l) fails the comparison', {timeout: 60000},
     async () => {
       const shipped = fs.readFileSync(path.join(h.root, 'shaders/webgl_export/lighting.glsl'), 'utf8');
       const correct = 'vec3 r = 2.0 * nDotL * n - l;';
       assert.ok(shipped.includes(correct), `shaders/webgl_export/lighting.glsl no longer has '${correct}'`);
       const brokenDir = path.join(dir, 'broken-shaders');
       fs.mkdirSync(path.join(brokenDir, 'webgl_export'), {recursive: true});
       fs.writeFileSync(path.join(brokenDir, 'webgl_export/lighting.glsl'),
                        shipped.replace(correct, 'vec3 r = 2.0 * nDotL * n + l;'));
       const json = h.builtinSceneJson('default');
       const file = exported('broken_specular', json, {LIGHTLAB_SHADER_DIR: brokenDir});
       assert.ok(fs.readFileSync(file, 'utf8').includes('n + l;'), 'the broken template was not used');
       const page = await openExported(file);
       try {
         const c = await agreement(page, 'broken_specular', json);
         assert.ok(c.worst > 3 * h.kTolerance, `the broken page still agrees (worst ${c.worst}/255)`);
       } finally {
         await page.closeAll();
       }
     });
