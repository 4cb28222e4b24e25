"""Unit tests of the Python module mrdfs (python/, docs/python.md): hand-checked
executions, replay and trace certification, and the in-process certifier's
handling of conforming, departing and failing robots. Run by ctest
(python.module) with the built module on PYTHONPATH and MRDFS naming the CLI.
"""
import json
import os
import subprocess
import sys

import pytest

import mrdfs

EXAMPLES = os.path.join(os.environ.get("MRDFS_SOURCE", os.path.join(os.path.dirname(__file__), "..", "..")),
                        "examples", "python")
sys.path.insert(0, EXAMPLES)
import mrdfs_robots  # noqa: E402


# A path of two edges, rooted at its end: ports follow the edge order, so the
# middle vertex has port 0 back to the root and port 1 onwards.
PATH_TRACE_HEADER = ('{"format": "mrdfs-trace", "version": 1, '
                     '"graph": {"vertices": 3, "edges": [[0, 1], [1, 2]], "root": 0}, "robots": 1}')


def trace_of(*moves):
    return "\n".join([PATH_TRACE_HEADER] + [json.dumps({"t": t, "moves": m}) for t, m in enumerate(moves)]) + "\n"


class TestSimulate:
    def test_one_robot_walks_the_path_out_and_back_in_2e(self):
        x = mrdfs.simulate("path:n=2", 1)
        assert x.edges == [(0, 1), (1, 2)] and x.root == 0
        assert x.positions == [[0], [1], [2], [1], [0]]
        assert (x.complete, x.exploration_time, x.finish_times) == (True, 4, [4])
        assert (x.moves, x.steps, x.multiplicity) == (4, 4, [1, 1])

    def test_two_robots_split_over_a_star_by_the_least_used_rule(self):
        # Robot 0 announces port 0 first; port 1 then has fewer departures.
        x = mrdfs.simulate("star:n=2", 2)
        assert x.positions == [[0, 0], [1, 2], [0, 0]]
        assert (x.exploration_time, x.finish_times, x.multiplicity) == (2, [2, 2], [1, 1])

    def test_the_step_limit_leaves_an_incomplete_execution(self):
        x = mrdfs.simulate("path:n=2", 1, max_steps=2)
        assert not x.complete
        assert x.positions == [[0], [1], [2]]

    def test_bad_arguments_are_input_errors_naming_them(self):
        with pytest.raises(mrdfs.InputError, match="policy='fastest'"):
            mrdfs.simulate("path:n=2", 1, policy="fastest")
        with pytest.raises(mrdfs.InputError, match="variant='nope'"):
            mrdfs.simulate("path:n=2", 1, variant="nope")
        with pytest.raises(mrdfs.InputError, match="pth"):
            mrdfs.simulate("pth:n=2", 1)
        assert issubclass(mrdfs.InputError, ValueError)


