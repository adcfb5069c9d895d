"""The self-check page marks as `shadestep check` does: opens pages in headless Chromium with
the network blocked and compares every verdict, mistake, message and the score with
`shadestep check --format json` on the same answers, and the download link's answers file too.

Usage: page_check.py SHADESTEP SOURCE_DIR WORK_DIR. Exit 77 (skipped) only when Chromium or
the checker compiled to WebAssembly is absent."""
import copy
import fcntl
import html.parser
import json
import os
import select
import shutil
import subprocess
import sys
import time
import urllib.parse

SKIP = 77
shadestep, source, work = (os.path.abspath(a) for a in sys.argv[1:4])
chromium = shutil.which("chromium") or shutil.which("chromium-browser")
if not chromium:
    print("SKIP: no chromium (apt-get install chromium)")
    sys.exit(SKIP)
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
failures = []


def run(*args, cwd=None):
    return subprocess.run([shadestep, *args], capture_output=True, text=True, cwd=cwd)


def fail(what):
    failures.append(what)
    print("FAIL:", what)


probe = run("solve", os.path.join(source, "problems/rogers-surface.json"), "-o", os.path.join(work, "probe.html"))
if probe.returncode == 2 and "needs the checker compiled to WebAssembly" in probe.stderr:
    print("SKIP:", probe.stderr.strip())
    sys.exit(SKIP)
assert probe.returncode == 0, probe.stderr


class Marks(html.parser.HTMLParser):
    """The verdicts, score, error and download link of a page's DOM after it checked."""

    def __init__(self):
        super().__init__()
        self.verdicts, self.score, self.error, self.download, self.first_ms = [], None, "", None, None
        self.box_errors, self.invalid, self.focused, self.values = {}, set(), None, {}
        self._in = None

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "body":
            self.first_ms = a.get("data-first-check-ms")
        if "data-verdict" in a:
            self.verdicts.append({"id": a["data-verdict"], "status": a.get("data-status"),
                                  "mistake": a.get("data-mistake"), "message": None})
        if tag == "span" and a.get("class") == "message":
            self.verdicts[-1]["message"] = a.get("data-message")
        if a.get("id") == "score" and "data-score" in a:
            self.score = (float(a["data-score"]), float(a["data-max"]))
        if a.get("id") == "error":
            self._in = "error"
        if a.get("id") == "download-answers":
            self.download = a.get("href")
        if "data-box-error" in a:
            self._in = ("box", a["data-box-error"])
            self.box_errors[a["data-box-error"]] = ""
        if tag == "input" and "data-step" in a:
            if a.get("aria-invalid") == "true":
                self.invalid.add(a["data-step"])
            self.values[a["data-step"]] = a.get("value")
        if "data-focused" in a:
            self.focused = a.get("id")

    def handle_endtag(self, tag):
        if tag in ("span", "p"):
            self._in = None

    def handle_data(self, data):
        if self._in == "error":
            self.error += data
        elif isinstance(self._in, tuple):
            self.box_errors[self._in[1]] += data


class BrowserError(Exception):
    pass


