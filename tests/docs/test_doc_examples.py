"""The documentation's examples run as written, and its list of laws is the registry's.

Every ```sh / ```bash and ```python block of README.md, docs/guide/*.md and the study file's
reference runs, in order per
page, from the root of a scratch copy of the checkout in the state after the quick start (README):
`build/` is this build, `results/paper.h5` is the paper study's file (what scripts/demo.sh
writes; its report is not made), and `python3` is the interpreter with the package on its path,
as scripts/setup.sh leaves it. Each page gets its own copy, so a page relies only on the quick
start and its own earlier blocks. docs/reference/laws.md must list exactly the registered laws,
each with its parameters' keys, units, defaults and meanings as `stewartlab laws` gives them.
"""
import glob
import os
import re
import shutil
import subprocess
import sys

import pytest

from doc_blocks import RUNNABLE, Block, blocks, run_page

SOURCE = os.environ["STEWARTLAB_SOURCE_DIR"]
BUILD = os.environ["STEWARTLAB_BUILD_DIR"]
CLI = os.environ["STEWARTLAB_CLI"]
PAGES = ["README.md", "docs/reference/study-file.md"] + sorted(
    os.path.relpath(p, SOURCE) for p in glob.glob(os.path.join(SOURCE, "docs", "guide", "*.md")))
# What a checkout holds that the quick start makes or that is not the project's.
NOT_COPIED = ("build", "results", "report", ".git")


def copy_checkout(destination):
    def ignored(folder, names):
        if os.path.abspath(folder) != os.path.abspath(SOURCE):
            return [n for n in names if n == "__pycache__"]
        return [n for n in names if n.startswith(NOT_COPIED) or n == "__pycache__"]
    shutil.copytree(SOURCE, destination, ignore=ignored, symlinks=True)