class TestReplayAndCertifyTrace:
    def test_a_simulated_trace_replays_to_the_same_execution(self, tmp_path):
        x = mrdfs.simulate("nary:N=2,r=2", 3, policy="random", seed=7)
        path = tmp_path / "run.jsonl"
        path.write_text(x.trace)
        for trace in (x.trace, path, str(path)):
            r = mrdfs.replay(trace)
            assert (r.positions, r.exploration_time, r.finish_times) == (x.positions, x.exploration_time,
                                                                          x.finish_times)
        assert mrdfs.replay(path).instance == str(path)

    def test_a_conforming_trace_is_certified_and_the_claims_evaluated_on_it(self):
        c = mrdfs.certify_trace(trace_of([0], [1], [0], [0], [None]))
        assert (c.verdict, c.conforms, c.complete, c.steps_checked) == ("conforms", True, True, 5)
        assert c.departure is None
        assert c.claims["theorem1"] == "holds" and c.claims["lemma1"] == "holds"
        assert c.explanations == {}

    def test_turning_back_before_the_path_is_explored_departs_at_that_step(self):
        # At t = 1 the robot at vertex 1 takes port 0 (its entrance) while port 1 is eligible.
        c = mrdfs.certify_trace(trace_of([0], [0], [None]))
        assert c.verdict == "departs" and not c.conforms
        d = c.departure
        assert (d.time, d.robot, d.vertex, d.allowed) == (1, 0, 1, "port 1 (0 departures)")
        with pytest.raises(mrdfs.InputError, match="t = 1"):
            mrdfs.replay(trace_of([0], [0], [None]))

    def test_a_version_2_trace_of_asynchronous_events_is_certified(self):
        # One robot on the path: out to 1, on to 2, back to 1, back to the root, terminate.
        header = PATH_TRACE_HEADER.replace('"version": 1', '"version": 2')[:-1] + ', "rules": {"variant": "async"}}'
        events = [{"robot": 0, "kind": "choose", "port": 0}, {"robot": 0, "kind": "arrive"},
                  {"robot": 0, "kind": "choose", "port": 1}, {"robot": 0, "kind": "arrive"},
                  {"robot": 0, "kind": "choose", "port": 0}, {"robot": 0, "kind": "arrive"},
                  {"robot": 0, "kind": "choose", "port": 0}, {"robot": 0, "kind": "arrive"},
                  {"robot": 0, "kind": "choose", "port": None}]
        text = "\n".join([header] + [json.dumps(e) for e in events] + ['{"end": {"work": [4]}}']) + "\n"
        c = mrdfs.certify_trace(text)
        assert (c.verdict, c.conforms, c.steps_checked, c.events_checked) == ("conforms", True, 0, 9)
        # Choosing again while travelling is refused at that line, naming the robot and the rule.
        events[1] = {"robot": 0, "kind": "choose", "port": 0}
        bad = "\n".join([header] + [json.dumps(e) for e in events]) + "\n"
        c = mrdfs.certify_trace(bad)
        assert c.verdict == "departs" and c.departure.robot == 0
        with pytest.raises(mrdfs.InputError, match=r"<trace>:3: robot 0 cannot choose now: it is travelling"):
            mrdfs.replay(bad)

    def test_a_trace_that_stops_early_is_incomplete(self):
        c = mrdfs.certify_trace(trace_of([0], [1]))
        assert (c.verdict, c.conforms, c.complete, c.steps_checked) == ("incomplete", False, False, 2)

    def test_unreadable_and_malformed_traces_are_input_errors(self, tmp_path):
        with pytest.raises(mrdfs.InputError, match="nonexistent.jsonl: cannot read"):
            mrdfs.certify_trace(str(tmp_path / "nonexistent.jsonl"))
        with pytest.raises(mrdfs.InputError, match="<trace>:2: not valid JSON"):
            mrdfs.certify_trace(PATH_TRACE_HEADER + "\n{not json\n")
        with pytest.raises(TypeError):
            mrdfs.replay(42)


def cli(*args):
    return subprocess.run([os.environ["MRDFS"], *args], capture_output=True, text=True)


def table_positions(table, robots, root):
    """Each robot's vertex after each row of the CLI's step or event table (None: on an edge)."""
    rows = [line for line in table.splitlines() if line[:6].strip().isdigit()]
    if table.lstrip().startswith("event"):
        at, out = [root] * robots, [[root] * robots]
        for row in rows:
            fields = row.split(None, 3)
            robot, kind, what = fields[1], fields[2], fields[3] if len(fields) > 3 else ""
            if robot != "-":
                r = int(robot)
                if kind == "choose":
                    at[r] = int(what.split()[-1]) if what.startswith("terminates") else None
                elif kind == "arrive":
                    at[r] = None if "bounces back" in what else int(what.split(">")[1].split()[0])
            out.append(list(at))
        return out
    at, out = [root] * robots, []
    for row in rows:
        cells = [row[7 + 14 * i:7 + 14 * (i + 1)].strip() for i in range(robots)]
        at = [int(c.split(">")[0].split()[0]) if c[:1].isdigit() else v for c, v in zip(cells, at)]
        out.append(list(at))
    return out


