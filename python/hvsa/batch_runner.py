"""One mesh of a batch: run `hvsa approximate` in a subprocess, return its record.

This module is what runs on the process-pool workers and on Dask workers. It
uses only the standard library and is shipped to Dask workers by value, so a
worker needs neither the hvsa package nor its compiled module: only Python,
Dask and the CLI at the path the driver found.

A spec (a plain dict, so that it pickles anywhere) holds:
  mesh        the mesh's path relative to the input directory (its identity)
  path        the mesh's absolute path
  output      the absolute output directory of this mesh
  cli         the absolute path of the hvsa CLI
  k           the requested k (an int, or "auto")
  args        CLI options after MESH (-k ..., pass-through options)
  threads     the CLI's --threads, or None to leave it to the CLI / the options
  timeout     seconds before the run's process group is killed, or None
  memory_cap  bytes of address space (RLIMIT_AS) of the run, or None
"""

import json
import os
import re
import resource
import signal
import socket
import subprocess
import time

# The CLI's stdout and stderr of a run, kept next to its outputs.
LOG_NAME = "hvsa.log"

# Failures that mean the run ran out of memory: the CLI's own messages, and,
# under a cap, what the loader or a thread start says when RLIMIT_AS bites.
_MEMORY_MESSAGES = re.compile(r"out of memory|not enough memory|bad_alloc|cannot allocate memory", re.I)
_CAPPED_MESSAGES = re.compile(r"failed to map segment|pthread_create|resource temporarily unavailable", re.I)

_PR_SET_PDEATHSIG = 1


def build_command(spec):
    cmd = [spec["cli"], "approximate", spec["path"], "-o", spec["output"], *spec["args"]]
    if spec.get("threads") and not any(a.split("=")[0] == "--threads" for a in spec["args"]):
        cmd += ["--threads", str(spec["threads"])]
    if "-q" not in spec["args"] and "--quiet" not in spec["args"]:
        cmd.append("--quiet")  # the log then holds the error message only
    return cmd


def run_mesh(spec):
    """Runs one mesh to completion (or to its timeout) and returns its record."""
    started = time.monotonic()
    record = {"mesh": spec["mesh"], "status": None, "k": spec["k"] if spec["k"] != "auto" else None,
              "energy": None, "errors": None, "seconds": None, "exit_code": None, "signal": None,
              "message": None, "max_rss_mb": None, "host": socket.gethostname()}
    try:
        code, timed_out, usage = _run(spec)
    except OSError as e:  # the CLI vanished or the output directory cannot be made
        record.update(status="error", message=f"cannot run {spec['cli']}: {e}")
        record["seconds"] = round(time.monotonic() - started, 3)
        return record
    record["seconds"] = round(time.monotonic() - started, 3)
    record["max_rss_mb"] = round(usage.ru_maxrss / 1024.0, 1)  # ru_maxrss is in KiB on Linux
    record["exit_code"] = code
    message = _last_message(os.path.join(spec["output"], LOG_NAME))
    memory = bool(message) and (_MEMORY_MESSAGES.search(message) is not None or
                                (spec.get("memory_cap") and _CAPPED_MESSAGES.search(message) is not None))
    if timed_out:
        record.update(status="timeout", message=f"killed after the timeout of {spec['timeout']:g} s")
    elif code < 0:
        name = _signal_name(-code)
        fallback = f"killed by {name}" + (" (the kernel's OOM killer?)" if name == "SIGKILL" else "")
        record.update(status="memory" if memory else "crashed", signal=name, message=message or fallback)
    elif code > 0:
        record.update(status="memory" if memory else "error", message=message or f"exit code {code}")
    else:
        _read_report(os.path.join(spec["output"], "report.json"), record)
    return record


