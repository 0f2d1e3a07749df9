"""Safe parsing of ``key:value`` strings from the command line (literals only, never ``eval``)."""

import ast
from typing import Any, Dict, Iterable


def parse_literal(text: str) -> Any:
    """A Python literal (number, string, bool, None, list, tuple, dict); a bare word stays a string."""
    try:
        return ast.literal_eval(text)
    except (ValueError, SyntaxError):
        if text.replace("_", "").replace("-", "").replace(".", "").isalnum():
            return text  # e.g. `policy:MlpPolicy` or `loss:bce`
        raise ValueError(
            f"Cannot parse {text!r}: only Python literals (numbers, strings, True/False/None, lists, dicts) "
            "are accepted; code is never evaluated."
        ) from None


def parse_key_values(items: Iterable[str]) -> Dict[str, Any]:
    """``["n_steps:128", "gamma:0.99"]`` -> ``{"n_steps": 128, "gamma": 0.99}``."""
    out: Dict[str, Any] = {}
    for item in items:
        key, sep, value = item.partition(":")
        if not sep or not key:
            raise ValueError(f"Expected key:value, got {item!r}.")
        out[key.strip()] = parse_literal(value.strip())
    return out
