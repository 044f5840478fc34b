#!/usr/bin/env python3
"""Keeps docs/cli/ true to the built lodestone-cli.

1. Coverage: every verb that `lodestone-cli --help` lists has docs/cli/<verb>.md, linked from
   docs/cli/README.md; every page names a real verb; a page's options table documents exactly the
   options of `lodestone-cli VERB --help`; every `lodestone-cli VERB ...` command in a page uses
   only options that VERB knows.
2. Examples: each page's ```console blocks run, in order, in a fresh temporary folder in which
   `lodestone-cli demo` has been run (so ./lodestone-demo/demo.lodestone exists). A `$ ` line is a
   command (a trailing backslash continues it), the lines after it are its standard output. A
   command must exit 0 and print the documented lines: a line `...` stands for output left out,
   everything else must match line by line (trailing spaces ignored; decimal numbers to 1e-9
   relative, as builds differ in the last digits). Timing values (iterations/s, durations) are
   masked on both sides. A block whose fence reads ```console output-varies (a
   recording of a live source) is run but its output not compared.
   Skipped with a message: blocks that use serial:, bt: or ble: sources (hardware), blocks that
   use $DATASETS when the datasets, or the file named, are not there, and blocks that run a
   program that is not installed (pdftotext, python3).

Usage: check_cli_docs.py --cli PATH --docs DIR [--datasets DIR] [--optional-verbs a,b] [--only VERB]
Exit code 0 when everything holds, 1 with one line per problem otherwise.
"""

import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from doc_pages import (cli_invocations, console_blocks, documented_options, output_mismatch, simple_commands,
                       undocumented_json_keys)

HARDWARE = re.compile(r"(?:^|[\s'\"=])(serial|bt|ble):")
DATASET_PATH = re.compile(r"\$(?:\{DATASETS\}|DATASETS)(/[^\s'\"|;&)?]*)?")
COMMAND_TIMEOUT_S = 120


def run(argv, **kw):
    return subprocess.run(argv, capture_output=True, text=True, timeout=COMMAND_TIMEOUT_S, **kw)


def verbs_from_help(cli):
    out = run([cli, "--help"]).stdout
    verbs, inside = [], False
    for line in out.splitlines():
        if line.strip() == "verbs:":
            inside = True
        elif inside and not line.strip():
            break
        elif inside:
            verbs.append(line.split()[0])
    return verbs


def options_from_help(cli, verb):
    r = run([cli, verb, "--help"])
    if r.returncode != 0:
        raise RuntimeError(f"`lodestone-cli {verb} --help` exited {r.returncode}")
    opts, inside = set(), False
    for line in r.stdout.splitlines():
        if line.strip() == "options:":
            inside = True
        elif inside and line.startswith("  -"):
            m = re.search(r"--([a-z0-9][a-z0-9-]*)", line)
            if m and m.group(1) != "help":
                opts.add(m.group(1))
    return opts


def check_coverage(cli, docs, verbs, optional, problems):
    readme = (docs / "README.md").read_text(encoding="utf-8") if (docs / "README.md").exists() else ""
    if not readme:
        problems.append("docs/cli/README.md is missing")
    help_opts = {}
    for verb in verbs:
        help_opts[verb] = options_from_help(cli, verb)
        page = docs / f"{verb}.md"
        if not page.exists():
            problems.append(f"{verb}: no page docs/cli/{verb}.md for a verb of `lodestone-cli --help`")
        elif f"({verb}.md)" not in readme:
            problems.append(f"{verb}: docs/cli/README.md does not link {verb}.md")
    for page in sorted(docs.glob("*.md")):
        if page.name == "README.md":
            continue
        verb = page.stem
        if verb not in verbs:
            if verb not in optional:
                problems.append(f"{page.name}: documents '{verb}', which `lodestone-cli --help` does not list")
            continue
        text = page.read_text(encoding="utf-8")
        documented = documented_options(text)
        if documented is None:
            problems.append(f"{page.name}: no '## Options' section")
            continue
        for o in sorted(documented - help_opts[verb]):
            problems.append(f"{page.name}: documents --{o}, which `lodestone-cli {verb} --help` does not know")
        for o in sorted(help_opts[verb] - documented):
            problems.append(f"{page.name}: --{o} of `lodestone-cli {verb} --help` is not in the options table")
    for page in sorted(docs.glob("*.md")):
        for _, commands in console_blocks(page.read_text(encoding="utf-8")):
            for cmd, _ in commands:
                for verb, opts in cli_invocations(cmd):
                    if verb not in help_opts:
                        if verb not in optional and verb not in ("--help", "--version"):
                            problems.append(f"{page.name}: `{cmd}`: unknown verb '{verb}'")
                        continue
                    for o in opts:
                        if o not in help_opts[verb] and o != "help":
                            problems.append(f"{page.name}: `{cmd}`: '{verb}' has no option --{o}")
    return help_opts


SHELL_WORDS = {"echo", "cd", "test", "[", "export", "true", "false", "printf", "for", "if", "do", "done", "then", "fi"}


def missing_program(command, path):
    """The first program a command line runs that is not on `path` (pdftotext, python3, ...), or None."""
    for words in simple_commands(command):
        if re.fullmatch(r"[A-Za-z0-9_.+-]+", words[0]) and words[0] not in SHELL_WORDS:
            if shutil.which(words[0], path=path) is None:
                return words[0]
    return None


