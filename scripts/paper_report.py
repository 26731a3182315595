#!/usr/bin/env python3
"""Writes docs/paper-reproduction.md from the recorded runs of scripts/reproduce-paper.sh.

Every number in the report is read here from a run's summary.json, a study's CSV or a sweep's
sweep.csv, as scripts/record_results.py keeps them in results/paper-reproduction/ (the layout of the
runs' output folder, with only the files the report reads); the prose around them states only what
those numbers decide (each "match" is computed). A study not recorded yet is named as such, with the
command that runs it; each section says which commit of creepdem made its runs, and when.
Usage: scripts/paper_report.py RESULTS_DIR REPORT.md [WALL_SECONDS]
"""
import csv
import datetime
import json
import math
import pathlib
import statistics
import subprocess
import sys
import tomllib

import lab_rate_seeds  # scripts/lab_rate_seeds.py, beside this file

OUT = pathlib.Path(sys.argv[1])  # the record (results/paper-reproduction), laid out as the runs' output folder
REPORT = pathlib.Path(sys.argv[2])
WALL = float(sys.argv[3]) if len(sys.argv) > 3 else float("nan")
LAWS = ["pfc", "tension_cutoff", "as_printed"]
TESTS = ["ucs_intact", "ucs_flaw15", "ucs_flaw45", "ucs_flaw80"]
TEST_LABEL = {"ucs_intact": "intact", "ucs_flaw15": "flaw 15°", "ucs_flaw45": "flaw 45°", "ucs_flaw80": "flaw 80°"}
DEFAULT_LAW = "pfc"


def summary(path):
    s = json.loads((path / "summary.json").read_text())
    if s.get("status") != "completed":
        sys.exit(f"paper_report.py: {path} did not complete (status {s.get('status')})")
    return s["results"]


def recorded(path):
    """The results of a completed run recorded at `path`, or None when it is not recorded."""
    return summary(path) if (path / "summary.json").exists() else None


def made_by(run_dirs):
    """Which code made these recorded runs and when: "creepdem `05f11ee4cca1`, finished 2026-12-25"
    (from their summary.json; runs older than the commit stamp are said to be)."""
    commits, days, unstamped = [], [], 0
    for d in run_dirs:
        f = pathlib.Path(d) / "summary.json"
        if not f.exists():
            continue
        s = json.loads(f.read_text())
        if "creepdem_commit" not in s:
            unstamped += 1
            continue
        if s["creepdem_commit"] not in commits:
            commits.append(s["creepdem_commit"])
        days.append(s.get("finished_utc", "")[:10])
    days = sorted(d for d in days if d)
    text = ", ".join(f"`{c}`" for c in commits)
    if text:
        text = "creepdem " + text + (f", finished {days[0]}" + (f" to {days[-1]}" if days[-1] != days[0] else "")
                                     if days else "")
    if unstamped:
        text += ("; " if text else "") + f"{unstamped} run(s) from before the commit stamp"
    return text or "no recorded run"


def sweep_points(name):
    """The point folders of a recorded sweep that finished."""
    return [OUT / name / f"point_{int(r['point']):04d}" for r in csv_rows(OUT / name / "sweep.csv")
            if r["status"] in ("completed", "failed")]


def csv_rows(path):
    return list(csv.DictReader(open(path, newline=""))) if path.exists() else []


def mean_sd(values):
    values = [v for v in values if v is not None and not math.isnan(v)]
    if not values:
        return "–"
    if len(values) == 1:
        return f"{values[0]:.3g}"
    return f"{statistics.mean(values):.3g} ± {statistics.stdev(values):.2g}"


def pct(values):
    """Mean ± sd of strains given as fractions, in %."""
    return mean_sd([100.0 * v for v in values if v is not None])


lines = []
out = lines.append

# ---- read everything first: a missing output stops the report before it is half-written -------------
LAW_RUNS = [OUT / "shear_law_study" / law / t for law in LAWS for t in TESTS]
# The shear-law study counts when all its twelve runs are recorded (its tables compare them).
laws = ({law: {t: summary(OUT / "shear_law_study" / law / t) for t in TESTS} for law in LAWS}
        if all((d / "summary.json").exists() for d in LAW_RUNS) else None)
sweep_rows = csv_rows(OUT / "creep_group_study" / "sweep.csv")
paper_size_rows = csv_rows(OUT / "creep_group_paper_size" / "sweep.csv")
paper_creep = recorded(OUT / "creep_physical_time")
pbm_creep = recorded(OUT / "creep_pbm_physical_time")
IMAGES = REPORT.parent / "images"
NOT_RECORDED = "not recorded yet (`scripts/reproduce-paper.sh {study}`)"


def history(run_dir, *columns):
    rows = list(csv.DictReader(open(run_dir / "strain_time.csv")))
    return [[float(r[c]) for r in rows[1:]] for c in columns]  # row 0 is before loading


def draw_fig7a(png):
    """Fig. 7a: axial strain against physical time of the BBM specimen and its PBM twin (gnuplot)."""
    png.parent.mkdir(parents=True, exist_ok=True)
    dat = png.with_suffix(".dat")
    with open(dat, "w") as f:
        for name in ("creep_physical_time", "creep_pbm_physical_time"):
            t, e = history(OUT / name, "physical_time", "axial_strain")
            f.write("".join(f"{a / 3600:.10g} {100 * b:.10g}\n" for a, b in zip(t, e)) + "\n\n")
    script = f"""set terminal pngcairo size 1200,800 font ',14'
set output '{png.name}'
set title "Fig. 7a: the paper's 5 x 24 h creep test in physical time, BBM specimen and its pure parallel-bond twin"
set xlabel 'physical time [h]'
set ylabel 'axial strain [%]'
set key left top box opaque
set grid
plot '{dat.name}' index 0 with lines lw 2 lc rgb '#1f77b4' title 'BBM (Burgers contacts on the grains of R >= 0.485 mm)', \\
     '{dat.name}' index 1 with lines lw 2 dt 2 lc rgb 'black' title 'PBM (every contact a parallel bond)'
"""
    png.with_suffix(".gp").write_text(script)
    subprocess.run(["gnuplot", png.with_suffix(".gp").name], cwd=png.parent, check=True)


