#!/usr/bin/env python3
"""readme_commands.py - run the README's shell blocks verbatim, as a new user
would, and fail when one fails.

The convention (README.md follows it):

  - A fenced block whose info string is sh, bash, shell or console is a
    shell block; every other block (```c, ```python, ```text, indented
    code) is never run.
  - Every shell block runs, unless the nearest non-blank line above its
    opening fence is an HTML comment `<!-- no-ci -->` or
    `<!-- no-ci: why -->` (say why: it needs a GPU, a cluster, a path of
    the reader's, ...). Mark such blocks sparingly: an unmarked block is a
    promise that the command works on a fresh clone.
  - sh / bash / shell: the block's text is one script. console: the lines
    starting with "$ " are the commands (a line ending in "\\" continues on
    the next), every other line is example output and is not compared.
  - Each block runs in a fresh `bash --noprofile --norc` with `set -e -o
    pipefail`, and every command as a reader types it (a line, or the
    lines of one if/for/heredoc/continued command) must end with status 0:
    `a && b` fails the block when a fails, `a || b` when both fail. A
    `cd` lasts to the end of the block. Blocks start from the repository
    root, with a clean environment (HOME, PATH,
    USER, LANG, TERM=dumb, and only the variables named by --env: the
    README may not rely on CI's variables; CI passes the ones that make
    the tests stricter or name the data folders). Blocks run in README order; files are all they share, so
    a block may use what an earlier one built (build/).
  - The data folders the README names are the ones a reader has:
    ../shared next to the clone.

Usage: readme_commands.py [--list] [--only N,M] [--env NAME]... [--timeout S]
                          [--readme F]
  --list     print the shell blocks (number, line, script or why skipped)
  --only     run only these block numbers (as --list shows them)
  --env      pass this variable of the caller's environment too
  --timeout  seconds per block (default 1800)
Exit 1 when a block fails or times out, or when there is no block to run.
"""
import argparse
import os
import re
import shlex
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SHELLS = {"sh", "bash", "shell", "console"}
FENCE = re.compile(r"^(\s*)(`{3,}|~{3,})\s*([\w+-]*)")
NO_CI = re.compile(r"^\s*<!--\s*no-ci(?::\s*(.*?))?\s*-->\s*$")
KEEP_ENV = ("HOME", "PATH", "USER", "LANG")


def units(script):
    """The script's top-level commands as a reader types them: lines joined
    until bash parses them as complete (if/for/case, heredocs, trailing
    backslash)."""
    out, chunk = [], []
    for line in script.split("\n"):
        chunk.append(line)
        text = "\n".join(chunk) + "\n"
        p = subprocess.run(["bash", "-n"], input=text, capture_output=True,
                           text=True)
        if (p.returncode == 0 and "here-document" not in p.stderr and
                not line.endswith("\\")):
            out.append(text)
            chunk = []
    if chunk:  # unparsable to the end: bash reports it when run
        out.append("\n".join(chunk) + "\n")
    return out


def checked(script):
    """The script with a status check after each of its commands."""
    out = []
    for u in units(script):
        out.append(u)
        first = u.strip().split("\n")[0]
        if first and not first.startswith("#"):
            out.append('__rc=$?; [ "$__rc" = 0 ] || { echo "README command failed '
                       '(exit $__rc): "%s >&2; exit "$__rc"; }\n' % shlex.quote(first))
    return "".join(out)


class Block:
    def __init__(self, line, lang, lines, skip):
        self.line, self.lang, self.lines, self.skip = line, lang, lines, skip

    def script(self):
        if self.lang != "console":
            return "\n".join(self.lines) + "\n"
        cmds, cont = [], False
        for ln in self.lines:
            if cont or ln.startswith("$ "):
                cmds.append(ln if cont else ln[2:])
                cont = ln.endswith("\\")
        return "\n".join(cmds) + "\n"


def blocks(path):
    """Every fenced shell block of the Markdown file, in order."""
    text = open(path, encoding="utf-8").read().split("\n")
    out, i = [], 0
    while i < len(text):
        m = FENCE.match(text[i])
        if not m:
            i += 1
            continue
        indent, fence, lang = len(m.group(1)), m.group(2), m.group(3).lower()
        start, body = i, []
        i += 1
        while i < len(text) and not (text[i].strip().startswith(fence) and
                                     text[i].strip().strip(fence[0]) == ""):
            ln = text[i]
            body.append(ln[indent:] if ln[:indent].strip() == "" else ln)
            i += 1
        i += 1
        if lang in SHELLS:
            out.append(Block(start + 1, lang, body, skip_reason(text, start)))
    return out


def skip_reason(text, fence_index):
    """None, or why the block is not run (its <!-- no-ci --> line)."""
    j = fence_index - 1
    while j >= 0 and not text[j].strip():
        j -= 1
    m = NO_CI.match(text[j]) if j >= 0 else None
    if not m:
        return None
    return m.group(1) or "marked no-ci"


def run(block, timeout, passed):
    """(exit status, seconds, output) of one block in a fresh shell."""
    env = {k: os.environ[k] for k in KEEP_ENV + tuple(passed)
           if k in os.environ}
    env["TERM"] = "dumb"
    with tempfile.TemporaryFile() as log:
        t0 = time.monotonic()
        try:
            rc = subprocess.run(
                ["bash", "--noprofile", "--norc", "-e", "-o", "pipefail",
                 "-c", checked(block.script())], cwd=ROOT, env=env, stdin=subprocess.DEVNULL,
                stdout=log, stderr=subprocess.STDOUT, timeout=timeout).returncode
        except subprocess.TimeoutExpired:
            rc = "timeout after %d s" % timeout
        seconds = time.monotonic() - t0
        log.seek(0)
        output = log.read().decode("utf-8", "replace")
    return rc, seconds, output


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--list", action="store_true")
    ap.add_argument("--only", default="")
    ap.add_argument("--env", action="append", default=[])
    ap.add_argument("--timeout", type=int, default=1800)
    ap.add_argument("--readme", default=os.path.join(ROOT, "README.md"))
    args = ap.parse_args()
    name = os.path.relpath(args.readme, ROOT)
    found = blocks(args.readme)
    only = {int(n) for n in args.only.split(",") if n}
    failed, ran = [], 0
    for k, b in enumerate(found, 1):
        where = "%s:%d block %d (```%s)" % (name, b.line, k, b.lang)
        if b.skip or (only and k not in only):
            print("%s: skipped (%s)" % (where, b.skip or "not in --only"))
            continue
        if args.list:
            print("%s: runs\n    %s" % (where, b.script().strip().replace("\n", "\n    ")))
            continue
        rc, seconds, output = run(b, args.timeout, args.env)
        ran += 1
        if rc == 0:
            print("%s: ok, %.1f s" % (where, seconds), flush=True)
            continue
        failed.append(where)
        print("%s: FAILED (exit %s, %.1f s)\n%s\n    last lines of its output:\n    %s"
              % (where, rc, seconds, b.script().strip(),
                 "\n    ".join(output.rstrip().split("\n")[-40:])), flush=True)
    if args.list:
        return 0
    if not ran and not only:
        print("%s: no shell block to run (the convention: ```sh blocks, "
              "see .ci/readme_commands.py)" % name, file=sys.stderr)
        return 1
    if failed:
        print("%d of %d README blocks failed: %s" % (len(failed), ran, ", ".join(failed)),
              file=sys.stderr)
        return 1
    print("README commands: %d blocks ran, all passed" % ran)
    return 0


if __name__ == "__main__":
    sys.exit(main())
