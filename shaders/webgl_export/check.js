// ---- The check: your function against LightLab's own pixels (you need not read this script) ----
// Each case is one of the exercise's test scenes. The check draws it at ${SIZE}×${SIZE} with your function and
// compares the pixels with those LightLab's shaders drew (stored below) over each object's interior (the
// mask: at silhouettes and a cube's edges two GPUs may colour a pixel from either side). A case passes when
// every one of those pixels is within ${TOLERANCE}/255 in R, G and B, as `lightlab grade ${EXERCISE_INPUT}` decides.
const exercise = ${EXERCISE};
const cases = [
${CASES}
];

// The rule LightLab applies to your function before compiling it (docs/exercise-format.md, "Loops"), so
// that it always ends, here as in lightlab grade: no `#` line, only `for` loops with constant bounds whose
// index the body never writes, no recursion, at most exercise.maxLoopIterations loop iterations and calls in
// one call. Its problems as {line, message} in lightlab grade's words, first line first.
function refusals(code) {
  const problems = [];
  const add = (line, message) => problems.push({line, message});
  const size = new TextEncoder().encode(code).length;
  if (size > 16384) return [{line: 0, message: 'the file is ' + size + ' bytes long; at most 16384 are taken'}];
  // A `\` before a line end joins two lines for the compiler, not for the tokens below. (A `\r` alone, which
  // lightlab grade refuses too, cannot reach here: HTML reads it as a line end.)
  code.split('\n').forEach((text, k) => {
    if (text.includes('\\')) {
      add(k + 1, '`\\` is not allowed in your file (even in a comment): before a line end, GLSL joins the two lines');
    }
  });
  const t = [];  // tokens: text, line, word (a name or keyword), at (offset)
  let line = 1;
  const tokenRe = /\/\/[^\n]*|\/\*[\s\S]*?(?:\*\/|$)|\s+|[A-Za-z_]\w*|(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?[uUfF]?|\+\+|--|<<=|>>=|[-+*/%<>=!&|^]=|&&|\|\||\^\^|<<|>>|[^]/g;
  for (const m of code.matchAll(tokenRe)) {
    if (!/^(?:\/\/|\/\*|\s)/.test(m[0])) t.push({text: m[0], line, word: /^[A-Za-z_]/.test(m[0]), at: m.index});
    if (/^\/[/*]/.test(m[0])) {
      m[0].split('\n').forEach((text, k) => {
        if (text.includes('#')) {
          add(line + k, '`#` is not allowed, even in a comment: the shader that runs your code refuses any `#` in it');
        }
      });
    }
    line += m[0].split('\n').length - 1;
  }
  const form = '`for (int i = 0; i < 8; i++)`', why = 'so that your function always ends';
  const match = [];  // each bracket's partner
  const open = [];
  t.forEach((x, k) => {
    if ('([{'.includes(x.text)) open.push(k);
    else if (')]}'.includes(x.text) && open.length) match[open.pop()] = k;
  });
  const end = (k) => match[k] ?? t.length;
  const opener = (k) => match.indexOf(k);
  const quote = (b, e) => b >= e ? 'nothing'
                                 : '`' + code.slice(t[b].at, t[e - 1].at + t[e - 1].text.length).replace(/\s+/g, ' ') + '`';
  const types = /^(?:int|float|bool|[ib]?vec[234]|mat[234])$/;
  const declared = new Map();  // name → the lines declaring it
  const constants = new Map();  // a `const int N = 8;` of the file → its number
  let depth = 0;
  t.forEach((x, k) => {
    if (x.text === '#') {
      const next = t[k + 1];
      const name = (k === 0 || t[k - 1].line !== x.line) && next?.word && next.line === x.line ? '#' + next.text : '#';
      add(x.line, '`' + name + "` is not allowed: a student's file holds only GLSL functions and constants, no " +
                  'preprocessor directive (#include, #define, #version, #extension, #line, ...)');
    } else if (x.word && /^[uavo]_./.test(x.text)) {
      add(x.line, '`' + x.text + "` is the shader's own: the function works from its parameters only");
    } else if (x.word && /^lightlab/i.test(x.text)) {
      add(x.line, '`' + x.text + '` is not allowed: names that start with `lightlab` (in any case) belong to the ' +
                  'shader that runs your code');
    } else if (x.word && x.text.startsWith('GL_')) {
      add(x.line, '`' + x.text + '` is not allowed: names that start with `GL_` are reserved');
    } else if (x.word && x.text.includes('__')) {
      add(x.line, '`' + x.text + '` is not allowed: GLSL reserves names that contain `__`');
    } else if (x.text === 'do' || (x.text === 'while' && !(t[k - 1]?.text === '}' && t[opener(k - 1) - 1]?.text === 'do'))) {
      add(x.line, '`' + x.text + '` loops are not allowed: a loop must be ' + form + ' with a constant bound, ' + why);
    }
    depth += x.text === '{' ? 1 : x.text === '}' ? -1 : 0;
    if (types.test(x.text) && t[k + 1]?.word && t[k - 1]?.text !== 'const') {
      declared.set(t[k + 1].text, [...(declared.get(t[k + 1].text) ?? []), x.line]);
    }
    // `const int N = 8;` or `= -8;` outside the functions
    const minus = t[k + 4]?.text === '-' ? 1 : 0;
    if (depth === 0 && x.text === 'const' && /^(?:int|float)$/.test(t[k + 1]?.text) && t[k + 2]?.word &&
        t[k + 3]?.text === '=' && t[k + 5 + minus]?.text === ';') {
      const v = number(t[k + 4 + minus].text);
      if (v) constants.set(t[k + 2].text, minus ? {...v, integer: -v.integer, value: -v.value} : v);
    }
  });
  // A number as GLSL reads it: an int (decimal, octal or hex) or a float.
  function number(text) {
    if (!/^(?:\d|\.\d)/.test(text)) return null;
    if (!/[.eE]/.test(text) || /^0[xX]/.test(text)) {
      const digits = text.replace(/[uU]$/, '');
      const n = /^0[xX]/.test(digits) ? parseInt(digits, 16) : /^0\d/.test(digits) ? parseInt(digits, 8) : Number(digits);
      return Number.isInteger(n) ? {isFloat: false, integer: n, value: n} : null;
    }
    const v = Number(text.replace(/[fF]$/, ''));
    return Number.isFinite(v) ? {isFloat: true, integer: Math.trunc(v), value: v} : null;
  }
  function constant(b, e, isFloat, line, what) {
    const negative = t[b]?.text === '-', at = negative ? b + 1 : b;
    let v = null;
    if (at + 1 === e && t[at].word && constants.has(t[at].text) && !declared.has(t[at].text)) v = constants.get(t[at].text);
    else if (at + 1 === e && !t[at].word) v = number(t[at].text);
    if (v && negative) v = {...v, integer: -v.integer, value: -v.value};
    if (v && !isFloat && v.isFloat) {
      add(line, "the loop's index is an int, so its " + what + ' must be an int too: found ' + quote(b, e));
      return null;
    }
    if (v) return v;
    if (at + 1 === e && t[at].word) {
      if (constants.has(t[at].text) && declared.has(t[at].text)) {
        add(line, '`' + t[at].text + '` is declared again at line ' + declared.get(t[at].text)[0] +
                  ', so here it is not the constant of your file: give one of them another name');
      } else {
        add(line, '`' + t[at].text + "` is not a constant: the loop's " + what + ' must be a number or a `const int`/' +
                  '`const float` that your file sets to a number outside its functions (`const int N = 8;`), so ' +
                  "that the loop's length is known before it runs");
      }
    } else {
      add(line, "the loop's " + what + ' must be a number or a `const` of your file set to a number: found ' + quote(b, e));
    }
    return null;
  }

  // How often a loop's header runs its body (as lightlab grade counts it), or null, reported.
  const kMany = 1e18, budget = exercise.maxLoopIterations;
  const countText = (n) => n >= kMany ? 'at least 999 999 999 999 999 999'
                                      : String(n).length < 5 ? String(n) : String(n).replace(/\B(?=(\d{3})+$)/g, ' ');
  const times = (n) => n === 1 ? 'once' : countText(n) + ' times';
  function iterations(parts, line) {
    if (parts.length !== 3) {
      add(line, "a `for` loop's header has three parts, as " + form + ': found ' + quote(parts[0][0], parts.at(-1)[1]));
      return null;
    }
    const [[ib, ie], [cb, ce], [sb, se]] = parts;
    if (ie - ib < 4 || !/^(?:int|float)$/.test(t[ib].text) || !t[ib + 1].word || t[ib + 2].text !== '=') {
      add(line, 'a `for` loop starts by declaring its index, an int or a float set to a constant, as `int i = 0` or ' +
                '`float x = 0.0`: found ' + quote(ib, ie));
      return null;
    }
    const isFloat = t[ib].text === 'float', i = t[ib + 1].text;
    // A default precision below highp: on a GPU that honours it (16-bit floats on many phones) a float index
    // may stop changing at 2048 and an int overflow at 32768, so the count would not hold.
    const low = t.find((x, k) => x.text === 'precision' && /^(?:mediump|lowp)$/.test(t[k + 1]?.text) &&
                                 t[k + 2]?.text === t[ib].text);
    if (low) {
      add(line, "a loop's `" + t[ib].text + '` index must keep its full precision: remove the `precision` line at ' +
                'line ' + low.line + " (with less, the index may stop changing, or overflow, before the loop's " +
                'bound and the loop would never end)');
      return null;
    }
    const a = constant(ib + 3, ie, isFloat, line, 'start');
    let op = '', b = null, s = null;
    if (ce - cb >= 3 && t[cb].text === i && /^(?:<|<=|>|>=|==|!=)$/.test(t[cb + 1].text)) {
      op = t[cb + 1].text;
      b = constant(cb + 2, ce, isFloat, line, 'bound');
    } else {
      add(line, "a `for` loop's condition compares its index with a constant, as `" + i + ' < 8` (<, <=, >, >=, == ' +
                'or !=; a number or a `const` of your file): found ' + quote(cb, ce));
    }
    const pm = (x) => x === '++' || x === '--';
    if (se - sb === 2 && ((t[sb].text === i && pm(t[sb + 1].text)) || (t[sb + 1].text === i && pm(t[sb].text)))) {
      const by = t[sb].text === '++' || t[sb + 1].text === '++' ? 1 : -1;
      s = {isFloat: false, integer: by, value: by};
    } else if (se - sb >= 3 && t[sb].text === i && (t[sb + 1].text === '+=' || t[sb + 1].text === '-=')) {
      s = constant(sb + 2, se, isFloat, line, 'step');
      if (s && t[sb + 1].text === '-=') s = {...s, integer: -s.integer, value: -s.value};
    } else {
      add(line, "a `for` loop's step changes its index by a constant, as `" + i + '++`, `' + i + '--`, `' + i +
                ' += 2` or `' + i + ' -= 2`: found ' + quote(sb, se));
    }
    if (!a || !b || !s) return null;
    if (isFloat && (op === '==' || op === '!=')) {
      add(line, 'a float index may not be compared with ' + op + ' (a float that steps may miss its bound on some ' +
                'GPU): use <, <=, > or >=, or an int index');
      return null;
    }
    const cond = quote(cb, ce), step = quote(sb, se);
    const r = isFloat ? floatIterations(a.value, op, b.value, s.value, i, cond, step)
                      : intIterations(a.integer, op, b.integer, s.integer, i, cond, step);
    if (r.inexact) {
      add(line, 'a float index must step exactly: ' + r.inexact +
                '; count with an int index (`for (int k = 0; k < 8; k++)`) and compute the float from it');
      return null;
    }
    if (r.neverEnds) {
      add(line, 'this loop never ends: ' + r.neverEnds);
      return null;
    }
    return r.n;
  }
  function intIterations(a, op, b, s, i, cond, step) {
    const away = {neverEnds: step + ' moves `' + i + '` away from ' + b + ', so ' + cond + ' stays true'};
    const still = {neverEnds: step + ' does not move `' + i + '`, so ' + cond + ' stays true'};
    const overflow = {neverEnds: '`' + i + '` would pass the ' + (s > 0 ? 'largest' : 'smallest') + ' int (' +
                                 (s > 0 ? 2147483647 : -2147483648) + ') before ' + cond + ' is false'};
    if (op === '<' || op === '<=') {
      if (!(op === '<' ? a < b : a <= b)) return {n: 0};
      if (s <= 0) return s === 0 ? still : away;
      const n = op === '<' ? Math.floor((b - a + s - 1) / s) : Math.floor((b - a) / s) + 1;
      return a + n * s > 2147483647 ? overflow : {n};
    }
    if (op === '>' || op === '>=') {
      if (!(op === '>' ? a > b : a >= b)) return {n: 0};
      if (s >= 0) return s === 0 ? still : away;
      const n = op === '>' ? Math.floor((a - b - s - 1) / -s) : Math.floor((a - b) / -s) + 1;
      return a + n * s < -2147483648 ? overflow : {n};
    }
    if (op === '==') return a !== b ? {n: 0} : s === 0 ? still : {n: 1};
    if (a === b) return {n: 0};
    if (s === 0) return still;
    if ((b - a) % s !== 0 || (b - a) / s <= 0) {
      return {neverEnds: '`' + i + '` starts at ' + a + ' and ' + step + ' never makes it ' + b + ', so ' + cond +
                         ' stays true'};
    }
    return {n: (b - a) / s};
  }
  // Counted as the GPU counts: in 32-bit floats, step by step, up to one more than the budget.
  function floatIterations(a, op, b, s, i, cond, step) {
    const f = Math.fround, x0 = f(a), bound = f(b), by = f(s);
    const holds = (x) => op === '<' ? x < bound : op === '<=' ? x <= bound : op === '>' ? x > bound : x >= bound;
    const subnormal = (v) => v !== 0 && Math.abs(v) < 1.1754943508222875e-38;
    if (subnormal(x0) || subnormal(bound) || subnormal(by)) {
      return {inexact: 'its start, bound or step is a subnormal float (smaller than 1.17549435e-38), which a GPU may ' +
                       'read as 0'};
    }
    if (!holds(x0)) return {n: 0};
    if (by === 0) return {neverEnds: step + ' does not move `' + i + '`, so ' + cond + ' stays true'};
    if ((op === '<' || op === '<=') !== (by > 0)) {
      return {neverEnds: step + ' moves `' + i + '` away from ' + bound + ', so ' + cond + ' stays true'};
    }
    const cap = Math.min(budget, kMany - 1) + 1;
    let x = x0, n = 0;
    while (holds(x)) {
      const next = f(x + by);
      if (next === x) {
        return {neverEnds: 'from ' + x + ' on, ' + step + ' no longer changes the float `' + i + '`, so ' + cond +
                           ' stays true'};
      }
      x = next;
      ++n;
      const exact = x0 + n * by;
      if (x !== exact || subnormal(x)) {
        return {inexact: 'after ' + countText(n) + (n === 1 ? ' step' : ' steps') + ', `' + i + '` is ' + x +
                         ' in 32-bit floats, not exactly ' + exact + ', and GPUs may round differently'};
      }
      if (n >= cap) {
        const estimate = Math.ceil(Math.abs((b - a) / s)) + (op === '<=' || op === '>=' ? 1 : 0);
        return {n: estimate >= kMany ? kMany : Math.max(n, estimate)};
      }
    }
    return {n};
  }

  // The functions of the file, and what each one's body costs: its loops (iterations, and their bodies) and calls.
  const functions = [];
  const outParameters = new Map([['modf', [1]], ['frexp', [1]]]);
  for (let k = 0; k < t.length; k++) {
    if (t[k].text !== '{') continue;
    const o = t[k - 1]?.text === ')' ? opener(k - 1) : -1;
    if (o > 0 && t[o - 1].word) {
      functions.push({name: t[o - 1].text, from: k + 1, to: end(k)});
      const places = [];
      for (let j = o + 1, place = 0; j < k - 1; j++) {
        if (t[j].text === ',') place++;
        else if (t[j].text === 'out' || t[j].text === 'inout') places.push(place);
      }
      if (places.length) outParameters.set(t[o - 1].text, places);
    }
    k = end(k);
  }
  const names = new Set(functions.map((fn) => fn.name));
  const active = [];  // the loops whose body is being read: their index and line
  const written = (loop, line, how) => add(line, '`' + loop.index + '` is the index of the loop at line ' + loop.line +
                                           ' and may not change in its body (' + how + ' here): the loop\'s header ' +
                                           'alone decides how often it runs');
  const selectors = (k) => {
    while (t[k]?.text === '.' && t[k + 1]?.word || t[k]?.text === '[') k = t[k].text === '[' ? end(k) + 1 : k + 2;
    return k;
  };
  function statementEnd(k) {
    const x = t[k]?.text;
    if (x === undefined) return t.length;
    if (x === '{') return end(k) + 1;
    if (x === 'for' || x === 'while' || x === 'if') {
      let e = t[k + 1]?.text === '(' ? statementEnd(end(k + 1) + 1) : k + 1;
      if (x === 'if' && t[e]?.text === 'else') e = statementEnd(e + 1);
      return e;
    }
    for (let j = k; j < t.length; j++) {
      if ('([{'.includes(t[j].text)) j = end(j);
      else if (t[j].text === ';') return j + 1;
      else if (t[j].text === '}') return j;
    }
    return t.length;
  }
  function forLoop(k) {
    const line = t[k].line, o = k + 1;
    if (t[o]?.text !== '(') {
      add(line, 'a `for` loop is written ' + form + ', ' + why);
      return {loop: true, line, iterations: 0, body: [], end: k + 1};
    }
    const close = end(o), parts = [];
    for (let j = o + 1, from = o + 1; j <= close && j < t.length; j++) {
      if (j < close && (t[j].text === '(' || t[j].text === '[')) j = end(j);
      else if (j === close || t[j].text === ';') {
        parts.push([from, j]);
        from = j + 1;
      }
    }
    const loop = {loop: true, line, iterations: iterations(parts, line) ?? 0, end: statementEnd(close + 1)};
    active.push({index: t[o + 2]?.text, line});
    loop.body = t[close + 1]?.text === '{' ? items(close + 2, end(close + 1)) : items(close + 1, loop.end);
    active.pop();
    return loop;
  }
  function items(from, to) {
    const out = [];
    for (let k = from; k < to; k++) {
      const x = t[k];
      if (x.text === 'for') {
        const loop = forLoop(k);
        out.push(loop);
        k = loop.end - 1;
        continue;
      }
      if (!x.word) continue;
      if (t[k + 1]?.text === '(') {
        if (names.has(x.text)) out.push({line: x.line, callee: x.text});
        const places = outParameters.get(x.text) ?? [];
        for (let j = k + 2, place = 0, first = k + 2; j <= end(k + 1); j++) {
          if (j < end(k + 1) && (t[j].text === '(' || t[j].text === '[')) j = end(j);
          else if (j === end(k + 1) || t[j].text === ',') {
            const loop = active.findLast((l) => l.index === t[first]?.text);
            if (places.includes(place) && loop && selectors(first + 1) === j) {
              written(loop, t[first].line, 'passed to `' + x.text + '` as an out argument');
            }
            place++;
            first = j + 1;
          }
        }
        continue;
      }
      const loop = active.findLast((l) => l.index === x.text);
      if (!loop || t[k - 1]?.text === '.' || types.test(t[k - 1]?.text)) continue;
      let before = k;
      while (before > from && t[before - 1].text === '(') before--;
      if (t[before - 1]?.text === '++' || t[before - 1]?.text === '--') {
        written(loop, x.line, quote(before - 1, k + 1));
        continue;
      }
      let after = selectors(k + 1), closes = 0;
      while (t[after]?.text === ')') {
        after = selectors(after + 1);
        closes++;
      }
      if (/^(?:[-+*/%&|^]?=|<<=|>>=|\+\+|--)$/.test(t[after]?.text)) {
        written(loop, x.line, quote(k - Math.min(k - before, closes), after + 1));
      }
    }
    return out;
  }
  const bodies = functions.map((fn) => items(fn.from, fn.to));

  // No recursion: a function may not call itself, directly or through others.
  const calls = (list, out = []) => {
    for (const w of list) w.loop ? calls(w.body, out) : out.push(w);
    return out;
  };
  const done = new Set(), path = [], reported = new Set();
  function visit(name) {
    if (done.has(name)) return;
    path.push(name);
    functions.forEach((fn, f) => {
      if (fn.name !== name) return;
      for (const call of calls(bodies[f])) {
        const on = path.indexOf(call.callee);
        if (on < 0) {
          visit(call.callee);
          continue;
        }
        const cycle = path.slice(on).sort().join(' ');
        if (reported.has(cycle)) continue;
        reported.add(cycle);
        const what = on === path.length - 1 ? '`' + name + '` calls itself'
          : '`' + name + '` calls `' + call.callee + '`' + path.slice(on + 1).map((p) => ', which calls `' + p + '`').join('') +
            ' again';
        add(call.line, what + ': GLSL has no recursion, so a function may not call itself, directly or through other ' +
                       'functions');
      }
    });
    path.pop();
    done.add(name);
  }
  functions.forEach((fn) => visit(fn.name));

  // The budget: a loop costs its iterations times one iteration's work (at least 1); a call 1 and its callee's work.
  const known = new Map(), inProgress = new Set();
  const work = (list) => list.reduce((sum, w) => Math.min(kMany, sum + itemWork(w)), 0);
  const itemWork = (w) => w.loop ? (w.iterations === 0 ? 0 : Math.min(kMany, w.iterations * Math.max(1, work(w.body))))
                                 : Math.min(kMany, 1 + functionWork(w.callee));
  function functionWork(name) {
    if (known.has(name)) return known.get(name);
    if (inProgress.has(name)) return 0;
    inProgress.add(name);
    let most = 0;
    functions.forEach((fn, f) => { if (fn.name === name) most = Math.max(most, work(bodies[f])); });
    inProgress.delete(name);
    known.set(name, most);
    return most;
  }
  function reachesLoop(name) {
    const seen = new Set(), todo = [name];
    while (todo.length) {
      const next = todo.pop();
      if (seen.has(next)) continue;
      seen.add(next);
      for (const [f, fn] of functions.entries()) {
        if (fn.name !== next) continue;
        if (bodies[f].some((w) => w.loop)) return true;
        todo.push(...calls(bodies[f]).map((c) => c.callee));
      }
    }
    return false;
  }
  const allowed = '; the exercise allows at most ' + countText(budget);
  functions.forEach((fn, f) => {
    const total = work(bodies[f]);
    if (total <= budget) return;
    let named = false;
    for (const w of bodies[f]) {
      if (itemWork(w) <= budget || (!w.loop && functionWork(w.callee) <= budget)) continue;
      named = true;
      if (w.loop) add(w.line, (w.body.length ? 'these loops run ' : 'this loop runs ') + times(itemWork(w)) + ' per call' + allowed);
    }
    if (named) return;
    const first = bodies[f][0].line;
    if (!calls(bodies[f]).length) {
      add(first, 'the loops of `' + fn.name + '` run ' + times(total) + ' per call together' + allowed);
    } else if (!reachesLoop(fn.name)) {
      add(first, 'your functions call each other ' + times(total) + ' per call of `' + fn.name + '`' + allowed +
                 ' loop iterations and calls');
    } else {
      add(first, 'the loops and calls of `' + fn.name + '` come to ' + countText(total) + ' per call together' +
                 allowed + ' loop iterations and calls');
    }
  });
  return problems.sort((p, q) => p.line - q.line);
}

