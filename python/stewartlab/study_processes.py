"""run_study on several processes: the study's trials split into N shards, each run by a child
Python process (stewartlab.study_shard_process) into a file of its own, then merged into the
file one process writes (the same datasets and values, wall times aside).

Why child Pythons and not the stewartlab command (--shard, or mpirun): a child must hold what
this interpreter holds. Laws registered here by importing a module are imported again by each
child, and the study is loaded again with load_study's own arguments, so the file records what
processes=1 records; the command would load such a law with --python-law, which records the
law file in the results file (a different file), and mpirun is not on every machine. Shards
need no MPI and their merge is exact.

The shards' files live in OUT.parts/ (shard-I-of-N.h5) until the merge, which removes them: a
stopped or failed run leaves them there, and resume=True (with the same processes) completes
them and merges.
"""
import json
import os
import shutil
import signal
import subprocess
import sys
import threading
import time
import tomllib

from . import _core

POLL_SECONDS = 0.1
# A child's exit codes after stop(): 130 from its own handler, -SIGINT when the signal came
# before it set one (while it imports).
STOPPED = (130, -signal.SIGINT)
PROGRESS_LINE_SECONDS = 2.0  # progress=True prints at most one line this often (and the last)


def run_study(study, out, *, processes=1, threads=0, resume=False, overwrite=False, trial=None,
              shard=None, stop_wait=30.0, progress=None):
    """Runs a Study into the results file `out`, as `stewartlab study` does.

    processes: 1 (default) runs it in this process (stewartlab._core.run_study, below); N > 1
    runs its trials on N child processes (at most one per trial), each with `threads` worker
    threads (0: this process's cores shared among them; one for a study with a Python law,
    whose calls take turns within a process), and merges their files into `out`: the
    same file as one process.
    The children import again every module whose import registered a Python law the study uses
    (register_law), and load the study again from its file with the same arguments (a study file
    edited since load_study is refused); a law registered in __main__ (a script, an interactive
    session, a notebook) cannot be imported again and is refused: put it in a file and import
    it, or name the file in the study's python_laws.

    progress: None (quiet), True (a line on stderr every few seconds) or a callable
    progress(trials_done, trials_planned). Ctrl-C stops every process as on the command line
    (stop_wait seconds for the running trials, a second Ctrl-C: none) and raises
    KeyboardInterrupt; the finished trials stay in OUT.parts/, which resume=True (same
    processes) completes. resume and overwrite exclude each other; trial and shard are for one
    process. Bad values raise InputError (a ValueError). Returns a StudyReport.
    """
    if isinstance(processes, bool) or not isinstance(processes, int) or processes < 1:
        raise _core.InputError(f"run_study: processes must be a whole number of at least 1, got "
                               f"{processes!r}")
    tell = progress_printer(out) if progress is True else progress or None
    if tell is not None and not callable(tell):
        raise _core.InputError("run_study: progress must be None, True or callable as "
                               "progress(trials_done, trials_planned)")
    if processes == 1:
        return _core.run_study(study, out, threads=threads, resume=resume, overwrite=overwrite,
                               trial=trial, shard=shard, stop_wait=stop_wait, progress=tell)
    for name, value in (("trial", trial), ("shard", shard)):
        if value is not None:
            raise _core.InputError(f"run_study: {name} runs in one process: pass processes=1 "
                                   f"with {name}={value!r}")
    # _core.run_study's checks, here before any child starts: a child's refusal would stop the
    # others while they start.
    _core._check_run_study_arguments(threads, resume, overwrite, trial, shard, stop_wait, tell)
    _core._check_study_output(study, out)
    count = min(processes, study.trials)
    if threads == 0:  # the cores this process may use, shared out (the file is the same); one
        # per process for a Python law, whose calls take turns within a process
        threads = _core._worker_threads(study, 0, len(os.sched_getaffinity(0)) // count)
    job = shard_job(study, threads, stop_wait)
    parts = os.path.abspath(out) + ".parts"
    shard_files = [os.path.join(parts, f"shard-{i}-of-{count}.h5") for i in range(1, count + 1)]
    if resume and not os.path.isdir(parts):
        # A file one process wrote has one writer: it is completed here, on one process (which
        # also rebuilds a file from its journal, and refuses when there is nothing to resume).
        return _core.run_study(study, out, threads=threads, resume=True, stop_wait=stop_wait,
                               progress=tell)
    if resume:
        check_parts_count(parts, count)
    elif os.path.exists(parts) and not overwrite:
        raise _core.InputError(f"{parts} holds the shards of a stopped run of this file: pass "
                               "resume=True to complete them or overwrite=True to start again")
    else:
        _core._check_study_output(study, out, overwrite=overwrite)  # a file or journal there
        shutil.rmtree(parts, ignore_errors=True)
    os.makedirs(parts, exist_ok=True)
    try:
        reports = run_children(job, study.trials, shard_files, resume, tell, out, parts)
    except Exception:
        if not any(os.path.exists(f) for f in shard_files):
            shutil.rmtree(parts)  # refused before any shard began (a bad value): nothing to keep
        raise
    # A parts folder exists only for a run allowed to replace `out` (overwrite, or no `out`).
    _core.merge_results(out, shard_files, overwrite=True)
    shutil.rmtree(parts)
    return _core.StudyReport(trials_total=sum(r["trials_total"] for r in reports),
                             trials_in_file=sum(r["trials_in_file"] for r in reports),
                             trials_run=sum(r["trials_run"] for r in reports), interrupted=False)


def progress_printer(out):
    """progress=True: a line on stderr at most every PROGRESS_LINE_SECONDS, and the last one."""
    last = [0.0]

    def tell(done, planned):
        now = time.monotonic()
        if done == planned or now - last[0] >= PROGRESS_LINE_SECONDS:
            last[0] = now
            print(f"run_study: {done}/{planned} trials in {out}", file=sys.stderr, flush=True)
    return tell


def check_parts_count(parts, count):
    """resume with the processes that wrote the parts: a shard's file holds its share alone."""
    found = sorted(name for name in os.listdir(parts) if name.endswith(".h5"))
    other = [name for name in found if not name.endswith(f"-of-{count}.h5")]
    if other:
        raise _core.InputError(f"{parts} holds the shards of a run on another number of "
                               f"processes ({other[0]}): resume it with that number, or pass "
                               f"overwrite=True to start again")


def law_modules(study):
    """The modules (name, file) whose import registered the study's Python laws, except those of
    its python_laws key (load_study imports them again itself). A law registered in __main__ or
    with no file is refused, naming it."""
    config = tomllib.loads(study.resolved_config)
    own_files = {os.path.realpath(f) for f in config.get("study", {}).get("python_laws", [])}
    modules = []
    for controller in study.controllers:
        origin = _core._law_origin(controller["law"])
        if origin is None:
            continue  # a built-in law, or a plugin's, which load_study loads again
        name, file = origin
        if name == "__main__" or file is None:
            raise _core.InputError(
                f"run_study: law \"{controller['law']}\" (controller {controller['name']}) was "
                f"registered in {name} ({file or 'no file'}), which the other processes cannot "
                "import again without running it: put the law and its register_law call in a "
                "file and import it, or name the file in the study's python_laws")
        file = os.path.realpath(file)
        if file not in own_files and [name, file] not in modules:
            modules.append([name, file])
    return modules


def shard_job(study, threads, stop_wait):
    """What each child needs, but its shard: the modules to import, load_study's arguments and
    the resolved configuration it must find again."""
    arguments = getattr(study, "_load_arguments", None)
    if arguments is None:
        raise _core.InputError("run_study: processes need a Study from load_study()")
    return {"law_modules": law_modules(study), "load_study": arguments,
            "directory": study._load_directory,
            "resolved_config": study.resolved_config, "threads": threads,
            "stop_wait": stop_wait}


def child_environment():
    """This interpreter's import path for the child: its law modules and this package ("" is
    the working directory)."""
    return dict(os.environ, PYTHONPATH=os.pathsep.join(os.path.abspath(p) for p in sys.path))


class Child:
    """One shard's process, its progress read from its stdout by a thread of its own."""

    def __init__(self, job, shard, out, resume, planned):
        self.process = subprocess.Popen(
            [sys.executable, "-m", "stewartlab.study_shard_process"], stdin=subprocess.PIPE,
            stdout=subprocess.PIPE, text=True, env=child_environment(),  # stderr: this one's
            cwd=job["directory"],  # load_study's: the study's relative paths resolve as then
            # Its own session: a terminal's Ctrl-C reaches this process alone, which passes it
            # on once (a second signal to a child would abandon its running trials).
            start_new_session=True)
        self.shard, self.out = shard, out
        self.done, self.planned, self.report, self.error = 0, planned, None, None
        self.process.stdin.write(json.dumps(dict(job, shard=shard, out=out, resume=resume)))
        self.process.stdin.close()
        self.reader = threading.Thread(target=self.read, daemon=True)
        self.reader.start()

    def read(self):
        for line in self.process.stdout:
            message = json.loads(line)
            if "report" in message:
                self.report = message["report"]
            elif "error" in message:
                self.error = message["error"]
            else:
                self.done, self.planned = message["done"], message["planned"]

    def failed(self):
        return self.process.poll() not in (None, 0) + STOPPED

    def stop(self):
        if self.process.poll() is None:
            self.process.send_signal(signal.SIGINT)

    def finish(self):
        self.reader.join()
        return self.process.wait()


def run_children(job, trials, shard_files, resume, tell, out, parts):
    """Runs every shard's child, telling `tell` the trials done over all of them. A signal, a
    child's failure or an exception of `tell` stops the others as Ctrl-C stops a study; then it
    raises the child's error, the exception, or KeyboardInterrupt."""
    count = len(shard_files)
    children = []
    try:
        for i, path in enumerate(shard_files, start=1):
            children.append(Child(job, f"{i}/{count}", path, resume and os.path.exists(path),
                                  (trials - i) // count + 1))  # shard I/N's (runner/shard.hpp)
    except BaseException:  # a signal or a failure to start one: none is left running alone
        for c in children:
            c.stop()
            c.finish()
        raise
    signals, raised, told, stopping, first_failed = 0, None, None, False, None
    while any(c.process.poll() is None for c in children):
        try:
            time.sleep(POLL_SECONDS)
            failing = None if stopping else next((c for c in children if c.failed()), None)
            if failing is not None:
                first_failed = failing
                stopping = True
                for c in children:
                    c.stop()
            state = (sum(c.done for c in children), sum(c.planned for c in children))
            if tell is not None and state != told:
                told = state
                tell(*state)
        except KeyboardInterrupt:  # each one passed on: a second one abandons running trials
            signals += 1
            stopping = True
            for c in children:
                c.stop()
        except Exception as err:  # tell's: stop as on a signal, raise it once they stopped
            raised = raised or err
            stopping = True
            for c in children:
                c.stop()
    codes = [c.finish() for c in children]
    failed = [c for c, code in zip(children, codes) if code not in (0,) + STOPPED]
    if failed:
        child = first_failed or failed[0]  # the cause, not a child stopped for it
        message = child.error or (f"exit code {child.process.returncode} (its error is above, "
                                  "on stderr)")
        error = _core.InputError if child.error is not None else RuntimeError
        kept = any(os.path.exists(f) for f in shard_files)
        raise error(f"run_study: shard {child.shard} ({child.out}): {message}" +
                    (f"; the finished trials of every shard stay in {parts} (resume=True "
                     "completes them)" if kept else ""))
    if raised is not None:
        raise raised
    if signals or any(code in STOPPED for code in codes):
        done = sum(c.done for c in children)
        raise KeyboardInterrupt(f"run_study stopped by a signal: {done} finished trials are in "
                                f"the {count} shard files in {parts}; run_study(..., "
                                f"processes={count}, resume=True) completes {out}")
    state = (sum(c.report["trials_in_file"] for c in children),
             sum(c.report["trials_total"] for c in children))
    if tell is not None and state != told:
        tell(*state)
    return [c.report for c in children]
