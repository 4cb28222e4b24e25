"""End-to-end tests of `mrdfs certify` and `mrdfs replay` for issue 14
("certification you can trust"): each class pins one class of bug that a
user found by certifying an implementation nobody on this project wrote.

  SelfContradictoryTraces  1: every field of a trace is checked (choices against moves, the end line)
  Culprit                  2: certify, replay and live blame the same robot, with the device it saw
  ProcessHygiene           3: no process of the implementation is left behind
  Summary                  4: the summary says exactly what happened
  BadUsage                 5: bad usage is exit 2, and a batch gives a verdict per trace
  MalformedTraces          5: every malformed trace is bad input naming its line, never a crash
  Protocol                 6: an answer nobody asked for is a protocol error, not a departure
  LiveClaims               8: every claim in scope is evaluated on each conforming live run
  Asynchronous             issue 12 item 4: trace format v2 and live certification under async
  CounterexampleReplay     issue 12 item 5: verify's counterexamples of the new readings replay

Item 7 (linear time) is tests/certify/certify_memory_test.cpp and bench/certify_bench.cpp.
The misbehaving implementations are tests/cli/implementations/misbehaving.py.
"""
import json
import os
import shlex
import signal
import subprocess
import sys
import tempfile
import time
import unittest

MRDFS = os.environ.get("MRDFS", "mrdfs")
SOURCE = os.environ.get("MRDFS_SOURCE", os.path.join(os.path.dirname(__file__), "..", ".."))
PYTHON = shlex.quote(sys.executable)  # not a pyenv shim on PATH, which can take seconds to start
EXAMPLES = os.path.join(SOURCE, "examples", "python")
MISBEHAVING = os.path.join(SOURCE, "tests", "cli", "implementations", "misbehaving.py")
REFERENCE = PYTHON + " " + shlex.quote(os.path.join(EXAMPLES, "mrdfs_robots.py"))
FAULTY = PYTHON + " " + shlex.quote(os.path.join(EXAMPLES, "mrdfs_robots_faulty.py"))


def run(*args):
    return subprocess.run([MRDFS, *args], capture_output=True, text=True, timeout=120)


def write_trace(path, lines):
    with open(path, "w") as f:
        for line in lines:
            f.write(json.dumps(line) + "\n")


def header(vertices, edges, robots, variant="canonical"):
    return {"format": "mrdfs-trace", "version": 1, "graph": {"vertices": vertices, "edges": edges, "root": 0},
            "robots": robots, "rules": {"algorithm": 1, "variant": variant}}


def simulate(directory, family, robots, *extra):
    trace = os.path.join(directory, "t.jsonl")
    r = run("simulate", "--family", family, "--robots", str(robots), "--trace", trace, "--no-table", *extra)
    assert r.returncode == 0, r.stdout + r.stderr
    with open(trace) as f:
        return [json.loads(line) for line in f]


def summary(stdout):
    """The last line, which is the summary."""
    return stdout.strip().splitlines()[-1]


class SelfContradictoryTraces(unittest.TestCase):
    def test_choices_that_give_other_moves_depart_in_certify_and_replay(self):
        with tempfile.TemporaryDirectory() as d:
            # Two executions of the star with k = 2 whose first steps differ: take the
            # moves of one (no choices after t = 0) and the choices of the other at t = 0.
            first = simulate(d, "star:n=3", 2)
            swapped = [first[0], dict(first[1], moves=first[1]["moves"][::-1])]
            for line in first[2:]:
                line = dict(line)
                line.pop("choices", None)
                swapped.append(line)
            # Without choices the swapped moves are another valid execution: it must conform.
            plain = os.path.join(d, "plain.jsonl")
            write_trace(plain, [swapped[0], {"t": 0, "moves": swapped[1]["moves"]}] + swapped[2:])
            self.assertEqual(run("certify", plain).returncode, 0)
            bad = os.path.join(d, "bad.jsonl")
            write_trace(bad, swapped)
            self.assertEqual(swapped[1]["choices"], [{"order": [0, 1], "ports": [0, 1], "vertex": 0}])
            self.assertEqual(swapped[1]["moves"], [1, 0])
            message = ("at t = 0 the recorded announcements give the joint move [0, 1], but the trace records "
                       "[1, 0]: robot 0 at vertex 0 announced port 0, its move says port 1")
            c = run("certify", bad)
            self.assertEqual(c.returncode, 1, c.stdout + c.stderr)
            self.assertIn("bad.jsonl:2: DEPARTS from the model at t = 0: " + message, c.stdout)
            r = run("replay", bad)
            self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
            self.assertIn("bad.jsonl:2: " + message, r.stderr)

    def test_a_wrong_end_line_departs(self):
        with tempfile.TemporaryDirectory() as d:
            lines = simulate(d, "star:n=3", 2)
            self.assertEqual(lines[-1], {"end": {"exploration_time": 4, "finish_times": [4, 4]}})
            cases = [
                ({"exploration_time": 5, "finish_times": [4, 4]},
                 "the end line says exploration_time 5, but the last robot (robot 0) terminated at t = 4"),
                ({"exploration_time": 4, "finish_times": [4, 3]},
                 "the end line's finish_times [4, 3] say robot 1 finished at 3, but it terminated at t = 4"),
            ]
            for end, message in cases:
                path = os.path.join(d, "end.jsonl")
                write_trace(path, lines[:-1] + [{"end": end}])
                c = run("certify", path)
                self.assertEqual(c.returncode, 1, c.stdout)
                self.assertIn(f"end.jsonl:{len(lines)}: DEPARTS from the model at t = 4: {message}", c.stdout)
                r = run("replay", path)
                self.assertEqual(r.returncode, 2, r.stderr)
                self.assertIn(message, r.stderr)
            # An end line before every robot has terminated.
            early = os.path.join(d, "early.jsonl")
            write_trace(early, lines[:3] + [lines[-1]])
            c = run("certify", early)
            self.assertEqual(c.returncode, 1, c.stdout)
            self.assertIn("the end line says the execution is over, but robot 0 has not terminated", c.stdout)
            # The right end line conforms.
            good = os.path.join(d, "good.jsonl")
            write_trace(good, lines)
            self.assertEqual(run("certify", good).returncode, 0)

    def test_a_malformed_end_line_is_a_read_error(self):
        with tempfile.TemporaryDirectory() as d:
            lines = simulate(d, "path:n=2", 1)
            for end, message in [({"exploration_time": 4}, 'missing "finish_times"'),
                                 ({"exploration_time": 4, "finish_times": [4, 4]}, "exactly 1 entries"),
                                 ({"exploration_time": -1, "finish_times": [4]}, "non-negative integer")]:
                path = os.path.join(d, "end.jsonl")
                write_trace(path, lines[:-1] + [{"end": end}])
                r = run("replay", path)
                self.assertEqual(r.returncode, 2, r.stderr)
                self.assertIn(message, r.stderr)


