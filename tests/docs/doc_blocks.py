"""The code blocks of a Markdown page, and running them as a reader would.

A block is fenced with three backticks and a language. The languages in RUNNABLE are run; any
other (text, console, toml, cmake, ...) is shown only. Shell blocks run as written with
`bash -e -o pipefail`, in the page's order, in one working directory; each Python block is a
whole script and runs alone in a fresh interpreter (`python3 -`), in the same directory.
"""
import os
import re
import subprocess

RUNNABLE = ("sh", "bash", "python")
# CommonMark's backtick fence: up to three spaces, three or more backticks, an info string
# without backticks (a line like "```` ```sh ```` ..." is text); the closing fence is at least
# as long and has no info string.
FENCE = re.compile(r"^( {0,3})(`{3,})([^`]*)$")


class Block:
    def __init__(self, path, line, language, code):
        self.path, self.line, self.language, self.code = path, line, language, code

    def where(self):
        return f"{self.path}:{self.line} ({self.language or 'no language'})"


def blocks(path):
    """Every fenced block of the page, in order. A fence without a language is a Block with
    language "" (the caller decides whether that is allowed); an unclosed fence is an error."""
    found, inside = [], None
    with open(path, encoding="utf-8") as page:
        for number, text in enumerate(page, start=1):
            match = FENCE.match(text.rstrip("\n"))
            if inside is None:
                if match:
                    inside = Block(path, number, match.group(3).strip(), [])
                    indent, ticks = len(match.group(1)), len(match.group(2))
            elif match and len(match.group(2)) >= ticks and not match.group(3).strip():
                inside.code = "".join(inside.code)
                found.append(inside)
                inside = None
            else:
                inside.code.append(text[indent:] if text[:indent].isspace() else text)
    if inside is not None:
        raise ValueError(f"{inside.where()}: the fence is never closed")
    return found


def run_block(block, workdir, env, timeout=300):
    """Runs one runnable block; returns None, or what went wrong (exit code and output)."""
    if block.language == "python":
        command, stdin = [env.get("STEWARTLAB_DOC_PYTHON", "python3"), "-"], block.code
    else:
        command, stdin = ["bash", "-e", "-o", "pipefail", "-c", block.code], None
    try:
        done = subprocess.run(command, input=stdin, cwd=workdir, env=env, capture_output=True,
                              text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return f"{block.where()}: still running after {timeout} s:\n{block.code}"
    if done.returncode == 0:
        return None
    return (f"{block.where()}: exit code {done.returncode}\n--- block\n{block.code}"
            f"--- stdout (end)\n{done.stdout[-3000:]}\n--- stderr (end)\n{done.stderr[-3000:]}")


def run_page(path, workdir, env):
    """Runs the page's runnable blocks in order, stopping at the first failure (later blocks may
    need what it should have made). Returns the failure's description, or None."""
    for block in blocks(path):
        if block.language in RUNNABLE:
            failure = run_block(block, workdir, env)
            if failure:
                return failure
    return None