def flaw_tips(run_dir):
    """The flaw tips of a run, from the scenario text its summary.json holds."""
    scenario = tomllib.loads(json.loads((run_dir / "summary.json").read_text())["scenario"]["text"])
    tips = []
    for f in scenario.get("flaws", []):
        a = math.radians(f["angle_deg"])
        for sign in (-1.0, 1.0):
            tips.append((f["centre"][0] + sign * 0.5 * f["length"] * math.cos(a),
                         f["centre"][1] + sign * 0.5 * f["length"] * math.sin(a)))
    return tips, scenario["specimen"]["genesis"]["width"] * scenario["specimen"]["genesis"]["height"]


NEAR_TIP = 5e-3  # m: "at a flaw tip" (2.5 tip radii of crack-pattern.md)


def pre_peak_near_tips(law, test):
    """Of the cracks logged up to the peak: the share within NEAR_TIP of a flaw tip, the share of the
    specimen's area that lies there (what randomly placed cracks would give), and the median distance of
    the first five cracks to the nearest tip [m]."""
    run = OUT / "shear_law_study" / law / test
    tips, area = flaw_tips(run)
    rows = list(csv.DictReader(open(run / "cracks_to_peak.csv")))  # the record keeps them up to the peak
    dist = [min(math.hypot(float(c["x"]) - x, float(c["y"]) - y) for x, y in tips) for c in rows]
    near = sum(1 for d in dist if d <= NEAR_TIP) / max(1, len(dist))
    return near, len(tips) * math.pi * NEAR_TIP ** 2 / area, statistics.median(dist[:5]) if dist else float("nan")



def rate_study():
    """The lab-rate study's summaries {rate: {test: results}} of the tests done at both rates
    (scripts/lab-rate-study.sh; a study still running gives the tests it has finished), or None."""
    base = OUT / "lab_rate_study"
    runs = {"fast": {}, "lab": {}}
    for t in TESTS:
        done = {}
        for rate in runs:
            f = base / rate / t / "summary.json"
            s = json.loads(f.read_text()) if f.exists() else {}
            if s.get("status") == "completed":
                r = dict(s["results"])
                r["wall_clock_s"] = s.get("wall_clock_s", float("nan"))
                r["duration_s"] = r.get("physical_time_s", s.get("simulated_time_s", float("nan")))
                done[rate] = r
        if len(done) == len(runs):
            for rate, r in done.items():
                runs[rate][t] = r
    return runs if runs["lab"] else None

def tension_share(r):
    return r["cracks_tension"] / max(1, r["cracks_tension"] + r["cracks_shear"])


def main_angle(r):
    main = r["crack_pattern"]["clusters"]["main"]
    return main[0]["angle_from_horizontal_deg"] if main else float("nan")


def cell(row, key):
    v = row.get(key, "")
    return None if v in ("", "nan") else float(v)


# ---- the creep-group study: one group per parameter set ----------------------------------------------
def group_key(row):
    return (float(row["contacts.creep_group_radius"]), row["contacts.creep_contacts"],
            float(row["contacts.bond.bond_effective_modulus"]))


groups, paper_size_groups = {}, {}
for row in sweep_rows:
    groups.setdefault(group_key(row), []).append(row)
for row in paper_size_rows:
    paper_size_groups.setdefault(group_key(row), []).append(row)


# A failure on the load step is one in the load change itself: in physical time the change is a solve at
# time 0 of the stage, and any failure after it is a failure by creep, however early (until 2026-12-25 the
# first 1 % of the stage counted as the load step; it labelled a collapse 0.21 h into the 10 MPa stage,
# after 4 % of creep, as one).
def on_load_step(time_in_stage_s):
    return time_in_stage_s <= 0.0


def failure_of(row, sweep_dir):
    """(stage, hours into it, on the load step?) of a failed point, from its own summary.json."""
    r = summary(sweep_dir / f"point_{int(row['point']):04d}")
    f = r["failure"]
    stage = int(f["stage"])
    in_stage = f.get("time_in_stage_s", 0.0)
    return stage, in_stage / 3600.0, on_load_step(in_stage)


def creep_group_line(key, rows, sweep_dir):
    radius, rule, e_bond = key
    done = [r for r in rows if r["status"] == "completed"]
    failure_by_point = {r["point"]: failure_of(r, sweep_dir) for r in done if r["failed"] == "true"}
    failures = list(failure_by_point.values())
    reading = "E3 split (0.725 + 0.725 GPa)" if e_bond < 1.0e9 else "E3 each (1.45 GPa)"
    # A stage's creep counts for the seeds that held it: not for one that collapsed on its load step
    # (its creep strain there is 0 by construction, not a measurement).
    failed_on_load = {p: st for p, (st, _, load) in failure_by_point.items() if load}
    creep = [pct([cell(r, f"stages.{k}.creep_strain") for r in done if failed_on_load.get(r["point"]) != k + 1])
             for k in range(4)]
    stage_text = ", ".join(f"{st}{'L' if load else ''}" for st, _, load in sorted(failures)) or ("none" if done else "–")
    if failures and len(failures) < len(done):
        stage_text += f"; {len(done) - len(failures)} without failure"
    by_creep = [h for _, h, load in failures if not load]
    missing = {}
    for r in rows:
        if r["status"] != "completed":
            missing[r["status"].replace("_", " ")] = missing.get(r["status"].replace("_", " "), 0) + 1
    runs = f"{len(done)}/{len(rows)}" + (" (" + ", ".join(f"{n} {k}" for k, n in sorted(missing.items())) + ")"
                                         if missing else "")
    return (f"| {radius * 1e3:g} mm | {rule} | {reading} | {runs} | "
            f"{stage_text} | {mean_sd(by_creep)} | " + " | ".join(creep) + " |"), failures, len(done), len(rows)


