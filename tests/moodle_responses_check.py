#!/usr/bin/env python3
"""End to end for a Moodle quiz's answers (issues 20 and 29): Responses report downloads built
here as Moodle 4.5's own code writes them, re-marked by `check --moodle-responses`, every
counted attempt's marks compared with `check` on the same answers as a JSON file, and the
`--gradebook-format moodle` CSV read back by a reader written to the rules of Moodle's grade
import. Usage: tests/moodle_responses_check.py SHADESTEP_BINARY

The shapes, from Moodle's source (../shared/notes/moodle.md has what was measured):
- mod/quiz/classes/local/reports/attempts_report.php: the identity fields the site shows (by
  default the email address only), "Status", "Started", "Completed", "Duration",
  "Grade/10.00", then for each slot N "Question N" (when the question text is included),
  "Response N", "Right answer N". Every attempt of every user is a row unless the report is
  told otherwise.
- attempts_report_table::col_state: quiz_attempt::state_name ("Finished", "In progress",
  "Overdue", "Never submitted"), "-" for a user with no attempt.
- last_responses_table::data_col: "-" for a slot with no summary, and an attempt in progress
  has none (its summary is made when it is finished).
- qtype_multianswer_question::get_question_summary: the question text as plain text
  (html_to_text), each sub-question "_____"; summarise_response: "part I: RESPONSE" joined
  by "; ", an empty part nothing.
- table_default_export_format_parent::format_text (lib/table/classes/base_export_format.php):
  every "</p>", "\\n" and "\\r" of a cell becomes three spaces, tags are stripped, entities
  decoded.
- OpenSpout's CSV writer: a UTF-8 byte-order mark, "," between cells, PHP's fputcsv quoting
  with an empty escape (a field with the delimiter, the enclosure, a line break, a tab or a
  space in double quotes; a backslash alone quotes nothing), "\\n" after each row.
- qtype_numerical_answer_processor::apply_units (question/type/numerical/questiontype.php):
  how a part's number is read (moodle_value below).
- grade/import/csv/classes/load_data.php: read by parse_grade_import below."""
import csv
import html
import io
import json
import os
import re
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(HERE, "reference"))
import shading_reference  # noqa: E402

TEMPLATE = os.path.join(ROOT, "examples", "vary", "rogers-surface.json")
# Two templates for a quiz of two questions: the surface's five steps, and its flat I_P alone.
REQUIRED = {"rogers-surface": ["gouraud.I_A", "phong.Nhat_P", "flat.I_P", "gouraud.I_P", "phong.I_P"],
            "rogers-flat": ["flat.I_P"]}
# Each template's boxes in order: each required step one, a vector three.
BOXES = {"rogers-surface": [("gouraud.I_A", None), ("phong.Nhat_P", 0), ("phong.Nhat_P", 1), ("phong.Nhat_P", 2),
                            ("flat.I_P", None), ("gouraud.I_P", None), ("phong.I_P", None)],
         "rogers-flat": [("flat.I_P", None)]}
STUDENTS = [(f"s{2000 + i}", f"First{i}", f"Last{i}") for i in range(1, 14)] + [("+441234", "Plus", "Sign")]


def run(binary, *args, expect=0):
    proc = subprocess.run([binary, *args], capture_output=True, text=True)
    if proc.returncode != expect:
        raise SystemExit(f"{' '.join(args)}: exit {proc.returncode}, expected {expect}\n{proc.stdout}{proc.stderr}")
    return proc


def fputcsv(fields):
    """One row as PHP's fputcsv writes it for OpenSpout (",", '"', an empty escape)."""
    out = []
    for f in fields:
        f = str(f)
        if any(c in f for c in ', "\t\r\n'):
            f = '"' + f.replace('"', '""') + '"'
        out.append(f)
    return ",".join(out) + "\n"


def responses_file(path, header, rows):
    with open(path, "w", encoding="utf-8", newline="") as fh:
        fh.write("\ufeff")
        fh.write(fputcsv(header))
        for r in rows:
            fh.write(fputcsv(r))


