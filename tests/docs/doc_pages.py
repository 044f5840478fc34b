"""Reading the docs/cli pages for check_cli_docs.py: the options table, the ```console examples
(commands and their documented output), the lodestone-cli invocations in a command line, and the
comparison of documented with printed output (`...` gaps, timing values masked, decimal numbers to
1e-9 relative)."""

import json
import math
import re
import shlex

# Values that depend on the machine's speed, masked before output lines are compared.
VOLATILE = [
    (re.compile(r"\b\d+ iterations/s\b"), "N iterations/s"),
    (re.compile(r'("iterations_per_s": ?)[-+0-9.eE]+'), r"\1N"),
    (re.compile(r'("duration_s": ?)[-+0-9.eE]+'), r"\1N"),
    (re.compile(r"^(Recorded \d+ samples from .* in )[0-9.]+( s)"), r"\1N\2"),
]


def section(text, title):
    """The lines of the `## title` section (up to the next `## `)."""
    m = re.search(r"^## " + re.escape(title) + r"\s*$(.*?)(?=^## |\Z)", text, re.M | re.S)
    return m.group(1) if m else None


def documented_options(text):
    body = section(text, "Options")
    if body is None:
        return None
    opts = set()
    for line in body.splitlines():
        if not line.startswith("|"):
            continue
        first = line.split("|")[1]
        opts.update(re.findall(r"--([a-z0-9][a-z0-9-]*)", first))
    return opts


def console_blocks(text):
    """[(info, [(command, [output lines])])] for every ```console block."""
    blocks = []
    lines = text.splitlines()
    i = 0
    while i < len(lines):
        m = re.match(r"^```console(.*)$", lines[i])
        if not m:
            i += 1
            continue
        info = m.group(1).split()
        i += 1
        body = []
        while i < len(lines) and not lines[i].startswith("```"):
            body.append(lines[i])
            i += 1
        i += 1
        commands = []
        j = 0
        while j < len(body):
            if not body[j].startswith("$ "):
                if not commands:
                    raise ValueError(f"output before the first command: {body[j]!r}")
                commands[-1][1].append(body[j])
                j += 1
                continue
            cmd = body[j][2:]
            while cmd.endswith("\\") and j + 1 < len(body):
                j += 1
                cmd = cmd[:-1] + "\n" + body[j]
            commands.append((cmd, []))
            j += 1
        blocks.append((info, commands))
    return blocks


OPERATORS = {"|", "||", "&&", ";", "&", "|&"}


def simple_commands(command):
    """The words of each simple command in a shell command line (split at |, &&, ||, ;, &)."""
    lexer = shlex.shlex(command.replace("\\\n", " "), posix=True, punctuation_chars=True)
    lexer.whitespace_split = True
    commands, words = [], []
    try:
        tokens = list(lexer)
    except ValueError:  # unbalanced quotes: bash will complain when it runs
        tokens = command.split()
    for t in tokens:
        if t in OPERATORS:
            commands.append(words)
            words = []
        else:
            words.append(t)
    commands.append(words)
    return [w for w in commands if w]


def cli_invocations(command):
    """(verb, [option names]) for each `lodestone-cli VERB ...` in a shell command line."""
    found = []
    for words in simple_commands(command):
        if len(words) >= 2 and words[0] == "lodestone-cli":
            opts = []
            for w in words[2:]:
                if w == "--":
                    break
                if w.startswith("--") and len(w) > 2:
                    opts.append(w[2:].split("=", 1)[0])
                elif w == "-o":
                    opts.append("output")
            found.append((words[1], opts))
    return found


def normalise(lines):
    out = []
    for line in lines:
        line = line.rstrip()
        for pattern, repl in VOLATILE:
            line = pattern.sub(repl, line)
        out.append(line)
    return out


NUMBER = re.compile(r"(-?\d+\.\d+(?:[eE][-+]?\d+)?|-?\d+[eE][-+]?\d+)")


def same_line(doc, out):
    """Equal, except that decimal numbers need only agree to 1e-9 relative: full-precision output
    (JSON, CSV) differs in its last digits between Release, Debug and sanitizer builds."""
    if doc == out:
        return True
    a, b = NUMBER.split(doc), NUMBER.split(out)
    if len(a) != len(b):
        return False
    for i, (x, y) in enumerate(zip(a, b)):
        if i % 2 == 0:
            if x != y:
                return False
        elif not math.isclose(float(x), float(y), rel_tol=1e-9, abs_tol=1e-12):
            return False
    return True


def same_lines(doc, out):
    return len(doc) == len(out) and all(same_line(x, y) for x, y in zip(doc, out))


def first_difference(seg, actual):
    """Where the documented lines part from the printed ones, for the failure message."""
    for j in range(len(actual)):
        if same_line(seg[0], actual[j]):
            for k in range(1, len(seg)):
                if j + k >= len(actual):
                    return f"the output ends before the documented line {seg[k]!r}"
                if not same_line(seg[k], actual[j + k]):
                    return f"the page shows {seg[k]!r} where it printed {actual[j + k]!r}"
    return f"no printed line is {seg[0]!r}"


def output_mismatch(expected, actual):
    """None when `actual` shows `expected` (with `...` gaps), else a sentence saying where not."""
    expected, actual = normalise(expected), normalise(actual)
    while actual and not actual[-1]:
        actual.pop()
    while expected and not expected[-1]:
        expected.pop()
    segments, current = [], []
    for line in expected:
        if line.strip() == "...":
            segments += [current, None]  # None: a gap of any length
            current = []
        else:
            current.append(line)
    segments.append(current)
    open_start = len(segments) > 1 and segments[0] == [] and segments[1] is None
    open_end = len(segments) > 1 and segments[-1] == [] and segments[-2] is None
    pos, first = 0, True
    for seg in segments:
        if seg is None or not seg:
            continue
        n = len(seg)
        found = None
        last_start = 0 if (first and not open_start) else len(actual) - n
        for j in range(pos, max(pos, last_start) + 1):
            if same_lines(seg, actual[j:j + n]):
                found = j
                break
        if found is None:
            return f"documented output not printed: {first_difference(seg, actual[pos:])}"
        pos, first = found + n, False
    if not open_end and pos != len(actual):
        return f"more output than documented (from the line {actual[pos]!r}; add a '...' line if trimmed)"
    return None


def json_keys(value):
    if isinstance(value, dict):
        for k, v in value.items():
            yield k
            yield from json_keys(v)
    elif isinstance(value, list):
        for v in value:
            yield from json_keys(v)


def undocumented_json_keys(cmd, stdout, page_text):
    """The keys of a --json example's output (when it printed whole JSON) that the page never names:
    the keys are a contract, so a new one needs its line on the page."""
    if "--json" not in cmd:
        return set()
    try:
        value = json.loads(stdout)
    except ValueError:
        return set()  # filtered by the example (python3 -c ...): nothing to check
    return {k for k in json_keys(value) if not re.search(r"(?<![\w-])" + re.escape(k) + r"(?![\w-])", page_text)}