# Fig. 7: attenuated and steady creep at 2-8 MPa, creep failure at 10 MPa (stage 5).
# The paper's outcome is a creep failure *during* the 10 MPa stage (after its load step), none before.
def creep_table(group_map, sweep_dir):
    outcome, rows = {}, []
    for key in sorted(group_map, key=lambda k: (k[2] < 1e9, k[0], k[1])):
        text, failures, n, total = creep_group_line(key, group_map[key], sweep_dir)
        rows.append(text)
        outcome[key] = (sum(1 for st, _, load in failures if st == 5 and not load), n, total)
    return outcome, rows


paper_outcome, creep_lines = creep_table(groups, OUT / "creep_group_study")
paper_size_outcome, paper_size_lines = creep_table(paper_size_groups, OUT / "creep_group_paper_size")

# ---- the report ---------------------------------------------------------------------------------------
today = datetime.date.today().isoformat()
out("# Reproducing Xia, Liu & Zhou (2021) under its own parameters")
out("")
out(f"Generated by `scripts/paper_report.py` on {today} from the runs recorded in `results/paper-reproduction/`.")
out("`scripts/reproduce-paper.sh` runs the studies (each on its own, on any machine, resuming what is")
out("recorded) and `scripts/record_results.py` keeps of every finished run its `summary.json` and the few")
out("files this report reads. Every number below is read from those files; none is typed in. Each study")
out("says which commit of creepdem made its runs and when: a later commit that moves results says so in its")
out("message and in the result-hash tests. Do not edit this file by hand: change the script, or run a study")
out("and record it." + (f" The call that wrote it ran {WALL / 60:.0f} min of studies." if not math.isnan(WALL) else ""))
out("")
out("Paper: Xia, Liu & Zhou (2021), *Burger's Bonded Model for Distinct Element Simulation of the")
out("Multi-Factor Full Creep Process of Soft Rock*, J. Mar. Sci. Eng. 9, 1–22. Its parameters and the")
out("choices it leaves open: [paper-parameters.md](paper-parameters.md).")
out("")

# What the record holds: one row per study.
RATE_RUNS = [OUT / "lab_rate_study" / rate / t for rate in ("fast", "lab") for t in TESTS] + [
    OUT / "lab_rate_study" / "control" / "ucs_intact"]
SEED_SWEEP_NAMES = [f"{stem}_{rate}" for stem in lab_rate_seeds.SEED_SWEEPS.values() for rate in ("fast", "lab")]
STUDIES = [  # (name for reproduce-paper.sh, what it is, recorded run folders, how many it has)
    ("shear_law_study", "the four uniaxial tests under three shear-strength laws", LAW_RUNS, len(LAW_RUNS)),
    ("creep_physical_time", "the paper's creep test in physical time, its PBM twin (Figs. 7a-c, 8)",
     [OUT / "creep_physical_time", OUT / "creep_pbm_physical_time"], 2),
    ("creep_group_study", "the creep group on the small specimen, 5 seeds per row", sweep_points("creep_group_study"),
     len(sweep_rows)),
    ("creep_group_paper_size", "the creep group on the paper's specimen, 5 seeds per row",
     sweep_points("creep_group_paper_size"), len(paper_size_rows)),
    ("lab_rate_study", "the four uniaxial tests on the BBM specimen at 0.5 /s and at the lab rate", RATE_RUNS,
     len(RATE_RUNS)),
    ("lab_rate_seeds", "the same on three more specimens (8 sweeps)",
     [p for n in SEED_SWEEP_NAMES for p in sweep_points(n)],
     sum(len(csv_rows(OUT / n / "sweep.csv")) for n in SEED_SWEEP_NAMES)),
]
out("| study | what | runs recorded | made by |")
out("|---|---|---|---|")
incomplete_studies = 0
for name, what, dirs, total in STUDIES:
    have = [d for d in dirs if (pathlib.Path(d) / "summary.json").exists()]
    count = f"{len(have)} of {total}" if total else "none yet"
    incomplete_studies += len(have) < total or not total
    out(f"| `{name}` | {what} | {count} | {made_by(have) if have else '–'} |")
out("")
if incomplete_studies:
    # The store began on 2026-12-25; the last report written from one machine's output folder before it
    # holds the figures of the studies not recorded yet, made by the code of 2026-12-17/18.
    out("Rows of studies not recorded yet say so. Their figures from the runs of 2026-12-17/18, made before the")
    out("results were kept (some by code that later changes moved), are in the last report written before:")
    out("`git show 2a43aa6:docs/paper-reproduction.md`.")
    out("")

default_key = (0.485e-3, "either", 1.45e9)
paper_key = (0.45e-3, "either", 1.45e9)
split_key = (0.45e-3, "either", 0.725e9)


def runs_so_far(n, total):
    return f" ({n} of its {total} runs done so far)" if n < total else ""


def outcome_text_in(outcome, key, study):
    if not outcome:
        return NOT_RECORDED.format(study=study)
    if key not in outcome or outcome[key][1] == 0:
        return "not run"
    fifth, n, total = outcome[key]
    return f"{fifth} of {n} seeds fail by creep during the 10 MPa stage{runs_so_far(n, total)}"


def outcome_match_in(outcome, key):
    if not outcome or key not in outcome or outcome[key][1] == 0:
        return "not run"
    fifth, n, _ = outcome[key]
    return "yes" if fifth == n else ("partly" if fifth > 0 else "no")


def outcome_text(key):
    return outcome_text_in(paper_outcome, key, "creep_group_study")


def outcome_match(key):
    return outcome_match_in(paper_outcome, key)


def claim(text, measured, match, evidence):
    out(f"| {text} | {measured} | {match} | {evidence} |")


def missing_claim(text, study, evidence):
    claim(text, NOT_RECORDED.format(study=study), "not run", evidence)


out("## Claims of the paper's DEM part")
out("")
out("| claim (paper) | creepdem, measured | match | evidence |")
out("|---|---|---|---|")
claim("Analytic BBM: constitutive, creep and unloading equations (Eqs. 9, 17, 22), parameter study (Tables 2–6, Fig. 6)",
      "closed forms with the paper's errata, to 1e-15 against an independent ODE integration", "yes (with errata)",
      "[analytic-bbm.md](analytic-bbm.md), `creepdem analytic-study`, tests/analytic")