def question_cell(bank_xml):
    """The "Question N" cell of a question from this bank: its summary as plain text, written
    by the download's format_text."""
    text = ET.fromstring(bank_xml).find(".//question[@type='cloze']/questiontext/text").text
    text = re.sub(r"\{\d+:NUMERICAL:[^}]*\}", "_____", text)  # get_question_summary
    # html_to_text: a line break after each paragraph, which the export makes three spaces, as
    # Moodle 4.5's own code was measured to write it (../shared/notes/moodle.md): "Variant: s1001
    # · template: rogers-surface   Polygon 1 lies…".
    text = re.sub(r"</p>\s*", "\n", text)
    text = re.sub(r"<br\s*/?>", "\n", text)
    for c in ("</p>", "\n", "\r"):                              # format_text
        text = text.replace(c, "   ")
    return html.unescape(re.sub(r"<[^>]*>", "", text))


def summary(parts):
    """A Cloze question's response summary as the report's cell holds it."""
    if parts is None:
        return "-"
    return "; ".join(f"part {i}: {'' if p is None else p}" for i, p in enumerate(parts, 1)).strip()


def moodle_value(text, decimal_comma=False):
    """What Moodle's numerical question reads (apply_units): spaces removed, the exponent's
    forms made e, then one "," alone is the language's decimal separator (English: a thousands
    separator, removed), and any "," goes where a "." is present or several are. As JSON's
    text at the places written, or None for no number."""
    t = text.replace(" ", "").replace("\u2212", "-")  # U+2212 read as the minus it means (Moodle reads none)
    t = re.sub(r"(?:e|E|(?:x|X|\*|×)10(?:\^|\*\*))([+-]?\d+)", r"e\1", t)
    if "." in t or t.count(",") > 1:
        t = t.replace(",", "")
    else:
        t = t.replace(",", "." if decimal_comma else "")
    m = re.fullmatch(r"[+-]?(?:\d+(?:\.(\d*))?|\.(\d+))(?:e([-+]?\d+))?", t)
    if not m:
        return None
    places = max(0, len(m.group(1) or m.group(2) or "") - int(m.group(3) or 0))
    return f"{float(m.group(0)):.{places}f}"


def answers_of(stem, parts, decimal_comma=False):
    """An attempt's answers as an answers file's text, part I being box I."""
    out = {}
    for (step, k), p in zip(BOXES[stem], parts or [None] * len(BOXES[stem])):
        v = None if p is None else moodle_value(p, decimal_comma)
        if v is None:
            continue
        if k is None:
            out[step] = v
        else:
            out.setdefault(step, ["null", "null", "null"])[k] = v
    return "{" + ", ".join(f'"{step}": ' + (v if isinstance(v, str) else "[" + ", ".join(v) + "]")
                           for step, v in out.items()) + "}"


def parse_grade_import(text, users, mapfrom, gradecolumn):
    """The grades Moodle's CSV grade import takes from text, {user: grade}, or raises: the
    byte-order mark dropped, rows read by fgetcsv, every row the header's width; headers and
    values trimmed; the user found by the 'map from' column ('usermappingerror' when none
    has it, which stops the whole import); '' or '-' no grade, else a strict number; the last
    row for a user wins (grade/import/lib.php), which is why there must be one."""
    if text.startswith("\ufeff"):
        text = text[1:]
    text = re.sub(r"\r\n?", "\n", text).strip()
    rows = [r for r in csv.reader(io.StringIO(text)) if r != []]
    header = [h.strip() for h in rows[0]]
    if any(len(r) != len(header) for r in rows):
        raise ValueError("csvweirdcolumns")
    who, col = header.index(mapfrom), header.index(gradecolumn)
    grades, seen = {}, []
    for r in rows[1:]:
        user, value = r[who].strip(), r[col].strip()
        if user not in users:
            raise ValueError(f"usermappingerror: {user!r}")
        seen.append(user)
        if value in ("", "-"):
            grades[user] = None
            continue
        if not re.fullmatch(r"[+-]?(\d+(\.\d*)?|\.\d+)([eE][+-]?\d+)?", value):
            raise ValueError(f"badgrade: {value!r}")
        grades[user] = float(value)
    if len(seen) != len(set(seen)):
        raise ValueError(f"a user has several rows: {seen}")
    return grades, rows


