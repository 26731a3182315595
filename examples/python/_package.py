"""Makes `import creepdem` find the package of this checkout's release build (build/release/python),
unless creepdem is importable already (PYTHONPATH set). Imported by the example scripts."""

import pathlib
import sys

try:
    import creepdem  # noqa: F401
except ImportError:
    build = pathlib.Path(__file__).resolve().parents[2] / "build" / "release" / "python"
    if not (build / "creepdem").is_dir():
        sys.exit(f"creepdem is not built: run scripts/example.sh (or scripts/build.sh release) first ({build})")
    sys.path.insert(0, str(build))