def skip_reason(commands, datasets, path):
    for cmd, _ in commands:
        if HARDWARE.search(cmd):
            return "needs a sensor (serial/Bluetooth hardware)"
        program = missing_program(cmd, path)
        if program:
            return f"needs {program}, which is not installed"
        for m in DATASET_PATH.finditer(cmd):
            if not datasets or not Path(datasets).is_dir():
                return "the datasets folder ($DATASETS) is not there"
            rel = (m.group(1) or "").lstrip("/")
            if rel and not (Path(datasets) / rel).exists():
                return f"$DATASETS/{rel} is not there"
    return None


def run_page(page, cli_dir, datasets, env_base, demo_dir, problems):
    text = page.read_text(encoding="utf-8")
    try:
        blocks = console_blocks(text)
    except ValueError as e:
        problems.append(f"{page.name}: {e}")
        return 0
    if not blocks:
        if page.name != "README.md":
            problems.append(f"{page.name}: no ```console example")
        return 0
    ran = 0
    with tempfile.TemporaryDirectory(prefix=f"lodestone-docs-{page.stem}-") as tmp:
        env = dict(env_base)
        env["PATH"] = str(cli_dir) + os.pathsep + env.get("PATH", "")
        env["DATASETS"] = datasets or ""
        env["XDG_RUNTIME_DIR"] = tmp
        shutil.copytree(demo_dir, Path(tmp) / "lodestone-demo")
        for info, commands in blocks:
            reason = skip_reason(commands, datasets, env["PATH"])
            if reason:
                print(f"  {page.name}: skipped `{commands[0][0].splitlines()[0]}`: {reason}")
                continue
            for cmd, expected in commands:
                t0 = time.monotonic()
                try:
                    r = run(["bash", "-o", "pipefail", "-c", cmd], cwd=tmp, env=env)
                except subprocess.TimeoutExpired:
                    problems.append(f"{page.name}: `{cmd}` did not finish within {COMMAND_TIMEOUT_S} s")
                    break
                ran += 1
                dt = time.monotonic() - t0
                print(f"  {page.name}: `{cmd.splitlines()[0]}` exit {r.returncode} ({dt:.1f} s)")
                if r.returncode != 0:
                    problems.append(f"{page.name}: `{cmd}` exited {r.returncode}: {r.stderr.strip()[-600:]}")
                    break
                for key in sorted(undocumented_json_keys(cmd, r.stdout, text)):
                    problems.append(f"{page.name}: `{cmd}` prints the JSON key '{key}', which the page does not name")
                if "output-varies" in info:
                    continue
                why = output_mismatch(expected, r.stdout.splitlines())
                if why:
                    shown = "\n      ".join(r.stdout.splitlines()[:40])
                    problems.append(f"{page.name}: `{cmd}`: {why}; it printed:\n      {shown}")
    return ran


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cli", required=True)
    ap.add_argument("--docs", required=True)
    ap.add_argument("--datasets", default=os.environ.get("DATASETS", ""))
    ap.add_argument("--optional-verbs", default="", help="verbs this build leaves out (their pages are not run)")
    ap.add_argument("--only", default="", help="check and run this page only")
    a = ap.parse_args()
    cli, docs = Path(a.cli).resolve(), Path(a.docs)
    optional = {v for v in a.optional_verbs.split(",") if v}
    problems = []
    verbs = verbs_from_help(str(cli))
    if not verbs:
        print(f"FAIL: `{cli} --help` lists no verbs")
        return 1
    check_coverage(str(cli), docs, verbs, optional, problems)

    # The examples call `lodestone-cli` by name, as a user would: a folder with that name on PATH.
    with tempfile.TemporaryDirectory(prefix="lodestone-docs-bin-") as bindir:
        link = Path(bindir) / "lodestone-cli"
        try:
            link.symlink_to(cli)
        except OSError:
            shutil.copy2(cli, link)
        env = dict(os.environ)
        env.setdefault("QT_QPA_PLATFORM", "offscreen")
        env["LC_ALL"] = "C.UTF-8"
        env["XDG_RUNTIME_DIR"] = bindir
        pages = [docs / "README.md"] + [docs / f"{v}.md" for v in verbs]
        ran = 0
        t0 = time.monotonic()
        # The examples' starting point, made once: `lodestone-cli demo` in an empty folder.
        setup = run(["lodestone-cli", "demo"], cwd=bindir, env=dict(env, PATH=bindir + os.pathsep + env["PATH"]))
        if setup.returncode != 0:
            problems.append(f"`lodestone-cli demo` (the examples' setup) exited {setup.returncode}: {setup.stderr}")
            pages = []
        for page in pages:
            if not page.exists() or (a.only and page.stem != a.only):
                continue
            ran += run_page(page, bindir, a.datasets, env, Path(bindir) / "lodestone-demo", problems)
        print(f"{ran} example commands run in {time.monotonic() - t0:.1f} s")
    for p in problems:
        print("FAIL: " + p)
    if problems:
        print(f"{len(problems)} problem(s) in docs/cli")
        return 1
    print(f"docs/cli: {len(verbs)} verbs documented and their examples hold")
    return 0


if __name__ == "__main__":
    sys.exit(main())
