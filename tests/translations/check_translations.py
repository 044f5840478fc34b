#!/usr/bin/env python3
"""Fails when a shipped .ts file is not complete: unfinished, obsolete or vanished entries, a
translation that drops or invents a placeholder (%1, %n...), or a file out of date with the sources
(re-running lupdate on a copy would add or remove strings).

usage: check_translations.py LUPDATE SOURCES_LST TS_FILE... [-- LUPDATE_OPTION...]
(SOURCES_LST: a file naming one source per line, as lupdate's @lst-file.)
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

PLACEHOLDER = re.compile(r"%(?:L?[1-9][0-9]?|n)")


def messages(path):
    """(context, source, comment) -> message element, for every message of the file."""
    root = ET.parse(path).getroot()
    out = {}
    for ctx in root.iter("context"):
        name = ctx.findtext("name", "")
        for msg in ctx.iter("message"):
            key = (name, msg.findtext("source", ""), msg.findtext("comment", ""))
            out[key] = msg
    return out


def forms(msg):
    tr = msg.find("translation")
    if tr is None:
        return []
    numerus = tr.findall("numerusform")
    return [f.text or "" for f in numerus] if numerus else [tr.text or ""]


def check_file(path, fresh):
    problems = []
    have = messages(path)
    for (ctx, src, _), msg in sorted(have.items()):
        tr = msg.find("translation")
        kind = tr.get("type") if tr is not None else "missing"
        where = f"[{ctx}] {src!r}"
        if kind in ("unfinished", "obsolete", "vanished", "missing"):
            problems.append(f"{kind}: {where}")
            continue
        want = sorted(set(PLACEHOLDER.findall(src)))
        for text in forms(msg):
            if not text.strip():
                problems.append(f"empty translation: {where}")
            got = sorted(set(PLACEHOLDER.findall(text)))
            # A plural form may leave out %n ("one cell"), but nothing else may change.
            if [p for p in got if p != "%n"] != [p for p in want if p != "%n"] or ("%n" in got and "%n" not in want):
                problems.append(f"placeholders {got} instead of {want}: {where} -> {text!r}")
    added = sorted(set(fresh) - set(have))
    removed = sorted(set(have) - set(fresh))
    for ctx, src, _ in added:
        problems.append(f"not in the file yet (run the update_translations target): [{ctx}] {src!r}")
    for ctx, src, _ in removed:
        problems.append(f"no longer in the sources (run the update_translations target): [{ctx}] {src!r}")
    return problems


def main(argv):
    if "--" in argv:
        i = argv.index("--")
        argv, options = argv[:i], argv[i + 1:]
    else:
        options = []
    if len(argv) < 4:
        print(__doc__)
        return 2
    lupdate, sources, ts_files = argv[1], argv[2], argv[3:]
    failed = False
    with tempfile.TemporaryDirectory() as tmp:
        for ts in ts_files:
            copy = os.path.join(tmp, os.path.basename(ts))
            shutil.copyfile(ts, copy)
            run = subprocess.run([lupdate, "@" + sources, *options, "-ts", copy],
                                 capture_output=True, text=True)
            if run.returncode != 0:
                print(f"{ts}: lupdate failed:\n{run.stdout}{run.stderr}")
                failed = True
                continue
            problems = check_file(ts, messages(copy))
            total = len(messages(ts))
            if problems:
                failed = True
                print(f"{os.path.basename(ts)}: {len(problems)} problem(s) in {total} messages")
                for p in problems[:60]:
                    print("  " + p)
                if len(problems) > 60:
                    print(f"  ... and {len(problems) - 60} more")
            else:
                print(f"{os.path.basename(ts)}: {total} messages, all translated and up to date")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
