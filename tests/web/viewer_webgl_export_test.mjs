// File ▸ Export as WebGL page and Teach ▸ Show code on the web page (issue
// 25), driven through the page's mirror as a screen reader or a keyboard
// user drives the menus:
//  a. File ▸ Export as WebGL page (download) hands the page over as a
//     download named after the scene, byte for byte the page `lightlab
//     export-webgl` writes for the same scene, with a notice saying so;
//  b. Teach ▸ Show code: a window with a heading and a Close button, and the
//     vertex and fragment shaders as read-only text areas holding exactly
//     the shaders of that page; Blinn-Phong chosen in the Lighting model
//     panel, the fragment shader follows (n·h), and Copy puts it on the
//     clipboard.
//
//   node --test tests/web/viewer_webgl_export_test.mjs   (tests/web/run_web_tests.sh builds what it needs)

import assert from 'node:assert/strict';
import {spawnSync} from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import {after, before, describe, test} from 'node:test';

import * as h from './helpers.mjs';

let site, browser;

before(async () => {
  assert.ok(fs.existsSync(path.join(h.siteDir, 'index.html')), 'run tests/web/run_web_tests.sh first');
  assert.ok(fs.existsSync(h.lightlabBinary), `${h.lightlabBinary}: the desktop build`);
  site = await h.serveSite();
  browser = await h.launchBrowser();
});

after(async () => {
  await browser?.close();
  await site?.close();
});

const sceneJson = h.scene([h.object('sphere', [], 48), h.object('cube', [{translate: [1.6, 0, 0]}])],
                          [h.point([2, 3, 4], [1, 1, 1], [1, 0.05, 0.01]), h.directional([-1, 1, 1])]);

const openMirrored = (url) => h.openMirrored(browser, url);
// A menu of the bar, then one of its items, pressed as a click on the mirror's buttons does.
const chooseFromMenu = h.chooseFromMenu;
const shot = (page, name) => h.keepShot(page, 'webgl-export', name);

// The page the desktop's CLI writes for the scene: the file is named as the
// web page names a linked scene ("scene link"), so the two pages' titles agree.
function cliPage() {
  const dir = fs.mkdtempSync(path.join(h.tmp, 'cli-'));
  const scene = path.join(dir, 'scene link.json');
  fs.writeFileSync(scene, sceneJson);
  const out = path.join(dir, 'page.html');
  const r = spawnSync(h.lightlabBinary, ['export-webgl', scene, '-o', out], {encoding: 'utf8'});
  assert.equal(r.status, 0, r.stderr);
  return fs.readFileSync(out, 'utf8');
}

// A page's text with its meshes' base64 left out, and the meshes' numbers.
function meshData(html) {
  const arrays = [];
  const text = html.replace(/(positions|normals|indices): '([A-Za-z0-9+/=]*)'/g, (all, kind, b64) => {
    const bytes = Buffer.from(b64, 'base64');
    const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
    const values = [];
    for (let k = 0; k < bytes.length; k += kind === 'indices' ? 2 : 4) {
      values.push(kind === 'indices' ? view.getUint16(k, true) : view.getFloat32(k, true));
    }
    arrays.push({kind, values});
    return `${kind}: '…'`;
  });
  return {text, arrays};
}

const shaderOf = (html, id) => html.match(new RegExp(`<script id="${id}"[^>]*>\\n([\\s\\S]*?)</script>`))?.[1];

// File > Export as WebGL page (download), its window's choices, Export…: the
// download's file name and text.
async function exportPage(page, downloads, choose = async () => {}) {
  const before = await page.evaluate(() => (window.lightlabDownloads || []).length);
  await chooseFromMenu(page, 'File', 'Export as WebGL page (download)');
  await h.waitForWindow(page, 'Export as WebGL page');
  await choose();
  await h.pressButton(page, 'Export...');
  await page.waitForFunction((n) => (window.lightlabDownloads || []).length > n, {polling: 200, timeout: 30000},
                             before);
  const listed = (await page.evaluate(() => window.lightlabDownloads))[before];
  const file = path.join(downloads, listed.name);
  const deadline = Date.now() + 20000;
  while (!(fs.existsSync(file) && fs.statSync(file).size === listed.size) && Date.now() < deadline) {
    await h.sleep(200);
  }
  return {name: listed.name, html: fs.readFileSync(file, 'utf8')};
}