class Culprit(unittest.TestCase):
    """docs/certify.md: the culprit is the first robot, in the recorded or
    world-chosen order, whose move is not allowed; all routes name it."""

    def assertBlames(self, path, stdout_fragments, replay_fragment):
        c = run("certify", path)
        self.assertEqual(c.returncode, 1, c.stdout + c.stderr)
        for fragment in stdout_fragments:
            self.assertIn(fragment, c.stdout)
        r = run("replay", path)
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn(replay_fragment, r.stderr)

    def test_canonical_with_choices_blames_the_first_violator(self):
        with tempfile.TemporaryDirectory() as d:
            star = header(4, [[0, 1], [0, 2], [0, 3]], 3)
            message = ("robot 1 at vertex 0 at t = 0 took port 0 with 1 departure while port 1 (0 departures), "
                       "port 2 (0 departures) were eligible: least-used rule, Algorithm 1 line 13")
            device = ("device at vertex 0: port 0 (to 1): 1 departure; port 1 (to 2): 0 departures; port 2 (to 3): "
                      "0 departures; robots that have been here: robot 0 (entered by none: root, last left by "
                      "port 0) robot 1 (entered by none: root, last left by none yet) robot 2 (entered by none: "
                      "root, last left by none yet)")
            for name, step in [("choices", {"t": 0, "moves": [0, 0, 0],
                                            "choices": [{"vertex": 0, "order": [0, 1, 2], "ports": [0, 0, 0]}]}),
                               ("moves", {"t": 0, "moves": [0, 0, 0]})]:
                path = os.path.join(d, name + ".jsonl")
                write_trace(path, [star, step])
                self.assertBlames(path, [message, device], "jsonl:2: " + message)
            # In another recorded order, another robot is the first to break the rule.
            path = os.path.join(d, "order.jsonl")
            write_trace(path, [star, {"t": 0, "moves": [0, 0, 0],
                                      "choices": [{"vertex": 0, "order": [2, 0, 1], "ports": [0, 0, 0]}]}])
            self.assertBlames(path, ["robot 0 at vertex 0 at t = 0 took port 0 with 1 departure"],
                              "robot 0 at vertex 0 at t = 0 took port 0 with 1 departure")

    def test_interleaved_with_choices_blames_the_robot_that_breaks_the_rule_in_the_recorded_order(self):
        # The 4-cycle 0-1-2-3-0, k = 2: the robots go round both ways and reach
        # vertex 2 together at t = 2. Under interleaved, in the order [0, 1],
        # robot 0 arrives first and must take port 1 (robot 1 has not yet
        # entered by it); robot 1 then finds nothing eligible and must return by
        # port 1, its entrance. The trace has robot 1 take port 0: robot 1 breaks
        # the rule, with robot 1's own arrival and robot 0's announcement on the
        # device, and robot 0's move is allowed.
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "interleaved.jsonl")
            write_trace(path, [
                header(4, [[0, 1], [1, 2], [2, 3], [3, 0]], 2, "interleaved"),
                {"t": 0, "moves": [0, 1], "choices": [{"vertex": 0, "order": [0, 1], "ports": [0, 1]}]},
                {"t": 1, "moves": [1, 0], "choices": [{"vertex": 1, "order": [0], "ports": [1]},
                                                       {"vertex": 3, "order": [1], "ports": [0]}]},
                {"t": 2, "moves": [1, 0], "choices": [{"vertex": 2, "order": [0, 1], "ports": [1, 0]}]},
            ])
            message = ("robot 1 at vertex 2 at t = 2 took port 0, but no edge is eligible there, so it must return "
                       "by its original entrance edge, port 1 (Algorithm 1 line 15)")
            device = ("device at vertex 2: port 0 (to 1): 0 departures, original entrance of robot 0; port 1 (to 3): "
                      "1 departure, original entrance of robot 1; robots that have been here: robot 0 (entered by "
                      "port 0, last left by port 1) robot 1 (entered by port 1, last left by none yet)")
            self.assertBlames(path, [message, device], message)

    def test_live_names_the_robot_that_trace_certification_names(self):
        # The faulty example (highest eligible port) live, and the same run as a trace.
        r = run("certify", "--exec", FAULTY, "trees:e=2,index=1", "--robots", "2")
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        message = ("robot 1 at vertex 0 at t = 0 took port 1 with 1 departure while port 0 (0 departures) was "
                   "eligible: least-used rule, Algorithm 1 line 13")
        self.assertIn("run 1 on trees:e=2,index=1 (k = 2): " + message, r.stdout)
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "faulty.jsonl")
            write_trace(path, [header(3, [[0, 1], [0, 2]], 2),
                               {"t": 0, "moves": [1, 1],
                                "choices": [{"vertex": 0, "order": [0, 1], "ports": [1, 1]}]}])
            c = run("certify", path)
            self.assertEqual(c.returncode, 1)
            self.assertIn(message, c.stdout)
            live_device = [line for line in r.stdout.splitlines() if "device at vertex" in line]
            trace_device = [line for line in c.stdout.splitlines() if "device at vertex" in line]
            self.assertEqual(live_device, trace_device)


