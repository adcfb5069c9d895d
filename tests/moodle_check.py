#!/usr/bin/env python3
"""Checks of `shadestep solve --format moodle`, the Moodle XML question bank.

Usage:
  moodle_check.py bank BINARY PROBLEM.json      one problem's bank against `shadestep check`
  moodle_check.py variants BINARY TEMPLATE N    N variants of a template (`shadestep vary`), each so
  moodle_check.py set BINARY PROBLEM.json...    several problems: one category and question each
  moodle_check.py hostile BINARY                names and text that Cloze, HTML and XML would take

The Cloze parser below is written from Moodle's documentation of the Embedded Answers (Cloze)
question type and the parser in Moodle's question/type/multianswer/questiontype.php: a
sub-question is {MARKS:NUMERICAL:answer~answer…}, each answer `=` (100 %) or `%P%` then
`value:tolerance`, then optionally `#feedback`; the feedback ends at the first ~ or } that
has no \\ before it; Moodle then decodes character references in it (html_entity_decode)
and turns \\} into } and \\# into #.

What Moodle 4.5 then accepts for an answer (moodle_interval below) is written from its code:
the Cloze parser keeps value and tolerance as written; qtype_numerical::save_question_options
turns each into a PHP float (apply_unit), which the database's text column takes as PHP prints
a float, to 14 significant digits (precision = 14); qtype_numerical_answer::get_tolerance_interval
(nominal) gives [A - t, A + t] with t = |T| + 1e-14 * max(1, |A|), and
qtype_numerical_question::get_matching_answer gives the first answer whose interval holds the
number (within_tolerance).
"""
import html
import json
import math
import os
import re
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "reference"))

NUMBER = r"-?(?:[0-9]+[.,]?[0-9]*|[.,][0-9]+)(?:[eE][-+]?[0-9]+)?"  # Moodle's NUMBER_REGEX


def fail(msg):
    sys.exit("FAIL: " + msg)


def run(args, ok=(0,)):
    p = subprocess.run(args, capture_output=True, text=True)
    if p.returncode not in ok:
        fail(f"{' '.join(args)} exited {p.returncode}: {p.stderr.strip()}")
    return p.stdout


def php_float(x):
    """A float as Moodle's database keeps it: PHP prints it to 14 significant digits."""
    return float("%.14G" % x)


def moodle_interval(value, tol):
    """What Moodle accepts for an answer written value:tol (get_tolerance_interval, nominal)."""
    a, t = php_float(value), abs(php_float(tol))
    t = t + 1e-14 * max(1.0, abs(a))
    return a - t, a + t


def significant(text):
    """The significant digits of a written number: 0.007500001 has 7."""
    digits = re.sub(r"[eE].*$", "", text).replace("-", "").replace(".", "").replace(",", "")
    return len(digits.strip("0"))


def parse_cloze(text):
    """The text with each sub-question replaced by {#N}, and the sub-questions."""
    subs, out, i = [], "", 0
    start = re.compile(r"\{([0-9]*):(NUMERICAL|NM):")
    while i < len(text):
        c = text[i]
        if c != "{":
            out += c
            i += 1
            continue
        m = start.match(text, i)
        if not m:
            fail(f"a {{ that opens no sub-question at {i}: {text[i:i+40]!r}")
        i = m.end()
        answers = []
        while True:
            a = re.compile(r"(=|%(-?[0-9]+)%)?(" + NUMBER + r")(?::(" + NUMBER + r"))?").match(text, i)
            if not a:
                fail(f"a NUMERICAL answer that does not parse at {i}: {text[i:i+40]!r}")
            percent = 100 if a.group(1) == "=" else int(a.group(2) or 0)
            value, tol = float(a.group(3).replace(",", ".")), float((a.group(4) or "0").replace(",", "."))
            i = a.end()
            feedback = ""
            if i < len(text) and text[i] == "#":
                j = i + 1
                while j < len(text) and not (text[j] in "~}" and text[j - 1] != "\\"):
                    j += 1
                raw = text[i + 1:j]
                feedback = html.unescape(raw).replace("\\}", "}").replace("\\#", "#")
                i = j
            lo, hi = moodle_interval(value, tol)
            answers.append({"percent": percent, "value": value, "tol": tol, "feedback": feedback,
                            "written": (a.group(3), a.group(4) or "0"), "lo": lo, "hi": hi})
            if i >= len(text):
                fail("a sub-question that never closes")
            if text[i] == "~":
                i += 1
                continue
            if text[i] != "}":
                fail(f"junk after an answer at {i}: {text[i:i+40]!r}")
            i += 1
            break
        subs.append({"marks": int(m.group(1) or 1), "answers": answers})
        out += "{#%d}" % len(subs)
    return out, subs


