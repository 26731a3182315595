#!/usr/bin/env python3
"""Keeps the results of the paper reproduction in the repository: results/paper-reproduction/.

The studies of scripts/reproduce-paper.sh take hours to days of CPU; their output folders (out/, a
scratch of the machine that ran them) are not kept, so a report made from them could only show what
one machine ran in one go. This script copies from an output folder the small part of each finished
run that docs/paper-reproduction.md is made of, into a folder that is committed: each run's
summary.json (its results, its scenario text, the commit and time that made it) and the few derived
files the report reads (RUNS and COMPOSED below). The report is then written from the record alone
(scripts/paper_report.py RESULTS ...), and a study can be run piece by piece, on any machine, over
several sessions.

Usage:
  record_results.py record OUT RESULTS    copy the finished runs of OUT into RESULTS
  record_results.py restore RESULTS OUT   put the recorded sweep points back into OUT, so that a sweep
                                          run there skips them and runs only the missing ones
  record_results.py complete RESULTS STUDY
                                          exit 0 when every run of a study of single runs
                                          (shear_law_study, creep_physical_time, lab_rate_study) is recorded

A run is recorded only when its summary.json says "completed" (a sweep point also when "failed": a
failure with a reason is a result); an unfinished run never replaces a recorded one. Sweeps keep their
sweep.csv, merged row by row with what was recorded before.
"""
import csv
import io
import json
import pathlib
import shutil
import sys

# The sweeps of the reproduction (examples/sweeps/<name>.toml, run into OUT/<name>/).
SWEEPS = ["creep_group_study", "creep_group_paper_size", "lab_rate_seeds_fast", "lab_rate_seeds_lab"] + [
    f"lab_rate_flaw{angle}_seeds_{rate}" for angle in (15, 45, 80) for rate in ("fast", "lab")]
TESTS = ["ucs_intact", "ucs_flaw15", "ucs_flaw45", "ucs_flaw80"]
LAWS = ["pfc", "tension_cutoff", "as_printed"]
# The single runs: their folder under OUT and the derived files the report reads from each.
# (The pre-peak crack statistics of Fig. 10 are the default law's, of the flawed tests.)
RUNS = {f"shear_law_study/{law}/{test}": ["cracks_to_peak.csv"] if law == "pfc" and test != "ucs_intact" else []
        for law in LAWS for test in TESTS}
RUNS.update({f"lab_rate_study/{rate}/{test}": [] for rate in ("fast", "lab") for test in TESTS})
RUNS["lab_rate_study/control/ucs_intact"] = []
RUNS["creep_physical_time"] = ["strain_time.csv", "crack_pattern/crack_pattern.json"]
RUNS["creep_pbm_physical_time"] = ["strain_time.csv"]
# Fig. 7b (creepdem compose of the two creep runs): its table and the thumbnail the report shows.
COMPOSED = {"fig7b": ["creep_displacement.csv", "thumbnail/creep_displacement_nonaffine.png"]}


# The studies of single runs (reproduce-paper.sh) -> the files that are all there when it is recorded.
STUDY_FILES = {
    "shear_law_study": [f"{name}/summary.json" for name in RUNS if name.startswith("shear_law_study/")],
    "lab_rate_study": [f"{name}/summary.json" for name in RUNS if name.startswith("lab_rate_study/")],
    "creep_physical_time": ["creep_physical_time/summary.json", "creep_pbm_physical_time/summary.json",
                            "creep_physical_time/crack_pattern/crack_pattern.json"] + [f"fig7b/{f}" for f in COMPOSED["fig7b"]],
}


def status_of(run_dir):
    try:
        return json.loads((run_dir / "summary.json").read_text()).get("status")
    except (OSError, ValueError):
        return None


def cracks_to_peak(run_dir):
    """cracks.csv up to the test's peak (the report's pre-peak crack statistics): the first n rows, n the
    crack count at the peak in the summary's crack pattern."""
    results = json.loads((run_dir / "summary.json").read_text())["results"]
    stages = {s["stage"]: s for s in results["crack_pattern"]["counts_by_stage"]}
    peak = stages.get("peak")
    n = peak["tension"] + peak["shear"] if peak else 0
    lines = (run_dir / "cracks.csv").read_text().splitlines(keepends=True)
    return "".join(lines[:n + 1])


def strain_time(run_dir):
    """Physical time and axial strain of a creep run's history.csv (Fig. 7a), every row."""
    rows = csv.DictReader(open(run_dir / "history.csv", newline=""))
    text = io.StringIO()
    w = csv.writer(text, lineterminator="\n")
    w.writerow(["physical_time", "axial_strain"])
    for r in rows:
        w.writerow([r["physical_time"], r["axial_strain"]])
    return text.getvalue()


DERIVED = {"cracks_to_peak.csv": cracks_to_peak, "strain_time.csv": strain_time}


def put(target, data):
    target.parent.mkdir(parents=True, exist_ok=True)
    if isinstance(data, str):
        data = data.encode()
    if not target.exists() or target.read_bytes() != data:
        target.write_bytes(data)
        return True
    return False


