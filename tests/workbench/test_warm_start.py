"""Local sweep workers start warm (issue 15): what the points share is built once, in the
sweep's process, before the workers are forked from it."""

from __future__ import annotations

import rotorlab.runner as runner
from rotorlab.runner import points


def test_warm_start_builds_the_shared_parts_before_the_fork():
    """``points._warm`` (called by a sweep's local pool before it forks the workers) leaves the
    first point's blade with its rotating modes and structural tensors cached, so that the
    forked workers inherit them; it records nothing and swallows a failing point (the
    point's worker records it)."""
    from rotorlab.blade.base import _cache_of
    from rotorlab.cases import parse, with_values

    cf = runner.plan_sweep("soft-inplane", {"mu": [0.1, 0.2]})
    item = {"index": 0, "kind": "stability", "case": cf.data, "values": cf.sweep.points()[0]}
    blade = parse(with_values(item["case"], item["values"])).case.blade
    _cache_of(blade).clear()
    points._warm(item)
    kinds = {key[0] if isinstance(key, tuple) else key for key in _cache_of(blade)}
    assert "equations.structure" in kinds, kinds
    points._warm({**item, "values": {"mu": "not a number"}})  # no exception escapes