def displayed(feedback_html):
    """Stored feedback HTML as the student reads it, math as $…$ (as check's JSON writes it)."""
    text = re.sub(r"\\\((.*?)\\\)", lambda m: "$" + m.group(1) + "$", feedback_html, flags=re.S)
    return html.unescape(text)


def load_bank(binary, problems, workdir):
    out = os.path.join(workdir, "bank.xml")
    run([binary, "solve", *problems, "--format", "moodle", "-o", out])
    run(["xmllint", "--noout", out])
    root = ET.parse(out).getroot()
    if root.tag != "quiz":
        fail("the root is not <quiz>")
    bank = []
    category = None
    for q in root:
        if q.get("type") == "category":
            category = q.find("category/text").text
            continue
        if q.get("type") != "cloze":
            fail(f"a question of type {q.get('type')}")
        text = q.find("questiontext/text").text
        template, subs = parse_cloze(text)
        if re.search(r"\{#", template.replace("{#%d}" % 0, "")) and "{#" in re.sub(r"\{#\d+\}", "", template):
            fail("a {# in the text that is no sub-question")
        files = q.findall("questiontext/file")
        bank.append({"category": category, "name": q.find("name/text").text, "text": text, "template": template,
                     "subs": subs, "files": files, "feedback": q.find("generalfeedback/text").text})
    return bank


def close(a, b):
    return abs(a - b) <= 1e-9 * max(1.0, abs(a), abs(b))


def check_math(fragment, what):
    """Every \\( has its \\), every \\[ its \\]."""
    for open_, shut in (("\\(", "\\)"), ("\\[", "\\]")):
        if fragment.count(open_) != fragment.count(shut):
            fail(f"{what}: unbalanced {open_} {shut}")


def check_bank(binary, problem, workdir):
    bank = load_bank(binary, [problem], workdir)
    if len(bank) != 1:
        fail(f"{len(bank)} questions for one problem")
    q = bank[0]
    stem = os.path.splitext(os.path.basename(problem))[0]
    spec = json.load(open(problem))
    if re.match(r"<p>Variant:", q["text"]):
        fail("a plain problem's text begins with a Variant line")
    print(check_question(binary, problem, q, workdir, "$course$/top/" + stem, spec["title"]))


def check_variants(binary, template, count, workdir):
    """Each variant's question: its category the template's, its text first naming it, and
    every box graded as check grades the variant."""
    out = os.path.join(workdir, "variants")
    run([binary, "vary", template, "--count", str(count), "--out-dir", out])
    stem = os.path.splitext(os.path.basename(template))[0]
    files = sorted(os.path.join(out, f) for f in os.listdir(out) if f.endswith(".json"))
    if len(files) != count:
        fail(f"{len(files)} variants, expected {count}")
    agree = total = 0
    for path in files:
        spec = json.load(open(path))
        q = load_bank(binary, [path], workdir)[0]
        first = re.match(r"<p>(.*?)</p>", q["text"], re.S)
        line = html.unescape(re.sub(r"<[^>]*>", "", first.group(1))) if first else None
        expected = f"Variant: {spec['variant']['student']} \u00b7 template: {stem}"
        if line != expected:
            fail(f"{path}: the question text begins {line!r}, expected {expected!r}")
        summary = check_question(binary, path, q, workdir, "$course$/top/" + stem,
                                 f"{spec['title']} ({spec['variant']['student']})")
        print(summary)
        n = re.search(r"(\d+) of (\d+) boxes", summary)
        agree, total = agree + int(n.group(1)), total + int(n.group(2))
    print(f"{count} variants: {agree} of {total} boxes grade every number as check does")


