// The self-check page: the problem's statement, a box per required step, and shadestep's own
// checker (check/ compiled to WebAssembly) marking what is typed, as `shadestep check` does.
"use strict";
(function () {
  const data = JSON.parse(document.getElementById("shadestep-data").textContent);
  const started = performance.now();
  const $ = (id) => document.getElementById(id);
  const components = { vector: ["x", "y", "z"], colour: ["r", "g", "b"] };
  const componentNames = { x: "x component", y: "y component", z: "z component", r: "red", g: "green", b: "blue" };

  function escapeHtml(s) {
    return s.replace(/[&<>"']/g, (c) => ({ "&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;", "'": "&#39;" })[c]);
  }
  function math(tex, display) {
    try {
      return katex.renderToString(tex, { displayMode: display, throwOnError: false, output: "htmlAndMathml" });
    } catch (e) {
      return escapeHtml(tex);
    }
  }
  // Inline Markdown as shadestep writes it: a backslash escape (\$ is a dollar, not math),
  // $math$ (in which \$ and the like belong to the math), **bold**, *italic*, `code`.
  function inline(text) {
    let out = "";
    const re = /\\([\\`*_\[\]<>$|#~&])|\$((?:[^$\\]|\\.)+)\$|\*\*([^*]+)\*\*|\*([^*]+)\*|`([^`]+)`/g;
    let last = 0, m;
    while ((m = re.exec(text))) {
      out += escapeHtml(text.slice(last, m.index));
      if (m[1] !== undefined) out += escapeHtml(m[1]);
      else if (m[2] !== undefined) out += math(m[2], false);
      else if (m[3] !== undefined) out += "<strong>" + inline(m[3]) + "</strong>";
      else if (m[4] !== undefined) out += "<em>" + inline(m[4]) + "</em>";
      else out += "<code>" + escapeHtml(m[5]) + "</code>";
      last = re.lastIndex;
    }
    return out + escapeHtml(text.slice(last));
  }
  // The Markdown shadestep writes (headings, paragraphs, lists, $$ equations, tables) as HTML.
  function markdown(md) {
    const lines = md.split("\n");
    let html = "";
    for (let i = 0; i < lines.length; ) {
      const line = lines[i];
      if (line.trim() === "") { ++i; continue; }
      const heading = /^(#{1,4}) (.*)$/.exec(line);
      if (heading) {
        const level = Math.min(heading[1].length, 3);
        html += "<h" + level + ">" + inline(heading[2]) + "</h" + level + ">";
        ++i;
      } else if (line.trim() === "$$") {
        let tex = "";
        for (++i; i < lines.length && lines[i].trim() !== "$$"; ++i) tex += lines[i] + "\n";
        ++i;
        html += math(tex, true);
      } else if (/^[-*] /.test(line)) {
        html += "<ul>";
        for (; i < lines.length && /^[-*] /.test(lines[i]); ++i) html += "<li>" + inline(lines[i].slice(2)) + "</li>";
        html += "</ul>";
      } else if (line.startsWith("|")) {
        html += "<table>";
        let head = true;
        for (; i < lines.length && lines[i].startsWith("|"); ++i) {
          const cells = lines[i].replace(/^\||\|$/g, "").split("|");
          if (cells.every((c) => /^\s*:?-+:?\s*$/.test(c))) { head = false; continue; }
          const tag = head ? "th" : "td";
          html += "<tr>" + cells.map((c) => "<" + tag + ">" + inline(c.trim()) + "</" + tag + ">").join("") + "</tr>";
        }
        html += "</table>";
      } else if (/^!\[/.test(line)) {
        ++i;  // a link to a file beside a Markdown document: the page has its figure inline
      } else {
        let text = "";
        for (; i < lines.length && lines[i].trim() !== "" && !/^(#|\$\$|\||[-*] )/.test(lines[i]); ++i) text += lines[i] + " ";
        html += "<p>" + inline(text.trim()) + "</p>";
      }
    }
    return html;
  }

  $("statement").innerHTML = markdown(data.statement);
  // (fitEquations, below, sets the statement's display equations to the page's width too.)
  if (data.figure) {
    const figure = document.createElement("figure");
    figure.innerHTML = data.figure.replace(/^<\?xml[^>]*>\s*/, "");
    const svg = figure.querySelector("svg");
    if (svg) { svg.setAttribute("role", "img"); svg.setAttribute("aria-label", data.figure_alt || "The figure of the problem"); }
    const given = $("statement").querySelector("h2");
    $("statement").insertBefore(figure, given);
  }
  // The worked solution is typeset when it is first shown: a page that hides it loads as fast
  // as one without it.
  const solution = $("solution");
  // A display equation wider than the page (a phone's 390 px) is set smaller to fit, down to
  // three fifths of its size, and scrolls sideways only beyond that.
  function fitEquations(root) {
    for (const eq of root.querySelectorAll(".katex-display")) {
      eq.style.fontSize = "";
      const ratio = eq.clientWidth / eq.scrollWidth;
      if (ratio < 1) eq.style.fontSize = Math.max(0.6, Math.floor(ratio * 100) / 100) + "em";
    }
  }
  function showSolution() {
    if (!data.solution) return;
    if (!solution.dataset.typeset) {
      solution.innerHTML = "<h2>Worked solution</h2>" + markdown(data.solution);
      solution.dataset.typeset = "true";
    }
    solution.hidden = false;
    fitEquations(solution);
  }
  let resizing = null;
  window.addEventListener("resize", () => {
    clearTimeout(resizing);
    resizing = setTimeout(() => { if (!solution.hidden) fitEquations(solution); fitEquations($("statement")); }, 100);
  });
  if (data.reveal === "always") showSolution();
  fitEquations($("statement"));

  let steps = [], required = new Set(), words = {}, student = data.student || "";

  // The symbol a step finds: its formula's left-hand side ("\hat{N}_{A}").
  function symbol(step) {
    const eq = step.latex.indexOf(" = ");
    return eq > 0 ? step.latex.slice(0, eq) : "";
  }
  function boxesFor(step) {
    const fieldset = document.createElement("fieldset");
    fieldset.className = "step";
    fieldset.dataset.stepBox = step.id;
    const isRequired = required.has(step.id);
    if (!isRequired) { fieldset.classList.add("optional"); fieldset.hidden = !$("every-step").checked; }
    const sym = symbol(step);
    // The heading: the step in words with its symbol ("Gouraud: intensity at P, I_P"), its id
    // small beside it; the solution's sentence below, its math typeset.
    const heading = words[step.id] ? inline(words[step.id]) + (sym ? ", " + math(sym, false) : "") : (sym ? math(sym, false) : "");
    fieldset.innerHTML = "<legend>" + heading + " <span class=\"id\">" + escapeHtml(step.id) +
      "</span>" + (isRequired ? "" : " (optional)") + "</legend><div class=\"title\">" + inline(step.title) + "</div>";
    const row = document.createElement("div");
    row.className = "boxes";
    const parts = components[step.kind] || [null];
    for (const part of parts) {
      const id = part ? step.id + "." + part : step.id;
      const label = document.createElement("label");
      const input = document.createElement("input");
      input.type = "text";
      input.inputMode = "decimal";
      input.autocomplete = "off";
      input.spellcheck = false;
      input.dataset.step = id;
      input.id = "box-" + id;
      input.setAttribute("aria-label", (words[step.id] || step.id) + (part ? ", " + componentNames[part] : ""));
      label.htmlFor = input.id;
      const name = document.createElement("span");  // of one width, so that stacked boxes line up on a phone
      name.className = "part";
      name.textContent = part ? part : "value";
      label.appendChild(name);
      label.appendChild(input);
      row.appendChild(label);
    }
    fieldset.appendChild(row);
    return fieldset;
  }

  // What a box holds, read as a student writes a number: "−" (U+2212) as "-", "+3.86", ".5",
  // "4." and "04.47" as they mean. {text}: the number as JSON writes it, at the places typed
  // (4.50 stands for what rounds to it, not 4.5); {error}: in words, for the box; {}: blank.
  function readBox(raw) {
    let t = raw.trim().replace(/\u2212/g, "-");
    if (t === "") return {};
    // Where the lecturer says the students write 1,20: one comma, and no point, is the decimal point.
    if (data.decimal_comma && /^[^.,]*,[^.,]*$/.test(t)) t = t.replace(",", ".");
    const m = /^([+-]?)([0-9]*)(?:\.([0-9]*))?(?:[eE]([+-]?[0-9]+))?$/.exec(t);
    if (!m || (m[2] === "" && !m[3])) {
      return { error: data.decimal_comma
        ? "Not a number: type a number such as 4,47, with a comma for the decimals and a minus sign where it is negative."
        : "Not a number: type a number such as 4.47, with a point for the decimals and a minus sign where it is negative." };
    }
    const text = (m[1] === "-" ? "-" : "") + (m[2].replace(/^0+(?=[0-9])/, "") || "0") + (m[3] ? "." + m[3] : "") +
      (m[4] !== undefined ? "e" + m[4] : "");
    if (!isFinite(Number(text))) return { error: "A number too large to be an answer: " + t + "." };
    return { text: text };
  }
  // The boxes' answers, in the derivation's order, of the steps shown: [id, JSON text], and
  // the boxes that hold no number, {box id: words}.
  function readAnswers() {
    const answers = [], errors = {};
    for (const step of steps) {
      const box = document.querySelector("[data-step-box=\"" + CSS.escape(step.id) + "\"]");
      if (!box || box.hidden) continue;  // only what the student can see is marked
      const parts = components[step.kind];
      const ids = parts ? parts.map((p) => step.id + "." + p) : [step.id];
      const read = ids.map((id) => readBox($("box-" + id).value));
      read.forEach((r, k) => { if (r.error) errors[ids[k]] = r.error; });
      if (read.every((r) => r.text === undefined) || read.some((r) => r.error)) continue;
      answers.push([step.id, parts ? "[" + read.map((r) => (r.text === undefined ? "null" : r.text)).join(", ") + "]" : read[0].text]);
    }
    return { answers: answers, errors: errors };
  }
  // The answers file of what is typed, {"student", "answers"}, its numbers as typed.
  function answersText(read) {
    const head = student ? "{\"student\": " + JSON.stringify(student) + ", " : "{";
    return head + "\"answers\": {" + read.answers.map(([id, v]) => JSON.stringify(id) + ": " + v).join(", ") + "}}";
  }
  // What is typed is kept in the browser for the problem's page (a variant's page is its own),
  // until cleared.
  const storeKey = "shadestep:" + data.stem + ":" + (data.student || "");
  function saveTyped() {
    const typedNow = {};
    for (const input of document.querySelectorAll("input[data-step]")) if (input.value !== "") typedNow[input.dataset.step] = input.value;
    try { localStorage.setItem(storeKey, JSON.stringify(typedNow)); } catch (e) { /* storage refused: nothing kept */ }
  }
  function restoreTyped() {
    let kept = null;
    try { kept = JSON.parse(localStorage.getItem(storeKey) || "null"); } catch (e) { kept = null; }
    if (!kept || typeof kept !== "object") return;
    for (const [id, value] of Object.entries(kept)) {
      const input = $("box-" + id);
      if (!input || typeof value !== "string") continue;
      input.value = value;
      const box = input.closest("fieldset");
      if (box && box.classList.contains("optional")) { $("every-step").checked = true; showEveryStep(); }
    }
  }
  function updateDownload() {
    const link = $("download-answers");
    link.href = "data:application/json," + encodeURIComponent(answersText(readAnswers()) + "\n");
    link.download = data.stem + "-answers.json";
  }
  function fill(answers) {
    for (const [id, value] of Object.entries(answers || {})) {
      // A technique's name stands for its result, the last of its steps ("gouraud": gouraud.I_P).
      const step = steps.find((s) => s.id === id) || steps.filter((s) => s.technique === id).pop();
      if (!step) continue;
      const parts = components[step.kind];
      const text = (v) => (v && typeof v === "object" && "written" in v ? v.written : String(v));
      if (parts && Array.isArray(value)) parts.forEach((p, k) => { if (value[k] !== undefined && value[k] !== null) $("box-" + step.id + "." + p).value = text(value[k]); });
      else if (!parts) $("box-" + step.id).value = text(value);
      if (!required.has(step.id)) { $("every-step").checked = true; showEveryStep(); }
    }
  }
  function showEveryStep() {
    for (const f of document.querySelectorAll("fieldset.optional")) f.hidden = !$("every-step").checked;
    clearMarks();  // a verdict may cite a box no longer shown: check again
  }

  function clearMarks() {
    for (const e of document.querySelectorAll("[data-verdict], [data-box-error]")) e.remove();
    for (const input of document.querySelectorAll("input[data-step]")) {
      input.removeAttribute("aria-invalid");
      input.removeAttribute("aria-describedby");
    }
    $("error").textContent = "";
    $("unknown").innerHTML = "";
    $("score").textContent = "";
    $("score").removeAttribute("data-score");
    $("score").removeAttribute("data-max");
  }
  // A wrong value's verdict is a hint; the step's right value is shown by the lecturer's rule
  // (solve --answers): after N checks of that box with it wrong, on request, or never.
  const wrongChecks = {};
  function rightValue(stepId) {
    const step = steps.find((s) => s.id === stepId);
    const sym = step ? symbol(step) : "";
    return step ? "The right value: " + math((sym ? sym + " = " : "") + step.shown, false) + "." : "";
  }
  function offerAnswer(div, stepId) {
    const rule = data.answers || "after:3";
    if (rule === "never" || !steps.some((s) => s.id === stepId)) return;
    const p = document.createElement("p");
    p.className = "answer";
    if (rule === "on-request") {
      const button = document.createElement("button");
      button.type = "button";
      button.className = "secondary";
      button.textContent = "Show the answer";
      button.addEventListener("click", () => { p.innerHTML = rightValue(stepId); });
      p.appendChild(button);
    } else {
      const after = Number(rule.slice(6));
      if (wrongChecks[stepId] < after) {
        const left = after - wrongChecks[stepId];
        p.textContent = "The right value is shown after " + left + " more check" + (left === 1 ? "" : "s") + " with this box wrong.";
      } else {
        p.innerHTML = rightValue(stepId);
      }
    }
    div.appendChild(p);
  }
  const statusWords = { correct: "Correct", "follow-through": "Follow-through", incorrect: "Incorrect", "unknown-step": "Not a step", missing: "Missing" };
  // Links a box to what is said of it, for a screen reader, and marks it wrong when it is.
  function describe(input, id, invalid) {
    const by = (input.getAttribute("aria-describedby") || "").split(" ").filter((x) => x);
    if (!by.includes(id)) by.push(id);
    input.setAttribute("aria-describedby", by.join(" "));
    if (invalid) input.setAttribute("aria-invalid", "true");
  }
  function inputsOf(stepId) {
    return Array.from(document.querySelectorAll("input[data-step]")).filter((i) => i.dataset.step === stepId || i.dataset.step.startsWith(stepId + "."));
  }
  function show(report, boxErrors) {
    clearMarks();
    if (report.error) {
      $("error").textContent = report.error;
      return;
    }
    for (const [boxId, words] of Object.entries(boxErrors || {})) {
      const input = $("box-" + boxId);
      const p = document.createElement("p");
      p.dataset.boxError = boxId;
      p.id = "box-error-" + boxId;
      p.textContent = words;
      input.closest("fieldset").appendChild(p);
      describe(input, p.id, true);
    }
    for (const v of report.verdicts) {
      const div = document.createElement("div");
      div.dataset.verdict = v.id;
      div.dataset.status = v.status;
      const mistakes = v.mistakes ? v.mistakes.map((m) => (typeof m === "string" ? m : m.code)) : v.mistake ? [v.mistake] : [];
      div.dataset.mistake = mistakes.join("+");
      div.innerHTML = "<span class=\"status\">" + escapeHtml(statusWords[v.status] || v.status) + "</span>" +
        (v.required ? " (" + v.credit + " of " + v.marks + ")" : "") + ": <span class=\"message\"></span>";
      const message = div.querySelector(".message");
      message.dataset.message = v.message;  // check's words; $…$ in them typeset
      message.innerHTML = inline(v.message);
      // A follow-through links the earlier boxes it came from.
      const from = (v.used || []).filter((u) => document.getElementById("box-" + u) || document.getElementById("box-" + u + ".x") || document.getElementById("box-" + u + ".r"));
      if (v.status === "follow-through" && from.length) {
        const links = document.createElement("span");
        links.className = "from";
        links.innerHTML = " Worked from: " + from.map((u) => {
          const first = document.getElementById("box-" + u) ? "box-" + u : document.getElementById("box-" + u + ".x") ? "box-" + u + ".x" : "box-" + u + ".r";
          return "<a href=\"#" + escapeHtml(first) + "\">" + inline(words[u] || u) + "</a>";
        }).join(", ") + ".";
        div.appendChild(links);
      }
      div.id = "verdict-" + v.id;
      const box = document.querySelector("[data-step-box=\"" + CSS.escape(v.id) + "\"]");
      if (box && v.status !== "unknown-step") {
        if (v.status === "incorrect" || v.status === "follow-through") {
          wrongChecks[v.id] = (wrongChecks[v.id] || 0) + 1;
          offerAnswer(div, v.id);
        }
        box.appendChild(div);
        for (const input of inputsOf(v.id)) describe(input, div.id, v.status === "incorrect");
      } else $("unknown").appendChild(div);
    }
    const score = $("score");
    score.dataset.score = report.score;
    score.dataset.max = report.max;
    score.textContent = "Score: " + report.score + " of " + report.max;
    if (data.reveal === "after-check") showSolution();
  }
  // After a check, the first box that holds no number, else the score, has the focus.
  function focusAfterCheck() {
    const said = document.querySelector("[data-box-error]");
    (said ? $("box-" + said.dataset.boxError) : $("score")).focus();
  }

  let checker = null;
  function mark(text, boxErrors) {
    show(JSON.parse(checker.ccall("shadestep_mark", "string", ["string", "string"], [text, data.stem + "-answers.json"])), boxErrors);
    if (!document.body.dataset.firstCheckMs) document.body.dataset.firstCheckMs = (performance.now() - started).toFixed(1);
  }

  // Check does nothing until the checker is ready (it is disabled till then), never a reload.
  $("answers").addEventListener("submit", (event) => {
    event.preventDefault();
    if (!checker) return;
    const read = readAnswers();
    mark(answersText(read), read.errors);
    focusAfterCheck();
  });
  $("clear").addEventListener("click", () => {
    for (const input of document.querySelectorAll("input[data-step]")) input.value = "";
    try { localStorage.removeItem(storeKey); } catch (e) { /* nothing kept */ }
    clearMarks();
    updateDownload();
  });
  const unavailable = (why) => {
    const text = "This page cannot mark your answers here: " + why +
      " Open it in a current browser (Firefox, Chrome, Safari or Edge), or check your answers with shadestep check.";
    if ($("loading")) $("loading").textContent = text;
    else $("error").textContent = text;
  };
  if (typeof WebAssembly !== "object") {
    unavailable("this browser runs no WebAssembly, which the checker is written in.");
    document.body.dataset.ready = "true";
    return;
  }
  ShadestepChecker().then((module) => {
    checker = module;
    const loaded = JSON.parse(checker.ccall("shadestep_load", "string", ["string", "string"], [data.problem, data.file]));
    $("loading").remove();
    if (loaded.error) { $("error").textContent = loaded.error; document.body.dataset.ready = "true"; return; }
    steps = loaded.derivation.steps;
    required = new Set(loaded.required);
    words = loaded.words || {};
    const boxes = $("boxes");
    for (const step of steps) boxes.appendChild(boxesFor(step));
    $("every-step").addEventListener("change", showEveryStep);
    $("answers").addEventListener("input", () => { saveTyped(); updateDownload(); });
    const hash = /^#answers=(.*)$/s.exec(location.hash);
    if (!hash) restoreTyped();
    if (hash) {
      // The answers file as it was given, marked as `check` marks that file; its numbers fill the boxes.
      let text = "";
      try { text = decodeURIComponent(hash[1]); } catch (e) { text = hash[1]; }
      try {
        // Each number as it is written in the link ("4.50", not 4.5), where the browser gives
        // a reviver the source text (JSON.parse's context); else its value.
        const given = JSON.parse(text, (key, value, context) =>
          typeof value === "number" && context && typeof context.source === "string" ? { written: context.source } : value);
        if (given && typeof given === "object") {
          if (typeof given.student === "string" && !student) student = given.student;
          fill(given.answers);
        }
      } catch (e) { /* the checker says what is wrong with it */ }
      mark(text);
    }
    updateDownload();
    $("check").disabled = false;
    // The page's signal that it is ready: the checker is loaded and any #answers= is marked.
    // tests/page_check.py waits for it (a MutationObserver), so no timing is guessed.
    document.body.dataset.ready = "true";
  }).catch((e) => {
    unavailable("the checker did not load (" + e + ").");
    document.body.dataset.ready = "true";
  });
})();