# Every reading, under the deterministic policy and seeded random ones, on a
# tree and on a graph with a cycle: the module's run is the CLI's.
READINGS = ["canonical", "literal-bounce", "async", "crash:1", "erase-finished:1", "erase-finished:inf",
            "async+crash:1", "async+erase-finished:1"]
RUNS = [(v, spec, policy, seed) for v in READINGS for spec in ("trees:e=3,index=0", "cycle:n=4")
        for policy, seed in (("first", 1), ("random", 5), ("random", 12))]


class TestEveryReadingIsTheCLIs:
    @pytest.mark.parametrize("variant, spec, policy, seed", RUNS)
    def test_simulate_and_replay_give_the_cli_s_trace_table_and_numbers(self, tmp_path, variant, spec, policy, seed):
        path = tmp_path / "run.jsonl"
        args = ["simulate", "--family", spec, "--robots", "2", "--variant", variant, "--policy", policy,
                "--seed", str(seed)]
        run = cli(*args, "--trace", str(path), "--json", "-")
        assert run.returncode in (0, 3), run.stderr
        summary = json.loads(run.stdout)
        x = mrdfs.simulate(spec, 2, variant=variant, policy=policy, seed=seed)
        assert x.trace == path.read_text(), "the module writes the CLI's trace, byte for byte"
        assert x.complete == summary["complete"] and x.multiplicity == summary["multiplicity"]
        assert x.timed == (not variant.startswith("async") and "erase-finished" not in variant)
        if "async" in variant:
            assert (x.events, x.work, x.status) == (summary["events"], summary["work"], summary["status"])
            assert x.steps == 0 and x.exploration_time is None and x.finish_times is None
        else:
            assert (x.steps, x.moves) == (summary["steps"], summary["moves"])
            if x.timed:
                assert x.finish_times == summary["finish_times"]
                assert x.exploration_time == (summary["exploration_time"] if x.complete else None)
            else:
                assert x.exploration_time is None and x.finish_times is None, "no clock, no times"
        assert sum(x.work) == x.moves
        # The CLI's table: each robot's vertex after each row.
        table = cli(*args).stdout
        assert x.positions == table_positions(table, 2, x.root)
        # Replayed, by the module and by the CLI, the trace gives the same run.
        r = mrdfs.replay(path)
        again = cli("replay", str(path), "--json", "-")
        assert again.returncode == (0 if x.complete else 3), again.stderr
        replayed = json.loads(again.stdout)
        assert (r.complete, r.lasso, r.work, r.multiplicity, r.positions, r.status) == (
            x.complete, False, x.work, x.multiplicity, x.positions, x.status)
        assert (r.steps, r.events, r.exploration_time, r.finish_times) == (x.steps, x.events, x.exploration_time,
                                                                          x.finish_times)
        if "async" in variant:
            assert (r.events, r.work) == (replayed["events"], replayed["work"])
        else:
            assert (r.steps, r.moves, r.multiplicity) == (replayed["steps"], replayed["moves"], replayed["multiplicity"])
        assert r.positions == table_positions(cli("replay", str(path)).stdout, 2, r.root)

    def test_the_issue_s_async_run_moves_every_robot_to_termination(self):
        # Issue 23: this run had no robot move (40 empty steps at t = 0).
        x = mrdfs.simulate("trees:e=3,index=0", 2, variant="async", policy="random", seed=5)
        assert (x.complete, x.events, x.work, x.status) == (True, 22, [6, 4], ["terminated", "terminated"])
        assert repr(x) == "<mrdfs.Execution trees:e=3,index=0 k=2 async: complete, work 6 4>"
        assert x.positions[0] == [0, 0] and len(x.positions) == 23
        assert mrdfs.replay(x.trace).complete

    def test_without_a_clock_the_steps_are_numbered_and_both_replays_accept_them(self):
        # Issue 23: under erase-finished:1 every step line said t = 0.
        x = mrdfs.simulate("trees:e=3,index=0", 2, variant="erase-finished:1", policy="random", seed=5)
        steps = [json.loads(line)["t"] for line in x.trace.splitlines() if '"t"' in line]
        assert steps == list(range(len(steps))) and len(steps) == x.steps + 1
        assert mrdfs.replay(x.trace).complete and mrdfs.certify_trace(x.trace).conforms

    def test_a_lasso_written_by_verify_replays_as_one(self, tmp_path):
        run = cli("verify", "star:n=2", "--robots", "1", "--variant", "erase-finished:inf", "--claims", "termination",
                  "--counterexamples", str(tmp_path))
        assert run.returncode == 1, run.stderr
        r = mrdfs.replay(tmp_path / "termination.trace.jsonl")
        assert (r.lasso, r.complete, r.exploration_time) == (True, False, None)
        assert repr(r).endswith("a lasso, it never terminates>")
        assert json.loads(cli("replay", str(tmp_path / "termination.trace.jsonl"), "--json", "-").stdout)["complete"] is False

    def test_a_policy_the_reading_does_not_have_is_named(self):
        with pytest.raises(mrdfs.InputError, match="policy='homogeneous': under async the policy is first or random"):
            mrdfs.simulate("path:n=2", 1, variant="async", policy="homogeneous")


