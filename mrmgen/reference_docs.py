"""The documentation's reference pages that are read from the code: the optional configuration
keys (`options.SECTIONS`) and the command line (`cli.parser()`), so that neither can drift.

    python -m mrmgen.reference_docs [DIR]     # writes DIR/configuration-keys.md, DIR/cli.md

`DIR` defaults to docs/reference; a test checks that the committed pages equal `pages()`.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from mrmgen.options import SECTIONS, SIMULATION_ONLY, Key

GENERATED_NOTE = "<!-- written by `python -m mrmgen.reference_docs` from the code; do not edit by hand -->"

_SECTION_INTRO = {
    "model": "How the symbolic model is derived (docs/explanation/model.md, section 1).",
    "controller": "The adaptive fuzzy impedance controller (docs/explanation/model.md, sections 3-6), baked "
    "into the generated C.",
    "intention": "The fuzzy estimate of the human's motion intention "
    "(docs/explanation/model.md, section 3, eq. 15-22).",
    "human": "The simulated human (docs/explanation/model.md, section 8).",
    "plant": "The simulated robot: true parameters, interaction path and sensors "
    "(docs/explanation/model.md, sections 7 and 9).",
    "scene": "The world around the robot: a plane the tool can touch (the MuJoCo engine only, docs/mujoco.md).",
    "simulation": "The closed-loop run itself.",
    "bus": 'The bus between the joint modules and the head of `controller.layout = "modules"` ([the bus](../bus.md)).',
}


def _cell(text: str) -> str:
    """Markdown table cell: a `|` inside the text would end the cell."""
    return text.replace("|", "\\|")


def _kind(spec: Key) -> str:
    if spec.kind == "per_joint":
        return "number or one per joint"
    if spec.kind == "choice":
        return " or ".join(f'"{c}"' for c in spec.choices)
    if spec.kind == "int":
        low = f">= {spec.minimum:g}" if spec.minimum is not None else ""
        high = f"<= {spec.maximum}" if spec.maximum else ""
        return "whole number " + ", ".join(b for b in (low, high) if b)
    if spec.kind == "list":
        return f"list of {spec.length} numbers" if spec.length else "list of numbers"
    return "number"


def _check(spec: Key) -> str:
    parts = []
    if spec.positive:
        parts.append("> 0")
    if spec.nonneg:
        parts.append(">= 0")
    if spec.minimum is not None and spec.kind != "int":
        parts.append(f"> {spec.minimum:g}")
    if spec.increasing:
        parts.append("increasing")
    return ", ".join(parts)


def _default(value) -> str:
    if isinstance(value, str):
        return f'`"{value}"`'
    if isinstance(value, list):
        return "`[" + ", ".join(f"{v:g}" for v in value) + "]`"
    return f"`{value:g}`" if isinstance(value, float) else f"`{value}`"


def configuration_keys() -> str:
    """Every optional key with its type, default, check and meaning, one table per section."""
    out = [
        GENERATED_NOTE,
        "",
        "# Configuration keys",
        "",
        "Every optional section and key a configuration file may hold, with its default. The required",
        "`[robot]`, `[[joints]]` and `[tool]` tables are described in [the configuration file](configuration.md).",
        "Unknown keys are errors. A per-joint key takes one number (used for every joint) or a list",
        "with one value per joint. `mrmgen keys` prints the same table; `mrmgen simulate --set KEY=VALUE`",
        "overrides one key for one run.",
    ]
    for section, schema in SECTIONS.items():
        out += ["", f"## [{section}]", "", _SECTION_INTRO.get(section, "")]
        if section in SIMULATION_ONLY:
            out += ["", "Read by the simulation only: it changes no generated file and is left out of the hash."]
        out += ["", "| key | value | default | check | meaning |", "| --- | --- | --- | --- | --- |"]
        for key, spec in schema.items():
            cells = (f"`{key}`", _kind(spec), _default(spec.default), _check(spec), spec.doc)
            out.append("| " + " | ".join(_cell(c) for c in cells) + " |")
    return "\n".join(out) + "\n"


def _subparsers(p: argparse.ArgumentParser) -> argparse._SubParsersAction:
    return next(a for a in p._actions if isinstance(a, argparse._SubParsersAction))


def _argument_row(action: argparse.Action, formatter: argparse.HelpFormatter) -> str:
    if action.option_strings:
        names = ", ".join(f"`{s}`" for s in action.option_strings)
        if action.nargs != 0:
            meta = action.metavar or action.dest.upper()
            names += " " + (" ".join(meta) if isinstance(meta, tuple) else str(meta))
    else:
        names = f"`{action.metavar or action.dest}`"
    text = formatter._get_help_string(action) or ""  # the `(default: ...)` the --help shows
    params = dict(vars(action), prog="mrmgen")
    if action.choices is not None:
        params["choices"] = ", ".join(map(str, action.choices))
        text += (" " if text else "") + "(one of: " + params["choices"] + ")"
    return f"| {_cell(names)} | {_cell(text % params)} |"


def cli() -> str:
    """Every verb with its usage line and arguments, as `mrmgen VERB --help` prints them."""
    from mrmgen.cli import parser

    p = parser()
    sub = _subparsers(p)
    helps = {a.dest: a.help for a in sub._choices_actions}
    out = [
        GENERATED_NOTE,
        "",
        "# Command line",
        "",
        "`mrmgen COMMAND --help` prints the same. Exit statuses are in [exit codes](exit-codes.md).",
        "",
        "| command | what it does |",
        "| --- | --- |",
    ]
    out += [f"| [`{name}`](#{name}) | {_cell(helps[name] or '')} |" for name in sub.choices]
    for name, verb in sub.choices.items():
        formatter = verb._get_formatter()
        usage = verb.format_usage().removeprefix("usage: ").strip()
        usage = " ".join(usage.split())  # one line, whatever the terminal width
        out += ["", f"## {name}", "", _cell(helps[name] or "").capitalize() + ".", "", "```text", usage, "```"]
        rows = [_argument_row(a, formatter) for a in verb._actions if not isinstance(a, argparse._HelpAction)]
        if rows:
            out += ["", "| argument | meaning |", "| --- | --- |", *rows]
    return "\n".join(out) + "\n"


def pages() -> dict[str, str]:
    """File name (in docs/reference) -> its text."""
    return {"configuration-keys.md": configuration_keys(), "cli.md": cli()}


def main(argv: list[str] | None = None) -> int:
    args = argv if argv is not None else sys.argv[1:]
    folder = Path(args[0] if args else "docs/reference")
    folder.mkdir(parents=True, exist_ok=True)
    for name, text in pages().items():
        (folder / name).write_text(text, encoding="utf-8")
        print(f"wrote {folder / name}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
