"""The guide's code blocks and links, as `scripts/guide-check` and the Python tests read them.

A fence's info string is its language and then `key=value` attributes, separated by spaces (so
that mdBook's highlighting sees the language alone and rustdoc leaves non-Rust blocks alone):

- `console`: lines `$ COMMAND` (a trailing `\\` continues it) and, below each, the output it must
  print: a line `...` matches any number of lines, `...` inside a line any text;
- `sh`: commands that must succeed; their output is not checked;
- `python`: run by pytest (`crates/ridelab-py/tests/test_guide.py`), a chapter's blocks in order
  in one namespace;
- `rust`: doc-tests of the library (the chapter is included by `crates/ridelab/src/guide.rs`);
- `toml file=NAME` (or `csv file=NAME`): written to NAME in the chapter's working directory
  before the blocks below it run;
- `needs=WHAT`: the block needs what CI lacks (a Slurm cluster, Simulink, a real rig, a
  network install); it is not run, but every `ridelab COMMAND --flag` in it must be a command and
  flag that `ridelab COMMAND --help` lists;
- `ci-append=ARGS` (`_` for a space): appended to every `ridelab` command of the block when the
  guide is tested, to keep CI's runs small (`--quick`, `--duration_10`); the page shows the full
  command.

Every fence must name its language: an untagged fence would be a Rust doc-test.
"""
import os
import re
import shutil
import signal
import subprocess
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
GUIDE = ROOT / "docs" / "guide"
SRC = GUIDE / "src"
BIN = ROOT / "target" / "release"


@dataclass
class Block:
    chapter: Path
    line: int
    lang: str
    attrs: dict = field(default_factory=dict)
    text: str = ""

    def where(self):
        return f"{self.chapter.relative_to(ROOT)}:{self.line}"


def chapters():
    """The chapters in SUMMARY.md's order (links to .md files under src/)."""
    summary = (SRC / "SUMMARY.md").read_text()
    return [SRC / m for m in re.findall(r"\]\(([^)#]+\.md)\)", summary)]


def blocks(chapter):
    """The fenced code blocks of one chapter, in order."""
    out, cur, fence = [], None, None
    for n, line in enumerate(chapter.read_text().splitlines(), 1):
        if cur is None:
            m = re.match(r"^(\s*)(```+|~~~+)(.*)$", line)
            if m:
                fence, info = m.group(2), m.group(3).split()
                attrs = dict(a.split("=", 1) if "=" in a else (a, "") for a in info[1:])
                cur = Block(chapter, n, info[0] if info else "", attrs)
        elif line.strip().startswith(fence) and not line.strip()[len(fence):].strip():
            out.append(cur)
            cur = None
        else:
            cur.text += line + "\n"
    if cur is not None:
        raise SystemExit(f"{cur.where()}: unclosed code fence")
    return out


def commands(block):
    """The `console` block's commands with the output lines shown under each."""
    out, lines = [], block.text.splitlines()
    i = 0
    while i < len(lines):
        line = lines[i]
        if line.startswith("$ "):
            cmd = line[2:]
            while cmd.endswith("\\") and i + 1 < len(lines):
                i += 1
                cmd = cmd[:-1] + " " + lines[i].strip()
            out.append([cmd, []])
        elif out:
            out[-1][1].append(line)
        elif line.strip():
            raise SystemExit(f"{block.where()}: output before the first `$ ` command")
        i += 1
    return out


def matches(expected, actual):
    """Whether the actual lines match the expected ones (`...` lines and inline `...`)."""
    def line_ok(e, a):
        parts = [re.escape(p) for p in e.split("...")]
        return re.fullmatch(".*".join(parts), a.rstrip()) is not None

    def rec(i, j):
        if i == len(expected):
            return j == len(actual)
        if expected[i].strip() == "...":
            return any(rec(i + 1, k) for k in range(j, len(actual) + 1))
        return j < len(actual) and line_ok(expected[i].rstrip(), actual[j]) and rec(i + 1, j + 1)

    while expected and not expected[-1].strip():
        expected = expected[:-1]
    return rec(0, 0)