class Browser:
    """One headless Chromium for the whole test, driven by the DevTools protocol over a pipe: it
    reads commands on its fd 3 and writes replies on its fd 4, each a JSON text ended by a NUL.
    Every call waits at most TIMEOUT seconds of real time; longer is a failure, never a pass."""

    TIMEOUT = 30

    def __init__(self):
        commands_r, self.commands = os.pipe()
        self.replies, replies_w = os.pipe()
        # Above 4, so that putting them at 3 and 4 in the child cannot overwrite one another.
        ends = [fcntl.fcntl(fd, fcntl.F_DUPFD_CLOEXEC, 10) for fd in (commands_r, replies_w)]
        os.close(commands_r)
        os.close(replies_w)

        def at_3_and_4():
            os.dup2(ends[0], 3)
            os.dup2(ends[1], 4)

        self.log = open(os.path.join(work, "chromium.log"), "w")
        self.process = subprocess.Popen(
            [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--host-resolver-rules=MAP * ~NOTFOUND",
             "--remote-debugging-pipe", "--no-first-run", "--user-data-dir=" + os.path.join(work, "profile"),
             "about:blank"],
            stdin=subprocess.DEVNULL, stdout=self.log, stderr=subprocess.STDOUT, pass_fds=(3, 4),
            preexec_fn=at_3_and_4)
        for fd in ends:
            os.close(fd)
        self.next_id, self.buffer, self.events = 0, b"", []

    def _send(self, message):
        data = json.dumps(message).encode() + b"\0"
        while data:
            data = data[os.write(self.commands, data):]

    def _receive(self, deadline, what):
        while b"\0" not in self.buffer:
            left = deadline - time.monotonic()
            if left <= 0 or not select.select([self.replies], [], [], left)[0]:
                raise BrowserError(f"no answer from Chromium in {self.TIMEOUT} s to {what}")
            chunk = os.read(self.replies, 1 << 20)
            if not chunk:
                raise BrowserError(f"Chromium closed its pipe (exit {self.process.poll()}) during {what}; "
                                   f"see {self.log.name}")
            self.buffer += chunk
        message, self.buffer = self.buffer.split(b"\0", 1)
        return json.loads(message)

    def call(self, method, params=None, session=None, what=None):
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params or {}}
        if session:
            message["sessionId"] = session
        self._send(message)
        deadline = time.monotonic() + self.TIMEOUT
        while True:
            reply = self._receive(deadline, what or method)
            if reply.get("id") == self.next_id:
                if "error" in reply:
                    raise BrowserError(f"{what or method}: {reply['error']}")
                return reply["result"]
            if "method" in reply:
                self.events.append(reply)

    def wait_for(self, method, session, what):
        deadline = time.monotonic() + self.TIMEOUT
        while True:
            for k, event in enumerate(self.events):
                if event["method"] == method and event.get("sessionId") == session:
                    del self.events[k]
                    return event
            self.events.append(self._receive(deadline, what))

    def close(self):
        try:
            self.call("Browser.close")
        except (BrowserError, OSError):
            pass
        try:
            self.process.wait(timeout=self.TIMEOUT)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait()
        os.close(self.commands)
        os.close(self.replies)
        self.log.close()


# The page sets <body data-ready="true"> once its checker is loaded and, given #answers=, it
# has marked them: the DOM is read then, however long the WebAssembly took to compile.
WHEN_READY = """new Promise((resolve) => {
  const done = () => document.body.dataset.ready === "true";
  const dom = () => "<!DOCTYPE html>" + document.documentElement.outerHTML;
  if (done()) return resolve(dom());
  new MutationObserver((_, observer) => {
    if (done()) { observer.disconnect(); resolve(dom()); }
  }).observe(document.body, { attributes: true, attributeFilter: ["data-ready"] });
})"""


# axe-core (npm), which scripts/setup puts in .cache/npm: run in the page, its violations.
AXE = os.path.join(source, ".cache", "npm", "node_modules", "axe-core", "axe.min.js")
AXE_RUN = """axe.run(document, {resultTypes: ["violations"]}).then((r) =>
  r.violations.filter((v) => v.impact === "serious" || v.impact === "critical")
    .map((v) => v.id + " (" + v.impact + ", " + v.nodes.length + " nodes): " + v.help))"""


# The DOM after a student's actions, with what a DOM leaves out put in: each box's value as
# its "value", and data-focused on the element with the focus.
DOM_AFTER = """(() => {
  if (document.activeElement) document.activeElement.setAttribute("data-focused", "");
  for (const i of document.querySelectorAll("input[data-step]")) i.setAttribute("value", i.value);
  return "<!DOCTYPE html>" + document.documentElement.outerHTML;
})()"""


