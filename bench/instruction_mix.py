#!/usr/bin/python3
"""Counts the instructions of the compiled contact kernels by kind, and what single precision
could take off them (docs/performance.md, "What it would take to reach the goals").

This machine has no hardware counters, so what runs cannot be counted; this counts the code
instead: `objdump -d` of the engine library, each kernel function's instructions sorted into five
kinds. Twice as many single-precision lanes would halve, per candidate, the full-width arithmetic
and the full-width loads and stores of the candidate arrays, and none of the rest (a pair's two
grains are read and written one by one whatever the width), so half of the first two kinds
bounds what single precision could save before its conversions.

    bench/instruction_mix.py [LIBRARY] [FUNCTION ...]

LIBRARY defaults to build/release/libshearbox_engine.a; the functions to the fused explicit pass
and the Gauss-Seidel sweep of every vector width the library holds. Exits 1 when a function asked
for is not in the library.
"""
import re
import subprocess
import sys
from collections import Counter
from pathlib import Path

KINDS = [
    "full-width arithmetic, blends and masks",
    "full-width loads and stores of the candidate arrays",
    "scalar and 128-bit loads and stores (grains' records, spills)",
    "shuffles, inserts, broadcasts (grains' records transposed)",
    "integer, branches, the rest",
]
DEFAULT_FUNCTIONS = ["explicit_pairs_fused_avx2", "sweep_pairs_avx2", "explicit_pairs_fused_avx512", "sweep_pairs_avx512"]

ARITHMETIC = re.compile(r"v(add|sub|mul|div|sqrt|max|min|and|andn|or|xor|cmp\w*|blendv|blendm|fmadd\w*|fmsub\w*|fnmadd\w*)pd")
FULL_MOVE = re.compile(r"v(movupd|movapd|maskmovpd|movdqa|movdqu|movdqu64|movdqa64|gatherdpd|gatherqpd|scatterdpd|compresspd|expandpd)")
SHUFFLE = re.compile(r"v?(unpck|shuf|perm|insert|extract|broadcast|movddup|movhpd|movlpd|pshuf|punpck)")


def kind_of(mnemonic: str, operands: str) -> int:
    wide = "ymm" in operands or "zmm" in operands
    memory = "(" in operands
    if wide and ARITHMETIC.match(mnemonic):
        return 0
    if wide and memory and FULL_MOVE.match(mnemonic):
        return 1
    if SHUFFLE.match(mnemonic):
        return 3
    if memory:
        return 2
    return 4


def functions_of(library: Path) -> dict:
    """Each function's instructions as (mnemonic, operands), by demangled name."""
    text = subprocess.run(["objdump", "-d", "--no-show-raw-insn", "-C", str(library)], check=True,
                          capture_output=True, text=True).stdout
    functions, current = {}, None
    for line in text.splitlines():
        header = re.match(r"[0-9a-f]+ <(.+)>:$", line)
        if header:
            current = functions.setdefault(header.group(1), [])
            continue
        instruction = re.match(r"\s+[0-9a-f]+:\s+(\S+)\s*(.*)", line)
        if instruction and current is not None:
            current.append((instruction.group(1), instruction.group(2)))
    return functions


def compiled_functions(tool: str, argv: list, wanted: list):
    """The instructions of each function of `wanted` that the library (argv[1], or the release
    build's) holds, and the exit status: 1 when the library or a function is missing (said on
    stderr), else 0."""
    library = Path(argv[1]) if len(argv) > 1 else Path(__file__).resolve().parent.parent / "build/release/libshearbox_engine.a"
    if not library.is_file():
        print(f"{tool}: no library at {library}: build it first (make build)", file=sys.stderr)
        return {}, 1
    functions = functions_of(library)
    found, status = {}, 0
    for name in wanted:
        matches = [f for f in functions if re.search(rf"\b{re.escape(name)}\(", f)]
        if matches:
            found[name] = functions[matches[0]]
        else:
            print(f"{tool}: no function {name} in {library}", file=sys.stderr)
            status = 1
    return found, status


def main(argv: list) -> int:
    found, status = compiled_functions("instruction_mix", argv, argv[2:] or DEFAULT_FUNCTIONS)
    for name, instructions in found.items():
        counts = Counter(kind_of(m, o) for m, o in instructions)
        total = sum(counts.values())
        print(f"{name}: {total} instructions")
        for k, label in enumerate(KINDS):
            print(f"  {label:64s} {counts[k]:6d} {100.0 * counts[k] / total:5.1f} %")
        saving = 0.5 * (counts[0] + counts[1]) / total
        print(f"  twice the lanes in single precision: at most {100.0 * saving:.1f} % fewer instructions"
              f" (at most {1.0 / (1.0 - saving):.2f}x), before the conversions")
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv))
