// The page's side of the platform seams (linked as --pre-js, so it runs
// inside the module with FS in scope): picked files into the memory file
// system, the settings folder to and from localStorage, touch and the keys
// browsers keep for themselves, saving state when the page is hidden.
// C++ calls these through the Module.lightlab* hooks (platform/web_platform.cpp,
// web/web_main.cpp).

var lightlabConfigFolder = "/config";
var lightlabStorageKey = "lightlab:config/";
// Folders of the settings folder that are kept too, a file a key
// ("lightlab:config/exercises/exercise-phong-specular.glsl": a student's
// function, viewer/exercise_work).
var lightlabConfigSubfolders = ["exercises"];

// A name under the settings folder that is kept: "name" or "exercises/name".
function lightlabKeptName(name) {
  var parts = name.split("/");
  if (parts.length === 1) return parts[0].length > 0;
  return parts.length === 2 && lightlabConfigSubfolders.indexOf(parts[0]) >= 0 && parts[1].length > 0 &&
         parts[1] !== "." && parts[1] !== "..";
}

// localStorage throws where it is off (some file:// pages, private modes):
// the viewer then simply starts fresh each time.
function lightlabStorage() {
  try {
    var s = window.localStorage;
    s.getItem("lightlab:probe");
    return s;
  } catch (e) {
    return null;
  }
}

Module.lightlabRestoreConfig = function() {
  try { FS.mkdir(lightlabConfigFolder); } catch (e) {}
  var storage = lightlabStorage();
  if (!storage) return;
  for (var i = 0; i < storage.length; ++i) {
    var key = storage.key(i);
    if (key && key.indexOf(lightlabStorageKey) === 0) {
      var name = key.substring(lightlabStorageKey.length);
      if (lightlabKeptName(name)) {
        // Written as text; a corrupt value is the ConfigStore's to report.
        if (name.indexOf("/") > 0) {
          try { FS.mkdirTree(lightlabConfigFolder + "/" + name.substring(0, name.indexOf("/"))); } catch (e) {}
        }
        FS.writeFile(lightlabConfigFolder + "/" + name, storage.getItem(key) || "");
      }
    }
  }
};

Module.lightlabPersistConfig = function() {
  var storage = lightlabStorage();
  if (!storage) return;
  var names;
  try { names = FS.readdir(lightlabConfigFolder); } catch (e) { return; }
  lightlabConfigSubfolders.forEach(function(folder) {
    try {
      FS.readdir(lightlabConfigFolder + "/" + folder).forEach(function(n) { names.push(folder + "/" + n); });
    } catch (e) {}
  });
  names.forEach(function(name) {
    var base = name.substring(name.lastIndexOf("/") + 1);
    if (base === "." || base === ".." || base.indexOf(".tmp") >= 0) return;
    var path = lightlabConfigFolder + "/" + name;
    try {
      if (!FS.isFile(FS.stat(path).mode)) return;
      storage.setItem(lightlabStorageKey + name, FS.readFile(path, {encoding: "utf8"}));
    } catch (e) {
      console.warn("LightLab: could not keep " + name + " in the browser's storage: " + e);
    }
  });
};

// Tests set window.lightlabE2E before the page loads: the program then
// prints what LIGHTLAB_E2E_LOG prints on the desktop (where the exercise's
// editor and Grade button are drawn).
if (typeof window !== "undefined" && window.lightlabE2E) {
  Module.preRun = [].concat(Module.preRun || [], [function() { ENV.LIGHTLAB_E2E_LOG = "1"; }]);
}

Module.lightlabCopyFallback = function(text) {
  var area = document.createElement("textarea");
  area.value = text;
  area.style.position = "fixed";
  area.style.opacity = "0";
  document.body.appendChild(area);
  area.select();
  try { document.execCommand("copy"); } catch (e) {}
  area.remove();
};

Module.lightlabStarted = function() {
  var s = document.getElementById("status");
  if (s) s.remove();
  Module.canvas.focus();
};

// --- the page's own words, in the program's language ------------------------
// The text the page shows or a screen reader reads outside the canvas
// (shell.html's names, the mirror's fixed words, the error below) comes
// from the same catalogs as the canvas's: lightlabTr("English") is the
// program's i18n::tr (web_main.cpp's lightlab_tr) once the program has
// chosen its language. Before that (while the WebAssembly downloads) it is
// the build's table of these words from the same catalogs
// (scripts/page-words.py: lightlabEarlyWords, a script before this one), in
// the language the program will choose, or the English. The extractor
// (scripts/update-translations.sh) reads this file's lightlabTr("...") and
// lightlabTrNoop("...") as messages; the page's words change with View ▸
// Language (Module.lightlabLanguageChanged).
var lightlabProgramSpeaks = false;  // the program has chosen its language

