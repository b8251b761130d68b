"""Tests of `python3 -m hvsa.batch`, run as a subprocess against the real CLI
($HVSA_CLI, else build/release/hvsa) and against wrapper scripts around it that
crash, hang, or sleep so that a batch can be killed in the middle."""

import json
import math
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

PYTHON_DIR = Path(__file__).resolve().parents[1]
REPO = PYTHON_DIR.parent
# Debian's python3 (numpy, dask); the one first on PATH may lack them.
PYTHON = "/usr/bin/python3" if os.path.exists("/usr/bin/python3") else sys.executable
FAST = ["--cli-args", "--error-samples 2000"]  # error sampling dominates small runs


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("HVSA_CLI") or str(REPO / "build" / "release" / "hvsa")
    if not os.access(path, os.X_OK):
        pytest.skip("no hvsa CLI: set HVSA_CLI")
    return os.path.abspath(path)


# --- meshes -----------------------------------------------------------------

def write_off(path, triangles):
    """Writes triangles (corner coordinates) as OFF, welding equal corners."""
    index, vertices, faces = {}, [], []
    for triangle in triangles:
        face = []
        for corner in triangle:
            key = tuple(round(c, 9) + 0.0 for c in corner)
            if key not in index:
                index[key] = len(vertices)
                vertices.append(key)
            face.append(index[key])
        faces.append(face)
    path.parent.mkdir(parents=True, exist_ok=True)
    lines = ["OFF", f"{len(vertices)} {len(faces)} 0"]
    lines += [f"{x:.9g} {y:.9g} {z:.9g}" for x, y, z in vertices]
    lines += [f"3 {a} {b} {c}" for a, b, c in faces]
    path.write_text("\n".join(lines) + "\n")


def box(n=10):
    """Unit cube, each side an n x n grid of quads: 12 n^2 triangles."""
    triangles = []
    for axis in range(3):
        for side in (0.0, 1.0):
            for i in range(n):
                for j in range(n):
                    def point(u, v):
                        p = [0.0, 0.0, 0.0]
                        p[axis], p[(axis + 1) % 3], p[(axis + 2) % 3] = side, u / n, v / n
                        return tuple(p)
                    a, b, c, d = point(i, j), point(i + 1, j), point(i + 1, j + 1), point(i, j + 1)
                    triangles += [(a, b, c), (a, c, d)] if side else [(a, c, b), (a, d, c)]
    return triangles


def cylinder(segments=48, rings=8):
    """Closed cylinder, radius 0.5, height 1, capped by fans."""
    ring = [(0.5 * math.cos(2 * math.pi * s / segments), 0.5 * math.sin(2 * math.pi * s / segments))
            for s in range(segments)]
    triangles = []
    for r in range(rings):
        z0, z1 = r / rings, (r + 1) / rings
        for s in range(segments):
            (x0, y0), (x1, y1) = ring[s], ring[(s + 1) % segments]
            triangles += [((x0, y0, z0), (x1, y1, z0), (x1, y1, z1)), ((x0, y0, z0), (x1, y1, z1), (x0, y0, z1))]
    for s in range(segments):
        (x0, y0), (x1, y1) = ring[s], ring[(s + 1) % segments]
        triangles += [((0, 0, 0), (x1, y1, 0), (x0, y0, 0)), ((0, 0, 1), (x0, y0, 1), (x1, y1, 1))]
    return triangles


def icosphere(subdivisions=3):
    """Unit sphere from a subdivided icosahedron: 20 * 4^subdivisions triangles."""
    t = (1 + 5 ** 0.5) / 2
    v = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t),
         (0, -1, -t), (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    f = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2),
         (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5),
         (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]

    def unit(p):
        norm = math.sqrt(sum(c * c for c in p))
        return tuple(c / norm for c in p)
    triangles = [tuple(unit(v[i]) for i in face) for face in f]
    for _ in range(subdivisions):
        finer = []
        for a, b, c in triangles:
            ab, bc, ca = (unit(tuple((p + q) / 2 for p, q in zip(x, y))) for x, y in ((a, b), (b, c), (c, a)))
            finer += [(a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca)]
        triangles = finer
    return triangles