def verdicts_of(binary, problem, workdir, probes):
    """check's verdict on each (step, value) of probes, that step handed in alone: one
    submission each, all marked by one `check` into a gradebook with a JSON report each (as
    check alone writes it), not a process a number."""
    if not probes:
        return []
    folder = tempfile.mkdtemp(dir=workdir)
    submissions, reports = os.path.join(folder, "in"), os.path.join(folder, "out")
    os.mkdir(submissions)
    for i, (step, value) in enumerate(probes):
        with open(os.path.join(submissions, f"p{i:06d}.json"), "w") as fh:
            json.dump({"student": f"p{i:06d}", "answers": {step: value}}, fh)
    run([binary, "check", problem, submissions, "--gradebook", os.path.join(folder, "grades.csv"),
         "--out-dir", reports, "--format", "json"], ok=(0, 1))
    verdicts = []
    for i, (step, _) in enumerate(probes):
        with open(os.path.join(reports, f"p{i:06d}.json")) as fh:
            verdicts.append(next(v for v in json.load(fh)["verdicts"] if v["id"] == step))
    return verdicts


def first_match(sub, x):
    """The answer Moodle gives x: the first whose interval holds it (get_matching_answer)."""
    return next((a for a in sub["answers"] if a["lo"] <= x <= a["hi"]), None)


def samples(sub, ends, accepted):
    """Numbers across each answer of a box, just inside and just outside its ends and each of
    the checker's ends (1e-9 of their size away), and the accepted range's own ends. Not the
    written ends themselves, nor numbers within 1e-11 of them: each is rounded outward, at most
    1e-12 of its size, and in that sliver the rounding decides (the right answer's holds all
    the checker accepts, which check_question tests apart)."""
    written = [x for a in sub["answers"] for x in (a["lo"], a["hi"])]
    points = set(ends)
    for a in sub["answers"]:
        points.update(a["lo"] + t * (a["hi"] - a["lo"]) for t in (0.1, 0.5, 0.9))
    near = set()
    for x in points | set(written):
        e = 1e-9 * max(1.0, abs(x))
        near.update((x - e, x + e))

    def clear(x):
        return all(abs(x - w) > 1e-11 * max(1.0, abs(w)) for w in written)
    kept = {x for x in points | near if clear(x)} | set(accepted)
    return sorted(x for x in kept if abs(x) <= 1e9 and math.isfinite(x))