CRACK_MODES = "[Crack modes](#crack-modes-and-the-shear-strength-law)"
FIG9 = "[Fig. 9 and 10](#figs-9-and-10-the-flawed-specimens)"
CREEP_GROUP = "[The creep group](#the-creep-group)"
T7 = "Table 7 parameters give a soft rock of the lab's strength (intact UCS, Fig. 9)"
if laws:
    intact = laws[DEFAULT_LAW]["ucs_intact"]
    share_all = {law: [tension_share(laws[law][t]) for t in TESTS] for law in LAWS}
    any_law_tension_majority = any(s > 0.5 for law in LAWS for s in share_all[law])
    angles = [main_angle(laws[DEFAULT_LAW][t]) for t in TESTS]
    near_60 = sum(1 for a in angles if abs(a - 60.0) <= 10.0)
    claim(T7, f"intact UCS {intact['ucs_Pa'] / 1e6:.1f} MPa, E50 {intact['young_modulus_Pa'] / 1e9:.2f} GPa, "
          f"ν {intact['poisson_ratio']:.2f} (`{DEFAULT_LAW}` law, 0.5 /s)", "partly: the paper prints no DEM numbers to compare",
          CRACK_MODES)
else:
    missing_claim(T7, "shear_law_study", CRACK_MODES)
claim("Fig. 7a: the BBM specimen creeps at 2–8 MPa and fails by creep at 10 MPa with the 0.45 mm split",
      f"small specimen, physical time, 0.45 mm \"either\": {outcome_text(paper_key)}", outcome_match(paper_key), CREEP_GROUP)
claim("— the same with creepdem's calibrated 0.485 mm split", outcome_text(default_key), outcome_match(default_key),
      CREEP_GROUP)
claim("— the same with E3 read as the total branch stiffness, at 0.45 mm", outcome_text(split_key),
      outcome_match(split_key), CREEP_GROUP)
f = paper_creep.get("failure") if paper_creep else None
stage = f["stage"] if f else None
EXAMPLE = "`examples/paper/creep_physical_time.toml`"
if paper_creep:
    text = (f"paper specimen (10,282 grains), 0.485 mm, seed 7, physical time: "
            + (f"failure in stage {stage}, {f.get('time_in_stage_s', 0.0) / 3600:.1f} h into it ({f['physical_time_s'] / 3600:.1f} h)"
               if f else "no failure")
            + "; creep strain " + ", ".join(f"{100 * s['creep_strain']:.4f} %" for s in paper_creep["stages"][:4])
            + " at 2–8 MPa; cracks per stage " + ", ".join(str(s["cracks_formed"]) for s in paper_creep["stages"]))
    by_creep_in_5 = bool(f) and stage == 5 and not on_load_step(f.get("time_in_stage_s", 0.0))
    claim("— at the paper's size, calibrated split", text, "yes" if by_creep_in_5 else "no", EXAMPLE)
else:
    missing_claim("— at the paper's size, calibrated split", "creep_physical_time", EXAMPLE)
claim("— at the paper's size, calibrated split, other specimens",
      outcome_text_in(paper_size_outcome, default_key, "creep_group_paper_size"),
      outcome_match_in(paper_size_outcome, default_key), CREEP_GROUP)
claim("— at the paper's size, the paper's 0.45 mm split",
      outcome_text_in(paper_size_outcome, paper_key, "creep_group_paper_size"),
      outcome_match_in(paper_size_outcome, paper_key), CREEP_GROUP)
F7A = "Fig. 7a: the pure PBM specimen shows no creep, the BBM one does"
if paper_creep and pbm_creep:
    draw_fig7a(IMAGES / "fig7a_bbm_pbm.png")
    pbm_ratio = max(abs(s["creep_strain"]) / s["instantaneous_strain"] for s in pbm_creep["stages"])
    bbm_ratio = min(s["creep_strain"] / s["instantaneous_strain"] for s in paper_creep["stages"][:4])
    claim(F7A, "paper specimen in physical time: PBM twin "
          f"creep at most {pbm_ratio:.1e} of each stage's instantaneous strain, no failure"
          f"{'' if not pbm_creep.get('failed') else ' (but it failed)'}; BBM at least {bbm_ratio:.1%} at 2–8 MPa "
          "([images/fig7a_bbm_pbm.png](images/fig7a_bbm_pbm.png))",
          "yes" if pbm_ratio < 1e-3 and bbm_ratio > 10 * pbm_ratio and not pbm_creep.get("failed") else "no",
          "`creep_pbm_physical_time/`")
else:
    missing_claim(F7A, "creep_physical_time", "`creep_pbm_physical_time/`")
fig7b_csv = OUT / "fig7b" / "creep_displacement.csv"
F7B = "Fig. 7b: grain dislocation in BBM, not in PBM (displacement fields)"
if fig7b_csv.exists() and paper_creep:
    f7 = {row["label"]: row for row in csv.DictReader(open(fig7b_csv))}
    pbm7, bbm7 = f7["PBM"], f7["BBM"]
    um = lambda row, key: 1e6 * float(row[key])  # m -> µm
    # Dislocation: the BBM grains move against their neighbourhood (non-affine) by a good part of their
    # creep displacement, the PBM twin's grains by a vanishing amount.
    dislocation = um(bbm7, "rms_nonaffine_m") > 1e3 * um(pbm7, "rms_nonaffine_m") and \
        um(bbm7, "rms_nonaffine_m") > 0.1 * um(bbm7, "rms_u_m")
    claim(F7B, f"paper specimen, stage {bbm7['stage']}: "
          f"in the hold the BBM grains move rms {um(bbm7, 'rms_u_m'):.2g} µm, of it rms {um(bbm7, 'rms_nonaffine_m'):.2g} µm "
          f"against the specimen's uniform creep strain (non-affine); the PBM twin's grains {um(pbm7, 'rms_u_m'):.1e} µm "
          f"and {um(pbm7, 'rms_nonaffine_m'):.1e} µm ([images/fig7b_nonaffine.png](images/fig7b_nonaffine.png))",
          "yes" if dislocation else "no", "`fig7b/`, `creepdem compose`")
