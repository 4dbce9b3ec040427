// The web page in the students' languages (issue 24), beyond the canvas:
//  - the page's own words (the view's and the regions' names, the menu
//    bar's, the error it shows when it cannot start) come from the same
//    catalogs as the canvas's: Spanish with ?lang=es, German at once when
//    View ▸ Language ▸ Deutsch is chosen, and the focus still goes to a
//    window's Close button when its name is "Tastenkürzel schließen";
//  - with ?lang=zh_CN, and after View ▸ Language ▸ 简体中文, the canvas's
//    font has a glyph of its own for every character of the Chinese catalog
//    (the subset of Noto Sans CJK SC the build embeds: app/web/web.cmake),
//    read back from the program (web_main.cpp's lightlab_missing_glyphs);
//  - axe-core finds no WCAG 2.1 A or AA violation in Chinese and in the
//    pseudo-locale (<html lang> en-XA);
//  - the whole site stays within 4 MB gzipped, that font included.
// LIGHTLAB_WEB_SHOTS=folder keeps the 1280×720 screenshots in Spanish and
// Chinese there, to look at.
//
//   node --test tests/web/page_language_test.mjs   (tests/web/run_web_tests.sh builds what it needs)

import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import zlib from 'node:zlib';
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

const openMirrored = (url) => h.openMirrored(browser, url);
const shot = (page, name) => h.keepShot(page, 'language', name);

// The page's own words, as the DOM holds them.
const pageWords = (page) => page.evaluate(() => ({
  view: document.getElementById('canvas').getAttribute('aria-label'),
  controls: document.getElementById('lightlab-controls').getAttribute('aria-label'),
  menus: document.querySelector('#lightlab-controls [role=menubar]')?.getAttribute('aria-label'),
  description: document.querySelector('meta[name=description]').getAttribute('content'),
}));

// The menu bar's menus and items pressed through the page's mirror, as a
// keyboard or a screen reader would; axe-core's WCAG 2.0/2.1 A and AA
// violations (the page's names and <html lang> in another language are
// still valid).
const choose = h.chooseFromMenu;
const axeViolations = h.axeViolations;

// What the program's font lacks of the current catalog's characters.
const missingGlyphs = (page) => page.evaluate(() => {
  const at = Module._lightlab_missing_glyphs();
  const text = Module.UTF8ToString(at);
  Module._free(at);
  return text;
});