def check_json(binary, problem, tmp, name, answers):
    """check's report on answers, an answers object's JSON text (or a dict)."""
    path = os.path.join(tmp, f"{name}.json")
    with open(path, "w") as fh:
        fh.write('{"answers": ' + (answers if isinstance(answers, str) else json.dumps(answers)) + "}")
    proc = subprocess.run([binary, "check", problem, path, "--format", "json"], capture_output=True, text=True)
    if proc.returncode not in (0, 1):
        raise SystemExit(f"check {path}: exit {proc.returncode}\n{proc.stderr}")
    return json.loads(proc.stdout)


def read_book(path):
    with open(path, newline="", encoding="utf-8") as fh:
        return list(csv.DictReader(fh))


def main():
    binary = sys.argv[1]
    problems = []
    with tempfile.TemporaryDirectory() as tmp:
        tmp = os.environ.get("MOODLE_CHECK_DIR", tmp)  # to keep what a failing run wrote
        with open(TEMPLATE, encoding="utf-8") as fh:
            template = json.load(fh)
        roster = os.path.join(tmp, "participants.csv")
        with open(roster, "w", encoding="utf-8-sig", newline="") as fh:
            w = csv.writer(fh)
            w.writerow(["First name", "Last name", "ID number", "Email address"])
            for sid, first, last in STUDENTS:
                w.writerow([first, last, sid, f"{sid.strip('+')}@uni.example"])
        variants = os.path.join(tmp, "variants")
        for stem, required in REQUIRED.items():
            spec = dict(template, checking={"required": required})
            tpath = os.path.join(tmp, f"{stem}.json")
            with open(tpath, "w") as fh:
                json.dump(spec, fh)
            run(binary, "vary", tpath, "--roster", roster, "--out-dir", variants)
        vfile, keys, cells = {}, {}, {}
        for name in sorted(os.listdir(variants)):
            path = os.path.join(variants, name)
            with open(path, encoding="utf-8") as fh:
                spec = json.load(fh)
            origin = spec.pop("variant")
            at = (os.path.splitext(origin["template"])[0].split("/")[-1], origin["student"])
            vfile[at] = path
            keys[at] = shading_reference.solve_problem(spec)["steps"]
            cells[at] = question_cell(run(binary, "solve", path, "--format", "moodle").stdout)
        if len(vfile) != len(REQUIRED) * len(STUDENTS):
            problems.append(f"{len(vfile)} variants, not {len(REQUIRED) * len(STUDENTS)}")

        def typed(stem, sid, step, k=None, places=2):
            v = keys[stem, sid][step]
            return f"{(v if k is None else v[k]):.{places}f}"

        def right(stem, sid):
            return [typed(stem, sid, s, k) for s, k in BOXES[stem]]

        # The question cell as Moodle writes it: the bank's first line, then three spaces.
        cell = cells["rogers-surface", "s2001"]
        if not re.match(r"Variant: s2001 · template: rogers-surface {3}\S", cell) or "\n" in cell:
            problems.append(f"the question cell built is not Moodle's: {cell[:80]!r}")

        # 1. One question, drawn at random from the variants' category; the site's default
        # identity (the email address only); every attempt of every user listed.
        S = "rogers-surface"
        rows = []  # (email, first, last, status, served variant's student, parts)

        names = {sid: (first, last) for sid, first, last in STUDENTS}

        def attempt(sid, status, served, parts):
            first, last = names[sid]
            rows.append([last, first, f"{sid.strip('+')}@uni.example", status, served, parts])

        attempt("s2001", "Finished", "s2001", right(S, "s2001"))
        a = right(S, "s2002")
        a[0] = f"{keys[S, 's2002']['gouraud.I_A']:.2f}X10^0"        # the exponent with a capital X
        a[1] = a[1].replace("-", "- ")                               # "- 0.14": Moodle removes every space
        a[4] = f"{keys[S, 's2002']['flat.I_P'] * 100:.0f} x 10^-2"   # "386 x 10^-2"
        a[6] = a[6] + ","                                            # a trailing separator: "4.49,"
        attempt("s2002", "Finished", "s2002", a)
        a = right(S, "s2003")
        spec = json.load(open(vfile[S, "s2003"]))
        a[4] = f"{keys[S, 's2003']['flat.I_P'] - spec['ambient'] * spec['material']['ka']:.2f}"  # no ambient term
        attempt("s2003", "Finished", "s2003", a)
        a = right(S, "s2004")
        a[5] = "n/a"  # no number: that part costs its step alone
        attempt("s2004", "Finished", "s2004", a)
        a = right(S, "s2005")
        a[5] = a[5].replace(".", ",")  # "4,47" in an English attempt: 447 to Moodle
        read_as = "Read as " + a[5].replace(",", "") + ": Moodle reads a comma as a thousands separator here."
        attempt("s2005", "Finished", "s2005", a)
        attempt("s2006", "Finished", "s2008", right(S, "s2008"))    # Ann served Bob's variant
        a = right(S, "s2008")
        a[1] = a[1].replace("-", "\u2212")                          # the minus sign, U+2212
        attempt("s2008", "Finished", "s2008", a)                     # Bob his own: one variant, two users
        a = right(S, "s2010")
        attempt("s2010", "Finished", "s2010", a)                     # two finished attempts: 5 of 5,
        b = list(a)
        b[4] = b[5] = b[6] = "1.00"
        attempt("s2010", "Finished", "s2010", b)                     # then 2 of 5
        attempt("s2011", "In progress", "s2011", None)               # an attempt in progress: "-"
        attempt("s2012", "-", None, None)                            # a user who never started
        attempt("s2013", "Finished", "s2013", right(S, "s2013"))     # finished, then
        attempt("s2013", "In progress", "s2013", None)               # a later attempt in progress
        attempt("s2009", "Never submitted", "s2009", None)

        header = ["Last name", "First name", "Email address", "Status", "Started", "Completed", "Duration",
                  "Grade/10.00", "Question 1", "Response 1", "Right answer 1"]
        lines = []
        for last, first, email, status, served, parts in rows:
            done = status == "Finished"
            lines.append([last, first, email, status, "-" if status == "-" else "22 December 2026, 9:00 AM",
                          "22 December 2026, 9:40 AM" if done else "-", "40 mins" if done else "-",
                          "5.00" if done else "-", cells[S, served] if served else "-",
                          summary(parts) if done else "-", "part 1: 4.28; …" if served else "-"])
        a_csv = os.path.join(tmp, "responses.csv")
        responses_file(a_csv, header, lines)

        def expected(stem, served, parts, decimal_comma=False):
            return check_json(binary, vfile[stem, served], tmp, f"json-{len(os.listdir(tmp))}",
                              answers_of(stem, parts, decimal_comma))

        for method in ("highest", "last"):
            gradebook = os.path.join(tmp, f"g-{method}.csv")
            out_dir = os.path.join(tmp, f"reports-{method}")
            proc = run(binary, "check", "--moodle-responses", a_csv, "--variants", variants, "--gradebook", gradebook,
                       "--out-dir", out_dir, "--format", "json", "--attempts", method, expect=1)
            book = read_book(gradebook)
            written = {}  # the reports, by student
            for name in os.listdir(out_dir):
                with open(os.path.join(out_dir, name), encoding="utf-8") as fh:
                    report = json.load(fh)
                written[report["student"]] = report
            by_user = {}
            for r in book:
                if r["student"] in by_user:
                    problems.append(f"{method}: {r['student']} has two gradebook rows")
                by_user[r["student"]] = r
            want_users = {f"{e}" for _, _, e, _, _, _ in rows}
            if set(by_user) != want_users:
                problems.append(f"{method}: gradebook rows for {sorted(by_user)}, expected {sorted(want_users)}")
            counted = {}
            for last, first, email, status, served, parts in rows:
                if status == "Finished":
                    counted.setdefault(email, []).append((served, parts))
            for email, tries in counted.items():
                reports = [expected(S, served, parts) for served, parts in tries]
                pick = max(range(len(tries)), key=lambda i: (reports[i]["score"], -i)) if method == "highest" \
                    else len(tries) - 1
                want = reports[pick]
                r = by_user.get(email, {})
                statuses = {v["id"]: v["status"] for v in want["verdicts"] if v["required"]}
                if email == "s2004@uni.example":
                    statuses["gouraud.I_P"] = "incorrect"  # "n/a": that part incorrect, not missing
                got = [r.get("score"), r.get("max")] + [r.get(s) for s in REQUIRED[S]]
                exp = [f"{want['score']:g}", f"{want['max']:g}"] + [statuses.get(s) for s in REQUIRED[S]]
                if got != exp:
                    problems.append(f"{method}: {email} from Moodle {got}, from JSON {exp}")
                report = written.get(email, {"score": None, "student": None})
                if report["score"] != want["score"] or report["student"] != email:
                    problems.append(f"{method}: {email}'s report: {report['score']} for {report['student']}")
            for email, why in (("s2011@uni.example", 'the attempt is "In progress"'),
                               ("s2012@uni.example", "no attempt"),
                               ("s2009@uni.example", 'the attempt is "Never submitted"')):
                r = by_user.get(email, {})
                if r.get("score") != "" or why not in r.get("error", ""):
                    problems.append(f"{method}: {email} not finished: {r}")
            ann, bob = written["s2006@uni.example"], written["s2008@uni.example"]
            if "the variant of s2008" not in ann["file"] or ann["score"] != 5 or "variant" in bob["file"]:
                problems.append(f"{method}: Ann served Bob's variant: {ann['file']!r}, {ann['score']}; Bob {bob['file']!r}")
            note = [v["message"] for v in written["s2005@uni.example"]["verdicts"] if v["id"] == "gouraud.I_P"]
            if not note or not note[0].startswith(read_as):
                problems.append(f"{method}: 4,47 in an English attempt: {note}")
            if f"{a_csv}:14: not marked" not in proc.stdout:  # s2013's attempt in progress, after its finished one
                problems.append(f"{method}: the terminal's lines:\n{proc.stdout}")
        # Independently of check: the key to 2 places scores every mark, in every form Moodle reads.
        hi = {r["student"]: r for r in read_book(os.path.join(tmp, "g-highest.csv"))}
        lo = {r["student"]: r for r in read_book(os.path.join(tmp, "g-last.csv"))}
        for email in ("s2001@uni.example", "s2002@uni.example", "s2006@uni.example", "s2008@uni.example"):
            if hi[email]["score"] != "5":
                problems.append(f"{email}, the key handed in, scores {hi[email]['score']}")
        if (hi["s2010@uni.example"]["score"], lo["s2010@uni.example"]["score"]) != ("5", "2"):
            problems.append(f"s2010's two attempts: highest {hi['s2010@uni.example']['score']}, "
                            f"last {lo['s2010@uni.example']['score']}")

        # The grade import: one row per user who finished, none for the others; every user
        # matched by the email address; feedback in words, no step ids or mistake codes.
        mgrades = os.path.join(tmp, "moodle.csv")
        run(binary, "check", "--moodle-responses", a_csv, "--variants", variants, "--gradebook", mgrades,
            "--gradebook-format", "moodle", expect=1)
        text = open(mgrades, encoding="utf-8", newline="").read()
        users = {f"{sid.strip('+')}@uni.example" for sid, _, _ in STUDENTS}
        try:
            grades, grade_rows = parse_grade_import(text, users, "Email address", "Score")
            want = {e: float(r["score"]) for e, r in hi.items() if r["score"] != ""}
            if grades != want:
                problems.append(f"Moodle imports {grades}, expected {want}")
            feedback = " ".join(r[-1] for r in grade_rows[1:])
            if re.search(r"gouraud\.I_|phong\.|flat\.I_P|missing-ambient|follow-through", feedback) or \
                    "Gouraud: intensity at A: correct." not in feedback or \
                    "Flat: intensity at P: incorrect: you left out the ambient term" not in feedback:
                problems.append(f"the feedback is not in words: {feedback[:400]}")
        except ValueError as e:
            problems.append(f"Moodle's grade import refuses the gradebook: {e}\n{text}")

        # 2. A quiz of two questions, two templates; identity by ID number, one of which
        # begins "+"; a student whose language writes 1,20 (--decimal-comma).
        F = "rogers-flat"
        header2 = ["Last name", "First name", "ID number", "Status", "Started", "Completed", "Duration",
                   "Grade/10.00", "Question 1", "Response 1", "Right answer 1", "Question 2", "Response 2",
                   "Right answer 2"]
        quiz = [("s2001", right(S, "s2001"), right(F, "s2001")),
                ("+441234", right(S, "+441234"), [f"{float(right(F, '+441234')[0]) + 1:.2f}"]),
                ("s2002", [p.replace(".", ",") for p in right(S, "s2002")], [right(F, "s2002")[0].replace(".", ",")])]
        b_rows = [["L", "F", sid, "Finished", "d", "d", "40 mins", "5.00", cells[S, sid], summary(p1), "-",
                   cells[F, sid], summary(p2), "-"] for sid, p1, p2 in quiz]
        # A user whose ID number is blank: Moodle's import would match no user and stop, so
        # Moodle's gradebook has no row for them (and says so on the terminal).
        b_rows.append(["Blank", "Nobody", "", "Finished", "d", "d", "40 mins", "5.00", cells[S, "s2001"],
                       summary(right(S, "s2001")), "-", cells[F, "s2001"], summary(right(F, "s2001")), "-"])
        b_csv = os.path.join(tmp, "quiz.csv")
        responses_file(b_csv, header2, b_rows)
        for comma in (False, True):
            g = os.path.join(tmp, f"quiz-{comma}.csv")
            m = os.path.join(tmp, f"quiz-moodle-{comma}.csv")
            extra = ["--decimal-comma"] if comma else []
            run(binary, "check", "--moodle-responses", b_csv, "--variants", variants, "--gradebook", g, *extra,
                expect=1)
            proc = run(binary, "check", "--moodle-responses", b_csv, "--variants", variants, "--gradebook", m,
                       "--gradebook-format", "moodle", *extra, expect=1)
            if f"{b_csv}:5: not in Moodle's gradebook: no ID number to key it by" not in proc.stdout:
                problems.append(f"quiz: the attempt with no ID number: {proc.stdout}")
            # shadestep's own gradebook is a spreadsheet's: "+441234" is kept from being a formula there.
            book = {re.sub(r"^'(?=[=+\-@])", "", r["student"]): r for r in read_book(g)}
            if "'+441234" not in open(g, encoding="utf-8").read():
                problems.append("the spreadsheet's gradebook lets \"+441234\" be read as a formula")
            for sid, p1, p2 in quiz:
                r1, r2 = expected(S, sid, p1, comma), expected(F, sid, p2, comma)
                r = book.get(sid, {})
                got = [r.get("score"), r.get("max"), r.get("question 1"), r.get("question 2"), r.get("2:flat.I_P")]
                exp = [f"{r1['score'] + r2['score']:g}", f"{r1['max'] + r2['max']:g}", f"{r1['score']:g}",
                       f"{r2['score']:g}", [v["status"] for v in r2["verdicts"] if v["id"] == "flat.I_P"][0]]
                if got != exp:
                    problems.append(f"quiz, decimal comma {comma}: {sid} {got}, from JSON {exp}")
            text = open(m, encoding="utf-8", newline="").read()
            try:
                grades, _ = parse_grade_import(text, {sid for sid, _, _ in STUDENTS}, "ID number", "Grade/10.00")
                want = {sid: round(float(book[sid]["score"]) / float(book[sid]["max"]) * 10, 2) for sid, _, _ in quiz}
                if {k: round(v, 2) for k, v in grades.items()} != want:
                    problems.append(f"quiz: Moodle imports {grades} out of 10, expected {want}")
            except ValueError as e:
                problems.append(f"quiz: Moodle's grade import refuses the gradebook: {e}\n{text}")
        if book["s2002"]["score"] != "6":  # every comma a decimal point: the key's 6 of 6
            problems.append(f"quiz with --decimal-comma: s2002 scores {book['s2002']['score']}")

        # 3. Variants without the question text: which variant was served is not known. One
        # line, exit 2, nothing written.
        c_csv = os.path.join(tmp, "no-text.csv")
        responses_file(c_csv, ["Email address", "Status", "Response 1"],
                       [["s2001@uni.example", "Finished", summary(right(S, "s2001"))]])
        none = os.path.join(tmp, "none.csv")
        proc = run(binary, "check", "--moodle-responses", c_csv, "--variants", variants, "--gradebook", none,
                   expect=2)
        if "download the Responses report again with \"Question text\" ticked" not in proc.stderr or \
                proc.stderr.count("\n") != 1 or os.path.exists(none):
            problems.append(f"no question text: {proc.stderr!r}")

        # 4. A plain problem (no variants): the bank's default boxes, flat, Gouraud, Phong.
        rogers = os.path.join(ROOT, "problems", "rogers-surface.json")
        plain = [["Lee", "Ann", "ann@uni.example", "Finished", "part 1: 3.86; part 2: 4.60; part 3: 4.49"],
                 ["Rao", "Dev", "dev@uni.example", "Finished", "part 1: 3.86; part 2: 4.47"]]
        d_csv = os.path.join(tmp, "plain.csv")
        responses_file(d_csv, ["Last name", "First name", "Email address", "Status", "Response 1"], plain)
        g3 = os.path.join(tmp, "g3.csv")
        run(binary, "check", rogers, "--moodle-responses", d_csv, "--gradebook", g3, expect=1)
        book3 = read_book(g3)
        report = check_json(binary, rogers, tmp, "plain-ann", {"flat": 3.86, "gouraud": 4.60, "phong": 4.49})
        if (book3[0]["student"], book3[0]["score"]) != ("ann@uni.example", f"{report['score']:g}") or report["score"] != 2:
            problems.append(f"the plain problem's first attempt: {book3[0]}, check on JSON {report['score']}")
        if "row 3, column E \"Response 1\": 2 parts, where the question has 3 boxes" not in book3[1]["error"]:
            problems.append(f"a response of 2 parts for 3 boxes: {book3[1]}")

        # The options of a quiz's attempts, given without one: a usage error.
        ans = os.path.join(tmp, "one.json")
        with open(ans, "w") as fh:
            fh.write('{"answers": {"flat": 3.86}}')
        proc = run(binary, "check", rogers, ans, "--decimal-comma", expect=2)
        if "--attempts and --decimal-comma are for a Moodle quiz's attempts" not in proc.stderr:
            problems.append(f"--decimal-comma without --moodle-responses: {proc.stderr!r}")

        # Answers files against a folder holding two templates' variants: whose is not known by student alone.
        with open(ans, "w") as fh:
            fh.write('{"student": "s2001", "answers": {"flat": 3.86}}')
        g5 = os.path.join(tmp, "g5.csv")
        run(binary, "check", "--variants", variants, ans, "--gradebook", g5, expect=1)
        if "student \"s2001\" has variants of several templates" not in read_book(g5)[0]["error"]:
            problems.append(f"answers against two templates' variants: {read_book(g5)}")

        # Not a responses report: one line naming the file, exit 2, nothing written.
        proc = run(binary, "check", "--moodle-responses", roster, "--variants", variants, "--gradebook", none, expect=2)
        if proc.stderr != f"{roster}: row 1: no \"Response 1\" column: not a Moodle quiz's Responses report " \
                          "(download it from the quiz's Results → Responses)\n" or os.path.exists(none):
            problems.append(f"a roster as responses: {proc.stderr!r}")
    for p in problems:
        print(p)
    print(f"{len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
