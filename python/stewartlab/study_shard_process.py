"""One shard of run_study(..., processes=N) (stewartlab.study_processes), in a child process:
`python3 -m stewartlab.study_shard_process` reads its job (JSON) on stdin, imports the modules
that registered the study's Python laws, loads the study again, and runs its shard into its
file. On stdout, one JSON object a line: {"done", "planned"} as trials are written, then
{"report": ...} or {"error": message}; what the laws print goes to stderr. Exit 0 done, 2 bad
input, 130 stopped by SIGINT (the finished trials stay in the file, which resume completes), 1
any other error (its traceback on stderr).
"""
import importlib
import importlib.util
import json
import os
import sys


CHANNEL = None  # to the parent (main())


def say(message):
    print(json.dumps(message), file=CHANNEL, flush=True)


def import_law_module(name, file):
    """The module `name` from `file`, as the parent imported it: by its name when the path
    finds that file (a package's module keeps its package), else from the file itself."""
    try:
        module = importlib.import_module(name)
        if os.path.realpath(getattr(module, "__file__", "") or "") == os.path.realpath(file):
            return
    except ImportError:
        pass
    spec = importlib.util.spec_from_file_location(name, file)
    if spec is None:
        from stewartlab import InputError
        raise InputError(f"{file}: not a Python file (it registered a law of the study)")
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    spec.loader.exec_module(module)


def run(job):
    import stewartlab as sl
    for name, file in job["law_modules"]:
        import_law_module(name, file)
    study = sl.load_study(**job["load_study"])
    if study.resolved_config != job["resolved_config"]:
        raise sl.InputError(f"{study.source}: the study (or its model or law files) changed "
                            "since load_study read it: load it again")
    report = sl._core.run_study(
        study, job["out"], threads=job["threads"], resume=job["resume"],
        overwrite=not job["resume"], shard=job["shard"], stop_wait=job["stop_wait"],
        progress=lambda done, planned: say({"done": done, "planned": planned}))
    say({"report": {"trials_total": report.trials_total,
                    "trials_in_file": report.trials_in_file, "trials_run": report.trials_run}})


def say_trials_in(path):
    """After a stop, the trials its file holds (those written during the stop included)."""
    import stewartlab.results as sr
    if os.path.exists(path):
        completeness = sr.open(path).completeness
        say({"done": completeness.trials_in, "planned": completeness.trials_planned})


def main():
    # The parent's channel: the process's stdout as it started, stdout itself then being
    # stderr, so that a law's print() (Python's or C's) cannot break a line of it.
    global CHANNEL
    CHANNEL = os.fdopen(os.dup(1), "w")
    os.dup2(2, 1)
    sys.stdout = sys.stderr
    from stewartlab import InputError as input_error
    job = json.load(sys.stdin)
    try:
        run(job)
    except KeyboardInterrupt:
        say_trials_in(job["out"])
        return 130
    except input_error as err:
        say({"error": str(err)})
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
