"""Batch runs of `hvsa approximate` over a directory of meshes.

    python3 -m hvsa.batch INPUT_DIR -o OUT_DIR (--k K | --tolerance T) [options] [-- CLI options]

Every mesh under INPUT_DIR (.off, .obj, .ply, .stl, recursively) runs the CLI
in a subprocess of its own, with its outputs in OUT_DIR/<its relative path
without extension>/, and gets one JSON line in OUT_DIR/results.jsonl. A run
that fails, crashes, hangs past --timeout or exceeds --memory-cap is recorded
and the batch goes on. A batch run again skips the meshes it has a line for.

Runs go to a local process pool, or with --scheduler to a Dask cluster, whose
workers must see INPUT_DIR, OUT_DIR and the CLI at the same paths as the
driver (a shared filesystem). Exit status: 0 when every mesh is ok, 1 when
some are not (their lines say why), 2 when the batch cannot start.
"""

import argparse
import fcntl
import os
import re
import shlex
import shutil
import subprocess
import sys
import time
from pathlib import Path

from . import batch_backends, batch_results

MESH_SUFFIXES = {".off", ".obj", ".ply", ".stl"}
RESULTS_NAME = "results.jsonl"
LOCK_NAME = ".hvsa-batch.lock"


EPILOG = """\
Options after -- are passed to `hvsa approximate` as they are.

OUT_DIR/results.jsonl gets one JSON object per mesh, as its run ends:
  mesh        path relative to INPUT_DIR (outputs in OUT_DIR/<path without extension>/)
  status      ok, error (the CLI failed), crashed (by a signal), timeout, memory
  k, energy   regions and energy of report.json (k: the requested one if not ok)
  errors      {projected, remeshed}: hausdorff, rms and both relative to the diagonal
  seconds     wall time of the run; also exit_code, signal, message (the CLI's
              error line), max_rss_mb, host
A mesh with a line is skipped when the batch is run again (--retry-failed:
unless it is not ok). Exit status: 0 all ok, 1 some not ok, 2 cannot start.
"""


class BatchError(Exception):
    """A reason the batch cannot start: printed as one line, exit status 2."""


