"""Load a config file: YAML → ``extends:`` chain → pydantic model, or one line per problem.

A file may start with ``extends: other.yaml`` (or a list of files, applied in order; paths
relative to the file). The bases are merged first, the file's own keys on top: mappings merge
key by key, everything else (numbers, strings, lists) is replaced whole.
"""

import types
import typing
from pathlib import Path

from pydantic import BaseModel, ValidationError

from ..errors import ConfigError
from .mix import MixConfig
from .yaml_source import Loc, YamlDoc, dotted, read_yaml

M = typing.TypeVar("M", bound=BaseModel)
EXTENDS = "extends"


def load_config(path: str | Path) -> MixConfig:
    """Read and validate a mix config (the input of ``pcdem mix`` and ``pcdem run``)."""
    return load_model(path, MixConfig)


def load_model(path: str | Path, model: type[M]) -> M:
    """Read ``path`` (following ``extends:``) and validate it as ``model``.

    Raises ``ConfigError`` whose lines each name the file (and line), the field path, the bad
    value and what is allowed.
    """
    docs = _resolve_chain(Path(path), ())
    merged: dict = {}
    for doc in docs:
        merged = merge(merged, doc.data)
    try:
        return model.model_validate(merged)
    except ValidationError as err:
        raise ConfigError([_describe(e, docs, model) for e in err.errors()]) from None


def _resolve_chain(path: Path, seen: tuple[Path, ...]) -> list[YamlDoc]:
    """The documents to merge, most basic first, the file itself last (``extends`` removed)."""
    real = path.resolve()
    if real in seen:
        cycle = " -> ".join(str(p) for p in (*seen, real))
        raise ConfigError(f"{path}: extends: circular chain {cycle}")
    doc = read_yaml(path)
    if not isinstance(doc.data, dict):
        raise ConfigError(
            f"{path}: the top level must be a mapping of keys, got {type(doc.data).__name__}"
        )
    bases = doc.data.pop(EXTENDS, [])
    bases = [bases] if isinstance(bases, str) else bases
    if not isinstance(bases, list) or not all(isinstance(b, str) for b in bases):
        raise ConfigError(
            f"{path}: line {doc.lines[(EXTENDS,)]}: extends: expected a file name or a list of them"
        )
    chain: list[YamlDoc] = []
    for base in bases:
        base_path = path.parent / base
        if not base_path.is_file():
            raise ConfigError(
                f"{path}: line {doc.lines[(EXTENDS,)]}: extends: '{base}' not found "
                f"(looked for {base_path})"
            )
        chain.extend(_resolve_chain(base_path, (*seen, real)))
    chain.append(doc)
    return chain


def merge(base: dict, over: dict) -> dict:
    out = dict(base)
    for key, value in over.items():
        if isinstance(value, dict) and isinstance(out.get(key), dict):
            out[key] = merge(out[key], value)
        else:
            out[key] = value
    return out


def _describe(error: dict, docs: list[YamlDoc], model: type[BaseModel]) -> str:
    """One line for one pydantic error: where, which field, which value, what is allowed."""
    return f"{_origin(tuple(error['loc']), docs)}: {describe_error(error, model)}"


def describe_error(error: dict, model: type[BaseModel]) -> str:
    """Which field, which value, what is allowed (the line without its file)."""
    loc: Loc = tuple(error["loc"])
    field = dotted(loc) or "(top level)"
    kind = error["type"]
    if kind == "extra_forbidden":
        allowed = allowed_keys(model, loc[:-1])
        hint = f"; allowed here: {', '.join(allowed)}" if allowed else ""
        return f"{field}: unknown key{hint}"
    if kind == "missing":
        return f"{field}: required field is missing"
    message = error["msg"].removeprefix("Value error, ")
    if isinstance(error.get("input"), dict):  # a check across fields: the message names them
        return f"{field}: {message}"
    return f"{field} = {short_repr(error.get('input'))}: {message}"


def _origin(loc: Loc, docs: list[YamlDoc]) -> str:
    """The file (and line) that wrote the deepest part of ``loc``; the top file otherwise."""
    for depth in range(len(loc), 0, -1):
        for doc in reversed(docs):
            line = doc.lines.get(loc[:depth])
            if line is not None:
                return f"{doc.path}: line {line}"
    return str(docs[-1].path)


def allowed_keys(model: type[BaseModel], loc: Loc) -> list[str]:
    """Field names of the model found at ``loc`` inside ``model`` (empty if not a model)."""
    current: object = model
    for part in loc:
        current = _unwrap(current)
        if isinstance(part, int):
            args = typing.get_args(current)
            current = args[0] if args else None
        elif (
            isinstance(current, type)
            and issubclass(current, BaseModel)
            and part in current.model_fields
        ):
            current = current.model_fields[part].annotation
        else:
            return []
    current = _unwrap(current)
    if isinstance(current, type) and issubclass(current, BaseModel):
        return list(current.model_fields)
    return []


def _unwrap(annotation: object) -> object:
    """``X | None`` → X, so nested optional models are still walked."""
    args = [a for a in typing.get_args(annotation) if a is not type(None)]
    origin = typing.get_origin(annotation)
    if origin in (typing.Union, types.UnionType) and len(args) == 1:
        return args[0]
    return annotation


def short_repr(value: object, limit: int = 60) -> str:
    text = repr(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."
