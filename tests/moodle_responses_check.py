#!/usr/bin/env python3
"""End to end for answers from a Moodle quiz (issue 20, item 5): a quiz's Responses report
download, built here to the shapes Moodle's own code writes, re-marked by
`check --moodle-responses`, each attempt's marks compared with `check` on the same answers as
a JSON file, and the `--gradebook-format moodle` CSV read back by a reader written to the
rules of Moodle's grade import.
Usage: tests/moodle_responses_check.py SHADESTEP_BINARY

The shapes, from Moodle's source:
- mod/quiz/report/responses/report.php and mod/quiz/classes/local/reports/attempts_report.php:
  the columns are "Last name", "First name", the identity fields ("ID number", "Email
  address"), "State", "Started on", "Completed", "Duration", "Grade/10.00", then for each slot
  N "Question N" (when the question text is included), "Response N", "Right answer N".
- last_responses_table.php, data_col(): a cell is the response summary trimmed, "-" when
  the slot has none; a download (not HTML) writes it as it is.
- question/type/multianswer/question.php, summarise_response(): the parts' summaries as
  get_string('subqresponse') = "part {$a->i}: {$a->response}", joined by "; ";
  question/type/numerical/question.php, summarise_response(): what was typed, null (so
  nothing) for a part left empty.
- dataformat/csv (Spout's CSV writer): a UTF-8 byte-order mark, "," between cells, PHP's
  fputcsv quoting (a field with a space, comma, quote, tab, line break or backslash in double
  quotes), "\\n" after each row.
- grade/import/csv/classes/load_data.php and lib/csvlib.class.php (csv_import_reader): read
  by parse_grade_import below."""
import csv
import io
import json
import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(HERE, "reference"))
import shading_reference  # noqa: E402

TEMPLATE = os.path.join(ROOT, "examples", "vary", "rogers-surface.json")
REQUIRED = ["gouraud.I_A", "phong.Nhat_P", "flat.I_P", "gouraud.I_P", "phong.I_P"]
# The bank's boxes in order: each required step one, a vector three.
BOXES = [("gouraud.I_A", None), ("phong.Nhat_P", 0), ("phong.Nhat_P", 1), ("phong.Nhat_P", 2),
         ("flat.I_P", None), ("gouraud.I_P", None), ("phong.I_P", None)]
STUDENTS = [(f"s{2000 + i}", f"First{i}", f"Last{i}") for i in range(1, 10)]


def run(binary, *args, expect=0):
    proc = subprocess.run([binary, *args], capture_output=True, text=True)
    if proc.returncode != expect:
        raise SystemExit(f"{' '.join(args)}: exit {proc.returncode}, expected {expect}\n{proc.stdout}{proc.stderr}")
    return proc


def fputcsv(fields):
    """One row as PHP's fputcsv writes it (delimiter ",", enclosure '"')."""
    out = []
    for f in fields:
        f = str(f)
        if any(c in f for c in ', "\t\r\n\\'):
            f = '"' + f.replace('"', '""') + '"'
        out.append(f)
    return ",".join(out) + "\n"


def responses_file(path, header, rows):
    with open(path, "w", encoding="utf-8", newline="") as fh:
        fh.write("\ufeff")  # Spout's CSV writer starts with a byte-order mark
        fh.write(fputcsv(header))
        for r in rows:
            fh.write(fputcsv(r))


def summary(parts):
    """A Cloze question's response summary as the report's cell holds it."""
    if parts is None:
        return "-"
    return "; ".join(f"part {i}: {'' if p is None else p}" for i, p in enumerate(parts, 1)).strip()


def moodle_float(text):
    """What Moodle's numerical question reads (qtype_numerical_answer_processor, English)."""
    m = re.fullmatch(r"([+-]?[,\d]*)(?:\.(\d*))?(?:(?:e|E|(?:x|\*|×)10(?:\^|\*\*))([+-]?\d+))?", text)
    before, decimals, exponent = m.group(1).replace(",", ""), m.group(2) or "", m.group(3)
    return float(f"{before or '0'}.{decimals or '0'}" + (f"e{exponent}" if exponent else ""))