@pytest.fixture(scope="session")
def quick_start_results(tmp_path_factory):
    """results/ after the quick start: the paper study's file, made as scripts/demo.sh makes it."""
    results = tmp_path_factory.mktemp("quick-start") / "results"
    results.mkdir()
    done = subprocess.run([CLI, "study", "studies/paper.toml", "--out", str(results / "paper.h5")],
                          cwd=SOURCE, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    return results


def reader_environment(bin_dir):
    """The environment after scripts/setup.sh: `python3` is the interpreter with the package
    (its .pth names python/ and build/python/, here PYTHONPATH does)."""
    os.makedirs(bin_dir, exist_ok=True)
    link = os.path.join(bin_dir, "python3")
    if not os.path.exists(link):
        os.symlink(sys.executable, link)
    env = dict(os.environ)
    env["PATH"] = bin_dir + os.pathsep + env["PATH"]
    env["PYTHONPATH"] = os.pathsep.join(["python", os.path.join("build", "python")])
    env["STEWARTLAB_DOC_PYTHON"] = link
    env["MPLBACKEND"] = "Agg"
    return env


def checkout_after_quick_start(tmp_path, results):
    root = tmp_path / "checkout"
    copy_checkout(root)
    os.symlink(BUILD, root / "build")
    shutil.copytree(results, root / "results")
    return root


@pytest.mark.parametrize("page", PAGES)
def test_every_block_of_the_page_runs_as_written(page, tmp_path, quick_start_results):
    path = os.path.join(SOURCE, page)
    untagged = [b.where() for b in blocks(path) if not b.language]
    assert not untagged, f"fences without a language (sh, python, text, ...): {untagged}"
    root = checkout_after_quick_start(tmp_path, quick_start_results)
    failure = run_page(path, root, reader_environment(str(tmp_path / "bin")))
    assert failure is None, failure


def test_a_broken_block_fails_and_stops_the_page(tmp_path):
    page = tmp_path / "page.md"
    page.write_text("```sh\necho made > made.txt\n```\n\n```text\nexit 1\n```\n\n"
                    "```python\nassert open('made.txt').read() == 'made\\n'\n```\n\n"
                    "```sh\ntest -f made.txt\nfalse\necho never\n```\n\n"
                    "```sh\necho after > after.txt\n```\n")
    failure = run_page(str(page), str(tmp_path), reader_environment(str(tmp_path / "bin")))
    assert failure is not None and f"{page}:13 (sh): exit code 1" in failure, failure
    assert "never" not in failure.split("--- stdout (end)")[1]
    assert not (tmp_path / "after.txt").exists()
    page.write_text("```python\nimport no_such_module\n```\n")
    failure = run_page(str(page), str(tmp_path), reader_environment(str(tmp_path / "bin")))
    assert failure is not None and "ModuleNotFoundError" in failure, failure


def test_a_fence_without_language_or_end_is_found(tmp_path):
    page = tmp_path / "page.md"
    page.write_text("```\nls\n```\n  ```python\n  print(1)\n  ```\n")
    found = blocks(str(page))
    assert [(b.language, b.line, b.code) for b in found] == [("", 1, "ls\n"),
                                                              ("python", 4, "print(1)\n")]
    page.write_text("```` ```sh ```` in a sentence\n````sh\necho '```'\n```\n````\n")
    assert [(b.language, b.line) for b in blocks(str(page))] == [("sh", 2)]
    page.write_text("```sh\nls\n")
    with pytest.raises(ValueError, match="never closed"):
        blocks(str(page))


# docs/reference/laws.md against the registry.

LAWS_DOC = os.path.join(SOURCE, "docs", "reference", "laws.md")
LAW_HEADING = re.compile(r"^## Law `([^`]+)`", re.M)


def cells(row):
    """A Markdown table row's cells, `\\|` read as |, code spans without their backticks."""
    parts = re.split(r"(?<!\\)\|", row.strip())[1:-1]
    return [p.strip().replace("\\|", "|") for p in parts]


def documented_laws():
    """{law: (summary, [(key, unit, default, meaning), ...])} from docs/reference/laws.md: under
    each `## Law \\`NAME\\`` heading, the first line in italics is the registry's summary and the
    table with the columns key, unit, default, allowed, meaning the parameters."""
    text = open(LAWS_DOC, encoding="utf-8").read()
    laws = {}
    for match, end in zip(LAW_HEADING.finditer(text),
                          [m.start() for m in LAW_HEADING.finditer(text)][1:] + [len(text)]):
        body = text[match.end():end]
        summary = re.search(r"^\*(.+)\*$", body, re.M)
        rows = [cells(line) for line in body.splitlines() if line.startswith("|")]
        assert rows and rows[0] == ["key", "unit", "default", "allowed", "meaning"], match.group(1)
        params = [(r[0].strip("`"), r[1], r[2].strip("`"), r[4]) for r in rows[2:]]
        laws[match.group(1)] = (summary.group(1) if summary else None, params)
    return laws


def registered_laws():
    """{law: (summary, [(key, unit, default, meaning), ...])} from `stewartlab laws` (the
    defaults) and the bindings' law_info (keys, units and meanings as the registry holds them)."""
    import stewartlab as sl
    listing = subprocess.run([CLI, "laws"], capture_output=True, text=True, check=True).stdout
    listing = listing.splitlines()
    laws = {}
    for name in sl.laws():
        info = sl.law_info(name)
        header = f"{name}: {info['summary']}"
        assert header in listing, f"`stewartlab laws` lacks the line {header!r}"
        lines = iter(listing[listing.index(header) + 1:])
        params = []
        for p in info["parameters"]:
            line = next(lines)
            rest = line[2 + len(p["key"]):]
            assert line.startswith("  " + p["key"] + " ") and rest.endswith(p["meaning"]), line
            middle = rest[:len(rest) - len(p["meaning"])].rstrip()
            default = middle[:len(middle) - len(p["unit"])] if middle.endswith(p["unit"]) else middle
            params.append((p["key"], p["unit"], default.strip(), p["meaning"]))
        laws[name] = (info["summary"], params)
    return laws


def markdown_row(key, unit, default, meaning):
    escape = lambda s: s.replace("|", "\\|")  # noqa: E731
    return f"| `{key}` | {escape(unit)} | `{escape(default)}` | ... | {escape(meaning)} |"


def test_the_laws_reference_lists_every_registered_law_with_its_parameters():
    documented, registered = documented_laws(), registered_laws()
    assert sorted(documented) == sorted(registered), (
        f"docs/reference/laws.md has sections for {sorted(documented)}, the registry "
        f"{sorted(registered)}")
    for name, (summary, params) in registered.items():
        doc_summary, doc_params = documented[name]
        assert doc_summary == summary, f"{name}: the summary line should read: *{summary}*"
        expected = "\n".join(markdown_row(*p) for p in params)
        assert doc_params == params, f"{name}: its table's rows should read:\n{expected}"
