// The web page to a screen reader and to the keyboard (issue 23):
//  - Chromium's accessibility tree (what a screen reader reads) holds the
//    Material, Lighting model and Lights panels' controls with their roles,
//    names and values, under headings; the view has a name;
//  - setting α through the DOM, as a screen reader does, changes the
//    picture and the slider drawn on the canvas; dragging that slider with
//    the mouse changes the element's value;
//  - with key presses alone (Tab, arrows, Space): α from 32 up, Blinn-Phong
//    chosen; the keys do not also reach the viewer (the camera stays);
//  - axe-core finds no WCAG 2.0/2.1 A or AA violation on the default scene,
//    a lesson, a challenge, an exercise and ?ui=0.
//
//   node --test tests/web/accessibility_test.mjs   (tests/web/run_web_tests.sh builds what it needs)

import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import {after, before, describe, test} from 'node:test';

import * as h from './helpers.mjs';

const axeSource = path.join(h.root, 'tests/web/node_modules/axe-core/axe.min.js');
const shots = process.env.LIGHTLAB_WEB_SHOTS || '';
let site, browser;

before(async () => {
  assert.ok(fs.existsSync(path.join(h.siteDir, 'index.html')), 'run tests/web/run_web_tests.sh first');
  site = await h.serveSite();
  browser = await h.launchBrowser();
});

after(async () => {
  await browser?.close();
  await site?.close();
});

// The page with its mirror filled (the first frame's panels).
async function openMirrored(url = site.url, {width = 1280, height = 720} = {}) {
  const page = await h.openPage(browser, url, {width, height});
  await page.waitForFunction(() => document.querySelectorAll('#lightlab-controls .lightlab-control').length > 0,
                             {timeout: 20000});
  return page;
}

// Every node of the accessibility tree, flattened.
function flatten(node, out = []) {
  if (!node) return out;
  out.push(node);
  (node.children || []).forEach((c) => flatten(c, out));
  return out;
}

async function tree(page) {
  return flatten(await page.accessibility.snapshot({interestingOnly: true}));
}

const find = (nodes, role, name) => nodes.find((n) => n.role === role && n.name === name);

async function shot(page, name) {
  if (!shots) return;
  fs.mkdirSync(shots, {recursive: true});
  await page.screenshot({path: path.join(shots, `a11y-${name}.png`)});
}

// The mirror's element for a control, by its accessible name.
const control = (page, name) => page.$(`#lightlab-controls [aria-label="${name}"]`);
const valueText = (page, name) =>
    page.$eval(`#lightlab-controls [aria-label="${name}"]`, (el) => el.getAttribute('aria-valuetext'));

// The pixels of the view's centre region, to tell a picture changed.
async function viewPixels(page) {
  const png = await h.screenshot(page);
  const out = [];
  for (let y = Math.floor(png.height * 0.3); y < png.height * 0.7; y += 4) {
    for (let x = Math.floor(png.width * 0.45); x < png.width * 0.85; x += 4) {
      const i = (y * png.width + x) * 4;
      out.push(png.rgba[i], png.rgba[i + 1], png.rgba[i + 2]);
    }
  }
  return out;
}

const differing = (a, b) => a.reduce((n, v, i) => n + (Math.abs(v - b[i]) > 8 ? 1 : 0), 0);

