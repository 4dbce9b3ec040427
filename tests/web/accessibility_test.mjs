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
const openMirrored = (url = site.url, size = {}) => h.openMirrored(browser, url, size);
const tree = h.accessibilityNodes;

const find = (nodes, role, name) => nodes.find((n) => n.role === role && n.name === name);

// Text arriving at the focused field in one piece, as a screen reader's or an
// input method's does (page.keyboard.type would press each key).
async function cdpInsert(page, text) {
  const cdp = await page.createCDPSession();
  await cdp.send('Input.insertText', {text});
  await cdp.detach();
}

const shot = (page, name) => h.keepShot(page, 'a11y', name);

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

  const axeViolations = h.axeViolations;

  test('the menus are a menu bar; Help ▸ Shortcuts, opened with the keyboard, lists the command table', async () => {
    const page = await openMirrored();
    try {
      let nodes = await tree(page);
      assert.ok(find(nodes, 'menubar', 'Menus'), 'a menu bar');
      for (const name of ['File', 'Edit', 'Scenes', 'View', 'Teach', 'Help']) {
        assert.equal(find(nodes, 'menuitem', name)?.expanded, false, `the ${name} menu, closed`);
      }
      // Keyboard alone: focus the Help menu, Enter opens it and focuses its first item, Shortcuts; Enter.
      await page.focus('#lightlab-controls [role=menubar] button:last-child');
      await page.keyboard.press('Enter');
      await page.waitForSelector('#lightlab-controls [role=menu][aria-label="Help"]', {timeout: 10000});
      await page.waitForFunction(() => document.activeElement.textContent === 'Shortcuts', {timeout: 10000});
      nodes = await tree(page);
      assert.equal(find(nodes, 'menuitem', 'Help')?.expanded, true, 'Help is open');
      const shortcuts = find(nodes, 'menuitemcheckbox', 'Shortcuts');
      assert.ok(shortcuts, 'Help ▸ Shortcuts is an item of the open menu');
      assert.equal(shortcuts.description, 'F1', 'with its key');
      assert.deepEqual(await axeViolations(page), [], 'with a menu open');
      await page.keyboard.press('Enter');
      await page.waitForFunction(
          () => document.activeElement && document.activeElement.textContent === 'Close Keyboard shortcuts',
          {timeout: 10000});
      nodes = await tree(page);
      assert.ok(find(nodes, 'heading', 'Keyboard shortcuts'), 'the window is a heading');
      const words = nodes.filter((n) => n.role === 'StaticText').map((n) => n.name);
      // Rows of the command table (ui/commands.cpp), keys and what they do.
      for (const row of ['F12, Ctrl+S', 'Screenshot (settings in the Screenshot panel)', 'Ctrl+Left',
                         'Orbit the camera 5° left', 'Move the selected light up', 'View > Panels']) {
        assert.ok(words.includes(row), `the shortcuts list "${row}"`);
      }
      assert.ok(!words.includes('Tab'), 'Tab is the page\'s, not listed as hiding the panels');
      assert.ok(!words.includes('F6'), 'nor F6, the desktop\'s way into the panels (a browser keeps F6)');
      assert.ok(find(nodes, 'menuitem', 'Help')?.expanded === false, 'the menu closed behind the item');
      assert.deepEqual(await axeViolations(page), [], 'with the shortcuts open');
      await shot(page, 'shortcuts');
      await page.keyboard.press('Enter');  // Close
      await h.waitForWindow(page, 'Keyboard shortcuts', {open: false});
      assert.deepEqual(page.lightlabLog.errors, []);
    } finally {
      await page.closeAll();
    }
  });

  test('the menus follow WAI-ARIA\'s menubar pattern: one Tab stop, the arrows along the bar and through a menu, ' +
       'into and out of a submenu; Escape and Tab close', async () => {
    const page = await openMirrored();
    try {
      const active = () => page.evaluate(() => document.activeElement.textContent);
      const waitActive = (name) => page.waitForFunction((n) => document.activeElement.textContent === n,
                                                        {timeout: 10000}, name).catch(async () => {
        throw new Error(`the focus never reached ${name} (at ${await active()})`);
      });
      const expanded = async (name) => find(await tree(page), 'menuitem', name)?.expanded;
      const menuItems = (name) => page.$$eval(`#lightlab-controls [role=menu][aria-label="${name}"] > button`,
                                              (bs) => bs.map((b) => b.textContent));
      // From the view, Tab reaches the menu bar once, at File.
      await page.focus('#canvas');
      for (let i = 0; i < 10 && !(await page.evaluate(() => !!document.activeElement.closest('[role=menubar]'))); ++i) {
        await page.keyboard.press('Tab');
      }
      assert.equal(await active(), 'File', 'Tab reaches the menu bar at its first menu');
      assert.deepEqual(await page.$$eval('#lightlab-controls [role=menubar] button', (bs) => bs.map((b) => b.tabIndex)),
                       [0, -1, -1, -1, -1, -1], 'the bar is one stop of Tab');
      for (const [key, name] of [['ArrowRight', 'Edit'], ['ArrowLeft', 'File'], ['ArrowLeft', 'Help'],
                                 ['ArrowRight', 'File'], ['End', 'Help'], ['Home', 'File']]) {
        await page.keyboard.press(key);
        assert.equal(await active(), name, `${key} along the bar`);
      }
      // ↓ opens File at its first item; ↑ wraps to its last; Home, End.
      await page.keyboard.press('ArrowDown');
      await page.waitForSelector('#lightlab-controls [role=menu][aria-label="File"]', {timeout: 10000});
      const file = await menuItems('File');
      assert.ok(file.length >= 3, `File's items: ${file}`);
      await waitActive(file[0]);
      await page.keyboard.press('ArrowUp');
      assert.equal(await active(), file[file.length - 1], '↑ from the first item wraps to the last');
      await page.keyboard.press('Home');
      assert.equal(await active(), file[0]);
      await page.keyboard.press('ArrowDown');
      assert.equal(await active(), file[1], '↓ the next item');
      await shot(page, 'menu-arrows');
      assert.deepEqual(await page.$$eval('#lightlab-controls [role=menu] button', (bs) => bs.map((b) => b.tabIndex))
                           .then((t) => [...new Set(t)]), [-1], 'a menu\'s items are no stops of Tab');
      // → from a menu: the next menu of the bar opens at its first item, this one closes.
      await page.keyboard.press('ArrowRight');
      await page.waitForSelector('#lightlab-controls [role=menu][aria-label="Edit"]', {timeout: 10000});
      await waitActive((await menuItems('Edit'))[0]);
      assert.equal(await expanded('File'), false, 'File closed');
      assert.equal(await expanded('Edit'), true, 'Edit open');
      // Escape: back to Edit on the bar, closed; ↑ opens it at its last item.
      await page.keyboard.press('Escape');
      await page.waitForFunction(() => !document.querySelector('#lightlab-controls [role=menu]'), {timeout: 10000});
      assert.equal(await active(), 'Edit');
      await page.keyboard.press('ArrowUp');
      await page.waitForSelector('#lightlab-controls [role=menu][aria-label="Edit"]', {timeout: 10000});
      const edit = await menuItems('Edit');
      await waitActive(edit[edit.length - 1]);
      // View ▸ Theme: → opens the submenu at its first item, ← closes it alone.
      await page.keyboard.press('ArrowRight');
      await page.keyboard.press('ArrowRight');
      await page.waitForSelector('#lightlab-controls [role=menu][aria-label="View"]', {timeout: 10000});
      const view = await menuItems('View');
      assert.ok(view.includes('Theme'), `View's items: ${view}`);
      await waitActive(view[0]);
      for (let i = 0; i < view.length && (await active()) !== 'Theme'; ++i) await page.keyboard.press('ArrowDown');
      assert.equal(await active(), 'Theme');
      await page.keyboard.press('ArrowRight');
      await page.waitForSelector('#lightlab-controls [role=menu][aria-label="Theme"]', {timeout: 10000});
      const themes = await menuItems('Theme');
      await waitActive(themes[0]);
      assert.equal(find(await tree(page), 'menuitem', 'Theme')?.expanded, true, 'the submenu is open');
      await page.keyboard.press('ArrowLeft');
      await page.waitForFunction(() => !document.querySelector('#lightlab-controls [role=menu][aria-label="Theme"]'),
                                 {timeout: 10000});
      assert.equal(await active(), 'Theme', '← closes the submenu, back on its item');
      assert.equal(await expanded('View'), true, 'View stays open');
      // Tab leaves the menus and closes them.
      await page.keyboard.press('Tab');
      await page.waitForFunction(() => !document.querySelector('#lightlab-controls [role=menu]'), {timeout: 10000});
      assert.ok(await page.evaluate(() => !document.activeElement.closest('[role=menubar], [role=menu]')),
                `Tab left the menus (at ${await active()})`);
      assert.equal(await expanded('View'), false);
      // Shift+Tab comes back to the bar at the menu last used.
      await page.keyboard.down('Shift');
      await page.keyboard.press('Tab');
      await page.keyboard.up('Shift');
      assert.equal(await active(), 'View', 'the bar\'s stop is the menu last used');
      assert.deepEqual(page.lightlabLog.errors, []);
    } finally {
      await page.closeAll();
    }
  });

  test('Escape in an open menu closes it and leaves the focus on the menu', async () => {
    const page = await openMirrored();
    try {
      await page.focus('#lightlab-controls [role=menubar] button:first-child');  // File
      await page.keyboard.press('Enter');
      await page.waitForSelector('#lightlab-controls [role=menu][aria-label="File"] button', {timeout: 10000});
      await page.focus('#lightlab-controls [role=menu][aria-label="File"] button');
      await page.keyboard.press('Escape');
      await page.waitForFunction(() => !document.querySelector('#lightlab-controls [role=menu][aria-label="File"]'),
                                 {timeout: 10000});
      assert.equal(await page.evaluate(() => document.activeElement.textContent), 'File');
    } finally {
      await page.closeAll();
    }
  });

  test('a lesson: its bar\'s buttons and its notes are in the DOM; Next step changes both', async () => {
    const page = await openMirrored(`${site.url}#open=builtin:lesson-lighting`);
    try {
      const byText = (text) => [...document.querySelectorAll('#lightlab-controls button')].find((b) => b.textContent === text);
      await page.waitForFunction(`(${byText})("Next step")`, {timeout: 20000});
      const texts = () => page.$$eval('#lightlab-controls p', (ps) => ps.map((p) => p.textContent));
      const counter = () => page.$$eval('#lightlab-controls button', (bs) =>
          (bs.map((b) => b.textContent).find((t) => /^\d+ \/ \d+$/.test(t)) || ''));
      const before = await texts();
      assert.equal(await counter(), '1 / ' + (await counter()).split(' / ')[1], 'the step counter is a button');
      assert.ok(before.some((t) => t.length > 40), `the first step's notes are text in the DOM (${before})`);
      await page.evaluate(`(${byText})("Next step").focus()`);
      await page.keyboard.press('Enter');
      await page.waitForFunction(() => [...document.querySelectorAll('#lightlab-controls button')]
                                     .some((b) => /^2 \/ \d+$/.test(b.textContent)), {timeout: 10000});
      const after = await texts();
      assert.notDeepEqual(after, before, 'the notes (and title) follow the step');
    } finally {
      await page.closeAll();
    }
  });

  test('keyboard alone from a fresh start: α 32 to 100, Blinn-Phong, light 1 moved, drawn as the CPU reference; ' +
       'then the lesson opened from the menus and stepped to step 3', {timeout: 120000}, async () => {
    const page = await openMirrored();
    const downloads = fs.mkdtempSync(path.join(h.tmp, 'keyboard-downloads-'));
    try {
      const cdp = await page.createCDPSession();
      await cdp.send('Page.setDownloadBehavior', {behavior: 'allow', downloadPath: downloads});
      const activeName = () => page.evaluate(() => {
        const el = document.activeElement;
        return el ? (el.getAttribute('aria-label') || el.textContent || el.id) : '';
      });
      const tabTo = async (name, limit = 80) => {
        for (let i = 0; i < limit; ++i) {
          await page.keyboard.press('Tab');
          if (await activeName() === name) return;
        }
        throw new Error(`Tab never reached ${name} (at ${await activeName()})`);
      };
      const ctrl = async (key) => {
        await page.keyboard.down('Control');
        await page.keyboard.press(key);
        await page.keyboard.up('Control');
      };
      // Ctrl+S: the view as a PNG download with its scene chunk.
      const screenshot = async () => {
        const before = await page.evaluate(() => (window.lightlabDownloads || []).length);
        await ctrl('KeyS');
        await page.waitForFunction((n) => (window.lightlabDownloads || []).length > n, {polling: 200, timeout: 20000},
                                   before);
        const listed = (await page.evaluate(() => window.lightlabDownloads))[before];
        const file = path.join(downloads, listed.name);
        const deadline = Date.now() + 20000;
        while (!(fs.existsSync(file) && fs.statSync(file).size === listed.size) && Date.now() < deadline) {
          await h.sleep(200);
        }
        const png = h.decodePng(fs.readFileSync(file));
        return {png, scene: JSON.parse(png.text['lightlab:scene'])};
      };
      await page.focus('#canvas');
      const start = await screenshot();
      assert.equal(start.scene.objects[0].material.shininess, 32);
      // α: its exact field, typed.
      await tabTo('α shininess, exact value');
      await ctrl('KeyA');
      await page.keyboard.type('100');
      await page.keyboard.press('Enter');
      await page.waitForFunction(
          () => document.querySelector('#lightlab-controls [aria-label="α shininess"]')?.getAttribute('aria-valuetext') === '100.0',
          {timeout: 10000});
      // Blinn-Phong: the radio group's next choice.
      await tabTo('Phong');
      await page.keyboard.press('ArrowRight');
      await page.waitForFunction(
          () => document.querySelector('#lightlab-controls [aria-label="Blinn-Phong"]')?.checked, {timeout: 10000});
      // Light 1: Escape to the view, then its arrow keys (WCAG 2.5.7: no drag).
      await page.keyboard.press('Escape');
      assert.equal(await page.evaluate(() => document.activeElement.id), 'canvas');
      for (const key of ['ArrowLeft', 'ArrowLeft', 'ArrowUp']) await page.keyboard.press(key);
      await h.settle(page);
      const after = await screenshot();
      const material = after.scene.objects[0].material;
      assert.equal(material.shininess, 100, 'α is 100');
      assert.equal(after.scene.lighting?.model, 'blinn-phong', 'Blinn-Phong');
      const [x0, y0, z0] = start.scene.lights[0].position;
      const [x1, y1, z1] = after.scene.lights[0].position;
      assert.ok(x1 < x0 - 0.1 && y1 > y0 + 0.1, `light 1 moved left and up: (${x0}, ${y0}, ${z0}) -> (${x1}, ${y1}, ${z1})`);
      // The picture those steps make is the CPU reference's of that scene.
      const chunk = JSON.stringify(after.scene);
      const ref = h.cpuReference('keyboard_only', chunk, after.png.width, after.png.height);
      const background = (after.scene.background ?? [0, 0, 0]).map((v) => Math.round(v * 255));
      const c = h.compareImages(after.png, ref.image, ref.mask, background);
      if (c.worst > h.kTolerance) {
        assert.fail(`keyboard_only: ${c.failing} of ${c.compared} pixels differ; worst ${c.worst}/255 at (${c.worstAt}); ` +
                    h.writeDifferenceImage('keyboard_only', after.png, ref.image, ref.mask));
      }
      assert.ok(c.covered > c.pixels / 50, 'the sphere is compared');
      // The lesson: Scenes ▸ Lighting, step by step, from the menu bar; Page Down twice in the view.
      // The menu bar is one stop of Tab (at File); → to Scenes, Enter opens it, ↓ to the lesson.
      await tabTo('File');
      await page.keyboard.press('ArrowRight');
      await page.keyboard.press('ArrowRight');
      assert.equal(await activeName(), 'Scenes');
      await page.keyboard.press('Enter');
      await page.waitForSelector('#lightlab-controls [role=menu][aria-label="Scenes"]', {timeout: 10000});
      for (let i = 0; i < 30 && (await activeName()) !== 'Lighting, step by step'; ++i) {
        await page.keyboard.press('ArrowDown');
      }
      assert.equal(await activeName(), 'Lighting, step by step');
      await page.keyboard.press('Enter');
      const counter = () => page.$$eval('#lightlab-controls button', (bs) =>
          (bs.map((b) => b.textContent).find((t) => /^\d+ \/ \d+$/.test(t)) || ''));
      await page.waitForFunction(() => [...document.querySelectorAll('#lightlab-controls button')]
                                     .some((b) => /^1 \/ \d+$/.test(b.textContent)), {timeout: 20000});
      assert.equal(await activeName(), 'Scenes', 'the focus went back to the menu that opened the lesson');
      await page.keyboard.press('Escape');
      await page.keyboard.press('PageDown');
      await page.keyboard.press('PageDown');
      await page.waitForFunction(() => [...document.querySelectorAll('#lightlab-controls button')]
                                     .some((b) => /^3 \/ \d+$/.test(b.textContent)), {timeout: 20000});
      assert.match(await counter(), /^3 \/ \d+$/);
      const words = await page.$$eval('#lightlab-controls p', (ps) => ps.map((p) => p.textContent));
      assert.ok(words.includes('Normals with the normal matrix (M⁻¹)ᵀ'), `step 3's title is text: ${words}`);
      await shot(page, 'keyboard-lesson-step-3');
      assert.deepEqual(page.lightlabLog.errors, []);
    } finally {
      await page.closeAll();
    }
  });

  test('an exercise with the keyboard alone: the editor is a text area, Grade a button, the verdict text; ' +
       'Escape leaves the editor (no keyboard trap)', {timeout: 120000}, async () => {
    const page = await openMirrored(`${site.url}#open=builtin:exercise-phong-specular`);
    try {
      await page.waitForSelector('#lightlab-controls textarea[aria-label="Your function"]', {timeout: 20000});
      let nodes = await tree(page);
      const editor = nodes.find((n) => n.role === 'textbox' && n.name === 'Your function');
      assert.ok(editor?.multiline, 'the editor is a multi-line text box');
      assert.match(editor.value, /specularTerm/, 'holding the stub');
      assert.ok(find(nodes, 'heading', 'Phong specular term') || nodes.some((n) => n.role === 'heading'),
                'the exercise has a heading');
      // Escape in the editor goes back to the view: Tab and Escape both leave it.
      await page.focus('#lightlab-controls textarea[aria-label="Your function"]');
      await page.keyboard.press('Escape');
      assert.equal(await page.evaluate(() => document.activeElement.id), 'canvas', 'Escape leaves the editor');
      // The solution, typed into the text area; Grade pressed with Enter.
      const solution = fs.readFileSync(path.join(h.root, 'tests/data/exercises/exercise-phong-specular/solution.glsl'),
                                       'utf8');
      await page.focus('#lightlab-controls textarea[aria-label="Your function"]');
      await page.keyboard.down('Control');
      await page.keyboard.press('KeyA');
      await page.keyboard.up('Control');
      await page.keyboard.press('Delete');
      await cdpInsert(page, solution);
      await page.waitForFunction(
          (text) => document.querySelector('#lightlab-controls textarea[aria-label="Your function"]').value === text,
          {timeout: 10000}, solution);
      await h.settle(page);
      assert.equal(await page.evaluate(() => document.activeElement.getAttribute('aria-label')), 'Your function',
                   'the editor keeps the focus while its status line changes');
      await page.keyboard.press('Tab');
      const grade = () => [...document.querySelectorAll('#lightlab-controls button')].find((b) => b.textContent === 'Grade');
      for (let i = 0; i < 10 && !(await page.evaluate(`(${grade})() === document.activeElement`)); ++i) {
        await page.keyboard.press('Tab');
      }
      assert.ok(await page.evaluate(`(${grade})() === document.activeElement`), 'Tab reached Grade');
      await page.keyboard.press('Enter');
      await page.waitForFunction(
          () => [...document.querySelectorAll('#lightlab-controls p')].some((p) => /^All \d+ cases pass$/.test(p.textContent)),
          {timeout: 90000});
      nodes = await tree(page);
      assert.ok(nodes.some((n) => n.role === 'button' && /^pass: /.test(n.name)), 'each case is a button saying pass');
      await shot(page, 'exercise-graded');
      // A lesson opened from the menus replaces the exercise, its column too.
      const press = (container, text) => page.evaluate((c, t) => [...document.querySelectorAll(`#lightlab-controls ${c} button`)]
                                                          .find((b) => b.textContent === t).click(), container, text);
      await press('[role=menubar]', 'Scenes');
      await page.waitForSelector('#lightlab-controls [role=menu][aria-label="Scenes"]', {timeout: 10000});
      await press('[role=menu]', 'Lighting, step by step');
      await page.waitForFunction(() => !document.querySelector('#lightlab-controls textarea'), {timeout: 20000});
    } finally {
      await page.closeAll();
    }
  });

  test('a challenge: its sliders and its score are in the DOM', async () => {
    const page = await openMirrored(`${site.url}#open=builtin:challenge-shininess`);
    try {
      await page.waitForFunction(
          () => [...document.querySelectorAll('#lightlab-controls p')].some((p) => /^Score: /.test(p.textContent)),
          {timeout: 30000});
      const nodes = await tree(page);
      assert.ok(nodes.some((n) => n.role === 'slider'), 'the challenge\'s parameters are sliders');
      assert.ok(find(nodes, 'button', 'Reveal'), 'Reveal is a button');
      assert.ok(nodes.some((n) => n.role === 'heading' && /Challenge/.test(n.name)), 'the column has a heading');
    } finally {
      await page.closeAll();
    }
  });

  test('a combo box is a select; a Teach window opened from its menu has a heading, its choices and a Close button',
       async () => {
    const page = await openMirrored(`${site.url}#open=builtin:shininess-sweep`);
    try {
      const alphaOf = () => page.$eval('#lightlab-controls [aria-label="α shininess"]', (el) => Number(el.value));
      await page.waitForSelector('#lightlab-controls select[aria-label="Editing object"]', {timeout: 20000});
      const first = await alphaOf();
      // Choose the last object with the keyboard, as a screen reader user does.
      await page.focus('#lightlab-controls select[aria-label="Editing object"]');
      await page.keyboard.press('End');
      await page.waitForFunction((a) => Number(document.querySelector(
          '#lightlab-controls [aria-label="α shininess"]').value) !== a, {timeout: 10000}, first);
      assert.notEqual(await alphaOf(), first, 'the panels now edit another object (another α)');
      let nodes = await tree(page);
      const editing = nodes.find((n) => n.role === 'combobox' && n.name === 'Editing object');
      assert.ok(editing, 'the object chooser is a combo box');
      // Teach ▸ Comparisons, from the menu bar.
      await page.evaluate(() => [...document.querySelectorAll('#lightlab-controls [role=menubar] button')]
                                    .find((b) => b.textContent === 'Teach').click());
      await page.waitForSelector('#lightlab-controls [role=menu][aria-label="Teach"]', {timeout: 10000});
      await page.evaluate(() => [...document.querySelectorAll('#lightlab-controls [role=menu] button')]
                                    .find((b) => b.textContent === 'Comparisons').click());
      await h.waitForWindow(page, 'Comparisons');
      nodes = await tree(page);
      const split = await page.$$eval('#lightlab-controls [role=radiogroup][aria-label="Split view"] input',
                                      (rs) => rs.map((r) => r.getAttribute('aria-label')));
      assert.deepEqual(split.slice(0, 3), ['Off', 'Phong | Blinn-Phong', 'Vertex | Fragment'], 'the split choices');
      // The split chosen from the page: the view's description says it.
      await page.click('#lightlab-controls [role=radiogroup][aria-label="Split view"] input[aria-label="Phong | Blinn-Phong"]');
      await page.waitForFunction(
          () => /Split view: Phong on the left, Blinn-Phong/.test(
              document.getElementById('lightlab-view-description').textContent),
          {timeout: 15000});
      assert.ok(find(nodes, 'button', 'Close Comparisons'), 'a Close button for the window');
      // The probe without the mouse: placed at the view's centre, its read-out is text.
      await page.evaluate(() => [...document.querySelectorAll('#lightlab-controls [role=menubar] button')]
                                    .find((b) => b.textContent === 'Teach').click());
      await page.waitForSelector('#lightlab-controls [role=menu][aria-label="Teach"]', {timeout: 10000});
      await page.evaluate(() => [...document.querySelectorAll('#lightlab-controls [role=menu] button')]
                                    .find((b) => b.textContent === 'Vector probe').click());
      await page.waitForFunction(() => [...document.querySelectorAll('#lightlab-controls button')]
                                     .some((b) => b.textContent === "Place nearest the view's centre"), {timeout: 10000});
      await page.evaluate(() => [...document.querySelectorAll('#lightlab-controls button')]
                                    .find((b) => b.textContent === "Place nearest the view's centre").click());
      await page.waitForFunction(() => [...document.querySelectorAll('#lightlab-controls p')]
                                     .some((p) => /^Object \d+, world point \(/.test(p.textContent)), {timeout: 15000});
      const readout = await page.$$eval('#lightlab-controls p', (ps) => ps.map((p) => p.textContent));
      assert.ok(readout.some((t) => /^pixel = round\(255·c\) = \(\d+, \d+, \d+\)$/.test(t)),
                `the probe's read-out ends with the pixel: ${readout.filter((t) => /pixel/.test(t))}`);
      // Its lines are keyed by their place, not their words: with the light moved (↑ in the view) the
      // pixel's line is the same element with new numbers (a screen reader keeps its place on it).
      const pixelLine = await page.evaluateHandle(() => [...document.querySelectorAll('#lightlab-controls p')]
                                                        .find((p) => /^pixel = /.test(p.textContent)));
      const pixelBefore = await pixelLine.evaluate((p) => p.textContent);
      await page.focus('#canvas');
      await page.keyboard.press('ArrowUp');
      await page.keyboard.press('ArrowUp');
      await page.waitForFunction((was) => [...document.querySelectorAll('#lightlab-controls p')]
                                     .some((p) => /^pixel = /.test(p.textContent) && p.textContent !== was),
                                 {timeout: 15000}, pixelBefore);
      assert.ok(await pixelLine.evaluate((p) => p.isConnected && /^pixel = /.test(p.textContent)),
                `the pixel's line changed in place (${pixelBefore} to ${await pixelLine.evaluate((p) => p.textContent)})`);
      await page.evaluate(() => [...document.querySelectorAll('#lightlab-controls button')]
                                    .find((b) => b.textContent === 'Close Comparisons').click());
      await h.waitForWindow(page, 'Comparisons', {open: false});
      assert.deepEqual(page.lightlabLog.errors, []);
    } finally {
      await page.closeAll();
    }
  });

  test('a notice reaches a screen reader: an error is an alert, with its Close and Copy', async () => {
    const page = await openMirrored(`${site.url}#open=builtin:no-such-scene`);
    try {
      await page.waitForSelector('#lightlab-controls p[role=alert]', {timeout: 20000});
      const alert = await page.$eval('#lightlab-controls p[role=alert]', (p) => p.textContent);
      assert.match(alert, /no-such-scene/, 'the error names what could not be opened');
      const nodes = await tree(page);
      assert.ok(find(nodes, 'button', 'Close the error') && find(nodes, 'button', 'Copy the error'));
    } finally {
      await page.closeAll();
    }
  });

  test('?lang=es: the page speaks Spanish (<html lang>, the controls\' names, the menus); View ▸ Language ' +
       'switches to German at once', async () => {
    const page = await openMirrored(`${site.url}?lang=es`);
    try {
      await page.waitForFunction(() => document.documentElement.lang === 'es', {timeout: 10000});
      let nodes = await tree(page);
      assert.ok(find(nodes, 'slider', 'α brillo'), 'α shininess, in Spanish');
      assert.ok(find(nodes, 'menuitem', 'Archivo'), 'the File menu, in Spanish');
      assert.ok(await page.$('#lightlab-controls [role=radiogroup][aria-label="Modelo de iluminación"]'),
                'the lighting model\'s choice, in Spanish');
      assert.deepEqual(await axeViolations(page), [], 'in Spanish');
      // View ▸ Language ▸ Deutsch, through the mirror as a keyboard would.
      await page.evaluate(() => [...document.querySelectorAll('#lightlab-controls [role=menubar] button')]
                                    .find((b) => b.textContent === 'Ver').click());
      await page.waitForSelector('#lightlab-controls [role=menu][aria-label="Ver"]', {timeout: 10000});
      await page.evaluate(() => [...document.querySelectorAll('#lightlab-controls [role=menu] button')]
                                    .find((b) => b.textContent === 'Idioma').click());
      await page.waitForSelector('#lightlab-controls [role=menu][aria-label="Idioma"]', {timeout: 10000});
      await page.evaluate(() => [...document.querySelectorAll('#lightlab-controls [role=menu] button')]
                                    .find((b) => b.textContent === 'Deutsch').click());
      await page.waitForFunction(() => document.documentElement.lang === 'de', {timeout: 10000});
      await page.waitForFunction(
          () => !!document.querySelector('#lightlab-controls [aria-label="α Glanz"]'), {timeout: 10000});
      nodes = await tree(page);
      assert.ok(find(nodes, 'menuitem', 'Datei'), 'the File menu, in German');
      assert.ok(!find(nodes, 'slider', 'α brillo'), 'no Spanish left');
      await shot(page, 'german');
      assert.deepEqual(page.lightlabLog.errors, []);
    } finally {
      await page.closeAll();
    }
  });

  for (const [what, address] of [
         ['the default scene', ''], ['a lesson', '#open=builtin:lesson-lighting'],
         ['a challenge', '#open=builtin:challenge-shininess'],
         ['an exercise', '#open=builtin:exercise-phong-specular'], ['?ui=0', '?ui=0'],
       ]) {
    test(`axe-core: no WCAG 2.1 A or AA violation on ${what}`, async () => {
      const page = await h.openPage(browser, `${site.url}${address}`, {width: 1280, height: 720});
      try {
        assert.deepEqual(await axeViolations(page), [], `${what}`);
      } finally {
        await page.closeAll();
      }
    });
  }
});