def running(pid):
    """True iff process pid exists and is not a zombie."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            state = f.read().rsplit(")", 1)[1].split()[0]
    except (FileNotFoundError, ProcessLookupError):
        return False
    return state != "Z"


class ProcessHygiene(unittest.TestCase):
    def certify_and_collect(self, kind, *extra):
        with tempfile.TemporaryDirectory() as d:
            pidfile = os.path.join(d, "pids")
            command = f"{PYTHON} {shlex.quote(MISBEHAVING)} {kind} {shlex.quote(pidfile)}"
            r = run("certify", "--exec", command, "trees:e=1..2", "--robots", "1", *extra)
            with open(pidfile) as f:
                pids = [int(p) for p in f.read().split()]
        self.addCleanup(lambda: [os.kill(p, signal.SIGKILL) for p in pids if running(p)])
        return r, pids

    def test_an_implementation_that_ignores_bye_leaves_nothing_behind(self):
        r, pids = self.certify_and_collect("ignores-bye")
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertEqual(len(pids), 3)
        self.assertEqual([p for p in pids if running(p)], [])

    def test_an_implementation_that_hangs_leaves_nothing_behind(self):
        r, pids = self.certify_and_collect("hangs", "--timeout", "1")
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        self.assertIn("no answer within 1 s while waiting for robot 0's decision at t = 0 in run 1", r.stdout)
        self.assertEqual([p for p in pids if running(p)], [])


class Summary(unittest.TestCase):
    def test_a_single_run_that_departs(self):
        r = run("certify", "--exec", FAULTY, "trees:e=2,index=1", "--robots", "2")
        self.assertEqual(r.returncode, 1)
        self.assertEqual(summary(r.stdout),
                         "certify: mrdfs_robots_faulty.py (ignores least-used): DEPARTS in run 1 on "
                         "trees:e=2,index=1 (k = 2), after 0 conforming instance x k checks (1 run, 0 steps, "
                         "2 decisions)")

    def test_no_run_when_hello_fails(self):
        r = run("certify", "--exec", "echo 1", "trees:e=1")
        self.assertEqual(r.returncode, 1)
        self.assertEqual(summary(r.stdout), "certify: echo 1: FAILS before the first run (no instance was checked)")
        self.assertNotIn("announcement order", r.stdout)

    def test_one_step_and_one_run(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "one.jsonl")
            write_trace(path, [header(1, [], 1), {"t": 0, "moves": [None]}])
            c = run("certify", path)
            self.assertEqual(c.returncode, 0, c.stdout)
            self.assertIn("one.jsonl: conforms (1 step, k = 1, canonical)", c.stdout)
            self.assertEqual(summary(c.stdout),
                             "certify: 1 trace: 1 conforms, 0 depart, 0 incomplete, 0 unreadable; 1 step checked")
        r = run("certify", "--exec", REFERENCE, "trees:e=1", "--robots", "1")
        self.assertEqual(summary(r.stdout),
                         "certify: mrdfs_robots.py (Python reference example): conforms on 1 instance x k check "
                         "(1 run, 3 steps, 3 decisions); every announcement order tried; never reached: bounce "
                         "(Algorithm 1 lines 2-3), least-used-tie (Algorithm 1 line 13)")

    def test_runs_capped_by_max_runs(self):
        with tempfile.TemporaryDirectory() as d:
            cert = os.path.join(d, "cert.json")
            r = run("certify", "--exec", REFERENCE, "trees:e=1..2", "--robots", "1..2", "--max-runs", "2",
                    "--json", cert)
            # Capped runs never pass (issue 20, defect 1): partial, exit 3.
            self.assertEqual(r.returncode, 3, r.stdout)
            with open(cert) as f:
                c = json.load(f)
            # k = 1 has one run per tree; trees with k = 2 have more orders than 2 runs.
            self.assertEqual((c["checks"], c["checks_capped"]), (6, 3))
            self.assertEqual((c["verdict"], c["exhaustive"], c["checked"]), ("partial", False, True))
            self.assertFalse(c["all_announcement_orders"])
            self.assertIn("PARTIAL: conforms on 6 instance x k checks", summary(r.stdout))
            self.assertIn("every announcement order tried on 3 of 6 checks; the other 3 stopped at --max-runs 2 with "
                          "orders left", summary(r.stdout))


class BadUsage(unittest.TestCase):
    def assertBad(self, r, *fragments):
        self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
        for fragment in fragments:
            self.assertIn(fragment, r.stderr)

    def test_timeout_must_be_a_positive_finite_number(self):
        for value in ["0", "-1", "nan", "inf", "-inf", "1e400", "ten"]:
            self.assertBad(run("certify", "--exec", REFERENCE, "trees:e=1", f"--timeout={value}"),
                           f"--timeout {value}: expected a positive number of seconds")
        r = run("certify", "--exec", REFERENCE, "trees:e=1", "--timeout", "1e30")
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)

    def test_an_empty_command(self):
        for command in ["", "  "]:
            self.assertBad(run("certify", "--exec", command, "trees:e=1"), "--exec: the command is empty")

    def test_a_directory_is_not_a_trace(self):
        with tempfile.TemporaryDirectory() as d:
            self.assertBad(run("certify", d), d + ": is a directory, not a trace file")
            self.assertBad(run("replay", d), d + ": is a directory, not a trace file")

    def test_every_trace_of_a_batch_gets_its_verdict(self):
        with tempfile.TemporaryDirectory() as d:
            lines = simulate(d, "path:n=2", 1)
            paths = {}
            for name, content in [("good", lines), ("short", lines[:3]),
                                  ("bad", lines[:2] + [dict(lines[2], moves=[None])] + lines[3:])]:
                paths[name] = os.path.join(d, name + ".jsonl")
                write_trace(paths[name], content)
            paths["missing"] = os.path.join(d, "missing.jsonl")
            # Precedence: departs (1), then unreadable (2), then incomplete (3).
            for names, code, verdict in [(["good", "missing", "short"], 2, "unreadable"),
                                         (["missing", "bad", "short"], 1, "departs"),
                                         (["short", "good"], 3, "incomplete"),
                                         (["good", "good"], 0, "conforms")]:
                cert = os.path.join(d, "cert.json")
                r = run("certify", *[paths[n] for n in names], "--json", cert)
                self.assertEqual(r.returncode, code, names)
                with open(cert) as f:
                    c = json.load(f)
                self.assertEqual(c["verdict"], verdict)
                expected = {"good": "conforms", "short": "incomplete", "bad": "departs", "missing": "unreadable"}
                self.assertEqual([t["verdict"] for t in c["traces"]], [expected[n] for n in names])
            r = run("certify", paths["good"], paths["missing"])
            self.assertIn("missing.jsonl: cannot read this file", r.stderr)
            self.assertIn("good.jsonl: conforms", r.stdout)


# Malformed traces (docs/reliability.md): each is refused by the reader with
# exit 2 and a message naming the line and what was expected, by replay and by
# certify alike; none crashes, none is truncated into another trace.
HEADER = header(3, [[0, 1], [0, 2]], 2)


def with_header(**changes):
    h = json.loads(json.dumps(HEADER))
    for key, value in changes.items():
        if key.startswith("graph_"):
            h["graph"][key[6:]] = value
        elif value is None:
            h.pop(key)
        else:
            h[key] = value
    return json.dumps(h) + "\n"


STEP = '{"t": 0, "moves": [0, 1]}\n'
END = '{"end": {"exploration_time": 4, "finish_times": [4, 4]}}\n'
MALFORMED = [
    ("", "empty trace (expected a header line)"),
    (with_header() + '{"t": 0, "moves": [0\n', ":2: not valid JSON"),
    ("[1, 2]\n", ":1: expected a JSON object on each line"),
    # The fuzzer's first trace finding: nlohmann_json throws out_of_range, not parse_error, for this.
    (with_header() + '{"t": 0, "moves": [0, 1e400]}\n',
     ":2: not valid JSON ([json.exception.out_of_range.406] number overflow parsing '1e400')"),
    ('{"version": 1}\n', ':1: the first line must be the header, with "format": "mrdfs-trace"'),
    (with_header(format=1), ':1: "format" must be a string, got 1'),
    (with_header(version=3), ":1: trace version 3 is not supported (this mrdfs reads versions 1 and 2)"),
    (with_header() + '{"robot": 0, "kind": "crash"}\n', ':2: event lines ("kind") need "version": 2'),
    (with_header(rules={"variant": "async"}), ':1: under async a run is a sequence of events, which needs "version": 2'),
    (with_header(version=2, rules={"variant": "async"}) + STEP, ':2: under async every line after the header is an event'),
    (with_header(version=2, rules={"variant": "async"}) + '{"robot": 0, "kind": "jump"}\n',
     ':2: "kind" must be choose, arrive, crash or erase, got "jump"'),
    (with_header(version=2, rules={"variant": "async"}) + '{"robot": 2, "kind": "arrive"}\n',
     ':2: "robot" must be at most 1, got 2'),
    (with_header(version=2, rules={"variant": "async"}) + '{"robot": 0, "kind": "choose"}\n', ':2: missing "port"'),
    (with_header(version=2, rules={"variant": "async"}) + '{"kind": "erase", "vertex": 3, "port": 0}\n',
     ':2: "vertex" must be at most 2, got 3'),
    (with_header(version=2, rules={"variant": "crash:1"}) + '{"robot": 0, "kind": "choose", "port": 0}\n',
     ':2: choose events are for the async reading'),
    (with_header(version=2, rules={"variant": "crash:1"}) + STEP + '{"loop": true}\n',
     ':3: a lasso needs a reading without a clock'),
    (with_header(version=2, rules={"variant": "erase-finished:1"}) + STEP + '{"loop": true}\n',
     ':3: the loop after the marker is empty'),
    (with_header(version=2, rules={"variant": "async"}) + '{"robot": 0, "kind": "choose", "port": 0}\n' + END,
     ':3: missing "work"'),
    (with_header(version=-1), ':1: "version" must be a non-negative integer, got -1'),
    (with_header(graph=None), ':1: missing "graph"'),
    (with_header(graph=[1]), ':1: expected an object with "vertices" (the number of vertices), got a list of 1'),
    (with_header(graph_vertices=0, graph_edges=[]), ":1: a graph needs at least one vertex"),
    (with_header(graph_vertices=4294967297), ":1: the graph is disconnected: 4294967297 vertices need at least"),
    (with_header(graph_edges=3), ':1: "edges" must be a list, got 3'),
    (with_header(graph_edges=[[0, 1, 2], [0, 2]]), ":1: edge 1 is not a [u, v] pair, got a list of 3"),
    (with_header(graph_edges=[[0, "1"], [0, 2]]), ':1: an edge endpoint must be a non-negative integer, got "1"'),
    (with_header(graph_edges=[[0, 3], [0, 2]]), ":1: edge [0, 3]: endpoint is not a vertex (expected 0..2)"),
    (with_header(graph_edges=[[0, 4294967297], [0, 2]]), ":1: edge [0, 4294967297]: endpoint is not a vertex"),
    (with_header(graph_edges=[[0, 0], [0, 2]]), ":1: edge 1 (0 0): self-loop"),
    (with_header(graph_edges=[[0, 1], [1, 0]]), ":1: edge 2 (1 0): repeated edge"),
    (with_header(graph_vertices=4, graph_edges=[[0, 1], [0, 2], [1, 2]]),
     ":1: the graph is disconnected: vertex 3 cannot be reached from root 0"),
    (with_header(graph_vertices=256, graph_edges=[[0, v] for v in range(1, 256)]),
     ":1: vertex 0 has degree 255; the model supports degree at most 253"),
    (with_header(graph_root=3), ":1: root 3 is not a vertex (expected 0..2)"),
    (with_header(robots=None), ':1: missing "robots"'),
    (with_header(robots=0), ':1: "robots" must be between 1 and 254'),
    (with_header(robots=255), ':1: "robots" must be between 1 and 254'),
    (with_header(robots=1.5), ':1: "robots" must be a non-negative integer, got 1.5'),
    (with_header(rules="canonical"), ':1: "rules" must be an object'),
    (with_header(rules={"algorithm": 3}), ':1: "algorithm" must be 1 or 2'),
    (with_header(rules={"variant": "fast"}), ':1: unknown rule variant "fast"'),
    (with_header(rules={"variant": 1}), ':1: "variant" must be a string, got 1'),
    (with_header(graph_edges=[[0, 1], [0, 2], [1, 2]], rules={"algorithm": 2}),
     ':1: "algorithm": 2 is for trees only, and this graph is not a tree'),
    (with_header(policy=3), ':1: "policy" must be a string, got 3'),
    (with_header() + '{"moves": [0, 1]}\n', ':2: missing "t"'),
    (with_header() + '{"t": "0", "moves": [0, 1]}\n', ':2: "t" must be a non-negative integer, got "0"'),
    (with_header() + '{"t": 4294967296, "moves": [0, 1]}\n', ':2: "t" must be at most 4294967295, got 4294967296'),
    (with_header() + '{"t": 1, "moves": [0, 1]}\n', ":2: the first step must be t = 0"),
    (with_header() + STEP + '{"t": 2, "moves": [0, 0]}\n', ":3: step t = 2 follows t = 0 (expected t = 1)"),
    (with_header() + '{"t": 0}\n', ':2: missing "moves"'),
    (with_header() + '{"t": 0, "moves": 0}\n', ':2: "moves" must list exactly 2 entries, one per robot'),
    (with_header() + '{"t": 0, "moves": [0]}\n', ':2: "moves" must list exactly 2 entries, one per robot'),
    (with_header() + '{"t": 0, "moves": [0, true]}\n', ":2: a move must be a non-negative integer, got true"),
    (with_header() + '{"t": 0, "moves": [0, -1]}\n', ":2: a move must be a non-negative integer, got -1"),
    (with_header() + '{"t": 0, "moves": [0, 254]}\n', ":2: a move must be at most 252, got 254"),
    (with_header() + '{"t": 0, "moves": [0, 1], "choices": {}}\n', ':2: "choices" must be a list, got an object'),
    (with_header() + '{"t": 0, "moves": [0, 1], "choices": [1]}\n', ':2: expected an object with "vertex"'),
    (with_header() + '{"t": 0, "moves": [0, 1], "choices": [{"vertex": 0, "ports": [0, 1]}]}\n',
     ':2: missing "order"'),
    (with_header() + '{"t": 0, "moves": [0, 1], "choices": [{"vertex": 3, "order": [0, 1], "ports": [0, 1]}]}\n',
     ':2: "vertex" must be at most 2, got 3'),
    (with_header() + '{"t": 0, "moves": [0, 1], "choices": [{"vertex": 0, "order": [0, 256], "ports": [0, 1]}]}\n',
     ':2: a robot in "order" must be at most 1, got 256'),
    (with_header() + '{"t": 0, "moves": [0, 1], "choices": [{"vertex": 0, "order": [0, 1], "ports": [0]}]}\n',
     ':2: at vertex 0: "order" and "ports" differ in length'),
    (with_header() + STEP + '{"end": {"exploration_time": 4}}\n', ':3: missing "finish_times"'),
    (with_header() + STEP + '{"end": {"exploration_time": 4, "finish_times": [4]}}\n',
     ':3: "finish_times" must list exactly 2 entries, one per robot'),
    (with_header() + STEP + '{"end": {"exploration_time": 4294967296, "finish_times": [4, 4]}}\n',
     ':3: "exploration_time" must be at most 4294967295'),
    (with_header() + STEP + END + STEP, ':4: a line follows the "end" line'),
    (with_header() + "[" * 100000 + "]" * 100000 + "\n", ":2: expected a JSON object on each line"),
]


class MalformedTraces(unittest.TestCase):
    def test_every_malformed_trace_is_bad_input_naming_its_line(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "t.jsonl")
            for text, message in MALFORMED:
                with open(path, "w") as f:
                    f.write(text)
                for command in ("replay", "certify"):
                    r = run(command, path)
                    self.assertEqual(r.returncode, 2, f"{command}: {message}: {r.stdout}{r.stderr}")
                    self.assertIn(path + message if message.startswith(":") else message, r.stderr, command)


class Protocol(unittest.TestCase):
    def test_an_answer_nobody_asked_for_is_a_protocol_error(self):
        with tempfile.TemporaryDirectory() as d:
            cert = os.path.join(d, "cert.json")
            command = f"{PYTHON} {shlex.quote(MISBEHAVING)} extra-line"
            r = run("certify", "--exec", command, "trees:e=1..3", "--robots", "1..2", "--json", cert)
            self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
            self.assertIn("protocol error: it wrote a line nobody asked for", r.stdout)
            self.assertIn("'{\"port\": ", r.stdout)
            self.assertNotIn("DEPARTS", r.stdout)
            with open(cert) as f:
                c = json.load(f)
            self.assertEqual(c["verdict"], "fails")
            self.assertNotIn("departure", c)


class LiveClaims(unittest.TestCase):
    def test_every_claim_in_scope_is_evaluated_on_each_conforming_run(self):
        # Lemma 3's statement, read literally, fails on the cherry with k = 1
        # (README); lemma 1 holds there; theorem 3 is about k = 2 only.
        with tempfile.TemporaryDirectory() as d:
            cert = os.path.join(d, "cert.json")
            r = run("certify", "--exec", REFERENCE, "trees:e=2,index=1", "--robots", "1..2", "--json", cert)
            self.assertEqual(r.returncode, 0, r.stdout + r.stderr)  # a finding about the paper, not a departure
            with open(cert) as f:
                c = json.load(f)
            runs = c["runs"]
            self.assertEqual(c["claims"]["lemma1"], {"runs": runs, "fails": 0, "verdict": "holds"})
            statement = c["claims"]["lemma3-statement"]
            self.assertEqual(statement["verdict"], "fails")
            self.assertGreaterEqual(statement["fails"], 1)
            self.assertIn("trees:e=2,index=1 (k = 1) run 1: vertex 0 is visited by j = 1 robots",
                          statement["first_failure"])
            self.assertLess(c["claims"]["theorem3"]["runs"], runs)
            self.assertIn("claim lemma3-statement fails on", r.stdout)
            # The same execution as a trace gets the same verdict.
            lines = simulate(d, "trees:e=2,index=1", 1)
            trace = os.path.join(d, "t.jsonl")
            tc = run("certify", trace, "--json", cert)
            with open(cert) as f:
                self.assertEqual(json.load(f)["traces"][0]["claims"]["lemma3-statement"], "fails")


if __name__ == "__main__":
    unittest.main()


class Asynchronous(unittest.TestCase):
    def test_the_example_is_certified_under_async_over_every_event_order(self):
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "c.json")
            # One run per equivalence class of event orders (DPOR): the classes of
            # the trees up to 2 edges with k <= 2, as tests/certify/live_orders.hpp counts them.
            r = run("certify", "--exec", REFERENCE, "trees:e=1..2", "--robots", "1..2", "--variant", "async",
                    "--max-runs", "100000", "--json", out)
            self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
            with open(out) as f:
                c = json.load(f)
            self.assertEqual((c["verdict"], c["variant"], c["checks"]), ("conforms", "async", 6))
            self.assertEqual(c["runs"], 1 + 76 + 1 + 2812 + 1 + 304)
            self.assertEqual((c["reduction"], c["exhaustive"], c["blocked_runs"]),
                             ("optimal DPOR (source sets and wakeup trees)", True, 0))
            self.assertGreater(c["events_checked"], c["decisions_checked"])
            self.assertEqual(c["steps_checked"], 0)
            self.assertIn("every event order tried, one run per equivalence class", summary(r.stdout))

    def test_the_faulty_copy_is_rejected_under_async_naming_the_culprit_and_rule(self):
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "c.json")
            r = run("certify", "--exec", FAULTY, "star:n=3", "--robots", "2", "--variant", "async", "--json", out)
            self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
            with open(out) as f:
                c = json.load(f)
            d = c["departure"]
            self.assertEqual(c["verdict"], "departs")
            # The highest eligible port where a less-used one is eligible: robot 1 at the root, in the
            # first run (which interleaves the robots), right after robot 0 took port 2.
            self.assertEqual((d["robot"], d["vertex"], d["run"]), (1, 0, 1))
            self.assertEqual(d["rule"], "least-used rule, Algorithm 1 line 13")
            self.assertIn("took port 2 with 1 departure while port 0 (0 departures), port 1 (0 departures) were "
                          "eligible", d["message"])

    def test_sampled_event_orders_are_seeded(self):
        results = []
        for _ in range(2):
            r = run("certify", "--exec", REFERENCE, "graphs:n=4", "--robots", "2", "--variant", "async+crash:1",
                    "--orders", "sample", "--seed", "9", "--max-runs", "5")
            self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
            results.append(summary(r.stdout))
        self.assertEqual(results[0], results[1])
        self.assertIn("event orders and crash points sampled (5 runs per instance and k, seed 9)", results[0])
        self.assertIn(": sampled: conforms on", results[0])

    def test_erase_finished_is_not_certified_live(self):
        r = run("certify", "--exec", REFERENCE, "path:n=2", "--variant", "async+erase-finished:1")
        self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
        self.assertIn("live certification does not take erase-finished", r.stderr)

    def test_a_simulated_async_trace_is_certified_and_a_changed_event_departs(self):
        with tempfile.TemporaryDirectory() as d:
            lines = simulate(d, "cycle:n=4", 2, "--variant", "async+crash:1", "--policy", "random", "--seed", "4")
            self.assertEqual(lines[0]["version"], 2)
            self.assertEqual(list(lines[-1]), ["end"])
            path = os.path.join(d, "t.jsonl")
            r = run("certify", path)
            self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
            self.assertIn(f"conforms ({len(lines) - 2} events, k = 2, async+crash:1)", r.stdout)
            r = run("replay", path)
            self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
            # The second robot's first event is made an arrival: it is still ready at the root.
            first = next(i for i, line in enumerate(lines) if line.get("robot") == 1)
            lines[first] = {"robot": 1, "kind": "arrive"}
            write_trace(path, lines)
            for command in ("replay", "certify"):
                r = run(command, path)
                self.assertIn(f"t.jsonl:{first + 1}: ", r.stdout + r.stderr, command)
                self.assertIn("robot 1 cannot arrive now: it is ready at vertex 0", r.stdout + r.stderr, command)
                self.assertIn("a robot arrives only while it is travelling", r.stdout + r.stderr, command)
            self.assertEqual(run("replay", path).returncode, 2)
            self.assertEqual(run("certify", path).returncode, 1)

    def test_synchronous_faults_come_between_step_lines(self):
        with tempfile.TemporaryDirectory() as d:
            for seed in range(1, 30):
                lines = simulate(d, "cycle:n=4", 2, "--variant", "crash:1", "--policy", "random", "--seed", str(seed))
                if any(line.get("kind") == "crash" for line in lines):
                    break
            crash = next(i for i, line in enumerate(lines) if line.get("kind") == "crash")
            self.assertIn("t", lines[crash - 1])
            r = run("replay", os.path.join(d, "t.jsonl"))
            self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
            self.assertIn(f"(before t = {lines[crash - 1]['t'] + 1}: robot {lines[crash]['robot']} crashes)", r.stdout)


class CounterexampleReplay(unittest.TestCase):
    def verify(self, directory, *args):
        r = run("verify", *args, "--counterexamples", directory)
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        return r

    def test_an_async_counterexample_replays_and_is_drawn(self):
        with tempfile.TemporaryDirectory() as d:
            self.verify(d, "trees:e=1..3", "--robots", "2", "--variant", "async", "--claims", "lemma3-statement")
            trace = os.path.join(d, "lemma3-statement.trace.jsonl")
            with open(trace) as f:
                lines = [json.loads(line) for line in f]
            self.assertEqual((lines[0]["version"], lines[0]["rules"]["variant"]), (2, "async"))
            self.assertTrue(all("kind" in line for line in lines[1:] if "end" not in line))
            with open(os.path.join(d, "lemma3-statement.dot")) as f:
                self.assertIn("lemma3-statement fails on", f.read())
            r = run("replay", trace)
            self.assertIn(r.returncode, (0, 3), r.stdout + r.stderr)
            self.assertEqual(run("certify", trace).returncode, r.returncode)

    def test_erasure_lassos_replay_and_their_loop_closes(self):
        for variant, family in (("async+erase-finished:inf", "path:n=2"), ("erase-finished:inf", "star:n=2")):
            with tempfile.TemporaryDirectory() as d:
                self.verify(d, family, "--robots", "1", "--variant", variant, "--claims", "termination")
                trace = os.path.join(d, "termination.trace.jsonl")
                with open(trace) as f:
                    lines = [json.loads(line) for line in f]
                self.assertEqual(sum(1 for line in lines if line == {"loop": True}), 1, variant)
                self.assertFalse(any("end" in line for line in lines), variant)
                self.assertTrue(os.path.exists(os.path.join(d, "termination.dot")), variant)
                r = run("replay", trace)
                self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
                self.assertIn("returns to the world where it began: this run never terminates", r.stdout)
                r = run("certify", trace)
                self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
                self.assertIn("a lasso", r.stdout)
                # Without the loop's last line the loop does not close.
                write_trace(trace, lines[:-1])
                r = run("replay", trace)
                self.assertEqual(r.returncode, 2, variant)
                self.assertIn("does not return to the world where it began", r.stderr)


def faulty(fault):
    return FAULTY + " " + fault


def certificate(*args):
    """Runs certify with --json and returns (result, the certificate)."""
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "c.json")
        r = run("certify", *args, "--json", out)
        with open(out) as f:
            return r, json.load(f)


class VacuousCertificates(unittest.TestCase):
    """Issue 20, defect 1, and issue 22, item 5: no certificate passes what it never checked."""

    def test_an_empty_scope_is_nothing_checked(self):
        with tempfile.TemporaryDirectory() as d:
            junit = os.path.join(d, "j.xml")
            r, c = certificate("--exec", REFERENCE, "--algorithm", "2", "cycle:n=4", "--junit", junit)
            self.assertEqual(r.returncode, 3, r.stdout + r.stderr)
            self.assertIn(": NOTHING CHECKED: no instance x k check in scope (1 instance streamed; 1 instance "
                          "dropped: not trees, and Algorithm 2 is for trees only (the first: cycle:n=4))",
                          summary(r.stdout))
            self.assertEqual((c["verdict"], c["checked"], c["exhaustive"], c["checks"]),
                             ("nothing checked", False, False, 0))
            self.assertEqual(c["instances_dropped"]["count"], 1)
            with open(junit) as f:
                self.assertIn('<skipped message="nothing checked', f.read())
        # crash:1 needs two robots: with one, nothing is checked either.
        r, c = certificate("--exec", REFERENCE, "trees:e=1", "--robots", "1", "--variant", "crash:1")
        self.assertEqual((r.returncode, c["verdict"], c["robots_skipped"]), (3, "nothing checked", [1]))
        self.assertIn("k = 1 skipped (crash:1 needs k >= 2)", summary(r.stdout))

    def test_algorithm_2_names_the_instances_it_drops(self):
        r, c = certificate("--exec", REFERENCE, "--algorithm", "2", "trees:e=1..2", "cycle:n=3", "--robots", "1")
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertEqual((c["verdict"], c["checks"], c["instances_dropped"]["count"]), ("conforms", 3, 1))
        self.assertIn("1 instance dropped: not trees, and Algorithm 2 is for trees only (the first: cycle:n=3)",
                      summary(r.stdout))

    def test_sampled_orders_say_so_in_the_verdict(self):
        r, c = certificate("--exec", REFERENCE, "trees:e=1..3", "--robots", "2..3", "--orders", "sample",
                           "--max-runs", "3")
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertEqual((c["verdict"], c["exhaustive"], c["orders"]), ("sampled", False, "sample"))
        self.assertIn(": sampled: conforms on 14 instance x k checks", summary(r.stdout))

    def test_a_capped_depth_first_search_is_partial_never_exit_0(self):
        # The async command docs/certify.md once showed (every interleaving, depth first, capped):
        r, c = certificate("--exec", REFERENCE, "graphs:n=3", "--robots", "2", "--variant", "async", "--orders",
                           "interleavings", "--max-runs", "1000")
        self.assertEqual(r.returncode, 3, r.stdout + r.stderr)
        self.assertEqual((c["verdict"], c["checks_capped"]), ("partial", 3))
        # The graph bug it passed is found by the reduction (one run per class).
        r, c = certificate("--exec", faulty("own-entrance-only"), "graphs:n=3", "--robots", "1..2", "--variant",
                           "async")
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        self.assertEqual((c["verdict"], c["departure"]["instance"]), ("departs", "graphs:n=3,index=2"))
        self.assertIn("but no edge is eligible there, so it must return by its original entrance edge",
                      c["departure"]["message"])


class LiveCrashes(unittest.TestCase):
    """Issue 20, defect 1, and issue 22, item 3: the suite crashes robots live, sync and async."""

    def test_sync_crashes_are_injected_and_a_robot_that_reacts_is_caught(self):
        r, c = certificate("--exec", faulty("quits-on-crash"), "path:n=2", "--robots", "2", "--variant", "crash:1")
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        self.assertIn("terminated away from the root", c["departure"]["message"])
        self.assertGreater(c["crashes"], 0)
        # The reference robots conform, and crash:1 has more runs than the fault-free reading.
        r, crashing = certificate("--exec", REFERENCE, "path:n=2", "--robots", "2", "--variant", "crash:1")
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        r, plain = certificate("--exec", REFERENCE, "path:n=2", "--robots", "2")
        self.assertGreater(crashing["runs"], plain["runs"])
        self.assertIn("every announcement order and crash point tried", summary(r.stdout) + crashing["summary"])

    def test_the_example_certifies_under_async_crash_1(self):
        r, c = certificate("--exec", REFERENCE, "trees:e=1..2", "--robots", "2", "--variant", "async+crash:1",
                           "--max-runs", "100000")
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertEqual((c["verdict"], c["exhaustive"]), ("conforms", True))
        self.assertEqual(c["runs"], 192 + 7272 + 768)  # the classes with crashes, as tests/checker counts them
        self.assertGreater(c["crashes"], 0)
        self.assertIn("every event order and crash point tried, one run per equivalence class", summary(r.stdout))
        r, c = certificate("--exec", faulty("quits-on-crash"), "trees:e=1", "--robots", "2", "--variant",
                           "async+crash:1")
        self.assertEqual((r.returncode, c["verdict"]), (1, "departs"))


class TraceRules(unittest.TestCase):
    """Issue 20, defect 1: in trace mode the rules asked for are the rules checked."""

    # Two robots at the root of the cherry both take port 0: allowed under
    # no-preference, a departure from the least-used rule under canonical.
    MOVES = [{"t": 0, "moves": [0, 0]}, {"t": 1, "moves": [0, 0]}, {"t": 2, "moves": [1, 1]},
             {"t": 3, "moves": [0, 0]}, {"t": 4, "moves": [None, None]}]

    def write(self, d, variant=None):
        h = header(3, [[0, 1], [0, 2]], 2)
        if variant is None:
            h.pop("rules")
        else:
            h["rules"]["variant"] = variant
        path = os.path.join(d, "t.jsonl")
        write_trace(path, [h] + self.MOVES)
        return path

    def test_options_of_live_certification_are_refused(self):
        with tempfile.TemporaryDirectory() as d:
            path = self.write(d, "canonical")
            for option in (["--robots", "2"], ["--max-runs", "5"], ["--orders", "sample"], ["--seed", "3"],
                           ["--timeout", "1"], ["--progress"]):
                r = run("certify", path, *option)
                self.assertEqual(r.returncode, 2, option)
                self.assertIn(option[0] + ": means something only with --exec", r.stderr)

    def test_an_invalid_variant_is_refused(self):
        with tempfile.TemporaryDirectory() as d:
            r = run("certify", self.write(d, "canonical"), "--variant", "bogus")
            self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
            self.assertIn("bogus", r.stderr)

    def test_a_header_that_declares_other_rules_departs(self):
        with tempfile.TemporaryDirectory() as d:
            path = self.write(d, "no-preference")
            r = run("certify", path, "--variant", "canonical")
            self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
            self.assertIn("t.jsonl:1: DEPARTS from the rules asked for: the header declares the rules no-preference, "
                          "but certification was asked against canonical (--variant)", r.stdout)
            # Without --variant the header's rules are checked, and named.
            r = run("certify", path)
            self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
            self.assertIn("conforms (5 steps, k = 2, no-preference)", r.stdout)

    def test_a_header_without_rules_is_checked_against_the_rules_asked_for(self):
        with tempfile.TemporaryDirectory() as d:
            path = self.write(d, None)
            self.assertEqual(run("certify", path, "--variant", "no-preference").returncode, 0)
            r = run("certify", path)  # canonical
            self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
            self.assertIn("least-used rule, Algorithm 1 line 13", r.stdout)


class Nondeterminism(unittest.TestCase):
    """Issue 20, defect 2: random ties are a finding with both runs, never undefined behaviour."""

    def test_random_ties_are_reported_with_both_runs(self):
        with tempfile.TemporaryDirectory() as d:
            junit = os.path.join(d, "j.xml")
            r, c = certificate("--exec", faulty("random-ties"), "trees:e=4,index=5", "--robots", "3", "--junit",
                               junit)
            self.assertEqual(r.returncode, 1, r.stdout + r.stderr)  # not 134 (heap corruption)
            n = c["nondeterminism"]
            self.assertLess(n["first_run"], n["second_run"])
            self.assertNotEqual(n["first_answer"], n["second_answer"])
            self.assertEqual(c["departure"]["rule"],
                             "an implementation answers the same to the same history (docs/certify.md, "
                             "\"Nondeterminism\")")
            self.assertIn(f"of run {n['second_run']}, but {n['first_answer']} at t = {n['first_time']} of run "
                          f"{n['first_run']}, having observed the same things", c["departure"]["message"])
            self.assertTrue(os.path.exists(junit))


class Signals(unittest.TestCase):
    """Issue 20, defect 3: a signal kills and reaps the implementation and writes the partial certificate."""

    def interrupt(self, signum):
        with tempfile.TemporaryDirectory() as d:
            pidfile, out, junit = (os.path.join(d, n) for n in ("pids", "c.json", "j.xml"))
            command = f"{PYTHON} {shlex.quote(MISBEHAVING)} slow {shlex.quote(pidfile)}"
            p = subprocess.Popen([MRDFS, "certify", "--exec", command, "trees:e=1..6", "--robots", "1..3",
                                  "--json", out, "--junit", junit], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                 text=True)
            for _ in range(200):
                if os.path.exists(pidfile) and os.path.getsize(pidfile) > 0:
                    break
                time.sleep(0.05)
            time.sleep(1.0)
            p.send_signal(signum)
            stdout, stderr = p.communicate(timeout=60)
            with open(pidfile) as f:
                pids = [int(x) for x in f.read().split()]
            self.addCleanup(lambda: [os.kill(x, signal.SIGKILL) for x in pids if running(x)])
            self.assertEqual(p.returncode, 3, stdout + stderr)
            with open(out) as f:
                c = json.load(f)
            self.assertEqual((c["verdict"], c["interrupted"]), ("partial", True))
            self.assertGreater(c["runs"], 0)
            with open(junit) as f:
                self.assertIn("<testsuite", f.read())
            self.assertIn(": PARTIAL: conforms on", summary(stdout))
            self.assertIn("interrupted", summary(stdout))
            time.sleep(0.2)
            self.assertEqual([x for x in pids if running(x)], [])  # the helper ignores SIGTERM: killed anyway

    def test_sigint(self):
        self.interrupt(signal.SIGINT)

    def test_sigterm(self):
        self.interrupt(signal.SIGTERM)

    def test_sighup(self):
        self.interrupt(signal.SIGHUP)

    def test_a_signal_before_the_hello(self):
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "c.json")
            p = subprocess.Popen([MRDFS, "certify", "--exec", "exec sleep 100", "trees:e=1", "--json", out],
                                 stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
            time.sleep(1.0)
            p.send_signal(signal.SIGINT)
            stdout, stderr = p.communicate(timeout=30)
            self.assertEqual(p.returncode, 3, stdout + stderr)
            self.assertIn(": NOTHING CHECKED: interrupted before the first check ended", summary(stdout))
            with open(out) as f:
                c = json.load(f)
            self.assertEqual((c["verdict"], c["interrupted"]), ("nothing checked", True))


class Messages(unittest.TestCase):
    """Issue 20, defect 4: messages name the right place."""

    def test_async_live_messages_name_the_event(self):
        r, c = certificate("--exec", FAULTY, "star:n=3", "--robots", "2", "--variant", "async")
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        d = c["departure"]
        self.assertIn(f"robot 1 at vertex 0 at event {d['time']} took port 2", d["message"])
        self.assertGreater(d["time"], 0)
        self.assertNotIn("at t = ", d["message"])

    def test_erase_finished_trace_messages_name_the_step(self):
        with tempfile.TemporaryDirectory() as d:
            lines = simulate(d, "path:n=2", 1, "--variant", "erase-finished:1")
            steps = [i for i, line in enumerate(lines) if "t" in line]
            bad = steps[2]  # at t = 2 the robot is at vertex 2, where only port 0 leads back
            lines[bad] = {"t": lines[bad]["t"], "moves": [1]}
            path = os.path.join(d, "t.jsonl")
            write_trace(path, lines[:bad + 1])
            r = run("certify", path)
            self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
            self.assertIn(f"t.jsonl:{bad + 1}: DEPARTS from the model at t = 2: robot 0 at vertex 2 at t = 2 took "
                          "port 1", r.stdout)

    def test_a_decision_answered_twice_is_named(self):
        r = run("certify", "--exec", f"{PYTHON} {shlex.quote(MISBEHAVING)} late-twice", "trees:e=2,index=1",
                "--robots", "2")
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        self.assertIn("protocol error: it wrote a line nobody asked for (after its answer to robot 1's decision at "
                      "t = 0 in run 1): '{\"port\": 1}'; a request was answered twice, perhaps robot 0's decision at "
                      "t = 0 in run 1 (its answer '{\"port\": 0}' came again and was read as the answer to robot 1's "
                      "decision at t = 0 in run 1)", r.stdout)
        self.assertNotIn("DEPARTS", r.stdout)
        r = run("certify", "--exec", f"{PYTHON} {shlex.quote(MISBEHAVING)} late-twice-echo", "trees:e=2,index=1",
                "--robots", "2")
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        self.assertIn("protocol error: it answered robot 0's decision at t = 0 in run 1 twice", r.stdout)

    def test_unknown_fields_of_event_lines_are_refused(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "t.jsonl")
            async_header = with_header(version=2, rules={"variant": "async"})
            for line, message in [('{"robot": 0, "kind": "choose", "port": 0, "speed": 3}',
                                   ':2: unknown field "speed" in a choose event (it takes kind, robot and port)'),
                                  ('{"robot": 0, "kind": "crash", "vertex": 0}',
                                   ':2: unknown field "vertex" in a crash event (it takes kind, robot)'),
                                  ('{"loop": true, "after": 1}', ':2: the loop marker is {"loop": true} and nothing')]:
                with open(path, "w") as f:
                    f.write(async_header + line + "\n")
                for command in ("certify", "replay"):
                    r = run(command, path)
                    self.assertEqual(r.returncode, 2, command + line)
                    self.assertIn(path + message, r.stderr)


class Progress(unittest.TestCase):
    """Issue 23, item 6: certify --exec shows progress."""

    def test_progress_on_stderr(self):
        r = run("certify", "--exec", REFERENCE, "trees:e=1..3", "--robots", "1..2", "--progress")
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertIn("certify:", r.stderr)
        self.assertIn("checks", r.stderr)


class Sampling(unittest.TestCase):
    """Issue 22, item 2: PCT, seeded."""

    def test_pct_is_seeded_and_finds_the_fault(self):
        results = []
        for _ in range(2):
            r, c = certificate("--exec", FAULTY, "star:n=3", "--robots", "2", "--variant", "async", "--orders",
                               "pct:2", "--seed", "4", "--max-runs", "200")
            self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
            results.append((c["departure"]["run"], c["orders"]))
        self.assertEqual(results[0], results[1])
        self.assertEqual(results[0][1], "pct:2")
        for bad in ("pct:0", "pct:x", "pct:", "dpor"):
            r = run("certify", "--exec", REFERENCE, "trees:e=1", "--orders", bad)
            self.assertEqual(r.returncode, 2, bad)
            self.assertIn(f"--orders {bad}: expected all, interleavings, sample or pct:D", r.stderr)


class Coverage(unittest.TestCase):
    """Issue 22, item 4: the rules exercised, and those never reached in the summary."""

    def test_trees_never_bounce_and_the_triangle_does(self):
        r, c = certificate("--exec", REFERENCE, "trees:e=1..3", "--robots", "1..2")
        self.assertEqual(c["coverage"]["bounce"]["decisions"], 0)
        self.assertGreater(c["coverage"]["least-used-tie"]["decisions"], 0)
        self.assertEqual(c["never_reached"], ["bounce: straight back through the edge it came by (Algorithm 1 "
                                              "lines 2-3)"])
        self.assertIn("; never reached: bounce (Algorithm 1 lines 2-3)", summary(r.stdout))
        r, c = certificate("--exec", REFERENCE, "cycle:n=3", "--robots", "1..2", "--variant", "async")
        self.assertGreater(c["coverage"]["bounce"]["decisions"], 0)
        self.assertEqual(c["never_reached"], [])
        self.assertEqual(sum(rule["decisions"] for name, rule in c["coverage"].items()
                             if name in ("first-visit", "return", "bounce")), c["decisions_checked"])