def record_run(src, dst, extras):
    if status_of(src) != "completed":
        return False
    changed = put(dst / "summary.json", (src / "summary.json").read_bytes())
    for name in extras:
        if name in DERIVED:
            changed |= put(dst / name, DERIVED[name](src))
        elif (src / name).exists():
            changed |= put(dst / name, (src / name).read_bytes())
    return changed


def read_sweep_csv(path):
    if not path.exists():
        return None, {}
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        return reader.fieldnames, {int(r["point"]): r for r in reader}


def result_at(results, key):
    """The value at a dotted path of a run's results ("stages.0.creep_strain"), as the sweep's table has it."""
    v = results
    for part in key.split("."):
        if isinstance(v, list) and part.isdigit() and int(part) < len(v):
            v = v[int(part)]
        elif isinstance(v, dict) and part in v:
            v = v[part]
        else:
            return ""
    if v is None:
        return ""
    return ("true" if v else "false") if isinstance(v, bool) else (v if isinstance(v, str) else json.dumps(v))


def finished_row(row, point_dir, fields):
    """A point that finished after the table was last written (a sweep killed, or still running): its row
    from its own summary.json; the row as it is otherwise."""
    if row["status"] in ("completed", "failed") or (point_dir / "checkpoint.bin").exists():
        return row
    status = status_of(point_dir)
    if status not in ("completed", "failed"):
        return row
    s = json.loads((point_dir / "summary.json").read_text())
    first_result = fields.index("status") + 1
    new = dict(row, status=status)
    for key in fields[first_result:-1]:  # the results, between status and reason
        new[key] = result_at(s.get("results", {}), key)
    new["reason"] = s.get("message", "") if status == "failed" else ""
    return new


def record_sweep(src, dst):
    fields, rows = read_sweep_csv(src / "sweep.csv")
    if fields is None:
        return 0
    _, old_rows = read_sweep_csv(dst / "sweep.csv")
    merged, recorded = {}, 0
    for point, row in rows.items():
        folder = f"point_{point:04d}"
        row = finished_row(row, src / folder, fields)
        finished = row["status"] in ("completed", "failed") and (src / folder / "summary.json").exists()
        if finished:
            put(dst / folder / "summary.json", (src / folder / "summary.json").read_bytes())
            merged[point] = row
            recorded += 1
        elif point in old_rows and old_rows[point]["status"] in ("completed", "failed"):
            merged[point] = old_rows[point]  # recorded before (another machine or session)
        else:
            merged[point] = row
    text = io.StringIO()
    w = csv.DictWriter(text, fieldnames=fields, lineterminator="\n", extrasaction="ignore")
    w.writeheader()
    for point in sorted(merged):
        w.writerow(merged[point])
    put(dst / "sweep.csv", text.getvalue())
    return recorded


def record(out, results):
    runs = sum(record_run(out / name, results / name, extras) for name, extras in RUNS.items())
    for name, files in COMPOSED.items():
        for f in files:
            if (out / name / f).exists():
                runs += put(results / name / f, (out / name / f).read_bytes())
    points = {name: record_sweep(out / name, results / name) for name in SWEEPS}
    print(f"record_results.py: {runs} run files new or changed in {results}; sweep points finished: "
          + ", ".join(f"{n} {k}" for k, n in points.items() if n))


def restore(results, out):
    restored = 0
    for name in SWEEPS:
        fields, rows = read_sweep_csv(results / name / "sweep.csv")
        for point, row in rows.items():
            folder = f"point_{point:04d}"
            src, dst = results / name / folder / "summary.json", out / name / folder / "summary.json"
            if row["status"] in ("completed", "failed") and src.exists() and status_of(dst.parent) not in ("completed", "failed"):
                if (dst.parent / "checkpoint.bin").exists():
                    continue  # a run of its own under way here: let it finish
                dst.parent.mkdir(parents=True, exist_ok=True)
                shutil.copyfile(src, dst)
                restored += 1
    print(f"record_results.py: {restored} recorded sweep points put back into {out}")


def complete(results, study):
    if study not in STUDY_FILES:
        print(f"record_results.py: unknown study {study!r} (expected one of {', '.join(STUDY_FILES)})", file=sys.stderr)
        sys.exit(2)
    return all((results / f).exists() for f in STUDY_FILES[study])


USAGE = "usage: record_results.py record OUT RESULTS | restore RESULTS OUT | complete RESULTS STUDY"

if __name__ == "__main__":
    if len(sys.argv) != 4 or sys.argv[1] not in ("record", "restore", "complete"):
        sys.exit(USAGE)
    command, a, b = sys.argv[1], pathlib.Path(sys.argv[2]), sys.argv[3]
    if command == "complete":
        sys.exit(0 if complete(a, b) else 1)
    if not a.is_dir():
        if command == "restore":
            sys.exit(0)  # nothing recorded yet
        sys.exit(f"record_results.py: {a} is not a folder")
    record(a, pathlib.Path(b)) if command == "record" else restore(a, pathlib.Path(b))