// The language the program will choose, as it will (viewer/viewer_app's
// applyLanguage, core's chooseLanguage): the one kept from View ▸ Language,
// else the first of ?lang= and the browser's languages that a catalog has,
// exactly or by its language part ("es-MX": es, "zh-Hans-CN": zh_CN).
function lightlabEarlyLanguage() {
  var words = typeof lightlabEarlyWords === "undefined" ? {} : lightlabEarlyWords;
  var normalised = function(code) {
    var c = String(code || "").split(/[.@]/)[0].toLowerCase().replace(/-/g, "_");
    return c.indexOf("zh_hans") === 0 ? "zh_cn" : c.indexOf("zh_hant") === 0 ? "zh_tw" : c;
  };
  var wanted = [];
  var storage = lightlabStorage();
  try {
    var kept = storage && JSON.parse(storage.getItem(lightlabStorageKey + "viewer.json") || "{}");
    if (kept && typeof kept.language === "string" && kept.language) wanted.push(kept.language);
  } catch (e) {}
  var lang = new URLSearchParams(window.location.search).get("lang");
  if (lang) wanted.push(lang);
  wanted = wanted.concat(navigator.languages || [navigator.language || ""]);
  var codes = Object.keys(words);
  for (var i = 0; i < wanted.length; ++i) {
    var asked = normalised(wanted[i]);
    if (asked === "en" || asked.indexOf("en_") === 0 || asked === "pseudo") return "";  // the English
    var exact = codes.filter(function(c) { return normalised(c) === asked; })[0];
    if (exact) return exact;
    var part = codes.filter(function(c) { return normalised(c).split("_")[0] === asked.split("_")[0]; })[0];
    if (part) return part;
  }
  return "";
}
var lightlabEarly = lightlabEarlyLanguage();

function lightlabTr(english) {
  if (!lightlabProgramSpeaks || typeof runtimeInitialized === "undefined" || !runtimeInitialized ||
      !Module._lightlab_tr) {
    var early = lightlabEarly && lightlabEarlyWords[lightlabEarly];
    return (early && early[english]) || english;
  }
  var size = Module.lengthBytesUTF8(english) + 1;
  var at = Module._malloc(size);
  Module.stringToUTF8(english, at, size);
  var text = Module.UTF8ToString(Module._lightlab_tr(at));  // read before the English it may point to is freed
  Module._free(at);
  return text;
}
function lightlabTrNoop(english) { return english; }

// shell.html's words: [element, attribute (or "" for its text), English].
// shell.html holds the same English, for the moment before the program runs.
var lightlabPageWords = [
  ["meta[name=description]", "content",
   lightlabTrNoop("LightLab: Phong and Blinn-Phong lighting, live, for teaching computer graphics")],
  // TRANSLATORS: the name a screen reader gives the picture the page draws.
  ["#canvas", "aria-label", lightlabTrNoop("LightLab view")],
  // TRANSLATORS: the name a screen reader gives the region of the page that holds the controls of the panels.
  ["#lightlab-controls", "aria-label", lightlabTrNoop("Controls")],
  ["#status", "", lightlabTrNoop("Loading LightLab…")]
];

function lightlabTranslatePage() {
  lightlabPageWords.forEach(function(w) {
    var el = document.querySelector(w[0]);
    if (!el) return;
    var text = lightlabTr(w[2]);
    if (w[1]) el.setAttribute(w[1], text); else el.textContent = text;
  });
  // (lightlabMirror is made further down, after this runs for "Loading".)
  if (lightlabMirror && lightlabMirror.menubar) lightlabMirror.menubar.setAttribute("aria-label", lightlabTr("Menus"));
}

// Called by the program whenever its language is chosen, at start too
// (platform/web_platform.cpp), after <html lang> follows it.
Module.lightlabLanguageChanged = function() {
  lightlabProgramSpeaks = true;
  lightlabTranslatePage();
};
// While the program downloads: "Loading" and the names in the language it will speak.
if (lightlabEarly) lightlabTranslatePage();

// The program could not start (no WebGL2, most often): said where
// "Loading" was, in the page's language; the console has the program's why.
Module.lightlabFailed = function() {
  var s = document.getElementById("status");
  if (!s) return;
  s.textContent = lightlabTr("LightLab could not start in this browser: it needs WebGL2 (is hardware acceleration " +
                             "or WebGL turned off?). The browser's console says more.");
  s.classList.add("error");
  s.setAttribute("role", "alert");
};