def make_inputs(root, names):
    """name -> shape by its stem's prefix (box, cylinder, icosphere); 'broken' is not a mesh."""
    shapes = {"box": box, "cylinder": cylinder, "icosphere": icosphere}
    for name in names:
        path = root / name
        if "broken" in name:
            path.parent.mkdir(parents=True, exist_ok=True)
            # Padded to be the largest file: the batch runs largest first, so
            # this failure comes before the other runs, which must still happen.
            path.write_text("OFF\n10 10 0\n1 2\n" + "0 0 0\n" * 100000)
            continue
        stem = path.stem.split("_")[-1].rstrip("0123456789")
        write_off(path, shapes[stem]())
    return root


# --- running the batch ----------------------------------------------------------

def batch_env(cli, **extra):
    env = dict(os.environ, PYTHONPATH=str(PYTHON_DIR), HVSA_CLI=cli)
    env.update(extra)
    return env


def run_batch(args, env, timeout=120):
    return subprocess.run([PYTHON, "-m", "hvsa.batch", *map(str, args)], env=env, capture_output=True,
                          text=True, timeout=timeout)


def start_batch(args, env):
    # A session of its own: the test kills the driver's whole process group.
    return subprocess.Popen([PYTHON, "-m", "hvsa.batch", *map(str, args)], env=env, start_new_session=True,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)


def read_lines(path):
    """Every line of results.jsonl parsed (a torn line fails the test)."""
    if not path.exists():
        return []
    data = path.read_bytes()
    assert not data or data.endswith(b"\n"), f"torn last line: {data[-80:]!r}"
    return [json.loads(line) for line in data.splitlines()]


def by_mesh(records):
    meshes = [r["mesh"] for r in records]
    assert len(meshes) == len(set(meshes)), f"duplicate lines: {sorted(meshes)}"
    return {r["mesh"]: r for r in records}


def wait_for(condition, timeout, what):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        result = condition()
        if result:
            return result
        time.sleep(0.02)
    pytest.fail(f"timed out waiting for {what}")


def write_wrapper(path, real, sleep=0.0, markers=None, hang_pid=None):
    """A stand-in CLI: for a mesh named *crash* it dies of SIGSEGV, for *hang*
    it sleeps (in a child, so that only a group kill ends both), else it
    marks its start (markers/<mesh>.<parent pid>), sleeps and execs the real CLI."""
    lines = ["#!/bin/sh", "mesh=", 'for a in "$@"; do case "$a" in *.off) mesh=$(basename "$a");; esac; done',
             'case "$mesh" in',
             "  *crash*) kill -SEGV $$ ;;",
             f"  *hang*) sleep 1000 & echo $! > '{hang_pid or '/dev/null'}'; wait; exit 0 ;;",
             "esac"]
    if markers:
        lines.append(f'[ -n "$mesh" ] && touch "{markers}/$mesh.$PPID"')
    if sleep:
        lines.append(f'[ -n "$mesh" ] && sleep {sleep}')
    lines.append(f'exec "{real}" "$@"')
    path.write_text("\n".join(lines) + "\n")
    path.chmod(0o755)
    return path


def live_processes_mentioning(text):
    found = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                if text in (entry / "cmdline").read_bytes().decode(errors="replace"):
                    found.append(int(entry.name))
            except OSError:
                pass
    return found


# --- tests ----------------------------------------------------------------------

MESHES = ["box.off", "cylinder.off", "sub/icosphere.off", "broken.off"]