def page_dom(page, answers_text, actions=None, axe=None, width=None):
    """The page's DOM, opened in a new tab (#answers= given unless empty), once it is ready;
    with actions (JavaScript run then, as a student's typing and clicks), after them. With axe
    (a list), axe-core's serious and critical violations before and after the actions are
    added to it."""
    url = "file://" + os.path.abspath(page)
    if answers_text:
        url += "#answers=" + urllib.parse.quote(answers_text, safe="")
    name = os.path.basename(page)
    target = browser.call("Target.createTarget", {"url": "about:blank"})["targetId"]
    session = browser.call("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
    try:
        browser.call("Page.enable", session=session)
        if width:  # a phone's screen
            browser.call("Emulation.setDeviceMetricsOverride",
                         {"width": width, "height": 800, "deviceScaleFactor": 1, "mobile": True}, session)
        browser.events.clear()
        navigated = browser.call("Page.navigate", {"url": url}, session, f"opening {name}")
        if navigated.get("errorText"):
            raise BrowserError(f"opening {name}: {navigated['errorText']}")
        browser.wait_for("Page.loadEventFired", session, f"{name} to load")
        evaluate = {"expression": WHEN_READY, "awaitPromise": True, "returnByValue": True}
        result = browser.call("Runtime.evaluate", evaluate, session, f"{name} to load its checker and mark")
        if "exceptionDetails" in result:
            raise BrowserError(f"{name}: {result['exceptionDetails']}")

        def run_js(expression, what):
            r = browser.call("Runtime.evaluate", {"expression": expression, "awaitPromise": True, "returnByValue": True},
                             session, what)
            if "exceptionDetails" in r:
                raise BrowserError(f"{name}: {what}: {r['exceptionDetails']}")
            return r["result"].get("value")

        if axe is not None:
            with open(AXE, encoding="utf-8") as f:
                run_js(f.read() + ";0", "loading axe-core")
            axe.extend(f"{name}, before a check: {v}" for v in run_js(AXE_RUN, "axe-core"))
        if actions:
            run_js(actions, "the student's typing")
            if axe is not None:
                axe.extend(f"{name}, after a check: {v}" for v in run_js(AXE_RUN, "axe-core"))
            return run_js(DOM_AFTER, "the DOM")
        return result["result"]["value"]
    finally:
        browser.call("Target.closeTarget", {"targetId": target})


def open_page(page, answers_text):
    marks = Marks()
    marks.feed(page_dom(page, answers_text))
    return marks


def check(problem, answers_text, name):
    """check --format json --hide-expected on the answers (as the file name the page gives its
    checker): the page's verdicts are hints, the key's values shown by its own rule."""
    with open(os.path.join(work, name), "w") as f:
        f.write(answers_text)
    r = run("check", os.path.abspath(problem), name, "--format", "json", "--hide-expected", cwd=work)
    if r.returncode == 2:
        return {"error": r.stderr.strip()}
    return json.loads(r.stdout)


def expected_marks(report):
    if "error" in report:
        return None
    out = []
    for v in report["verdicts"]:
        mistakes = [m if isinstance(m, str) else m["code"] for m in v["mistakes"]] if "mistakes" in v else (
            [v["mistake"]] if "mistake" in v else [])
        out.append({"id": v["id"], "status": v["status"], "mistake": "+".join(mistakes), "message": v["message"]})
    return out


def compare(label, problem, page, stem, answers):
    text = json.dumps(answers)
    marks = open_page(page, text)
    report = check(problem, text, stem + "-answers.json")
    if "error" in report:
        # check's line is "shadestep: " or the file's name first; the page shows the checker's message.
        if not marks.error or not report["error"].endswith(marks.error.strip()):
            fail(f"{label}: page error {marks.error!r}, check says {report['error']!r}")
    else:
        if marks.verdicts != expected_marks(report):
            fail(f"{label}: verdicts differ\n page:  {marks.verdicts}\n check: {expected_marks(report)}")
        if marks.score != (float(report["score"]), float(report["max"])):
            fail(f"{label}: score {marks.score}, check {report['score']} of {report['max']}")
    # The download link holds the answers typed: marked, they give the same.
    prefix = "data:application/json,"
    if not marks.download or not marks.download.startswith(prefix):
        fail(f"{label}: no answers file in the download link")
        return report
    downloaded = urllib.parse.unquote(marks.download[len(prefix):])
    again = check(problem, downloaded, stem + "-answers.json")
    if "error" in report and "error" in again:
        # The download names each step by its full id ("lighting.I_P" for "lighting"): the
        # pointer may differ, what is wrong may not.
        def wrong(r):
            return r["error"].split(": ", 2)[-1]
        if wrong(again) != wrong(report):
            fail(f"{label}: the downloaded answers are refused differently: {again} and {report}")
    elif again != report:
        fail(f"{label}: the downloaded answers mark differently\n {downloaded}\n {again}\n {report}")
    student = json.loads(downloaded).get("student")
    if answers.get("student") != student and not (student and stem.endswith("-" + student)):
        fail(f"{label}: the downloaded answers' student is {student!r}")
    print(f"ok: {label} ({len(marks.verdicts)} verdicts, first check {marks.first_ms} ms)")
    return report


def number(v):
    return float(eval(v, {"__builtins__": {}})) if isinstance(v, str) else float(v)


def derivation(problem_path):
    r = run("solve", problem_path, "--format", "json")
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)