def check_question(binary, problem, q, workdir, category, name):
    if q["category"] != category:
        fail(f"category {q['category']!r}")
    if html.unescape(q["name"]) != name:
        fail(f"name {q['name']!r}")
    check_math(q["text"], "question text")
    check_math(q["feedback"], "general feedback")
    if "\\[" not in q["feedback"]:
        fail("the general feedback has no display equation")
    spec = json.load(open(problem))
    single = "normal" in spec.get("point", {})
    if single != (not q["files"]):
        fail("a figure where there is none, or none where there is one")
    for f in q["files"]:
        import base64
        svg = os.path.join(workdir, "figure.svg")
        open(svg, "wb").write(base64.b64decode(f.text))
        run(["xmllint", "--noout", svg])
        if f.get("name") != "figure.svg" or "@@PLUGINFILE@@/figure.svg" not in q["text"]:
            fail("the figure is not the file the text shows")

    # What the checker accepts: every required step, missing, with its accepted range.
    empty = os.path.join(workdir, "empty.json")
    json.dump({"answers": {}}, open(empty, "w"))
    report = json.loads(run([binary, "check", problem, empty, "--format", "json"], ok=(0, 1)))
    required = [v for v in report["verdicts"] if v["status"] == "missing"]
    boxes = []  # (id, component, sub-question)
    repeats = 0  # boxes with a mistake in more than one answer
    subs = iter(q["subs"])
    for v in required:
        lo, hi = v["accepted"]
        lo, hi = (lo, hi) if isinstance(lo, list) else ([lo], [hi])
        for k in range(len(lo)):
            sub = next(subs, None)
            if sub is None:
                fail(f"no box for {v['id']}[{k}]")
            right = sub["answers"][0]
            # Moodle's interval, as it stores and compares, holds the checker's range and
            # barely more; each number written has at most the 14 digits Moodle keeps.
            size = max(1.0, abs(lo[k]), abs(hi[k]))
            if right["percent"] != 100 or not (right["lo"] <= lo[k] and hi[k] <= right["hi"]) or \
                    lo[k] - right["lo"] > 1e-11 * size or right["hi"] - hi[k] > 1e-11 * size:
                fail(f"{v['id']}[{k}]: Moodle accepts [{right['lo']!r}, {right['hi']!r}], "
                     f"the checker [{lo[k]!r}, {hi[k]!r}]")
            for a in sub["answers"]:
                if max(significant(t) for t in a["written"]) > 14:
                    fail(f"{v['id']}[{k}]: {':'.join(a['written'])} has more digits than Moodle keeps")
            if any(a["percent"] != 0 for a in sub["answers"][1:]):
                fail(f"{v['id']}[{k}]: a wrong answer with marks")
            # A mistake in more than one answer only where check's choice interleaves it with
            # another's: then over stretches apart, each between another mistake's.
            by_message = {}
            for a in sub["answers"][1:]:
                by_message.setdefault(a["feedback"], []).append(a)
            for these in by_message.values():
                spans = sorted((a["lo"], a["hi"]) for a in these)
                if any(l1 <= h0 for (_, h0), (l1, _) in zip(spans, spans[1:])):
                    fail(f"{v['id']}[{k}]: a mistake in two answers that meet")
            repeats += len(by_message) != len(sub["answers"]) - 1
            if any(abs(x) > 1e9 for a in sub["answers"] for x in (a["lo"], a["hi"])):
                fail(f"{v['id']}[{k}]: an answer beyond 1e9")
            boxes.append((v, k, sub))
    if next(subs, None) is not None:
        fail("more boxes than required steps")
    check_labels(binary, problem, q, required)

    # Marks: each step's boxes together in proportion to its checking weight.
    per_step = {}
    for v, k, sub in boxes:
        per_step.setdefault(v["id"], [v["marks"], 0])[1] += sub["marks"]
    ratios = {round(box / marks, 9) for marks, box in per_step.values() if marks > 0}
    if len(ratios) > 1:
        fail(f"marks not in proportion to the weights: {per_step}")

    # Each mistake, as the independent reference works it: the checker's verdict on its value.
    import shading_reference
    out = json.loads(run([sys.executable, os.path.join(HERE, "reference", "mistakes_batch.py"),
                          ",".join(shading_reference.MISTAKES), problem]))[problem]
    said = {}  # (id, mistake) -> (value, message)
    values = {}  # id -> the mistakes' values, components
    worked_out = []  # (mistake, the step's verdict on nothing, value, components)
    for mistake, worked in out.items():
        for v in required:
            value = worked["steps"].get(v["id"])
            comps = value if isinstance(value, list) else [value]
            if value is None or any(abs(c) > 1e9 for c in comps):
                continue  # beyond 1e9 the bank writes no answer (README, Moodle quizzes)
            values.setdefault(v["id"], []).append(comps)
            worked_out.append((mistake, v, value, comps))
    marked = verdicts_of(binary, problem, workdir, [(v["id"], value) for _, v, value, _ in worked_out])
    for (mistake, v, value, comps), verdict in zip(worked_out, marked):
        if "mistake" in verdict:
            said[v["id"], mistake] = (comps, verdict["message"])
        if "Worked that way" in verdict.get("message", ""):
            # A vector's or a colour's right value is math too ("the right value is $(0.42, …)$").
            m = re.search(r"Worked that way, .*?= (.*?)\$; the right value is \$?(.*?)\$?\.$", verdict["message"])
            if m and m.group(1) == m.group(2):
                fail(f"{v['id']} ({mistake}): {verdict['message']!r} prints the two alike")
    messages = {}
    for (i, _), (_, m) in said.items():
        messages.setdefault(i, set()).add(m)

    # Every number across and just outside every answer and range of each box, given to
    # Moodle (the first answer holding it) and to `shadestep check` (the step handed in
    # alone): the same marks, and the same mistake's message, or none from Moodle where check
    # names none (or a pair of mistakes, which the bank does not write). A vector's component
    # is judged alone in Moodle: handed to check as the key with that component changed, it
    # gets the same marks (check names a mistake for the whole vector, by its worst component,
    # which one box cannot see; the mistakes' own values are checked below).
    jobs = []
    for v, k, sub in boxes:
        lo, hi = v["accepted"]
        lo, hi = (lo, hi) if isinstance(lo, list) else ([lo], [hi])
        ends = [lo[k], hi[k]] + [c[k] for c in values.get(v["id"], [])]
        for x in samples(sub, ends, (lo[k], hi[k])):
            if isinstance(v["expected"], list):
                given = list(v["expected"])
                given[k] = x
            else:
                given = x
            jobs.append((v, k, sub, x, given))
    verdicts = verdicts_of(binary, problem, workdir, [(j[0]["id"], j[4]) for j in jobs])
    wrong = {}
    for (v, k, sub, x, given), verdict in zip(jobs, verdicts):
        hit = first_match(sub, x)
        moodle = "correct" if hit and hit["percent"] == 100 else displayed(hit["feedback"]) if hit else None
        single_mistake = len(verdict.get("mistakes", [])) == 1
        if verdict["status"] == "correct":
            ok = moodle == "correct"
        elif isinstance(v["expected"], list):
            ok = moodle != "correct"
        else:
            ok = moodle == (verdict["message"] if single_mistake else None)
        if not ok:
            wrong.setdefault((v["id"], k), []).append(
                f"{v['id']}[{k}] = {x!r}: Moodle says {moodle!r}, check {verdict['status']} {verdict.get('message')!r}")
    for lines in wrong.values():
        for line in lines[:3]:
            print("DISAGREE: " + line)
    named = 0
    for (id_, mistake), (comps, message) in said.items():
        v = next(x for x in required if x["id"] == id_)
        these = [s for (w, kk, s) in boxes if w is v]
        lo, hi = v["accepted"]
        lo, hi = (lo, hi) if isinstance(lo, list) else ([lo], [hi])
        for kk in range(len(comps)):
            if lo[kk] <= comps[kk] <= hi[kk]:
                continue  # right to Moodle: the accepted range takes it in
            hit = first_match(these[kk], comps[kk])
            if hit is None or hit["percent"] != 0:
                fail(f"{id_}[{kk}] = {comps[kk]} ({mistake}): no wrong answer in the bank holds it")
            shown = displayed(hit["feedback"])
            if len(comps) == 1 and shown != message or shown not in messages[id_]:
                fail(f"{id_}[{kk}] ({mistake}): feedback {shown!r}, the checker says {message!r}")
            named += 1
    summary = (f"{problem}: {len(boxes) - len(wrong)} of {len(boxes)} boxes grade every number as check does "
               f"({len(jobs)} numbers probed, {named} named mistakes checked; {repeats} with a mistake in "
               f"more than one answer)")
    if wrong:
        fail(summary)
    return summary


