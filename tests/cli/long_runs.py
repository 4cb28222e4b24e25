"""What survive_test.py and mpi_test.py share: running mrdfs, comparing reports
apart from the keys that may differ between equal runs, and waiting for a
checkpoint to show that a sweep is mid-way before it is killed.
"""
import json
import os
import subprocess
import tempfile
import time

MRDFS = os.environ.get("MRDFS", "mrdfs")


def run(*args):
    return subprocess.run([MRDFS, *args], capture_output=True, text=True, timeout=300)


def report_text(path):
    """The report's lines without those that may differ between equal runs."""
    with open(path) as f:
        return [line for line in f
                if not line.lstrip().startswith(('"seconds":', '"jobs":', '"ranks":'))]


def instances_done(checkpoint):
    try:
        with open(checkpoint) as f:
            return json.load(f)["instances"]
    except (OSError, ValueError):
        return 0  # not written yet


def wait_for_instances(process, checkpoint, count, seconds=120):
    """Waits until the checkpoint holds `count` instances; true if the process is still running then."""
    deadline = time.monotonic() + seconds
    while instances_done(checkpoint) < count and process.poll() is None and time.monotonic() < deadline:
        time.sleep(0.005)
    return process.poll() is None


def reference_run(args, code):
    """Runs `args` once with --json in a temporary directory: the uninterrupted run a test class
    compares its stopped and resumed runs with. Returns the directory and the report's path and text."""
    directory = tempfile.TemporaryDirectory()
    path = os.path.join(directory.name, "reference.json")
    r = run(*args, "--json", path)
    assert r.returncode == code, r.stdout + r.stderr
    return directory, path, report_text(path)