class Recording(mrdfs_robots.Robot):
    seen = []

    def decide(self, m):
        Recording.seen.append(m)
        return super().decide(m)


RECORDER = """
import json, sys
sys.path.insert(0, {examples!r})
import mrdfs_robots
log = open({log!r}, "w")
robots = []
for line in sys.stdin:
    m = json.loads(line)
    if m["type"] == "hello":
        print(json.dumps({{"type": "hello", "name": "recorder"}}), flush=True)
    elif m["type"] == "run":
        robots = [mrdfs_robots.Robot() for _ in range(m["robots"])]
        print(json.dumps({{"type": "ready"}}), flush=True)
    elif m["type"] == "decide":
        log.write(line)
        log.flush()
        print(json.dumps({{"port": robots[m["robot"]].decide(m)}}), flush=True)
    elif m["type"] == "bye":
        break
"""


class TestCertify:
    def test_observations_are_the_json_lines_protocols_decide_messages(self, tmp_path):
        # The same sweep through `mrdfs certify --exec` and in process: the
        # robots see the same messages, key for key, in the same order.
        specs = ["trees:e=3", "graphs:n=3"]
        log = tmp_path / "decide.jsonl"
        script = tmp_path / "recorder.py"
        script.write_text(RECORDER.format(examples=EXAMPLES, log=str(log)))
        cli = subprocess.run([os.environ["MRDFS"], "certify", "--exec", f"{sys.executable} {script}", *specs,
                              "--robots", "1..2", "--max-runs", "100000"], capture_output=True, text=True)
        assert cli.returncode == 0, cli.stdout + cli.stderr
        Recording.seen = []
        c = mrdfs.certify(Recording, specs, robots=[1, 2], max_runs=100_000)
        assert c.conforms
        messages = [json.loads(line) for line in log.read_text().splitlines()]
        assert len(messages) == c.decisions > 100
        assert Recording.seen == messages
        assert f"{c.runs} runs" in cli.stdout

    def test_every_order_is_tried_and_counted_as_the_cli_counts(self):
        c = mrdfs.certify(mrdfs_robots.Robot, "trees:e=1..4", robots=2, max_runs=100_000)
        assert (c.verdict, c.checks, c.runs, c.all_announcement_orders) == ("conforms", 16, 948, True)
        assert c.instance_count == 16 and c.instances == ["trees:e=1..4"] and c.robots == [2]
        assert c.implementation == "mrdfs_robots.Robot"
        assert c.departure is None and c.failure is None and c.traceback is None

    def test_sampled_orders_and_capped_runs_say_that_not_every_order_was_tried(self):
        c = mrdfs.certify(mrdfs_robots.Robot, "trees:e=1..4", robots=range(2, 4), orders="sample", max_runs=3,
                          name="examples")
        assert (c.verdict, c.checks, c.runs, c.all_announcement_orders) == ("sampled", 32, 96, False)
        assert c.implementation == "examples"
        c = mrdfs.certify(mrdfs_robots.Robot, "star:n=3", robots=3, max_runs=2)
        assert (c.verdict, c.runs, c.all_announcement_orders) == ("partial", 2, False)

    def test_an_exception_in_decide_is_a_failure_of_the_robots(self):
        class Crashing(mrdfs_robots.Robot):
            def decide(self, m):
                if m["t"] == 2:
                    return 1 // 0
                return super().decide(m)

        c = mrdfs.certify(Crashing, "path:n=3", robots=1)
        assert (c.verdict, c.conforms, c.runs, c.departure) == ("fails", False, 1, None)
        assert c.failure.startswith("run 1 on path:n=3 (k = 1): robot 0's decide at t = 2 raised "
                                    "ZeroDivisionError: integer division or modulo by zero (test_module.py, line ")
        assert "Traceback" in c.traceback and "return 1 // 0" in c.traceback

    def test_a_robot_that_cannot_be_made_is_a_failure(self):
        class Unmakeable:
            def __init__(self):
                raise RuntimeError("no battery")

            def decide(self, m):
                return None

        c = mrdfs.certify(Unmakeable, "path:n=1", robots=2)
        assert c.verdict == "fails"
        assert "making robot 0 for run 1 raised RuntimeError: no battery" in c.failure

    @pytest.mark.parametrize("answer, shown", [("0", "'0'"), (True, "True"), (1.0, "1.0"), (-1, "-1"), (300, "300")])
    def test_an_answer_that_is_not_a_port_is_a_failure(self, answer, shown):
        class Garbled:
            def decide(self, m):
                return answer

        c = mrdfs.certify(Garbled, "path:n=1", robots=1)
        assert c.verdict == "fails"
        assert c.failure == (f"run 1 on path:n=1 (k = 1): robot 0's decide at t = 0 returned {shown}: "
                             "expected a port number (0 to 0) or None")

    def test_a_wrong_port_departs_with_the_step_robot_and_rule(self):
        class Lazy:
            def decide(self, m):
                return None  # terminates at the root before exploring anything

        c = mrdfs.certify(Lazy, ["path:n=1", "path:n=2"], robots=1)
        assert c.verdict == "departs" and c.checks == 1
        d = c.departure
        assert (d.instance, d.robots, d.run, d.time, d.robot, d.vertex, d.allowed) == ("path:n=1", 1, 1, 0, 0, 0,
                                                                                      "port 0 (0 departures)")
        # The referee's sentence, the same as certify of a trace and replay give.
        assert d.message == ("robot 0 at vertex 0 at t = 0 terminated while port 0 (0 departures) was eligible: "
                             "Algorithm 1 line 13")

    def test_keyboard_interrupt_is_not_the_robots_failure(self):
        class Interrupted:
            def decide(self, m):
                raise KeyboardInterrupt

        with pytest.raises(KeyboardInterrupt):
            mrdfs.certify(Interrupted, "path:n=1", robots=1)

    def test_bad_arguments_are_input_errors_naming_them(self):
        with pytest.raises(mrdfs.InputError, match="orders='every'"):
            mrdfs.certify(mrdfs_robots.Robot, "path:n=1", orders="every")
        with pytest.raises(mrdfs.InputError, match="robots: 0 robots"):
            mrdfs.certify(mrdfs_robots.Robot, "path:n=1", robots=[1, 0])
        with pytest.raises(mrdfs.InputError, match="trees:e=x"):
            mrdfs.certify(mrdfs_robots.Robot, "trees:e=x")
        with pytest.raises(mrdfs.InputError, match="algorithm=3"):
            mrdfs.certify(mrdfs_robots.Robot, "path:n=1", algorithm=3)
        with pytest.raises(TypeError):
            mrdfs.certify(mrdfs_robots.Robot, [1, 2])


def test_instances_names_every_instance_of_the_specs():
    assert mrdfs.instances("trees:e=3") == [f"trees:e=3,index={i}" for i in range(4)]
    assert len(mrdfs.instances(["trees:e=1..8", "graphs:n=1..5"])) == 485 + 74