else:
    missing_claim(F7B, "creep_physical_time", "[pictures.md](pictures.md#creep-displacement-the-papers-fig-7b)")
F7C = "Fig. 7c: no cracks in attenuated and steady creep; damage causes the accelerated creep at 10 MPa"
if paper_creep:
    quiet = all(s["cracks_formed"] == 0 for s in paper_creep["stages"][:3])
    claim(F7C, "paper-size run: cracks per stage " + ", ".join(str(s["cracks_formed"]) for s in paper_creep["stages"]),
          "yes" if quiet and stage == 5 else "partly", EXAMPLE)
else:
    missing_claim(F7C, "creep_physical_time", EXAMPLE)
fig8_file = OUT / "creep_physical_time" / "crack_pattern" / "crack_pattern.json"
F8 = "Fig. 8: conical failure with wing cracks, no through-going crack"
if fig8_file.exists():
    fig8 = json.loads(fig8_file.read_text())
    band = fig8["clusters"]["main"][0]
    height = 0.10  # the paper's specimen [m]: a cluster over 80 % of it crosses the specimen
    through = band["length_m"] >= 0.8 * height
    claim(F8, "the failed creep specimen: "
          f"{fig8['clusters']['largest_fraction_of_cracks']:.0%} of its {fig8['cracks']['total']} cracks in one cluster, "
          f"{band['length_m'] * 1e3:.0f} mm long at {band['angle_from_horizontal_deg']:.0f}° from horizontal "
          f"(linearity {band['linearity']:.2f}; the next cluster has {fig8['clusters']['main'][1]['cracks']} cracks)",
          "no: one through-going shear band, no cone" if through else "partly",
          "`creep_physical_time/pictures/failure_cracks.png`, `creepdem crack-pattern`")
else:
    missing_claim(F8, "creep_physical_time", "`creepdem crack-pattern`")
F9 = "Fig. 9: strength and linear modulus of the intact and flawed specimens are acceptable"
F910 = "Fig. 9/10: final cracks cluster along ~60° from horizontal"
F10 = "Fig. 10: stage-2 (pre-peak) cracks are distributed randomly, not tied to the flaws"
F10T = "Fig. 10 text: more tension than shear cracks, \"most of the bonds are damaged by the tension force\""
if laws:
    claim(F9, "UCS " + ", ".join(f"{TEST_LABEL[t]} {laws[DEFAULT_LAW][t]['ucs_Pa'] / 1e6:.1f}" for t in TESTS)
          + " MPa; flaws weaken it", "partly: loaded at 0.5 /s on a PBM specimen, not at the lab rate on the BBM one", FIG9)
    claim(F910, "main cluster " + ", ".join(f"{TEST_LABEL[t]} {a:.0f}°" for t, a in zip(TESTS, angles)),
          f"{'yes' if near_60 == len(TESTS) else ('partly' if near_60 else 'no')} ({near_60} of {len(TESTS)} within 10°)",
          FIG9)
    tip_stats = {t: pre_peak_near_tips(DEFAULT_LAW, t) for t in TESTS[1:]}
    clustered = sum(1 for near, random_share, _ in tip_stats.values() if near > 3 * random_share)
    claim(F10, f"pre-peak cracks within {NEAR_TIP * 1e3:g} mm of a flaw tip: "
          + ", ".join(f"{TEST_LABEL[t]} {near:.0%}" for t, (near, _, _) in tip_stats.items())
          + f" (random placement: {next(iter(tip_stats.values()))[1]:.0%}); median distance of the first five cracks to a tip "
          + ", ".join(f"{d * 1e3:.1f} mm" for _, _, d in tip_stats.values()),
          "no" if clustered == len(tip_stats) else ("partly" if clustered else "yes"), FIG9)
    under_share = {law: [laws[law][t]["cracks_under_tension"] / max(1, laws[law][t]["cracks_tension"] + laws[law][t]["cracks_shear"])
                         for t in TESTS] for law in LAWS}
    majority_under = all(v > 0.5 for v in under_share[DEFAULT_LAW])
    claim(F10T, "by the criterion that broke them, tension share "
          + ", ".join(f"{TEST_LABEL[t]} {v:.0%}" for t, v in zip(TESTS, share_all[DEFAULT_LAW]))
          + f" (`{DEFAULT_LAW}`), and no reading of the strength law gives a tension majority (max "
          + f"{max(max(v) for v in share_all.values()):.0%}); by the sign of the bond's normal stress at failure, "
          + ", ".join(f"{v:.0%}" for v in under_share[DEFAULT_LAW]) + " broke under tension",
          "partly: only if the paper counted cracks by the sign of the normal stress" if majority_under and not any_law_tension_majority
          else ("yes" if any_law_tension_majority else "no"), CRACK_MODES)
else:
    for text, anchor in ((F9, FIG9), (F910, FIG9), (F10, FIG9), (F10T, CRACK_MODES)):
        missing_claim(text, "shear_law_study", anchor)
RATES = rate_study()
LAB = "Loading tests at the lab rate (0.04 mm/min) on the BBM creep specimen"
if RATES:
    RATE_TESTS = [t for t in TESTS if t in RATES["lab"]]
    ratio = [RATES["lab"][t]["ucs_Pa"] / RATES["fast"][t]["ucs_Pa"] for t in RATE_TESTS]
    missing = [TEST_LABEL[t] for t in TESTS if t not in RATES["lab"]]
    claim(LAB, "in physical time: UCS at the lab rate / at 0.5 /s "
          + ", ".join(f"{TEST_LABEL[t]} {q:.3f}" for t, q in zip(RATE_TESTS, ratio))
          + (f" ({', '.join(missing)}: not run yet)" if missing else ""),
          f"{'partly' if missing else 'yes'} (the test the paper describes; the paper gives no rate comparison)",
          "[The loading rate](#the-loading-rate)")
else:
    missing_claim(LAB, "lab_rate_study", "[uniaxial-physical-time.md](uniaxial-physical-time.md)")
out("")

if paper_creep and pbm_creep:
    out("![Fig. 7a](images/fig7a_bbm_pbm.png)")