def slug(heading):
    """mdBook's id of a heading: lower case, letters, digits, `-` and `_`, spaces as `-`."""
    text = re.sub(r"`|\*|\[|\]\([^)]*\)", "", heading.strip().lower())
    return "".join(c if c.isalnum() or c in "-_" else "-" if c == " " else "" for c in text)


def anchors(path):
    """The heading ids of a Markdown file (outside code fences)."""
    ids, in_fence = set(), False
    for line in path.read_text().splitlines():
        if re.match(r"^\s*(```|~~~)", line):
            in_fence = not in_fence
        elif not in_fence and line.startswith("#"):
            ids.add(slug(line.lstrip("#")))
    return ids


def chapter_name(chapter):
    """A chapter's path under the guide's src/ (the README's name for the README)."""
    return str(chapter.relative_to(SRC)) if chapter.is_relative_to(SRC) else chapter.name


def workdir(chapter, base=ROOT / "target" / "guide-run"):
    """A fresh working directory for a chapter's blocks that links the repository's own files
    (examples/, crates/, …), so that a block reads as if typed in the repository's root, with the
    empty `results/` that Getting started leaves."""
    wd = base / Path(chapter_name(chapter)).with_suffix("")
    shutil.rmtree(wd, ignore_errors=True)
    wd.mkdir(parents=True)
    for entry in ROOT.iterdir():
        if entry.name not in {"target", "results", ".git"}:
            (wd / entry.name).symlink_to(entry)
    (wd / "results").mkdir()
    return wd


def env():
    """The environment blocks run in: `ridelab` is the release build."""
    return dict(os.environ, PATH=f"{BIN}:{os.environ['PATH']}", RIDELAB=str(BIN / "ridelab"))


def shell_line(cmd, append=""):
    """A command as CI runs it: `cargo run --release --` is `ridelab`, an example is its built
    binary, and the block's `ci-append` goes after the first `ridelab` command's arguments."""
    cmd = re.sub(r"cargo run --release --\s", "ridelab ", cmd)
    cmd = re.sub(r"cargo run --release(?: -p \S+)? --example (\S+)(?: --)?",
                 lambda m: str(BIN / "examples" / m.group(1)), cmd)
    if append:
        cmd = re.sub(r"(\bridelab\s+[a-z][^|;&>]*?)(\s*(?:[|;&>]|2>|$))",
                     lambda m: m.group(1) + " " + append + m.group(2), cmd, count=1)
    return cmd


def ci_commands(block):
    """A `sh` or `console` block's commands as CI runs them (`shell_line` with the block's
    `ci-append`, `_` standing for a space): one per `$ ` command of a `console` block, one per
    line of a `sh` block (continuations joined)."""
    append = block.attrs.get("ci-append", "").replace("_", " ")
    if block.lang == "console":
        lines = [cmd for cmd, _ in commands(block)]
    else:
        lines = re.sub(r"\\\n\s*", " ", block.text).splitlines()
    return [shell_line(line, append) for line in lines]


def shell_script(block):
    """A `sh` or `console` block's commands as one bash script that stops at the first failure."""
    return "set -e\n" + "\n".join(ci_commands(block))


def run_shell(script, wd, timeout_s=300):
    """Runs `script` in bash (pipefail) in `wd` as its own process group, killed when bash ends
    (a block may start a server in the background, `ridelab rig … &`, which would otherwise hold
    the output open). Returns the exit code (None after `timeout_s`), stdout and stderr."""
    with tempfile.TemporaryFile("w+") as out, tempfile.TemporaryFile("w+") as err:
        p = subprocess.Popen(["bash", "-o", "pipefail", "-c", script], cwd=wd, env=env(), stdout=out, stderr=err,
                             start_new_session=True)
        try:
            code = p.wait(timeout=timeout_s)
        except subprocess.TimeoutExpired:
            code = None
        finally:
            try:
                os.killpg(p.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        out.seek(0), err.seek(0)
        return code, out.read(), err.read()


def write_file(block, wd):
    """A `file=NAME` block written into the chapter's working directory."""
    path = wd / block.attrs["file"]
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(block.text)
