#!/usr/bin/python3
"""Wall time of one study three ways, on a private one-node Slurm of this machine
(tests/python/slurm_cluster.py): one process (`stewartlab study`, every core), the job array of
scripts/slurm/study-array.sbatch with the dependent merge, and scripts/slurm/study-mpi.sbatch
over --ntasks=NTASKS; each submitted as the cluster docs write it, timed from submission to the
last job's end, and checked equal to the one-process file. The three ways take turns, REPEATS
rounds, so that a slow spell of a shared machine falls on each alike: compare within one run.

  bench/slurm_recipes.py BUILD_DIR SHARDS NTASKS REPEATS STUDY.toml [study options]
  e.g. bench/slurm_recipes.py build 4 2 1 studies/robustness.toml --plant task_space --trials 200
"""
import os
import shlex
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "tests", "python"))
from slurm_cluster import PrivateSlurm, submitted_job  # noqa: E402

COMPARE = os.path.join(ROOT, "scripts", "compare-results.py")
RECIPES = os.path.join(ROOT, "scripts", "slurm")


def main(argv):
    if len(argv) < 6:
        print(__doc__.strip().splitlines()[-1].strip(), file=sys.stderr)
        return 2
    cli = os.path.abspath(os.path.join(argv[1], "apps", "stewartlab"))
    shards, ntasks, repeats = int(argv[2]), int(argv[3]), int(argv[4])
    study = shlex.quote(os.path.abspath(argv[5]))
    options = " ".join(shlex.quote(a) for a in argv[6:])
    slurm = PrivateSlurm()
    slurm.start()
    try:
        with tempfile.TemporaryDirectory() as work:
            env = {"PATH": os.path.dirname(cli) + os.pathsep + os.environ["PATH"]}
            ways = {  # way: (its file, the docs' commands)
                "one process": ("one.h5", f"stewartlab study {study} --out one.h5 {options}"),
                f"array of {shards} + merge": ("array.h5", f"""
                    jid=$(sbatch --parsable --array=1-{shards} {RECIPES}/study-array.sbatch \\
                          {study} array {options})
                    sbatch --dependency=afterok:$jid {RECIPES}/study-merge.sbatch array {shards}
                    echo $jid"""),
                f"MPI, --ntasks={ntasks}": ("mpi.h5", f"""
                    sbatch --ntasks={ntasks} {RECIPES}/study-mpi.sbatch {study} mpi.h5 {options}
                    """),
            }
            print(f"load average {os.getloadavg()[0]:.1f} at the start; {os.cpu_count()} CPUs")
            times = {way: [] for way in ways}
            for _ in range(repeats):
                for way, (out, script) in ways.items():
                    for name in os.listdir(work):
                        if name.endswith(".h5") and name != "ref.h5":
                            os.remove(os.path.join(work, name))
                    start = time.time()
                    output = slurm.shell(script, cwd=work, extra_env=env, timeout=3600)
                    if "sbatch" in script:
                        jobs = {submitted_job(line) for line in output.strip().split("\n")}
                        states = slurm.wait(jobs, 3600, work)
                        if set(states.values()) != {"COMPLETED"}:
                            raise SystemExit(f"{way}: {states}")
                    times[way].append(time.time() - start)
                    if out == "one.h5":
                        os.replace(os.path.join(work, out), os.path.join(work, "ref.h5"))
                    else:
                        subprocess.run([COMPARE, os.path.join(work, "ref.h5"),
                                        os.path.join(work, out)], check=True)
            print(f"load average {os.getloadavg()[0]:.1f} at the end")
            print("| way | wall s (each round) | ratio to one process |")
            print("|---|---|---|")
            one = min(times["one process"])
            for way, ts in times.items():
                print(f"| {way} | {', '.join(f'{t:.1f}' for t in ts)} | {min(ts) / one:.2f} |")
    finally:
        slurm.stop()
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
