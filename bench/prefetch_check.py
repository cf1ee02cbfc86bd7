#!/usr/bin/python3
"""Checks that the vector passes over long candidate lists still prefetch (docs/performance.md,
item 42).

The prefetches are hints: leaving them out changes no result, so no physics test notices. GCC
finds a function that only prefetches free of side effects and drops a call to it that it does not
inline, which is how the AVX-512 passes went without them from session 8 to session 15 (a step of a
million grains 28 % slower). This reads the compiled passes instead: `objdump -d` of the engine
library, and every pass named below must hold a prefetch instruction.

    bench/prefetch_check.py [LIBRARY]

LIBRARY defaults to build/release/libshearbox_engine.a. Exits 1 when a pass is missing or holds no
prefetch.
"""
import sys

from instruction_mix import compiled_functions

PASS_NAMES = ("spring_pairs", "spring_pairs_fused", "explicit_pairs", "explicit_pairs_fused", "sweep_pairs", "finish_pairs")
PASSES = [f"{name}_{isa}" for isa in ("avx2", "avx512") for name in PASS_NAMES]


def main(argv: list) -> int:
    found, status = compiled_functions("prefetch_check", argv, PASSES)
    for name, instructions in found.items():
        prefetches = sum(1 for mnemonic, _ in instructions if mnemonic.startswith("prefetch"))
        print(f"{name}: {prefetches} prefetch instructions")
        if prefetches == 0:
            print(f"prefetch_check: {name} prefetches nothing (see src/engine/prefetch.hpp)", file=sys.stderr)
            status = 1
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv))
