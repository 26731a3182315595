"""A dict written as TOML text, for scenario_from_dict (Python 3.11 reads TOML but does not write it).

Only what a scenario uses: tables, arrays of tables, strings, booleans, integers, floats and lists of
them. Floats are written with repr(), which reads back to the same double.
"""

import math


def _value(v, key):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_value(x, key) for x in v) + "]"
    try:  # numpy scalars
        return _value(v.item(), key)
    except AttributeError:
        raise TypeError(f"scenario key {key!r}: cannot write a {type(v).__name__} as TOML") from None


def _is_table_array(v):
    return isinstance(v, (list, tuple)) and len(v) > 0 and all(isinstance(x, dict) for x in v)


def _write(d, path, lines):
    for k, v in d.items():
        if not isinstance(v, dict) and not _is_table_array(v):
            lines.append(f"{k} = {_value(v, '.'.join(path + [k]))}")
    for k, v in d.items():
        if isinstance(v, dict):
            lines.append("")
            lines.append("[" + ".".join(path + [k]) + "]")
            _write(v, path + [k], lines)
        elif _is_table_array(v):
            for item in v:
                lines.append("")
                lines.append("[[" + ".".join(path + [k]) + "]]")
                _write(item, path + [k], lines)


def to_toml(d):
    """TOML text of the nested dict `d`."""
    if not isinstance(d, dict):
        raise TypeError("a scenario is a dict of tables")
    lines = []
    _write(d, [], lines)
    return "\n".join(lines) + "\n"