def check_labels(binary, problem, q, required):
    """Each box's line names its step in the step's own words (as the statement's hand-in list
    has them) and symbol, and no sentence of the worked solution is in the question text."""
    statement = run([binary, "solve", problem, "--part", "statement", "--format", "md"])
    words = dict((m.group(3).replace("\\_", "_"), m.group(1))
                 for m in re.finditer(r"^- (.*?), \$(.*?)\$ \((.*?)\)$", statement, re.M))
    shown = html.unescape(q["template"])
    lines = re.findall(r"<b>(\d+)\.</b> (.*?), \\\((.*?) =\\\)", shown)
    if [w for _, w, _ in lines] != [words.get(v["id"]) for v in required]:
        fail(f"the boxes are labelled {[w for _, w, _ in lines]}, the steps are {words}")
    solution = json.loads(run([binary, "solve", problem, "--format", "json"]))
    for step in solution["steps"]:
        title = re.sub(r"\$.*?\$", "", step.get("title", ""))
        for sentence in re.split(r"(?<=[.;:])\s+", title):
            if len(sentence) > 25 and sentence in shown:
                fail(f"the question text has the solution's words {sentence!r}")


def check_set(binary, problems, workdir):
    bank = load_bank(binary, problems, workdir)
    if len(bank) != len(problems):
        fail(f"{len(bank)} questions for {len(problems)} problems")
    for q, p in zip(bank, problems):
        stem = os.path.splitext(os.path.basename(p))[0]
        if q["category"] != "$course$/top/" + stem:
            fail(f"{p}: category {q['category']!r}")
    print(f"{len(bank)} questions")