// --- files picked with File ▸ Open -----------------------------------------
// Every picked file goes into one fresh folder, so a .gltf finds the .bin
// and images chosen with it; the main file (a model or a scene, not a
// buffer) is what the viewer opens.
Module.lightlabChosen = [];
var lightlabUploads = 0;
function lightlabMainFile(names) {
  var order = [".gltf", ".glb", ".json", ".png"];
  for (var k = 0; k < order.length; ++k) {
    for (var i = 0; i < names.length; ++i) {
      if (names[i].toLowerCase().endsWith(order[k])) return names[i];
    }
  }
  return names[0];
}
function lightlabOpenFiles(files) {
  if (!files || files.length === 0) return;
  var folder = "/uploads/" + (++lightlabUploads);
  FS.mkdirTree(folder);
  var names = [];
  var pending = files.length;
  Array.prototype.forEach.call(files, function(file) {
    var name = file.name.replace(/\//g, "_");
    names.push(name);
    file.arrayBuffer().then(function(data) {
      FS.writeFile(folder + "/" + name, new Uint8Array(data));
    }).catch(function(e) {
      console.error("LightLab: could not read " + file.name + ": " + e);
    }).finally(function() {
      if (--pending === 0) {
        Module.lightlabChosen.push(folder + "/" + lightlabMainFile(names));
        // No input event announces it: wake the idle viewer so that it opens it now.
        if (Module._lightlab_wake) Module._lightlab_wake();
      }
    });
  });
}
document.getElementById("lightlab-open").addEventListener("change", function(e) {
  lightlabOpenFiles(e.target.files);
});

// --- keys the browser keeps ------------------------------------------------
// The viewer's shortcuts that are also the browser's (save page, open file,
// reload, help, full screen) go to the viewer while the page has the focus.
// Registered before Emscripten's GLFW listeners, which still see the keys.
// Tab is the browser's, to move between the view and the panels' elements
// (WCAG 2.1.1, 2.1.2), except while the program edits text (the exercise
// editor), where it is the editor's; the viewer's Tab (hide the panels)
// is View ▸ Panels here.
var lightlabPointerDownAt = -1e9;
window.addEventListener("mousedown", function() {
  document.body.classList.remove("lightlab-keyboard");
  lightlabPointerDownAt = performance.now();
}, true);
// The focus come to the view by the keyboard (Escape or Tab out of the
// panels' elements, a screen reader's move) gives it the keyboard: the
// arrows then move the light, not the ring of a window that opened
// meanwhile. A click's focus is the click's: ImGui decides where it went.
window.addEventListener("focus", function(e) {
  if (e.target === Module.canvas && performance.now() - lightlabPointerDownAt > 500 &&
      Module._lightlab_keyboard_to_view) {
    Module._lightlab_keyboard_to_view();
  }
}, true);
window.addEventListener("keydown", function(e) {
  var k = e.key;
  var ctrl = e.ctrlKey || e.metaKey;
  if (k === "Tab") {
    document.body.classList.add("lightlab-keyboard");
    if (e.target === Module.canvas && Module.lightlabWantsText) {
      e.preventDefault();
    } else {
      e.stopImmediatePropagation();
      lightlabMenuKey(e);  // Tab out of a menu closes it
    }
    return;
  }
  if ((ctrl && (k === "s" || k === "S" || k === "o" || k === "O" || k === "z" || k === "Z" || k === "y" ||
               k === "e" || k === "E")) ||
      k === "F1" || k === "F5" || k === "F9" || k === "F11" || k === "F12") {
    e.preventDefault();
  }
}, true);

// --- the wheel ---------------------------------------------------------------
// Emscripten 3.1.6's GLFW hands the scroll callback the event's raw deltaY
// (pixels, positive downwards: 100 a notch in Chrome) where GLFW means
// steps, positive upwards (the desktop's 1 a notch). Each wheel event on the
// canvas is replaced here by one whose deltaY is in GLFW's units, so a notch
// zooms 10% and panels scroll a line, as on the desktop.
window.addEventListener("wheel", function(e) {
  if (e.target !== Module.canvas || e.lightlabSteps) return;
  e.stopImmediatePropagation();
  e.preventDefault();
  var perStep = e.deltaMode === 1 ? 3 : e.deltaMode === 2 ? 1 : 100;  // lines, pages, pixels
  var steps = new WheelEvent("wheel", {bubbles: true, cancelable: true, clientX: e.clientX, clientY: e.clientY,
                                       screenX: e.screenX, screenY: e.screenY, shiftKey: e.shiftKey, ctrlKey: e.ctrlKey,
                                       deltaX: -e.deltaX / perStep, deltaY: -e.deltaY / perStep, deltaMode: 0});
  steps.lightlabSteps = true;
  Module.canvas.dispatchEvent(steps);
}, {capture: true, passive: false});

// --- touch: one finger orbits (as the left mouse button), two pinch-zoom ---
// Emscripten's GLFW does not turn touches into the mouse, so they are
// translated here into the mouse events it does read.
(function() {
  var canvas = Module.canvas;
  var pinch = 0;
  var pressed = false;   // a mousedown was sent for the finger now down
  var pressTicket = 0;   // cancels a press still waiting for its frames
  function mouse(type, t) {
    canvas.dispatchEvent(new MouseEvent(type, {bubbles: true, cancelable: true, clientX: t.clientX, clientY: t.clientY,
                                              screenX: t.screenX, screenY: t.screenY, button: 0, buttons: type === "mouseup" ? 0 : 1}));
  }
  function spread(touches) {
    var dx = touches[0].clientX - touches[1].clientX, dy = touches[0].clientY - touches[1].clientY;
    return Math.sqrt(dx * dx + dy * dy);
  }
  function handle(e) {
    if (e.target !== canvas) return;
    e.preventDefault();
    e.stopPropagation();
    var t = e.touches;
    if (e.type === "touchstart") {
      if (t.length === 1) {
        // The pointer jumps to the finger first; the press follows two
        // frames later, once the viewer has seen it there, or the jump
        // would count as the first move of the drag.
        var first = {clientX: t[0].clientX, clientY: t[0].clientY, screenX: t[0].screenX, screenY: t[0].screenY};
        mouse("mousemove", first);
        pressed = false;
        var ticket = ++pressTicket;
        requestAnimationFrame(function() {
          requestAnimationFrame(function() {
            if (ticket === pressTicket) { mouse("mousedown", first); pressed = true; }
          });
        });
      } else if (t.length === 2) {
        ++pressTicket;  // a second finger: a pinch, not a drag
        if (pressed) mouse("mouseup", t[0]);
        pressed = false;
        pinch = spread(t);
      }
    } else if (e.type === "touchmove") {
      if (t.length === 1 && pressed) mouse("mousemove", t[0]);
      else if (t.length === 2) {
        // One wheel step zooms by 10% (viewer/camera_control), so one step
        // per 10% change of the fingers' spread keeps the object under them.
        var now = spread(t);
        var steps = pinch > 0 ? Math.round(Math.log(now / pinch) / Math.log(1.1)) : 0;
        if (steps !== 0) {
          var mid = {clientX: (t[0].clientX + t[1].clientX) / 2, clientY: (t[0].clientY + t[1].clientY) / 2};
          // Emscripten's GLFW reads 100 pixels of deltaY as one step, up (negative) as zooming in.
          canvas.dispatchEvent(new WheelEvent("wheel", {bubbles: true, cancelable: true, clientX: mid.clientX,
                                                       clientY: mid.clientY, deltaY: -100 * steps, deltaMode: 0}));
          pinch *= Math.pow(1.1, steps);
        }
      }
    } else {
      ++pressTicket;
      if (pressed && e.changedTouches.length > 0) mouse("mouseup", e.changedTouches[0]);
      pressed = false;
      pinch = 0;
    }
  }
  ["touchstart", "touchmove", "touchend", "touchcancel"].forEach(function(type) {
    document.addEventListener(type, handle, {capture: true, passive: false});
  });
})();

// --- keeping state ----------------------------------------------------------
// A page is never shut down: settings and the scene are kept when it is
// hidden or left.
function lightlabSaveState() {
  if (Module._lightlab_save_state) {
    try { Module._lightlab_save_state(); } catch (e) { console.warn("LightLab: state not kept: " + e); }
  }
}
window.addEventListener("pagehide", lightlabSaveState);
document.addEventListener("visibilitychange", function() {
  if (document.visibilityState === "hidden") lightlabSaveState();
});
// A new scene link pasted into the address bar: open it.
window.addEventListener("hashchange", function() { window.location.reload(); });

// --- the panels for a screen reader and the keyboard ------------------------
// The program records every control its panels draw (ui/accessible_controls)
// and hands the list here whenever it changes; each becomes a real HTML
// element (a button, a checkbox, a radio group, a range or number input, a
// heading with a disclosure button) laid exactly over the control it stands
// for, transparent, so that Tab reaches it, a screen reader reads its role,
// name and value, and its focus ring is drawn around the control on the
// canvas. Operating an element sends the input back to the program
// (_lightlab_accessible_input), whose widget applies it when next drawn,
// as a click or a drag there would.
var lightlabMirror = {elements: new Map(), groups: new Map(), order: "", menubar: null, menus: new Map()};
// A slider's keys, in the program's own steps (sent as steps, kind 2).
var lightlabSliderSteps = {ArrowRight: 1, ArrowUp: 1, ArrowLeft: -1, ArrowDown: -1, PageUp: 10, PageDown: -10,
                           Home: -1000, End: 1000};

function lightlabMirrorSend(key, kind, value) {
  if (!Module._lightlab_accessible_input) return;
  Module._lightlab_accessible_input(key, kind, value);
  if (Module._lightlab_wake) Module._lightlab_wake();  // an idle viewer draws the frame that applies it
}

// A text field's whole text, as the program's widget takes it (UTF-8).
function lightlabMirrorSendText(key, text) {
  if (!Module._lightlab_accessible_text) return;
  var size = Module.lengthBytesUTF8(text) + 1;
  var at = Module._malloc(size);
  Module.stringToUTF8(text, at, size);
  Module._lightlab_accessible_text(key, at);
  Module._free(at);
  if (Module._lightlab_wake) Module._lightlab_wake();
}

function lightlabMirrorElement(c) {
  var el;
  if (c.r === "section") {
    el = document.createElement("h" + Math.min(6, Math.max(2, c.l || 2)));
    var b = document.createElement("button");
    b.type = "button";
    b.addEventListener("click", function() { lightlabMirrorSend(c.k, 0, 0); });
    el.appendChild(b);
    el.lightlabFocusable = b;
  } else if (c.r === "combo") {
    el = document.createElement("select");
    el.addEventListener("change", function() { lightlabMirrorSend(c.k, 1, el.selectedIndex); });
  } else if (c.r === "textfield") {
    // Typed here, the text goes to the program's field whole; Tab leaves
    // it (no keyboard trap) and Escape goes back to the view.
    el = document.createElement(c.ml ? "textarea" : "input");
    if (!c.ml) el.type = "text";
    el.spellcheck = false;
    el.addEventListener("input", function() { lightlabMirrorSendText(c.k, el.value); });
  } else if (c.r === "heading") {
    el = document.createElement("h" + Math.min(6, Math.max(2, c.l || 2)));
  } else if (c.r === "text") {
    el = document.createElement("p");
    // A notice: announced as it appears, an error at once.
    if (c.g === "alert" || c.g === "status") el.setAttribute("role", c.g);
  } else if (c.r === "menu") {
    // A menu of the bar (or a submenu) opens and closes with a press; opened,
    // its first item takes the focus (WAI-ARIA's menu pattern: lightlabMenuKey).
    el = document.createElement("button");
    el.type = "button";
    el.addEventListener("click", function() {
      if (!el.lightlabControl.c) lightlabMirror.pendingMenu = {name: el.lightlabControl.n, last: false};
      lightlabMirrorSend(c.k, 0, 0);
    });
    el.addEventListener("focus", function() {
      if (lightlabMirror.menubar && lightlabMirror.menubar.contains(el)) {
        lightlabMirror.menubarCurrent = el;
        lightlabRoveMenubar();
      }
    });
  } else if (c.r === "menuitem") {
    // Pressed as a click on it would be.
    el = document.createElement("button");
    el.type = "button";
    el.addEventListener("click", function() { lightlabMirrorSend(c.k, 0, 0); });
  } else if (c.r === "button") {
    el = document.createElement("button");
    el.type = "button";
    // A press of a disabled button is the program's to ignore, as ImGui ignores a click.
    el.addEventListener("click", function() { lightlabMirrorSend(c.k, 0, 0); });
  } else if (c.r === "checkbox" || c.r === "radio") {
    el = document.createElement("input");
    el.type = c.r;
    el.addEventListener("change", function() {
      // The program's state decides: it comes back with the next list.
      lightlabMirrorSend(c.k, 0, 0);
    });
  } else if (c.r === "slider") {
    // step="any": the element holds the scene's exact value (a step grid
    // would round 3 to 3.2); the keys step as the program says, in its own
    // steps (a hundredth of the range, or of α's log scale), so they are
    // sent as steps, and a screen reader's "set value" as a value.
    el = document.createElement("input");
    el.type = "range";
    el.step = "any";
    el.addEventListener("input", function() { lightlabMirrorSend(c.k, 1, Number(el.value)); });
    el.lightlabSteps = lightlabSliderSteps;  // taken by the key listener below
  } else {
    el = document.createElement("input");
    el.type = "number";
    el.step = "any";
    el.addEventListener("change", function() {
      if (el.value !== "" && isFinite(Number(el.value))) lightlabMirrorSend(c.k, 1, Number(el.value));
    });
  }
  el.lightlabFocusable = el.lightlabFocusable || el;
  el.classList.add("lightlab-control");
  return el;
}

function lightlabMirrorUpdate(el, c, scale) {
  var f = el.lightlabFocusable;
  var focused = document.activeElement === f;
  if (c.r === "section") {
    f.textContent = c.n;
    f.setAttribute("aria-expanded", c.c ? "true" : "false");
  } else if (c.r === "button" || c.r === "heading" || c.r === "text") {
    if (f.textContent !== c.n) f.textContent = c.n;
  } else if (c.r === "menu") {
    f.textContent = c.n;
    f.setAttribute("role", "menuitem");
    f.setAttribute("aria-haspopup", "menu");
    f.setAttribute("aria-expanded", c.c ? "true" : "false");
  } else if (c.r === "menuitem") {
    f.textContent = c.n;
    f.setAttribute("role", c.ck ? "menuitemcheckbox" : "menuitem");
    if (c.ck) f.setAttribute("aria-checked", c.c ? "true" : "false"); else f.removeAttribute("aria-checked");
  } else {
    f.setAttribute("aria-label", c.n);
  }
  if (c.r === "textfield") f.readOnly = !!c.ro;  // Show code's shaders: read, selected, copied
  if (c.r === "textfield" && (!focused || c.ro) && f.value !== c.t) f.value = c.t;  // typed text stays while typing
  if (c.r === "combo") {
    var names = c.t.split("\n");
    if (f.lightlabOptions !== c.t) {
      f.lightlabOptions = c.t;
      while (f.options.length) f.remove(0);
      names.forEach(function(n) { f.add(new Option(n)); });
    }
    if (f.selectedIndex !== c.v) f.selectedIndex = c.v;
  }
  if (c.r === "checkbox" || c.r === "radio") f.checked = !!c.c;
  if (c.r === "slider" || c.r === "number") {
    f.min = String(c.min);
    f.max = String(c.max);
    // A field being typed in keeps what is typed until it is committed.
    if (!(focused && c.r === "number")) f.value = String(c.v);
    if (c.r === "slider") f.setAttribute("aria-valuetext", c.t);
  }
  if (c.d) f.setAttribute("aria-description", c.d); else f.removeAttribute("aria-description");
  if (c.x) f.setAttribute("aria-disabled", "true"); else f.removeAttribute("aria-disabled");
  var box = c.r === "section" ? el.lightlabFocusable : el;
  box.style.left = (c.b[0] * scale) + "px";
  box.style.top = (c.b[1] * scale) + "px";
  box.style.width = Math.max(1, (c.b[2] - c.b[0]) * scale) + "px";
  box.style.height = Math.max(1, (c.b[3] - c.b[1]) * scale) + "px";
}

// Makes `parent`'s children `nodes`, in that order, moving those already
// there rather than making them again (a screen reader keeps its place).
// Those that go are removed first, so that the ones that stay keep their
// order and are never moved: moving an element takes the focus from it
// (a student typing in the editor while its status line changes).
// The menu bar is one stop of Tab, the menu last focused in it (a roving
// tabindex, as WAI-ARIA's menubar pattern has it); the arrows move along it.
function lightlabRoveMenubar() {
  var bar = lightlabMirror.menubar;
  if (!bar) return;
  var items = bar.lightlabItems;
  var current = items.indexOf(lightlabMirror.menubarCurrent);
  items.forEach(function(b, i) { b.tabIndex = i === Math.max(0, current) ? 0 : -1; });
}

// A menu asked to open (Enter, Space, the arrows) takes the focus to its
// first or last item once its items are there: the frame after the press.
function lightlabFocusPendingMenu() {
  var p = lightlabMirror.pendingMenu;
  var menu = p && lightlabMirror.menus.get(p.name);
  if (!menu || !menu.lightlabItems.length) return;
  lightlabMirror.pendingMenu = null;
  var items = menu.lightlabItems;
  items[p.last ? items.length - 1 : 0].focus();
}

function lightlabOpenMenu(opener, last) {
  lightlabMirror.pendingMenu = {name: opener.lightlabControl.n, last: last};
  if (opener.lightlabControl.c) {
    lightlabFocusPendingMenu();  // open already
  } else {
    lightlabMirrorSend(opener.lightlabControl.k, 0, 0);
  }
}

// The menu bar's and the menus' keys (WAI-ARIA's menu and menubar pattern):
// ← → along the bar, ↓ ↑ Home End through a menu, ← → from a menu to the
// next one of the bar (or out of a submenu, → into one), Escape closes a
// menu back to its opener, Tab leaves the menus and closes them. Returns
// whether the key was the menus'; Tab is left to the browser.
function lightlabMenuKey(e) {
  var bar = lightlabMirror.menubar;
  var t = e.target;
  var k = e.key;
  var step = function(items, from, by) {
    var n = items.length;
    items[((from + by) % n + n) % n].focus();
  };
  if (bar && bar.contains(t)) {
    var along = bar.lightlabItems;
    var at = along.indexOf(t);
    if (k === "ArrowRight" || k === "ArrowLeft") {
      // With a menu open (or opening: the keys come faster than frames), the next one opens too.
      var opening = lightlabMirror.pendingMenu || along.some(function(b) { return b.lightlabControl.c; });
      step(along, at, k === "ArrowRight" ? 1 : -1);
      if (opening) lightlabOpenMenu(document.activeElement, false);
    } else if (k === "Home" || k === "End") along[k === "Home" ? 0 : along.length - 1].focus();
    else if (k === "ArrowDown" || k === "ArrowUp") lightlabOpenMenu(t, k === "ArrowUp");
    else if (k === "Escape" && t.lightlabControl.c) t.click();  // its menu closes, the focus stays
    else return false;
    return true;
  }
  var menu = t.closest && t.closest("[role=menu]");
  if (!menu) return false;
  var items = menu.lightlabItems;
  var i = items.indexOf(t);
  var opener = menu.lightlabOpener;
  var top = opener;  // the bar's menu this one is in
  while (top && bar && !bar.contains(top)) {
    var outer = top.closest("[role=menu]");
    top = outer && outer.lightlabOpener;
  }
  if (k === "ArrowDown" || k === "ArrowUp") {
    step(items, i, k === "ArrowDown" ? 1 : -1);
  } else if (k === "Home" || k === "End") {
    items[k === "Home" ? 0 : items.length - 1].focus();
  } else if (k === "ArrowRight" && t.lightlabControl && t.lightlabControl.r === "menu") {
    lightlabOpenMenu(t, false);  // into a submenu
  } else if ((k === "ArrowLeft" && opener && opener !== top) || k === "Escape") {
    if (!opener) return false;
    opener.click();  // the press that opened it, again, closes it
    opener.focus();
  } else if ((k === "ArrowRight" || k === "ArrowLeft") && top) {
    var menus = bar.lightlabItems;
    var next = menus[(menus.indexOf(top) + (k === "ArrowRight" ? 1 : menus.length - 1)) % menus.length];
    next.focus();
    lightlabOpenMenu(next, false);  // opening it closes this one, as ImGui's menu bar does
  } else if (k === "Tab" && top) {
    if (top.lightlabControl.c) lightlabMirrorSend(top.lightlabControl.k, 0, 0);
    return false;  // the browser moves the focus on
  } else {
    return false;
  }
  return true;
}

function lightlabSyncChildren(parent, nodes) {
  var keep = new Set(nodes);
  Array.prototype.slice.call(parent.children).forEach(function(c) {
    if (!keep.has(c)) parent.removeChild(c);
  });
  nodes.forEach(function(n, i) {
    if (parent.children[i] !== n) parent.insertBefore(n, parent.children[i] || null);
  });
}

Module.lightlabControls = function(json) {
  var root = document.getElementById("lightlab-controls");
  if (!root) return;
  var controls;
  try { controls = JSON.parse(json); } catch (e) { console.error("LightLab: controls: " + e); return; }
  var scale = Module.canvas.clientWidth / Math.max(1, Module.canvas.width);
  var seen = new Map();
  var order = [];
  var created = [];
  var focused = document.activeElement;
  var focusedMenu = focused && focused.closest && focused.closest("[role=menu]");
  var focusedOpener = focusedMenu && focusedMenu.lightlabOpener;
  controls.forEach(function(c) {
    var id = c.k + ":" + c.r;
    var el = lightlabMirror.elements.get(id);
    if (!el) {
      el = lightlabMirrorElement(c);
      created.push(el);
    }
    seen.set(id, el);
    lightlabMirrorUpdate(el, c, scale);
    // A radio's group and a menu's item's menu by name: a new language
    // renames them, and their elements are named after them.
    order.push(id + (c.r === "radio" || c.r === "menuitem" || c.r === "menu" ? "@" + c.g : ""));
    el.lightlabControl = c;
  });
  lightlabMirror.elements = seen;
  var shape = order.join(",");
  if (shape === lightlabMirror.order) {
    lightlabFocusPendingMenu();
    return;
  }
  // The set or order of controls changed (a section opened, a light added):
  // lay the elements out again in the panels' order, radios of one group
  // in a radio group.
  lightlabMirror.order = shape;
  var nodes = [];
  var groups = new Map();  // name -> {element, radios}, this list's
  var group = null;
  // The menu bar's menus in a menubar; each open menu's items (and its
  // submenus) in a menu of their own after it, named after it.
  var menubar = null, menus = new Map();
  controls.forEach(function(c) {
    var el = seen.get(c.k + ":" + c.r);
    if (c.r === "menu" && !c.g) {
      group = null;
      if (!menubar) {
        menubar = lightlabMirror.menubar || document.createElement("div");
        menubar.setAttribute("role", "menubar");
        // TRANSLATORS: the name a screen reader gives the page's menu bar.
        menubar.setAttribute("aria-label", lightlabTr("Menus"));
        menubar.lightlabItems = [];
        lightlabMirror.menubar = menubar;
        nodes.push(menubar);
      }
      menubar.lightlabItems.push(el);
      el.lightlabMenuName = c.n;
      return;
    }
    if (c.r === "menuitem" || c.r === "menu") {
      group = null;
      var name = c.g || lightlabTr("Menu");
      var menu = menus.get(name);
      if (!menu) {
        menu = (lightlabMirror.menus && lightlabMirror.menus.get(name)) || document.createElement("div");
        menu.setAttribute("role", "menu");
        menu.setAttribute("aria-label", name);
        menu.lightlabItems = [];
        menus.set(name, menu);
        nodes.push(menu);
      }
      menu.lightlabItems.push(el);
      return;
    }
    if (c.r !== "radio") {
      group = null;
      nodes.push(el);
      return;
    }
    if (!group || group.name !== c.g) {
      var element = lightlabMirror.groups.get(c.g) || document.createElement("div");
      element.setAttribute("role", "radiogroup");
      element.setAttribute("aria-label", c.g);
      group = {name: c.g, element: element, radios: []};
      groups.set(c.g, group);
      nodes.push(element);
    }
    el.name = "lightlab-" + c.g;
    group.radios.push(el);
  });
  lightlabMirror.groups = new Map();
  groups.forEach(function(g, name) {
    lightlabSyncChildren(g.element, g.radios);
    lightlabMirror.groups.set(name, g.element);
  });
  if (menubar) {
    lightlabSyncChildren(menubar, menubar.lightlabItems);
    lightlabRoveMenubar();
  }
  // Each menu's opener: a menu of the bar, or a submenu's item in another menu.
  var openers = new Map();
  controls.forEach(function(c) {
    if (c.r === "menu") openers.set(c.n, seen.get(c.k + ":" + c.r));
  });
  menus.forEach(function(menu, name) {
    lightlabSyncChildren(menu, menu.lightlabItems);
    menu.lightlabItems.forEach(function(item) { item.tabIndex = -1; });  // the arrows move through a menu
    menu.lightlabOpener = openers.get(name) || null;
  });
  lightlabMirror.menus = menus;
  lightlabSyncChildren(root, nodes);
  // The focused element went with its menu (an item was pressed): focus the
  // window that item opened (its Close button comes first), or the menu's
  // opener, so that the keyboard never falls back to the page's start.
  if (focused && focused !== document.body && root.contains(focused) === false && focused.lightlabControl) {
    var opened = created.filter(function(el) {
      return el.lightlabControl.cw;  // a window's Close (ui/widgets' windowHeading), in any language
    })[0];
    var next = opened || (focusedOpener && focusedOpener.isConnected ? focusedOpener : Module.canvas);
    next.focus();
  }
  lightlabFocusPendingMenu();
};

// Keys typed in the mirror are the element's (arrows move a range, Space
// presses a button): the viewer's shortcuts must not also see them.
// Escape goes back to the view. Registered before Emscripten's GLFW
// listeners (this file runs first), which therefore never see these keys.
["keydown", "keypress", "keyup"].forEach(function(type) {
  window.addEventListener(type, function(e) {
    var root = document.getElementById("lightlab-controls");
    if (!root || !root.contains(e.target)) return;
    // The viewer's global shortcuts (Ctrl+S, F1, F12...) still reach it.
    if (e.ctrlKey || e.metaKey || /^F\d+$/.test(e.key)) return;
    e.stopImmediatePropagation();
    if (type === "keydown" && lightlabMenuKey(e)) {
      e.preventDefault();  // not the page's scrolling
      return;
    }
    if (type === "keydown" && e.key === "Escape") Module.canvas.focus();
    var steps = e.target.lightlabSteps && e.target.lightlabSteps[e.key];
    if (steps !== undefined) {
      e.preventDefault();  // not the browser's step: the program's
      if (type === "keydown") lightlabMirrorSend(e.target.lightlabControl.k, 2, steps);
    }
  }, true);
});

// What the view shows, in words (core's describeScene, once a change has
// settled): the canvas's description, and announced politely after the
// first (which the page's opening reads anyway).
Module.lightlabDescribeView = function(text) {
  var description = document.getElementById("lightlab-view-description");
  if (!description) return;
  var first = description.textContent === "";
  description.textContent = text;
  var live = document.getElementById("lightlab-live");
  if (live && !first) live.textContent = text;
};