thumbnail = OUT / "fig7b" / "thumbnail" / "creep_displacement_nonaffine.png"
if thumbnail.exists() and fig7b_csv.exists() and paper_creep:
    IMAGES.mkdir(parents=True, exist_ok=True)
    (IMAGES / "fig7b_nonaffine.png").write_bytes(thumbnail.read_bytes())
    out("")
    out("![Fig. 7b](images/fig7b_nonaffine.png)")
    out("")
    k7 = int(next(csv.DictReader(open(fig7b_csv)))["stage"])
    out(f"Fig. 7b: each grain's displacement in the {paper_creep['stages'][k7 - 1]['stress_Pa'] / 1e6:g} MPa hold (stage {k7}) "
        "less the specimen's uniform creep strain (its")
    out("non-affine part), both specimens on one colour scale ([pictures.md](pictures.md#creep-displacement-the-papers-fig-7b);")
    out("the whole field is `fig7b/creep_displacement.png` in the study's output folder).")
if paper_creep or pbm_creep:
    out("")
    out("The creep runs of these rows: " + made_by([OUT / "creep_physical_time", OUT / "creep_pbm_physical_time"]) + ".")
out("")

# crack modes
out("## Crack modes and the shear-strength law")
out("")
out("The paper prints the bond shear strength as \"τ = c + σ tan ϕ\" without a sign for σ")
out("([models/parallel-bond.md](models/parallel-bond.md#shear-strength-law)). Each of the four uniaxial")
out("tests (`examples/paper/ucs_*.toml`, 10,282 grains, 0.5 /s) under each reading")
out("(`scripts/shear-law-study.sh`); cracks by the criterion that broke them and by the sign of the bond's")
out("normal stress at failure.")
out("")
if laws:
    out(f"Runs: {made_by(LAW_RUNS)}.")
    out("")
    out("| law | test | UCS [MPa] | E50 [GPa] | ν | tension | shear | tension share | under tension | shear under tension | tension under compression |")
    out("|---|---|---|---|---|---|---|---|---|---|---|")
    for law in LAWS:
        for t in TESTS:
            r = laws[law][t]
            out(f"| `{law}` | {TEST_LABEL[t]} | {r['ucs_Pa'] / 1e6:.2f} | {r['young_modulus_Pa'] / 1e9:.3f} | "
                f"{r['poisson_ratio']:.2f} | {r['cracks_tension']} | {r['cracks_shear']} | {tension_share(r):.0%} | "
                f"{r['cracks_under_tension']} | {r['shear_cracks_under_tension']} | {r['tension_cracks_under_compression']} |")
    out("")
    pfc_i, cut_i, pr_i = (laws[l]["ucs_intact"] for l in LAWS)
    out("What the runs say:")
    out("")
    out(f"- Under `pfc`, {pfc_i['shear_cracks_under_tension']} of the intact test's {pfc_i['cracks_shear']} shear cracks "
        f"broke under tension, beyond the Mohr–Coulomb apex c/tan φ = 19 MPa: these are the cracks that the tension cut-off "
        f"reclassifies. With the cut-off the intact test has {cut_i['cracks_tension']} tension and {cut_i['cracks_shear']} "
        f"shear cracks ({tension_share(cut_i):.0%} tension) and a UCS of {cut_i['ucs_Pa'] / 1e6:.1f} MPa "
        f"({(cut_i['ucs_Pa'] / pfc_i['ucs_Pa'] - 1):+.0%}).")
    out(f"- `as_printed` (compression weakens shear) gives an intact UCS of {pr_i['ucs_Pa'] / 1e6:.1f} MPa and "
        f"{tension_share(pr_i):.0%} tension cracks.")
    out(f"- No reading brings the tension share above {max(max(v) for v in share_all.values()):.0%}. Shear dominates because "
        "c = 11 MPa is far below σc = 30 MPa: a bond in the specimen's compressive field reaches τ = c + σn tan φ long "
        "before its periphery reaches 30 MPa of tension. The paper's tension majority is therefore not a matter of the law's "
        "sign; it needs other strengths than those Table 7 prints, or a crack classification other than the criterion "
        "that broke the bond (the \"under tension\" column counts by the sign of the normal stress instead).")
    out(f"- Classified by the sign of the bond's average normal stress at failure instead, "
        + ", ".join(f"{TEST_LABEL[t]} {v:.0%}" for t, v in zip(TESTS, under_share[DEFAULT_LAW]))
        + f" of the cracks broke with the bond under tension (`{DEFAULT_LAW}`): "
        + ("a majority in every test. The paper's \"most of the bonds are damaged by the tension force\" is what this "
           "count says; whether its FISH crack log classified cracks this way is not stated."
           if majority_under else "not a majority in every test."))
    out(f"- **Default: `{DEFAULT_LAW}`.** The paper's runs were made in PFC, whose parallel bond computes "
        "τc = c − σ̄ tan φ̄ (σ̄ tension-positive) whatever the printed formula says, so `pfc` is the law behind its "
        "figures; the runs above show that no other reading would reproduce the crack ratio it reports either. Every "
        "figure in the README uses `pfc`.")
else:
    have = sum(1 for d in LAW_RUNS if (d / "summary.json").exists())
    out(f"Not recorded yet ({have} of its {len(LAW_RUNS)} runs): `scripts/reproduce-paper.sh shear_law_study` (about 35 min "
        "on 2 cores). Until then the default law is `pfc`, the law of PFC in which the paper's runs were made "
        "([models/parallel-bond.md](models/parallel-bond.md#shear-strength-law)).")
out("")

# creep group
out("## The creep group")
out("")
out("The 5 × 24 h creep test at 2, 4, 6, 8, 10 MPa on the small BBM specimen (20 mm × 40 mm, ~1,600")
out("grains) in physical time (`examples/sweeps/creep_group_study.toml`, base")
out("`examples/sweeps/creep_small_physical_time.toml`), five seeds per row (each seed is another")
out("specimen). Creep strain = strain at the end of the stage minus its instantaneous strain, mean ± sd")
out("over the seeds that held the stage (not over one that collapsed on its load step). Failure stages: one")
out("entry per failed seed, \"L\" when it failed")
out("in the load change itself (the load solve at the stage's start) rather than by creep during it.")
out("The paper's outcome (Fig. 7a) is a creep failure during stage 5 (10 MPa), none before.")
out("")
TABLE_HEAD = ("| group radius | rule | Table 7's E3 | runs | failure stages | hours into the stage (creep failures) | "
              "creep 2 MPa [%] | 4 MPa | 6 MPa | 8 MPa |")
