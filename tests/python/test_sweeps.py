"""mrdfs.verify, mrdfs.mutants and mrdfs.claims (issue 24 item 4: whatever a command does, the
Python API can do too): the same verdicts as the command's JSON under every reading (sync,
async, crash, erasure), "unknown" and exit code 3 for a sweep a limit stopped (never "holds"),
the command's refusals with its words, and the kill matrix of `mrdfs mutants --json`."""
import json
import os
import subprocess

import pytest

import mrdfs


def cli_json(tmp_path, command, *args):
    out = tmp_path / f"{command}.json"
    run = subprocess.run([os.environ["MRDFS"], command, *args, "--json", str(out)], capture_output=True, text=True)
    return run.returncode, json.loads(out.read_text())


# Each reading with instances its search finishes in about a second (async+erase-finished:inf
# has cycles: the stored search; on trees:e=1..2 with one robot it stops at a model limit, so
# that the incomplete report is compared too).
READINGS = [("canonical", ["trees:e=1..3", "graphs:n=3"], "1..2"), ("async", ["trees:e=1..3", "graphs:n=3"], "1..2"),
            ("crash:1", ["trees:e=1..3", "graphs:n=3"], "1..2"), ("erase-finished:1", ["trees:e=1..2"], "1..2"),
            ("async+crash:1", ["trees:e=1..3"], "1..2"), ("async+erase-finished:inf", ["trees:e=1"], "1..2"),
            ("async+erase-finished:inf", ["trees:e=1..2"], "1")]


class TestVerify:
    @pytest.mark.parametrize("variant, specs, robots", READINGS)
    def test_same_verdicts_and_exit_code_as_the_command(self, tmp_path, variant, specs, robots):
        code, report = cli_json(tmp_path, "verify", *specs, "--robots", robots, "--variant", variant, "--jobs", "1")
        r = mrdfs.verify(specs, robots, variant=variant, jobs=1)
        assert r.claims == {c["id"]: c["verdict"] for c in report["claims"]}
        assert r.exit_code == code
        assert (r.complete, r.stopped_by) == (report["complete"], report.get("stopped_by", ""))
        assert json.loads(r.json)["rows"] == report["rows"]

    def test_async_finds_what_the_command_finds(self):
        # Under async lemma3's statement and remark2 fail on these trees (docs/findings.md);
        # lemma1 and termination hold.
        r = mrdfs.verify(["trees:e=1..3", "graphs:n=3"], [1, 2], variant="async", jobs=1)
        assert (r.claims["lemma3-statement"], r.claims["remark2"]) == ("fails", "fails")
        assert (r.claims["lemma1"], r.claims["termination"]) == ("holds", "holds")
        assert (r.exit_code, bool(r)) == (1, False)

    def test_a_model_limit_under_erasures_is_incomplete(self):
        r = mrdfs.verify("trees:e=1..2", 1, variant="async+erase-finished:inf", jobs=1)
        assert (r.complete, r.stopped_by, r.exit_code) == (False, "model-limit", 1)
        assert (r.claims["termination"], r.claims["erasure-nontermination"]) == ("fails", "holds")
        assert "holds" not in {r.claims["lemma1"], r.claims["success"]}

    @pytest.mark.parametrize("variant", ["canonical", "async"])
    def test_a_stopped_sweep_claims_nothing(self, variant):
        r = mrdfs.verify("graphs:n=4", 2, variant=variant, claims="lemma1,termination", max_states=3, jobs=1)
        assert (r.complete, r.stopped_by, r.exit_code, bool(r)) == (False, "max-states", 3, False)
        assert set(r.claims.values()) == {"unknown"}
        assert "incomplete" in r.table or "unknown" in r.table

    def test_holds_only_when_it_does(self):
        r = mrdfs.verify("trees:e=1..3", [1, 2], variant=["canonical", "crash:1"], claims="theorem1,crash-tolerance",
                         jobs=1)
        assert r.claims == {"theorem1": "holds", "crash-tolerance": "holds"}
        assert (r.exit_code, bool(r), r.instances) == (0, True, 7)

    def test_counterexamples_are_written_and_replay(self, tmp_path):
        r = mrdfs.verify("trees:e=1..3", 2, variant="async", claims="remark2", jobs=1, counterexamples=tmp_path)
        assert r.claims == {"remark2": "fails"}
        trace = tmp_path / "remark2.trace.jsonl"
        assert (tmp_path / "remark2.dot").read_text().startswith("graph mrdfs {\n  label=\"remark2 fails on trees:e=2")
        assert mrdfs.replay(trace).variant == "async"

    @pytest.mark.parametrize("options, words", [({"robots": "0"}, "--robots 0"),
                                                ({"variant": "nonsense"}, "--variant nonsense"),
                                                ({"robots": 1, "variant": "crash:1"}, "needs at least 2 robots"),
                                                ({"reductions": ""}, "--reductions ''"),
                                                ({"claims": "lemma9"}, "lemma9")])
    def test_refuses_what_the_command_refuses(self, options, words):
        with pytest.raises(mrdfs.InputError, match=words):
            mrdfs.verify("trees:e=1", **options)


class TestMutants:
    def test_same_kill_matrix_as_the_command(self, tmp_path):
        code, report = cli_json(tmp_path, "mutants", "trees:e=1..2", "--robots", "1..2", "--variants",
                                "canonical,async,crash:1")
        m = mrdfs.mutants("trees:e=1..2", "1..2", variants="canonical,async,crash:1")
        assert json.loads(m.json) == report
        assert m.exit_code == code
        assert m.variants == ["canonical", "async", "crash:1"]
        by_name = {x.name: x for x in m.mutants}
        assert {x["mutant"] for x in report["mutants"]} == set(by_name)
        for row in report["mutants"]:
            x = by_name[row["mutant"]]
            assert (x.killed_under, x.survives, x.killed_by) == (row["killed_under"], row["survives"], row["killed_by"])
        assert m.killed + m.survivors == len(m.mutants) and m.survivors == sum(x.survives for x in m.mutants)
        assert m.complete

    def test_a_return_that_does_not_mark_is_killed_under_async_too(self):
        m = mrdfs.mutants("trees:e=1..2", "1..2", variants="async")
        killed = {x.name: x for x in m.mutants}["return-not-finished"]
        assert killed.killed_under == ["async"] and not killed.survives
        assert "async" in killed.examples

    def test_refuses_a_reading_no_k_can_run(self):
        with pytest.raises(mrdfs.InputError, match="crash:1 needs at least 2 robots"):
            mrdfs.mutants("trees:e=1", 1, variants="crash:1")


def test_claims_are_the_commands_catalogue(tmp_path):
    code, catalogue = cli_json(tmp_path, "claims")
    assert code == 0
    assert [(c.id, c.scope, c.when, c.statement) for c in mrdfs.claims()] == \
        [(c["id"], c["scope"], c["when"], c["statement"]) for c in catalogue]