def test_pool_records_every_mesh_and_goes_past_a_broken_one(tmp_path, cli):
    inputs = make_inputs(tmp_path / "in", MESHES)
    out = tmp_path / "out"
    done = run_batch([inputs, "-o", out, "--k", 8, "--jobs", 2, "--threads", 1, *FAST], batch_env(cli))
    assert done.returncode == 1, done.stderr  # 1: the batch finished, some mesh failed
    assert "4/4 done, 1 failed" in done.stderr
    records = by_mesh(read_lines(out / "results.jsonl"))
    assert sorted(records) == sorted(MESHES)

    broken = records["broken.off"]
    assert broken["status"] == "error" and broken["exit_code"] == 1
    assert "broken.off" in broken["message"] and broken["message"].startswith("hvsa: error:")
    for mesh in ("box.off", "cylinder.off", "sub/icosphere.off"):
        record = records[mesh]
        assert record["status"] == "ok", record
        assert record["k"] == 8 and isinstance(record["energy"], float) and record["energy"] >= 0
        assert isinstance(record["errors"]["projected"]["hausdorff"], float)
        assert isinstance(record["errors"]["remeshed"]["rms"], float)
        assert record["seconds"] > 0
    report = json.loads((out / "sub" / "icosphere" / "report.json").read_text())
    assert report["energy"] == records["sub/icosphere.off"]["energy"]
    assert report["projected"]["error"]["samples"][0] < 10000  # --cli-args reached the CLI


def test_resume_skips_done_meshes_and_retry_failed_redoes_only_failures(tmp_path, cli):
    inputs = make_inputs(tmp_path / "in", MESHES)
    out = inputs / "out"  # inside the input: its .ply outputs must not become meshes
    args = [inputs, "-o", out, "--k", 8, "--jobs", 2, "--threads", 1, *FAST]
    run_batch(args, batch_env(cli))
    results = out / "results.jsonl"
    reports = sorted(out.rglob("report.json"))
    assert len(reports) == 3
    before = results.read_bytes(), results.stat().st_mtime_ns, [r.stat().st_mtime_ns for r in reports]

    again = run_batch(args, batch_env(cli))
    assert again.returncode == 1, again.stderr
    assert "4 meshes, 4 already done, 0 to run" in again.stderr
    assert (results.read_bytes(), results.stat().st_mtime_ns, [r.stat().st_mtime_ns for r in reports]) == before

    retry = run_batch(args + ["--retry-failed"], batch_env(cli))
    assert "4 meshes, 3 already done, 1 to run" in retry.stderr
    records = by_mesh(read_lines(results))
    assert sorted(records) == sorted(MESHES) and records["broken.off"]["status"] == "error"
    assert [r.stat().st_mtime_ns for r in reports] == before[2]  # the ok ones were not redone


def test_killed_batch_resumes_with_every_mesh_once(tmp_path, cli):
    names = ["box.off", "cylinder.off", "icosphere.off", "a_box2.off", "sub/a_cylinder2.off", "sub/a_icosphere2.off"]
    inputs = make_inputs(tmp_path / "in", names)
    out = tmp_path / "out"
    slow = write_wrapper(tmp_path / "slow_hvsa", cli, sleep=0.5)
    batch = start_batch([inputs, "-o", out, "--k", 8, "--jobs", 2, "--threads", 1, "--hvsa", slow, *FAST],
                        batch_env(cli))
    try:
        wait_for(lambda: len(read_lines(out / "results.jsonl")) >= 1, 60, "a first line")
    finally:
        os.killpg(batch.pid, signal.SIGKILL)
        batch.wait()
    first = (out / "results.jsonl").read_bytes()
    assert 1 <= len(first.splitlines()) < len(names), "the kill came after the batch had finished"
    # No run of the killed batch lives on (it would race with its mesh's re-run).
    wait_for(lambda: not live_processes_mentioning(str(inputs)), 5, "the killed batch's runs to die")

    # A kill in the middle of a write leaves a torn line: the resume must drop it.
    with open(out / "results.jsonl", "ab") as f:
        f.write(b'{"mesh": "box.off", "stat')
    resumed = run_batch([inputs, "-o", out, "--k", 8, "--jobs", 2, "--threads", 1, *FAST], batch_env(cli))
    assert resumed.returncode == 0, resumed.stderr
    records = by_mesh(read_lines(out / "results.jsonl"))
    assert sorted(records) == sorted(names)
    assert all(r["status"] == "ok" for r in records.values())
    assert (out / "results.jsonl").read_bytes().startswith(first)  # the done ones were kept, not redone