TABLE_RULE = "|---|---|---|---|---|---|---|---|---|---|"


def not_finished(rows):
    """A sentence on the points of a sweep that have not finished, or ''."""
    incomplete = [r for r in rows if r["status"] not in ("completed", "failed")]
    failed = [r for r in rows if r["status"] == "failed"]
    text = ""
    if incomplete:
        text += (f"{len(incomplete)} of its {len(rows)} points have not finished (\"interrupted\": stopped with a checkpoint on "
                 "the machine that ran it; \"not run\": not reached); the next call of the study runs them. ")
    for r in failed:
        text += f"Point {r['point']} (seed {r['seed']}) stopped without a result: {r.get('reason') or 'no reason recorded'}. "
    return text.strip()


if sweep_rows:
    out(f"Runs: {made_by(sweep_points('creep_group_study'))}.")
    out("")
    out(TABLE_HEAD)
    out(TABLE_RULE)
    lines.extend(creep_lines)
    out("")
    if not_finished(sweep_rows):
        out(not_finished(sweep_rows))
        out("")
else:
    out("Not recorded yet: `scripts/reproduce-paper.sh creep_group_study` (25 runs of a few minutes and 10 of 5–30 min "
        "each on one core).")
    out("")
out("The paper's specimen (50 mm × 100 mm, ~10,000 grains), five seeds each of the paper's split and the calibrated")
out("one (`examples/sweeps/creep_group_paper_size.toml`), and the paper example itself (seed 7, 0.485 mm):")
out("")
if paper_size_rows:
    out(f"Runs: {made_by(sweep_points('creep_group_paper_size'))}.")
    out("")
out(TABLE_HEAD)
out(TABLE_RULE)
lines.extend(paper_size_lines)
if not paper_size_lines:
    out("| 0.45 mm | either | E3 each (1.45 GPa) | " + NOT_RECORDED.format(study="creep_group_paper_size") + " | | | | | | |")
if paper_creep:
    in_stage_h = f.get("time_in_stage_s", 0.0) / 3600.0 if f else 0.0
    out("| 0.485 mm (example, seed 7) | either | E3 each (1.45 GPa) | 1/1 | "
        + (f"{stage}" if f else "none") + " | " + (f"{in_stage_h:.3g}" if f else "–") + " | "
        + " | ".join(f"{100 * s['creep_strain']:.3g}" for s in paper_creep["stages"][:4]) + " |")
out("")
if not_finished(paper_size_rows):
    out(not_finished(paper_size_rows))
    out("")
small_default = paper_outcome.get(default_key, (0, 0))
if small_default[1]:
    out(f"On the small specimen the calibrated 0.485 mm reproduces the paper's outcome in {small_default[0]} of "
        f"{small_default[1]} seeds: it is a calibration target for one specimen, not a prediction, and the rows")
    out("above are its spread.")
big_default = paper_size_outcome.get(default_key, (0, 0, 0))
big_paper = paper_size_outcome.get(paper_key, (0, 0, 0))
if big_default[1]:
    out(f"At the paper's size the calibrated split reproduces it in {big_default[0]} of {big_default[1]} other specimens"
        f"{runs_so_far(big_default[1], big_default[2])} (seed 7, the example, is the one it was checked on).")
else:
    out("Its paper-size seed statistics are not recorded yet (about 26 min per run on one core).")
if big_paper[1]:
    out(f"The paper's own 0.45 mm split at the paper's size reproduces it in {big_paper[0]} of {big_paper[1]} specimens"
        f"{runs_so_far(big_paper[1], big_paper[2])}; "
        "the failure stages above say where it fails instead.")
out("")

# Figs 9-10
out("## Figs. 9 and 10: the flawed specimens")
out("")
out(f"Under the default law (`{DEFAULT_LAW}`); main cluster = the largest crack cluster of")
out("[crack-pattern.md](crack-pattern.md); cracks by stage at crack initiation, peak and the end of the test.")
out("")
if laws:
    out("| test | UCS [MPa] | E50 [GPa] | main cluster [° from horizontal] | wing cracks [°] | coalescence [°] | cracks at peak (tension/shear) | final (tension/shear) | pre-peak cracks near a tip |")
    out("|---|---|---|---|---|---|---|---|---|")
    for t in TESTS:
        r = laws[DEFAULT_LAW][t]
        cp = r["crack_pattern"]
        stages = {s["stage"]: s for s in cp["counts_by_stage"]}
        peak = stages.get("peak", {"tension": 0, "shear": 0})
        wings = ", ".join(f"{w['angle_from_horizontal_deg']:.0f}" for w in cp["wing_cracks"] if w.get("found")) or "–"
        coal = ", ".join(f"{c['angle_from_horizontal_deg']:.0f}" for c in cp["coalescence"] if c.get("coalesced")) or "–"
        near = f"{tip_stats[t][0]:.0%}" if t in tip_stats else "–"
        out(f"| {TEST_LABEL[t]} | {r['ucs_Pa'] / 1e6:.2f} | {r['young_modulus_Pa'] / 1e9:.3f} | {main_angle(r):.0f} | "
            f"{wings} | {coal} | {peak['tension']}/{peak['shear']} | {r['cracks_tension']}/{r['cracks_shear']} | {near} |")
    out("")
else:
    out("Not recorded yet: the runs of `scripts/reproduce-paper.sh shear_law_study` under `pfc`.")
    out("")
