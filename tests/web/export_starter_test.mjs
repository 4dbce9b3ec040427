// Assignment starters, `lightlab export-webgl SCENE -o page.html --starter
// builtin:exercise-ID` (issue 25), in Debian's headless Chromium. The page's
// check must agree with `lightlab grade --json` on the same function, as a
// student would find it by editing the page's script "your-function" and
// reloading: the stub fails on the first case; every built-in exercise's
// reference solution passes every case; each mistake file fails on the case
// the grader names (the one whose hint names the mistake), with its hint; a
// syntax error is reported at the function's line; the loop rule refuses the
// same code as the grader, at the same line and in the same words, before
// anything is compiled. With WebGL 2 hidden too; no console error, no
// request, HTML Tidy's approval. Screenshots of the three states are left in
// LIGHTLAB_WEB_FAILURES (build/web-test-failures/starter-*.png) to look at.
//
//   LIGHTLAB_DESKTOP_BUILD=$PWD/build node --test --test-concurrency=1 tests/web/export_starter_test.mjs

import assert from 'node:assert/strict';
import {spawnSync} from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import {after, before, describe, test} from 'node:test';
import {pathToFileURL} from 'node:url';

import * as h from './helpers.mjs';

const dir = path.join(h.tmp, 'export-starter');
const data = path.join(h.root, 'tests/data/exercises');
let browser;

before(async () => {
  assert.ok(fs.existsSync(h.lightlabBinary), `${h.lightlabBinary} is missing: build the desktop tree (scripts/build.sh)`);
  fs.mkdirSync(dir, {recursive: true});
  browser = await h.launchBrowser();
});

after(async () => {
  await browser?.close();
  fs.rmSync(h.tmp, {recursive: true, force: true});
});

// The scene each exercise's starter draws: the default sphere, Blinn-Phong for the Blinn-Phong term.
function sceneFor(id) {
  if (id !== 'exercise-blinn-phong') return 'builtin:default';
  const file = path.join(dir, 'blinn-phong.json');
  const json = JSON.parse(h.builtinSceneJson('default'));
  json.lighting = {...json.lighting, model: 'blinn-phong'};
  fs.writeFileSync(file, JSON.stringify(json));
  return file;
}

const starters = new Map();
// `lightlab export-webgl SCENE -o ID.html --starter builtin:ID`, once per exercise.
function starter(id) {
  if (!starters.has(id)) {
    const out = path.join(dir, `${id}.html`);
    const r = spawnSync(h.lightlabBinary, ['export-webgl', sceneFor(id), '-o', out, '--starter', `builtin:${id}`],
                        {encoding: 'utf8'});
    assert.equal(r.status, 0, `export-webgl --starter builtin:${id}: ${r.stderr}`);
    starters.set(id, out);
  }
  return starters.get(id);
}

// The starter with `code` in place of the script "your-function"'s text: what a student saves.
function withFunction(id, code, name) {
  const html = fs.readFileSync(starter(id), 'utf8');
  const at = html.indexOf('<script id="your-function" type="x-shader/x-glsl">\n');
  assert.ok(at >= 0, 'the starter has no script "your-function"');
  const from = html.indexOf('\n', at) + 1, to = html.indexOf('</script>', from);
  const out = path.join(dir, `${id}-${name}.html`);
  fs.writeFileSync(out, html.slice(0, from) + code + html.slice(to));
  return out;
}

// `lightlab grade builtin:ID FILE --json` for `code`.
function grade(id, code, name) {
  const file = path.join(dir, `${id}-${name}.glsl`);
  fs.writeFileSync(file, code);
  const r = spawnSync(h.lightlabBinary, ['grade', `builtin:${id}`, file, '--json'], {encoding: 'utf8'});
  assert.ok(r.status === 0 || r.status === 1, `lightlab grade ${name}: exit ${r.status}: ${r.stderr}`);
  return JSON.parse(r.stdout);
}