def answers_of(parts):
    """The attempt's answers as an answers file's, part I being box I."""
    out = {}
    for (step, k), p in zip(BOXES, parts or [None] * len(BOXES)):
        if p is None:
            continue
        if k is None:
            out[step] = moodle_float(p)
        else:
            out.setdefault(step, [None, None, None])[k] = moodle_float(p)
    return out


def parse_grade_import(text, users, mapfrom, gradecolumn):
    """The grades Moodle's CSV grade import takes from text, {user: grade}, or raises.
    csv_import_reader::load_csv_content: the byte-order mark is dropped, CR LF and CR become
    LF, the content is trimmed, rows read by fgetcsv (a blank line skipped), and every row
    must have the header's number of cells ('csvweirdcolumns'). load_data.php: headers and
    values trimmed; a row of one cell or none is skipped; the user is found by the value of
    the 'map from' column ('usermappingerror' when none has it, and a blank one aborts the
    import); a grade '' or '-' is no grade, anything else must be a number (unformat_float,
    strict: 'badgrade') and at most 100 (gradepointmax: 'gradevaluetoobig')."""
    if text.startswith("\ufeff"):
        text = text[1:]
    text = re.sub(r"\r\n?", "\n", text).strip()
    rows = [r for r in csv.reader(io.StringIO(text)) if r != []]
    if not rows:
        raise ValueError("csvemptyfile")
    header = [h.strip() for h in rows[0]]
    if any(len(r) != len(header) for r in rows):
        raise ValueError("csvweirdcolumns")
    who, col = header.index(mapfrom), header.index(gradecolumn)
    grades = {}
    for r in rows[1:]:
        if len(r) <= 1:
            continue
        user, value = r[who].strip(), r[col].strip()
        if not user or user not in users:
            raise ValueError(f"usermappingerror: {user!r}")
        if value in ("", "-"):
            grades[user] = None
            continue
        if not re.fullmatch(r"[+-]?(\d+(\.\d*)?|\.\d+)([eE][+-]?\d+)?", value):
            raise ValueError(f"badgrade: {value!r}")
        if float(value) > 100:
            raise ValueError("gradevaluetoobig")
        grades[user] = float(value)
    return grades


def check_json(binary, problem, tmp, name, student, answers):
    path = os.path.join(tmp, f"{name}.json")
    with open(path, "w") as fh:
        json.dump({"student": student, "answers": answers}, fh)
    proc = subprocess.run([binary, "check", problem, path, "--format", "json"], capture_output=True, text=True)
    if proc.returncode not in (0, 1):
        raise SystemExit(f"check {path}: exit {proc.returncode}\n{proc.stderr}")
    return json.loads(proc.stdout)


