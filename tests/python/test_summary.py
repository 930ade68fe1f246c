"""One summary of a results file: what `stewartlab study` prints when it ends is what `stewartlab
info` prints of the same file, character for character, and the report's first table holds the
same cells. For the paper study (one trial, beside the paper's Table 1), a study of several
trials with failed runs, a sweep, a partial file, and shards against their merge.

Run by ctest with STEWARTLAB_CLI and STEWARTLAB_SOURCE_DIR set."""
import html
import os
import re
import shutil
import subprocess
import sys

import h5py

from results_support import PLATE_STUDY, REPORT, SANITIZED, SOURCE, TempDirTest, run

sys.path.insert(0, os.path.join(SOURCE, "python"))  # the package the report's modules use
sys.path.insert(0, os.path.join(SOURCE, "apps", "report"))
from stewartlab_report import label  # noqa: E402  (how the report names a controller)

PAPER = os.path.join(SOURCE, "studies", "paper.toml")
# The summary's columns, as `info` heads them; the report's first table has the same ones.
COLUMNS = (["controller", "law", "ok/runs", "failed % (95% CI)"]
           + [f"itse {a}" for a in ("X", "Y", "Z", "alpha", "beta", "gamma")]
           + ["final |e|max", "peak force", "wall s", "failed runs"])
WALL = COLUMNS.index("wall s")


def controllers_of(path):
    with h5py.File(path, "r") as f:
        return [str(c) for c in f.attrs["controllers"]]


def cli_table(text, count):
    """The `count` rows of the summary's table in `info`'s or `study`'s output, as cells cut at
    the header's columns."""
    lines = text.splitlines()
    head = next(i for i, line in enumerate(lines) if line.startswith("controller "))
    starts = [lines[head].index(name) for name in COLUMNS]
    rows = []
    for line in lines[head + 1:head + 1 + count]:
        for start in starts[1:]:
            assert line[start - 1] == " ", f"a cell runs into column {start}: {line!r}"
        rows.append([line[a:b].strip() for a, b in zip(starts, starts[1:] + [len(line)])])
    return rows


def report_tables(out):
    """The report page's tables after "Summary over": each a list of rows of cell texts."""
    with open(os.path.join(out, "index.html"), encoding="utf-8") as stream:
        page = stream.read()
    page = page[page.index("<h2>Summary over"):]
    tables = []
    for table in re.findall(r"<table>(.*?)</table>", page):
        tables.append([[html.unescape(cell) for cell in re.findall(r"<t[dh]>(.*?)</t[dh]>", row)]
                       for row in re.findall(r"<tr>(.*?)</tr>", table)])
    return tables