// Opens the page and waits for its check's verdict: the box's outcome, first failing case, message, cases.
async function verdict(file, {webgl1 = false, shot = null} = {}) {
  const context = await browser.createBrowserContext();
  const page = await context.newPage();
  const url = pathToFileURL(file).href;
  const errors = [], requests = [];
  page.on('console', (m) => { if (m.type() === 'error' || m.type() === 'warning') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  page.on('request', (r) => { if (r.url() !== url) requests.push(r.url()); });
  if (webgl1) {
    await page.evaluateOnNewDocument(() => {
      const getContext = HTMLCanvasElement.prototype.getContext;
      HTMLCanvasElement.prototype.getContext = function(type, ...rest) {
        return type === 'webgl2' ? null : getContext.call(this, type, ...rest);
      };
    });
  }
  try {
    await page.setViewport({width: 900, height: 600, deviceScaleFactor: 1});
    await page.goto(url, {waitUntil: 'load'});
    await page.waitForFunction(() => document.getElementById('check').dataset.outcome, {timeout: 30000});
    const v = await page.evaluate(() => {
      const box = document.getElementById('check');
      return {outcome: box.dataset.outcome, firstFailing: Number(box.dataset.firstFailing ?? 0),
              message: box.dataset.message, line: Number(box.dataset.line ?? -1), problem: box.dataset.problem,
              summary: document.getElementById('check-summary').textContent,
              cases: [...box.querySelectorAll('li')].map((li) => li.textContent)};
    });
    if (shot) {
      fs.mkdirSync(h.failureDir, {recursive: true});
      await page.screenshot({path: path.join(h.failureDir, `starter-${shot}.png`)});
    }
    assert.deepEqual(errors, [], `${file}: console errors`);
    assert.deepEqual(requests, [], `${file}: requests`);
    return v;
  } finally {
    await context.close();
  }
}

const exercises = fs.readdirSync(data).filter((f) => f.startsWith('exercise-')).sort();
const read = (id, f) => fs.readFileSync(path.join(data, id, f), 'utf8');

// The stub as the starter holds it: its function's text, read back from the page.
function stubOf(id) {
  const html = fs.readFileSync(starter(id), 'utf8');
  const from = html.indexOf('\n', html.indexOf('<script id="your-function"')) + 1;
  return html.slice(from, html.indexOf('</script>', from));
}

describe('a. the starter of each built-in exercise checks as lightlab grade grades', () => {
  for (const id of exercises) {
    test(`${id}: the stub fails on the first case`, {timeout: 60000}, async () => {
      const graded = grade(id, stubOf(id), 'stub');
      const v = await verdict(starter(id), {shot: id === 'exercise-phong-specular' ? 'stub' : null});
      assert.equal(v.outcome, 'failed', v.summary);
      assert.equal(v.firstFailing, 1, v.summary);
      assert.equal(graded.cases.findIndex((c) => !c.passed) + 1, 1, 'lightlab grade: the stub passes case 1');
      assert.equal(v.message, graded.message);
    });

    test(`${id}: the reference solution pasted in passes every case`, {timeout: 60000}, async () => {
      const v = await verdict(withFunction(id, read(id, 'solution.glsl'), 'solution'),
                              {shot: id === 'exercise-phong-specular' ? 'solution' : null});
      assert.equal(v.outcome, 'passed', `${v.summary}\n${v.cases.join('\n')}`);
      assert.equal(v.summary, `All ${v.cases.length} cases pass.`);
      assert.ok(v.cases.every((c) => c.endsWith(': passes')), v.cases.join('\n'));
    });

    for (const mistake of fs.readdirSync(path.join(data, id)).filter((f) => f.startsWith('mistake-')).sort()) {
      test(`${id}: ${mistake} fails on the case whose hint names it`, {timeout: 60000}, async () => {
        const code = read(id, mistake);
        const graded = grade(id, code, mistake);
        assert.equal(graded.outcome, 'failed');
        const v = await verdict(withFunction(id, code, mistake),
                                {shot: mistake === 'mistake-unlit-side.glsl' && id === 'exercise-phong-specular'
                                  ? 'mistake' : null});
        assert.equal(v.outcome, 'failed', v.summary);
        assert.equal(v.firstFailing, graded.cases.findIndex((c) => !c.passed) + 1, v.summary);
        assert.equal(v.message, graded.message);
        assert.ok(v.summary.includes(graded.cases[v.firstFailing - 1].hint), v.summary);
      });
    }
  }
});

describe('b. the page refuses what lightlab grade refuses, at the same line, in the same words', () => {
  // The examples of docs/exercise-format.md ("Loops") and tests/data's refused files.
  const refused = [
    ['while', 'float specularTerm(vec3 n, vec3 l, vec3 v, float alpha) {\n  float s = 0.0;\n  while (s < alpha) {\n' +
              '    s += 1.0;\n  }\n  return s;\n}\n'],
    ['bound not constant', 'float specularTerm(vec3 n, vec3 l, vec3 v, float alpha) {\n  float s = 0.0;\n' +
                           '  for (float x = 0.0; x < alpha; x += 1.0) {\n    s += 1.0;\n  }\n  return s;\n}\n'],
    ['index written', 'float specularTerm(vec3 n, vec3 l, vec3 v, float alpha) {\n  float s = 0.0;\n' +
                      '  for (int i = 0; i < 8; i++) {\n    if (s > alpha) i = 8;\n    s += 1.0;\n  }\n  return s;\n}\n'],
    ['never ends', 'float specularTerm(vec3 n, vec3 l, vec3 v, float alpha) {\n  float s = 0.0;\n' +
                   '  for (int i = 0; i < 10; i--) {\n    s += 1.0;\n  }\n  return s;\n}\n'],
    ['recursion', 'float specularTerm(vec3 n, vec3 l, vec3 v, float alpha) {\n' +
                  '  return alpha < 1.0 ? 0.0 : specularTerm(n, l, v, alpha - 1.0);\n}\n'],
    ['60000 × 60000', 'float specularTerm(vec3 n, vec3 l, vec3 v, float alpha) {\n  float s = 0.0;\n' +
                      '  for (int i = 0; i < 60000; i++) {\n    for (int j = 0; j < 60000; j++) {\n' +
                      '      s += 0.000001;\n    }\n  }\n  return s;\n}\n'],
    ['calls in a loop', 'float ramp(float x) {\n  float s = 0.0;\n  for (int k = 0; k < 100; k++) {\n    s += x;\n  }\n' +
                        '  return s;\n}\nfloat specularTerm(vec3 n, vec3 l, vec3 v, float alpha) {\n  float s = 0.0;\n' +
                        '  for (int i = 0; i < 50; i++) {\n    s += ramp(alpha);\n  }\n  return s;\n}\n'],
    ['inexact float', 'float specularTerm(vec3 n, vec3 l, vec3 v, float alpha) {\n  float s = 0.0;\n' +
                      '  for (float x = 0.0; x < 1.0; x += 0.1) {\n    s += 1.0;\n  }\n  return s;\n}\n'],
    ['a constant declared again', 'const int N = 8;\nfloat specularTerm(vec3 n, vec3 l, vec3 v, float alpha) {\n' +
                                  '  int N = 100000;\n  float s = 0.0;\n  for (int i = 0; i < N; i++) {\n' +
                                  '    s += 1.0;\n  }\n  return s;\n}\n'],
    ['the shader\'s own names', 'float specularTerm(vec3 n, vec3 l, vec3 v, float alpha) {\n' +
                                '  return u_Shininess;\n}\n'],
    ['a # in a comment', '// see #3\nfloat specularTerm(vec3 n, vec3 l, vec3 v, float alpha) {\n  return 0.0;\n}\n'],
    ['a lower precision', 'precision mediump float;\nfloat specularTerm(vec3 n, vec3 l, vec3 v, float alpha) {\n' +
                          '  float s = 0.0;\n  for (float x = 0.0; x < 8.0; x += 1.0) {\n    s += 1.0;\n  }\n' +
                          '  return s;\n}\n'],
    ['a backslash', 'float specularTerm(vec3 n, vec3 l, vec3 v, float alpha) {\n  // a \\\n  return 0.0;\n}\n'],
    ...['while-true.glsl', 'endless-loop.glsl', 'nested-60000.glsl', 'heavy-loops.glsl', 'include-passwd.glsl']
      .map((f) => [f, fs.readFileSync(path.join(data, f), 'utf8')]),
  ];
  for (const [name, code] of refused) {
    test(name, {timeout: 60000}, async () => {
      const graded = grade('exercise-phong-specular', code, name.replace(/\W+/g, '-'));
      assert.equal(graded.outcome, 'refused', `lightlab grade does not refuse ${name}`);
      const v = await verdict(withFunction('exercise-phong-specular', code, name.replace(/\W+/g, '-')));
      assert.equal(v.outcome, 'refused', v.summary);
      assert.equal(v.line, graded.problems[0].line, v.summary);
      assert.equal(v.problem, graded.problems[0].message);
    });
  }

  test('loops within the budget are accepted, and the function drawn with them', {timeout: 60000}, async () => {
    const code = 'const int N = 4;\nfloat specularTerm(vec3 n, vec3 l, vec3 v, float alpha) {\n' +
                 '  if (dot(n, l) <= 0.0) return 0.0;\n  float s = 0.0;\n' +
                 '  for (int i = 0; i < N; i++) {\n    for (float x = 0.0; x < 1.0; x += 0.25) {\n      s += 0.0;\n' +
                 '    }\n  }\n  vec3 r = reflect(-l, n);\n  float rDotV = max(dot(r, v), 0.0);\n' +
                 '  return s + (rDotV > 0.0 ? pow(rDotV, alpha) : 0.0);\n}\n';
    assert.equal(grade('exercise-phong-specular', code, 'bounded').outcome, 'passed');
    const v = await verdict(withFunction('exercise-phong-specular', code, 'bounded'));
    assert.equal(v.outcome, 'passed', v.summary);
  });

  test('a syntax error is reported at its line of the function', {timeout: 60000}, async () => {
    const code = fs.readFileSync(path.join(data, 'syntax-error.glsl'), 'utf8');
    const graded = grade('exercise-phong-specular', code, 'syntax-error');
    assert.equal(graded.outcome, 'compile-error');
    const v = await verdict(withFunction('exercise-phong-specular', code, 'syntax-error'));
    assert.equal(v.outcome, 'compile-error', v.summary);
    assert.ok(v.summary.includes(`line ${graded.problems[0].line} of your function:`), v.summary);
  });
});

describe('c. the starter page itself', () => {
  test('with WebGL 2 hidden, the stub fails and the solution passes, for every exercise', {timeout: 120000}, async () => {
    for (const id of exercises) {
      assert.equal((await verdict(starter(id), {webgl1: true})).firstFailing, 1, id);
      const v = await verdict(withFunction(id, read(id, 'solution.glsl'), 'solution-webgl1'), {webgl1: true});
      assert.equal(v.outcome, 'passed', `${id}: ${v.summary}\n${v.cases.join('\n')}`);
    }
  });

  test('holds the stub with its TODO, not the shipped function, and passes HTML Tidy', () => {
    for (const id of exercises) {
      const html = fs.readFileSync(starter(id), 'utf8');
      assert.ok(stubOf(id).includes('TODO'), `${id}: no TODO in the function`);
      const r = spawnSync('tidy', ['-q', '-e', starter(id)], {encoding: 'utf8'});
      assert.equal(r.error, undefined, 'tidy is missing: bash scripts/install-web-deps.sh installs it');
      assert.equal(r.status, 0, `tidy on ${id}: ${r.stderr}`);
      console.log(`# ${id}: ${html.length} bytes, ${html.split('\n').length} lines`);
    }
  });

  // The tests above can fail: with the check's comparison broken (in a copy of shaders/ that lightlab reads
  // through LIGHTLAB_SHADER_DIR), the stub passes when no difference counts and the solution fails when every one does.
  for (const [broken, code, expected] of [['d > 255', null, 'passed'], ['d >= 0', 'solution.glsl', 'failed']]) {
    test(`with the comparison broken to \`${broken}\`, ${code ?? 'the stub'} is ${expected}`, {timeout: 60000},
         async () => {
           const shaders = path.join(dir, `shaders-${expected}`);
           fs.cpSync(path.join(h.root, 'shaders'), shaders, {recursive: true});
           const check = path.join(shaders, 'webgl_export/check.js');
           const text = fs.readFileSync(check, 'utf8');
           assert.ok(text.includes('d > tolerance'), 'check.js no longer compares with `d > tolerance`');
           fs.writeFileSync(check, text.replace('d > tolerance', broken));
           const id = 'exercise-phong-specular', out = path.join(dir, `broken-${expected}.html`);
           const r = spawnSync(h.lightlabBinary, ['export-webgl', 'builtin:default', '-o', out, '--starter',
                                                  `builtin:${id}`], {encoding: 'utf8', env: {...process.env,
                                                                                             LIGHTLAB_SHADER_DIR: shaders}});
           assert.equal(r.status, 0, r.stderr);
           const html = fs.readFileSync(out, 'utf8');
           const file = code ? path.join(dir, `broken-${expected}-solution.html`) : out;
           if (code) {
             const from = html.indexOf('\n', html.indexOf('<script id="your-function"')) + 1;
             fs.writeFileSync(file, html.slice(0, from) + read(id, code) + html.slice(html.indexOf('</script>', from)));
           }
           assert.equal((await verdict(file)).outcome, expected);
         });
  }

  test('a scene whose shaders never call the function is refused, and nothing is written', () => {
    const out = path.join(dir, 'refused.html');
    const r = spawnSync(h.lightlabBinary, ['export-webgl', sceneFor('exercise-blinn-phong'), '-o', out, '--starter',
                                           'builtin:exercise-phong-specular'], {encoding: 'utf8'});
    assert.equal(r.status, 1);
    assert.match(r.stderr, /lighting\.model: exercise-phong-specular's specularTerm is Phong's term/);
    assert.ok(!fs.existsSync(out));
    const unknown = spawnSync(h.lightlabBinary, ['export-webgl', 'builtin:default', '-o', out, '--starter',
                                                 'builtin:exercise-none'], {encoding: 'utf8'});
    assert.equal(unknown.status, 2, unknown.stderr);
    assert.ok(!fs.existsSync(out));
  });
});
