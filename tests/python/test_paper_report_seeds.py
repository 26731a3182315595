"""The report's loading-rate tables over specimens (scripts/lab_rate_seeds.py) on sweep folders written
here: which points count, the change per specimen and its spread, against values worked out by hand."""

import csv
import json
import sys

import pytest

from conftest import SOURCE_DIR

sys.path.insert(0, str(SOURCE_DIR / "scripts"))
import lab_rate_seeds  # noqa: E402


def results(ucs_mpa, e_gpa=1.3, tension=10, shear=30, stop="post_peak"):
    return {"ucs_Pa": ucs_mpa * 1e6, "young_modulus_Pa": e_gpa * 1e9, "cracks_tension": tension,
            "cracks_shear": shear, "stop_reason": stop}


def write_sweep(folder, points):
    """points: [(seed, status, results or None)] as `creepdem sweep` lays them out."""
    folder.mkdir(parents=True)
    with open(folder / "sweep.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["point", "seed", "status", "ucs_Pa"])
        for n, (seed, status, r) in enumerate(points, start=1):
            w.writerow([n, seed, status, r["ucs_Pa"] if r else ""])
            (folder / f"point_{n:04d}").mkdir()
            summary = {"status": status, "results": r or {}}
            (folder / f"point_{n:04d}" / "summary.json").write_text(json.dumps(summary))


@pytest.fixture
def flaw15(tmp_path):
    # Seeds 1-3 at 0.5 /s (10, 8, 12 MPa; a fourth point failed), the lab rate for seeds 1 and 2 only.
    write_sweep(tmp_path / "lab_rate_flaw15_seeds_fast",
                [(1, "completed", results(10.0)), (2, "completed", results(8.0)), (3, "completed", results(12.0)),
                 (4, "failed", None)])
    write_sweep(tmp_path / "lab_rate_flaw15_seeds_lab",
                [(1, "completed", results(9.5, 1.29, 12, 34)), (2, "completed", results(7.6, 1.28, 8, 20))])
    study = (results(10.0), results(9.0, 1.29, 11, 33, "runaway_cascade"))  # seed 7
    return lab_rate_seeds.seed_spread(tmp_path, "ucs_flaw15", study)


def test_points_that_did_not_complete_are_left_out_and_the_study_run_is_seed_7(flaw15):
    assert sorted(flaw15) == [1, 2, 3, 7]
    assert flaw15[3][1] is None  # no lab point for seed 3
    assert flaw15[7][1]["stop_reason"] == "runaway_cascade"


def test_the_change_per_specimen_and_its_spread(flaw15):
    # 9.5/10, 7.6/8 and 9/10: -5 %, -5 %, -10 %; mean -6.67 %, sd sqrt((2 x 1.667^2 + 3.333^2) / 2) = 2.89 %,
    # two standard errors 2 x 2.89 / sqrt(3) = 3.33 % < 6.67 %; fast strengths 10, 8, 12, 10: 10 +- 1.63.
    assert lab_rate_seeds.rate_changes(flaw15) == pytest.approx([-5.0, -5.0, -10.0], abs=1e-12)
    text = lab_rate_seeds.spread_sentence(flaw15)
    assert "Over the 4 specimens the strength at 0.5 /s is 10 ± 1.6 MPa" in text
    assert "-6.7 ± 2.9 % (mean ± sd of 3 specimens, weaker in 3 of them)" in text
    assert "larger than its spread" in text


def test_a_change_within_its_spread_is_not_called_a_rate_effect(tmp_path):
    write_sweep(tmp_path / "lab_rate_seeds_fast", [(1, "completed", results(10.0)), (2, "completed", results(10.0))])
    write_sweep(tmp_path / "lab_rate_seeds_lab", [(1, "completed", results(10.5)), (2, "completed", results(9.0))])
    seeds = lab_rate_seeds.seed_spread(tmp_path, "ucs_intact")  # +5 %, -10 %: mean -2.5 %, two standard errors 15 %
    assert "within its spread" in lab_rate_seeds.spread_sentence(seeds)


def test_the_table_marks_what_has_not_run_and_gives_the_flaws_their_cracks(flaw15):
    table = lab_rate_seeds.seed_table(flaw15, with_cracks=True)
    assert table[0].count("|") == table[1].count("|") == 9
    assert table[2] == "| 1 | 10.00 | 9.50 | -5.0 % | 1.300 | 1.290 | 12/34 | post_peak |"
    assert table[4] == "| 3 | 12.00 | not run | – | 1.300 | – | – | – |"
    assert all(row.count("|") == 9 for row in table)
    assert lab_rate_seeds.seed_table(flaw15, with_cracks=False)[2] == "| 1 | 10.00 | 9.50 | -5.0 % | 1.300 | 1.290 | post_peak |"


def test_no_fast_sweep_means_no_table(tmp_path):
    assert lab_rate_seeds.seed_spread(tmp_path, "ucs_flaw80", (results(1.0), results(1.0))) == {}