def cases(problem, page, stem, student):
    with open(problem) as f:
        spec = json.load(f)
    d = derivation(problem)
    values = {s["id"]: s["value"] for s in d["steps"]}
    required = spec.get("checking", {}).get("required") or list(d["results"].keys())
    base = {"student": student} if student else {}
    key = dict(base, answers={i: values.get(i, d["results"].get(i)) for i in required})
    report = compare(f"{stem}: the key", problem, page, stem, key)
    if report and any(v["status"] != "correct" for v in report["verdicts"]):
        fail(f"{stem}: the key is not all correct")

    # The ambient term left out of each final intensity: a named mistake.
    ambient = spec["ambient"] if isinstance(spec["ambient"], list) else [spec["ambient"]] * 3
    ka = spec["material"]["ka"] if isinstance(spec["material"]["ka"], list) else [spec["material"]["ka"]] * 3
    term = [number(a) * number(k) for a, k in zip(ambient, ka)]
    missing = {}
    for t, value in d["results"].items():
        missing[t] = [v - term[c] for c, v in enumerate(value)] if isinstance(value, list) else value - term[0]
    report = compare(f"{stem}: no ambient term", problem, page, stem, dict(base, answers=missing))
    if report and not any("ambient" in (v.get("mistake") or "") or v.get("mistakes") for v in report["verdicts"]):
        fail(f"{stem}: the missing ambient term is not named")

    # Every step worked from a wrong light: the first wrong, the later ones follow through.
    wrong = copy.deepcopy(spec)
    light = wrong["lights"][0]
    place = "direction" if "direction" in light else "position"
    c = light[place][0]
    light[place][0] = f"({c}) + 0.3" if isinstance(c, str) else c + 0.3
    path = os.path.join(work, stem + "-wrong-light.json")
    with open(path, "w") as f:
        json.dump(wrong, f)
    w = derivation(path)
    through = dict(base, answers={s["id"]: s["value"] for s in w["steps"]})
    report = compare(f"{stem}: follow-through", problem, page, stem, through)
    if report and not any(v["status"] == "follow-through" for v in report["verdicts"]):
        fail(f"{stem}: no step followed through")
    # Each follow-through links the boxes of the earlier answers it was worked from.
    dom = page_dom(page, json.dumps(through))
    for v in report["verdicts"] if report and "verdicts" in report else []:
        if v["status"] != "follow-through" or not v.get("used"):
            continue
        start = dom.find(f'data-verdict="{v["id"]}"')
        verdict = dom[start:dom.find("</div>", start)]
        for u in v["used"]:
            if f'href="#box-{u}' not in verdict:
                fail(f"{stem}: the follow-through at {v['id']} does not link the box of {u}")
                break

    # Typed into the boxes and checked, as a student does: a box that holds no number is said
    # on its own and the rest are marked, as check marks the answers without it; a student's
    # forms of a number (U+2212, "+", ".5", "4.") are read as they mean.
    first = required[0]
    kinds = {s["id"]: s["kind"] for s in d["steps"]}
    # A technique's name stands for its result, its last step ("flat": flat.I_P).
    step_of = {i: i if i in kinds else [s["id"] for s in d["steps"] if s["technique"] == i][-1] for i in required}
    boxes = {}  # box id -> text typed: the key to 4 places
    for r in required:
        v, i = key["answers"][r], step_of[r]
        if isinstance(v, list):
            for part, x in zip(("r", "g", "b") if kinds.get(i) == "colour" else ("x", "y", "z"), v):
                boxes[f"{i}.{part}"] = f"{x:.4f}"
        else:
            boxes[i] = f"{v:.4f}"
    forms = dict(boxes)
    for box, text in forms.items():
        if text.startswith("-"):
            forms[box] = "\u2212" + text[1:]                         # the minus sign
        elif text.startswith("0."):
            forms[box] = text[1:]                                     # ".5"
        else:
            forms[box] = "+" + text                                   # "+3.86"
    bad_box = next(b for b in boxes if b == step_of[first] or b.startswith(step_of[first] + "."))
    for label, typed_boxes, dropped in (("typed in its own forms", forms, None),
                                        ("a box that is no number beside good ones", dict(boxes, **{bad_box: "4.4.1"}), first),
                                        ("a number too large", dict(boxes, **{bad_box: "1e400"}), first)):
        fill = "".join(f"document.getElementById({json.dumps('box-' + b)}).value = {json.dumps(t)};"
                       for b, t in typed_boxes.items())
        dom = page_dom(page, "", fill + 'document.getElementById("answers").dispatchEvent(new Event("input"));'
                       'document.getElementById("check").click(); 0')
        marks = Marks()
        marks.feed(dom)
        answers = {i: key["answers"][i] for i in required if i != dropped}
        want = check(problem, json.dumps(dict(base, answers=answers)), stem + "-answers.json")
        # The page shows each verdict at its box, in the order of the boxes.
        if sorted(marks.verdicts, key=lambda v: v["id"]) != sorted(expected_marks(want), key=lambda v: v["id"]):
            fail(f"{stem}: {label}: verdicts differ\n page:  {marks.verdicts}\n check: {expected_marks(want)}")
        said = marks.box_errors.get(bad_box, "")
        if dropped and not said.startswith("Not a number: type a number such as 4.47" if "4.4.1" in
                                           typed_boxes[bad_box] else "A number too large to be an answer: 1e400"):
            fail(f"{stem}: {label}: the box says {said!r}")
        if not dropped and marks.box_errors:
            fail(f"{stem}: {label}: boxes refused: {marks.box_errors}")
        if dropped and (marks.invalid != {bad_box} or marks.focused != "box-" + bad_box):
            fail(f"{stem}: {label}: aria-invalid on {marks.invalid}, focus on {marks.focused}")
    print(f"ok: {stem}: typed boxes")


