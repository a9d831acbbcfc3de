"""A variant spec given as a dict, written as the TOML text the CLI reads.

The dict has the structure of a spec file (docs/batch.md): top-level keys
(``name``, ``cases``, ``record``, ...), tables (``grid``, ``error_control``,
``monte_carlo``) and arrays of tables (``monte_carlo.dispersion``: a list of
dicts). The text goes through the same reader as ``sixdof mc SPEC``, and is
what the store keeps as its spec: writing it to a file (``spec_toml``) gives
a spec the CLI resumes the same store from.
"""
import json
import math
import numbers
import re
from collections.abc import Mapping

_BARE_KEY = re.compile(r"^[A-Za-z0-9_-]+$")


def _key(k):
    if not isinstance(k, str):
        raise TypeError(f"spec: keys must be str, not {type(k).__name__} ({k!r})")
    return k if _BARE_KEY.match(k) else json.dumps(k)


def _value(v, where):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, numbers.Integral):
        return str(int(v))
    if isinstance(v, numbers.Real):
        x = float(v)
        if math.isnan(x):
            return "nan"
        if math.isinf(x):
            return "inf" if x > 0 else "-inf"
        return repr(x)  # shortest round trip: the reader gets the same double
    if isinstance(v, str):
        return json.dumps(v)  # a TOML basic string (JSON's escapes are TOML's)
    if isinstance(v, (list, tuple)) or hasattr(v, "tolist"):
        items = v.tolist() if hasattr(v, "tolist") else v
        if any(isinstance(i, Mapping) for i in items):
            raise TypeError(f"spec: {where}: a list of tables may only appear as a table's value")
        return "[" + ", ".join(_value(i, where) for i in items) + "]"
    raise TypeError(f"spec: {where}: cannot write a {type(v).__name__} ({v!r}) as TOML")


def _is_table_array(v):
    return isinstance(v, (list, tuple)) and len(v) > 0 and all(isinstance(i, Mapping) for i in v)


def _table(lines, d, path):
    plain = [(k, v) for k, v in d.items() if not isinstance(v, Mapping) and not _is_table_array(v)]
    for k, v in plain:
        lines.append(f"{_key(k)} = {_value(v, '.'.join(path + [k]))}")
    for k, v in d.items():
        if isinstance(v, Mapping):
            sub = path + [_key(k)]
            lines.append("")
            lines.append("[" + ".".join(sub) + "]")
            _table(lines, v, sub)
        elif _is_table_array(v):
            sub = path + [_key(k)]
            for item in v:
                lines.append("")
                lines.append("[[" + ".".join(sub) + "]]")
                _table(lines, item, sub)


def spec_toml(spec):
    """The TOML text of a spec dict (what ``sweep``/``mc`` run and store)."""
    if not isinstance(spec, Mapping):
        raise TypeError(f"spec: expected a dict, not {type(spec).__name__}")
    lines = ["# sixdof variant spec from a Python dict"]
    _table(lines, spec, [])
    return "\n".join(lines) + "\n"
