"""creepdem: DEM simulation of rock creep with the Burger's Bonded Model (Xia, Liu & Zhou 2021).

The same engine, results and errors as the ``creepdem`` command line. A test on a specimen is a
sequence of stages on a :class:`LabTest` (relax, strain_ramp, stress_hold, strain_hold, unload).
SI units everywhere. Tutorial and reference: docs/python.md.
"""

from ._creepdem import (  # noqa: F401  (the public names of the package)
    ConsolidateResult,
    ConsolidateStop,
    CreepFailure,
    CreepFailureKind,
    CreepStageRecord,
    HoldStop,
    InputError,
    LabTest,
    PhysicalTimeCreep,
    PhysicalTimeHoldResult,
    RampStop,
    RelaxResult,
    RelaxStop,
    Scenario,
    SimulationError,
    Specimen,
    StrainHoldResult,
    StrainRampResult,
    StressHoldResult,
    UnloadResult,
    UnloadStop,
    Wall,
    World,
    analytic,
    lab,
    load_specimen,
    model_names,
    obtain_specimen,
    parse_scenario,
    read_scenario,
    report_uniaxial,
    run_scenario,
    write_pictures,
)
from ._toml import to_toml


def scenario_from_dict(d, name="<dict>"):
    """A scenario from a dict with the schema of a scenario file (docs/scenario.md).

    Checked exactly as a file is: a wrong or missing key raises InputError naming the key.
    """
    return parse_scenario(to_toml(d), name)


def finish(test, status="completed", results=None):
    """Writes the test's outputs (history.csv, cracks.csv, ParaView series, summary.json with `results`)."""
    import json

    test.finish(status, json.dumps(results or {}))