describe('File > Export as WebGL page and Teach > Show code on the page', () => {
  test('a. the export is a download, the page lightlab export-webgl writes for the same scene', {timeout: 90000},
       async () => {
    const page = await openMirrored(`${site.url}#scene=${h.base64url(sceneJson)}`);
    const downloads = fs.mkdtempSync(path.join(h.tmp, 'webgl-downloads-'));
    try {
      const cdp = await page.createCDPSession();
      await cdp.send('Page.setDownloadBehavior', {behavior: 'allow', downloadPath: downloads});
      const {name, html} = await exportPage(page, downloads);
      assert.equal(name, 'scene-link.html', 'named after the scene');
      const cli = cliPage();
      if (html !== cli) {
        fs.mkdirSync(h.failureDir, {recursive: true});
        fs.writeFileSync(path.join(h.failureDir, 'viewer-export-web.html'), html);
        fs.writeFileSync(path.join(h.failureDir, 'viewer-export-cli.html'), cli);
      }
      // The same page but for the built-in meshes' last bits: the page
      // tessellates the sphere with Emscripten's sin and cos, the desktop
      // with glibc's.
      const web = meshData(html), desktop = meshData(cli);
      assert.equal(web.text, desktop.text,
                   `the page lightlab export-webgl writes, line for line (both in ${h.failureDir})`);
      assert.equal(web.arrays.length, desktop.arrays.length);
      web.arrays.forEach((a, i) => {
        assert.equal(a.kind, desktop.arrays[i].kind);
        assert.equal(a.values.length, desktop.arrays[i].values.length, `${a.kind} ${i}: as many values`);
        const worst = a.values.reduce((m, v, k) => Math.max(m, Math.abs(v - desktop.arrays[i].values[k])), 0);
        assert.ok(a.kind === 'indices' ? worst === 0 : worst <= 1e-6, `${a.kind} ${i}: worst difference ${worst}`);
      });
      await page.waitForFunction(() => [...document.querySelectorAll('#lightlab-controls [role=status]')]
                                     .some((p) => /^WebGL page exported: /.test(p.textContent)), {timeout: 10000});
      await shot(page, 'downloaded');
      assert.deepEqual(page.lightlabLog.errors, []);
    } finally {
      await page.closeAll();
    }
  });

  test('a2. the window\'s Assignment starter: the page of the exercise chosen, its function left to do',
       {timeout: 120000}, async () => {
    const page = await openMirrored(`${site.url}#scene=${h.base64url(sceneJson)}`);
    const downloads = fs.mkdtempSync(path.join(h.tmp, 'webgl-starter-downloads-'));
    try {
      const cdp = await page.createCDPSession();
      await cdp.send('Page.setDownloadBehavior', {behavior: 'allow', downloadPath: downloads});
      const {name, html} = await exportPage(page, downloads, async () => {
        await page.click('#lightlab-controls input[type=checkbox][aria-label="Assignment starter"]');
        await page.waitForSelector('#lightlab-controls select[aria-label="Exercise"]', {timeout: 10000});
        const options = await page.$$eval('#lightlab-controls select[aria-label="Exercise"] option',
                                          (os) => os.map((o) => o.textContent));
        assert.deepEqual(options.length, 5, `the five built-in exercises (${options.join(', ')})`);
        // What a screen reader reads: the box, checked, and the list with the exercise chosen.
        const nodes = await h.accessibilityNodes(page);
        const box = nodes.find((n) => n.role === 'checkbox' && n.name === 'Assignment starter');
        assert.equal(box?.checked, true, 'the Assignment starter box, checked, to a screen reader');
        const list = nodes.find((n) => n.role === 'combobox' && n.name === 'Exercise');
        assert.ok(list, 'the list of exercises, to a screen reader');
        assert.equal(list.value, options[0], 'its value: the exercise chosen');
        assert.ok(nodes.find((n) => n.role === 'heading' && n.name === 'Export as WebGL page'), 'the window\'s heading');
        await shot(page, 'starter-window');
      });
      assert.equal(name, 'scene-link-starter.html');
      assert.match(html, /builtin:exercise-point-light/, 'the first exercise, named in the page');
      assert.match(html, /TODO/, 'its function left for the student');
      assert.match(html, /<script id="your-function"/, 'in a script of its own');
      assert.deepEqual(page.lightlabLog.errors, []);
    } finally {
      await page.closeAll();
    }
  });

  test('b. Show code shows the page\'s shaders as read-only text that follows the scene, with Copy and Close',
       {timeout: 90000}, async () => {
    const page = await openMirrored(`${site.url}#scene=${h.base64url(sceneJson)}`);
    try {
      const cli = cliPage();
      await chooseFromMenu(page, 'Teach', 'Show code');
      await h.waitForWindow(page, 'Show code');
      const area = (name) => page.$(`#lightlab-controls textarea[aria-label="${name}"]`);
      await page.waitForFunction(() => document.querySelector('#lightlab-controls textarea[aria-label="Fragment shader"]')
                                     ?.value.length > 0, {timeout: 10000});
      for (const [name, id] of [['Vertex shader', 'vertex-shader'], ['Fragment shader', 'fragment-shader']]) {
        const el = await area(name);
        assert.ok(el, `${name}: a text area`);
        assert.equal(await el.evaluate((e) => e.readOnly), true, `${name}: read-only`);
        const expected = shaderOf(cli, id);
        assert.ok(expected, `the CLI's page holds its ${id}`);
        assert.equal(await el.evaluate((e) => e.value), expected, `${name}: the page's own`);
      }
      const nodes = await h.accessibilityNodes(page);
      assert.ok(nodes.find((n) => n.role === 'heading' && n.name === 'Show code'), 'a heading');
      assert.ok(nodes.find((n) => n.role === 'button' && n.name === 'Close Show code'), 'a Close button');
      assert.ok(nodes.find((n) => n.role === 'textbox' && n.name === 'Fragment shader'), 'the shader, to a screen reader');
      await shot(page, 'show-code');

      // Typing in it changes nothing: it is the program's text.
      const fragment = await area('Fragment shader');
      await fragment.focus();
      await page.keyboard.type('x');
      assert.equal(await fragment.evaluate((e) => e.value), shaderOf(cli, 'fragment-shader'), 'typing changes nothing');

      // Blinn-Phong chosen in the Lighting model panel: the code follows.
      await page.click('#lightlab-controls [role=radiogroup][aria-label="Lighting model"] input[aria-label="Blinn-Phong"]');
      await page.waitForFunction(() => /max\(n·h, 0\)\^α/.test(
          document.querySelector('#lightlab-controls textarea[aria-label="Fragment shader"]').value), {timeout: 15000});

      // Copy: the clipboard (the page's copy, as Copy link's) holds the shader shown.
      await h.pressButton(page, 'Copy the fragment shader');
      await page.waitForFunction(() => /max\(n·h, 0\)\^α/.test(window.lightlabLastCopied || ''), {timeout: 10000});
      assert.equal(await page.evaluate(() => window.lightlabLastCopied), await fragment.evaluate((e) => e.value));

      await h.pressButton(page, 'Close Show code');
      await h.waitForWindow(page, 'Show code', {open: false});
      assert.deepEqual(page.lightlabLog.errors, []);
    } finally {
      await page.closeAll();
    }
  });
});