describe('the page in the students\' languages', () => {
  test('?lang=es: the page\'s own words are Spanish, from the catalog; View ▸ Language ▸ Deutsch makes them ' +
       'German at once', async () => {
    const page = await openMirrored(`${site.url}?lang=es`);
    try {
      await page.waitForFunction(() => document.documentElement.lang === 'es', {timeout: 10000});
      assert.deepEqual(await pageWords(page), {
        view: 'Vista de LightLab',
        controls: 'Controles',
        menus: 'Menús',
        description: 'LightLab: iluminación de Phong y Blinn-Phong, en vivo, para enseñar gráficos por computadora',
      });
      const names = (await h.accessibilityNodes(page)).map((n) => `${n.role}:${n.name}`);
      assert.ok(names.includes('image:Vista de LightLab'), `the view, named in Spanish: ${names.slice(0, 8)}`);
      assert.ok(names.includes('menubar:Menús'), 'the menu bar, named in Spanish');
      // The error the page shows where "Loading" was when the program cannot start.
      const failure = await page.evaluate(() => {
        const s = document.createElement('div');
        s.id = 'status';
        document.body.appendChild(s);
        Module.lightlabFailed();
        const said = {text: s.textContent, role: s.getAttribute('role'), error: s.classList.contains('error')};
        s.remove();
        return said;
      });
      assert.deepEqual(failure, {
        text: 'LightLab no pudo iniciarse en este navegador: necesita WebGL2 (¿está desactivada la aceleración ' +
              'por hardware o WebGL?). La consola del navegador da más detalles.',
        role: 'alert',
        error: true,
      });
      assert.equal(await missingGlyphs(page), '', 'Spanish\'s characters are all DejaVu\'s');
      await shot(page, 'es');

      await choose(page, 'Ver', 'Idioma', 'Deutsch');
      await page.waitForFunction(() => document.documentElement.lang === 'de', {timeout: 10000});
      assert.deepEqual(await pageWords(page), {
        view: 'LightLab-Ansicht',
        controls: 'Bedienelemente',
        menus: 'Menüs',
        description: 'LightLab: Phong- und Blinn-Phong-Beleuchtung, live, für den Unterricht in Computergrafik',
      });
      // The menus are named after their German names now, and open by them.
      await choose(page, 'Hilfe');
      await page.waitForSelector('#lightlab-controls [role=menu][aria-label="Hilfe"]', {timeout: 10000});
      assert.deepEqual(page.lightlabLog.errors, []);
    } finally {
      await page.closeAll();
    }
  });

  test('while the program downloads, ?lang=es says "Cargando LightLab…" (the build\'s table of the page\'s words)',
       async () => {
    const context = await browser.createBrowserContext();
    const page = await context.newPage();
    try {
      await page.setViewport({width: 1280, height: 720, deviceScaleFactor: 1});
      // The WebAssembly held back until the page has been read.
      await page.setRequestInterception(true);
      const held = [];
      page.on('request', (r) => (r.url().endsWith('.wasm') ? held.push(r) : r.continue()));
      // Every text the status line has until it goes (not Emscripten's English "Running...").
      await page.evaluateOnNewDocument(() => {
        window.lightlabStatusTexts = [];
        document.addEventListener('DOMContentLoaded', () => {
          const s = document.getElementById('status');
          window.lightlabStatusTexts.push(s.textContent);
          new MutationObserver(() => window.lightlabStatusTexts.push(s.textContent))
              .observe(s, {childList: true, characterData: true, subtree: true});
        });
      });
      await page.goto(`${site.url}?lang=es`, {waitUntil: 'domcontentloaded'});
      await page.waitForFunction(() => document.getElementById('status')?.textContent === 'Cargando LightLab…',
                                 {timeout: 10000});
      assert.equal(await page.evaluate(() => document.getElementById('canvas').getAttribute('aria-label')),
                   'Vista de LightLab', 'the view\'s name too');
      await shot(page, 'es-loading');
      const until = Date.now() + 10000;
      while (held.length === 0 && Date.now() < until) await h.sleep(50);
      assert.ok(held.length > 0, 'the page asked for index.wasm');
      held.forEach((r) => r.continue());
      await page.waitForFunction(() => window.lightlabFrames > 0 && !document.getElementById('status'),
                                 {timeout: 30000});
      assert.equal(await page.evaluate(() => document.documentElement.lang), 'es');
      const said = await page.evaluate(() => window.lightlabStatusTexts);
      assert.ok(said.every((t) => t === 'Loading LightLab…' || t === 'Cargando LightLab…'),
                `the status line said only "Loading" (the shell's English, then Spanish): ${JSON.stringify(said)}`);
    } finally {
      await context.close();
    }
  });

  test('in German, the window a menu item opens takes the focus to its Close button ("… schließen")', async () => {
    const page = await openMirrored(`${site.url}?lang=de`);
    try {
      await page.waitForFunction(() => document.documentElement.lang === 'de', {timeout: 10000});
      // Keyboard alone, as the English test does: Help's first item is Shortcuts.
      await page.focus('#lightlab-controls [role=menubar] button:last-child');
      await page.keyboard.press('Enter');
      await page.waitForSelector('#lightlab-controls [role=menu][aria-label="Hilfe"]', {timeout: 10000});
      await page.waitForFunction(() => document.activeElement.textContent === 'Tastenkürzel', {timeout: 10000});
      await page.keyboard.press('Enter');
      await page.waitForFunction(
          () => document.activeElement && document.activeElement.textContent === 'Tastenkürzel schließen',
          {timeout: 10000});
      await page.keyboard.press('Enter');  // schließen
      await h.waitForWindow(page, 'Tastenkürzel', {open: false});
      assert.deepEqual(page.lightlabLog.errors, []);
    } finally {
      await page.closeAll();
    }
  });

  test('?lang=pseudo: the page\'s own words are the pseudo-locale\'s too, and <html lang> is en-XA', async () => {
    const page = await openMirrored(`${site.url}?lang=pseudo`);
    try {
      await page.waitForFunction(() => document.documentElement.lang === 'en-XA', {timeout: 10000});
      const words = await pageWords(page);
      assert.match(words.view, /^\[LíghtLáb víéw ~+\]$/);
      assert.match(words.menus, /^\[Méñús ~+\]$/);
      assert.equal(await missingGlyphs(page), '');
      assert.deepEqual(await axeViolations(page), [], 'in the pseudo-locale');
      assert.deepEqual(page.lightlabLog.errors, []);
    } finally {
      await page.closeAll();
    }
  });

  test('?lang=zh_CN: the canvas draws every character of the Chinese catalog with a glyph of its own',
       async () => {
    const page = await openMirrored(`${site.url}?lang=zh_CN`);
    try {
      await page.waitForFunction(() => document.documentElement.lang === 'zh-CN', {timeout: 10000});
      await h.settle(page);
      assert.equal(await missingGlyphs(page), '', 'no character of the catalog falls back to "?"');
      assert.equal(await page.evaluate(() => document.getElementById('canvas').getAttribute('aria-label')),
                   'LightLab 视图');
      assert.ok(!page.lightlabLog.messages.some((m) => /no font has the characters/.test(m)),
                'the program found the font');
      assert.deepEqual(await axeViolations(page), [], 'in Chinese');
      await shot(page, 'zh_CN');
      assert.deepEqual(page.lightlabLog.errors, []);
    } finally {
      await page.closeAll();
    }
  });

  test('View ▸ Language ▸ 简体中文 from English: the glyphs are there at once', async () => {
    const page = await openMirrored(`${site.url}?lang=en`);
    try {
      await choose(page, 'View', 'Language', '简体中文');
      await page.waitForFunction(() => document.documentElement.lang === 'zh-CN', {timeout: 10000});
      await h.settle(page);
      assert.equal(await missingGlyphs(page), '');
      assert.equal(await page.evaluate(() => document.querySelector('#lightlab-controls [role=menubar]')
                                                 .getAttribute('aria-label')),
                   '菜单栏');
      await shot(page, 'zh_CN-switched');
      assert.deepEqual(page.lightlabLog.errors, []);
    } finally {
      await page.closeAll();
    }
  });

  test('the whole site is within 4 MB gzipped (gzip -9 of each file), the Chinese font included', () => {
    const files = fs.readdirSync(h.siteDir).filter((f) => fs.statSync(path.join(h.siteDir, f)).isFile());
    const sizes = Object.fromEntries(
        files.map((f) => [f, zlib.gzipSync(fs.readFileSync(path.join(h.siteDir, f)), {level: 9}).length]));
    const total = Object.values(sizes).reduce((a, b) => a + b, 0);
    console.log(`site gzipped: ${total} bytes ${JSON.stringify(sizes)}`);
    assert.ok(total <= 4e6, `${total} bytes gzipped: ${JSON.stringify(sizes)}`);
  });
});
