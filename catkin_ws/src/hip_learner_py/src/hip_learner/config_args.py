"""Command-line flags made from a config dataclass: one flag per field, its default the
field's, so a default is written once (in the dataclass) and a config is rebuilt from
parsed flags without copying values by hand. `flags_of` writes a config back as the
flags that reproduce it (model cards' commands)."""

from __future__ import annotations

import argparse
import dataclasses
from typing import Any

# The field annotations the flags understand (as strings: `from __future__ import
# annotations` in the config modules).
_TYPES = {"str": str, "int": int, "float": float, "str | None": str, "int | None": int}


def _flag(name: str, negated: bool = False) -> str:
    return ("--no-" if negated else "--") + name.replace("_", "-")


def add_config_arguments(parser: argparse.ArgumentParser, cls, helps: dict[str, str]) -> None:
    """--field-name for each field of the dataclass `cls` (required where it has no
    default); a bool field that defaults to True becomes --no-field-name."""
    for f in dataclasses.fields(cls):
        help_text = helps.get(f.name)
        if f.type == "bool":
            negated = f.default is True
            parser.add_argument(_flag(f.name, negated), dest=f.name, help=help_text,
                                action="store_false" if negated else "store_true")  # fmt: skip
            continue
        if f.type not in _TYPES:
            raise TypeError(f"{cls.__name__}.{f.name}: no flag for a {f.type}")
        if f.default is dataclasses.MISSING:
            parser.add_argument(_flag(f.name), type=_TYPES[f.type], required=True, help=help_text)
        else:
            parser.add_argument(_flag(f.name), type=_TYPES[f.type], default=f.default,
                                help=help_text)  # fmt: skip


def config_of(args: argparse.Namespace, cls):
    """The dataclass `cls` from flags that add_config_arguments made."""
    return cls(**{f.name: getattr(args, f.name) for f in dataclasses.fields(cls)})


def flags_of(config: Any, always: tuple[str, ...] = (), skip: tuple[str, ...] = ()) -> list[str]:
    """The flags that give `config` back: the fields in `always`, and every other field
    (but those in `skip`) whose value is not its default."""
    out = []
    for f in dataclasses.fields(config):
        value = getattr(config, f.name)
        if f.name in skip or (f.name not in always and value == f.default):
            continue
        if f.type == "bool":
            if value != f.default:
                out.append(_flag(f.name, negated=f.default is True))
        elif value is not None:
            out += [_flag(f.name), str(value)]
    return out