def main():
    binary = sys.argv[1]
    problems = []
    with tempfile.TemporaryDirectory() as tmp:
        with open(TEMPLATE, encoding="utf-8") as fh:
            template = json.load(fh)
        template.setdefault("checking", {})["required"] = REQUIRED
        tpath = os.path.join(tmp, "rogers-surface.json")
        with open(tpath, "w") as fh:
            json.dump(template, fh)
        roster = os.path.join(tmp, "participants.csv")
        with open(roster, "w", encoding="utf-8-sig", newline="") as fh:
            w = csv.writer(fh)
            w.writerow(["First name", "Last name", "ID number", "Email address"])
            for sid, first, last in STUDENTS:
                w.writerow([first, last, sid, f"{sid}@uni.example"])
        variants = os.path.join(tmp, "variants")
        run(binary, "vary", tpath, "--roster", roster, "--out-dir", variants)
        vfile = {sid: os.path.join(variants, f"rogers-surface-{sid}.json") for sid, _, _ in STUDENTS}
        keys = {}
        for sid, _, _ in STUDENTS:
            with open(vfile[sid], encoding="utf-8") as fh:
                spec = json.load(fh)
            spec.pop("variant")
            keys[sid] = (shading_reference.solve_problem(spec)["steps"], spec)

        # The bank's boxes are the steps of BOXES in order: each box's right answer holds the
        # key's value of its step (the Python reference's).
        bank = run(binary, "solve", vfile["s2001"], "--format", "moodle").stdout
        boxes = re.findall(r"\{\d+:NUMERICAL:=([-0-9.e+]+):([-0-9.e+]+)", bank)
        steps = keys["s2001"][0]
        if len(boxes) != len(BOXES):
            problems.append(f"the bank has {len(boxes)} boxes, not {len(BOXES)}")
        for (step, k), (mid, tol) in zip(BOXES, boxes):
            v = steps[step] if k is None else steps[step][k]
            if not float(mid) - float(tol) - 1e-9 <= v <= float(mid) + float(tol) + 1e-9:
                problems.append(f"box of {step}[{k}] accepts {mid} ± {tol}, not the key's {v}")

        def typed(sid, step, k=None, places=2):
            v = keys[sid][0][step]
            return f"{(v if k is None else v[k]):.{places}f}"

        def right(sid):
            return [typed(sid, s, k) for s, k in BOXES]

        attempts = {}  # row's ID number -> parts (None: "-")
        a = right("s2001")
        attempts["s2001"] = a
        a = right("s2002")
        a[0] = f"{keys['s2002'][0]['gouraud.I_A'] * 10:.3f}x10^-1"  # Moodle's own exponent form
        a[4] = "+" + a[4]
        attempts["s2002"] = a
        a = right("s2003")
        spec = keys["s2003"][1]
        a[4] = f"{keys['s2003'][0]['flat.I_P'] - spec['ambient'] * spec['material']['ka']:.2f}"  # the ambient term left out
        attempts["s2003"] = a
        a = right("s2004")
        a[1] = a[2] = a[3] = None  # the vector left blank
        a[6] = None                # and the last part: "part 7:" trimmed
        attempts["s2004"] = a
        a = right("s2005")
        a[5] = f"{float(a[5]) + 0.5:.2f}"
        attempts["s2005"] = a
        a = right("s2006")
        a[2] = None  # one box of a vector: an error row
        attempts["s2006"] = a
        a = right("s2007")
        a[5] = "4.4x"
        attempts["s2007"] = a
        attempts["s2008"] = None  # never answered: "-"
        attempts["s9999"] = right("s2001")  # a student with no variant
        a = right("s2009")
        a[5] = "4,47"  # Moodle reads "," as a thousands separator: 447
        attempts["s2009"] = a

        header = ["Last name", "First name", "ID number", "Email address", "State", "Started on", "Completed",
                  "Duration", "Grade/10.00", "Response 1"]
        rows = []
        for sid, parts in attempts.items():
            n = sid[-1]
            rows.append([f"Last{n}", f"First{n}", sid, f"{sid}@uni.example", "Finished", "22 December 2026  9:00 AM",
                         "22 December 2026  9:40 AM", "40 mins", "5.00", summary(parts)])
        a_csv = os.path.join(tmp, "responses.csv")
        responses_file(a_csv, header, rows)
        gradebook = os.path.join(tmp, "g.csv")
        proc = run(binary, "check", "--moodle-responses", a_csv, "--variants", variants, "--gradebook", gradebook,
                   "--out-dir", os.path.join(tmp, "reports"), "--format", "json", expect=1)
        with open(gradebook, newline="", encoding="utf-8") as fh:
            book = list(csv.DictReader(fh))
        if len(book) != 10 or proc.stdout.count("\n") != 10:
            problems.append(f"{len(book)} gradebook rows, {proc.stdout.count(chr(10))} lines:\n{proc.stdout}")
        by_row = {}
        for line, r in enumerate(book, 2):
            if r["file"] != (a_csv if r["score"] == "" else f"{a_csv}:{line}"):
                problems.append(f"row {line} is marked as {r['file']}")
            by_row[list(attempts)[line - 2]] = r
        errors = {"s2006": "part 3 is blank, but another box of \"phong.Nhat_P\" is not",
                  "s9999": "no variant in " + variants + " is this attempt's: no variant's student is its ID number "
                           "\"s9999\" and Email address \"s9999@uni.example\""}
        # A part that is no number costs its step alone (issue 28): the attempt is marked as the
        # same answers in JSON with that part left out, but for its step, incorrect, not missing;
        # the gradebook's error column names the part.
        bad_parts = {"s2007": (5, "gouraud.I_P", a_csv + ': row 8, column J "Response 1": part 6: not a number: "4.4x"')}
        for sid, parts in attempts.items():
            r = by_row.get(sid, {})
            if sid in errors:
                if errors[sid] not in r.get("error", ""):
                    problems.append(f"{sid}: the error is {r.get('error')!r}, expected {errors[sid]!r}")
                continue
            bad_step, bad_error = None, ""
            if sid in bad_parts:
                index, bad_step, bad_error = bad_parts[sid]
                parts = list(parts)
                parts[index] = None
            report = check_json(binary, vfile[sid], tmp, f"as-json-{sid}", sid, answers_of(parts))
            statuses = {v["id"]: v["status"] for v in report["verdicts"] if v["required"]}
            if bad_step:
                statuses[bad_step] = "incorrect"
            got = [r.get("score"), r.get("max")] + [r.get(s) for s in REQUIRED]
            want = [f"{report['score']:g}", f"{report['max']:g}"] + [statuses.get(s) for s in REQUIRED]
            if got != want or r.get("student") != sid or r.get("error") != bad_error:
                problems.append(f"{sid}: from Moodle {got} {r.get('error')!r}, from JSON {want}")
            with open(os.path.join(tmp, "reports", f"{sid}.json"), encoding="utf-8") as fh:
                written = json.load(fh)
            written_verdicts, want_verdicts = written["verdicts"], report["verdicts"]
            if bad_step:
                bad = [v for v in written_verdicts if v["id"] == bad_step]
                if [(v["status"], v["given"], v["message"], v["credit"]) for v in bad] != \
                        [("incorrect", "4.4x", 'Not a number: "4.4x".', 0)]:
                    problems.append(f"{sid}: its part that is no number is marked {bad}")
                written_verdicts = [v for v in written_verdicts if v["id"] != bad_step]
                want_verdicts = [v for v in want_verdicts if v["id"] != bad_step]
            if written["score"] != report["score"] or written_verdicts != want_verdicts:
                problems.append(f"{sid}: its report differs from check's on the same answers as JSON")
        # Independently of check: the key to 2 places has every mark; what each left out is missing.
        if by_row["s2001"].get("score") != by_row["s2001"].get("max") or by_row["s2002"].get("score") != "5":
            problems.append(f"the key handed in scores {by_row['s2001'].get('score')} and {by_row['s2002'].get('score')}")
        if [by_row["s2004"].get(s) for s in ("phong.Nhat_P", "phong.I_P")] != ["missing", "missing"]:
            problems.append(f"s2004's blank parts: {by_row['s2004']}")
        if by_row["s2008"].get("score") != "0" or by_row["s2008"].get("flat.I_P") != "missing":
            problems.append(f"s2008 never answered: {by_row['s2008']}")
        if by_row["s2009"].get("gouraud.I_P") != "incorrect":
            problems.append(f"s2009's 4,47 (447 to Moodle): {by_row['s2009'].get('gouraud.I_P')}")

        # The gradebook for Moodle's grade import, read back by its rules.
        mgrades = os.path.join(tmp, "moodle.csv")
        run(binary, "check", "--moodle-responses", a_csv, "--variants", variants, "--gradebook", mgrades,
            "--gradebook-format", "moodle", expect=1)
        with open(mgrades, encoding="utf-8", newline="") as fh:
            text = fh.read()
        users = {sid for sid, _, _ in STUDENTS} | {"s9999"}
        try:
            grades = parse_grade_import(text, users, "ID number", "Score")
            scaled = parse_grade_import(text, users, "ID number", "Grade/10.00")
        except ValueError as e:
            problems.append(f"Moodle's grade import refuses the gradebook: {e}\n{text}")
            grades = scaled = {}
        want = {sid: float(r["score"]) for sid, r in by_row.items() if r["score"] != ""}
        if grades != want:
            problems.append(f"Moodle imports {grades}, expected {want}")
        if {k: round(v, 2) for k, v in scaled.items()} != {k: round(v / 5 * 10, 2) for k, v in want.items()}:
            problems.append(f"the grades out of 10 are {scaled}")

        # The question text names the variant: an attempt whose ID number is no variant's is
        # marked against the variant its text names; a slot with no such line is not shadestep's.
        text_header = ["Last name", "First name", "ID number", "Question 1", "Response 1", "Question 2", "Response 2"]
        named = [["Other", "Ann", "x-1", "Say hello. _____", "part 1: hello",
                  "Variant: s2001 · template: rogers-surface\n\nRogers' surface … _____", summary(right("s2001"))],
                 ["Other", "Bob", "x-2", "Say hello. _____", "part 1: hi",
                  "Variant: s2001 · template: two-lights\n\n…", summary(right("s2001"))],
                 ["Other", "Cem", "x-3", "Say hello. _____", "part 1: hi",
                  "Variant: nobody · template: rogers-surface\n\n…", summary(right("s2001"))]]
        b_csv = os.path.join(tmp, "named.csv")
        responses_file(b_csv, text_header, named)
        g2 = os.path.join(tmp, "g2.csv")
        run(binary, "check", "--moodle-responses", b_csv, "--variants", variants, "--gradebook", g2, expect=1)
        with open(g2, newline="", encoding="utf-8") as fh:
            book2 = list(csv.DictReader(fh))
        if [(r["student"], r["score"], r["max"]) for r in book2[:1]] != [("s2001", "5", "5")]:
            problems.append(f"the attempt its question text names: {book2[:1]}")
        if "the question names template \"two-lights\"" not in book2[1]["error"] or \
                "the question names the variant of \"nobody\"" not in book2[2]["error"]:
            problems.append(f"the variants named wrongly: {book2[1:]}")

        # A plain problem (no variants): the bank's default boxes, flat, Gouraud, Phong.
        rogers = os.path.join(ROOT, "problems", "rogers-surface.json")
        plain = [["Lee", "Ann", "ann@uni.example", "part 1: 3.86; part 2: 4.60; part 3: 4.49"],
                 ["Rao", "Dev", "dev@uni.example", "part 1: 3.86; part 2: 4.47"]]
        c_csv = os.path.join(tmp, "plain.csv")
        responses_file(c_csv, ["Last name", "First name", "Email address", "Response 1"], plain)
        g3 = os.path.join(tmp, "g3.csv")
        run(binary, "check", rogers, "--moodle-responses", c_csv, "--gradebook", g3, expect=1)
        with open(g3, newline="", encoding="utf-8") as fh:
            book3 = list(csv.DictReader(fh))
        report = check_json(binary, rogers, tmp, "plain-ann", "ann@uni.example",
                            {"flat": 3.86, "gouraud": 4.60, "phong": 4.49})
        if (book3[0]["student"], book3[0]["score"]) != ("ann@uni.example", f"{report['score']:g}") or report["score"] != 2:
            problems.append(f"the plain problem's first attempt: {book3[0]}, check on JSON {report['score']}")
        if "2 parts, where the question has 3 boxes" not in book3[1]["error"]:
            problems.append(f"a response of 2 parts for 3 boxes: {book3[1]}")

        # Not a responses report: one line naming the file, exit 2, nothing written.
        proc = run(binary, "check", "--moodle-responses", roster, "--variants", variants, "--gradebook",
                   os.path.join(tmp, "none.csv"), expect=2)
        if proc.stderr != f"{roster}: row 1: no \"Response 1\" column: not a Moodle quiz's Responses report " \
                          "(download it from the quiz's Results → Responses)\n" or os.path.exists(os.path.join(tmp, "none.csv")):
            problems.append(f"a roster as responses: {proc.stderr!r}")
        # No identity to key Moodle's grade import by: the file's error.
        d_csv = os.path.join(tmp, "anonymous.csv")
        responses_file(d_csv, ["State", "Response 1"], [["Finished", "part 1: 3.86; part 2: 4.47; part 3: 4.49"]])
        proc = run(binary, "check", rogers, "--moodle-responses", d_csv, "--gradebook", os.path.join(tmp, "none.csv"),
                   "--gradebook-format", "moodle", expect=2)
        if not proc.stderr.startswith(f"{d_csv}: no \"ID number\", \"Email address\" or \"Username\" column"):
            problems.append(f"no identity column: {proc.stderr!r}")
        run(binary, "check", rogers, "--moodle-responses", d_csv, "--gradebook", os.path.join(tmp, "g4.csv"))
    for p in problems:
        print(p)
    print(f"{len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