// "line 3 of your function: ..." for the compiler's "ERROR: 0:LINE: ..." where LINE is in your function.
function yourLines(error) {
  const id = error.split(':')[0], text = document.getElementById(id)?.text.split('\n') ?? [];
  const first = text.indexOf('${YOUR_FUNCTION_LINE}') + 3;  // your line 1 (after pow's two lines)
  const count = yourFunction.split('\n').length;
  return error.replace(/ERROR: 0:(\d+):/g, (all, n) => n - first + 1 >= 1 && n - first + 1 <= count
    ? 'line ' + (n - first + 1) + ' of your function:' : all);
}

// Checks your function, case by case, and says what it found in the box at the bottom left.
function check() {
  const box = document.getElementById('check'), summary = document.getElementById('check-summary');
  const list = document.createElement('ol');
  const say = (outcome, text, items = []) => {
    box.dataset.outcome = outcome;
    summary.textContent = text;
    for (const item of items) list.append(item);
    if (items.length) box.append(list);
  };
  const item = (text, className) => Object.assign(document.createElement('li'), {textContent: text, className});
  gl.clearColor(background[0], background[1], background[2], 1);
  gl.clear(gl.COLOR_BUFFER_BIT);  // the scene's background, until the view can be drawn with your function
  const problems = refusals(yourFunction);
  if (problems.length) {
    const where = (p) => p.line ? 'line ' + p.line + ' of your function: ' : '';
    box.dataset.line = problems[0].line;
    box.dataset.problem = problems[0].message;
    return say('refused', 'Refused before compiling (lightlab grade refuses it too): ' + where(problems[0]) +
               problems[0].message, problems.slice(1).map((p) => item(where(p) + p.message, 'fails')));
  }
  try {
    start();
  } catch (e) {
    return say('compile-error', 'Does not compile: ' + yourLines(e.message));
  }
  const size = ${SIZE}, tolerance = ${TOLERANCE};
  const texture = gl.createTexture();
  gl.bindTexture(gl.TEXTURE_2D, texture);
  gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, size, size, 0, gl.RGBA, gl.UNSIGNED_BYTE, null);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
  const depth = gl.createRenderbuffer();
  gl.bindRenderbuffer(gl.RENDERBUFFER, depth);
  gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH_COMPONENT16, size, size);
  const framebuffer = gl.createFramebuffer();
  gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
  gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, texture, 0);
  gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, depth);
  const results = [];
  let pictures = null;  // the first failing case's, yours and LightLab's
  for (const [k, c] of cases.entries()) {
    let program;
    try {
      program = makeProgram(c.shaders[0], c.shaders[1]);
    } catch (e) {
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      return say('compile-error', 'Does not compile: ' + yourLines(e.message));
    }
    gl.viewport(0, 0, size, size);
    gl.clearColor(c.background[0], c.background[1], c.background[2], 1);
    gl.enable(gl.DEPTH_TEST);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    const v = c.camera;
    drawObjects(program, c.lights, c.objects, v.eye,
                multiply(perspective(v.fovy, 1, v.near, v.far), lookAt(v.eye, v.target, v.up)));
    const pixels = new Uint8Array(size * size * 4);
    gl.readPixels(0, 0, size, size, gl.RGBA, gl.UNSIGNED_BYTE, pixels);  // bottom row first, as the mask
    const mask = new Uint8Array(bytes(c.mask)), reference = new Uint8Array(bytes(c.reference));
    let compared = 0, failing = 0, worst = 0;
    for (let p = 0; p < size * size; p++) {
      if (!(mask[p >> 3] & (1 << (p & 7)))) continue;
      let d = 0;
      for (let rgb = 0; rgb < 3; rgb++) d = Math.max(d, Math.abs(pixels[4 * p + rgb] - reference[3 * compared + rgb]));
      failing += d > tolerance ? 1 : 0;
      worst = Math.max(worst, d);
      compared++;
    }
    const label = 'case ' + (k + 1) + ', "' + c.name + '"';
    results.push(failing === 0
      ? item(label + ': passes', 'passes')
      : item(label + ': FAILS (' + failing + ' of ' + compared + ' pixels off by more than ' + tolerance +
             '/255, at most ' + worst + ')', 'fails'));
    results.at(-1).dataset.passes = failing === 0;
    if (failing && !pictures) pictures = [picture(pixels, null, 'yours'), picture(reference, mask, "LightLab's")];
  }
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  const first = results.findIndex((r) => r.dataset.passes === 'false');
  if (first < 0) return say('passed', 'All ' + cases.length + ' cases pass.', results);
  box.dataset.firstFailing = first + 1;
  box.dataset.message = cases[first].hint + ' (case ' + (first + 1) + ', "' + cases[first].name + '")';
  say('failed', 'Not yet right: ' + box.dataset.message, results);
  box.append(...pictures);
}

// A case's picture (bottom row first, RGBA, or with a mask the RGB of its pixels alone) as a captioned canvas.
function picture(pixels, mask, caption) {
  const size = ${SIZE}, image = new ImageData(size, size);
  for (let p = 0, k = 0; p < size * size; p++) {
    const to = 4 * ((size - 1 - Math.floor(p / size)) * size + p % size);  // top row first
    const shown = !mask || mask[p >> 3] & (1 << (p & 7));
    for (let rgb = 0; rgb < 3; rgb++) image.data[to + rgb] = shown ? pixels[mask ? 3 * k + rgb : 4 * p + rgb] : 0;
    image.data[to + 3] = 255;
    k += mask && shown ? 1 : 0;
  }
  const canvas = Object.assign(document.createElement('canvas'), {width: size, height: size});
  canvas.getContext('2d').putImageData(image, 0, 0);
  const figure = document.createElement('figure');
  figure.append(canvas, Object.assign(document.createElement('figcaption'), {textContent: caption}));
  return figure;
}