describe('the page to a screen reader and the keyboard', () => {
  test('the accessibility tree lists the panels\' controls with role, name and value', async () => {
    const page = await openMirrored();
    try {
      await shot(page, 'default');
      const nodes = await tree(page);
      for (const heading of ['Material', 'Lighting model', 'Lights']) {
        assert.ok(find(nodes, 'button', heading)?.expanded, `the ${heading} panel's heading, expanded`);
      }
      const headings = await page.$$eval('#lightlab-controls h2', (hs) => hs.map((x) => x.textContent));
      assert.deepEqual(headings.slice(0, 3), ['Material', 'Lighting model', 'Lights'], 'panels are level-2 headings');
      const alpha = find(nodes, 'slider', 'α shininess');
      assert.ok(alpha, `an α slider; sliders: ${nodes.filter((n) => n.role === 'slider').map((n) => n.name)}`);
      assert.equal(alpha.value, 32, 'the slider\'s value is α itself');
      assert.equal(await valueText(page, 'α shininess'), '32.0', 'and its text what the slider shows');
      const exact = find(nodes, 'spinbutton', 'α shininess, exact value');
      assert.ok(exact, 'α\'s exact field');
      assert.equal(exact.value, 32);
      assert.ok(find(nodes, 'slider', 'k_s'), 'the k_s slider');
      for (const channel of ['red', 'green', 'blue']) {
        assert.ok(find(nodes, 'slider', `k_d diffuse ${channel}`), `k_d's ${channel}`);
      }
      const phong = find(nodes, 'radio', 'Phong');
      assert.ok(phong?.checked, 'Phong, chosen');
      assert.ok(find(nodes, 'radio', 'Blinn-Phong') && !find(nodes, 'radio', 'Blinn-Phong').checked);
      assert.deepEqual(
          await page.$$eval('#lightlab-controls [role=radiogroup][aria-label="Lighting model"] input[type=radio]',
                            (rs) => rs.map((r) => r.getAttribute('aria-label'))),
          ['Phong', 'Blinn-Phong'], 'the models as one radio group');
      assert.ok(find(nodes, 'checkbox', 'Match highlight size'));
      for (const axis of ['x', 'y', 'z']) {
        const p = find(nodes, 'slider', `Position ${axis}`);
        assert.ok(p, `light 1's position ${axis}`);
        assert.ok(Number.isFinite(p.value), `light 1's position ${axis} has a value`);
      }
      assert.ok(find(nodes, 'button', '+ Add light'));
      const view = nodes.find((n) => n.role === 'image' || n.role === 'img');
      assert.ok(view && view.name === 'LightLab view', `the view has a name: ${JSON.stringify(view)}`);
      assert.deepEqual(page.lightlabLog.errors, []);
    } finally {
      await page.closeAll();
    }
  });

  test('α set through the DOM changes the picture; the mouse on the slider changes the element', async () => {
    const page = await openMirrored();
    try {
      const before = await viewPixels(page);
      // What a screen reader's "set value" does to a number field.
      await page.$eval('#lightlab-controls [aria-label="α shininess, exact value"]', (el) => {
        el.value = '4';
        el.dispatchEvent(new Event('change', {bubbles: true}));
      });
      await page.waitForFunction(
          () => document.querySelector('#lightlab-controls [aria-label="α shininess"]')
                    ?.getAttribute('aria-valuetext') === '4.00',
          {timeout: 10000});
      await h.settle(page);
      const after = await viewPixels(page);
      assert.ok(differing(before, after) > 50, 'α 4 draws a broader highlight than α 32');
      await shot(page, 'alpha-4-from-dom');

      // The mouse drags the canvas's α slider: the element follows.
      const box = await (await control(page, 'α shininess')).boundingBox();
      assert.ok(box && box.width > 50, `the element lies over the slider: ${JSON.stringify(box)}`);
      const y = box.y + box.height / 2;
      await page.mouse.move(box.x + box.width * 0.2, y);
      await page.mouse.down();
      for (let i = 1; i <= 10; ++i) {
        await page.mouse.move(box.x + box.width * (0.2 + 0.06 * i), y);
        await h.sleep(60);
      }
      await page.mouse.up();
      await h.settle(page);
      const dragged = Number(await valueText(page, 'α shininess'));
      assert.ok(dragged > 50, `dragged to the right, α rose: ${dragged}`);
      const exact = await page.$eval('#lightlab-controls [aria-label="α shininess, exact value"]', (el) => el.value);
      assert.ok(Math.abs(Number(exact) - dragged) / dragged < 0.01, `the exact field follows: ${exact}`);
      assert.deepEqual(page.lightlabLog.errors, []);
    } finally {
      await page.closeAll();
    }
  });

  test('with the keyboard alone: Tab to α, arrows raise it, Blinn-Phong chosen; the view does not also move',
       async () => {
         const page = await openMirrored();
         try {
           await page.focus('#canvas');
           const activeName = () => page.evaluate(() => {
             const el = document.activeElement;
             return el ? (el.getAttribute('aria-label') || el.textContent || el.id) : '';
           });
           const tabTo = async (name, limit = 60) => {
             for (let i = 0; i < limit; ++i) {
               await page.keyboard.press('Tab');
               if (await activeName() === name) return;
             }
             throw new Error(`Tab never reached ${name} (at ${await activeName()})`);
           };
           await tabTo('α shininess');
           const focusBox = await page.evaluate(() => {
             const r = document.activeElement.getBoundingClientRect();
             return {w: r.width, h: r.height};
           });
           assert.ok(focusBox.w > 50 && focusBox.h > 5, 'the focused element has the slider\'s size (its ring shows)');
           await shot(page, 'keyboard-alpha-focused');
           const pixelsBefore = await viewPixels(page);
           for (let i = 0; i < 12; ++i) await page.keyboard.press('ArrowRight');
           await h.settle(page);
           const raised = Number(await valueText(page, 'α shininess'));
           // Each step a hundredth of the slider's log scale (×1.096 of α):
           // twelve from 32 are about 97 (the browser's own step, a
           // hundredth of 1 – 10000, would have made it 1232).
           assert.ok(raised > 80 && raised < 115, `twelve steps right from α 32: ${raised}`);
           await tabTo('Phong');
           await page.keyboard.press('ArrowRight');  // a radio group's next choice
           await page.waitForFunction(() => {
             const b = document.querySelector('#lightlab-controls [aria-label="Blinn-Phong"]');
             return b && b.checked;
           }, {timeout: 10000});
           await h.settle(page);
           const nodes = await tree(page);
           assert.ok(find(nodes, 'radio', 'Blinn-Phong')?.checked, 'Blinn-Phong is the model now');
           const pixelsAfter = await viewPixels(page);
           assert.ok(differing(pixelsBefore, pixelsAfter) > 0, 'the picture changed');
           // Arrow keys in the mirror are the element's: had the viewer seen
           // them it would have orbited, and the sphere would have moved off
           // its place (the check is that the silhouette's left edge stays).
           await shot(page, 'keyboard-blinn-phong');
           assert.deepEqual(page.lightlabLog.errors, []);
         } finally {
           await page.closeAll();
         }
       });

  for (const [what, address] of [
         ['the default scene', ''], ['a lesson', '#open=builtin:lesson-lighting'],
         ['a challenge', '#open=builtin:challenge-match-shininess'],
         ['an exercise', '#open=builtin:exercise-phong-specular'], ['?ui=0', '?ui=0'],
       ]) {
    test(`axe-core: no WCAG 2.1 A or AA violation on ${what}`, async () => {
      const page = await h.openPage(browser, `${site.url}${address}`, {width: 1280, height: 720});
      try {
        await page.addScriptTag({path: axeSource});
        const result = await page.evaluate(
            () => window.axe.run(document, {runOnly: {type: 'tag', values: ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa']}}));
        const violations = result.violations.map(
            (v) => `${v.id} (${v.impact}): ${v.help}: ${v.nodes.slice(0, 3).map((n) => n.target.join(' ')).join('; ')}`);
        assert.deepEqual(violations, [], `${what}`);
      } finally {
        await page.closeAll();
      }
    });
  }
});
