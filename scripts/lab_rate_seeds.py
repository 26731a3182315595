"""The loading-rate study over specimens, for docs/paper-reproduction.md (scripts/paper_report.py).

Each uniaxial test of the lab-rate study (scripts/lab-rate-study.sh: seed 7) has a pair of seed sweeps,
the same test on other specimens at 0.5 /s explicit and at 0.04 mm/min in physical time
(examples/sweeps/lab_rate_seeds_*.toml for the intact specimen, lab_rate_flaw{15,45,80}_seeds_*.toml
for the flawed ones). This module reads them and writes the per-seed table and the spread of the rate
effect; every number comes from a point's summary.json.
"""
import csv
import json
import math
import pathlib
import statistics

# The test of the lab-rate study -> the stem of its two seed sweeps (<stem>_fast, <stem>_lab).
SEED_SWEEPS = {
    "ucs_intact": "lab_rate_seeds",
    "ucs_flaw15": "lab_rate_flaw15_seeds",
    "ucs_flaw45": "lab_rate_flaw45_seeds",
    "ucs_flaw80": "lab_rate_flaw80_seeds",
}


def completed_points(sweep_dir):
    """{seed: results} of the completed points of a sweep folder; {} when it has no sweep.csv."""
    table = pathlib.Path(sweep_dir) / "sweep.csv"
    if not table.exists():
        return {}
    points = {}
    with open(table, newline="") as f:
        for row in csv.DictReader(f):
            if row.get("status") != "completed":
                continue
            s = json.loads((pathlib.Path(sweep_dir) / f"point_{int(row['point']):04d}" / "summary.json").read_text())
            if s.get("status") == "completed":
                points[int(row["seed"])] = s["results"]
    return points


def seed_spread(out_dir, test, study_seed_runs=None):
    """{seed: (fast results, lab results or None)} of `test` over the seed sweeps in `out_dir`, with the
    study's own runs `study_seed_runs` = (fast, lab) as seed 7; {} when the fast sweep has no point."""
    stem = SEED_SWEEPS[test]
    fast = completed_points(pathlib.Path(out_dir) / f"{stem}_fast")
    if not fast:
        return {}
    lab = completed_points(pathlib.Path(out_dir) / f"{stem}_lab")
    seeds = {seed: (r, lab.get(seed)) for seed, r in fast.items()}
    if study_seed_runs is not None:
        seeds[7] = study_seed_runs
    return seeds


def rate_changes(seeds):
    """The lab rate's change of the strength [%] per specimen run at both rates, in seed order."""
    return [100.0 * (lab["ucs_Pa"] / fast["ucs_Pa"] - 1.0) for _, (fast, lab) in sorted(seeds.items()) if lab]


def spread_sentence(seeds):
    """The mean ± sd of the fast strength and of the rate effect, and whether the effect is beyond two
    standard errors of its mean."""
    fast_ucs = [fast["ucs_Pa"] / 1e6 for fast, _ in seeds.values()]
    text = f"Over the {len(fast_ucs)} specimens the strength at 0.5 /s is "
    text += (f"{statistics.mean(fast_ucs):.3g} ± {statistics.stdev(fast_ucs):.2g} MPa" if len(fast_ucs) > 1
             else f"{fast_ucs[0]:.3g} MPa")
    changes = rate_changes(seeds)
    if len(changes) < 2:
        return text + "; the lab-rate runs of the other seeds are not finished yet."
    m, sd = statistics.mean(changes), statistics.stdev(changes)
    beyond = abs(m) > 2.0 * sd / math.sqrt(len(changes))
    verdict = ("the rate effect is larger than its spread over specimens (mean beyond two standard errors)" if beyond
               else "the change is within its spread over specimens: not a rate effect at this sample size")
    weaker = sum(1 for c in changes if c < 0)
    return (text + f"; the lab rate changes it by {m:+.1f} ± {sd:.1f} % (mean ± sd of {len(changes)} specimens, "
            f"weaker in {weaker} of them): {verdict}.")


def seed_table(seeds, with_cracks):
    """The per-seed table in Markdown lines; `with_cracks` adds the lab rate's crack counts."""
    head = "| seed | UCS at 0.5 /s [MPa] | UCS at 0.04 mm/min [MPa] | change | E50 at 0.5 /s [GPa] | E50 at 0.04 mm/min [GPa] |"
    rule = "|---|---|---|---|---|---|"
    if with_cracks:
        head += " cracks at the lab rate (tension/shear) |"
        rule += "---|"
    lines = [head + " stop at the lab rate |", rule + "---|"]
    for seed, (fast, lab) in sorted(seeds.items()):
        row = f"| {seed} | {fast['ucs_Pa'] / 1e6:.2f} | "
        if lab:
            row += (f"{lab['ucs_Pa'] / 1e6:.2f} | {100 * (lab['ucs_Pa'] / fast['ucs_Pa'] - 1):+.1f} % | "
                    f"{fast['young_modulus_Pa'] / 1e9:.3f} | {lab['young_modulus_Pa'] / 1e9:.3f} |")
            if with_cracks:
                row += f" {lab['cracks_tension']}/{lab['cracks_shear']} |"
            row += f" {lab['stop_reason']} |"
        else:
            row += f"not run | – | {fast['young_modulus_Pa'] / 1e9:.3f} | – |" + (" – |" if with_cracks else "") + " – |"
        lines.append(row)
    return lines