def test_crash_hang_and_memory_cap_are_recorded_and_the_batch_goes_on(tmp_path, cli):
    inputs = make_inputs(tmp_path / "in", ["box.off", "cylinder.off"])
    (inputs / "crash_box.off").write_text((inputs / "box.off").read_text())
    (inputs / "hang_box.off").write_text((inputs / "box.off").read_text())
    out = tmp_path / "out"
    hang_pid = tmp_path / "hang.pid"
    wrapper = write_wrapper(tmp_path / "hvsa_wrapper", cli, hang_pid=hang_pid)
    started = time.monotonic()
    done = run_batch([inputs, "-o", out, "--k", 8, "--jobs", 2, "--threads", 1, "--timeout", 3,
                      "--hvsa", wrapper, *FAST], batch_env(cli))
    assert done.returncode == 1, done.stderr
    assert time.monotonic() - started < 30
    records = by_mesh(read_lines(out / "results.jsonl"))
    assert sorted(records) == ["box.off", "crash_box.off", "cylinder.off", "hang_box.off"]
    assert records["crash_box.off"]["status"] == "crashed" and records["crash_box.off"]["signal"] == "SIGSEGV"
    assert records["hang_box.off"]["status"] == "timeout"
    assert records["box.off"]["status"] == records["cylinder.off"]["status"] == "ok"
    # The timeout killed the hanging run's whole group, its child too.
    sleeper = int(hang_pid.read_text())
    wait_for(lambda: not Path(f"/proc/{sleeper}").exists() or
             Path(f"/proc/{sleeper}/stat").read_text().split(")")[1].split()[0] == "Z", 5, "the hang's child to die")

    # 20 MiB of address space is less than the CLI's shared libraries: a
    # deterministic way to make a run fail by the cap.
    capped = run_batch([make_inputs(tmp_path / "in2", ["box.off"]), "-o", tmp_path / "out2", "--k", 8,
                        "--memory-cap", "20M", *FAST], batch_env(cli))
    assert capped.returncode == 1, capped.stderr
    record = read_lines(tmp_path / "out2" / "results.jsonl")[0]
    assert record["status"] == "memory", record


def test_tolerance_needs_a_cli_with_auto_k(tmp_path, cli):
    inputs = make_inputs(tmp_path / "in", ["box.off"])
    has_auto_k = "--tolerance" in subprocess.run([cli, "approximate", "--help"], capture_output=True,
                                                 text=True).stdout
    done = run_batch([inputs, "-o", tmp_path / "out", "--tolerance", 0.05], batch_env(cli))
    if not has_auto_k:
        assert done.returncode == 2
        assert len(done.stderr.strip().splitlines()) == 1 and "--tolerance" in done.stderr
        assert not (tmp_path / "out").exists()

    # A CLI whose help offers -k auto --tolerance gets exactly those options.
    argv_file = tmp_path / "argv"
    fake = tmp_path / "fake_hvsa"
    fake.write_text("#!/bin/sh\n"
                    'if [ "$2" = --help ]; then echo "  -k,--proxies TEXT  A count, or auto";'
                    ' echo "  --tolerance FLOAT  Error bound of -k auto"; exit 0; fi\n'
                    f'echo "$@" > "{argv_file}"; echo "hvsa: error: fake" >&2; exit 1\n')
    fake.chmod(0o755)
    done = run_batch([inputs, "-o", tmp_path / "out_fake", "--tolerance", 0.05, "--hvsa", fake,
                      "--", "--metric", "l2"], batch_env(cli))
    assert done.returncode == 1, done.stderr
    assert "-k auto --tolerance 0.05 --metric l2" in argv_file.read_text()  # options after -- go through
    record = read_lines(tmp_path / "out_fake" / "results.jsonl")[0]
    assert record["status"] == "error" and record["message"] == "hvsa: error: fake" and record["k"] is None


