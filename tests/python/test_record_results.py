"""The results store of the paper reproduction (scripts/record_results.py) and the report written from it
(scripts/paper_report.py), on output folders laid out here as `creepdem run` and `creepdem sweep` lay
them out: what is kept, what is never overwritten, what a later sweep skips, and that the report reads
its numbers and its provenance from the store alone."""

import csv
import json
import subprocess
import sys

from conftest import SOURCE_DIR

SCRIPTS = SOURCE_DIR / "scripts"
sys.path.insert(0, str(SCRIPTS))
import record_results  # noqa: E402

BASE = "[protocol]\nkind = 'creep'\n"


def write_run(folder, status, results, commit="0123456789ab", finished="2026-12-25T01:00:00Z", **files):
    folder.mkdir(parents=True, exist_ok=True)
    summary = {"status": status, "results": results, "creepdem_commit": commit, "finished_utc": finished,
               "scenario": {"text": BASE}, "overrides": []}
    (folder / "summary.json").write_text(json.dumps(summary))
    for name, text in files.items():
        (folder / name).write_text(text)


def write_sweep(folder, points):
    """points: [(status, results or None)], seeds 1, 2, ...; a point with results gets a summary.json."""
    folder.mkdir(parents=True, exist_ok=True)
    with open(folder / "sweep.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["point", "seed", "status", "failed"])
        for n, (status, r) in enumerate(points, start=1):
            w.writerow([n, n, status, "false"])
            if r is not None:
                write_run(folder / f"point_{n:04d}", status, r)


def sweep_table(folder):
    return {int(r["point"]): r["status"] for r in csv.DictReader(open(folder / "sweep.csv"))}


def test_a_sweep_keeps_its_finished_points_and_never_loses_one_recorded_before(tmp_path):
    out, store = tmp_path / "out", tmp_path / "store"
    write_sweep(out / "creep_group_paper_size", [("completed", {"failed": False}), ("interrupted", None),
                                                 ("not_run", None)])
    record_results.record(out, store)
    kept = store / "creep_group_paper_size"
    assert sweep_table(kept) == {1: "completed", 2: "interrupted", 3: "not_run"}
    assert (kept / "point_0001" / "summary.json").exists()
    assert not (kept / "point_0002").exists()  # an unfinished point is not a result

    # Another machine, another day: a fresh output folder where point 2 finished and point 1 never ran.
    out2 = tmp_path / "out2"
    write_sweep(out2 / "creep_group_paper_size", [("not_run", None), ("completed", {"failed": True}), ("failed",
                                                                                                       {"failed": True})])
    record_results.record(out2, store)
    assert sweep_table(kept) == {1: "completed", 2: "completed", 3: "failed"}
    assert json.loads((kept / "point_0001" / "summary.json").read_text())["results"] == {"failed": False}


def test_a_point_that_finished_after_the_table_was_written_is_read_from_its_own_summary(tmp_path):
    # The sweep was killed (or is still running): its table says point 1 is running, its folder has
    # the completed run; point 2 is under way with a checkpoint and a summary of its interruption.
    out, store = tmp_path / "out", tmp_path / "store"
    folder = out / "creep_group_paper_size"
    folder.mkdir(parents=True)
    (folder / "sweep.csv").write_text("point,seed,status,failed,stages.1.creep_strain,reason\n"
                                      "1,1,running,,,\n2,2,running,,,\n")
    write_run(folder / "point_0001", "completed", {"failed": True, "stages": [{}, {"creep_strain": 0.004}]})
    write_run(folder / "point_0002", "interrupted", {})
    (folder / "point_0002" / "checkpoint.bin").write_bytes(b"state")
    record_results.record(out, store)
    rows = list(csv.DictReader(open(store / "creep_group_paper_size" / "sweep.csv")))
    assert (rows[0]["status"], rows[0]["failed"], rows[0]["stages.1.creep_strain"]) == ("completed", "true", "0.004")
    assert rows[1]["status"] == "running"
    assert not (store / "creep_group_paper_size" / "point_0002").exists()


def test_restore_puts_recorded_points_back_so_a_sweep_skips_them_but_leaves_a_checkpointed_run_alone(tmp_path):
    out, store = tmp_path / "out", tmp_path / "store"
    write_sweep(store / "creep_group_study", [("completed", {"x": 1}), ("completed", {"x": 2}), ("interrupted", None)])
    fresh = out / "creep_group_study"
    (fresh / "point_0002").mkdir(parents=True)
    (fresh / "point_0002" / "checkpoint.bin").write_bytes(b"state")  # under way here
    record_results.restore(store, out)
    assert json.loads((fresh / "point_0001" / "summary.json").read_text())["results"] == {"x": 1}
    assert not (fresh / "point_0002" / "summary.json").exists()
    assert not (fresh / "point_0003").exists()


def test_single_runs_are_kept_only_when_completed_with_the_files_the_report_reads(tmp_path):
    out, store = tmp_path / "out", tmp_path / "store"
    # A flawed test: 5 cracks in all, 3 of them by the peak.
    cracks = "step,x,y\n" + "".join(f"{k},0.0{k},0.0\n" for k in range(5))
    pattern = {"crack_pattern": {"counts_by_stage": [{"stage": "peak", "tension": 1, "shear": 2}]}}
    write_run(out / "shear_law_study" / "pfc" / "ucs_flaw45", "completed", pattern, **{"cracks.csv": cracks})
    write_run(out / "shear_law_study" / "pfc" / "ucs_flaw15", "interrupted", pattern, **{"cracks.csv": cracks})
    history = "step,physical_time,axial_strain,axial_stress\n0,0,0,0\n1,10,1e-4,2e6\n"
    write_run(out / "creep_physical_time", "completed", {}, **{"history.csv": history})
    record_results.record(out, store)
    kept = store / "shear_law_study" / "pfc"
    assert (kept / "ucs_flaw45" / "cracks_to_peak.csv").read_text().splitlines() == cracks.splitlines()[:4]
    assert not (kept / "ucs_flaw15").exists()
    assert (store / "creep_physical_time" / "strain_time.csv").read_text() == "physical_time,axial_strain\n0,0\n10,1e-4\n"
    assert not record_results.complete(store, "shear_law_study")

    # An unfinished run in a later output folder does not replace the recorded one.
    write_run(out / "shear_law_study" / "pfc" / "ucs_flaw45", "interrupted", {})
    record_results.record(out, store)
    assert json.loads((kept / "ucs_flaw45" / "summary.json").read_text())["status"] == "completed"


def test_the_report_names_what_is_recorded_and_the_commit_that_made_it(tmp_path):
    store, report = tmp_path / "store", tmp_path / "report.md"
    # Two paper-size points of the paper's split, one of the calibrated split: creep strains 0.4 and 0.6 %
    # at 2 MPa, both failing in the 4 MPa stage.
    stages = [{"duration_s": 86400.0}] * 5
    folder = store / "creep_group_paper_size"
    folder.mkdir(parents=True)
    keys = ["contacts.creep_group_radius", "contacts.creep_contacts", "contacts.bond.bond_effective_modulus"]
    with open(folder / "sweep.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["point", "seed", "status", *keys, "failed", "stages.0.creep_strain"])
        w.writerow([1, 1, "completed", 0.45e-3, "either", 1.45e9, "true", 0.004])
        w.writerow([2, 2, "completed", 0.45e-3, "either", 1.45e9, "true", 0.006])
        w.writerow([3, 1, "not_run", 0.485e-3, "either", 1.45e9, "", ""])
    # Seed 1 collapses in the 4 MPa load change itself (time 0 of the stage), seed 2 by creep half an hour later.
    for n, commit, when in ((1, "aaaaaaaaaaaa", 0.0), (2, "bbbbbbbbbbbb", 1800.0)):
        write_run(folder / f"point_{n:04d}", "completed",
                  {"failure": {"stage": 2, "time_in_stage_s": when}, "stages": stages}, commit=commit,
                  finished=f"2026-12-2{n + 3}T02:00:00Z")
    subprocess.run([sys.executable, str(SCRIPTS / "paper_report.py"), str(store), str(report)], check=True,
                   capture_output=True)
    text = report.read_text()
    assert "| `creep_group_paper_size` | the creep group on the paper's specimen, 5 seeds per row | 2 of 3 | " \
           "creepdem `aaaaaaaaaaaa`, `bbbbbbbbbbbb`, finished 2026-12-24 to 2026-12-25 |" in text
    assert "| 0.45 mm | either | E3 each (1.45 GPa) | 2/2 | 2L, 2 | 0.5 | 0.5 ± 0.14 |" in text
    assert "| — at the paper's size, the paper's 0.45 mm split | 0 of 2 seeds fail by creep during the 10 MPa stage | no |" in text
    assert "| — at the paper's size, calibrated split, other specimens | not run | not run |" in text
    assert "not recorded yet (`scripts/reproduce-paper.sh shear_law_study`)" in text