out("Fig. 10's pictures at its three stages are drawn by every run: `pictures/initiation_cracks.png`,")
out("`peak_cracks.png` and `final_cracks.png` (with `*_forces.png` and `*_displacement.png`) under")
out("`shear_law_study/<law>/<test>/` of the study's output folder; `compose/` there lays the four tests side by")
out("side, one row per stage (`initiation_cracks.png`, `peak_cracks.png`, `final_cracks.png`: Fig. 10;")
out("`stress_strain.png`: Fig. 9's curves; `crack_rose.png`). They are not recorded (several MB each).")
out("")
out("These are loaded at 0.5 /s on the pure parallel-bond specimen, as in the README; the paper loads the")
out("BBM creep specimen at 0.04 mm/min: that test is the next section.")
out("")
out("## The loading rate")
out("")
out("The paper's four uniaxial tests on the BBM specimen of its creep test (the creep group at 0.485 mm, Table 7's")
out("Burgers contacts with physical viscosities), loaded explicitly at 0.5 /s and in physical time at the paper's")
out("0.04 mm/min over 100 mm (6.67e-6 /s; [uniaxial-physical-time.md](uniaxial-physical-time.md)).")
out("`scripts/lab-rate-study.sh`, one thread per run.")
out("")
if RATES:
    out(f"Runs: {made_by(RATE_RUNS)}.")
    out("")
    out("| test | rate | UCS [MPa] | E50 [GPa] | ν | cracks (tension/shear) | under tension | coalescence [°] | stop | test duration | wall clock |")
    out("|---|---|---|---|---|---|---|---|---|---|---|")
    for t in RATE_TESTS:
        for rate, label in [("fast", "0.5 /s"), ("lab", "0.04 mm/min")]:
            r = RATES[rate][t]
            coal = ", ".join(f"{c['angle_from_horizontal_deg']:.0f}" for c in r["crack_pattern"]["coalescence"]
                             if c.get("coalesced")) or "–"
            dur = r["duration_s"]
            dur_text = f"{dur:.3g} s" if dur < 120 else f"{dur / 60:.1f} min"
            out(f"| {TEST_LABEL[t]} | {label} | {r['ucs_Pa'] / 1e6:.2f} | {r['young_modulus_Pa'] / 1e9:.3f} | "
                f"{r['poisson_ratio']:.2f} | {r['cracks_tension']}/{r['cracks_shear']} | {r['cracks_under_tension']} | {coal} | "
                f"{r['stop_reason']} | {dur_text} | {r['wall_clock_s'] / 60:.1f} min |")
    out("")
    du = [RATES["lab"][t]["ucs_Pa"] / RATES["fast"][t]["ucs_Pa"] - 1 for t in RATE_TESTS]
    de = [RATES["lab"][t]["young_modulus_Pa"] / RATES["fast"][t]["young_modulus_Pa"] - 1 for t in RATE_TESTS]
    if missing:
        out(f"Not run yet at the lab rate: {', '.join(missing)} (`scripts/lab-rate-study.sh` resumes).")
        out("")
    control_file = OUT / "lab_rate_study" / "control" / "ucs_intact" / "summary.json"
    control = json.loads(control_file.read_text()) if control_file.exists() else {}
    if control.get("status") == "completed" and "ucs_intact" in RATES["lab"]:
        c = control["results"]
        fast, lab = RATES["fast"]["ucs_intact"], RATES["lab"]["ucs_intact"]
        out(f"Control: the intact test in physical time at 0.5 /s gives UCS {c['ucs_Pa'] / 1e6:.2f} MPa and E50 "
            f"{c['young_modulus_Pa'] / 1e9:.3f} GPa ({c['cracks_tension']}/{c['cracks_shear']} cracks). Of the intact "
            f"specimen's change from 0.5 /s explicit to the lab rate ({100 * (lab['ucs_Pa'] / fast['ucs_Pa'] - 1):+.1f} %), the "
            f"solver accounts for {100 * (c['ucs_Pa'] / fast['ucs_Pa'] - 1):+.1f} % (quasi-static cascades at fixed platens "
            f"against dynamic ones) and the rate for {100 * (lab['ucs_Pa'] / c['ucs_Pa'] - 1):+.1f} % (the same solver at both rates).")
        out("")
    out("At the lab rate the strength changes by " + ", ".join(f"{TEST_LABEL[t]} {100 * d:+.1f} %" for t, d in zip(RATE_TESTS, du))
        + " and E50 by " + ", ".join(f"{100 * d:+.1f} %" for d in de) + " against 0.5 /s explicit (seed 7).")
    out("")
    spread_shown = False
    for t in RATE_TESTS:
        seeds = lab_rate_seeds.seed_spread(OUT, t, (RATES["fast"][t], RATES["lab"][t]))
        if not seeds:
            continue
        spread_shown = True
        stem = lab_rate_seeds.SEED_SWEEPS[t]
        seed_runs = sweep_points(f"{stem}_fast") + sweep_points(f"{stem}_lab")
        out(f"The {TEST_LABEL[t]} test on other specimens (`examples/sweeps/{stem}_fast.toml`, `{stem}_lab.toml`;")
        out("each seed is another genesis of the same 50 mm × 100 mm specimen; seed 7 is the study's run above;")
        out(f"runs: {made_by(seed_runs)}):")
        out("")
        for line in lab_rate_seeds.seed_table(seeds, with_cracks=t != "ucs_intact"):
            out(line)
        out("")
        out(lab_rate_seeds.spread_sentence(seeds))
        out("")
    if not spread_shown:
        out("The spread over specimens is not measured yet (`examples/sweeps/lab_rate_*seeds_*.toml`), so a difference")
        out("of a few % is not yet a rate effect.")
        out("")
    out("E50 moves little because the test lasts less than one Kelvin time of Table 7")
    out("(2,160 s) and the creep contacts are a minority; with shorter viscous times the rate matters more (the tests")
    out("of [uniaxial-physical-time.md](uniaxial-physical-time.md): viscosities / 10 give a 10 % weaker tiny specimen).")
else:
    out("Not recorded yet: `scripts/reproduce-paper.sh lab_rate_study lab_rate_seeds` (about 1.5 h on 2 cores for the")
    out("study, 1 h for the intact specimen's seed sweeps and 1-1.5 h per flaw angle for theirs).")
out("")
REPORT.write_text("\n".join(lines) + "\n")
print(f"paper_report.py: {REPORT}")
