"""docs/extending.md's examples run as written: each registers a part from outside the
package and simulates with it (the parts are unregistered afterwards)."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from stickinsect.control import DISTRIBUTORS, GAIT_GENERATORS
from stickinsect.sim.physics import CONTACT_MODELS

PAGE = Path(__file__).resolve().parents[1] / "docs" / "extending.md"
EXAMPLES = [block for block in re.findall(r"```python\n(.*?)```", PAGE.read_text(), re.S) if "register_" in block]


@pytest.mark.parametrize("example", EXAMPLES, ids=[re.search(r"class (\w+)", e).group(1) for e in EXAMPLES])
def test_example_registers_a_part_and_walks_with_it(example):
    registries = (GAIT_GENERATORS, DISTRIBUTORS, CONTACT_MODELS)
    before = [set(registry) for registry in registries]
    namespace: dict = {}
    try:
        exec(compile(example, str(PAGE), "exec"), namespace)
        added = [set(registry) - names for registry, names in zip(registries, before, strict=True)]
        assert sum(len(names) for names in added) == 1, "each example registers exactly one part"
        assert "result" in namespace, "each example runs a simulation"
        if "floating" not in example:  # free fall is not a fall of a walk, but it ends low
            assert not namespace["result"].fell, namespace["result"].fall_reason
    finally:
        for registry, names in zip(registries, before, strict=True):
            for name in set(registry) - names:
                del registry[name]