def parse_args(argv):
    # Options after a bare "--" go to the CLI untouched.
    passthrough = []
    if "--" in argv:
        cut = argv.index("--")
        argv, passthrough = argv[:cut], argv[cut + 1:]
    p = argparse.ArgumentParser(prog="python3 -m hvsa.batch", description=__doc__.split("\n\n")[0],
                                epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("input_dir", metavar="INPUT_DIR", type=Path, help="meshes (.off .obj .ply .stl), recursively")
    p.add_argument("-o", "--output", metavar="OUT_DIR", type=Path, required=True,
                   help="results.jsonl and a directory of outputs per mesh")
    k = p.add_mutually_exclusive_group(required=True)
    k.add_argument("--k", type=positive_int, help="number of regions of every mesh")
    k.add_argument("--tolerance", type=float, metavar="T",
                   help="automatic k per mesh (-k auto --tolerance T); needs a CLI that has it")
    p.add_argument("--jobs", type=positive_int, default=None,
                   help="meshes run at once on this machine (default: the core count)")
    p.add_argument("--threads", type=positive_int, default=None,
                   help="--threads of each run (default: cores / jobs; on Dask: cores / worker threads)")
    p.add_argument("--scheduler", metavar="ADDRESS",
                   help="run on the Dask cluster at ADDRESS (tcp://host:8786) instead of a local pool")
    p.add_argument("--timeout", type=float, default=600.0, metavar="SECONDS",
                   help="wall time of one run before it is killed (default 600; 0: none)")
    p.add_argument("--memory-cap", type=parse_size, default=None, metavar="SIZE",
                   help="address-space limit (RLIMIT_AS) of one run, e.g. 4G or 512M (default: none);"
                        " it counts reserved space (thread stacks, malloc arenas), so leave headroom")
    p.add_argument("--retry-failed", action="store_true", help="run again the meshes whose line is not ok")
    p.add_argument("--hvsa", metavar="PATH", help="the hvsa CLI (default: $HVSA_CLI, the install's bin/hvsa, PATH)")
    p.add_argument("--cli-args", default="", metavar="ARGS",
                   help='more options of `hvsa approximate` in one string, e.g. --cli-args="--metric l2"')
    p.add_argument("-q", "--quiet", action="store_true", help="no progress on stderr")
    args = p.parse_args(argv)
    args.cli_args = shlex.split(args.cli_args) + passthrough
    if args.scheduler and args.jobs:
        p.error("--jobs is for the local pool; on Dask the workers' threads set the parallelism")
    return args


def positive_int(text):
    value = int(text)
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be at least 1, not {value}")
    return value


def parse_size(text):
    """'4G', '512M', '1.5g', '1000000' (bytes) -> bytes; powers of 1024."""
    match = re.fullmatch(r"\s*(\d+(?:\.\d+)?)\s*([kmgt]?)i?b?\s*", text, re.I)
    if not match:
        raise argparse.ArgumentTypeError(f"not a size: {text!r} (e.g. 4G, 512M)")
    scale = 1024 ** " kmgt".index(match.group(2).lower() or " ")
    return int(float(match.group(1)) * scale)


def find_cli(explicit):
    """--hvsa, else $HVSA_CLI, else bin/hvsa of the prefix the package is installed in, else PATH."""
    for origin, value in (("--hvsa", explicit), ("HVSA_CLI", os.environ.get("HVSA_CLI"))):
        if value:
            found = shutil.which(value) if os.sep not in value else value
            if not found or not os.access(found, os.X_OK) or os.path.isdir(found):
                raise BatchError(f"the hvsa CLI given by {origin} is not an executable: {value}")
            return os.path.abspath(found)
    # <prefix>/lib/python3*/{site,dist}-packages/hvsa/batch.py -> <prefix>/bin/hvsa
    for parent in Path(__file__).resolve().parents[1:5]:
        candidate = parent / "bin" / "hvsa"
        if candidate.is_file() and os.access(candidate, os.X_OK):
            return str(candidate)
    found = shutil.which("hvsa")
    if found:
        return os.path.abspath(found)
    raise BatchError("cannot find the hvsa CLI: pass --hvsa PATH or set HVSA_CLI, or put hvsa on PATH")


def cli_has_auto_k(cli):
    """Whether `hvsa approximate` takes -k auto --tolerance T, from its --help."""
    try:
        done = subprocess.run([cli, "approximate", "--help"], capture_output=True, text=True, timeout=60)
    except (OSError, subprocess.TimeoutExpired) as e:
        raise BatchError(f"cannot run {cli} approximate --help: {e}")
    if done.returncode != 0:
        raise BatchError(f"{cli} approximate --help failed with exit code {done.returncode}")
    text = done.stdout + done.stderr
    k_help = re.search(r"^\s*-k,.*?(?=^\s*-)", text, re.M | re.S)
    return (re.search(r"(?<![\w-])--tolerance(?![\w-])", text) is not None and
            k_help is not None and "auto" in k_help.group(0))


def find_meshes(input_dir, output_dir):
    """Relative paths of the meshes under input_dir, skipping output_dir if it is inside."""
    skip = os.path.realpath(output_dir)
    seen = set()  # (device, inode) of visited directories: symlinked loops end here
    meshes = []
    for root, dirs, files in os.walk(input_dir, followlinks=True):
        info = os.stat(root)
        if (info.st_dev, info.st_ino) in seen or os.path.realpath(root) == skip:
            dirs[:] = []
            continue
        seen.add((info.st_dev, info.st_ino))
        dirs.sort()
        for name in sorted(files):
            if Path(name).suffix.lower() in MESH_SUFFIXES:
                meshes.append(Path(root, name).relative_to(input_dir).as_posix())
    outputs = {}
    for mesh in meshes:
        key = str(Path(mesh).with_suffix(""))
        if key in outputs:
            raise BatchError(f"{outputs[key]} and {mesh} would share the output directory {key}/; rename one")
        outputs[key] = mesh
    return meshes


def lock_output(output_dir):
    """One driver per OUT_DIR: two would both append to results.jsonl."""
    handle = open(output_dir / LOCK_NAME, "w")
    try:
        fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        raise BatchError(f"another batch is running on {output_dir} (it holds {LOCK_NAME})")
    return handle  # the lock lasts as long as this file stays open


class Progress:
    def __init__(self, total, quiet):
        self.total, self.quiet = total, quiet
        self.done = self.failed = 0
        self.started = time.monotonic()

    def say(self, text):
        if not self.quiet:
            print(f"hvsa.batch: {text}", file=sys.stderr, flush=True)

    def finished(self, record):
        self.done += 1
        self.failed += record["status"] != "ok"
        detail = record["status"] if record["status"] == "ok" else f"{record['status']}: {record['message']}"
        self.say(f"{self.done}/{self.total} done, {self.failed} failed, {self.elapsed():.1f} s"
                 f" | {record['mesh']} {detail}")

    def elapsed(self):
        return time.monotonic() - self.started


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    try:
        return run(args)
    except BatchError as e:
        print(f"hvsa.batch: error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("hvsa.batch: interrupted; run the same command again to resume", file=sys.stderr, flush=True)
        # Not a normal exit: that would wait for the pool's running meshes.
        # The pool workers die with this process, and their runs with them
        # (batch_runner.die_with_parent); the written lines are on disk.
        os._exit(130)


def run(args):
    cli = find_cli(args.hvsa)
    auto_k = cli_has_auto_k(cli)
    if args.tolerance is not None and not auto_k:
        raise BatchError(f"--tolerance needs automatic k (-k auto --tolerance T), which {cli} does not have"
                         " (not in `hvsa approximate --help`); use --k K")
    if not args.input_dir.is_dir():
        raise BatchError(f"not a directory: {args.input_dir}")
    input_dir, output_dir = args.input_dir.resolve(), args.output.resolve()
    output_dir.mkdir(parents=True, exist_ok=True)
    lock = lock_output(output_dir)
    meshes = find_meshes(input_dir, output_dir)

    results = batch_results.ResultsFile(str(output_dir / RESULTS_NAME))
    done = results.load(redo=lambda record: args.retry_failed and record.get("status") != "ok")
    todo = [mesh for mesh in meshes if mesh not in done]
    # Largest first: the long runs start early instead of ending the batch alone.
    todo.sort(key=lambda mesh: -(input_dir / mesh).stat().st_size)

    if args.tolerance is not None:
        k, k_args = "auto", ["-k", "auto", "--tolerance", repr(args.tolerance)]
    else:
        k, k_args = args.k, ["-k", str(args.k)]
    cores = len(os.sched_getaffinity(0))
    jobs = args.jobs or cores
    threads = args.threads or (None if args.scheduler else max(1, cores // jobs))
    specs = [{"mesh": mesh, "path": str(input_dir / mesh), "output": str(output_dir / Path(mesh).with_suffix("")),
              "cli": cli, "k": k, "args": k_args + args.cli_args, "threads": threads,
              "timeout": args.timeout or None, "memory_cap": args.memory_cap} for mesh in todo]

    progress = Progress(len(specs), args.quiet)
    where = f"Dask at {args.scheduler}" if args.scheduler else f"{jobs} jobs x {threads} threads"
    progress.say(f"{len(meshes)} meshes, {len(meshes) - len(todo)} already done, {len(todo)} to run ({where})")
    if args.scheduler:
        runs = batch_backends.run_dask(specs, args.scheduler)
    else:
        runs = batch_backends.run_pool(specs, jobs)
    written, not_run = set(), 0
    try:
        for spec, record in runs:
            if record is None:
                not_run += 1
                continue
            if spec["mesh"] in written:  # a backend must never give two lines for one mesh
                continue
            written.add(spec["mesh"])
            results.append(record)
            done[spec["mesh"]] = record
            progress.finished(record)
    except batch_backends.BackendError as e:
        raise BatchError(str(e))
    finally:
        runs.close()
        results.close()
        lock.close()

    failed = sum(done[mesh]["status"] != "ok" for mesh in meshes if mesh in done)
    progress.say(f"finished in {progress.elapsed():.1f} s: {progress.done} run, {progress.failed} failed now,"
                 f" {failed} of {len(meshes)} meshes not ok in {output_dir / RESULTS_NAME}")
    if not_run:
        progress.say(f"{not_run} meshes were not run (the cluster went away): run again to resume")
    return 0 if failed == 0 and not not_run else 1


if __name__ == "__main__":
    sys.exit(main())
