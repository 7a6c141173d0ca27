"""book/cli_reference.md against the real output: each example command of a section is run, and the
union of their JSON keys must be exactly the keys the section's table lists, each with its type."""
import json
import pathlib
import re
import shlex

import jupytext
import pytest
from cli_runner import run_cli

PAGE = pathlib.Path(__file__).resolve().parents[1] / "book" / "cli_reference.md"


def page_text():
    """The page's markdown cells, joined (the tables live there)."""
    cells = jupytext.read(PAGE, fmt="md:myst").cells
    return "\n".join(c.source for c in cells if c.cell_type == "markdown")


def sections():
    out, current = {}, None
    for line in page_text().splitlines():
        m = re.match(r"^## `stsbook (\w+)`", line)
        if m:
            current = out.setdefault(m.group(1), {"examples": [], "keys": {}})
            continue
        if current is None:
            continue
        m = re.match(r"^- `(stsbook [^`]+)`$", line)
        if m:
            current["examples"].append(m.group(1))
            continue
        m = re.match(r"^\| `([^`]+)` \| ([^|]+?) \|", line)
        if m:
            current["keys"][m.group(1)] = m.group(2).strip()
    return out


def flatten(obj, prefix=""):
    """{'a': {'b': 1}, 'c': [{'d': 2}]} -> {'a': {...}, 'a.b': 1, 'c': [...], 'c[].d': 2} (all elements)."""
    flat = {}
    for k, v in obj.items():
        key = f"{prefix}{k}"
        flat.setdefault(key, []).append(v)
        if isinstance(v, dict):
            for kk, vv in flatten(v, key + ".").items():
                flat.setdefault(kk, []).extend(vv)
        elif isinstance(v, list) and v and all(isinstance(e, dict) for e in v):
            for e in v:
                for kk, vv in flatten(e, key + "[].").items():
                    flat.setdefault(kk, []).extend(vv)
    return flat


def _number(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def matches(kind, v):
    if kind.endswith(" or null"):
        return v is None or matches(kind[: -len(" or null")], v)
    simple = {"number": _number, "integer": lambda x: isinstance(x, int) and not isinstance(x, bool),
              "string": lambda x: isinstance(x, str), "boolean": lambda x: isinstance(x, bool),
              "object": lambda x: isinstance(x, dict)}
    if kind in simple:
        return simple[kind](v)
    if kind == "list of [re, im]":
        return isinstance(v, list) and all(isinstance(z, list) and len(z) == 2 and all(map(_number, z)) for z in v)
    if kind.startswith("list of "):
        inner = kind[len("list of "):]
        return isinstance(v, list) and all(matches(inner, e) for e in v)
    raise AssertionError(f"unknown type {kind!r} on the page")


SECTIONS = sections()


def test_the_page_covers_every_command():
    from stsbook.cli import build_parser
    import argparse

    parser = build_parser()
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    assert set(SECTIONS) == set(sub.choices), "every command has a section, and no section is stale"
    assert all(s["examples"] and s["keys"] for s in SECTIONS.values())


@pytest.mark.parametrize("command", sorted(SECTIONS))
def test_documented_keys_and_types_match_the_output(command, tmp_path):
    seen = {}
    for example in SECTIONS[command]["examples"]:
        argv = shlex.split(example.replace("{tmp}", str(tmp_path / "figs")))[1:]
        rc, out, err = run_cli(*argv)
        assert rc == 0, (example, err)
        for k, vals in flatten(json.loads(out)).items():
            seen.setdefault(k, []).extend(vals)
    documented = SECTIONS[command]["keys"]
    assert sorted(set(seen) - set(documented)) == [], "keys in the output but not on the page"
    assert sorted(set(documented) - set(seen)) == [], "keys on the page but in no example's output"
    for key, kind in documented.items():
        bad = [v for v in seen[key] if not matches(kind, v)]
        assert not bad, f"{command}: {key} documented as {kind}, got {bad[:2]}"