HOSTILE = '}#~/"\\ <&> ]]> {1:NUMERICAL:=5} {#1} &amp; \\} \\#'


def check_hostile(binary, workdir):
    spec = json.load(open(os.path.join(HERE, "..", "problems", "rogers-surface.json")))
    spec["title"] = HOSTILE
    spec["statement"] = "Find it. " + HOSTILE + "\nOn a new line."
    # A vertex name of the same characters (no . or @, at most 32): it is in the math of the
    # steps and of the mistakes' messages.
    rename = {"A": '}#~/"\\<&>]]>{#1}', "B": "B"}
    text = json.dumps(spec)
    spec = json.loads(text.replace('"A"', json.dumps(rename["A"])))
    spec["checking"] = {"required": ["gouraud.I_" + rename["A"], "flat.N_P", "phong"],
                        "weights": {"phong": 2}}
    path = os.path.join(workdir, "hostile.json")
    json.dump(spec, open(path, "w"))
    bank = load_bank(binary, [path], workdir)
    q = bank[0]
    if html.unescape(q["name"]) != HOSTILE:
        fail(f"the title came back as {q['name']!r}")
    if len(q["subs"]) != 5:  # I_A, the three components of N_P, phong
        fail(f"{len(q['subs'])} sub-questions, expected 5")
    if [s["marks"] for s in q["subs"]] != [3, 1, 1, 1, 6]:  # 1, 1 split over 3, 2: scaled by 3
        fail(f"marks {[s['marks'] for s in q['subs']]}")
    # The statement, as Moodle stores the text around the sub-questions and a browser shows it.
    shown = html.unescape(q["template"])
    if "Find it. " + HOSTILE + "\nOn a new line." not in shown:
        fail("the statement does not come back as written")
    if re.findall(r"\{#\d+\}", q["template"]) != ["{#%d}" % (i + 1) for i in range(5)]:
        fail("a {#N} in the text that is not a sub-question's place")
    check_math(q["text"], "question text")
    # The wrong answers name the vertex as the checker does.
    feedback = [a["feedback"] for s in q["subs"] for a in s["answers"][1:]]
    if not feedback:
        fail("no named mistake")
    empty = os.path.join(workdir, "empty.json")
    json.dump({"answers": {}}, open(empty, "w"))
    report = json.loads(run([binary, "check", path, empty, "--format", "json"], ok=(0, 1)))
    ids = [v["id"] for v in report["verdicts"]]
    wrong = q["subs"][0]["answers"][1:]
    for a, verdict in zip(wrong, verdicts_of(binary, path, workdir, [(ids[0], a["value"]) for a in wrong])):
        if displayed(a["feedback"]) != verdict["message"]:
            fail(f"feedback {displayed(a['feedback'])!r}, the checker says {verdict['message']!r}")
    print(f"hostile: {len(feedback)} wrong answers, title, statement and names intact")


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    mode, binary = sys.argv[1], sys.argv[2]
    with tempfile.TemporaryDirectory() as workdir:
        if mode == "bank":
            check_bank(binary, sys.argv[3], workdir)
        elif mode == "variants":
            check_variants(binary, sys.argv[3], int(sys.argv[4]), workdir)
        elif mode == "set":
            check_set(binary, sys.argv[3:], workdir)
        elif mode == "hostile":
            check_hostile(binary, workdir)
        else:
            sys.exit(__doc__)


if __name__ == "__main__":
    main()