def _run(spec):
    """Returns (exit code or -signal, timed out, rusage) of the CLI run."""
    os.makedirs(spec["output"], exist_ok=True)
    # A report left by an earlier, interrupted or failed run must not pass for this one's.
    try:
        os.unlink(os.path.join(spec["output"], "report.json"))
    except FileNotFoundError:
        pass
    with open(os.path.join(spec["output"], LOG_NAME), "wb") as log:
        # A session of its own gives the run a process group to kill as a
        # whole, and keeps a Ctrl-C on the batch's terminal away from it.
        proc = subprocess.Popen(build_command(spec), stdin=subprocess.DEVNULL, stdout=log,
                                stderr=subprocess.STDOUT, start_new_session=True,
                                preexec_fn=_child_setup(spec.get("memory_cap"), os.getpid()))
    deadline = time.monotonic() + spec["timeout"] if spec.get("timeout") else None
    timed_out = False
    try:
        delay = 0.005
        while not _exited(proc.pid):
            if deadline is not None and time.monotonic() >= deadline:
                timed_out = True
                break
            time.sleep(delay)
            delay = min(2 * delay, 0.1)
    finally:
        # The leader, exited or not, is not reaped yet, so its pid still names
        # this group: killing the group reaches only the run's processes
        # (what it left behind, or everything on a timeout or an interrupt).
        _kill_group(proc.pid)
        _, status, usage = os.wait4(proc.pid, 0)
        proc.returncode = os.waitstatus_to_exitcode(status)  # reaped here, not by Popen
    return proc.returncode, timed_out, usage


def _exited(pid):
    # WNOWAIT leaves the child a zombie: see the group kill in _run.
    return os.waitid(os.P_PID, pid, os.WEXITED | os.WNOHANG | os.WNOWAIT) is not None


def _kill_group(pgid):
    try:
        os.killpg(pgid, signal.SIGKILL)
    except (ProcessLookupError, PermissionError):
        pass


def _child_setup(memory_cap, parent_pid):
    """The preexec function of a run: cap its address space, and have the
    kernel kill it when its parent dies (a killed batch or Dask worker then
    leaves no run behind that would race with the re-run of its mesh)."""
    import ctypes
    libc = ctypes.CDLL(None, use_errno=True)  # loaded before the fork, not in the child

    def setup():
        libc.prctl(_PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
        if os.getppid() != parent_pid:  # the parent died before the prctl
            os._exit(125)
        if memory_cap:
            resource.setrlimit(resource.RLIMIT_AS, (memory_cap, memory_cap))
    return setup


def _signal_name(number):
    try:
        return signal.Signals(number).name
    except ValueError:
        return f"signal {number}"


def _last_message(log_path, limit=300):
    """The CLI's one-line error: its last 'hvsa: error:' line, else the last line."""
    try:
        with open(log_path, "rb") as f:
            f.seek(max(0, os.fstat(f.fileno()).st_size - 65536))
            lines = [line.strip() for line in f.read().decode("utf-8", "replace").splitlines()]
    except OSError:
        return None
    lines = [line for line in lines if line]
    errors = [line for line in lines if "error:" in line]
    line = (errors or lines or [None])[-1]
    return line[:limit] if line else None


def _read_report(path, record):
    try:
        with open(path, encoding="utf-8") as f:
            report = json.load(f)
    except (OSError, ValueError) as e:
        record.update(status="error", message=f"the CLI exited 0 but its report.json is unreadable: {e}")
        return
    errors = {}
    for surface in ("projected", "remeshed"):
        error = (report.get(surface) or {}).get("error")
        if error:
            errors[surface] = {key: error.get(key) for key in
                               ("hausdorff", "hausdorff_relative", "rms", "rms_relative")}
    record.update(status="ok", k=report.get("regions", record["k"]), energy=report.get("energy"),
                  errors=errors or None)


def run_on_dask_worker(spec):
    """run_mesh on a Dask worker: without --threads from the user, the CLI's
    threads share the worker's cores among the worker's task threads."""
    if not spec.get("threads"):
        from distributed import get_worker
        worker = get_worker()
        state = getattr(worker, "state", worker)  # Worker.nthreads moved to Worker.state in 2022.x
        spec = dict(spec, threads=max(1, _cores() // max(1, state.nthreads)))
    return run_mesh(spec)


def _cores():
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:
        return os.cpu_count() or 1


def die_with_parent(parent_pid):
    """Process-pool initializer: a batch killed even by SIGKILL takes its pool
    workers along, and they their runs (see _child_setup)."""
    import ctypes
    ctypes.CDLL(None, use_errno=True).prctl(_PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
    if os.getppid() != parent_pid:
        os._exit(1)
