"""Keyword arguments to the parameter file's tables, and the checks Python
does before the text reaches the Rust parser (the same parser the command
line runs): unknown keywords with a suggestion, NaN and infinity refused
naming the keyword the user wrote."""

from __future__ import annotations

import difflib
import json
import math
import re
import sys
from typing import Any, Dict, Iterable, List, Optional, Tuple

from . import _native
from ._errors import InputError

_KEYS: Optional[List[Dict[str, str]]] = None


def keys() -> List[Dict[str, str]]:
    """Every parameter-file key: ``key`` (dotted), ``unit``, ``default``,
    ``range`` (what is allowed) and ``meaning``, as ``bevelforge keys --json``."""
    global _KEYS
    if _KEYS is None:
        _KEYS = json.loads(_native.keys_json())
    return [dict(k) for k in _KEYS]


def known() -> Dict[str, Tuple[str, ...]]:
    """Dotted key -> its path in the file, e.g. 'pinion.bore' -> ('pinion', 'bore')."""
    return {k["key"]: tuple(k["key"].split(".")) for k in keys()}


def _sections() -> List[str]:
    return sorted({p[0] for p in known().values() if len(p) > 1}, key=len, reverse=True)


def unknown(word: str, candidates: Iterable[str]) -> InputError:
    near = difflib.get_close_matches(word, list(candidates), n=1)
    hint = f" (did you mean `{near[0]}`?)" if near else ""
    allowed = "a parameter-file key (bevelforge.keys())"
    return InputError(word, "", allowed, f"unknown keyword `{word}`{hint}")


def _put(table: Dict[str, Any], path: Tuple[str, ...], value: Any) -> None:
    for part in path[:-1]:
        table = table.setdefault(part, {})
    table[path[-1]] = value


def _plain(value: Any) -> Any:
    """numpy scalars and tuples to what JSON (and so TOML) holds."""
    np = sys.modules.get("numpy")  # a numpy scalar implies numpy is loaded
    if np is not None and isinstance(value, np.generic):
        return value.item()
    if isinstance(value, (tuple, list)):
        return [_plain(v) for v in value]
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    return value


def finite(word: str, value: Any) -> None:
    """Refuses NaN and infinity anywhere in `value`, naming `word` (the
    keyword as the user wrote it): TOML has no such numbers for a length."""
    if isinstance(value, float) and not math.isfinite(value):
        raise InputError(word, repr(value), "a finite number",
                         f"{word} = {value!r}: allowed a finite number")
    if isinstance(value, (list, tuple)):
        for v in value:
            finite(word, v)
    elif isinstance(value, dict):
        for k, v in value.items():
            finite(f"{word}.{k}", v)


def nested(kwargs: Dict[str, Any]) -> Dict[str, Any]:
    """The keyword arguments as the parameter file's nested tables."""
    keyed = known()
    sections = _sections()
    pair_keys = {p[1] for p in keyed.values() if len(p) == 2 and p[0] == "pair"}
    keywords = set(pair_keys) | {"name", "teeth"} | set(sections)
    keywords |= {k.replace(".", "_") for k in keyed if not k.startswith("pair.")}
    out: Dict[str, Any] = {}
    for word, value in kwargs.items():
        if value is None:
            continue  # not given: the key's default
        value = _plain(value)
        finite(word, value)
        if word == "teeth":
            if not (isinstance(value, list) and len(value) == 2):
                raise InputError(
                    "teeth", repr(value), "a pair (pinion, gear) of whole numbers",
                    f"teeth = {value!r}: allowed a pair (pinion, gear) of whole numbers",
                )
            _put(out, ("pair", "teeth_pinion"), value[0])
            _put(out, ("pair", "teeth_gear"), value[1])
        elif word == "name":
            out["name"] = value
        elif word in pair_keys:
            _put(out, ("pair", word), value)
        elif word in sections and isinstance(value, dict):
            for k, v in value.items():
                dotted = f"{word}.{k}"
                if dotted not in keyed:
                    raise unknown(dotted, keyed)
                if v is not None:
                    _put(out, keyed[dotted], v)
        else:
            for s in sections:
                if word.startswith(s + "_") and f"{s}.{word[len(s) + 1:]}" in keyed:
                    _put(out, keyed[f"{s}.{word[len(s) + 1:]}"], value)
                    break
            else:
                raise unknown(word, keywords)
    return out


def text_of(kwargs: Dict[str, Any]) -> str:
    """The parameter file (TOML text) of `kwargs`."""
    return _native.toml_from_json(json.dumps(nested(kwargs), allow_nan=False))


_DOTTED = re.compile(r"[a-z][a-z0-9_]*\.[a-z][a-z0-9_]*")


def named(e: InputError, flags: Optional[Dict[str, str]] = None) -> InputError:
    """`e` speaking Python: the command-line flags of the call (``--rows``)
    replaced by their keywords (``rows``) in ``key`` and message, and an
    empty ``key`` (a refused combination) filled with the first keyword or
    parameter-file key the message names."""
    flags = flags or {}
    message, key = e.message, e.key
    spots = sorted((message.find(f), f) for f in flags if f in message)
    for _, flag in sorted(spots, key=lambda s: -len(s[1])):
        message = message.replace(flag, flags[flag])
    if key in flags:
        key = flags[key]
    elif not key:
        keyed = known()
        dotted = [(m.start(), m.group()) for m in _DOTTED.finditer(e.message)
                  if m.group() in keyed]
        first = sorted(spots + dotted)
        key = first[0][1] if first else ""
        key = flags.get(key, key)
    if (key, message) == (e.key, e.message):
        return e
    return InputError(key, e.value, e.allowed, message)