def test_a_missing_cli_is_a_one_line_error(tmp_path):
    inputs = make_inputs(tmp_path / "in", ["box.off"])
    env = {k: v for k, v in batch_env("").items() if k != "HVSA_CLI"}
    env["PATH"] = str(tmp_path)  # no hvsa there
    done = run_batch([inputs, "-o", tmp_path / "out", "--k", 8], env)
    assert done.returncode == 2 and done.stderr.count("\n") == 1 and "cannot find the hvsa CLI" in done.stderr
    done = run_batch([inputs, "-o", tmp_path / "out", "--k", 8, "--hvsa", tmp_path / "nothing"], env)
    assert done.returncode == 2 and "--hvsa" in done.stderr


# --- Dask -----------------------------------------------------------------------

def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture
def dask_cluster(tmp_path):
    """A scheduler and two single-thread workers on 127.0.0.1, without nannies
    (a killed worker stays lost) and without PYTHONPATH (the tasks must not
    need hvsa on the workers)."""
    pytest.importorskip("distributed")
    from distributed import Client
    address = f"tcp://127.0.0.1:{free_port()}"
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    logs = tmp_path / "dask_logs"
    logs.mkdir()
    processes = []

    def start(name, args):
        log = open(logs / f"{name}.log", "w")
        processes.append(subprocess.Popen([PYTHON, "-m", *args], env=env, stdout=log, stderr=log,
                                          start_new_session=True))
        log.close()
    try:
        start("scheduler", ["distributed.cli.dask_scheduler", "--host", "127.0.0.1",
                            "--port", address.rsplit(":", 1)[1], "--no-dashboard"])
        for i in range(2):
            start(f"worker{i}", ["distributed.cli.dask_worker", address, "--nthreads", "1", "--no-nanny",
                                 "--no-dashboard", "--host", "127.0.0.1", "--memory-limit", "0"])
        with Client(address, timeout="60s") as client:
            client.wait_for_workers(2, timeout=60)
        yield address, processes[1:]
    finally:
        for process in processes:
            try:
                os.killpg(process.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
            process.wait()


def test_dask_batch_survives_a_killed_worker(tmp_path, cli, dask_cluster):
    address, workers = dask_cluster
    names = ["box.off", "cylinder.off", "icosphere.off", "sub/a_box2.off"]
    inputs = make_inputs(tmp_path / "in", names)
    out = tmp_path / "out"
    markers = tmp_path / "markers"
    markers.mkdir()
    slow = write_wrapper(tmp_path / "slow_hvsa", cli, sleep=1.5, markers=markers)
    batch = start_batch([inputs, "-o", out, "--k", 8, "--scheduler", address, "--threads", 1,
                         "--hvsa", slow, *FAST], batch_env(cli))
    try:
        def running_mesh():
            """(mesh, worker pid) of a run that started less than 0.8 s ago, once a first line is written."""
            done = {Path(r["mesh"]).name for r in read_lines(out / "results.jsonl")}
            if not done:
                return None
            for marker in markers.iterdir():
                mesh, pid = marker.name.rsplit(".", 1)
                # Young enough to be in the wrapper's sleep: surely still running.
                if mesh not in done and time.time() - marker.stat().st_mtime < 0.8:
                    return mesh, int(pid)
            return None
        mesh, pid = wait_for(running_mesh, 60, "a mesh running after a first line")
        victim = next(w for w in workers if w.pid == pid)
        victim.kill()
        victim.wait()
        _, stderr = batch.communicate(timeout=90)
    finally:
        if batch.poll() is None:
            os.killpg(batch.pid, signal.SIGKILL)
            batch.wait()
    assert batch.returncode == 0, stderr
    records = by_mesh(read_lines(out / "results.jsonl"))
    assert sorted(records) == sorted(names)
    assert all(r["status"] == "ok" for r in records.values()), records
    # The killed run was re-run, on the surviving worker.
    runs = [m for m in markers.iterdir() if m.name.rsplit(".", 1)[0] == mesh]
    assert len(runs) == 2 and {int(m.name.rsplit(".", 1)[1]) for m in runs} == {pid, workers[1 - workers.index(victim)].pid}
