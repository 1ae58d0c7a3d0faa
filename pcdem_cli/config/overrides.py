"""Configs derived from a validated one: some fields changed, the whole validated again."""

from pydantic import ValidationError

from ..errors import UserError
from .loader import describe_error, merge
from .mix import MixConfig


def with_effects(cfg: MixConfig, effects: dict) -> MixConfig:
    """``cfg`` with ``effects`` ({name: Params fields}) switched on as well."""
    if not effects:
        return cfg
    try:
        return MixConfig.model_validate(merge(cfg.model_dump(),
                                              {"contact": {"effects": effects}}))
    except ValidationError as e:
        raise UserError(f"{cfg.name}: effects {effects}: "
                        + "; ".join(describe_error(err, MixConfig) for err in e.errors())
                        ) from None