class SummaryTest(TempDirTest):
    def study(self, name, *args):
        """Runs a study into NAME.h5; returns its path and what it printed."""
        out = self.path(name + ".h5")
        done = run("study", *args, "--out", out, "--quiet")
        self.assertEqual(done.returncode, 0, done.stderr)
        return out, done.stdout

    def info(self, path):
        done = run("info", path)
        self.assertEqual(done.returncode, 0, done.stderr)
        return done.stdout

    def report(self, path):
        out = path + ".report"
        done = subprocess.run([REPORT, path, "--out", out], capture_output=True, text=True,
                              timeout=600)
        self.assertEqual(done.returncode, 0, done.stderr)
        return report_tables(out)

    def assert_one_summary(self, path, printed):
        """`study`'s output is `info`'s, and the report's first table has its cells; returns
        info's table."""
        info = self.info(path)
        self.assertEqual(printed, info)
        controllers = controllers_of(path)
        table = cli_table(info, len(controllers))
        self.assertEqual([row[0] for row in table], controllers)
        if SANITIZED:  # the report is Python, which the sanitizers do not see
            return table, info
        first = self.report(path)[0]
        self.assertEqual(len(first), 1 + len(controllers))
        for ours, theirs in zip(table, first[1:]):
            self.assertEqual([label(ours[0])] + ours[1:], theirs)
        return table, info

    def wild_study(self, name, trials):
        """The plate study's computed torque beside a law that throws a leg out of its stroke on
        every trial (a study's [controllers] replace those of the study it extends)."""
        path = self.path(name + ".toml")
        with open(path, "w") as stream:
            stream.write(f'extends = "{PLATE_STUDY}"\nname = "{name}"\ntrials = {trials}\n'
                         '[controllers.computed_torque]\n'
                         '[controllers.wild]\nlaw = "tsmc_prototype"\nk1 = 1e12\n')
        return path

    def test_the_paper_study_with_its_table_1(self):
        # The task-space plant: the same closed chain, faster (its trial 0 is checked on Simbody).
        path, printed = self.study("paper", PAPER, "--plant", "task_space")
        table, info = self.assert_one_summary(path, printed)
        self.assertIn("trials: 1 of 1 (complete)", info)
        self.assertTrue(all(row[2] == "1/1" and row[3] == "0 (0.0-97.5)" for row in table), info)
        self.assertIn("cross-check against Simbody: 1 run(s) checked", info)
        self.assertIn("beside the paper's Table 1", info)
        # The Table 1 rows: the ITSE of each law and the RN/TSMC ratio, as the report gives them.
        lines = info.splitlines()
        start = next(i for i, line in enumerate(lines) if "beside the paper's Table 1" in line)
        ours = [line.split("|") for line in lines[start + 3:start + 9]]
        if SANITIZED:
            return
        theirs = next(t for t in self.report(path) if t[0][0] == "axis")[1:]
        self.assertEqual(len(theirs), 6)
        for cli, page in zip(ours, theirs):
            self.assertEqual(cli[0].strip(), page[0])
            for here, shown in zip(cli[1].split(), page[1:4]):
                self.assertAlmostEqual(float(here) / float(shown), 1.0, delta=5e-3)
            self.assertEqual(cli[3].split(")")[0].strip() + ")", page[7])

    def test_several_trials_with_failed_runs(self):
        path, printed = self.study("wild", self.wild_study("wild", 12))
        table, info = self.assert_one_summary(path, printed)
        wild = table[-1]
        self.assertEqual(wild[:4], ["wild", "tsmc_prototype", "0/12", "100 (73.5-100.0)"])
        self.assertEqual(wild[-1], "12 stroke_limit")
        self.assertEqual(table[0][2:4], ["12/12", "0 (0.0-26.5)"])
        # Why: the first ten failed runs, in trial order, then a count of the others.
        failed = [line for line in info.splitlines() if line.startswith("trial ")]
        self.assertEqual([line.split(",")[0] for line in failed],
                         [f"trial {k}" for k in range(10)])
        self.assertTrue(all(", wild: stroke_limit: " in line for line in failed), failed)
        self.assertIn("(and 2 more failed runs)", info)

    def test_a_sweep(self):
        study = self.path("sweep.toml")
        with open(study, "w") as stream:
            stream.write(f'extends = "{PLATE_STUDY}"\nname = "sweep"\ntrials = 4\n[sweep]\n'
                         '"controllers.tsmc_prototype.k1" = [2000.0, 1e12]\n'
                         '"controllers.tsmc_prototype.epsilon" = [1e-2, 1e-3]\n')
        path, printed = self.study("sweep", study)
        table, _ = self.assert_one_summary(path, printed)
        names = [row[0] for row in table]
        self.assertEqual(len(names), 5, names)  # four variants and computed_torque
        self.assertIn("tsmc_prototype[k1=2000,epsilon=0.01]", names)
        diverging = [row for row in table if row[0].startswith("tsmc_prototype[k1=1")]
        self.assertEqual([row[1:3] for row in diverging], [["tsmc_prototype", "0/4"]] * 2, table)

    def test_a_partial_file_counts_its_whole_trials(self):
        whole, _ = self.study("whole", self.wild_study("cut", 12))
        cut = self.path("cut.h5")
        shutil.copyfile(whole, cut)
        with h5py.File(cut, "r+") as f:  # as a kill leaves it: 5 whole trials, a sixth begun
            f["trials/id"].resize(5, axis=0)
        info = self.info(cut)
        self.assertIn("trials: 5 of 12 (incomplete: stopped or still running)", info)
        table = cli_table(info, 2)
        self.assertEqual([row[2] for row in table], ["5/5", "0/5"])
        first = [] if SANITIZED else self.report(cut)[0][1:]
        for ours, theirs in zip(table, first):
            self.assertEqual([label(ours[0])] + ours[1:], theirs)

    def test_shards_and_their_merge(self):
        study = self.wild_study("sharded", 6)
        whole, printed = self.study("all", study)
        self.assert_one_summary(whole, printed)
        shards = []
        for index in (1, 2):
            shard, printed = self.study(f"shard{index}", study, "--shard", f"{index}/2")
            _, info = self.assert_one_summary(shard, printed)
            self.assertIn("trials: 3 of 3 (complete); signals kept for ", info)
            self.assertIn(f"shard {index} of 2 (the trials with id % 2 == {index - 1})", info)
            # A shard's rows are its own trials: 1, 3, 5 for the second.
            failed = [line.split(",")[0] for line in info.splitlines()
                      if line.startswith("trial ")]
            self.assertEqual(failed, [f"trial {k}" for k in range(index - 1, 6, 2)])
            shards.append(shard)
        merged = self.path("merged.h5")
        done = run("merge", merged, *shards)
        self.assertEqual(done.returncode, 0, done.stderr)
        # The merge's summary is the whole study's, wall times and the header aside.
        def cells(path):
            info = self.info(path)
            return info.splitlines()[1:], [row[:WALL] + row[WALL + 1:]
                                           for row in cli_table(info, 2)]
        lines_merged, table_merged = cells(merged)
        lines_whole, table_whole = cells(whole)
        self.assertEqual(table_merged, table_whole)
        self.assertEqual(lines_merged[0], lines_whole[0])  # trials: 6 of 6 (complete) ...
        self.assertEqual([line for line in lines_merged if line.startswith("trial ")],
                         [line for line in lines_whole if line.startswith("trial ")])


if __name__ == "__main__":
    import unittest
    unittest.main()