def main():
    problems = [os.path.join(source, "problems", p) for p in ("rogers-surface.json", "cyan-lacquer-at-a-point.json")]
    for problem in problems:
        stem = os.path.splitext(os.path.basename(problem))[0]
        page = os.path.join(work, stem + ".html")
        r = run("solve", problem, "--format", "page", "-o", page)
        assert r.returncode == 0, r.stderr
        size = os.path.getsize(page)
        if size >= 4 * 1024 * 1024:
            fail(f"{stem}: the page is {size} bytes, not under 4 MB")
        cases(problem, page, stem, None)

    # A statement's $…$ is typeset by KaTeX; a dollar that opens no math, and \$, print as dollars.
    page = os.path.join(work, "statement-math.html")
    r = run("solve", os.path.join(source, "tests/latex/statement-math.json"), "--format", "page", "-o", page)
    assert r.returncode == 0, r.stderr
    dom = page_dom(page, "")
    start = dom.find('<div id="statement"')
    statement = dom[start:dom.find("Hand in", start)] if start >= 0 else ""  # the statement, not what to hand in
    typeset = statement.count('class="katex"')
    if typeset != 14:
        fail(f"statement-math: {typeset} math spans typeset in the statement, not 14")
    if "The lamp costs $5 and the bulb $10, a $ sign alone, 50% of it_all &amp; #1, and " not in statement:
        fail("statement-math: the statement's dollars and escaped characters do not print as themselves")
    print("ok: statement-math")

    variants = os.path.join(work, "variants")
    r = run("vary", os.path.join(source, "examples/vary/rogers-surface.json"), "--roster",
            os.path.join(source, "examples/vary/roster.csv"), "--out-dir", variants)
    assert r.returncode == 0, r.stderr
    names = sorted(os.listdir(variants))[:2]
    pages = os.path.join(work, "pages")
    r = run("solve", *[os.path.join(variants, n) for n in names], "--format", "page", "--out-dir", pages)
    assert r.returncode == 0, r.stderr
    for n in names:
        stem = os.path.splitext(n)[0]
        with open(os.path.join(variants, n)) as f:
            student = json.load(f)["variant"]["student"]
        page = os.path.join(pages, stem + ".html")
        if not os.path.exists(page):
            fail(f"no page {page}")
            continue
        cases(os.path.join(variants, n), page, stem, student)

    # Hints before answers: a wrong value's verdict gives no value of the key; the right value
    # is shown after 3 checks with the box wrong (the default), on request, or never.
    rogers = os.path.join(source, "problems/rogers-surface.json")
    key_flat = next(s["shown"] for s in derivation(rogers)["steps"] if s["id"] == "flat.I_P")
    wrong = ('document.getElementById("box-flat.I_P").value = "3.71";'  # the ambient term left out
             'document.getElementById("answers").dispatchEvent(new Event("input"));')
    click = 'document.getElementById("check").click();'
    for rule, checks, shown in (("after:3", 1, False), ("after:3", 3, True), ("never", 5, False),
                                ("on-request", 1, True)):
        page = os.path.join(work, f"answers-{rule.replace(':', '-')}.html")
        r = run("solve", rogers, "-o", page, "--answers", rule)
        assert r.returncode == 0, r.stderr
        extra = 'document.querySelector(".answer button").click();' if rule == "on-request" else ""
        dom = page_dom(page, "", 'document.getElementById("clear").click();' + wrong + click * checks + extra + "0")
        start = dom.find('data-verdict="flat.I_P"')
        verdict = dom[start:dom.find("</fieldset>", start)]
        has = "The right value:" in verdict and key_flat in verdict
        if start < 0 or has != shown or ("Expected" in verdict) or ("the right value is" in verdict):
            fail(f"--answers {rule}, {checks} checks: the right value {'shown' if has else 'not shown'}: {verdict[:600]}")
        print(f"ok: --answers {rule} after {checks} checks")
    r = run("solve", rogers, "--answers", "after:0", "-o", os.path.join(work, "x.html"))
    if r.returncode != 2 or "--answers: expected never, on-request or after:N" not in r.stderr:
        fail(f"--answers after:0: {r.returncode} {r.stderr!r}")

    # --decimal-comma: "3,86" is 3.86; without it, a comma in a box is no number there.
    for comma, expect in ((True, "correct"), (False, None)):
        page = os.path.join(work, f"comma-{comma}.html")
        r = run("solve", rogers, "-o", page, *(["--decimal-comma"] if comma else []))
        assert r.returncode == 0, r.stderr
        marks = Marks()
        marks.feed(page_dom(page, "", 'document.getElementById("clear").click();'
                                      'document.getElementById("box-flat.I_P").value = "3,86";' + click + "0"))
        got = next((v["status"] for v in marks.verdicts if v["id"] == "flat.I_P"), None)
        if expect and got != expect or not expect and not marks.box_errors.get("flat.I_P", "").startswith("Not a number"):
            fail(f"--decimal-comma {comma}: 3,86 is {got}, the box says {marks.box_errors}")
    print("ok: --decimal-comma")

    # What is typed is kept on a reload (per page), until "Clear my answers".
    rogers_page = os.path.join(work, "rogers-surface.html")
    typing = ('document.getElementById("box-flat.I_P").value = "3.86";'
              'document.getElementById("answers").dispatchEvent(new Event("input")); 0')
    page_dom(rogers_page, "", typing)
    again = Marks()
    again.feed(page_dom(rogers_page, "", "0"))
    if again.values.get("flat.I_P") != "3.86":
        fail(f"a reload: the boxes hold {again.values}")
    cleared = Marks()
    page_dom(rogers_page, "", 'document.getElementById("clear").click(); 0')
    cleared.feed(page_dom(rogers_page, "", "0"))
    if any(cleared.values.values()):
        fail(f"after Clear my answers, a reload: the boxes hold {cleared.values}")
    print("ok: a reload keeps what was typed, Clear forgets it")

    # A link's numbers fill the boxes as written: 3.860 keeps its places.
    linked = Marks()
    linked.feed(page_dom(rogers_page, '{"answers": {"flat": 3.860, "phong": 4.49}}', "0"))
    if (linked.values.get("flat.I_P"), linked.values.get("phong.I_P")) != ("3.860", "4.49"):
        fail(f"#answers= fills the boxes with {linked.values}")

    # Accessibility: axe-core finds no serious or critical violation before or after a check,
    # on Rogers' page, a colour problem's, a scan-line problem's and a variant's.
    if not os.path.exists(AXE):
        fail(f"no axe-core at {AXE}: scripts/setup installs it (npm)")
    else:
        found = []
        check_all = ('for (const i of document.querySelectorAll("input[data-step]")) i.value = "1";'
                     'document.getElementById("check").click(); 0')
        for name in ("cyan-lacquer-colour.json", "rogers-scanlines.json"):
            page = os.path.join(work, name.replace(".json", ".html"))
            r = run("solve", os.path.join(source, "problems", name), "-o", page)
            assert r.returncode == 0, r.stderr
        variant_page = os.path.join(pages, sorted(os.listdir(pages))[0])
        for page in (rogers_page, os.path.join(work, "cyan-lacquer-colour.html"),
                     os.path.join(work, "rogers-scanlines.html"), variant_page):
            page_dom(page, "", check_all, axe=found)
        for v in found:
            fail(f"axe-core: {v}")
        print(f"ok: axe-core, 4 pages before and after a check ({len(found)} serious or critical violations)")

    # The worked solution: not in a page by default, shown after a check or at once when asked.
    rogers = os.path.join(source, "problems/rogers-surface.json")
    key_text = json.dumps({"answers": {"flat": 3.86}})
    for reveal, before, after in (("never", False, False), ("after-check", False, True), ("always", True, True)):
        page = os.path.join(work, f"reveal-{reveal}.html")
        r = run("solve", rogers, "-o", page, "--reveal", reveal)
        assert r.returncode == 0, r.stderr
        with open(page, encoding="utf-8") as f:
            text = f.read()
        if (reveal == "never") != ('"solution":""' in text):
            fail(f"--reveal {reveal}: the worked solution is {'in' if reveal == 'never' else 'not in'} the page")
        for answers, shown in (("", before), (key_text, after)):
            dom = page_dom(page, answers)
            start = dom.find('<section id="solution"')
            tag = dom[start:dom.find(">", start)]
            visible = start >= 0 and "hidden" not in tag and "Worked solution</h2>" in dom[start:]
            section = dom[start:dom.find("</section>", start)]
            if not shown and "katex" in section:  # typeset only when first shown
                fail(f"--reveal {reveal}: the hidden solution is typeset {'after' if answers else 'before'} a check")
            if visible != shown:
                fail(f"--reveal {reveal}: the solution is {'shown' if visible else 'hidden'} {'after' if answers else 'before'} a check")
        print(f"ok: --reveal {reveal}")

    # On a phone (390 px), the worked solution's display equations are set to fit.
    page = os.path.join(work, "reveal-always.html")
    count = ('(() => { const all = Array.from(document.querySelectorAll("#solution .katex-display"));'
             ' const wide = all.filter((e) => e.scrollWidth > e.clientWidth + 1).length;'
             ' document.body.dataset.equations = all.length + " " + wide; return 0; })()')
    dom = page_dom(page, "", count, width=390)
    marker = 'data-equations="'
    at = dom.find(marker)
    shown, wide = (int(x) for x in dom[at + len(marker):dom.find('"', at + len(marker))].split()) if at >= 0 else (0, -1)
    # Without it, 35 of Rogers' 39 scrolled; set at three fifths of their size at least, 9 still
    # do, each by at most a sixth (the vectors written out with every component): at most a
    # quarter may.
    if shown < 20 or wide * 4 > shown:
        fail(f"at 390 px, {wide} of the solution's {shown} display equations scroll sideways")
    print(f"ok: at 390 px, {wide} of the solution's {shown} display equations scroll sideways")


browser = Browser()
try:
    main()
except BrowserError as e:
    fail(f"{e} (the test stops there)")
finally:
    browser.close()
if failures:
    print(f"{len(failures)} failures")
    sys.exit(1)
print("all pages mark as check does")
